// Descartes' rule with bisection against Sturm's theorem (core::isolate_real_roots).
#include "core/descartes.h"

#include <doctest/doctest.h>

#include <random>

using namespace sdomain;
using GiNaC::numeric;

TEST_CASE(
    "descartes: the positive roots of (u-1)(u-2)(u+3)(u^2+1) are 1 and 2, exact at midpoints") {
    core::qpoly p = core::qpoly({numeric(-1), 1}) * core::qpoly({numeric(-2), 1}) *
                    core::qpoly({numeric(3), 1}) * core::qpoly({numeric(1), 0, 1});
    auto r = core::descartes_positive_roots(p);
    REQUIRE(r.size() == 2);
    CHECK(r[0].approx() == doctest::Approx(1));
    CHECK(r[1].approx() == doctest::Approx(2));
}

TEST_CASE("descartes: close roots 1 and 1 + 1e-9 are separated") {
    core::qpoly p = core::qpoly({numeric(-1), 1}) * core::qpoly({-(1 + numeric(1, 1000000000)), 1});
    auto r = core::descartes_positive_roots(p);
    REQUIRE(r.size() == 2);
    CHECK(r[0].hi <= r[1].lo);
}

TEST_CASE(
    "descartes property: 400 seeded square-free polynomials, the same positive roots as Sturm") {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> c(-20, 20), deg(1, 12);
    for (int i = 0; i < 400; ++i) {
        std::vector<numeric> co(deg(rng) + 1);
        for (auto& x : co) x = c(rng);
        if (co.back().is_zero()) co.back() = 1;
        if (co[0].is_zero()) co[0] = 3;
        core::qpoly p = core::squarefree_fast(core::qpoly(co));
        CHECK(core::squarefree_fast(p) == p);
        numeric zero = 0;
        auto want = core::isolate_real_roots_in(p, &zero, nullptr);
        auto got = core::descartes_positive_roots(p);
        REQUIRE(got.size() == want.size());
        for (size_t k = 0; k < got.size(); ++k)
            CHECK(got[k].approx() == doctest::Approx(want[k].approx()).epsilon(1e-9));
    }
}

TEST_CASE("squarefree_fast: a square factor is found, a square-free p is returned as it is") {
    core::qpoly sq =
        core::qpoly({numeric(1), 1}) * core::qpoly({numeric(1), 1}) * core::qpoly({numeric(-2), 1});
    CHECK(core::squarefree_fast(sq).degree() == 2);
    core::qpoly p({numeric(-2), 0, 1});
    CHECK(core::squarefree_fast(p) == p);
}
