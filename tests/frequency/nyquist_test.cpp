// The Nyquist count from exact crossings and indentation arcs, against the Routh count.
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "frequency/margins.h"
#include "frequency/nyquist.h"
#include "stability/root_count.h"
#include "stability/routh.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace sdomain;

namespace {
GiNaC::ex parse_s(const std::string& g, core::context& ctx) {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    return core::parse(g, ctx, opt).value;
}

frequency::nyquist_result nyquist_of(const std::string& g) {
    core::context ctx;
    return frequency::analyze_nyquist(parse_s(g, ctx), 1, ctx, {});
}

// "lower..upper:Z" for every range, the ends to 6 digits
std::string ranges_of(const frequency::nyquist_result& r) {
    std::string out;
    char buf[64];
    for (const auto& g : r.ranges) {
        std::string lo =
            g.lower_infinite ? "-oo" : (std::snprintf(buf, sizeof buf, "%.6g", g.lower_value), buf);
        std::string hi =
            g.upper_infinite ? "oo" : (std::snprintf(buf, sizeof buf, "%.6g", g.upper_value), buf);
        out += (out.empty() ? "" : " ") + lo + ".." + hi + ":" + std::to_string(g.Z);
    }
    return out;
}
} // namespace

TEST_CASE("nyquist: 1/(s(s+1)(s+2)) is stable, 10/(s(s+1)(s+2)) has two closed-loop RHP poles") {
    auto r = nyquist_of("1/(s*(s+1)*(s+2))");
    CHECK(r.P == 0);
    REQUIRE(r.N);
    CHECK(*r.N == 0);
    CHECK(*r.Z == 0);
    CHECK(r.routh_agrees);
    auto r10 = nyquist_of("10/(s*(s+1)*(s+2))");
    CHECK(*r10.N == 2);
    CHECK(*r10.Z == 2);
    CHECK(r10.routh_agrees);
}

TEST_CASE("nyquist: an open-loop unstable loop with a zero, K(s+1)/(s(s-1)), is stable for K > 1") {
    auto r = nyquist_of("K*(s+1)/(s*(s-1))");
    CHECK(r.P == 1);
    CHECK(ranges_of(r) == "-oo..0:1 0..1:2 1..oo:0");
    CHECK(r.routh_agrees);
}

TEST_CASE("nyquist: poles at +-2j and the origin, 1/(s(s^2+4)): N = 2 from the indentation arcs") {
    auto r = nyquist_of("1/(s*(s^2+4))");
    CHECK(r.axis_poles == 3);
    REQUIRE(r.indentations.size() == 2);
    CHECK(*r.N == 2);
    CHECK(r.routh_agrees);
}

TEST_CASE("nyquist: type 2 and type 3 loops") {
    CHECK(*nyquist_of("1/(s^2*(s+1))").Z == 2);
    CHECK(*nyquist_of("(s+1)/s^2").Z == 0);
    auto r3 = nyquist_of("(s+1)^2/s^3");
    CHECK(*r3.Z == 0);
    CHECK(ranges_of(r3) == "-oo..0:1 0..0.5:2 0.5..oo:0");
}

TEST_CASE(
    "nyquist: a conditionally stable loop (Nise): stable for K < 15.61 and 67.51 < K < 163.6") {
    auto r = nyquist_of("K*(s^2+2*s+4)/(s*(s+4)*(s+6)*(s^2+7/5*s+1))");
    CHECK(ranges_of(r) ==
          "-oo..0:1 0..15.6106:0 15.6106..67.5126:2 67.5126..163.557:0 163.557..oo:2");
    CHECK(r.routh_agrees);
}

TEST_CASE(
    "nyquist: a biproper loop K(s-1)/(s+1): stable for -1 < K < 1, the split at K = 0 merged") {
    auto r = nyquist_of("K*(s-1)/(s+1)");
    CHECK(ranges_of(r) == "-oo..-1:1 -1..1:0 1..oo:1");
}

