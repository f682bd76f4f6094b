#include "stability/batch_hurwitz.h"

#include "core/errors.h"
#include "core/qpoly.h"
#include "stability/fast_count.h"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstring>
#include <numeric>
#include <string>

namespace sdomain::stability {

namespace {

// The error analysis (every quantity is a double). u is the unit roundoff: 2^-53 when
// rounding to nearest; the constants below are for u = 2^-52, so that the bounds also
// hold in any directed rounding mode a caller may have set (and, with eta, under
// flush-to-zero), at the price of a bound twice as wide.
//
// Rows of the array are kept as POSITIVE multiples of the textbook rows, without division:
// from rows a (k-2) and b (k-1) the next row is
//     c_j = s * (b_0 a_{j+1} - a_0 b_{j+1}),   s = sign(b_0) 2^-e, e the exponent of b_0.
// If a = alpha A and b = beta B (A, B textbook, alpha, beta > 0) then c = s alpha beta B_0 C
// with C textbook, and s B_0 > 0 once the sign of b_0 is certified: the signs are the
// textbook's and |c| stays near the textbook size (s b_0 in [1, 2)). Multiplying by s is
// exact (a power of two), so s is a constant of the analysis.
//
// Each row r carries one bound E_r >= |x - X| for all its entries x (X the exact value of
// the same multiple of the textbook entry; the inputs are exact: E = 0) and the largest
// magnitude M_r of its entries after the first (x_1, x_2, ...: the a', b' below). For
// c = s (P1 - P2), P1 = b0 a', P2 = a0 b', computed as fl(fl(P1) - fl(P2)):
//     |fl(fl(P1) - fl(P2)) - (P1 - P2)| <= gamma_2 (|P1| + |P2|)        (the rounding)
//     |b0 a' - B0 A'| <= |b0| E_a + E_b (M_a + E_a), the same for a0 b'  (the operands' errors)
// so, one bound for the whole row c:
//     E_c = |s| [gamma_2 (|b0| M_a + |a0| M_b) + |b0| E_a + E_b (M_a + E_a)
//                + |a0| E'_b + E_a (M_b + E'_b)],
// with E'_b = 0 when row b has a single entry (its b' are the padding zeros, exact) and
// E_b otherwise.
// (One bound per row instead of one per entry: a few times looser, four times fewer
// operations per entry.) The bound itself is computed in floating point: every term is
// non-negative, so the computed value is at least (1 - u)^20 times the exact one; kappa =
// 1 + 2^-45 covers that. Underflow is the only other rounding: each underflowing operation
// errs by at most 2^-1074 absolute (2^-1022 flushed to zero); eta_b = 2^-1000 added inside the
// bracket and eta = 2^-500 after it cover them (eta also keeps the bounds away from subnormal
// numbers, which are slow). Overflow gives infinities or NaNs, and a comparison |x| > E with either
// is false: the row goes to the exact counter.
//
// A first-column entry with |x| > e_x has the sign of X and X != 0; all n + 1 of them so
// certify a regular array (Routh: no root on the imaginary axis, the sign changes are
// the roots in the right half-plane).
constexpr double u = 0x1p-52;                  // 2^-53 rounding to nearest, 2^-52 in any mode
constexpr double gamma2 = 2 * u * (1 + 4 * u); // >= gamma_2 = 2u / (1 - 2u)
constexpr double kappa = 1 + 0x1p-45;
constexpr double eta = 0x1p-500;
constexpr double eta_b = 0x1p-1000;
// Each row is first scaled by a power of two (exact) so that its largest coefficient is
// in [1, 2); a non-zero coefficient then below 2^-900 (a ratio of coefficients beyond
// 2^900, or one that underflowed in the scaling) goes to the exact counter instead.
constexpr double tiny_input = 0x1p-900;
constexpr double int_exact = 0x1p53; // integers up to 2^53 are exact doubles

constexpr int lanes = 8; // polynomials filtered side by side (the inner loops run over them)

// Lane flags of the load: why a row is not for the filter.
constexpr std::int64_t flag_not_finite = 1, flag_lead_zero = 2, flag_exact = 4;
// Internal status of a row with leading zeros: filtered again at its lower degree.
constexpr auto status_lead_zero = static_cast<filter_status>(255);

// sign(x) 2^-e with e the (clamped) exponent of x: |x| times it is in [1, 2) for normal x.
inline double inverse_power_of_two(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    std::uint64_t e = (b >> 52) & 0x7ff;
    e = e < 1 ? 1 : e > 2045 ? 2045 : e;
    std::uint64_t r = (b & 0x8000000000000000ull) | ((2046 - e) << 52);
    double y;
    std::memcpy(&y, &r, sizeof y);
    return y;
}

// max(m, |x|) without the library call of std::fmax (its NaN rule costs a call). A NaN
// can only come from an infinity (finite +, -, * never give one), and an infinity is kept.
inline double max_abs(double m, double x) {
    const double a = std::fabs(x);
    return a > m ? a : m;
}

inline double to_double(double x, std::int64_t& flags) {
    if (!(std::fabs(x) <= DBL_MAX)) flags |= flag_not_finite;
    return x;
}
inline double to_double(std::int64_t x, std::int64_t& flags) {
    if (x > static_cast<std::int64_t>(int_exact) || x < -static_cast<std::int64_t>(int_exact))
        flags |= flag_exact;
    return static_cast<double>(x);
}

// Doubles in the workspace of filter_block for degree n: the coefficients, then three
// rolling rows of the array, each (n/2 + 2) x L (room for a zero after the last entry).
std::size_t workspace_size(int n, int L) {
    return static_cast<std::size_t>((n + 1) + 3 * (n / 2 + 2)) * L;
}

// Loads L rows (row l at base + l * stride), scales each by a power of two (exact: its
// largest coefficient in [1, 2)), and lays out the first two Routh rows (the even and the
// odd coefficients) in r0 and r1, zero-padded, with the largest magnitudes m0 and m1 of
// their entries after the first.
// Returns the lane flags in `flags`.
template <int L, class T>
void load_rows(const T* base, std::size_t stride, int n, double* coef, double* r0, double* r1,
               double* m0, double* m1, std::int64_t* flags) {
    double big[L];
    for (int l = 0; l < L; ++l) {
        flags[l] = 0;
        big[l] = 0;
    }
    for (int l = 0; l < L; ++l) {
        const T* row = base + l * stride;
        for (int j = 0; j <= n; ++j) {
            double x = to_double(row[j], flags[l]);
            coef[j * L + l] = x;
            big[l] = max_abs(big[l], x);
        }
        if (row[0] == 0) flags[l] |= flag_lead_zero;
    }
    double scale[L];
    for (int l = 0; l < L; ++l) {
        scale[l] = std::fabs(inverse_power_of_two(big[l]));
        m0[l] = m1[l] = 0;
    }
    // zero after the last entries: reads past a row's end find 0
    const int W = n / 2 + 2;
    for (int i = (n / 2 + 1) * L; i < W * L; ++i) r0[i] = 0;
    for (int i = ((n + 1) / 2) * L; i < W * L; ++i) r1[i] = 0;
    for (int j = 0; j <= n; ++j) {
        double* dst = (j % 2 == 0 ? r0 : r1) + (j / 2) * L;
        double* m = j % 2 == 0 ? m0 : m1;
        for (int l = 0; l < L; ++l) {
            double x = coef[j * L + l], y = x * scale[l];
            if (x != 0 && std::fabs(y) < tiny_input) flags[l] |= flag_exact;
            dst[l] = y;
            if (j >= 2) m[l] = max_abs(m[l], y); // the entries after the first
        }
    }
}

// The filter on L rows of degree n (leading coefficients non-zero unless flagged): the
// status of each lane and, when certified, its sign changes (the right-half-plane count).
template <int L, class T>
void filter_block(const T* base, std::size_t stride, int n, double* work, filter_status* status,
                  int* changes_out) {
    const int W = n / 2 + 2;
    double* coef = work;
    double* val[3] = {coef + (n + 1) * L, coef + (n + 1 + W) * L, coef + (n + 1 + 2 * W) * L};
    // per lane: the bound E and the largest magnitude M of the last three rows
    double bound[3][L], mag[3][L];
    std::int64_t flags[L], ok[L], changes[L];
    load_rows<L>(base, stride, n, coef, val[0], val[1], mag[0], mag[1], flags);
    for (int l = 0; l < L; ++l) {
        ok[l] = 1;
        changes[l] = 0;
        bound[0][l] = bound[1][l] = 0;
    }
    if (n >= 1)
        for (int l = 0; l < L; ++l) {
            ok[l] &= val[1][l] != 0;
            changes[l] += std::signbit(val[0][l]) != std::signbit(val[1][l]);
        }
    for (int k = 2; k <= n; ++k) {
        const int ia = (k - 2) % 3, ib = (k - 1) % 3, ic = k % 3;
        const double* __restrict av = val[ia];
        const double* __restrict bv = val[ib];
        double* __restrict cv = val[ic];
        const int len = (n - k) / 2 + 1;
        const bool b_single = (n - k + 1) / 2 + 1 == 1; // row b's b' are the exact padding
        // per lane: the pivots, the exact scale s, and the row's bound (see the analysis)
        double b0[L], a0[L], s[L], m[L];
        std::uint64_t bits[L];
        std::memcpy(b0, bv, sizeof b0);
        std::memcpy(a0, av, sizeof a0);
        std::memcpy(bits, b0, sizeof bits);
        // s = sign(b0) 2^-e: exponent field 2046 - e. Unclamped: a pivot this is wrong for
        // (zero, subnormal, >= 2^1022, not finite) is never certified (|b0| > E >= eta, or
        // a subnormal input went to the exact counter), and the lane is dropped anyway.
        for (int l = 0; l < L; ++l)
            bits[l] = (bits[l] & 0x8000000000000000ull) |
                      (0x7fe0000000000000ull - (bits[l] & 0x7ff0000000000000ull));
        std::memcpy(s, bits, sizeof s);
        for (int l = 0; l < L; ++l) {
            const double pb = std::fabs(b0[l]), pa = std::fabs(a0[l]);
            const double ea = bound[ia][l], eb = bound[ib][l], ma = mag[ia][l], mb = mag[ib][l];
            const double eb1 = b_single ? 0 : eb;
            const double bracket = gamma2 * (pb * ma + pa * mb) + pb * ea + eb * (ma + ea) +
                                   pa * eb1 + ea * (mb + eb1) + eta_b;
            bound[ic][l] = std::fabs(s[l]) * kappa * bracket + eta;
            m[l] = 0;
        }
        for (int j = 0; j < len; ++j) {
            const double* __restrict a1 = av + (j + 1) * L;
            const double* __restrict b1 = bv + (j + 1) * L;
            double* __restrict c = cv + j * L;
            for (int l = 0; l < L; ++l) c[l] = (b0[l] * a1[l] - a0[l] * b1[l]) * s[l];
            if (j > 0) // the magnitude of the entries after the first
                for (int l = 0; l < L; ++l) m[l] = max_abs(m[l], c[l]);
        }
        for (int l = 0; l < L; ++l) {
            cv[len * L + l] = 0; // the padding
            mag[ic][l] = m[l];
            ok[l] &= std::fabs(cv[l]) > bound[ic][l];
            changes[l] += std::signbit(cv[l]) != std::signbit(b0[l]);
        }
    }
    for (int l = 0; l < L; ++l) {
        changes_out[l] = static_cast<int>(changes[l]);
        status[l] = flags[l] & flag_not_finite  ? filter_status::not_finite
                    : flags[l] & flag_lead_zero ? status_lead_zero
                    : flags[l] & flag_exact     ? filter_status::exact
                    : ok[l]                     ? filter_status::certified
                                                : filter_status::exact;
    }
}

void emit_certified(const batch_output& out, std::size_t i, int degree, int changes) {
    if (out.stable) out.stable[i] = changes == 0;
    if (out.rhp) out.rhp[i] = changes;
    if (out.lhp) out.lhp[i] = degree - changes;
    if (out.jw) out.jw[i] = 0;
    if (out.origin) out.origin[i] = 0;
}

template <class T>
void filter_all(const T* c, std::size_t rows, std::size_t cols, filter_status* status,
                const batch_output& out) {
    const int n = static_cast<int>(cols) - 1;
    std::vector<double> work(workspace_size(n, lanes));
    int changes[lanes];
    std::size_t i = 0;
    bool lead_zeros = false;
    auto emit = [&](std::size_t row, int count, int degree) {
        for (int l = 0; l < count; ++l) {
            if (status[row + l] == filter_status::certified)
                emit_certified(out, row + l, degree, changes[l]);
            lead_zeros = lead_zeros || status[row + l] == status_lead_zero;
        }
    };
    for (; i + lanes <= rows; i += lanes) {
        filter_block<lanes>(c + i * cols, cols, n, work.data(), status + i, changes);
        emit(i, lanes, n);
    }
    for (; i < rows; ++i) {
        filter_block<1>(c + i * cols, cols, n, work.data(), status + i, changes);
        emit(i, 1, n);
    }
    if (!lead_zeros) return;
    // rows with leading zeros: the same filter at their own, lower degree
    for (i = 0; i < rows; ++i) {
        if (status[i] != status_lead_zero) continue;
        const T* row = c + i * cols;
        std::size_t z = 0;
        while (z < cols && row[z] == 0) ++z;
        if (z == cols) {
            status[i] = filter_status::zero;
            continue;
        }
        int degree = n - static_cast<int>(z);
        filter_block<1>(row + z, cols, degree, work.data(), status + i, changes);
        if (status[i] == filter_status::certified) emit_certified(out, i, degree, changes[0]);
    }
}

// The exact rational value of a finite double: m 2^e with m a 53-bit integer.
GiNaC::numeric exact_value(double x) {
    int e;
    double m = std::frexp(x, &e);
    auto mi = static_cast<long>(std::ldexp(m, 53));
    GiNaC::numeric r(mi), two(2);
    e -= 53;
    return e >= 0 ? r * two.power(e) : r / two.power(-e);
}

// The Routh array of integer coefficients (highest first, p[0] != 0 and p(0) != 0) in
// int64, fraction-free: each row sign(b0) (b0 a_{j+1} - a0 b_{j+1}), a positive multiple
// of the textbook row (divided by its content when large), as count_roots_fast. It ends
// regular (the sign changes are the right-half-plane roots), at a row of zeros (the row
// above it is the auxiliary polynomial), or undecided (a zero first entry in a non-zero
// row, an overflow).
struct integer_routh {
    enum { regular, zero_row, undecided } kind = undecided;
    int changes = 0;               ///< sign changes in the first column above the end
    int zero_row_index = 0;        ///< the row of zeros, k
    std::vector<std::int64_t> aux; ///< row k - 1: A(s) = sum aux[j] s^(n-k+1-2j)
};

integer_routh run_integer_routh(const std::vector<std::int64_t>& p) {
    using i64 = std::int64_t;
    integer_routh r;
    const int n = static_cast<int>(p.size()) - 1;
    std::vector<i64> a, b, c;
    for (int i = 0; i <= n; i += 2) a.push_back(p[i]);
    for (int i = 1; i <= n; i += 2) b.push_back(p[i]);
    int last = p[0] > 0 ? 1 : -1;
    if (n == 0) {
        r.kind = integer_routh::regular;
        return r;
    }
    for (int row = 1;; ++row) { // b is row `row`, a the row above
        bool zero = true;
        for (i64 v : b) zero = zero && v == 0;
        if (zero) {
            r.kind = integer_routh::zero_row;
            r.zero_row_index = row;
            r.aux = a;
            return r;
        }
        if (b[0] == 0) return r; // undecided
        const int sg = b[0] > 0 ? 1 : -1;
        r.changes += sg != last;
        last = sg;
        if (row == n) {
            r.kind = integer_routh::regular;
            return r;
        }
        c.assign(a.size() - 1, 0);
        i64 big = 0;
        for (std::size_t j = 0; j + 1 < a.size(); ++j) {
            i64 bj = j + 1 < b.size() ? b[j + 1] : 0, x, y, v;
            if (__builtin_mul_overflow(b[0], a[j + 1], &x) ||
                __builtin_mul_overflow(a[0], bj, &y) || __builtin_sub_overflow(x, y, &v) ||
                v == INT64_MIN)
                return r; // undecided: the exact counter
            c[j] = sg > 0 ? v : -v;
            big = std::max(big, v < 0 ? -v : v);
        }
        // keep the numbers small with positive divisors only (the signs stay): the pivot
        // two rows up, |a0|, when it divides the row (it does in exact arithmetic, as in
        // Bareiss' elimination; checked, not assumed), else the row's content when large
        if (a[0] == INT64_MIN) return r; // |a0| is no i64: undecided here
        const i64 pa = a[0] < 0 ? -a[0] : a[0];
        bool divides = pa > 1;
        for (std::size_t j = 0; divides && j < c.size(); ++j) divides = c[j] % pa == 0;
        if (divides) {
            for (i64& v : c) v /= pa;
        } else if (big > (i64(1) << 24)) {
            i64 g = 0;
            for (i64 v : c) g = std::gcd(g, v < 0 ? -v : v);
            if (g > 1)
                for (i64& v : c) v /= g;
        }
        a.swap(b);
        b.swap(c);
    }
}

// Negative real roots (with multiplicity) of h(u) = sum h[j] u^(m-j), m = 1 or 2, h(0) !=
// 0, by the signs of its coefficients and discriminant; -1 when not decided here.
int negative_roots(const std::vector<std::int64_t>& h) {
    auto sgn = [](std::int64_t v) { return v > 0 ? 1 : v < 0 ? -1 : 0; };
    if (h.size() == 2) return sgn(h[0]) == sgn(h[1]) ? 1 : 0; // the root -h1/h0
    if (h.size() != 3) return -1;
    const std::int64_t lim = std::int64_t(1) << 61;
    for (auto v : h)
        if (v >= lim || v <= -lim) return -1;
    const __int128 disc = __int128(h[1]) * h[1] - 4 * __int128(h[0]) * h[2];
    if (disc < 0) return 0;                // a complex pair u: no root on the axis
    if (sgn(h[0]) != sgn(h[2])) return 1;  // real roots of opposite signs
    return sgn(h[0]) == sgn(h[1]) ? 2 : 0; // same sign, that of the sum -h1/h0
}

// Counts from an integer Routh array that ended regular or at a row of zeros whose
// auxiliary polynomial A(s) = h(s^2) has degree 2 or 4 (the case of the random rows with
// roots on the axis); false otherwise. With a row of zeros at row k, every row above is
// A times the row of q = p / A (the Routh steps are Euclid's on the even and odd parts),
// so the sign changes above it are q's right-half-plane roots (and q has none on the
// axis); A's roots are +-sqrt(u) for the roots u of h: a pair on the axis for each u < 0,
// one in each half-plane for every other u.
bool counts_from_routh(const integer_routh& r, int n, root_counts& out) {
    out = root_counts{};
    if (r.kind == integer_routh::regular) {
        out.rhp = r.changes;
        out.lhp = n - r.changes;
        return true;
    }
    if (r.kind != integer_routh::zero_row) return false;
    const int d = n - r.zero_row_index + 1; // degree of A
    if (d % 2 != 0 || r.aux.size() != static_cast<std::size_t>(d / 2 + 1) || r.aux.back() == 0)
        return false;
    const int neg = negative_roots(r.aux);
    if (neg < 0) return false;
    const int m = d / 2, q_degree = n - d;
    out.rhp = r.changes + (m - neg);
    out.lhp = (q_degree - r.changes) + (m - neg);
    out.jw = 2 * neg;
    return true;
}

// Exact counts of integer coefficients. Roots at the origin are split off; then the int64
// Routh arrays of p, of its reversal s^n p(1/s) (roots 1/r: the same half-planes and
// axis), of p(s) (s + 1) and of its reversal (less the root at -1) are tried in turn: a
// zero in the first column of one is, in random data, a coincidence of the coefficients
// the others do not share. A regular array decides, and so does a row of zeros whose
// auxiliary polynomial has degree 2 or 4; anything else goes to the exact counter
// (count_roots_fast, then root_count.h).
root_counts integer_counts(const std::vector<std::int64_t>& c) {
    std::size_t first = 0, end = c.size();
    while (first < end && c[first] == 0) ++first;
    int origin = 0;
    while (end > first + 1 && c[end - 1] == 0) --end, ++origin;
    std::vector<std::int64_t> p(c.begin() + first, c.begin() + end);
    const int n = static_cast<int>(p.size()) - 1;
    std::vector<std::int64_t> q(p.size() + 1, 0); // p(s) (s + 1)
    bool fits = true;
    for (std::size_t j = 0; j < p.size(); ++j) {
        fits = fits && !__builtin_add_overflow(q[j], p[j], &q[j]);
        q[j + 1] = p[j];
    }
    root_counts out;
    bool done = false;
    for (int attempt = 0; attempt < 4 && !done; ++attempt) {
        const bool times = attempt >= 2;
        if (times && !fits) break;
        std::vector<std::int64_t> x = times ? q : p;
        if (attempt % 2 == 1) std::reverse(x.begin(), x.end());
        done = counts_from_routh(run_integer_routh(x), times ? n + 1 : n, out);
        if (done && times) out.lhp -= 1; // the root at -1
    }
    if (!done) return count_roots_fast(c).counts;
    out.origin = origin;
    out.jw += origin;
    return out;
}

template <class T>
std::size_t exact_pass(const T* c, std::size_t rows, std::size_t cols, const filter_status* status,
                       const batch_output& out) {
    std::size_t count = 0;
    for (std::size_t i = 0; i < rows; ++i)
        if (status[i] == filter_status::exact) {
            write_counts(out, i, exact_row_counts(c + i * cols, cols));
            ++count;
        }
    return count;
}

template <class T>
batch_report batch(const T* c, std::size_t rows, std::size_t cols, const batch_output& out) {
    check_batch_shape(cols);
    std::vector<filter_status> status(rows);
    hurwitz_filter(c, rows, cols, status.data(), out);
    check_filter_status(status.data(), rows);
    batch_report r;
    r.rows = rows;
    r.exact = hurwitz_exact_pass(c, rows, cols, status.data(), out);
    r.certified = rows - r.exact;
    return r;
}

} // namespace

void hurwitz_filter(const double* coeffs, std::size_t rows, std::size_t cols, filter_status* status,
                    const batch_output& out) {
    filter_all(coeffs, rows, cols, status, out);
}

void hurwitz_filter(const std::int64_t* coeffs, std::size_t rows, std::size_t cols,
                    filter_status* status, const batch_output& out) {
    filter_all(coeffs, rows, cols, status, out);
}

root_counts exact_row_counts(const std::int64_t* row, std::size_t cols) {
    std::vector<std::int64_t> c(row, row + cols);
    bool nonzero = false;
    for (auto v : c) nonzero = nonzero || v != 0;
    if (!nonzero) throw input_error("the zero polynomial has no root counts");
    return integer_counts(c);
}

root_counts exact_row_counts(const double* row, std::size_t cols) {
    bool integers = true, nonzero = false;
    for (std::size_t j = 0; j < cols; ++j) {
        double x = row[j];
        if (!(std::fabs(x) <= DBL_MAX)) throw input_error("a coefficient is not finite");
        nonzero = nonzero || x != 0;
        integers = integers && x == std::trunc(x) && std::fabs(x) < 0x1p62;
    }
    if (!nonzero) throw input_error("the zero polynomial has no root counts");
    if (integers) { // the int64 Routh array first (exact), as for integer rows
        std::vector<std::int64_t> c(cols);
        for (std::size_t j = 0; j < cols; ++j) c[j] = static_cast<std::int64_t>(row[j]);
        return integer_counts(c);
    }
    std::vector<GiNaC::numeric> low;
    for (std::size_t j = cols; j-- > 0;) low.push_back(exact_value(row[j]));
    return count_roots(core::qpoly(low));
}

std::size_t hurwitz_exact_pass(const double* coeffs, std::size_t rows, std::size_t cols,
                               const filter_status* status, const batch_output& out) {
    return exact_pass(coeffs, rows, cols, status, out);
}

std::size_t hurwitz_exact_pass(const std::int64_t* coeffs, std::size_t rows, std::size_t cols,
                               const filter_status* status, const batch_output& out) {
    return exact_pass(coeffs, rows, cols, status, out);
}

void check_filter_status(const filter_status* status, std::size_t rows) {
    for (std::size_t i = 0; i < rows; ++i) {
        if (status[i] == filter_status::not_finite)
            throw input_error("row " + std::to_string(i) +
                              ": a coefficient is not finite (NaN or infinity)");
        if (status[i] == filter_status::zero)
            throw input_error("row " + std::to_string(i) +
                              ": the zero polynomial has no root counts");
    }
}

void check_batch_shape(std::size_t cols) {
    if (cols == 0) throw input_error("a polynomial needs at least one coefficient");
    if (cols - 1 > static_cast<std::size_t>(batch_max_degree))
        throw unsupported_error("degree " + std::to_string(cols - 1) + " over the limit of " +
                                std::to_string(batch_max_degree) + " for hurwitz");
}

void write_counts(const batch_output& out, std::size_t i, const root_counts& c) {
    if (out.stable) out.stable[i] = c.stable();
    if (out.rhp) out.rhp[i] = c.rhp;
    if (out.jw) out.jw[i] = c.jw;
    if (out.lhp) out.lhp[i] = c.lhp;
    if (out.origin) out.origin[i] = c.origin;
}

batch_report hurwitz_batch(const double* coeffs, std::size_t rows, std::size_t cols,
                           const batch_output& out) {
    return batch(coeffs, rows, cols, out);
}

batch_report hurwitz_batch(const std::int64_t* coeffs, std::size_t rows, std::size_t cols,
                           const batch_output& out) {
    return batch(coeffs, rows, cols, out);
}

} // namespace sdomain::stability
