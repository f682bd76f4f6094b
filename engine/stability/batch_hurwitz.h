// Vectorised exact stability of many numeric polynomials (one per row of a row-major
// matrix of doubles or 64-bit integers, highest power first): is every root in Re s < 0,
// and the counts (right half-plane, imaginary axis, left half-plane). Answers are EXACT.
//
//   1. A floating-point filter: the Routh array in double, each entry with a running
//      a-priori bound on its error (forward error analysis, as the static and semi-static
//      filters of Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
//      Geometric Predicates", 1997, and Brönnimann, Burnikel, Pion, "Interval arithmetic
//      yields efficient dynamic filters for computational geometry", 2001). When every
//      first-column entry is larger in magnitude than its bound, the signs of the exact
//      array are known: the array is regular, there is no root on the imaginary axis and
//      the right-half-plane count is the number of sign changes (exact).
//      A double is an exact dyadic rational, so the filter decides about the polynomial
//      with exactly the given coefficients; integers below 2^53 are exact doubles.
//   2. Otherwise (an entry too small to trust, a zero in the first column, a row of zeros:
//      roots on the imaginary axis, huge integers) the exact pass decides. Integer rows
//      (and float rows holding integers): int64 Routh arrays of p, of its reversal, of
//      p(s)(s+1) and of its reversal, where a row of zeros with an auxiliary polynomial
//      of degree 2 or 4 is counted exactly by the signs of its coefficients; what is left,
//      and every other row (the doubles converted to their exact rational values), goes
//      to the exact counter (count_roots_fast / count_roots of root_count.h).
// The filter (hurwitz_filter) is plain double arithmetic: it touches no GiNaC object,
// allocates once per call, and may run without the engine lock. The exact pass touches
// GiNaC (the Python module takes the engine lock for it).
//
// Leading zeros in a row are a lower degree (as count_roots_fast and numpy.roots read
// them: "0 1 3 2" is s^2 + 3s + 2); a row of zeros has no root counts (status zero).
// NaN and infinity have no meaning as coefficients (status not_finite).
#pragma once

#include "stability/root_count.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace sdomain::stability {

/// Largest degree the batch accepts (as the CLI's `hurwitz`).
constexpr int batch_max_degree = 100;

/// How the filter left a row.
enum class filter_status : std::uint8_t {
    certified = 0,  ///< decided in floating point: counts written
    exact = 1,      ///< needs the exact counter
    not_finite = 2, ///< a NaN or an infinity among the coefficients
    zero = 3,       ///< the zero polynomial
};

/// Caller-owned output arrays of `rows` entries each; a null pointer is not written.
struct batch_output {
    std::uint8_t* stable = nullptr; ///< 1 when every root has Re s < 0
    std::int32_t* rhp = nullptr;
    std::int32_t* jw = nullptr; ///< roots on the imaginary axis, the origin included
    std::int32_t* lhp = nullptr;
    std::int32_t* origin = nullptr; ///< roots at s = 0
};

struct batch_report {
    std::size_t rows = 0;
    std::size_t certified = 0; ///< decided by the floating-point filter
    std::size_t exact = 0;     ///< decided by the exact counter
};

/// Pass 1, the filter: writes status[i] for every row and, for the certified ones, the
/// outputs (jw = origin = 0). No GiNaC, thread-safe. cols >= 1.
void hurwitz_filter(const double* coeffs, std::size_t rows, std::size_t cols, filter_status* status,
                    const batch_output& out);
void hurwitz_filter(const std::int64_t* coeffs, std::size_t rows, std::size_t cols,
                    filter_status* status, const batch_output& out);

/// Pass 2, one row exactly (GiNaC). Leading zeros are dropped; throws sdomain::input_error
/// for the zero polynomial and for a coefficient that is not finite.
root_counts exact_row_counts(const double* row, std::size_t cols);
root_counts exact_row_counts(const std::int64_t* row, std::size_t cols);

/// Pass 2 over every row the filter left `exact` (GiNaC): writes their outputs and
/// returns how many there were.
std::size_t hurwitz_exact_pass(const double* coeffs, std::size_t rows, std::size_t cols,
                               const filter_status* status, const batch_output& out);
std::size_t hurwitz_exact_pass(const std::int64_t* coeffs, std::size_t rows, std::size_t cols,
                               const filter_status* status, const batch_output& out);

/// Throws sdomain::input_error naming the first row (0-based) whose status is not_finite or
/// zero ("row 3: the zero polynomial has no root counts").
void check_filter_status(const filter_status* status, std::size_t rows);

/// Throws sdomain::input_error when cols is 0, sdomain::unsupported_error when the degree
/// cols - 1 is over batch_max_degree.
void check_batch_shape(std::size_t cols);

/// Writes the counts of one row into the outputs at index i.
void write_counts(const batch_output& out, std::size_t i, const root_counts& c);

/// Both passes, after check_batch_shape; then check_filter_status's error (nothing is
/// guaranteed about the outputs when it throws).
batch_report hurwitz_batch(const double* coeffs, std::size_t rows, std::size_t cols,
                           const batch_output& out);
batch_report hurwitz_batch(const std::int64_t* coeffs, std::size_t rows, std::size_t cols,
                           const batch_output& out);

} // namespace sdomain::stability
