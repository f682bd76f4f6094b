// The stable set of the parameters stated as conditions: a minimal exact conjunction
// chosen on the cells of a decomposition (one or two parameters), or, for more
// parameters, the Lienard-Chipart conditions (Gantmacher II, ch. XV §13) factored and
// pruned by exact implications.
#pragma once

#include "stability/conditions.h"
#include "stability/one_parameter.h"
#include "stability/two_parameter.h"

#include <string>
#include <vector>

namespace sdomain::stability {

struct condition_result {
    std::vector<condition> conditions;
    bool exact = true;                ///< the conjunction describes the stable set exactly
    bool minimal = true;              ///< no smaller conjunction of the candidates does
    std::string form = "conjunction"; ///< or "disjunction" (one Or(...) condition)
    /// When `conditions` bound a parameter by CRootOf(...): the same set as polynomial
    /// inequalities only (for tools that cannot evaluate CRootOf).
    std::vector<condition> polynomial_form;
    std::vector<std::string> reasoning; ///< for --steps: how the set was reduced
    /// When the set is empty (conditions == {False}): why, in words, e.g. "the Hurwitz
    /// determinant D_2 ... vanishes for every value of b0, b1, b3, ...".
    std::string empty_reason;
};

/// `first_column`: the epsilon-free sign expressions of the Routh first column (their
/// products are candidates too).
condition_result conditions_one_parameter(one_parameter_analysis& a,
                                          const std::vector<GiNaC::ex>& first_column);

/// `first_column`: the epsilon-free sign expressions of the Routh first column.
condition_result conditions_two_parameters(const two_parameter_analysis& a,
                                           const std::vector<GiNaC::ex>& first_column);

/// Any number of parameters: Lienard-Chipart on D*p (a0 of either sign), each condition
/// factored; factors of known sign under the assumptions dropped; conditions implied by
/// the others dropped. The set is empty (False, with empty_reason) when a Hurwitz
/// determinant vanishes identically, a condition fails under the assumptions, or the
/// conditions contradict each other by their signs alone. Describes the polynomials of
/// full degree (a0 != 0).
condition_result conditions_generic(const core::poly& p, const std::vector<GiNaC::ex>& params,
                                    const core::context& ctx);

} // namespace sdomain::stability
