// The Routh array of a polynomial in s whose coefficients are numbers or expressions in
// the parameters, in the textbook form (Ogata, Modern Control Engineering, §5-6; the
// course notes): rows s^n ... s^0, each new entry
//     b_j = (a_1 a_{2j} - a_0 a_{2j+1}) / a_1
// kept simplified (one normal() per entry), with the two special cases done exactly:
//   - a zero first element (the rest of the row not all zero, or no rest at s^1) is
//     replaced by epsilon and the array continued; each later first-column entry is
//     judged by its leading term as epsilon -> 0+;
//   - an all-zero row is replaced by the coefficients of dA/ds, where A(s) (the
//     auxiliary polynomial) is formed from the row above; its roots are the roots of the
//     polynomial that are symmetric about the origin.
// Both may occur several times in one array, also with parameters.
#pragma once

#include "core/poly.h"
#include "core/roots.h"
#include "core/sign.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::stability {

/// The symbol of the Routh epsilon, named "epsilon" (a user parameter may not use it).
const GiNaC::symbol& epsilon_symbol();

enum class row_kind {
    coefficients, ///< s^n and s^(n-1): the coefficients of the polynomial
    computed,     ///< from the two rows above
    epsilon,      ///< computed, with its zero first element replaced by epsilon
    derivative    ///< an all-zero row replaced by the coefficients of dA/ds
};

struct routh_row {
    int power = 0;
    row_kind kind = row_kind::computed;
    std::vector<GiNaC::ex> entries;  ///< as used to continue the array
    std::vector<GiNaC::ex> computed; ///< as computed, when they were replaced
    std::vector<std::string> names;  ///< textbook names: a0 a2 ..., a1 a3 ..., b1 b2 ...
};

enum class special_kind { zero_first_element, zero_row };

struct special_case {
    int power = 0; ///< the row where it happened
    special_kind kind = special_kind::zero_first_element;
    // zero_row:
    GiNaC::ex auxiliary = 0;            ///< A(s) from the row above
    GiNaC::ex auxiliary_derivative = 0; ///< dA/ds
    core::root_set auxiliary_roots;     ///< its roots (symmetric about the origin)
    bool auxiliary_solved = false;
    // zero_first_element: the first-column signs just above and just below epsilon
    // (as epsilon -> 0+); +1, -1, or 0 when the parameters leave it open.
    int sign_above = 0, sign_below = 0;
};

/// One entry of the first column with its behaviour as epsilon -> 0+.
struct first_column_entry {
    int power = 0;
    GiNaC::ex value;       ///< the entry as in the array (may contain epsilon)
    GiNaC::ex limit;       ///< its leading term in epsilon (== value when epsilon-free)
    GiNaC::ex sign_expr;   ///< epsilon-free, with the sign of the entry as epsilon -> 0+
    int epsilon_order = 0; ///< the power of epsilon in `limit`
    core::sign sign = core::sign::unknown; ///< decided under the assumptions
};

struct routh_table {
    core::poly p;                ///< the polynomial of the array (in the context's s)
    std::vector<routh_row> rows; ///< s^n first
    std::vector<special_case> special;
    std::vector<first_column_entry> first_column;
    /// Sign changes in the first column, when every sign is known.
    std::optional<int> sign_changes;
    bool uses_epsilon = false;
    /// The array stopped early because its entries grew too large (the epsilon method can
    /// make them explode); `rows` ends at row s^truncated_at.
    bool truncated = false;
    int truncated_at = 0;
    bool truncated_by_time = false; ///< by the time budget (else by the size of an entry)
};

/// Largest entry (in expression nodes) before the array stops (see routh_table::truncated).
constexpr long max_entry_size = 20000;
/// Time after which an array still being computed stops (see routh_table::truncated): the
/// epsilon method can make the entries of a high-degree array explode (e.g. (s^3-3s+2)^30).
constexpr double table_time_budget_ms = 4000;

/// The array of p (degree >= 0, non-zero). Signs are decided with core::sign_of under the
/// context's assumptions; with !parametric_signs only the parameter-free entries are
/// (the caller decides the others, e.g. exactly over the cells of one parameter, and calls
/// update_signs).
routh_table build_routh_table(const core::poly& p, const core::context& ctx,
                              bool parametric_signs = true);

/// Recompute the sign changes and the signs around each epsilon from first_column[].sign.
void update_signs(routh_table& t);

/// The textbook name of entry j (0-based) of row `row_index` (0 = s^n): a0 a2 ...,
/// a1 a3 ..., b1 b2 ..., c1 ...
std::string routh_entry_name(int row_index, int j);

/// An entry as printed: with epsilon it is expanded (-3 - 2/epsilon, as the course writes
/// it) rather than one fraction; otherwise as computed.
GiNaC::ex shown_entry(const GiNaC::ex& e);

/// The leading term of e (rational in epsilon) as epsilon -> 0+: e ~ coeff * epsilon^order.
void epsilon_limit(const GiNaC::ex& e, GiNaC::ex& coeff, int& order);

} // namespace sdomain::stability