TEST_CASE("nyquist: the curve through -1 (closed-loop poles on the axis) gives no N") {
    auto r = nyquist_of("6/(s*(s+1)*(s+2))");
    CHECK_FALSE(r.N);
    CHECK(r.through_minus_one);
    CHECK(r.routh_agrees);
}

// --------------------------------------------------------------------------- property

namespace {

core::qpoly random_poly(std::mt19937& rng, int degree, bool monic_positive) {
    std::uniform_int_distribution<int> c(-6, 6);
    std::vector<GiNaC::numeric> co(degree + 1);
    for (int k = 0; k <= degree; ++k) co[k] = c(rng);
    if (co[degree].is_zero()) co[degree] = monic_positive ? 1 : 2;
    if (monic_positive && co[degree] < 0) co[degree] = -co[degree];
    return core::qpoly(co);
}

double scale_at(const core::qpoly& p, double w) {
    double s = 0;
    for (int k = 0; k <= p.degree(); ++k) s += std::abs(p.coeff(k).to_double()) * std::pow(w, k);
    return s;
}

} // namespace

TEST_CASE("nyquist property: 600 seeded random loops, Z from the count equals the Routh count") {
    std::mt19937 rng(16);
    std::uniform_int_distribution<int> pick(0, 99);
    int checked = 0, through = 0, with_axis = 0, unstable = 0;
    for (int i = 0; i < 600; ++i) {
        core::context ctx;
        GiNaC::ex s = ctx.s();
        int extra = 0;
        core::qpoly axis({GiNaC::numeric(1)});
        int roll = pick(rng);
        if (roll < 20) {
            extra = 1 + roll % 2; // poles at the origin
            std::vector<GiNaC::numeric> c(extra + 1, 0);
            c[extra] = 1;
            axis = core::qpoly(c);
        } else if (roll < 35) {
            int w = 1 + roll % 3; // a pair at +-jw
            axis = core::qpoly({GiNaC::numeric(w * w), 0, 1});
            extra = 2;
        }
        int n = std::uniform_int_distribution<int>(1, 8 - extra)(rng);
        int m = std::uniform_int_distribution<int>(0, n + extra)(rng);
        core::qpoly den = random_poly(rng, n, true) * axis;
        if (pick(rng) < 40) { // a stable part instead: factors s + a, s^2 + b s + c
            core::qpoly st({GiNaC::numeric(1)});
            for (int k = 0; k < n; ++k)
                st = st * core::qpoly(
                              {GiNaC::numeric(std::uniform_int_distribution<int>(1, 9)(rng)), 1});
            den = st * axis;
        }
        core::qpoly num = random_poly(rng, m, false);
        GiNaC::ex L = num.to_expr(s) / den.to_expr(s);
        frequency::open_loop loop;
        frequency::nyquist_result r;
        try {
            loop = frequency::make_open_loop(L, 1, ctx, {"nyquist", true, true});
            r = frequency::count_encirclements(loop, false);
        } catch (const sdomain::unsupported_error&) {
            continue; // L(jw) real for every w
        }
        ++checked;
        if (r.axis_poles > 0) ++with_axis;
        if (r.routh_rhp > 0) ++unstable;
        INFO("loop " << i << ": " << core::to_text(loop.L));
        if (r.N) {
            CHECK(*r.Z == r.routh_rhp);
            CHECK(r.routh_jw == 0);
        } else {
            ++through;
            CHECK(r.routh_jw > 0);
        }
        for (const auto& g : r.ranges) CHECK(g.Z == g.routh_rhp);
        // every crossing solves Im L(jw) = 0
        for (const auto& c : r.crossings) {
            double w = c.omega.value;
            CHECK(std::abs(r.split.I.eval_double(w)) <=
                  1e-12 * std::max(1.0, scale_at(r.split.I, w)));
        }
    }
    CHECK(checked >= 500);
    CHECK(with_axis >= 50);
    CHECK(unstable >= 100);
    CHECK(checked - unstable >= 100);
    MESSAGE("checked " << checked << " loops, " << with_axis << " with poles on the axis, "
                       << unstable << " unstable, " << through << " through -1");
}

