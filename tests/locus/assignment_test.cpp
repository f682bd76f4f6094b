#include "locus/assignment.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <numeric>
#include <random>

using namespace sdomain::locus;

TEST_CASE("locus: the Hungarian method finds the cheapest assignment (brute force check)") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 10);
    for (int trial = 0; trial < 200; ++trial) {
        int n = 1 + trial % 6;
        std::vector<double> c(n * n);
        for (auto& x : c) x = trial % 3 == 0 ? std::floor(u(rng)) : u(rng); // ties too
        std::vector<int> perm(n);
        std::iota(perm.begin(), perm.end(), 0);
        double best = 1e300;
        do {
            double s = 0;
            for (int i = 0; i < n; ++i) s += c[i * n + perm[i]];
            best = std::min(best, s);
        } while (std::next_permutation(perm.begin(), perm.end()));
        auto a = min_cost_assignment(c, n);
        std::vector<int> seen(n, 0);
        double got = 0;
        for (int i = 0; i < n; ++i) {
            REQUIRE(a[i] >= 0);
            REQUIRE(a[i] < n);
            seen[a[i]]++;
            got += c[i * n + a[i]];
        }
        CHECK(std::all_of(seen.begin(), seen.end(), [](int k) { return k == 1; }));
        CHECK(got == doctest::Approx(best).epsilon(1e-12));
    }
}

TEST_CASE("locus: matching roots keeps branches apart where nearest neighbours collide") {
    using cd = std::complex<double>;
    // both previous roots are nearest to next[0]; the cheapest pairing sends 1 -> 1
    std::vector<cd> prev{{0, 0}, {1, 0}}, next{{0.6, 0}, {2.0, 0}};
    match_roots(prev, next);
    CHECK(next[0] == cd(0.6, 0));
    CHECK(next[1] == cd(2.0, 0));
    // a permuted set is put back in order
    std::vector<cd> p2{{1, 1}, {1, -1}, {-3, 0}}, n2{{-3.01, 0}, {1.01, -1}, {0.99, 1}};
    match_roots(p2, n2);
    CHECK(n2[0] == cd(0.99, 1));
    CHECK(n2[1] == cd(1.01, -1));
    CHECK(n2[2] == cd(-3.01, 0));
}
