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

/// Compute the answer for groups whose every branch question is decided.
inverse_result leaf_result(std::vector<work_group>& groups, const core::context& ctx,
                           const inverse_options& opt);

} // namespace sdomain::laplace::detail
