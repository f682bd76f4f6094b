// Rational functions of s (transfer functions): num/den as polys with common factors
// cancelled, the denominator's leading coefficient positive where decidable, an optional
// dead time exp(-T*s); and the `tf` analysis (order, poles, zeros, DC gain, type).
#pragma once

#include "core/cancellation.h"
#include "core/derivation.h"
#include "core/poly.h"
#include "core/roots.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::core {

class context;

struct rational_function {
    poly num, den;       ///< in s; den is never zero
    GiNaC::ex delay = 0; ///< T in exp(-T*s) (0: none)
    GiNaC::ex cancelled = 1; ///< the common factor removed from num and den (1: none)
    bool reduced = true;     ///< false: num/den kept as written, `cancelled` still shared

    GiNaC::ex to_expr(const GiNaC::ex& s) const;
    /// num/den without the delay.
    GiNaC::ex rational_part(const GiNaC::ex& s) const;
};

/// Normalise an expression that is rational in s (times at most one exp(-T*s)).
/// Throws input_error when it is not rational in s, unsupported_error for sums of
/// differently delayed terms or a time advance.
///
/// With `cancel` false the numerator and denominator are taken as written (e.g. from an
/// ODE, whose characteristic polynomial should stay whole); `cancelled` then holds the
/// common factor that was *not* removed.
rational_function make_rational_function(const GiNaC::ex& e, const context& ctx, bool cancel = true);

/// A cancelled factor (cancellation.h) with its roots and whether the mode it stands for
/// is stable: it stays in every loop built from the parts.
struct hidden_mode {
    cancellation c;
    root_set roots;             ///< of c.factor
    std::optional<bool> stable; ///< every root in Re s < 0; nullopt: depends on parameters
    std::vector<std::string> stable_if; ///< with parameters: the conditions for a stable mode
};

/// The note for a hidden mode: where it was cancelled, its roots, what it means
/// (`consequence` for an unstable one; default: no loop built from the parts is stable).
std::string hidden_mode_note(const hidden_mode& m, const std::string& consequence = {});

/// The `tf` command's result.
struct tf_result {
    GiNaC::ex input;              ///< the expression as parsed
    rational_function g;
    GiNaC::ex expr, numerator, denominator; ///< the normalised G(s) and its parts
    GiNaC::ex delay_factor = 1;             ///< exp(-T*s), or 1
    int order = 0;                ///< degree of the denominator
    int relative_degree = 0;      ///< deg den - deg num
    root_set poles, zeros;
    GiNaC::ex dc_gain;            ///< G(0) (0 when the numerator vanishes there)
    bool dc_gain_infinite = false;///< a pole at the origin
    int type = 0;                 ///< number of poles at s = 0
    bool proper = true, strictly_proper = true;
    std::vector<hidden_mode> hidden_modes; ///< cancelled while G was built (given by the caller)
    std::vector<std::string> notes;
    derivation steps;
    verification check; ///< filled by --verify
};

/// `cancel` as for make_rational_function (tf --ode keeps the ODE's polynomials).
/// `hidden`: the modes cancelled while G was built (stability::classify_hidden_modes).
tf_result analyze_tf(const GiNaC::ex& g, const context& ctx, bool cancel = true,
                     std::vector<hidden_mode> hidden = {});

} // namespace sdomain::core
