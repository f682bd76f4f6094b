#include "stability/fast_count.h"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <stdexcept>

namespace sdomain::stability {

namespace {

using i64 = std::int64_t;

bool mul_sub(i64 a, i64 b, i64 c, i64 d, i64& out) { // a*b - c*d without overflow
    i64 x, y;
    if (__builtin_mul_overflow(a, b, &x) || __builtin_mul_overflow(c, d, &y)) return false;
    return !__builtin_sub_overflow(x, y, &out);
}

} // namespace

fast_counts count_roots_fast(const std::vector<i64>& c) {
    size_t first = 0;
    while (first < c.size() && c[first] == 0) ++first;
    if (first == c.size()) throw std::invalid_argument("the zero polynomial has no root counts");
    const i64* p = c.data() + first;
    int n = static_cast<int>(c.size() - first) - 1;
    fast_counts out;
    // Two rows of the array at a time, in fixed buffers (no allocation on the fast path).
    constexpr int cap = 64;
    bool regular = n < 2 * cap - 2 && p[n] != 0; // a root at 0 is a special case
    i64 rows[3][cap];
    int len[3] = {0, 0, 0};
    if (regular) {
        for (int i = 0; i <= n; i += 2) rows[0][len[0]++] = p[i];
        for (int i = 1; i <= n; i += 2) rows[1][len[1]++] = p[i];
    }
    int ia = 0, ib = 1, in = 2;
    int changes = 0, last = p[0] > 0 ? 1 : -1;
    for (int row = n - 1; regular && row >= 0; --row) {
        const i64* a = rows[ia];
        const i64* b = rows[ib];
        if (len[ib] == 0 || b[0] == 0) {
            regular = false;
            break;
        }
        int sg = b[0] > 0 ? 1 : -1;
        if (sg != last) ++changes;
        last = sg;
        if (row == 0) break;
        // next row: (b0*a[j+1] - a0*b[j+1]) / b0, kept fraction-free times |b0| (the sign
        // of b0 is multiplied back in) and divided by its content: a positive multiple of
        // the textbook row, so every sign is the textbook's.
        i64* nx = rows[in];
        int m = len[ia] > 1 ? len[ia] - 1 : 0;
        i64 big = 0;
        for (int j = 0; j < m; ++j) {
            i64 bj = j + 1 < len[ib] ? b[j + 1] : 0, v;
            if (!mul_sub(b[0], a[j + 1], a[0], bj, v)) {
                regular = false;
                break;
            }
            nx[j] = sg > 0 ? v : -v;
            big = std::max(big, v < 0 ? -v : v);
        }
        if (!regular) break;
        while (m > 0 && nx[m - 1] == 0) --m;
        if (big > (i64(1) << 24)) { // only large rows are worth their gcd
            i64 g = 0;
            for (int j = 0; j < m; ++j) g = std::gcd(g, nx[j] < 0 ? -nx[j] : nx[j]);
            if (g > 1)
                for (int j = 0; j < m; ++j) nx[j] /= g;
        }
        len[in] = m;
        int t = ia;
        ia = ib;
        ib = in;
        in = t;
    }
    if (regular) {
        out.regular = true;
        out.sign_changes = changes;
        out.counts.rhp = changes;
        out.counts.lhp = n - changes;
        return out;
    }
    std::vector<GiNaC::numeric> low;
    for (int k = n; k >= 0; --k) low.push_back(GiNaC::numeric(static_cast<long>(p[k])));
    out.counts = count_roots(core::qpoly(low));
    return out;
}

bool parse_coefficients(const char* text, const char* end, std::vector<i64>& out, int& error_column) {
    out.clear();
    const char* i = text;
    auto sep = [](char ch) { return ch == ' ' || ch == ',' || ch == '\t'; };
    while (i < end && sep(*i)) ++i;
    while (i < end) {
        const char* start = i;
        bool neg = false;
        if (*i == '-' || *i == '+') neg = *i++ == '-';
        const char* digits = i;
        i64 v = 0;
        while (i < end && *i >= '0' && *i <= '9') {
            if (i - digits >= 18) { // more than 18 digits: beyond int64 with room
                error_column = static_cast<int>(start - text) + 1;
                return false;
            }
            v = v * 10 + (*i++ - '0');
        }
        if (i == digits || (i < end && !sep(*i))) {
            error_column = static_cast<int>((i < end && i != digits ? i : start) - text) + 1;
            return false;
        }
        out.push_back(neg ? -v : v);
        while (i < end && sep(*i)) ++i;
    }
    if (out.empty()) {
        error_column = 1;
        return false;
    }
    return true;
}

bool parse_coefficients(const std::string& text, std::vector<i64>& out, int& error_column) {
    return parse_coefficients(text.data(), text.data() + text.size(), out, error_column);
}

} // namespace sdomain::stability
