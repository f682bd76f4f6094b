// Square roots in simplest form: sqrt(8) -> 2*sqrt(2), sqrt(-12) -> 2*I*sqrt(3),
// sqrt(4*wn^2*(zeta^2-1)) -> 2*wn*sqrt(zeta^2-1) when wn >= 0 is known, |wn| otherwise;
// and roots of even powers of real expressions, (b^2)^(3/2) -> |b|^3.
#pragma once

#include <ginac/ginac.h>

#include <optional>

namespace sdomain::core {

class context;

/// sqrt of a rational number with square factors pulled out (a/b*sqrt(c), c square-free
/// as far as trial division shows; I for negatives).
GiNaC::ex sqrt_simplified(const GiNaC::numeric& q);

/// sqrt of an expression: numbers as above; for symbolic `e`, square factors f^2 come
/// out as real_abs(f) (f or -f when the assumptions decide its sign, |f| for a real f of
/// unknown sign; only a complex f stays inside), and a negative radicand gives I*sqrt(-e).
///
/// With `up_to_sign` (used for +- pairs of roots, where the sign of the root does not
/// matter) every square factor comes out as itself.
GiNaC::ex sqrt_simplified(const GiNaC::ex& e, const context& ctx, bool up_to_sign = false);

/// |x| as simply as what is known allows: x when x >= 0 is known, -x when x <= 0 (under the
/// assumptions of ctx, or GiNaC's own flags when ctx is null), abs(x) otherwise, with a
/// numeric factor outside (abs(-2*b) = 2*abs(b)). Nothing when x is not known to be real
/// (|s| is no simplification of sqrt(s^2) for the complex s).
std::optional<GiNaC::ex> real_abs(const GiNaC::ex& x, const context* ctx = nullptr);

/// One power base^r with r a rational non-integer, its even powers out of the root (the
/// principal root of a non-negative number): (x^(2k))^r = |x|^(2k*r) for a real x, and
/// (x^m)^r = x^(m*r) when x >= 0 is known; under a root of a product, each such factor
/// comes out on its own: sqrt(a^2*b) = |a|*sqrt(b). GiNaC keeps (b^2)^(1/2) as it is for a
/// real b: this is where it becomes |b|. pw itself when nothing applies.
GiNaC::ex even_root_simplified(const GiNaC::ex& pw, const context* ctx = nullptr);

/// even_root_simplified at every power of e (bottom up).
GiNaC::ex even_roots_simplified(const GiNaC::ex& e, const context* ctx = nullptr);

} // namespace sdomain::core
