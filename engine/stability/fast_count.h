// Root counts of a numeric polynomial given by its integer coefficients, fast: the Routh
// array in 64-bit integer arithmetic (fraction-free rows, each divided by its positive
// content so that signs are kept and numbers stay small). A regular array (no zero in the
// first column) gives the right-half-plane count as its sign changes and no roots on the
// imaginary axis; anything else (a special case, an overflow) goes to the exact counter of
// root_count.h. The answer is always exact.
#pragma once

#include "stability/root_count.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sdomain::stability {

struct fast_counts {
    root_counts counts;
    bool regular = false; ///< decided by the integer Routh array (else by the exact counter)
    int sign_changes = 0; ///< in the first column, when regular
};

/// Counts of the polynomial with these coefficients (highest power first, leading one
/// non-zero). Throws std::invalid_argument for an empty or zero list.
fast_counts count_roots_fast(const std::vector<std::int64_t>& high_first);

/// Parse "1 8 28 56" or "1, 8, 28, 56" (integers, optional sign); false if it is not such
/// a list (then `error_column` is the 1-based column of the first bad character).
bool parse_coefficients(const std::string& text, std::vector<std::int64_t>& out, int& error_column);
bool parse_coefficients(const char* text, const char* end, std::vector<std::int64_t>& out, int& error_column);

} // namespace sdomain::stability
