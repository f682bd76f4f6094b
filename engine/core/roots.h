// Roots of a polynomial in s: exact where radicals suffice (factors of degree 1 and 2,
// binomials a s^n + c, biquadratics a s^4 + b s^2 + c -- with numeric or parametric
// coefficients), numeric (polished, marked inexact) for higher irreducible factors with
// numeric coefficients; a factor with parameters and no closed form is kept unsolved
// (`solved` false), never dropped. Multiplicities are kept.
#pragma once

#include "core/derivation.h"
#include "core/poly.h"
#include "core/verification.h"

#include <complex>
#include <string>
#include <vector>

namespace sdomain::core {

class context;

/// The roots of a factor in one sign case of its parameters: the real form of the roots of a
/// binomial a s^n + c when the assumptions leave the sign of -c/a open ("k > 0").
struct root_case {
    std::string condition, condition_latex;
    std::vector<GiNaC::ex> values; ///< distinct roots (each with the factor's multiplicity)
};

/// An irreducible factor (over Q, or over Q(parameters)) with its multiplicity.
struct poly_factor {
    GiNaC::ex expr;       ///< the factor as an expression in s
    int multiplicity = 1;
    int degree = 0;       ///< degree in s
    bool solved = true;   ///< its roots are listed
    bool exact = true;    ///< ... exactly (false: numeric)
    /// How: "linear", "quadratic", "biquadratic", "binomial", "numeric" or "none" (unsolved).
    std::string method;
    /// A binomial whose -c/a has an open sign: the listed roots are the principal ones,
    /// (-c/a)^(1/n) e^(2 pi j m/n), right for every sign; `cases` gives their real forms.
    std::vector<root_case> cases;
};

struct root {
    GiNaC::ex value;           ///< exact value, or a complex float when !exact
    int multiplicity = 1;
    bool exact = true;
    int factor = 0;            ///< index into root_set::factors
    bool has_approx = false;   ///< approx is set (numeric value available)
    std::complex<double> approx;
};

struct root_set {
    GiNaC::ex content = 1;           ///< the constant (s-free) factor
    std::vector<poly_factor> factors;
    std::vector<root> roots;         ///< distinct roots, each with its multiplicity
    bool exact = true;               ///< false when some root is numeric
    bool complete = true;            ///< false when some factor could not be solved

    /// Roots repeated by multiplicity (as the JSON lists them).
    std::vector<GiNaC::ex> values_with_multiplicity() const;
    int count() const; ///< number of roots with multiplicity (listed ones)
};

/// Roots of p (a polynomial in ctx.s()).
root_set find_roots(const poly& p, const context& ctx);

/// The `roots` command's result.
struct roots_result {
    poly p;
    GiNaC::ex expr; ///< p as an expression in s
    root_set roots;
    std::vector<std::string> notes;
    derivation steps;
    verification check; ///< filled by --verify
};

/// Roots of a polynomial expression in s (throws input_error when it is not one).
roots_result analyze_roots(const GiNaC::ex& e, const context& ctx);

/// The roots of the binomial a*s^n + c, n >= 1: s^n = w = -c/a, s = w^(1/n) e^(2 pi j m/n),
/// m = 0..n-1. The sign of w decides the real form (w > 0: w^(1/n) e^(2 pi j m/n); w < 0:
/// (-w)^(1/n) e^(j pi (2m + 1)/n)); left open by the assumptions, the principal form is given and
/// `cases` (if not null) receives both real forms. Real roots first, then conjugate pairs.
std::vector<GiNaC::ex> binomial_roots(const GiNaC::ex& a, const GiNaC::ex& c, int n,
                                      const context& ctx, std::vector<root_case>* cases = nullptr);

/// Exact roots of a quadratic a*s^2 + b*s + c (radicals; I when the discriminant is
/// known negative under the assumptions), first the one with + sqrt.
std::vector<GiNaC::ex> quadratic_roots(const GiNaC::ex& a, const GiNaC::ex& b,
                                       const GiNaC::ex& c, const context& ctx);

} // namespace sdomain::core
