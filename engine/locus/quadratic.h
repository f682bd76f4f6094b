// Exact arithmetic in a quadratic field Q(sqrt(d)): the numbers a + b*sqrt(d) with a, b
// rational and d a square-free integer (sqrt(d) = I*sqrt(-d) for d < 0).
//
// The root-locus rules evaluate A(s) and B(s) at roots of linear and quadratic factors
// over Q (break points, complex poles, jw-crossing frequencies). In Q(sqrt(d)) those
// values stay exact and simplified: K = -A/B at s = -1 + sqrt(3)/3 is 2*sqrt(3)/9, with
// the denominator rationalised, which GiNaC's normal() does not do for radicals.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <complex>

namespace sdomain::core {
class qpoly;
}

namespace sdomain::locus {

/// a + b*sqrt(d). Rational numbers have b = 0 and d = 1; otherwise d is a square-free
/// integer other than 0 and 1.
struct quad {
    GiNaC::numeric a = 0, b = 0, d = 1;

    quad() = default;
    quad(const GiNaC::numeric& r) : a(r) {} // NOLINT: rationals convert implicitly
    quad(int r) : a(r) {}                   // NOLINT
    /// a + b*sqrt(d) with d square-free (normalised: b = 0 gives d = 1).
    quad(GiNaC::numeric a_, GiNaC::numeric b_, GiNaC::numeric d_);

    /// sqrt(r) of a rational r as c*sqrt(d) (square factors pulled out by trial division).
    static quad sqrt_of(const GiNaC::numeric& r);

    bool is_rational() const { return b.is_zero(); }
    /// A real number (rational, or d > 0).
    bool is_real() const { return b.is_zero() || d.is_positive(); }
    bool is_zero() const { return a.is_zero() && b.is_zero(); }
    /// a - b*sqrt(d): the other root of the same quadratic (the complex conjugate for d < 0).
    quad conjugate() const;
    /// a^2 - b^2*d = this * conjugate (rational).
    GiNaC::numeric norm() const { return a * a - b * b * d; }
    /// Sign of a real value (-1, 0, 1), exact. Throws std::logic_error for a complex one.
    int sign() const;
    /// Real and imaginary parts of a complex value (d < 0): a and b*sqrt(-d).
    GiNaC::ex real_part() const;
    GiNaC::ex imag_part() const;
    GiNaC::ex to_ex() const;
    std::complex<double> approx() const;
};

/// Arithmetic. Mixing two different fields throws std::logic_error (never happens for
/// values derived from one root).
quad operator+(const quad& x, const quad& y);
quad operator-(const quad& x, const quad& y);
quad operator-(const quad& x);
quad operator*(const quad& x, const quad& y);
/// Throws std::domain_error for a division by zero.
quad operator/(const quad& x, const quad& y);
bool operator==(const quad& x, const quad& y);
inline bool operator!=(const quad& x, const quad& y) {
    return !(x == y);
}

/// p(x) by Horner.
quad eval(const core::qpoly& p, const quad& x);

/// The two roots of a quadratic with rational coefficients, first the one with +sqrt.
std::array<quad, 2> quadratic_roots(const core::qpoly& f);

/// sqrt(u) of a real u > 0 as an expression: sqrt_simplified for rationals, denested
/// (sqrt(a + b*sqrt(d)) = sqrt(x) + sqrt(y) when a^2 - b^2*d is a square) or kept nested.
GiNaC::ex sqrt_ex(const quad& u);

/// The angle of w != 0 (as a point of the complex plane) in degrees in (-180, 180], as an
/// exact expression (rational, or r + 180*atan(t)/pi) and its value.
GiNaC::ex arg_degrees(const quad& w, double* value);

/// Recognise a constant expression of the form a + b*sqrt(r) or a + b*I*sqrt(r) (a + b*I
/// included) with rational a, b, r. Returns false for anything else.
bool to_quad(const GiNaC::ex& e, quad& out);

} // namespace sdomain::locus
