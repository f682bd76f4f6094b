// Two parameters K1, K2: a cylindrical decomposition over K1 (DESIGN.md §6, "CAD-lite";
// Collins 1975, with the projection of McCallum for the bivariate case).
//
// Boundary curves: the irreducible factors f_i(K1, K2) of a0 * an * D_(n-1) * (the
// denominators), joined by the factors of the candidate conditions (coefficients, Hurwitz
// determinants, Routh first column) so that each candidate keeps one sign per cell.
// Critical K1 values: the real roots of lc_K2(f_i), disc_K2(f_i) and res_K2(f_i, f_j).
// Over each K1 interval the real K2-roots of the f_i are ordered the same way; a rational
// sample in each K1 interval and in each K2 gap between those roots gives one point per
// open two-dimensional cell, where stability is decided exactly (root_count.h) and every
// factor's sign is exact. (The curves themselves - a set of measure zero - are not
// classified cell by cell.)
#pragma once

#include "stability/algebraic.h"
#include "stability/root_count.h"

#include "core/poly.h"

#include <optional>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::stability {

struct two_parameter_cell {
    int k1_cell = 0;       ///< index of the K1 interval
    GiNaC::numeric k1, k2; ///< the sample
    bool allowed = true, stable = false;
    root_counts counts;
    std::vector<signed char> signs; ///< sign of each factor at the sample
    /// The K2 ends of the cell over its K1 interval: the `index`-th real root (in K2) of
    /// factor `factor`; factor -1 = unbounded.
    int below_factor = -1, below_index = 0, above_factor = -1, above_index = 0;
};

struct two_parameter_analysis {
    GiNaC::ex k1, k2;
    std::vector<GiNaC::ex> coeffs; ///< D * p, polynomials in K1, K2, highest power of s first
    GiNaC::ex denominator = 1;
    std::vector<GiNaC::ex> minors;          ///< Hurwitz D_1 ... (stops at an identically zero one)
    GiNaC::ex hurwitz = 1;                  ///< D_(n-1)
    std::vector<GiNaC::ex> factors;         ///< irreducible, primitive, in K1 and K2
    std::vector<real_number> k1_critical;   ///< increasing
    std::vector<GiNaC::numeric> k1_samples; ///< one per K1 interval (k1_critical.size() + 1)
    std::vector<two_parameter_cell> cells;
    bool always = false, never = false;
};

/// Size limits of the decomposition (beyond them: nullopt, and the caller falls back).
struct two_parameter_limits {
    int max_degree = 12; ///< beyond: the projection polynomials grow too large to be quick
    int max_parameter_degree = 16; ///< in K1 or K2 of any coefficient (fuzz: ris^65 took minutes)
    int max_factors = 40;
    int max_projection_degree = 400;
    long max_cells = 20000;
};

/// The decomposition, or nullopt when a coefficient is not rational in K1, K2 over Q or
/// a limit is exceeded. `candidates`: expressions whose factors join the boundary set.
std::optional<two_parameter_analysis>
analyze_two_parameters(const core::poly& p, const GiNaC::ex& k1, const GiNaC::ex& k2,
                       const core::context& ctx, const std::vector<GiNaC::ex>& candidates,
                       const two_parameter_limits& limits = {});

/// Irreducible factors over Q of a polynomial in the parameters: primitive (integer
/// coefficients, no content), each once, sign fixed by a positive leading coefficient;
/// with `mult` their multiplicities and `unit` the sign-carrying constant left over.
std::vector<GiNaC::ex> parameter_factors(const GiNaC::ex& e, const std::vector<GiNaC::ex>& params,
                                         std::vector<int>* mult = nullptr,
                                         GiNaC::numeric* unit = nullptr);

/// e is a polynomial in `params` with rational coefficients (no other symbols).
bool is_rational_polynomial(const GiNaC::ex& e, const std::vector<GiNaC::ex>& params);

} // namespace sdomain::stability
