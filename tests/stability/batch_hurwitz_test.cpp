#include "core/errors.h"
#include "core/qpoly.h"
#include "stability/batch_hurwitz.h"
#include "stability/root_count.h"

#include <doctest/doctest.h>

#include <cfenv>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace sdomain;
using stability::filter_status;

namespace {

// The exact value of a double (m 2^e), independently of the engine's conversion.
GiNaC::numeric exact(double x) {
    int e;
    double m = std::frexp(x, &e);
    GiNaC::numeric r(static_cast<long>(std::ldexp(m, 53)));
    return r * GiNaC::numeric(2).power(e - 53);
}

// The exact counter on the row (highest power first): the reference.
template <class T> stability::root_counts reference(const std::vector<T>& row) {
    std::vector<GiNaC::numeric> low;
    for (auto it = row.rbegin(); it != row.rend(); ++it) low.push_back(exact(double(*it)));
    return stability::count_roots(core::qpoly(low));
}
stability::root_counts reference(const std::vector<std::int64_t>& row) {
    std::vector<GiNaC::numeric> low;
    for (auto it = row.rbegin(); it != row.rend(); ++it)
        low.push_back(GiNaC::numeric(static_cast<long>(*it)));
    return stability::count_roots(core::qpoly(low));
}

template <class T> std::vector<T> times(const std::vector<T>& a, const std::vector<T>& b) {
    std::vector<T> r(a.size() + b.size() - 1, 0);
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
    return r;
}

// Rows of equal length (leading zeros pad the lower degrees) as one row-major matrix.
template <class T> struct matrix {
    size_t cols = 0;
    std::vector<std::vector<T>> rows;
    std::vector<T> flat() const {
        std::vector<T> f;
        for (const auto& r : rows) {
            f.insert(f.end(), cols - r.size(), T(0));
            f.insert(f.end(), r.begin(), r.end());
        }
        return f;
    }
};

struct outcome {
    std::vector<filter_status> status;
    std::vector<std::uint8_t> stable;
    std::vector<std::int32_t> rhp, jw, lhp, origin;
    stability::batch_report report;
};

template <class T> outcome run(const matrix<T>& m) {
    outcome o;
    size_t n = m.rows.size();
    o.status.resize(n);
    o.stable.resize(n);
    o.rhp.resize(n), o.jw.resize(n), o.lhp.resize(n), o.origin.resize(n);
    stability::batch_output out{o.stable.data(), o.rhp.data(), o.jw.data(), o.lhp.data(),
                                o.origin.data()};
    auto f = m.flat();
    stability::hurwitz_filter(f.data(), n, m.cols, o.status.data(), out);
    o.report = stability::hurwitz_batch(f.data(), n, m.cols, out);
    return o;
}

// Every row's answer is the exact counter's; returns how many the filter certified.
template <class T> size_t check_all(const matrix<T>& m) {
    outcome o = run(m);
    size_t certified = 0;
    for (size_t i = 0; i < m.rows.size(); ++i) {
        stability::root_counts want = reference(m.rows[i]);
        INFO("row " << i << " degree " << m.rows[i].size() - 1);
        CHECK(o.rhp[i] == want.rhp);
        CHECK(o.jw[i] == want.jw);
        CHECK(o.lhp[i] == want.lhp);
        CHECK(o.origin[i] == want.origin);
        CHECK(bool(o.stable[i]) == want.stable());
        certified += o.status[i] == filter_status::certified;
    }
    CHECK(o.report.certified == certified);
    CHECK(o.report.certified + o.report.exact == m.rows.size());
    return certified;
}

} // namespace

