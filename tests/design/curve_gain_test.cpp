// The gain for a natural frequency (the circle |s| = wn) and for a real part (the line
// Re s = -sigma), exactly (issue 17 item 1, --wn and --sigma).
#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/parser.h"
#include "core/print.h"
#include "design/zeta_ray.h"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <random>

using namespace sdomain;

namespace {
GiNaC::ex parse_s(const std::string& g, core::context& ctx) {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    return core::parse(g, ctx, opt).value;
}

std::complex<double> value_of(const GiNaC::ex& e) {
    GiNaC::ex v = GiNaC::evalf(e);
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(v);
    return {n.real().to_double(), n.imag().to_double()};
}

// |D(s) + K N(s)| relative to the size of D's terms at s.
double residual(const design::zeta_result& r, std::complex<double> s, double K) {
    std::complex<double> dv = 0, nv = 0;
    double scale = 0;
    for (int k = r.loop.den.degree(); k >= 0; --k) dv = dv * s + r.loop.den.coeff(k).to_double();
    for (int k = r.loop.num.degree(); k >= 0; --k) nv = nv * s + r.loop.num.coeff(k).to_double();
    for (int k = 0; k <= r.loop.den.degree(); ++k)
        scale += std::abs(r.loop.den.coeff(k).to_double()) * std::pow(std::abs(s), k);
    return std::abs(dv + K * nv) / std::max(1.0, scale);
}

// The closed-loop poles at K, numerically.
std::vector<std::complex<double>> poles_at(const design::zeta_result& r, double k) {
    core::qpoly chr =
        r.loop.den + r.loop.num * GiNaC::numeric(static_cast<long>(std::llround(k * 1e6)), 1000000);
    std::vector<std::complex<double>> out;
    for (const auto& z : core::solve_numeric(core::squarefree_part(chr), 16).roots)
        out.push_back(core::to_complex(z));
    return out;
}

// A seeded random loop K*(s+z1)...(s+zm)/(s*(s+p1)...(s+p(n-1))).
std::string random_loop(std::mt19937& rng) {
    std::uniform_int_distribution<int> root(1, 9);
    int n = std::uniform_int_distribution<int>(2, 5)(rng),
        m = std::uniform_int_distribution<int>(0, n - 1)(rng);
    std::string den = "s", num = "K";
    for (int k = 1; k < n; ++k) den += "*(s+" + std::to_string(root(rng)) + ")";
    for (int k = 0; k < m; ++k) num += "*(s+" + std::to_string(root(rng)) + ")";
    return num + "/(" + den + ")";
}

// Sweep K over 1e-3 .. 1e3 (a grid off the round values, where double poles sit): every change of
// `count` not explained by `excused` must be bracketed by a gain found.
void sweep(const design::zeta_result& r, const std::function<int(double)>& count,
           const std::function<bool(double, double)>& excused) {
    double k0 = 1e-3;
    int c0 = count(k0);
    for (int step = 1; step <= 160; ++step) {
        double k1 = 1e-3 * std::pow(10.0, 6.0 * (step + 0.371) / 160);
        int c1 = count(k1);
        if (c1 != c0 && !excused(k0, k1)) {
            bool bracketed = false;
            for (const auto& g : r.gains)
                bracketed =
                    bracketed || (g.K.value >= k0 * (1 - 1e-9) && g.K.value <= k1 * (1 + 1e-9));
            CHECK_MESSAGE(bracketed,
                          "a crossing between K = " << k0 << " and " << k1 << " was missed");
        }
        k0 = k1;
        c0 = c1;
    }
}
} // namespace

TEST_CASE(
    "design: K/(s(s+1)(s+2)) with wn = 1 needs K = 3/2 + sqrt(5)/2 at zeta = 3/4 - sqrt(5)/4") {
    core::context ctx;
    auto r = design::gain_for_wn(parse_s("K/(s*(s+1)*(s+2))", ctx), GiNaC::numeric(1), ctx, false);
    REQUIRE(r.gains.size() == 1);
    CHECK(core::to_text(r.gains[0].K.exact) == "3/2 + sqrt(5)/2");
    CHECK(core::to_text(r.gains[0].zeta.exact) == "3/4 - sqrt(5)/4");
    CHECK(std::abs(value_of(r.gains[0].pole)) == doctest::Approx(1).epsilon(1e-14));
    CHECK(r.gains[0].dominant);
}

TEST_CASE("design: wn = 2/3 meets K/(s(s+1)(s+2)) at zeta = 1/2 (K = 28/27) and at s = -2/3 (K = "
          "8/27)") {
    core::context ctx;
    auto r =
        design::gain_for_wn(parse_s("K/(s*(s+1)*(s+2))", ctx), GiNaC::numeric(2, 3), ctx, false);
    REQUIRE(r.gains.size() == 2);
    CHECK(core::to_text(r.gains[0].K.exact) == "28/27");
    CHECK(core::to_text(r.gains[0].pole) == "-1/3 + I*sqrt(3)/3");
    CHECK(core::to_text(r.gains[1].K.exact) == "8/27");
    CHECK(core::to_text(r.gains[1].pole) == "-2/3");
    CHECK_FALSE(r.gains[1].dominant);
}

