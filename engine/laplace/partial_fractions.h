// Partial fractions of a factored rational function over its irreducible factors:
//   F(s) = Q(s) + sum_i sum_{j=1..m_i} R_ij(s) / f_i(s)^j,   deg R_ij < deg f_i.
//
// Residues come from expansions, never from repeated differentiation (DESIGN.md §6):
// for a linear factor (s - r)^m the Laurent coefficients are the Taylor coefficients of
// N(s)/C(s) at r, C = D/(s - r)^m (truncated power-series division); for a factor f of
// degree >= 2, the numerators are the f-adic digits of P = N * C^(-1) mod f^m, the inverse
// by the extended Euclidean algorithm in Q[s] (Knuth, TAOCP 2, 4.6.1; von zur Gathen &
// Gerhard, Modern Computer Algebra, 5.11 on partial fractions).
#pragma once

#include "laplace/rational_factor.h"

#include <ginac/ginac.h>

#include <vector>

namespace sdomain::laplace {

struct pf_factor_term {
    den_factor factor;
    /// numerators[j-1] is the numerator over f^j (coefficients lowest first, degree <
    /// deg f; empty for 0), j = 1..multiplicity.
    std::vector<std::vector<GiNaC::ex>> numerators;
};

struct pf_result {
    std::vector<GiNaC::ex> polynomial; ///< the polynomial part Q(s), lowest power first
    std::vector<pf_factor_term> terms;
};

/// Throws std::domain_error when two factors are not coprime (cannot happen over Q; with
/// parameters the caller has split the coincident cases off).
pf_result partial_fractions(const factored_rational& F);

/// The numerator over f^j as an expression in s.
GiNaC::ex numerator_expr(const std::vector<GiNaC::ex>& c, const GiNaC::ex& s);
/// Q(s) + sum R_ij/f_i^j as an expression (each fraction kept as it is).
GiNaC::ex pf_expr(const pf_result& pf, const GiNaC::ex& s);

} // namespace sdomain::laplace
