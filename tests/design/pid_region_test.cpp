// PID stabilising sets (issue 17 item 5): regions derived by hand with Routh, and a seeded
// check of the exact membership against numeric roots (Eigen) at random points.
#include "design/pid_region.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace sdomain;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

ex plant(const std::string& text, core::context& ctx) {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    return core::parse(text, ctx, o).value;
}

design::pid_region_result region(const std::string& g, design::pid_fixed fixed,
                                 const numeric& value, core::context& ctx) {
    return design::pid_region(plant(g, ctx), fixed, value, ctx, true);
}

bool same_poly(const ex& a, const ex& b) {
    return GiNaC::expand(a - b).is_zero();
}

// The curve f = 0 is among the boundary curves (up to a constant factor), of this kind.
bool has_curve(const design::pid_region_result& r, const ex& f, const std::string& kind) {
    for (const auto& c : r.boundary) {
        ex q = GiNaC::normal(c.f / f);
        if (GiNaC::is_a<numeric>(q) && c.kind == kind) return true;
    }
    return false;
}

// |f(x, y)| against the size of its terms: is (x, y) within `rel` of the curve?
bool near_curve(const ex& f0, const GiNaC::exmap& at, double rel) {
    ex f = GiNaC::expand(f0);
    double value = 0, size = 0;
    auto term = [&](const ex& t) {
        double v = GiNaC::ex_to<numeric>(GiNaC::evalf(t.subs(at))).to_double();
        value += v;
        size += std::abs(v);
    };
    if (GiNaC::is_a<GiNaC::add>(f))
        for (const auto& t : f) term(t);
    else
        term(f);
    return std::abs(value) <= rel * std::max(size, 1.0);
}

// At `points` random rational points of the box: the conditions (exact), `truth` (the hand
// derivation) and the numeric roots agree; points within 1e-9 of a boundary are skipped.
template <class Truth>
int check_box(const design::pid_region_result& r, double x0, double x1, double y0, double y1,
              int points, unsigned seed, Truth truth, const std::vector<ex>& curves) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> ux(static_cast<int>(x0 * 1000), static_cast<int>(x1 * 1000));
    std::uniform_int_distribution<int> uy(static_cast<int>(y0 * 1000), static_cast<int>(y1 * 1000));
    int checked = 0, stable = 0;
    for (int t = 0; t < points; ++t) {
        numeric x = numeric(ux(rng)) / 1000, y = numeric(uy(rng)) / 1000;
        GiNaC::exmap at{{r.x, x}, {r.y, y}};
        bool skip = false;
        for (const auto& f : curves) skip = skip || near_curve(f, at, 1e-9);
        double m = design::pid_max_real_part(r, x.to_double(), y.to_double());
        if (skip || std::isnan(m)) continue;
        bool exact = design::pid_region_contains(r, x, y);
        INFO("at " << r.x << " = " << x << ", " << r.y << " = " << y << ": max Re " << m);
        CHECK(exact == truth(x.to_double(), y.to_double()));
        CHECK(exact == (m < 0));
        ++checked;
        stable += exact;
    }
    CHECK(stable > points / 20); // the box holds stable points too
    return checked;
}

} // namespace