TEST_CASE(
    "margins property: GM times K is the Routh critical gain, gain crossovers solve |L| = 1") {
    std::mt19937 rng(1616);
    int compared = 0;
    for (int i = 0; i < 150; ++i) {
        core::context ctx;
        GiNaC::ex s = ctx.s();
        int n = std::uniform_int_distribution<int>(2, 6)(rng);
        int m = std::uniform_int_distribution<int>(0, n - 1)(rng);
        // stable-ish open loops: roots with negative real parts
        core::qpoly den({GiNaC::numeric(1)});
        for (int k = 0; k < n; ++k)
            den = den *
                  core::qpoly({GiNaC::numeric(std::uniform_int_distribution<int>(1, 9)(rng)), 1});
        core::qpoly num({GiNaC::numeric(1)});
        for (int k = 0; k < m; ++k)
            num = num *
                  core::qpoly({GiNaC::numeric(std::uniform_int_distribution<int>(1, 9)(rng)), 1});
        GiNaC::ex K = ctx.parameter("K");
        GiNaC::ex L = K * num.to_expr(s) / den.to_expr(s);
        INFO("loop " << i << ": " << core::to_text(L));
        frequency::margins_result r;
        try {
            r = frequency::analyze_margins(L, 1, ctx, {});
        } catch (const sdomain::unsupported_error&) {
            continue;
        }
        stability::routh_options ro;
        ro.steps = false;
        stability::routh_result routh = stability::analyze_stability(L, 1, false, ctx, ro);
        // the stable K ranges agree, end by end
        std::vector<const frequency::gain_interval*> stable;
        for (const auto& g : r.gain_ranges)
            if (g.stable) stable.push_back(&g);
        std::vector<const stability::range_view*> rr;
        for (const auto& v : routh.ranges) rr.push_back(&v); // the stable ranges
        REQUIRE(stable.size() == rr.size());
        for (size_t k = 0; k < stable.size(); ++k) {
            CHECK(stable[k]->lower_infinite == !rr[k]->lower.has_value());
            CHECK(stable[k]->upper_infinite == !rr[k]->upper.has_value());
            if (!stable[k]->upper_infinite && rr[k]->upper)
                CHECK(stable[k]->upper_value == doctest::Approx(rr[k]->upper->value).epsilon(1e-9));
            if (!stable[k]->lower_infinite && rr[k]->lower)
                CHECK(stable[k]->lower_value == doctest::Approx(rr[k]->lower->value).epsilon(1e-9));
        }
        // GM(K)·K is the upper end of the stable range that starts at K = 0
        if (!r.gain_margin_infinite) {
            GiNaC::ex critical = GiNaC::normal(r.gain_margin * K);
            CHECK_FALSE(critical.has(K));
            CHECK(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(critical)).to_double() ==
                  doctest::Approx(r.gain_margin_value).epsilon(1e-12));
            ++compared;
        }
        // at K = 1: the gain crossovers solve |N(jw)|^2 = |D(jw)|^2
        core::context c1;
        frequency::margins_result r1 =
            frequency::analyze_margins(num.to_expr(c1.s()) / den.to_expr(c1.s()), 1, c1, {});
        for (const auto& g : r1.gain_crossovers) {
            double w = g.omega.value;
            core::qpoly f = r1.split.A - r1.split.M;
            CHECK(std::abs(f.eval_double(w)) <=
                  1e-12 * std::max(1.0, scale_at(r1.split.A, w) + scale_at(r1.split.M, w)));
        }
    }
    CHECK(compared >= 50);
}
