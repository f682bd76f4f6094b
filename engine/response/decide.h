// Small exact decisions shared by the response analyses: the sign of an expression under
// the assumptions (trying its normal and factored forms), and an open sign question stated
// as a readable condition ("zeta < 1", "F^2 - 4*J*K < 0").
#pragma once

#include "core/context.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::response {

/// -1, 0, 1, or 2 when the assumptions do not decide it.
int decided_sign(const GiNaC::ex& e, const core::context& ctx);

/// The part of e whose sign is open: e = (positive factors) * sign * E; returns E and sets
/// `flip` when the known factors are negative. Never throws (e itself when it cannot factor).
GiNaC::ex open_factor(const GiNaC::ex& e, const core::context& ctx, bool& flip);

/// "E REL 0" for the open part of e (REL one of <, ==, >), solved for a parameter when E
/// is linear in it with a numeric coefficient ("zeta < 1"); plain and LaTeX.
struct condition_text {
    std::string text, latex;
};
condition_text sign_condition(const GiNaC::ex& e, int sign, const core::context& ctx);

/// e = c (p - v) times factors of known sign, for a parameter p with a numeric c: sets p
/// and v (zeta and 0 for 2 wn zeta). False when e is not of that form.
bool linear_root(const GiNaC::ex& e, const core::context& ctx, GiNaC::ex& p, GiNaC::ex& v);

/// A product as the user wrote it, split into the factors with negative exponents (den)
/// and the rest (num), so that 6000/((s^2 + 12 s + 100)(s + 3/5)) is printed through
/// math_line::frac as written, not as 30000/((5 s + 3)...). den = 1 when there is none.
void as_written(const GiNaC::ex& e, GiNaC::ex& num, GiNaC::ex& den);

/// G(s) in the pole-zero form the course writes: a gain times factors in s, each with
/// leading coefficient 1 -- 6000/(s (s + 3/5)(s^2 + 12 s + 100)), not
/// 30000/(s (5 s + 3)(...)), which GiNaC makes of it. Factors free of s stay in the gain;
/// a factor that is not a polynomial in s is kept as it is.
struct pole_zero_form {
    GiNaC::ex gain = 1;
    std::vector<GiNaC::ex> num, den; ///< factors, powers included
    bool rescaled = false;           ///< some factor was made monic
};
pole_zero_form monic_form(const GiNaC::ex& e, const GiNaC::ex& s);

/// A value as substituted into a formula: parenthesised unless a symbol or a whole number.
std::string substituted(const GiNaC::ex& e);
std::string substituted_latex(const GiNaC::ex& e);

/// Values for the parameters of e inside their bounds (`seed` picks among several), for
/// sampling checks.
GiNaC::exmap sample_point(const GiNaC::ex& e, const core::context& ctx, int seed = 0);

/// A sample point at which every assumption of ctx holds (tried numerically over up to 60
/// seeds); false when none was found.
bool sample_satisfying(const GiNaC::ex& e, const core::context& ctx, GiNaC::exmap& out);

/// ctx plus the assumptions of a case condition ("zeta < 1", "a == b & K > 2"); false when
/// the condition cannot be read as assumptions.
bool with_condition(const core::context& ctx, const std::string& condition, core::context& out);

} // namespace sdomain::response