TEST_CASE("design pid: 1/((s+1)(s+2)(s+3)) with Kd = 1 is 0 < Ki < (66 - Kp)(Kp + 6)/36") {
    // A(s) = s^4 + 6 s^3 + 12 s^2 + (6 + Kp) s + Ki; Routh: b1 = (66 - Kp)/6, b2 = Ki,
    // c1 = (b1 (6 + Kp) - 6 Ki)/b1, d1 = Ki: stable iff Ki > 0 and 36 Ki < (66 - Kp)(Kp + 6)
    // (which gives -6 < Kp < 66): bounded, 0 < Ki <= 36 (at Kp = 30).
    core::context ctx;
    auto r = region("1/((s+1)*(s+2)*(s+3))", design::pid_fixed::kd, 1, ctx);
    const ex s = ctx.s(), kp = r.kp, ki = r.ki;
    CHECK(same_poly(r.characteristic, pow(s, 4) + 6 * pow(s, 3) + 12 * s * s + (6 + kp) * s + ki));
    CHECK(r.x.is_equal(kp));
    CHECK(r.y.is_equal(ki));
    REQUIRE(r.routh.conditions.exact);
    CHECK(r.routh.conditions.conditions.size() == 2);
    const ex parabola = 36 * ki + kp * kp - 60 * kp - 396;
    CHECK(r.boundary.size() == 2);
    CHECK(has_curve(r, ki, "real_root"));
    CHECK(has_curve(r, parabola, "complex_root"));
    REQUIRE(r.empty);
    CHECK_FALSE(*r.empty);
    REQUIRE(r.bounded);
    CHECK(*r.bounded);
    REQUIRE(r.sample);
    CHECK(design::pid_region_contains(r, r.sample->first, r.sample->second));
    CHECK(design::pid_region_contains(r, 30, 35));
    CHECK_FALSE(design::pid_region_contains(r, 30, 37));
    CHECK_FALSE(design::pid_region_contains(r, 67, 1));
    CHECK(r.plot_command.find("plot region") != std::string::npos);
    CHECK(r.plot_command.find("--subs Kd=1 --x Kp --y Ki") != std::string::npos);
    auto truth = [](double x, double y) { return y > 0 && 36 * y < (66 - x) * (x + 6); };
    int n = check_box(r, -20, 80, -10, 50, 1500, 20261222u, truth, {ki, parabola});
    CHECK(n >= 1000);
}

TEST_CASE(
    "design pid: 1/((s+1)(s+2)(s+3)) with Ki = 1 is unbounded in Kd, one hyperbola bounds it") {
    // A(s) = s^4 + 6 s^3 + (11 + Kd) s^2 + (6 + Kp) s + 1; b1 = (6 Kd + 60 - Kp)/6, b2 = 1,
    // b1 c1 = b1 (6 + Kp) - 6: stable iff Kp < 6 Kd + 60 and (6 Kd + 60 - Kp)(Kp + 6) > 36.
    // On b1 = 0 the second fails (b1 c1 = -6): only the hyperbola is the boundary.
    core::context ctx;
    auto r = region("1/((s+1)*(s+2)*(s+3))", design::pid_fixed::ki, 1, ctx);
    const ex kp = r.kp, kd = r.kd;
    CHECK(r.y.is_equal(kd));
    const ex hyperbola = (6 * kd + 60 - kp) * (kp + 6) - 36;
    CHECK(r.boundary.size() == 1);
    CHECK(has_curve(r, hyperbola, "complex_root"));
    REQUIRE(r.bounded);
    CHECK_FALSE(*r.bounded);
    REQUIRE(r.sample);
    auto truth = [](double x, double y) {
        return x < 6 * y + 60 && (6 * y + 60 - x) * (x + 6) > 36;
    };
    int n = check_box(r, -20, 80, -20, 20, 1500, 17u, truth, {hyperbola, kp - 6 * kd - 60});
    CHECK(n >= 1000);
}

TEST_CASE("design pid: 1/(s^2+3s+2) with Kd = 1 is 0 < Ki < 4 Kp + 8 (unbounded)") {
    // A(s) = s^3 + 4 s^2 + (2 + Kp) s + Ki; b1 = (4 (2 + Kp) - Ki)/4, c1 = Ki.
    core::context ctx;
    auto r = region("1/(s^2+3*s+2)", design::pid_fixed::kd, 1, ctx);
    const ex kp = r.kp, ki = r.ki;
    CHECK(has_curve(r, ki, "real_root"));
    CHECK(has_curve(r, ki - 4 * kp - 8, "complex_root"));
    REQUIRE(r.bounded);
    CHECK_FALSE(*r.bounded);
    auto truth = [](double x, double y) { return y > 0 && y < 4 * x + 8; };
    int n = check_box(r, -10, 30, -20, 100, 1200, 5u, truth, {ki, ki - 4 * kp - 8});
    CHECK(n >= 1000);
}

