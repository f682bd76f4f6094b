#include "core/qpoly.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace sdomain::core;
using GiNaC::numeric;

namespace {
qpoly from_roots(const std::vector<int>& roots) {
    qpoly p({1});
    for (int r : roots) p = p * qpoly({numeric(-r), 1});
    return p;
}
} // namespace

TEST_CASE("core: qpoly arithmetic, division and gcd") {
    qpoly a = from_roots({1, 2, 3}), b = from_roots({2, 5});
    qpoly q, r;
    divmod(a, b, q, r);
    CHECK(q * b + r == a);
    CHECK(r.degree() < b.degree());
    CHECK(gcd(a, b) == from_roots({2}));
    CHECK(gcd(a, qpoly({numeric(7)})) == qpoly({1}));
    CHECK(a.mirrored().eval(numeric(-1)).is_zero());
}

TEST_CASE("core: square-free decomposition (Yun)") {
    qpoly p = from_roots({1, 1, 1, 2, 2, 3});
    auto f = squarefree_decomposition(p);
    REQUIRE(f.size() == 3);
    CHECK(f[0] == from_roots({3}));
    CHECK(f[1] == from_roots({2}));
    CHECK(f[2] == from_roots({1}));
    CHECK(squarefree_part(p) == from_roots({1, 2, 3}));
}

TEST_CASE("core: Sturm counts and real-root isolation") {
    qpoly p = from_roots({-3, -1, 0, 2, 2, 7});
    auto seq = sturm_sequence(squarefree_part(p));
    CHECK(count_real_roots(seq) == 5);
    CHECK(count_negative_roots(p) == 2);
    CHECK(count_positive_roots(p) == 2);
    auto roots = isolate_real_roots(p);
    REQUIRE(roots.size() == 5);
    std::vector<double> want = {-3, -1, 0, 2, 7};
    for (size_t i = 0; i < roots.size(); ++i) CHECK(roots[i].approx() == doctest::Approx(want[i]));
    // x^2 - 2: two irrational roots, exact radicals on request
    qpoly q({-2, 0, 1});
    auto r2 = isolate_real_roots(q);
    REQUIRE(r2.size() == 2);
    CHECK(r2[1].approx() == doctest::Approx(std::sqrt(2.0)).epsilon(1e-15));
    bool ok = false;
    CHECK(r2[0].exact(&ok).is_equal(-GiNaC::sqrt(GiNaC::ex(2))));
    CHECK(ok);
    CHECK(r2[1].exact(&ok).is_equal(GiNaC::sqrt(GiNaC::ex(2))));
}

TEST_CASE("core: isolation inside an open interval excludes the ends") {
    qpoly p = from_roots({0, 1, 2});
    numeric lo(0), hi(2);
    auto r = isolate_real_roots_in(p, &lo, &hi);
    REQUIRE(r.size() == 1);
    CHECK(r[0].approx() == doctest::Approx(1));
    // x^2 - 2 on (0, oo)
    qpoly q({-2, 0, 1});
    auto r2 = isolate_real_roots_in(q, &lo, nullptr);
    REQUIRE(r2.size() == 1);
    CHECK(r2[0].approx() == doctest::Approx(std::sqrt(2.0)));
}

TEST_CASE("core: comparing real algebraic numbers") {
    qpoly q({-2, 0, 1}), c({-2, 0, 0, 1}); // sqrt(2) vs 2^(1/3)
    auto a = isolate_real_roots(q), b = isolate_real_roots(c);
    CHECK(compare(a[1], b[0]) == 1);
    CHECK(compare(b[0], a[1]) == -1);
    qpoly q2 = q * qpoly({-5, 1}); // same sqrt(2) from another polynomial
    auto a2 = isolate_real_roots(q2);
    CHECK(compare(a[1], a2[1]) == 0);
    CHECK(compare(a[1], numeric(141, 100)) == 1);
    CHECK(compare(a[1], numeric(142, 100)) == -1);
}

TEST_CASE("core: property: Sturm counts equal the real roots planted") {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 300; ++trial) {
        int n = 1 + static_cast<int>(rng() % 6);
        std::vector<int> roots;
        qpoly p({1});
        for (int k = 0; k < n; ++k) {
            int r = static_cast<int>(rng() % 11) - 5;
            roots.push_back(r);
            p = p * qpoly({numeric(-r), 1});
        }
        int quads = static_cast<int>(rng() % 3);
        for (int k = 0; k < quads; ++k) p = p * qpoly({numeric(2 + rng() % 5), numeric(static_cast<int>(rng() % 5) - 2), 1}); // b^2 < 4c: no real roots
        std::sort(roots.begin(), roots.end());
        roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
        auto iso = isolate_real_roots(p);
        REQUIRE(iso.size() == roots.size());
        for (size_t i = 0; i < roots.size(); ++i) CHECK(iso[i].approx() == doctest::Approx(roots[i]));
    }
}
