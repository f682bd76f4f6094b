// The inverse Laplace transform of rational functions (and sums of delayed ones):
// exact over Q(parameters), in real form, with parametric answers split into cases.
//
//   F(s) = sum_(T,c) c exp(-T*s) * R(s),  R = N/D rational, T >= 0, c free of s
//   f(t) = sum_(T,c) c g(t - T) * Heaviside(t - T),  g = L^-1[R]
// (a factor free of s is a constant, however it depends on the parameters: exp(-b)/(s+a)).
//
// R_T is split into partial fractions over the irreducible factors of D (see
// partial_fractions.h); each factor inverts in closed form:
//   (s - p)^j          -> t^(j-1)/(j-1)! e^(p t)
//   ((s+a)^2 + b^2)^j  -> e^(-a t) (P(t) cos(b t) + Q(t) sin(b t)), by the recurrences
//                         I_(k+1) = ((2k-1) I_k - t J_k)/(2k b^2), J_(k+1) = t I_k/(2k)
//                         for I_k = L^-1[1/(u^2+b^2)^k], J_k = L^-1[u/(u^2+b^2)^k]
//   ((s+a)^2 - w^2)^j  -> the same with b^2 = -w^2 (cosh, sinh), written as exponentials
//   degree >= 3        -> numeric roots (30 digits), residues by Laurent expansion, the
//                         exact numerators over the factor kept.
// A quadratic whose discriminant's sign the assumptions do not decide, and factors whose
// roots can coincide for some parameter values, split the answer into cases (every branch,
// never a question).
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/verification.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::laplace {

/// One irreducible factor f(s) of a denominator (over Q, or Q(parameters)) and its part
/// of the partial fractions: sum_j numerators[j-1] / f^j.
struct factor_term {
    enum kind_t { real_pole, complex_pair, real_pair, numeric_roots };
    kind_t kind = real_pole;
    GiNaC::ex factor; ///< monic f(s)
    int degree = 1, multiplicity = 1;
    std::vector<GiNaC::ex> numerators; ///< over f^j, j = 1..multiplicity (expressions in s)
    GiNaC::ex delay = 0;               ///< T of the exp(-T*s) the factor belongs to
    /// Quadratics: f = (s + alpha)^2 + beta^2 (complex pair) or (s + alpha)^2 - beta^2
    /// (real pair, beta = half the root distance).
    GiNaC::ex alpha, beta;
    GiNaC::ex time_function; ///< the inverse of this part (real form, unshifted)
};

/// One pole of F: the principal part sum_j coefficients[j-1] / (s - pole)^j.
struct pole_term {
    GiNaC::ex pole; ///< exact, or a CLN float when !exact
    int multiplicity = 1;
    std::vector<GiNaC::ex> coefficients;
    /// A complex pole with positive imaginary part standing for itself and its conjugate
    /// (whose coefficients are the conjugates).
    bool conjugate = false;
    bool exact = true;
    int factor = 0;          ///< index into inverse_result::factors
    GiNaC::ex time_function; ///< real form, both conjugates, unshifted
    GiNaC::ex delay = 0;
};

/// coefficient * DiracDelta(t - delay, order), from the polynomial part.
struct impulse_term {
    int order = 0;
    GiNaC::ex coefficient;
    GiNaC::ex delay = 0;
};

/// A limit theorem's outcome: `value` when it applies, else `note` says why not.
struct theorem_value {
    bool applies = false;
    GiNaC::ex value;
    std::string note;
};

struct inverse_case;

struct inverse_result {
    GiNaC::ex input; ///< F(s) as read
    /// false when the answer depends on the parameters and is given by `cases` only
    bool has_result = true;
    GiNaC::ex result;    ///< f(t), real form
    GiNaC::ex expansion; ///< F(s) in partial fractions
    /// The expansion as the course writes it: the polynomial part first, then the
    /// fractions in the order of the derivation (empty with delays or kept constants:
    /// `expansion` is shown then).
    core::math_line expansion_line;
    /// The names the result was computed with: "F(s)", "f(t)".
    std::string transform_label = "F(s)", time_label = "f(t)";
    std::vector<impulse_term> impulses;
    std::vector<factor_term> factors;
    std::vector<pole_term> terms;
    bool exact = true; ///< false when some poles are numeric
    std::vector<inverse_case> cases;
    /// Conditions the answer relies on that are not assumptions of the user: leading
    /// coefficients assumed non-zero, delays assumed non-negative ("J != 0", "T >= 0").
    std::vector<std::string> conditions;
    theorem_value initial_value, final_value;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

struct inverse_case {
    std::string condition; ///< "zeta < 1", "a == b", several joined by " & "
    std::string condition_latex;
    inverse_result result;
    /// The expansion equals F only on the condition's set (an equation the parameters
    /// satisfy without being substituted), so sampling cannot check it.
    bool restricted = false;
};

struct inverse_options {
    bool time_domain = true; ///< false: partial fractions only (parfrac)
    bool steps = true;       ///< fill the derivation
    /// Build expansion_line (the course's written expansion, for reports); off for callers
    /// that only want the values (the Python module), as it costs a sixth of the transform.
    bool course_form = true;
    int max_cases = 32; ///< more parametric branches than this: exit 3
    /// The transform's name in the derivation and the headline: F by default, X or Y for
    /// ODEs, C for a response.
    std::string name = "F";
    /// The time function's name (f, x, c); empty: `name` in lower case.
    std::string time_name;

    /// "F(s)", "f(t)" (the names above, with their argument).
    std::string transform_label() const { return name + "(s)"; }
    std::string time_label() const;
};

/// Inverse transform (or, with time_domain false, partial fractions) of F(s).
/// Throws input_error when F is not rational in s (times delays), unsupported_error for
/// time advances exp(+T*s), periodic forms, symbolic factors of degree >= 3 and too many
/// cases.
inverse_result inverse_laplace(const GiNaC::ex& F, const core::context& ctx,
                               const inverse_options& opt = {});

/// True when F is a sum of terms c * exp(-T*s) * R(s) with R rational in s and the
/// parameters and c free of s (a constant such as exp(-b) or sqrt(K), however it depends on
/// the parameters): the form inverse_laplace accepts.
bool constant_factors_split(const GiNaC::ex& F, const core::context& ctx);

/// --verify: the expansion recombined against F at complex sample points (40 digits),
/// parameters at sample values inside their assumed bounds.
core::verification verify_expansion(const inverse_result& r, const core::context& ctx);

} // namespace sdomain::laplace
