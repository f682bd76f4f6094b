// Fast exact real-root isolation for the critical polynomials of the parameter analysis.
//
// Same results as core::isolate_real_roots (Sturm's theorem, bisection), but with integer
// arithmetic throughout: the Sturm chain is made of primitive integer polynomials and a
// sign at a/b is the sign of the homogenised value sum c_i a^i b^(n-i) (no rational
// normalisation, no gcds); bisection starts from Fujiwara's bound
// 2 max |a_(n-k)/a_n|^(1/k), far tighter than Cauchy's for the huge coefficients of
// Hurwitz determinants (Fujiwara 1916).
#pragma once

#include "core/qpoly.h"

#include <vector>

namespace sdomain::stability {

/// A polynomial with integer coefficients (lowest power first) and its Sturm chain.
class sturm_chain {
public:
    explicit sturm_chain(const core::qpoly& p); ///< p square-free (or not: distinct roots)
    /// Distinct real roots in (a, b].
    int count(const GiNaC::numeric& a, const GiNaC::numeric& b) const;
    /// Sign of p at x.
    int sign_at(const GiNaC::numeric& x) const;
    const core::qpoly& square_free() const { return sqf_; }

private:
    core::qpoly sqf_;
    std::vector<std::vector<GiNaC::numeric>> chain_; ///< integer coefficients
    int changes(const GiNaC::numeric& x) const;
};

/// Sign of an integer-coefficient polynomial (lowest first) at the rational x.
int integer_sign_at(const std::vector<GiNaC::numeric>& c, const GiNaC::numeric& x);
/// Integer multiple (positive factor) of p without content.
std::vector<GiNaC::numeric> primitive_integer(const core::qpoly& p);

/// Every real root (distinct), increasing, as core::real_root with p = the square-free part.
std::vector<core::real_root> isolate_roots(const core::qpoly& p);
/// Shrink the interval of r (root of the square-free r.p) below `width`.
void refine_root(core::real_root& r, const GiNaC::numeric& width);
/// A double approximation.
double approximate(const core::real_root& r);
/// Bisect r once (or detect an exact rational root).
void bisect(core::real_root& r);

} // namespace sdomain::stability