TEST_CASE("batch hurwitz: known rows, the filter and the fallbacks") {
    matrix<double> m;
    m.cols = 9;
    m.rows = {
        {1, 8, 28, 56, 70, 56, 28, 8, 1}, // (s+1)^8: certified, stable
        {1, -1, 1, 1},                    // two roots in the right half-plane
        {1, 2, 1, 2},                     // (s+2)(s^2+1): a row of zeros, jw 2
        {1, 1, 2, 2, 3},                  // s^4+s^3+2s^2+2s+3: a zero in the first column
        {0, 0, 1, 3, 2},                  // leading zeros: s^2+3s+2
        {1, 3, 2, 0},                     // a root at the origin
        {5},                              // a constant: no roots, stable
        {1, 1, 1, 1 + 0x1p-48},           // first-column entry -2^-48: certified, rhp 2
        {1, 1, 1, 1 + 0x1p-52},           // -2^-52 is below the bound: the exact pass
        {0.5, 0.25, 0.125},               // dyadic floats
    };
    outcome o = run(m);
    CHECK(o.status[0] == filter_status::certified);
    CHECK(o.stable[0] == 1);
    CHECK(o.lhp[0] == 8);
    CHECK(o.rhp[1] == 2);
    CHECK(o.status[1] == filter_status::certified);
    CHECK(o.status[2] == filter_status::exact);
    CHECK(o.jw[2] == 2);
    CHECK(o.lhp[2] == 1);
    CHECK(o.status[3] == filter_status::exact);
    CHECK(o.rhp[3] == 2);
    CHECK(o.lhp[3] == 2);
    CHECK(o.status[4] == filter_status::certified);
    CHECK(o.lhp[4] == 2);
    CHECK(o.stable[4] == 1);
    CHECK(o.origin[5] == 1);
    CHECK(o.jw[5] == 1);
    CHECK(o.lhp[5] == 2);
    CHECK(o.stable[5] == 0);
    CHECK(o.stable[6] == 1);
    CHECK(o.lhp[6] == 0);
    CHECK(o.status[7] == filter_status::certified);
    CHECK(o.rhp[7] == 2);
    CHECK(o.status[8] == filter_status::exact);
    CHECK(o.rhp[8] == 2);
    CHECK(o.stable[9] == 1);
    check_all(m);
}

TEST_CASE("batch hurwitz: errors") {
    std::vector<double> nan_row = {1, 2, 1, std::numeric_limits<double>::quiet_NaN()};
    stability::batch_output out;
    CHECK_THROWS_AS(stability::hurwitz_batch(nan_row.data(), 2, 2, out), input_error);
    std::vector<double> inf_row = {1, 2, std::numeric_limits<double>::infinity(), 1};
    CHECK_THROWS_WITH(stability::hurwitz_batch(inf_row.data(), 2, 2, out),
                      "row 1: a coefficient is not finite (NaN or infinity)");
    std::vector<std::int64_t> zero = {1, 1, 0, 0};
    CHECK_THROWS_WITH(stability::hurwitz_batch(zero.data(), 2, 2, out),
                      "row 1: the zero polynomial has no root counts");
    CHECK_THROWS_AS(stability::hurwitz_batch(zero.data(), 0, 0, out), input_error);
    std::vector<double> big(102, 1.0);
    CHECK_THROWS_AS(stability::hurwitz_batch(big.data(), 1, 102, out), unsupported_error);
}

TEST_CASE("batch hurwitz: random integer rows of degree 1..12 against the exact counter") {
    std::mt19937 rng(18);
    matrix<std::int64_t> m;
    m.cols = 13;
    for (int i = 0; i < 1500; ++i) {
        int n = 1 + static_cast<int>(rng() % 12);
        std::vector<std::int64_t> r(n + 1);
        for (auto& v : r) v = static_cast<int>(rng() % 19) - 9;
        if (r[0] == 0) r[0] = 1;
        if (i % 5 == 0) // mostly positive rows: more of them stable
            for (auto& v : r) v = 1 + std::abs(v);
        if (i % 7 == 0 && n >= 2) // roots on the imaginary axis: (s^2 + w^2) q(s)
            r = times<std::int64_t>({1, 0, 1 + static_cast<int>(rng() % 4)},
                                    std::vector<std::int64_t>(r.begin(), r.end() - 2));
        if (r.size() > m.cols) r.resize(m.cols);
        m.rows.push_back(r);
    }
    // stable products of (s + k): large, exact, certified
    m.rows.push_back(times<std::int64_t>(times<std::int64_t>({1, 1}, {1, 2}), {1, 3, 7}));
    size_t certified = check_all(m);
    CHECK(certified > m.rows.size() / 2);
    // the same rows as doubles
    matrix<double> d;
    d.cols = m.cols;
    for (const auto& r : m.rows) d.rows.emplace_back(r.begin(), r.end());
    CHECK(check_all(d) == certified);
}

