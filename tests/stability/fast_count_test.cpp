#include "core/qpoly.h"
#include "stability/fast_count.h"
#include "stability/root_count.h"

#include <doctest/doctest.h>

#include <random>

using namespace sdomain;

namespace {
stability::root_counts exact(const std::vector<std::int64_t>& c) {
    std::vector<GiNaC::numeric> low;
    for (auto it = c.rbegin(); it != c.rend(); ++it) low.push_back(GiNaC::numeric(static_cast<long>(*it)));
    return stability::count_roots(core::qpoly(low));
}

std::vector<std::int64_t> times(const std::vector<std::int64_t>& a, const std::vector<std::int64_t>& b) {
    std::vector<std::int64_t> r(a.size() + b.size() - 1, 0);
    for (size_t i = 0; i < a.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
    return r;
}
} // namespace

TEST_CASE("stability: fast integer Routh counts, known cases") {
    auto r = stability::count_roots_fast({1, 8, 28, 56, 70, 56, 28, 8, 1}); // (s+1)^8
    CHECK(r.regular);
    CHECK(r.counts.stable());
    CHECK(r.counts.lhp == 8);
    auto u = stability::count_roots_fast({1, -1, 1, 1}); // s^3 - s^2 + s + 1
    CHECK(u.regular);
    CHECK(u.counts.rhp == 2);
    CHECK(u.counts.lhp == 1);
    auto e = stability::count_roots_fast({1, 2, 1, 2}); // (s+2)(s^2+1): special case
    CHECK_FALSE(e.regular);
    CHECK(e.counts.jw == 2);
    CHECK(e.counts.lhp == 1);
    auto z = stability::count_roots_fast({0, 1, 3, 2, 0}); // leading zero dropped, root at 0
    CHECK(z.counts.origin == 1);
    CHECK(z.counts.lhp == 2);
    CHECK_THROWS_AS(stability::count_roots_fast({0, 0}), std::invalid_argument);
}

TEST_CASE("stability: property: fast counts equal the exact counter") {
    std::mt19937 rng(42);
    int regular = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        std::vector<std::int64_t> c;
        if (trial % 3 == 0) {
            // planted: products of (s + a) and (s^2 + b s + c) with small integers
            c = {1};
            int k = 1 + static_cast<int>(rng() % 4);
            for (int i = 0; i < k; ++i) {
                if (rng() % 2) c = times(c, {1, static_cast<std::int64_t>(rng() % 7) - 3});
                else c = times(c, {1, static_cast<std::int64_t>(rng() % 7) - 3, static_cast<std::int64_t>(rng() % 9) - 2});
            }
        } else {
            int n = 1 + static_cast<int>(rng() % 10);
            c.push_back(1 + static_cast<std::int64_t>(rng() % 5));
            for (int i = 0; i < n; ++i) c.push_back(static_cast<std::int64_t>(rng() % 41) - 10);
        }
        bool nonzero = false;
        for (auto v : c) nonzero = nonzero || v != 0;
        if (!nonzero) continue;
        auto f = stability::count_roots_fast(c);
        if (f.regular) ++regular;
        CHECK(f.counts == exact(c));
    }
    CHECK(regular > 5000); // the fast path is really taken
}

TEST_CASE("stability: coefficient lists") {
    std::vector<std::int64_t> c;
    int col = 0;
    CHECK(stability::parse_coefficients("1 8, 28 -3 +4", c, col));
    CHECK(c == std::vector<std::int64_t>{1, 8, 28, -3, 4});
    CHECK_FALSE(stability::parse_coefficients("1 2 x", c, col));
    CHECK(col == 5);
    CHECK_FALSE(stability::parse_coefficients("", c, col));
    CHECK_FALSE(stability::parse_coefficients("1 2.5", c, col));
    CHECK_FALSE(stability::parse_coefficients("1 99999999999999999999", c, col));
}
