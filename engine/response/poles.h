// The poles of a transfer function as the response analyses need them: where they lie
// (stability, with the offending poles named) and which dominate (the poles nearest the
// jw axis, the ratio of the next ones' distance to theirs, and the reduced model with the
// same DC gain; course: "Dominant poles", Ogata §5-7).
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/roots.h"
#include "core/transfer_function.h"

#include <ginac/ginac.h>

#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace sdomain::response {

struct pole_location {
    GiNaC::ex value;
    int multiplicity = 1;
    bool exact = true;
    bool numeric = false; ///< a number (no parameters): `approx` is set
    std::complex<double> approx;
    int region = 2; ///< -1 left half-plane, 0 on the jw axis, 1 right half-plane, 2 open
};

/// The distinct poles of `poles` (roots of `den`) with their half-plane decided exactly
/// (an irreducible factor with a root on the axis is even or odd, so a numeric root's real
/// part is never mistaken for 0).
std::vector<pole_location> locate_poles(const core::root_set& poles, const core::context& ctx);

struct stability_verdict {
    std::optional<bool> stable;          ///< nullopt: the assumptions leave it open
    std::vector<GiNaC::ex> rhp, jw;      ///< offending poles (distinct)
    std::vector<std::string> conditions; ///< with parameters: what stability needs
    std::vector<std::string> conditions_latex;
    std::string reason;              ///< one line: why not stable / why open
    bool from_routh = false;         ///< decided by the Routh engine (exact counts / conditions)
    int rhp_count = 0, jw_count = 0; ///< exact counts with multiplicity (numeric case)
    core::derivation routh_steps;    ///< the Routh analysis, when asked for
};

/// Stability of the system with denominator `den` and these poles: all in the open left
/// half-plane, decided by the Routh engine (engine/stability: exact root counts for numeric
/// coefficients; for parameters the conditions, minimal under the assumptions); the poles
/// located here name the offenders. Without it (a limit of the Routh engine): the pole real
/// parts, or the coefficients' signs for orders 1 and 2.
stability_verdict decide_stability(const core::poly& den, const std::vector<pole_location>& poles,
                                   const core::context& ctx, bool steps = false);

/// "s = 1/2 + sqrt(3)/2*I and s = 1/2 - sqrt(3)/2*I" for a message.
std::string pole_list_text(const std::vector<GiNaC::ex>& poles);

struct dominant_result {
    bool available = false;       ///< false: `note` says why
    std::vector<GiNaC::ex> poles; ///< the dominant group (nearest the axis), repeated
    std::vector<GiNaC::ex> next;  ///< the next group
    std::optional<double> ratio;  ///< |Re next| / |Re dominant|
    GiNaC::ex ratio_exact;        ///< the same exactly, when both are exact
    bool has_ratio_exact = false;
    bool reduced = false;               ///< ratio >= 5: the reduced model is given
    GiNaC::ex reduced_model;            ///< G(0) prod(-p) / prod(s - p) over the dominant group
    GiNaC::ex reduced_num, reduced_den; ///< its numerator and denominator (as written)
    bool reduced_exact = true;
    std::string note;
};

/// Dominant poles of the system (stable systems; numeric poles, or poles whose order along
/// the real axis the assumptions decide).
dominant_result dominant_poles(const core::tf_result& tf, const std::vector<pole_location>& poles,
                               const core::context& ctx);

} // namespace sdomain::response
