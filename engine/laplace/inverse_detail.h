// Private to engine/laplace: the pieces of the inverse transform shared between the
// driver (inverse.cpp: delays, cases) and the per-factor work (inverse_terms.cpp).
#pragma once

#include "laplace/inverse.h"
#include "laplace/partial_fractions.h"
#include "laplace/rational_factor.h"

#include <vector>

namespace sdomain::laplace::detail {

/// GiNaC::factor where it applies (polynomials over Q in the parameters); the polynomial
/// itself where it does not (coefficients such as pi or sqrt(2)).
GiNaC::ex factor_or_self(const GiNaC::ex& e);

/// The sign of an expression under the assumptions, with the part that decides it:
/// e = mu * E * (factors of known sign) * (even powers assumed non-zero).
struct sign_decision {
    int sign = 2;          ///< -1, 0, 1, or 2 when undecided
    GiNaC::ex reduced = 1; ///< E: the product of the odd factors of unknown sign
    int mu = 1;
    std::vector<GiNaC::ex> nonzero; ///< even-power factors of unknown sign (assumed != 0)
};
sign_decision decide_sign(const GiNaC::ex& e, const core::context& ctx);
bool known_zero_reduced(const GiNaC::ex& e, const core::context& ctx);
bool known_nonzero_reduced(const GiNaC::ex& e, const core::context& ctx);

/// A delay group of F: exp(-T*s) * R(s), R factored.
struct work_group {
    GiNaC::ex T;
    GiNaC::ex R;
    factored_rational fr;
};

/// Compute the answer for groups whose every branch question is decided.
inverse_result leaf_result(std::vector<work_group>& groups, const core::context& ctx,
                           const inverse_options& opt);

} // namespace sdomain::laplace::detail
