#include "core/prose.h"
#include "core/transfer_function.h"
#include "response/identify.h"
#include "response_test_util.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {

response::identification id_of(const std::string& G, core::context& ctx,
                               std::vector<std::string> assume = {}) {
    ex g = rt::s_expr(G, ctx);
    for (const auto& a : assume) core::add_assumption(ctx, a);
    return response::identify(core::make_rational_function(g, ctx), ctx);
}

bool same(const ex& a, const ex& b, const GiNaC::exmap& at) {
    return std::abs(rt::to_double(a.subs(at)) - rt::to_double(b.subs(at))) < 1e-12;
}

} // namespace

TEST_CASE("response: second-order identification from equivalent forms") {
    {
        core::context ctx;
        auto id = id_of("wn^2/(s^2+2*zeta*wn*s+wn^2)", ctx, {"0<zeta<1", "wn>0"});
        REQUIRE(id.has_second);
        CHECK(core::to_text(id.second.wn) == "wn");
        CHECK(core::to_text(id.second.zeta) == "zeta");
        CHECK(core::to_text(id.second.wd) == "wn*sqrt(1 - zeta^2)");
        CHECK(id.second.cls == "underdamped");
    }
    {
        // the servo: K/J = wn^2, F/J = 2 zeta wn
        core::context ctx;
        auto id = id_of("K/(J*s^2+F*s+K)", ctx, {"J>0", "F>0", "K>0"});
        ex J = *ctx.find("J"), F = *ctx.find("F"), K = *ctx.find("K");
        GiNaC::exmap at{{J, ex(3) / 2}, {F, ex(7) / 5}, {K, 11}};
        CHECK(same(id.second.wn, GiNaC::sqrt(K / J), at));
        CHECK(same(id.second.zeta, F / (2 * GiNaC::sqrt(J * K)), at));
        CHECK(same(id.second.sigma, F / (2 * J), at));
        CHECK(same(id.second.wd, GiNaC::sqrt(4 * J * K - F * F) / (2 * J), at));
        CHECK(id.second.cls.empty());
        REQUIRE(id.second.cases.size() == 3);
        CHECK(id.second.cases[1].cls == "critically damped");
    }
    {
        // PD control: zeta = (F + Kd)/(2 sqrt(Kp J)), wn = sqrt(Kp/J), a zero at -Kp/Kd
        core::context ctx;
        auto id = id_of("(Kp+Kd*s)/(J*s^2+(F+Kd)*s+Kp)", ctx, {"J>0", "F>0", "Kp>0", "Kd>0"});
        ex J = *ctx.find("J"), F = *ctx.find("F"), Kp = *ctx.find("Kp"), Kd = *ctx.find("Kd");
        GiNaC::exmap at{{J, 2}, {F, ex(1) / 3}, {Kp, 5}, {Kd, ex(3) / 7}};
        CHECK(same(id.second.wn, GiNaC::sqrt(Kp / J), at));
        CHECK(same(id.second.zeta, (F + Kd) / (2 * GiNaC::sqrt(Kp * J)), at));
        CHECK_FALSE(id.second.canonical);
        REQUIRE(id.second.zeros.size() == 1);
        CHECK(same(id.second.zeros[0], -Kp / Kd, at));
    }
    {
        // velocity feedback: wn unchanged, zeta = (F + K Kh)/(2 sqrt(K J))
        core::context ctx;
        auto id = id_of("K/(J*s^2+(F+K*Kh)*s+K)", ctx, {"J>0", "F>0", "K>0", "Kh>0"});
        ex J = *ctx.find("J"), F = *ctx.find("F"), K = *ctx.find("K"), Kh = *ctx.find("Kh");
        GiNaC::exmap at{{J, 2}, {F, ex(1) / 3}, {K, 5}, {Kh, ex(3) / 7}};
        CHECK(same(id.second.wn, GiNaC::sqrt(K / J), at));
        CHECK(same(id.second.zeta, (F + K * Kh) / (2 * GiNaC::sqrt(K * J)), at));
    }
    {
        // numeric: every class
        core::context ctx;
        CHECK(id_of("4/(s^2+2*s+4)", ctx).second.cls == "underdamped");
        CHECK(id_of("4/(s^2+4*s+4)", ctx).second.cls == "critically damped");
        CHECK(id_of("4/(s^2+5*s+4)", ctx).second.cls == "overdamped");
        CHECK(id_of("4/(s^2+4)", ctx).second.cls == "undamped");
        CHECK(id_of("4/(s^2-s+4)", ctx).second.cls == "unstable");
        auto z = id_of("1/(s^2+s+2)", ctx);
        CHECK(core::to_text(z.second.zeta) == "sqrt(2)/4");
        CHECK(core::to_text(z.second.wn) == "sqrt(2)");
        CHECK(core::to_text(z.second.wd) == "sqrt(7)/2");
        // K/(s^2 + 2 s + K): the class depends on K, stated as a condition on K
        core::context c2;
        auto k = id_of("K/(s^2+2*s+K)", c2, {"K>0"});
        REQUIRE(k.second.cases.size() == 3);
        CHECK(k.second.cases[0].condition == "K > 1");
        CHECK(k.second.cases[0].cls == "underdamped");
        CHECK(k.second.cases[1].condition == "K == 1");
    }
}

