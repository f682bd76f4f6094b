// Property tests of the traced branches on seeded random loops up to order 10: every
// point is a root (relative residual <= 1e-9), consecutive points are close in the sense
// of the root-inclusion bound (a root of p lies within n|p(z)/p'(z)| of z), no two
// branches swap, branches start at the poles and end at zeros or along asymptotes.
#include "core/context.h"
#include "core/parser.h"
#include "locus/locus.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <sstream>

using namespace sdomain;
using namespace sdomain::locus;
using cd = std::complex<double>;

namespace {

struct random_loop {
    std::string text;
    int n = 0, m = 0;
};

// Poles and zeros on a grid of halves (real, or conjugate pairs), some repeated.
std::string factors(std::mt19937& rng, int count, bool allow_origin) {
    std::uniform_int_distribution<int> re(-12, allow_origin ? 2 : 0), im(1, 8), coin(0, 3);
    std::ostringstream os;
    int left = count;
    bool first = true;
    while (left > 0) {
        if (!first) os << "*";
        first = false;
        double a = re(rng) / 2.0;
        if (left >= 2 && coin(rng) == 0) {
            double b = im(rng) / 2.0; // (s - a)^2 + b^2
            os << "((s-(" << a << "))^2+" << b * b << ")";
            left -= 2;
        } else if (left >= 2 && coin(rng) == 1) {
            os << "(s-(" << a << "))^2"; // a double real root
            left -= 2;
        } else {
            os << "(s-(" << a << "))";
            left -= 1;
        }
    }
    return os.str();
}

random_loop make_random(std::mt19937& rng) {
    std::uniform_int_distribution<int> nd(1, 10);
    random_loop l;
    l.n = nd(rng);
    std::uniform_int_distribution<int> md(0, l.n - 1);
    l.m = md(rng);
    std::uniform_int_distribution<int> gain(1, 9);
    std::string num = l.m == 0 ? "1" : factors(rng, l.m, true);
    l.text = std::to_string(gain(rng)) + "*K*" + num + "/(" + factors(rng, l.n, true) + ")";
    return l;
}

root_locus analyze(const std::string& text, core::context& ctx, int steps, int sign = 1) {
    core::parse_options po;
    po.where = core::domain::s_domain;
    po.rational_in_s = true;
    ctx.parameter("K");
    GiNaC::ex g = core::parse(text, ctx, po).value;
    locus_options opt;
    opt.steps = steps;
    opt.sign = sign;
    return analyze_locus(make_loop(g, ctx, "K"), ctx, opt);
}

cd eval(const std::vector<double>& c, cd z) {
    cd v = 0;
    for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * z + *it;
    return v;
}

cd deriv(const std::vector<double>& c, cd z) {
    cd v = 0;
    for (size_t k = c.size() - 1; k >= 1; --k) v = v * z + double(k) * c[k];
    return v;
}

void check_trace(const root_locus& r, const std::string& what) {
    INFO(what);
    REQUIRE(r.traced);
    const trace_result& t = r.trace;
    const locus_problem& p = r.problem;
    int n = r.n;
    REQUIRE(static_cast<int>(t.branches.size()) == n);
    REQUIRE(t.gains.size() >= 2);
    CHECK(t.gains.front() == 0.0);
    CHECK(t.complete);
    for (size_t k = 1; k < t.gains.size(); ++k)
        CHECK(std::abs(t.gains[k]) > std::abs(t.gains[k - 1]));

    // 1. every traced point is a root of A + K B
    double worst = 0;
    for (const auto& b : t.branches)
        for (size_t k = 0; k < b.s.size(); ++k)
            worst = std::max(worst, relative_residual(p, t.gains[k], b.s[k]));
    CHECK(worst <= 1e-9);

    // 2. continuity: the next point w is within the root-inclusion radius of the previous
    //    point z for the next gain, n |P(z)/P'(z)|, which is proportional to the K step
    //    (P(z) = (K2 - K1) B(z) at a root z of A + K1 B), up to w's own accuracy as a root
    //    (the same radius at w: ill-conditioned roots are only backward accurate);
    //    3. no swaps (2-opt optimal)
    std::vector<double> A = p.A, B = p.B;
    bool continuous = true, swapped = false;
    for (size_t k = 0; k + 1 < t.gains.size(); ++k) {
        double K2 = t.gains[k + 1];
        std::vector<double> P = A;
        for (size_t i = 0; i < B.size(); ++i) P[i] += K2 * B[i];
        for (const auto& b : t.branches) {
            cd z = b.s[k], w = b.s[k + 1];
            double radius = n * std::abs(eval(P, z)) / std::abs(deriv(P, z)) +
                            n * std::abs(eval(P, w)) / std::abs(deriv(P, w));
            if (std::abs(w - z) > radius * (1 + 1e-6) + 1e-9 * std::max(1.0, std::abs(z)))
                continuous = false;
        }
        for (int i = 0; i < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                const auto &bi = t.branches[i].s, &bj = t.branches[j].s;
                double kept = std::norm(bi[k + 1] - bi[k]) + std::norm(bj[k + 1] - bj[k]);
                double cross = std::norm(bj[k + 1] - bi[k]) + std::norm(bi[k + 1] - bj[k]);
                if (kept > cross * (1 + 1e-9) + 1e-20) swapped = true;
            }
    }
    CHECK(continuous);
    CHECK_FALSE(swapped);

    // 4. the branches start at the poles (each pole with its multiplicity once)
    std::vector<cd> starts;
    for (const auto& b : t.branches) starts.push_back(b.s.front());
    for (const auto& pole : p.poles) {
        auto it = std::find_if(starts.begin(), starts.end(), [&](cd z) {
            return std::abs(z - pole) <= 1e-12 * std::max(1.0, std::abs(pole));
        });
        CHECK(it != starts.end());
        if (it != starts.end()) starts.erase(it);
    }
    // 5. ... and end at the zeros (m of them) or far out along an asymptote
    double R = p.radius;
    int at_zero = 0, at_infinity = 0;
    for (const auto& b : t.branches) {
        cd e = b.s.back();
        double dz = 1e300;
        for (const auto& z : p.zeros) dz = std::min(dz, std::abs(e - z));
        if (dz <= 0.05 * R) {
            ++at_zero;
            continue;
        }
        cd d = e - cd(r.asymptotes.centroid_value, 0);
        double ang = std::arg(d) * 180 / M_PI, best = 1e9;
        for (double a : r.asymptotes.angle_values)
            best = std::min(best, std::abs(std::remainder(ang - a, 360.0)));
        if (std::abs(d) >= 2.5 * R && best <= 15) ++at_infinity;
    }
    CHECK(at_zero == r.m);
    CHECK(at_infinity == r.n - r.m);
}

} // namespace

