// Exact root counts (DESIGN.md §6) against Eigen's roots, on seeded random polynomials
// with planted imaginary-axis pairs, roots at the origin, repeated roots, mirrored real
// pairs and zero coefficients.
#include "stability/root_count.h"

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <random>

using GiNaC::numeric;
using sdomain::core::qpoly;
using sdomain::stability::count_roots;
using sdomain::stability::root_counts;

namespace {

qpoly P(std::vector<long> low_first) {
    std::vector<numeric> c;
    for (long x : low_first) c.push_back(numeric(x));
    return qpoly(c);
}

root_counts counts(int rhp, int lhp, int jw, int origin = 0) {
    root_counts r;
    r.rhp = rhp;
    r.lhp = lhp;
    r.jw = jw;
    r.origin = origin;
    return r;
}

// Roots of an integer polynomial by Eigen (companion matrix), classified by the sign of
// the real part. Returns false when a root is too close to the axis to classify.
bool eigen_counts(const std::vector<long>& low_first, root_counts& out) {
    int n = static_cast<int>(low_first.size()) - 1;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) C(0, i) = -double(low_first[n - 1 - i]) / double(low_first[n]);
    for (int i = 1; i < n; ++i) C(i, i - 1) = 1;
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
    out = root_counts{};
    for (int i = 0; i < n; ++i) {
        std::complex<double> z = es.eigenvalues()[i];
        if (std::abs(z.real()) < 1e-6 * std::max(1.0, std::abs(z))) return false;
        if (z.real() > 0)
            ++out.rhp;
        else
            ++out.lhp;
    }
    return true;
}

} // namespace

TEST_CASE("stability: exact counts of the course's examples") {
    // s^3 + 2s^2 + s + 2 = (s + 2)(s^2 + 1)
    CHECK(count_roots(P({2, 1, 2, 1})) == counts(0, 1, 2));
    // s^3 - 3s + 2 = (s - 1)^2 (s + 2)
    CHECK(count_roots(P({2, -3, 0, 1})) == counts(2, 1, 0));
    // s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50 = (s+1)(s-1)(s^2+25)(s+2)
    CHECK(count_roots(P({-50, -25, 48, 24, 2, 1})) == counts(1, 2, 2));
    // s^3 - s^2 + s + 1: one real root < 0 and a complex pair with Re > 0
    CHECK(count_roots(P({1, 1, -1, 1})) == counts(2, 1, 0));
    // s^2 (s^2 + 1)^2 (s - 3): the origin twice and a double jw pair
    qpoly p = P({0, 0, 1}) * P({1, 0, 1}) * P({1, 0, 1}) * P({-3, 1});
    CHECK(count_roots(p) == counts(1, 0, 6, 2));
    // s^4 + 4 = (s^2 + 2s + 2)(s^2 - 2s + 2): mirrored complex roots, none on the axis
    CHECK(count_roots(P({4, 0, 0, 0, 1})) == counts(2, 2, 0));
    // constants and linear factors
    CHECK(count_roots(P({5})) == counts(0, 0, 0));
    CHECK(count_roots(P({-5, 1})) == counts(1, 0, 0));
    CHECK(count_roots(P({0, 7})) == counts(0, 0, 1, 1));
    // negative leading coefficient: -(s + 1)(s + 2)
    CHECK(count_roots(P({-2, -3, -1})) == counts(0, 2, 0));
}

TEST_CASE("stability: 10,000 random polynomials, exact counts = Eigen's roots") {
    std::mt19937 rng(20240603);
    auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    int checked = 0, with_axis = 0, with_repeats = 0;
    for (int trial = 0; trial < 10000; ++trial) {
        int total = uni(1, 12);
        // Planted factors with known counts.
        qpoly planted = P({1});
        root_counts want;
        int deg = 0;
        while (deg < total && uni(0, 2) > 0) {
            int kind = uni(0, 6), room = total - deg;
            long a = uni(1, 5), b = uni(1, 4);
            if (kind == 0) { // a root at the origin
                planted = planted * P({0, 1});
                want.jw += 1;
                want.origin += 1;
                deg += 1;
            } else if (kind == 1 && room >= 2) { // s^2 + a^2: +-j a
                planted = planted * P({a * a, 0, 1});
                want.jw += 2;
                deg += 2;
            } else if (kind == 2 && room >= 2) { // s^2 - a^2: +-a
                planted = planted * P({-a * a, 0, 1});
                want.rhp += 1;
                want.lhp += 1;
                deg += 2;
            } else if (kind == 3 && room >= 4) { // (s^2 + a)^2: a repeated jw pair
                planted = planted * P({a, 0, 1}) * P({a, 0, 1});
                want.jw += 4;
                deg += 4;
                ++with_repeats;
            } else if (kind == 4 && room >= 2) { // (s -+ a)^2: a repeated real root
                long r = uni(0, 1) ? a : -a;
                planted = planted * P({-r, 1}) * P({-r, 1});
                (r > 0 ? want.rhp : want.lhp) += 2;
                deg += 2;
                ++with_repeats;
            } else if (kind == 5 && room >= 4) { // s^4 + 4a^4: roots +-a +- j a
                planted = planted * P({4 * a * a * a * a, 0, 0, 0, 1});
                want.rhp += 2;
                want.lhp += 2;
                deg += 4;
            } else if (kind == 6 && room >= 2) { // s^2 + b s + a (+ or - b): complex or real pair
                long sb = uni(0, 1) ? b : -b;
                planted = planted * P({a, sb, 1});
                (sb > 0 ? want.lhp : want.rhp) += 2;
                deg += 2;
            }
        }
        // The rest: a random integer polynomial with some zero coefficients, r(0) != 0,
        // classified by Eigen (rejected and redrawn when a root is near the axis).
        int rest = total - deg;
        std::vector<long> r;
        root_counts num;
        if (rest > 0) {
            for (int tries = 0;; ++tries) {
                r.assign(rest + 1, 0);
                for (int i = 0; i <= rest; ++i) r[i] = uni(0, 9) < 3 ? 0 : uni(-9, 9);
                if (r[rest] == 0) r[rest] = uni(0, 1) ? 1 : -2;
                if (r[0] == 0) r[0] = uni(1, 9) * (uni(0, 1) ? 1 : -1);
                if (eigen_counts(r, num)) break;
                REQUIRE(tries < 1000);
            }
            planted = planted * P(r);
        }
        want.rhp += num.rhp;
        want.lhp += num.lhp;
        if (want.jw > 0) ++with_axis;
        root_counts got = count_roots(planted);
        if (got != want) {
            INFO("trial " << trial << ": degree " << planted.degree());
            INFO("got rhp/lhp/jw/0 = " << got.rhp << "/" << got.lhp << "/" << got.jw << "/"
                                       << got.origin);
            INFO("want " << want.rhp << "/" << want.lhp << "/" << want.jw << "/" << want.origin);
            CHECK(got == want);
        }
        ++checked;
    }
    CHECK(checked == 10000);
    CHECK(with_axis > 1000);
    CHECK(with_repeats > 500);
}
