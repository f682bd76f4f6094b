// A rational function of s with its denominator factored into irreducible factors:
// F(s) = N(s) / prod_i f_i(s)^m_i, every f_i monic in s, the f_i distinct.
//
// Over Q (the fast path) the factors are irreducible over Q and coprime to N. With
// parameters the factorisation is GiNaC's over Q[parameters]; the leading coefficients
// divided out are recorded as assumed non-zero.
#pragma once

#include "core/qpoly.h"

#include <ginac/ginac.h>

#include <utility>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::laplace {

/// An irreducible factor of the denominator, monic in s.
struct den_factor {
    std::vector<GiNaC::ex> coeffs; ///< lowest power first; coeffs.back() == 1
    int multiplicity = 1;

    int degree() const { return static_cast<int>(coeffs.size()) - 1; }
    GiNaC::ex expr(const GiNaC::ex& s) const;
};

struct factored_rational {
    std::vector<GiNaC::ex> num; ///< numerator, lowest power first (empty: F = 0)
    std::vector<den_factor> den;
    /// Every coefficient is a rational number (the fast path applies).
    bool rational = true;
    /// Expressions divided by (leading coefficients in the parameters), assumed non-zero.
    std::vector<GiNaC::ex> nonzero;

    int den_degree() const;
    GiNaC::ex num_expr(const GiNaC::ex& s) const;
    /// The denominator as a product of its factors (not expanded).
    GiNaC::ex den_expr(const GiNaC::ex& s) const;
    GiNaC::ex den_expanded(const GiNaC::ex& s) const;
};

/// Factor a rational expression in s (no exp(...) factors). Throws input_error when it
/// is not rational in s.
factored_rational factor_rational(const GiNaC::ex& F, const core::context& ctx);

/// p = content * prod f_i^m_i with f_i monic and irreducible over Q.
std::vector<std::pair<core::qpoly, int>> factor_over_q(const core::qpoly& p,
                                                       GiNaC::numeric& content);

} // namespace sdomain::laplace
