// Private to engine/laplace: the pieces of the inverse transform shared between the
// driver (inverse.cpp: delays, cases) and the per-factor work (inverse_terms.cpp).
#pragma once

#include "laplace/inverse.h"
#include "laplace/partial_fractions.h"
#include "laplace/rational_factor.h"

#include "core/expr_util.h"
#include "core/sign.h"

#include <vector>

namespace sdomain::laplace::detail {

using core::decide_sign;
using core::factor_or_self;
using core::product_parts;
using core::sign_decision;

bool known_zero_reduced(const GiNaC::ex& e, const core::context& ctx);
bool known_nonzero_reduced(const GiNaC::ex& e, const core::context& ctx);

/// A group of F: c * exp(-T*s) * R(s), R rational in s and the parameters and factored,
/// c a constant free of s that is not rational in the parameters (exp(-b), sqrt(2)): kept
/// aside, since L^-1[c R] = c L^-1[R].
struct work_group {
    GiNaC::ex T;
    GiNaC::ex R;
    factored_rational fr;
    GiNaC::ex c = 1;
};

/// The derivation of the partial fractions as the course writes it (inverse_steps.cpp):
/// long division, the decomposition with unknown coefficients a_k, cover-up residues,
/// the derivative formula at a repeated pole, comparing coefficients and completing the
/// square for a quadratic factor. The engine's own way (truncated series, extended Euclid)
/// goes to --steps=proof.
struct step_writer {
    core::derivation& steps;
    const inverse_options& opt;
    GiNaC::ex s;
    int next_label = 1; ///< the index of the next a_k
    /// The current group: the numerator of its proper part, the values of its a_k, and
    /// N(s) = sum (numerator in the a_k) * (cofactor) for comparing coefficients.
    GiNaC::ex proper_num;
    GiNaC::exmap label_values;
    std::vector<std::pair<GiNaC::ex, GiNaC::ex>> label_terms;
    int group_degree = 0;
    std::string group_name = "F(s)"; ///< F(s), or R(s) for a delayed part
    bool compared = false; ///< the coefficient equations already shown for this group

    step_writer(core::derivation& d, const inverse_options& o, const GiNaC::ex& ss)
        : steps(d), opt(o), s(ss) {}

    /// Long division (an improper group) and the decomposition with its unknowns.
    void group(const work_group& g, const pf_result& pf);
    /// The coefficients over one factor; C is the rest of the denominator.
    void factor(const work_group& g, const pf_factor_term& term, const factor_term& ft,
                const GiNaC::ex& C);
    /// The closing step: f(t) = the result.
    void inverse(const inverse_result& r, bool delays);

  private:
    void division(const work_group& g, const pf_result& pf);
    void simple_pole(const pf_factor_term& term, const GiNaC::ex& C);
    void repeated_pole(const pf_factor_term& term, const GiNaC::ex& C);
    void quadratic(const pf_factor_term& term, const factor_term& ft);
    void complete_square(const factor_term& ft, core::step& st);
    void numeric_factor(const pf_factor_term& term, const factor_term& ft);
};

/// The expansion as the course writes it: the polynomial part first (descending powers),
/// then each fraction in the order of the factors, a negative numerator as " - ".
core::math_line course_expansion(const pf_result& pf, const GiNaC::ex& s);
/// The pair re +- j im inline (core/prose.h), as people read it and typeset, with "s = "
/// in front when `with_s`.
std::string conjugate_pair_math(const GiNaC::ex& re, const GiNaC::ex& im, bool with_s);

/// Compute the answer for groups whose every branch question is decided.
inverse_result leaf_result(std::vector<work_group>& groups, const core::context& ctx,
                           const inverse_options& opt);

} // namespace sdomain::laplace::detail
