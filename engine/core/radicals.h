// Square roots in simplest form: sqrt(8) -> 2*sqrt(2), sqrt(-12) -> 2*I*sqrt(3),
// sqrt(4*wn^2*(zeta^2-1)) -> 2*wn*sqrt(zeta^2-1) when wn >= 0 is known.
#pragma once

#include <ginac/ginac.h>

namespace sdomain::core {

class context;

/// sqrt of a rational number with square factors pulled out (a/b*sqrt(c), c square-free
/// as far as trial division shows; I for negatives).
GiNaC::ex sqrt_simplified(const GiNaC::numeric& q);

/// sqrt of an expression: numbers as above; for symbolic `e`, square factors come out
/// when their sign is known under the assumptions (|f| otherwise stays inside), and a
/// negative radicand gives I*sqrt(-e).
///
/// With `up_to_sign` (used for +- pairs of roots, where the sign of the root does not
/// matter) every square factor comes out as itself.
GiNaC::ex sqrt_simplified(const GiNaC::ex& e, const context& ctx, bool up_to_sign = false);

} // namespace sdomain::core
