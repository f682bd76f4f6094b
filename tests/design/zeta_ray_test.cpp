// The gain for a damping ratio on the zeta-ray, and for a closed-loop pole (issue 17 item 1).
#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/parser.h"
#include "core/print.h"
#include "design/zeta_ray.h"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>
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
} // namespace

TEST_CASE(
    "design: K/(s(s+1)(s+2)) with zeta = 1/2 needs K = 28/27, poles -1/3 +- j sqrt(3)/3 and -7/3") {
    core::context ctx;
    auto r =
        design::gain_for_zeta(parse_s("K/(s*(s+1)*(s+2))", ctx), GiNaC::numeric(1, 2), ctx, false);
    REQUIRE(r.gains.size() == 1);
    const auto& g = r.gains[0];
    CHECK(core::to_text(g.K.exact) == "28/27");
    CHECK(core::to_text(g.wn.exact) == "2/3");
    CHECK(core::to_text(g.pole) == "-1/3 + I*sqrt(3)/3");
    REQUIRE(g.others.size() == 1);
    CHECK(core::to_text(g.others[0]) == "-7/3");
    CHECK(g.dominant);
}

TEST_CASE("design: zeta = 1 is the break-away point -1 + sqrt(3)/3 with K = 2 sqrt(3)/9") {
    core::context ctx;
    auto r =
        design::gain_for_zeta(parse_s("K/(s*(s+1)*(s+2))", ctx), GiNaC::numeric(1), ctx, false);
    REQUIRE(r.gains.size() == 1);
    CHECK(r.gains[0].K.value == doctest::Approx(2 * std::sqrt(3.0) / 9));
    CHECK(value_of(r.gains[0].pole).real() == doctest::Approx(-1 + std::sqrt(3.0) / 3));
}

TEST_CASE("design: a zeta outside 0 < zeta <= 1 is bad input") {
    core::context ctx;
    GiNaC::ex g = parse_s("K/(s*(s+1))", ctx);
    CHECK_THROWS_AS(design::gain_for_zeta(g, GiNaC::numeric(0), ctx, false), sdomain::input_error);
    CHECK_THROWS_AS(design::gain_for_zeta(g, GiNaC::numeric(3, 2), ctx, false),
                    sdomain::input_error);
}

TEST_CASE("design: the pole j sqrt(2) of K/(s(s+1)(s+2)) needs K = 6; -1 + j is off the locus") {
    core::context ctx;
    GiNaC::ex g = parse_s("K/(s*(s+1)*(s+2))", ctx);
    auto on = design::gain_for_pole(g, GiNaC::I * GiNaC::sqrt(GiNaC::ex(2)), ctx, false);
    CHECK(on.on_locus);
    CHECK(core::to_text(on.K) == "6");
    auto off = design::gain_for_pole(g, -1 + GiNaC::I, ctx, false);
    CHECK_FALSE(off.on_locus);
}

TEST_CASE("design property: 300 seeded loops and zeta in (0, 1): every K puts a closed-loop pole "
          "on the ray") {
    std::mt19937 rng(17);
    std::uniform_int_distribution<int> root(1, 9), zden(2, 12);
    int found = 0;
    for (int i = 0; i < 300; ++i) {
        core::context ctx;
        int n = std::uniform_int_distribution<int>(2, 6)(rng),
            m = std::uniform_int_distribution<int>(0, n - 1)(rng);
        std::string den = "s", num = "K";
        for (int k = 1; k < n; ++k) den += "*(s+" + std::to_string(root(rng)) + ")";
        for (int k = 0; k < m; ++k) num += "*(s+" + std::to_string(root(rng)) + ")";
        int d = zden(rng);
        GiNaC::numeric zeta(std::uniform_int_distribution<int>(1, d - 1)(rng), d);
        GiNaC::ex G = parse_s(num + "/(" + den + ")", ctx);
        INFO("loop " << num << "/(" << den << "), zeta " << zeta);
        auto r = design::gain_for_zeta(G, zeta, ctx, false);
        for (const auto& g : r.gains) {
            ++found;
            std::complex<double> s = value_of(g.pole);
            CHECK(s.real() / std::abs(s) == doctest::Approx(-zeta.to_double()).epsilon(1e-12));
            // D(s) + K N(s) = 0 at the pole, relative to the size of the terms
            std::complex<double> dv = 0, nv = 0;
            double scale = 0;
            for (int k = r.loop.den.degree(); k >= 0; --k)
                dv = dv * s + r.loop.den.coeff(k).to_double();
            for (int k = r.loop.num.degree(); k >= 0; --k)
                nv = nv * s + r.loop.num.coeff(k).to_double();
            for (int k = 0; k <= r.loop.den.degree(); ++k)
                scale += std::abs(r.loop.den.coeff(k).to_double()) * std::pow(std::abs(s), k);
            CHECK(std::abs(dv + g.K.value * nv) <= 1e-12 * std::max(1.0, scale));
        }
        // a numeric sweep of K: the number of closed-loop poles less damped than zeta (above
        // the ray) changes only where a pole crosses the ray, so every change brackets a K found
        if (i % 3 != 0) continue;
        auto above = [&](double k) {
            core::qpoly chr =
                r.loop.den +
                r.loop.num * GiNaC::numeric(static_cast<long>(std::llround(k * 1e6)), 1000000);
            int count = 0;
            core::numeric_roots nr = core::solve_numeric(core::squarefree_part(chr), 16);
            for (const auto& z : nr.roots) {
                std::complex<double> c = core::to_complex(z);
                if (c.imag() > 1e-9 && c.real() / std::abs(c) > -zeta.to_double()) ++count;
            }
            return count;
        };
        double k0 = 1e-3;
        int c0 = above(k0);
        for (int step = 1; step <= 160; ++step) {
            double k1 = 1e-3 * std::pow(10.0, 6.0 * step / 160);
            int c1 = above(k1);
            if (c1 != c0) {
                bool bracketed = false;
                for (const auto& g : r.gains)
                    bracketed =
                        bracketed || (g.K.value >= k0 * (1 - 1e-9) && g.K.value <= k1 * (1 + 1e-9));
                CHECK_MESSAGE(bracketed, "a crossing of the ray between K = " << k0 << " and " << k1
                                                                              << " was missed");
            }
            k0 = k1;
            c0 = c1;
        }
    }
    CHECK(found >= 150);
}
