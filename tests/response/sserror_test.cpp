#include "response/steady_state.h"
#include "response_test_util.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {

response::sserror_result ss(const std::string& G, const std::string& H, core::context& ctx,
                            std::vector<std::string> assume = {}) {
    ex g = rt::s_expr(G, ctx), h = rt::s_expr(H, ctx);
    for (const auto& a : assume) core::add_assumption(ctx, a);
    return response::analyze_sserror(g, h, ctx);
}

} // namespace

TEST_CASE("response: system type and static error constants (course table)") {
    {
        core::context ctx;
        auto r = ss("K/((T1*s+1)*(T2*s+1))", "1", ctx, {"K>0", "T1>0", "T2>0"});
        ex K = *ctx.find("K");
        CHECK(r.loop.type == 0);
        CHECK(r.loop.Kp.value.is_equal(K));
        CHECK(r.loop.Kv.value.is_zero());
        CHECK(GiNaC::normal(r.equivalent.step.value - 1 / (1 + K)).is_zero());
        CHECK(r.equivalent.ramp.infinite);
        CHECK(r.equivalent.parabola.infinite);
        CHECK(r.stable == true);
    }
    {
        core::context ctx;
        auto r = ss("K/(s*(T1*s+1))", "1", ctx, {"K>0", "T1>0"});
        ex K = *ctx.find("K");
        CHECK(r.loop.type == 1);
        CHECK(r.loop.Kp.infinite);
        CHECK(r.loop.Kv.value.is_equal(K));
        CHECK(r.equivalent.step.value.is_zero());
        CHECK(GiNaC::normal(r.equivalent.ramp.value - 1 / K).is_zero());
        CHECK(r.equivalent.parabola.infinite);
    }
    {
        core::context ctx;
        auto r = ss("4*(s+1)/(s^2*(s+5))", "1", ctx);
        CHECK(r.loop.type == 2);
        CHECK(r.loop.Ka.value.is_equal(ex(4) / 5));
        CHECK(r.equivalent.ramp.value.is_zero());
        CHECK(r.equivalent.parabola.value.is_equal(ex(5) / 4));
        CHECK(r.stable == true); // s^3 + 5 s^2 + 4 s + 4: 5*4 > 4
    }
    {
        // PD control of J s^2 + F s: type 1, e_ss(ramp) = F/Kp
        core::context ctx;
        auto r = ss("(Kp+Kd*s)/(J*s^2+F*s)", "1", ctx, {"J>0", "F>0", "Kp>0", "Kd>0"});
        CHECK(r.loop.type == 1);
        ex F = *ctx.find("F"), Kp = *ctx.find("Kp");
        CHECK(GiNaC::normal(r.equivalent.ramp.value - F / Kp).is_zero());
        CHECK(r.stable == true);
    }
}

TEST_CASE("response: non-unity feedback through the equivalent unity loop") {
    // G = 10/(s(s+1)), H = 10/(s+10): G H type 1 with Kv = 10, but the output error r - c
    // sees the equivalent loop 10(s+10)/(s^2 (s+11)) of type 2
    core::context ctx;
    auto r = ss("10/(s*(s+1))", "10/(s+10)", ctx);
    CHECK_FALSE(r.unity);
    CHECK(r.loop.type == 1);
    CHECK(r.loop.Kv.value.is_equal(10));
    CHECK(r.equivalent.type == 2);
    CHECK(r.equivalent.ramp.value.is_zero());
    CHECK(r.equivalent.parabola.value.is_equal(ex(11) / 100));
    CHECK(r.loop.ramp.value.is_equal(ex(1) / 10)); // the actuating error R/(1+GH)
    // a constant sensor gain H = 2 on G = 4/(s+1):
    core::context c2;
    auto k = ss("4/(s+1)", "2", c2);
    // C/R = 4/(s + 9): c(oo) = 4/9, e = 5/9
    CHECK(k.equivalent.step.value.is_equal(ex(5) / 9));
}

TEST_CASE("response: the closed-loop stability precondition") {
    core::context ctx;
    auto u = ss("10/(s*(s-1))", "1", ctx);
    CHECK(u.stable == false);
    CHECK_FALSE(u.rhp.empty());
    core::context c2;
    auto s6 = ss("K/(s*(s+1)*(s+2))", "1", c2);
    // 0 < K < 6, from the Routh engine
    CHECK_FALSE(s6.stable.has_value());
    REQUIRE(s6.conditions.size() == 2);
    CHECK(s6.conditions[0] == "K > 0");
    CHECK(s6.conditions[1] == "K < 6");
    core::context c4;
    auto s4 = ss("K/(s*(s+1)*(s+2))", "1", c4, {"K>0"});
    REQUIRE(s4.conditions.size() == 1);
    CHECK(s4.conditions[0] == "K < 6");
    core::context c5;
    CHECK(ss("K/(s*(s+1)*(s+2))", "1", c5, {"0<K<6"}).stable == true);
    core::context c6;
    CHECK(ss("K/(s*(s+1)*(s+2))", "1", c6, {"K>6"}).stable == false);
    core::context c3;
    auto s2 = ss("K/(s*(s+2))", "1", c3);
    // s^2 + 2 s + K: stable iff K > 0
    CHECK_FALSE(s2.stable.has_value());
    REQUIRE(s2.conditions.size() == 1);
    CHECK(s2.conditions[0] == "K > 0");
}