TEST_CASE("batch hurwitz: random float rows, with roots on the axis and near-degenerate ones") {
    std::mt19937_64 rng(181);
    std::uniform_real_distribution<double> u(-1, 1), pos(0.05, 1);
    matrix<double> m;
    m.cols = 13;
    size_t near = 0;
    for (int i = 0; i < 1500; ++i) {
        int n = 1 + static_cast<int>(rng() % 12);
        std::vector<double> r(n + 1);
        for (auto& v : r) v = i % 3 == 0 ? pos(rng) : u(rng);
        if (i % 11 == 0 && n >= 3) { // (s^2 + 1/4) q(s), q in eighths: exact, a jw pair
            std::vector<double> q(n - 1);
            for (auto& v : q) v = (1 + static_cast<int>(rng() % 15)) / 8.0;
            r = times<double>({1, 0, 0.25}, q);
        }
        if (i % 13 == 0 && n >= 2) { // (s^2 + w) q(s) rounded: next to a jw pair
            r = times<double>({1, 0, pos(rng)}, std::vector<double>(r.begin(), r.end() - 2));
            ++near;
        }
        if (i % 17 == 0) // a stable row
            for (auto& v : r) v = std::fabs(v) + 0.5;
        m.rows.push_back(r);
    }
    // (s+1)^k (s^2 + 1) plus a perturbation of the last coefficient by 2^-p: the first
    // column passes within 2^-p of zero; the filter certifies it or hands it on
    for (int k = 1; k <= 6; ++k)
        for (int p : {10, 30, 45, 50, 52, 60}) {
            std::vector<double> r = {1, 0, 1};
            for (int j = 0; j < k; ++j) r = times<double>(r, {1, 1});
            r.back() += std::ldexp(1.0, -p) * (p % 2 ? 1 : -1);
            m.rows.push_back(r);
        }
    size_t certified = check_all(m);
    CHECK(certified > m.rows.size() / 2);
    CHECK(near > 0);
}

TEST_CASE("batch hurwitz: scaled rows certify alike") {
    // scaling every coefficient by a power of two changes no root: huge and tiny rows
    matrix<double> m;
    m.cols = 5;
    for (int e : {-1000, -300, 0, 300, 1000})
        m.rows.push_back({std::ldexp(1.0, e), std::ldexp(4.0, e), std::ldexp(6.0, e),
                          std::ldexp(4.0, e), std::ldexp(1.0, e)});
    outcome o = run(m);
    for (size_t i = 0; i < m.rows.size(); ++i) {
        CHECK(o.status[i] == filter_status::certified);
        CHECK(o.stable[i] == 1);
    }
    check_all(m);
}

TEST_CASE("batch hurwitz: integer products with roots on the axis, mirrored and repeated") {
    // products of factors with known roots: the integer fallback (auxiliary polynomials of
    // degree 2 and 4 from a row of zeros) and the exact counter behind it
    std::mt19937 rng(1818);
    const std::vector<std::vector<std::int64_t>> factors = {
        {1, 1},          {1, 3},          {1, -2},         {1, 0, 1},  {1, 0, 4},
        {1, 0, -1},      {1, 0, -9},      {1, 2, 5},       {1, -2, 5}, {1, 0},
        {1, 0, 0, 0, 4}, {1, 0, 3, 0, 2}, {1, 0, 2, 0, 1}, {2, 1},     {1, 1, 1}};
    matrix<std::int64_t> m;
    m.cols = 13;
    for (int i = 0; i < 1200; ++i) {
        std::vector<std::int64_t> p = {1 + static_cast<int>(rng() % 3)};
        int k = 1 + static_cast<int>(rng() % 4);
        for (int f = 0; f < k && p.size() < 9; ++f) p = times(p, factors[rng() % factors.size()]);
        m.rows.push_back(p);
        stability::root_counts want = reference(p);
        stability::root_counts got = stability::exact_row_counts(p.data(), p.size());
        INFO("row " << i);
        CHECK(got == want);
    }
    check_all(m);
}

TEST_CASE("batch hurwitz: the bounds hold in the directed rounding modes") {
    // the constants are for u = 2^-52: the certified answers stay exact when a caller
    // has set another rounding mode
    std::mt19937_64 rng(1812);
    std::uniform_real_distribution<double> u(-1, 1);
    matrix<double> m;
    m.cols = 10;
    for (int i = 0; i < 600; ++i) {
        int n = 1 + static_cast<int>(rng() % 9);
        std::vector<double> r(n + 1);
        for (auto& v : r) v = u(rng);
        if (i % 4 == 0) // near a pair on the axis
            r = times<double>({1, 0, std::fabs(u(rng)) + 0.1},
                              std::vector<double>(r.begin(), r.begin() + std::max(1, n - 1)));
        if (r.size() > m.cols) r.resize(m.cols);
        m.rows.push_back(r);
    }
    for (int mode : {FE_UPWARD, FE_DOWNWARD, FE_TOWARDZERO}) {
        const int saved = std::fegetround();
        std::fesetround(mode);
        outcome o = run(m);
        std::fesetround(saved);
        for (size_t i = 0; i < m.rows.size(); ++i) {
            if (o.status[i] != filter_status::certified) continue;
            stability::root_counts want = reference(m.rows[i]);
            INFO("mode " << mode << " row " << i);
            CHECK(o.rhp[i] == want.rhp);
            CHECK(o.lhp[i] == want.lhp);
            CHECK(want.jw == 0);
        }
    }
}
