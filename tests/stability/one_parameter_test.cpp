// One parameter: exact stable ranges, their ends, and the conditions (DESIGN.md §6), with
// a seeded property test on random families p(s) + K q(s) against Eigen's roots.
#include "stability/routh.h"

#include "core/assumptions.h"
#include "core/context.h"
#include "core/parser.h"
#include "core/print.h"

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <random>

using namespace sdomain;
using GiNaC::ex;

namespace {

stability::routh_result routh_of(const std::string& text, core::context& ctx,
                                 const std::vector<std::string>& assume = {}) {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    ex p = core::parse(text, ctx, o).value;
    for (const auto& a : assume) core::add_assumption(ctx, a);
    return stability::analyze_routh(p, ctx);
}

// Roots of sum c[i] s^i (doubles, lowest first) by Eigen; the largest real part, and the
// counts with a margin (false when a root is too close to the axis to call).
bool eigen_counts(std::vector<double> c, stability::root_counts& out, double& max_re) {
    while (!c.empty() && c.back() == 0) c.pop_back();
    out = stability::root_counts{};
    max_re = -1e300;
    int n = static_cast<int>(c.size()) - 1;
    if (n < 1) return true;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) C(0, i) = -c[n - 1 - i] / c[n];
    for (int i = 1; i < n; ++i) C(i, i - 1) = 1;
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
    bool clear = true;
    for (int i = 0; i < n; ++i) {
        std::complex<double> z = es.eigenvalues()[i];
        max_re = std::max(max_re, z.real());
        if (std::abs(z.real()) < 1e-7 * std::max(1.0, std::abs(z))) {
            clear = false;
            ++out.jw;
        } else if (z.real() > 0) {
            ++out.rhp;
        } else {
            ++out.lhp;
        }
    }
    return clear;
}

std::vector<double> coefficients_at(const stability::routh_result& r, double k) {
    // lowest power first
    std::vector<double> c;
    const ex& K = r.parameters[0];
    for (int i = 0; i <= r.polynomial.degree(); ++i) {
        ex v = GiNaC::evalf(r.polynomial.coeff(i).subs(K == k));
        c.push_back(GiNaC::ex_to<GiNaC::numeric>(v).to_double());
    }
    return c;
}

std::vector<std::string> texts(const stability::routh_result& r) {
    std::vector<std::string> out;
    for (const auto& c : r.conditions.conditions) out.push_back(c.text);
    return out;
}

} // namespace

TEST_CASE("stability: K/(s(s+1)(s+2)), the course's gain range") {
    core::context ctx;
    auto r = routh_of("s^3+3*s^2+2*s+K", ctx);
    REQUIRE(r.one_parameter);
    REQUIRE(r.ranges.size() == 1);
    CHECK(r.ranges[0].lower->text == "0");
    CHECK(r.ranges[0].upper->text == "6");
    CHECK(r.ranges[0].lower_open);
    CHECK(r.ranges[0].upper_open);
    CHECK(texts(r) == std::vector<std::string>{"K > 0", "K < 6"});
    REQUIRE(r.boundary.size() == 2);
    CHECK(r.boundary[0].gain.text == "0");
    CHECK(r.boundary[0].kinds == std::vector<std::string>{"origin"});
    CHECK(r.boundary[1].gain.text == "6");
    CHECK(r.boundary[1].kinds == std::vector<std::string>{"imaginary_axis"});
    REQUIRE(r.boundary[1].omega.size() == 1);
    CHECK(r.boundary[1].omega[0] == "sqrt(2)");
    CHECK(!r.stable.has_value());
    CHECK(!r.roots.has_value()); // the counts change with K
}