TEST_CASE("design: the line Re s = -1/3 meets K/(s(s+1)(s+2)) at K = 10/27 (real) and 28/27") {
    core::context ctx;
    auto r =
        design::gain_for_sigma(parse_s("K/(s*(s+1)*(s+2))", ctx), GiNaC::numeric(1, 3), ctx, false);
    REQUIRE(r.gains.size() == 2);
    CHECK(core::to_text(r.gains[0].K.exact) == "10/27");
    CHECK(core::to_text(r.gains[0].pole) == "-1/3");
    CHECK(core::to_text(r.gains[1].K.exact) == "28/27");
    CHECK(core::to_text(r.gains[1].pole) == "-1/3 + I*sqrt(3)/3");
    CHECK(core::to_text(r.gains[1].zeta.exact) == "1/2");
    CHECK(core::to_text(r.gains[1].wn.exact) == "2/3");
}

TEST_CASE("design: wn and sigma must be positive rational numbers") {
    core::context ctx;
    GiNaC::ex g = parse_s("K/(s*(s+1))", ctx);
    CHECK_THROWS_AS(design::gain_for_wn(g, GiNaC::numeric(0), ctx, false), sdomain::input_error);
    CHECK_THROWS_AS(design::gain_for_sigma(g, GiNaC::numeric(-1), ctx, false),
                    sdomain::input_error);
    CHECK_THROWS_AS(design::gain_for_wn(g, GiNaC::sqrt(GiNaC::ex(2)), ctx, false),
                    sdomain::unsupported_error);
}

TEST_CASE("design property: 120 seeded loops and wn: every K puts a pole on |s| = wn, and a sweep "
          "of K finds no crossing in the left half-plane that was missed") {
    std::mt19937 rng(1717);
    int found = 0;
    for (int i = 0; i < 120; ++i) {
        core::context ctx;
        std::string loop = random_loop(rng);
        GiNaC::numeric W(std::uniform_int_distribution<int>(1, 12)(rng),
                         std::uniform_int_distribution<int>(1, 4)(rng));
        INFO("loop " << loop << ", wn " << W);
        auto r = design::gain_for_wn(parse_s(loop, ctx), W, ctx, false);
        double w = W.to_double();
        for (const auto& g : r.gains) {
            ++found;
            std::complex<double> s = value_of(g.pole);
            CHECK(std::abs(s) == doctest::Approx(w).epsilon(1e-12));
            CHECK(s.real() < 0);
            CHECK(residual(r, s, g.K.value) <= 1e-12);
        }
        if (i % 2 != 0) continue;
        // poles inside the circle in the left half-plane: the count changes where a pole
        // crosses the circle there, or where one crosses the imaginary axis (then the count
        // of right half-plane poles changes too)
        auto inside = [&](double k) {
            int c = 0;
            for (auto z : poles_at(r, k)) c += z.real() < 0 && std::abs(z) < w;
            return c;
        };
        auto rhp = [&](double k) {
            int c = 0;
            for (auto z : poles_at(r, k)) c += z.real() >= -1e-12;
            return c;
        };
        sweep(r, inside, [&](double k0, double k1) { return rhp(k0) != rhp(k1); });
    }
    CHECK(found >= 60);
}

TEST_CASE("design property: 120 seeded loops and sigma: every K puts a pole on Re s = -sigma, and "
          "a sweep of K finds no crossing of the line that was missed") {
    std::mt19937 rng(1718);
    int found = 0;
    for (int i = 0; i < 120; ++i) {
        core::context ctx;
        std::string loop = random_loop(rng);
        GiNaC::numeric S(std::uniform_int_distribution<int>(1, 12)(rng),
                         std::uniform_int_distribution<int>(1, 4)(rng));
        INFO("loop " << loop << ", sigma " << S);
        auto r = design::gain_for_sigma(parse_s(loop, ctx), S, ctx, false);
        for (const auto& g : r.gains) {
            ++found;
            std::complex<double> s = value_of(g.pole);
            CHECK(s.real() == doctest::Approx(-S.to_double()).epsilon(1e-12));
            CHECK(residual(r, s, g.K.value) <= 1e-12);
        }
        if (i % 2 != 0) continue;
        auto left = [&](double k) {
            int c = 0;
            for (auto z : poles_at(r, k)) c += z.real() < -S.to_double();
            return c;
        };
        sweep(r, left, [](double, double) { return false; });
    }
    CHECK(found >= 60);
}

TEST_CASE("design: an improper loop is refused, not a division by zero (fuzz)") {
    core::context ctx;
    CHECK_THROWS_AS(design::gain_for_sigma(parse_s("5*K*s*(s+5)*(s^2+6*s+8)/(s+1)", ctx),
                                           GiNaC::numeric(1), ctx, false),
                    sdomain::unsupported_error);
}

TEST_CASE("design: --pole at a pole of the loop is bad input, not a failed check (fuzz)") {
    core::context ctx;
    CHECK_THROWS_AS(
        design::gain_for_pole(parse_s("K*(s-7)/(s+2)", ctx), GiNaC::numeric(-2), ctx, false),
        sdomain::input_error);
}

TEST_CASE("design: a reducible quadratic condition (u + 2)(8u - 163) has the rational root u = "
          "163/8, not a division by zero in Q(sqrt d) (fuzz)") {
    core::context ctx;
    auto r = design::gain_for_sigma(parse_s("K*(s^2+6*s+7)/((s+1/8)*s*(s+1))", ctx),
                                    GiNaC::numeric(3), ctx, false);
    REQUIRE(r.gains.size() == 1);
    CHECK(core::to_text(r.gains[0].K.exact) == "9165/1432");
    CHECK(core::to_text(r.gains[0].pole) == "-3 + I*sqrt(326)/4");
}
