// Stability conditions on the parameters: inequalities written the way people read them
// ("K > 0", "K2 < 2*K1 + 2"), and the choice of a minimal conjunction.
//
// The choice is a set cover over sign-invariant cells (one_parameter.h, two_parameter.h):
// an atom (an inequality) qualifies when it holds on every stable cell; a conjunction of
// qualifying atoms is exact when every unstable cell violates one of them. The cheapest
// smallest such set is found by branch and bound.
#pragma once

#include "core/context.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::stability {

struct condition {
    GiNaC::ex lhs, rhs;    ///< lhs REL rhs as printed (rhs exact unless !rhs_exact)
    bool rhs_exact = true; ///< false: rhs is a CRootOf, given by rhs_value (and the text)
    double rhs_value = 0;
    core::relation rel = core::relation::gt;
    std::string text; ///< SymPy-readable, e.g. "K2 < 2*K1 + 2"
    std::string latex;
};

const char* relation_text(core::relation r);

/// A polynomial in `var` printed in descending powers (SymPy-readable / LaTeX), whatever
/// the variable's name (the core printer orders by s only).
std::string polynomial_text(const GiNaC::ex& p, const GiNaC::ex& var);
std::string polynomial_latex(const GiNaC::ex& p, const GiNaC::ex& var);

/// A product of polynomials in `var`, each factor printed by polynomial_text: (K - 1)*(K - 3).
std::string product_text(const std::vector<GiNaC::ex>& factors, const GiNaC::ex& var,
                         bool latex = false);

/// f REL 0 for a polynomial f in the parameters, normalised: integer coefficients without
/// content, solved for the last parameter (natural order) that f contains linearly with
/// a constant coefficient, else with a positive leading coefficient.
condition polynomial_condition(const GiNaC::ex& f, core::relation rel,
                               const std::vector<GiNaC::ex>& params);
/// param REL value (value exact when `exact`, else given by `approx`; text/latex given).
condition bound_condition(const GiNaC::ex& param, core::relation rel, const GiNaC::ex& value,
                          bool exact, double approx, const std::string& value_text,
                          const std::string& value_latex);

/// Does c hold at the point (parameters -> numbers)? Evaluated in floating point, for
/// checks (tests, --verify) away from the boundary; the disjunction form is not handled.
bool holds_at(const condition& c, const GiNaC::exmap& point);
/// A condition that is never true ("False").
condition false_condition();
/// `lhs REL 0` as printed (text and LaTeX), lhs kept as it is (a ratio, a product).
condition expression_condition(const GiNaC::ex& lhs, core::relation rel);

/// Flip a relation for multiplication by a negative number.
core::relation flipped(core::relation r);
bool holds(int sign, core::relation r);

struct cover {
    bool found = false;
    bool minimal = true; ///< the search finished (otherwise: exact, maybe not smallest)
    std::vector<int> chosen;
};

/// truth[a][e]: atom a holds on element e. Elements with !care[e] are ignored. The chosen
/// atoms hold on every stable element and each unstable element violates one of them;
/// fewest atoms first, then the least total cost.
cover minimal_cover(const std::vector<std::vector<char>>& truth, const std::vector<char>& stable,
                    const std::vector<char>& care, const std::vector<int>& cost,
                    long node_budget = 2000000);

} // namespace sdomain::stability