TEST_CASE("stability: one-parameter ends of every kind") {
    SUBCASE("a degree drop at the end is stable: K s^3 + s^2 + s + 1, 0 <= K < 1") {
        core::context ctx;
        auto r = routh_of("K*s^3+s^2+s+1", ctx);
        REQUIRE(r.ranges.size() == 1);
        CHECK(r.ranges[0].lower->text == "0");
        CHECK(!r.ranges[0].lower_open);
        CHECK(r.ranges[0].upper->text == "1");
        CHECK(r.ranges[0].upper_open);
        CHECK(texts(r) == std::vector<std::string>{"K >= 0", "K < 1"});
        CHECK(r.boundary[0].kinds == std::vector<std::string>{"infinity"});
        CHECK(r.boundary[1].omega[0] == "1");
    }
    SUBCASE("an undefined coefficient: s^2 + s/K + 1 is stable for K > 0") {
        core::context ctx;
        auto r = routh_of("s^2+s/K+1", ctx);
        REQUIRE(r.ranges.size() == 1);
        CHECK(r.ranges[0].lower->text == "0");
        CHECK(r.ranges[0].lower_open);
        CHECK(!r.ranges[0].upper);
        CHECK(r.boundary[0].kinds == std::vector<std::string>{"undefined"});
    }
    SUBCASE("a radical end: s(s+1)(s+2)(s+3)(s+4) + K, 0 < K < 150 sqrt(1129) - 5010") {
        core::context ctx;
        auto r = routh_of("s*(s+1)*(s+2)*(s+3)*(s+4)+K", ctx);
        REQUIRE(r.ranges.size() == 1);
        core::parse_options o;
        o.where = core::domain::constants;
        ex want = core::parse("150*sqrt(1129) - 5010", ctx, o).value;
        ex got = core::parse(r.ranges[0].upper->text, ctx, o).value;
        CHECK(GiNaC::normal(GiNaC::expand(want - got)).is_zero());
        CHECK(r.ranges[0].upper->value == doctest::Approx(30.06).epsilon(1e-3));
        // the crossing frequency is exact too, and a root of p there
        REQUIRE(r.boundary.size() == 2);
        CHECK(r.boundary[1].exact);
    }
    SUBCASE("an algebraic end of degree 3: CRootOf with its polynomial and interval") {
        core::context ctx;
        auto r = routh_of("s*(s+1)*(s+2)*(s+3)*(s+4)*(s+5)*(s+6)+K", ctx);
        REQUIRE(r.ranges.size() == 1);
        const auto& up = *r.ranges[0].upper;
        CHECK(up.algebraic);
        CHECK(up.text.rfind("CRootOf(", 0) == 0);
        CHECK(up.value == doctest::Approx(665.374243858736));
        // the conditions bound K by the same root; the polynomial form is given as well
        REQUIRE(r.conditions.conditions.size() == 2);
        CHECK(!r.conditions.polynomial_form.empty());
        CHECK(r.boundary[1].omega_value[0] == doctest::Approx(0.6832015791909534));
    }
    SUBCASE("assumptions restrict the set: K > 1 gives 1 < K < 6") {
        core::context ctx;
        auto r = routh_of("s^3+3*s^2+2*s+K", ctx, {"K>1"});
        REQUIRE(r.ranges.size() == 1);
        CHECK(r.ranges[0].lower->text == "1");
        CHECK(r.ranges[0].upper->text == "6");
        CHECK(r.boundary[0].kinds == std::vector<std::string>{"assumption"});
        // only the upper bound is needed under the assumption
        CHECK(texts(r) == std::vector<std::string>{"K < 6"});
    }
    SUBCASE("stable for every K: s^2 + s + K^2 + 1") {
        core::context ctx;
        auto r = routh_of("s^2+s+K^2+1", ctx);
        REQUIRE(r.stable.has_value());
        CHECK(*r.stable);
        CHECK(r.conditions.conditions.empty());
        REQUIRE(r.roots);
        CHECK(r.roots->lhp == 2);
    }
    SUBCASE("never stable: (s^2 + 1)(s + K)") {
        core::context ctx;
        auto r = routh_of("(s^2+1)*(s+K)", ctx);
        REQUIRE(r.stable.has_value());
        CHECK(!*r.stable);
        CHECK(texts(r) == std::vector<std::string>{"False"});
        CHECK(r.ranges.empty());
    }
    SUBCASE("two separate ranges: a union of intervals") {
        core::context ctx;
        // (s + 1)(s^2 + (K^2 - 4K + 3)s + 1): stable iff (K-1)(K-3) > 0
        auto r = routh_of("(s+1)*(s^2+(K^2-4*K+3)*s+1)", ctx);
        REQUIRE(r.ranges.size() == 2);
        CHECK(!r.ranges[0].lower);
        CHECK(r.ranges[0].upper->text == "1");
        CHECK(r.ranges[1].lower->text == "3");
        CHECK(!r.ranges[1].upper);
        // one condition: the factor (K - 1)(K - 3) > 0 is not a conjunction of bounds
        REQUIRE(r.conditions.conditions.size() >= 1);
        for (double k : {-5.0, 0.0, 0.9, 3.1, 10.0})
            for (const auto& c : r.conditions.conditions)
                CHECK(stability::holds_at(c, {{r.parameters[0], k}}));
        bool excluded = false;
        for (const auto& c : r.conditions.conditions)
            excluded = excluded || !stability::holds_at(c, {{r.parameters[0], 2.0}});
        CHECK(excluded);
    }
}

