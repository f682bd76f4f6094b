// Dense univariate polynomials over Q (GiNaC/CLN rationals), for the exact decisions:
// gcds, square-free parts, Sturm sequences and real-root isolation.
// Coefficients are stored lowest power first: c[i] is the coefficient of x^i.
#pragma once

#include <ginac/ginac.h>

#include <complex>
#include <optional>
#include <vector>

namespace sdomain::core {

class poly;

class qpoly {
public:
    qpoly() = default;
    explicit qpoly(std::vector<GiNaC::numeric> low_first);
    /// From a poly whose coefficients are all rational numbers (throws otherwise).
    static qpoly from_poly(const poly& p);
    /// From an expression polynomial in x with rational coefficients (throws otherwise).
    static qpoly from_expr(const GiNaC::ex& e, const GiNaC::ex& x);
    /// The same, or nothing when e is not a polynomial in x with rational coefficients
    /// (pi, sqrt(2), another symbol, a negative power): for the checks that only apply to
    /// polynomials over Q. The degree limit still throws.
    static std::optional<qpoly> rational_from_expr(const GiNaC::ex& e, const GiNaC::ex& x);

    int degree() const { return static_cast<int>(c_.size()) - 1; }
    bool is_zero() const { return c_.empty(); }
    const std::vector<GiNaC::numeric>& coeffs() const { return c_; }
    GiNaC::numeric coeff(int i) const;
    GiNaC::numeric leading() const { return c_.empty() ? GiNaC::numeric(0) : c_.back(); }

    GiNaC::numeric eval(const GiNaC::numeric& x) const;
    /// Sign (-1, 0, 1) at x; exact.
    int sign_at(const GiNaC::numeric& x) const;
    double eval_double(double x) const;
    /// p(z) in complex doubles (Horner's rule), and Σ |c_k| r^k: the size of the terms at
    /// |z| = r, the scale for a relative residual |p(z)|.
    std::complex<double> eval_complex(std::complex<double> z) const;
    double term_scale(double r) const;
    qpoly derivative() const;
    GiNaC::ex to_expr(const GiNaC::ex& x) const;
    poly to_poly() const;

    qpoly operator+(const qpoly& o) const;
    qpoly operator-(const qpoly& o) const;
    qpoly operator*(const qpoly& o) const;
    qpoly operator*(const GiNaC::numeric& k) const;
    bool operator==(const qpoly& o) const { return c_ == o.c_; }

    /// p(-x).
    qpoly mirrored() const;
    /// q with q(x^2) == *this; requires an even polynomial.
    qpoly even_part_in_square() const;
    /// Monic multiple (zero stays zero).
    qpoly monic() const;
    /// Divides out x^k; returns k.
    int strip_zero_roots();

private:
    std::vector<GiNaC::numeric> c_;
    void trim();
};

/// Polynomial division: a = q*b + r, deg r < deg b.
void divmod(const qpoly& a, const qpoly& b, qpoly& q, qpoly& r);
qpoly rem(const qpoly& a, const qpoly& b);
qpoly quo(const qpoly& a, const qpoly& b);
/// Monic gcd (gcd(0,0) = 0).
qpoly gcd(qpoly a, qpoly b);
/// p / gcd(p, p'): the same roots, each once.
qpoly squarefree_part(const qpoly& p);
/// Square-free factorisation: p = lc * prod f_i^i; returns {f_1, f_2, ...} (some may be 1).
std::vector<qpoly> squarefree_decomposition(const qpoly& p);

/// Sturm sequence p, p', -rem(...), ...
std::vector<qpoly> sturm_sequence(const qpoly& p);
/// Number of distinct real roots of p in (a, b] (square-free or not).
int count_real_roots(const std::vector<qpoly>& sturm, const GiNaC::numeric& a,
                     const GiNaC::numeric& b);
/// Number of distinct real roots of p on the whole line.
int count_real_roots(const std::vector<qpoly>& sturm);
/// Number of distinct real roots of p that are < 0 (resp. > 0).
int count_negative_roots(const qpoly& p);
int count_positive_roots(const qpoly& p);

/// A bound B with every root |r| < B.
GiNaC::numeric root_bound(const qpoly& p);

/// A real algebraic number: the only root of `p` (square-free) in the open interval
/// (lo, hi), or exactly lo when lo == hi (a rational root).
struct real_root {
    qpoly p;
    GiNaC::numeric lo, hi;

    bool is_rational() const { return lo == hi; }
    double approx() const;
    /// Shrink the interval below `width` (bisection; exact).
    void refine(const GiNaC::numeric& width);
    /// The exact value when rational, or a radical when p has degree <= 2; else 0-ex with
    /// `ok` false.
    GiNaC::ex exact(bool* ok = nullptr) const;
};

/// Every real root of p (any multiplicity, counted once), sorted increasingly, with
/// disjoint isolating intervals.
std::vector<real_root> isolate_real_roots(const qpoly& p);
/// The real roots of p inside the open interval (a, b) (infinite ends via the flags).
std::vector<real_root> isolate_real_roots_in(const qpoly& p, const GiNaC::numeric* a,
                                             const GiNaC::numeric* b);
/// Compare two real algebraic numbers: -1, 0, 1 (refines both as needed).
int compare(real_root& x, real_root& y);
/// Compare with a rational.
int compare(real_root& x, const GiNaC::numeric& q);

} // namespace sdomain::core
