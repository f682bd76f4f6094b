// Exact sign decisions under the assumptions of a context. The answer is the set of signs
// the expression can take for real parameter values allowed by the assumptions; `unknown`
// means nothing could be proved (never a guess).
#pragma once

#include <ginac/ginac.h>

namespace sdomain::core {

class context;

enum class sign { negative, nonpositive, zero, nonnegative, positive, nonzero, unknown };

sign sign_of(const GiNaC::ex& e, const context& ctx);

inline bool is_positive(sign s) { return s == sign::positive; }
inline bool is_negative(sign s) { return s == sign::negative; }
bool known_positive(const GiNaC::ex& e, const context& ctx);
bool known_negative(const GiNaC::ex& e, const context& ctx);
bool known_nonzero(const GiNaC::ex& e, const context& ctx);
bool known_zero(const GiNaC::ex& e, const context& ctx);
const char* to_string(sign s);

} // namespace sdomain::core