TEST_CASE("locus: traced branches of 20 seeded random loops up to order 10") {
    std::mt19937 rng(20261213);
    int max_order = 0;
    for (int i = 0; i < 20; ++i) {
        random_loop l = make_random(rng);
        core::context ctx;
        root_locus r = analyze(l.text, ctx, 400);
        max_order = std::max(max_order, r.n);
        check_trace(r, l.text);
    }
    CHECK(max_order >= 8); // the sample reaches high orders
}

TEST_CASE("locus: traced complementary loci (K < 0) of 10 seeded random loops") {
    std::mt19937 rng(6);
    for (int i = 0; i < 10; ++i) {
        random_loop l = make_random(rng);
        core::context ctx;
        root_locus r = analyze(l.text, ctx, 300, -1);
        check_trace(r, l.text + " (K < 0)");
    }
}

TEST_CASE("locus: a tenth-order locus traced with 2000 steps, and its complementary locus") {
    const char* g = "K*(s+1)*(s^2+2*s+5)/(s*(s+2)*(s+3)^2*(s^2+s+4)*(s^2+6*s+10)*(s+0.5)*(s+4))";
    core::context ctx;
    root_locus r = analyze(g, ctx, 2000);
    CHECK(r.n == 10);
    CHECK(r.trace.gains.size() == 2001);
    check_trace(r, g);
    core::context ctx2;
    root_locus c = analyze(g, ctx2, 400, -1);
    check_trace(c, std::string(g) + " (K < 0)");
    for (double k : c.trace.gains) CHECK(k <= 0);
}

TEST_CASE("locus: the grid is finest near break points") {
    // K/(s(s+1)(s+2)): the break-away gain 2 sqrt(3)/9 is a node, and the steps around it
    // are far smaller than the average
    core::context ctx;
    root_locus r = analyze("K/(s*(s+1)*(s+2))", ctx, 400);
    const auto& g = r.trace.gains;
    double kb = 2 * std::sqrt(3.0) / 9;
    auto it = std::lower_bound(g.begin(), g.end(), kb - 1e-15);
    REQUIRE(it != g.end());
    CHECK(*it == doctest::Approx(kb).epsilon(1e-14));
    size_t k = static_cast<size_t>(it - g.begin());
    REQUIRE(k > 0);
    REQUIRE(k + 1 < g.size());
    double average = g.back() / (g.size() - 1);
    CHECK(g[k + 1] - g[k] < 1e-3 * average);
    CHECK(g[k] - g[k - 1] < 1e-3 * average);
    // the crossing gain 6 is a node too
    CHECK(std::any_of(g.begin(), g.end(), [](double x) { return std::abs(x - 6) < 1e-12; }));
    check_trace(r, "K/(s(s+1)(s+2))");
}

TEST_CASE("locus: a branch through infinity when n = m") {
    // K(1 - s)/(s + 1): (1 - K) s + 1 + K = 0, the root leaves for -oo as K -> 1 and
    // comes back from +oo to the zero at 1
    core::context ctx;
    root_locus r = analyze("K*(1-s)/(s+1)", ctx, 200);
    REQUIRE(r.trace.branches.size() == 1);
    CHECK(r.trace.infinity_gain == doctest::Approx(1.0));
    CHECK(r.trace.branches[0].through_infinity);
    CHECK(std::abs(r.trace.branches[0].s.back() - cd(1, 0)) < 0.1);
    CHECK(r.trace.max_residual <= 1e-9);
}

TEST_CASE("locus: clusters of roots at a 20-fold pole and a 10-fold zero") {
    // ill-conditioned in the coefficients: the companion matrix is balanced and the roots
    // polished, so every traced point is still a root to 1e-9
    core::context ctx;
    root_locus r = analyze("K*(s+1)^10/(s+2)^20", ctx, 400);
    CHECK(r.n == 20);
    check_trace(r, "K*(s+1)^10/(s+2)^20");
}
