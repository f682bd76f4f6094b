// Exact sign decisions under the assumptions of a context. The answer is the set of signs
// the expression can take for real parameter values allowed by the assumptions; `unknown`
// means nothing could be proved (never a guess).
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace sdomain::core {

class context;

enum class sign { negative, nonpositive, zero, nonnegative, positive, nonzero, unknown };

sign sign_of(const GiNaC::ex& e, const context& ctx);

/// -1, 0, 1 for a decided sign, 2 when it is open.
int sign_code(sign s);

/// The sign of an expression under the assumptions, with the part that decides it:
/// e = mu * E * (factors of known sign) * (even powers assumed non-zero). Tries e's normal
/// form, then its factors (where factoring is cheap).
struct sign_decision {
    int sign = 2;          ///< -1, 0, 1, or 2 when undecided
    GiNaC::ex reduced = 1; ///< E: the product of the odd factors of unknown sign
    int mu = 1;
    std::vector<GiNaC::ex> nonzero; ///< even-power factors of unknown sign (assumed != 0)
};
sign_decision decide_sign(const GiNaC::ex& e, const context& ctx);

inline bool is_positive(sign s) { return s == sign::positive; }
inline bool is_negative(sign s) { return s == sign::negative; }
bool known_positive(const GiNaC::ex& e, const context& ctx);
bool known_negative(const GiNaC::ex& e, const context& ctx);
bool known_nonzero(const GiNaC::ex& e, const context& ctx);
bool known_zero(const GiNaC::ex& e, const context& ctx);
const char* to_string(sign s);

} // namespace sdomain::core