TEST_CASE("response: first-order identification") {
    core::context ctx;
    auto id = id_of("1/(T*s+1)", ctx, {"T>0"});
    REQUIRE(id.has_first);
    ex T = *ctx.find("T");
    CHECK(GiNaC::normal(id.first.T - T).is_zero());
    CHECK(rt::to_double(id.first.cT) == doctest::Approx(1 - std::exp(-1.0)));
    CHECK(rt::to_double(id.first.cT) == doctest::Approx(0.632).epsilon(1e-3));
    CHECK(GiNaC::normal(id.first.slope - 1 / T).is_zero());
    CHECK(GiNaC::normal(id.first.half_life - T * GiNaC::log(ex(2))).is_zero());
    CHECK(id.first.stable);
    // a zero: c(0+) = b1/a1, c(T) = K - (K - c0)/e, slope (K - c0)/T
    core::context c2;
    auto z = id_of("(s+4)/(2*s+1)", c2);
    CHECK(core::to_text(z.first.T) == "2");
    CHECK(core::to_text(z.first.K) == "4");
    CHECK(core::to_text(z.first.c0) == "1/2");
    CHECK(rt::to_double(z.first.cT) == doctest::Approx(4 - 3.5 / std::exp(1.0)));
    CHECK(core::to_text(z.first.slope) == "7/4");
}

TEST_CASE("response: a0 is the leading coefficient (teaching review defect 5)") {
    core::context ctx;
    auto id = id_of("4/(s^2+3*s+4)", ctx);
    REQUIRE(id.has_second);
    CHECK(core::to_text(id.second.a0) == "1"); // a0 s^2 + a1 s + a2, as the course's Routh
    CHECK(core::to_text(id.second.a1) == "3");
    CHECK(core::to_text(id.second.a2) == "4");
    CHECK(core::to_text(id.second.wn) == "2"); // wn^2 = a2/a0
    CHECK(core::to_text(id.second.discriminant) == "-7"); // a1^2 - 4 a0 a2
    core::derivation d;
    response::identification_steps(id, ctx, d);
    REQUIRE(!d.steps.empty());
    CHECK(core::prose_text(d.steps[0].text).find("a0 s^2 + a1 s + a2") != std::string::npos);
}

TEST_CASE("response: zeta = 0 is a case of its own under zeta >= 0 (teaching review defect 17)") {
    core::context ctx;
    auto id = id_of("wn^2/(s^2+2*zeta*wn*s+wn^2)", ctx, {"zeta>=0", "wn>0"});
    REQUIRE(id.has_second);
    CHECK(id.second.undamped_split);
    REQUIRE(id.second.cases.size() == 4);
    CHECK(id.second.cases[0].condition == "zeta == 0");
    CHECK(id.second.cases[0].cls == "undamped");
    CHECK(id.second.cases[1].condition == "0 < zeta < 1");
    CHECK(id.second.cases[1].cls == "underdamped");
    CHECK(id.second.cases[2].condition == "zeta == 1");
    CHECK(id.second.cases[3].condition == "zeta > 1");
    // without the assumption the damping may be negative: no split
    core::context ctx2;
    auto id2 = id_of("wn^2/(s^2+2*zeta*wn*s+wn^2)", ctx2, {"wn>0"});
    CHECK(!id2.second.undamped_split);
}