TEST_CASE("design pid: a non-minimum-phase (1 - s)/(s + 1) with Kd = 1 has no stable gains") {
    // A(s) = -s^3 + (2 - Kp) s^2 + (1 + Kp - Ki) s + Ki: all coefficients negative needs
    // Kp > 2, Ki > 1 + Kp and Ki < 0 at once.
    core::context ctx;
    auto r = region("(1-s)/(s+1)", design::pid_fixed::kd, 1, ctx);
    REQUIRE(r.empty);
    CHECK(*r.empty);
    CHECK_FALSE(r.sample);
    CHECK(r.boundary.empty());
    CHECK_FALSE(design::pid_region_contains(r, 3, 5));
}

TEST_CASE(
    "design pid: a free parameter in G is unsupported, named; a fixed gain must be rational") {
    core::context ctx;
    try {
        region("1/(s+a)", design::pid_fixed::kd, 1, ctx);
        FAIL("no error");
    } catch (const unsupported_error& e) {
        CHECK(std::string(e.what()).find("parameter a") != std::string::npos);
    }
    core::context c2;
    ex g = plant("1/(s+1)", c2);
    CHECK_THROWS_AS(design::pid_region(g, design::pid_fixed::kd, GiNaC::sqrt(ex(2)), c2, false),
                    input_error);
}

TEST_CASE("design pid: Ki = 0 is a PD controller, without a root at s = 0 for every gain") {
    // C(s) = Kd s + Kp: A(s) = D + (Kd s + Kp) N = s^2 + (3 + Kd) s + Kp + 2, stable iff
    // Kd > -3 and Kp > -2 (s*D would have added a root at s = 0: never stable).
    core::context ctx;
    auto r = region("1/((s+1)*(s+2))", design::pid_fixed::ki, 0, ctx);
    const ex s = ctx.s(), kp = r.kp, kd = r.kd;
    CHECK(r.pd);
    CHECK(same_poly(r.characteristic, s * s + (3 + kd) * s + kp + 2));
    REQUIRE(r.empty);
    CHECK_FALSE(*r.empty);
    CHECK(has_curve(r, kd + 3, "complex_root"));
    CHECK(has_curve(r, kp + 2, "real_root"));
    auto truth = [](double x, double y) { return x > -2 && y > -3; };
    CHECK(check_box(r, -10, 10, -10, 10, 1000, 11u, truth, {kp + 2, kd + 3}) >= 900);
}

TEST_CASE(
    "design pid: Kd = -1 on 1/(s+1) drops the degree on Kp = -1 (an infinite-root boundary)") {
    // A(s) = s (s + 1) + (-s^2 + Kp s + Ki) = (1 + Kp) s + Ki: stable iff Ki (1 + Kp) > 0.
    core::context ctx;
    auto r = region("1/(s+1)", design::pid_fixed::kd, -1, ctx);
    const ex kp = r.kp, ki = r.ki;
    CHECK(has_curve(r, kp + 1, "infinite_root"));
    CHECK(has_curve(r, ki, "real_root"));
    REQUIRE(r.bounded);
    CHECK_FALSE(*r.bounded);
    CHECK(design::pid_region_contains(r, -2, -1));
    CHECK_FALSE(design::pid_region_contains(r, -2, 1));
}

TEST_CASE("design pid: irrational coefficients in G are unsupported (not an internal error)") {
    core::context ctx;
    CHECK_THROWS_AS(region("1/(s^2+sqrt(2)*s+1)", design::pid_fixed::kd, 1, ctx),
                    unsupported_error);
}

TEST_CASE("design pid: an unstable mode cancelled inside G stays in A(s), so no gains stabilise") {
    core::context ctx;
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    o.track_cancellations = true;
    core::parsed p = core::parse("(s-1)/((s-1)*(s+2))", ctx, o);
    auto r = design::pid_region(p.value, design::pid_fixed::kd, 1, ctx, false, p.cancellations);
    const ex s = ctx.s();
    CHECK(same_poly(r.hidden_factor, s - 1));
    CHECK(same_poly(r.characteristic, (2 * s * s + (2 + r.kp) * s + r.ki) * (s - 1)));
    REQUIRE(r.empty);
    CHECK(*r.empty);
}

TEST_CASE("design pid: an improper plant is refused, not a 40 s decomposition (fuzz)") {
    core::context ctx;
    CHECK_THROWS_AS(region("(s^2+6*s+3)*(s+2)/((s-5)*s)", design::pid_fixed::kd, numeric(1), ctx),
                    sdomain::unsupported_error);
}
