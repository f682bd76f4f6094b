// The Routh array of a polynomial in s whose coefficients are numbers or expressions in
// the parameters, in the textbook form (Ogata, Modern Control Engineering, §5-6; the
// course notes): rows s^n ... s^0, each new entry
//     b_j = (a_1 a_{2j} - a_0 a_{2j+1}) / a_1
// kept simplified (one normal() per entry), with the two special cases done exactly:
//   - a zero first element (the rest of the row not all zero, or a computed s^1 row of
//     one entry, as the course does for s^3 + 2s^2 + s + 2) is replaced by epsilon and
//     the array continued; each later first-column entry is judged by its leading term as
//     epsilon -> 0+;
//   - an all-zero row is replaced by the coefficients of dA/ds, where A(s) (the
//     auxiliary polynomial) is formed from the row above; its roots are the roots of the
//     polynomial that are symmetric about the origin. The polynomial's own second row all
//     zero (an even polynomial, also 2s^2 - 24 with its one-entry s^1 row) is such a row:
//     p is its own auxiliary polynomial.
// Where epsilon miscounts (roots on the imaginary axis that no zero row shows), the
// caller compares the sign changes with the exact counts (root_count.h) and says so.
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
    /// zero_first_element in a row of one entry (s^1): the row is all zero, so `auxiliary`
    /// (from the row above, e.g. 2s^2 + 2 for s^3 + 2s^2 + s + 2) and its roots are set too;
    /// epsilon continues the array, as the course does.
    bool whole_row = false;
    /// whole_row, and `auxiliary` divides the auxiliary polynomial of an earlier zero row:
    /// its roots are repeated roots of the polynomial (s^5 + s^4 + 2s^3 + 2s^2 + s + 1).
    bool repeats_earlier = false;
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
    bool truncated_by_total = false; ///< by the size of the whole array (else of one entry)
};

// The array's budgets are sizes, not times, so that the same input gives the same array on
// every machine (under load, sanitizers or in a batch). The size of an entry (entry_size)
// counts its expression nodes plus one per 64 bits of each number in it: normal() costs
// grow with both (a numeric array with epsilon has few nodes but huge rationals).

/// Largest entry before the array stops (see routh_table::truncated).
constexpr long max_entry_size = 20000;
/// Largest total size of the entries computed so far before the array stops: the epsilon
/// method can make every entry of a high-degree array grow (e.g. (s^3-3s+2)^30, which
/// stops at s^62) while each stays under max_entry_size.
constexpr long max_table_size = 120000;

struct routh_table_limits {
    long entry = max_entry_size;
    long table = max_table_size;
};

/// The size of e as the budgets count it; counting stops past `limit`.
long entry_size(const GiNaC::ex& e, long limit);

/// The array of p (degree >= 0, non-zero). Signs are decided with core::sign_of under the
/// context's assumptions; with !parametric_signs only the parameter-free entries are
/// (the caller decides the others, e.g. exactly over the cells of one parameter, and calls
/// update_signs).
routh_table build_routh_table(const core::poly& p, const core::context& ctx,
                              bool parametric_signs = true, const routh_table_limits& limits = {});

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