TEST_CASE("stability: random families p(s) + K q(s) against Eigen's roots") {
    std::mt19937 rng(424242);
    auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    int families = 0, samples = 0, ends = 0;
    for (int trial = 0; trial < 160; ++trial) {
        int d = uni(1, 8);
        std::string p, q;
        for (int i = d; i >= 0; --i) {
            int a = i == d ? uni(1, 3) : (uni(0, 3) == 0 ? 0 : uni(-2, 6));
            if (a) p += (a < 0 ? "" : "+") + std::to_string(a) + "*s^" + std::to_string(i);
        }
        int dq = uni(0, d);
        for (int i = dq; i >= 0; --i) {
            int b = uni(0, 2) == 0 ? 0 : uni(-3, 3);
            if (b) q += (b < 0 ? "" : "+") + std::to_string(b) + "*s^" + std::to_string(i);
        }
        if (q.empty()) q = "+1";
        std::string text = "(" + p + ")+K*(" + q + ")";
        core::context ctx;
        auto r = routh_of(text, ctx);
        if (!r.one_parameter) continue; // K cancelled
        ++families;
        INFO("family " << text);
        // Every open cell: the exact counts at its sample equal Eigen's.
        for (const auto& c : r.cells) {
            if (c.point || !c.counts) continue;
            core::parse_options o;
            o.where = core::domain::constants;
            double k =
                GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(core::parse(c.sample, ctx, o).value))
                    .to_double();
            stability::root_counts e;
            double max_re;
            if (!eigen_counts(coefficients_at(r, k), e, max_re)) continue;
            INFO("K = " << k);
            CHECK(e.rhp == c.counts->rhp);
            CHECK(e.lhp == c.counts->lhp);
            CHECK(c.counts->jw == 0);
            ++samples;
        }
        // Inside every range and between ranges: the verdict agrees with the roots.
        for (const auto& rg : r.ranges) {
            double lo = rg.lower ? rg.lower->value : -1e6, hi = rg.upper ? rg.upper->value : 1e6;
            if (rg.lower && rg.upper && hi - lo < 1e-6) continue;
            double inside = rg.lower && rg.upper ? 0.5 * (lo + hi) : rg.lower ? lo + 1 : hi - 1;
            stability::root_counts e;
            double max_re;
            if (eigen_counts(coefficients_at(r, inside), e, max_re)) {
                INFO("inside at K = " << inside);
                CHECK(e.rhp == 0);
                CHECK(max_re < 0);
                ++samples;
            }
            // the ends: a root on the axis there, or the degree drops, or undefined
            for (const auto* end : {&rg.lower, &rg.upper}) {
                if (!*end) continue;
                double k = (*end)->value;
                auto cf = coefficients_at(r, k);
                double lead = cf.back(), scale = 0;
                for (double x : cf) scale = std::max(scale, std::abs(x));
                stability::root_counts e2;
                double mr;
                eigen_counts(cf, e2, mr);
                bool on_axis = std::abs(mr) < 1e-5 * std::max(1.0, scale);
                bool drop = std::abs(lead) < 1e-9 * std::max(1.0, scale);
                INFO("end at K = " << k << " max Re " << mr);
                CHECK((on_axis || drop || std::isnan(mr) || cf.size() < 2));
                ++ends;
            }
        }
        // Just outside each finite end that is not itself stable: not stable.
        for (const auto& rg : r.ranges) {
            if (rg.upper && rg.upper_open) {
                double k = rg.upper->value + 1e-3 * std::max(1.0, std::abs(rg.upper->value));
                bool in_next = false;
                for (const auto& o : r.ranges)
                    if (o.lower && o.lower->value <= k && (!o.upper || o.upper->value >= k))
                        in_next = true;
                stability::root_counts e;
                double mr;
                if (!in_next && eigen_counts(coefficients_at(r, k), e, mr)) {
                    INFO("just above the end " << rg.upper->text);
                    CHECK(mr > 0);
                }
            }
        }
        // The conditions agree with the ranges at random points.
        if (r.conditions.form == "conjunction")
            for (int t = 0; t < 20; ++t) {
                double k = std::uniform_real_distribution<double>(-50, 50)(rng);
                bool in = false;
                for (const auto& rg : r.ranges)
                    if ((!rg.lower || k > rg.lower->value) && (!rg.upper || k < rg.upper->value))
                        in = true;
                bool all = true;
                for (const auto& c : r.conditions.conditions)
                    all = all && stability::holds_at(c, {{r.parameters[0], k}});
                INFO("conditions at K = " << k);
                CHECK(all == in);
            }
    }
    CHECK(families > 120);
    CHECK(samples > 300);
    CHECK(ends > 30);
}
