// Steady-state errors of a unity or non-unity feedback loop by system type (course:
// "Steady-State Error Analysis"; Ogata §5-8). The course's error is the actuating error
// E(s) = R(s) - H(s)C(s) = R(s)/(1 + G(s)H(s)); for the open loop G(s)H(s) =
// K (Ta s + 1).../(s^N (T1 s + 1)...), N is the type and
//   Kp = lim_{s->0} G H,  Kv = lim_{s->0} s G H,  Ka = lim_{s->0} s^2 G H,
//   e_ss(step) = 1/(1 + Kp), e_ss(ramp) = 1/Kv, e_ss(parabola) = 1/Ka   (oo: infinite).
// With H != 1 the output error r - c differs: it is the actuating error of the equivalent
// unity loop G_eq = G/(1 + G (H - 1)) (G_eq/(1 + G_eq) = G/(1 + G H)), with the type and
// constants of G_eq. Both are kept, each with its own type and constants (`loop` for
// E = R - HC, `equivalent` for r - c; the same when H = 1). The table holds only for a
// stable closed loop: the characteristic polynomial D_G D_H + N_G N_H is checked, with the
// conditions on the parameters where they decide it.
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/poly.h"
#include "core/verification.h"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace sdomain::response {

/// A limit that may be infinite.
struct limit_value {
    bool infinite = false;
    GiNaC::ex value; ///< when finite
};

struct error_constants {
    GiNaC::ex open_loop; ///< the loop transfer function (cancelled)
    /// open_loop as written: numerator over the factored denominator (GiNaC would turn
    /// 10/(s^2 - s + 10) into -10/(-s^2 + s - 10); print these through fraction_text)
    GiNaC::ex open_loop_num = 0, open_loop_den = 1;
    int type = 0;        ///< poles at s = 0
    int zeros_at_origin = 0;
    GiNaC::ex gain; ///< lim s^N L(s) (the K of the course's form)
    limit_value Kp, Kv, Ka;
    limit_value step, ramp, parabola; ///< e_ss
};

/// The constants and errors of a unity loop with open loop L = num/den.
error_constants error_constants_of(const core::poly& num, const core::poly& den, const GiNaC::ex& s,
                                   const core::context& ctx);

struct sserror_result {
    GiNaC::ex G, H;
    bool unity = true;
    GiNaC::ex delay;            ///< of G H (0: none); e^(-T s) -> 1 as s -> 0
    error_constants loop;       ///< of G H: the actuating error E = R - HC (the course's)
    error_constants equivalent; ///< of G_eq: the output error r - c (= loop when H = 1)
    GiNaC::ex characteristic;   ///< D_G D_H + N_G N_H
    std::optional<bool> stable;
    std::vector<GiNaC::ex> rhp, jw;
    std::vector<std::string> conditions, conditions_latex; ///< when the parameters decide it
    std::string stability_reason;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< --verify
};

sserror_result analyze_sserror(const GiNaC::ex& G, const GiNaC::ex& H, const core::context& ctx,
                               bool steps = true);

/// --verify: each e_ss from the closed loop T = G/(1 + GH) itself (exact limits at s = 0):
/// the actuating error as lim s R(s)(1 - H(s)T(s)), the output error as lim s R(s)(1 - T(s));
/// and the stability verdict against numeric roots when there are no parameters.
core::verification verify_sserror(const sserror_result& r, const core::context& ctx);

} // namespace sdomain::response
