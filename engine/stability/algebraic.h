// Real algebraic numbers for exact parameter ranges: a root of an irreducible polynomial
// over Q with an isolating interval, exact signs of polynomials there, and the number
// field Q(alpha) for computing at such a point (gcds of polynomials in s over Q(alpha)).
#pragma once

#include "core/qpoly.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::stability {

/// A real algebraic number: the root of `root.p` (irreducible over Q, monic) in
/// (root.lo, root.hi), or the rational root.lo when root.lo == root.hi.
struct real_number {
    core::real_root root;
    int index = 0;       ///< its place among the real roots of root.p (0 = smallest)
    GiNaC::ex exact = 0; ///< the value as a rational or radical (degree <= 2)
    bool has_exact = false;
    double approx = 0;

    bool is_rational() const { return root.p.degree() == 1; }
    int degree() const { return root.p.degree(); }
};

/// A rational number as a real_number.
real_number rational_number(const GiNaC::numeric& q);

/// Irreducible factors over Q (monic, each once) of a non-zero polynomial.
std::vector<core::qpoly> irreducible_factors(const core::qpoly& p);

/// The real roots of an irreducible polynomial, increasing.
std::vector<real_number> real_roots_of_irreducible(const core::qpoly& p);

/// Sign (-1, 0, 1) of f at x; exact (x may be refined).
int sign_at(const core::qpoly& f, real_number& x);
/// -1, 0, 1; exact.
int compare(real_number& a, real_number& b);
/// A rational strictly between a < b.
GiNaC::numeric rational_between(real_number& a, real_number& b);
/// A rational approximation within `width` of x.
GiNaC::numeric rational_near(real_number x, const GiNaC::numeric& width);

/// The number as an expression for JSON: its exact value, or CRootOf(P, index) (SymPy's
/// notation for the index-th real root of P) with P written in `var`.
std::string root_text(const real_number& x, const GiNaC::ex& var);
std::string root_latex(const real_number& x, const GiNaC::ex& var);
/// p with integer coefficients (a positive multiple), descending powers of var.
std::string polynomial_in(const core::qpoly& p, const GiNaC::ex& var);

/// The number field Q(alpha) = Q[x]/(F) for an irreducible F; elements are polynomials
/// of degree < deg F (lowest power first).
class number_field {
public:
    explicit number_field(core::qpoly f) : f_(std::move(f)) {}
    const core::qpoly& modulus() const { return f_; }
    core::qpoly reduce(const core::qpoly& a) const;
    core::qpoly mul(const core::qpoly& a, const core::qpoly& b) const;
    core::qpoly inverse(const core::qpoly& a) const; ///< a != 0
private:
    core::qpoly f_;
};

/// A polynomial over Q(alpha), lowest power first; each coefficient reduced.
using field_poly = std::vector<core::qpoly>;

/// Monic gcd over Q(alpha).
field_poly field_gcd(const number_field& k, field_poly a, field_poly b);

} // namespace sdomain::stability
