#include "core/delta.h"
#include "core/errors.h"
#include "response/signals.h"
#include "response/time_response.h"
#include "response_test_util.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {

response::response_result resp(const std::string& G, const std::string& input, core::context& ctx,
                               std::vector<std::string> assume = {}) {
    ex g = rt::s_expr(G, ctx);
    response::input_signal in = response::read_input(input, ctx);
    for (const auto& a : assume) core::add_assumption(ctx, a);
    return response::analyze_response(g, in, ctx);
}

} // namespace

TEST_CASE("response: first-order responses of the course") {
    core::context ctx;
    auto r = resp("1/(T*s+1)", "step", ctx, {"T>0"});
    ex T = *ctx.find("T");
    const ex& t = ctx.t();
    REQUIRE(r.has_result);
    CHECK(rt::same_values(r.c_t, 1 - GiNaC::exp(-t / T), ctx, {{T, ex(3) / 2}}));
    CHECK(rt::same_values(r.e_t, GiNaC::exp(-t / T), ctx, {{T, ex(3) / 2}}));
    CHECK(r.final_error.applies);
    CHECK(r.final_error.value.is_zero());
    CHECK(r.final_value.value.is_equal(1));

    core::context c2;
    auto ramp = resp("1/(T*s+1)", "ramp", c2, {"T>0"});
    ex T2 = *c2.find("T");
    const ex& t2 = c2.t();
    CHECK(rt::same_values(ramp.c_t, t2 - T2 + T2 * GiNaC::exp(-t2 / T2), c2, {{T2, 2}}));
    CHECK(rt::same_values(ramp.e_t, T2 * (1 - GiNaC::exp(-t2 / T2)), c2, {{T2, 2}}));
    CHECK_FALSE(ramp.final_value.applies); // c grows like t
    REQUIRE(ramp.final_error.applies);
    CHECK(GiNaC::normal(ramp.final_error.value - T2).is_zero());

    core::context c3;
    auto imp = resp("1/(T*s+1)", "impulse", c3, {"T>0"});
    ex T3 = *c3.find("T");
    CHECK(rt::same_values(imp.c_t, GiNaC::exp(-c3.t() / T3) / T3, c3, {{T3, 2}}));
    // the response to the derivative of an input is the derivative of the response
    auto step3 = resp("1/(T*s+1)", "step", c3);
    CHECK(rt::same_values(imp.c_t, step3.c_t.diff(c3.t()), c3, {{T3, 2}}));
}

TEST_CASE("response: second-order step responses and the ramp error") {
    core::context ctx;
    auto r = resp("wn^2/(s^2+2*zeta*wn*s+wn^2)", "step", ctx, {"0<zeta<1", "wn>0"});
    ex zeta = *ctx.find("zeta"), wn = *ctx.find("wn");
    const ex& t = ctx.t();
    ex wd = wn * GiNaC::sqrt(1 - zeta * zeta);
    ex want =
        1 - GiNaC::exp(-zeta * wn * t) *
                (GiNaC::cos(wd * t) + zeta / GiNaC::sqrt(1 - zeta * zeta) * GiNaC::sin(wd * t));
    REQUIRE(r.has_result);
    CHECK(rt::same_values(r.c_t, want, ctx, {{zeta, ex(3) / 10}, {wn, 2}}));
    CHECK_FALSE(r.c_t.has(GiNaC::I));
    auto ramp = resp("wn^2/(s^2+2*zeta*wn*s+wn^2)", "ramp", ctx);
    REQUIRE(ramp.final_error.applies);
    CHECK(GiNaC::normal(ramp.final_error.value - 2 * zeta / wn).is_zero());
    // critically damped and undamped
    core::context c2;
    auto crit = resp("wn^2/(s+wn)^2", "step", c2, {"wn>0"});
    ex w2 = *c2.find("wn");
    CHECK(
        rt::same_values(crit.c_t, 1 - GiNaC::exp(-w2 * c2.t()) * (1 + w2 * c2.t()), c2, {{w2, 3}}));
    core::context c3;
    auto und = resp("wn^2/(s^2+wn^2)", "step", c3, {"wn>0"});
    ex w3 = *c3.find("wn");
    CHECK(rt::same_values(und.c_t, 1 - GiNaC::cos(w3 * c3.t()), c3, {{w3, 3}}));
    CHECK_FALSE(und.final_value.applies); // keeps oscillating
}

TEST_CASE("response: open damping splits into cases, each with its error and final values") {
    core::context ctx;
    auto r = resp("wn^2/(s^2+2*zeta*wn*s+wn^2)", "step", ctx, {"zeta>0", "wn>0"});
    CHECK_FALSE(r.has_result);
    REQUIRE(r.cases.size() == 3);
    CHECK(r.cases[0].condition == "zeta < 1");
    CHECK(r.cases[1].condition == "zeta == 1");
    CHECK(r.cases[2].condition == "zeta > 1");
    ex zeta = *ctx.find("zeta"), wn = *ctx.find("wn");
    for (const auto& c : r.cases) {
        CHECK(c.final_value.applies);
        CHECK(GiNaC::normal(c.final_value.value - 1).is_zero());
        CHECK(c.final_error.applies);
        CHECK(c.final_error.value.is_zero());
    }
    // e = r - c in every case (r = 1)
    GiNaC::exmap under{{zeta, ex(1) / 2}, {wn, 2}}, over{{zeta, 2}, {wn, 2}};
    CHECK(rt::same_values(r.cases[0].output + r.cases[0].error, 1, ctx, under));
    CHECK(rt::same_values(r.cases[2].output + r.cases[2].error, 1, ctx, over));
    CHECK(rt::same_values(r.cases[1].output + r.cases[1].error, 1, ctx, {{wn, 2}}));
}

TEST_CASE("response: dominant poles and the reduced model with the same DC gain") {
    core::context ctx;
    auto r = resp("6000/((s^2+12*s+100)*(s+0.6))", "step", ctx);
    REQUIRE(r.final_value.applies);
    CHECK(r.final_value.value.is_equal(100));
    REQUIRE(r.dominant.available);
    REQUIRE(r.dominant.poles.size() == 1);
    CHECK(r.dominant.poles[0].is_equal(ex(-3) / 5));
    REQUIRE(r.dominant.ratio);
    CHECK(*r.dominant.ratio == doctest::Approx(10));
    CHECK(r.dominant.ratio_exact.is_equal(10));
    REQUIRE(r.dominant.reduced);
    const ex& s = ctx.s();
    CHECK(GiNaC::normal(r.dominant.reduced_model - 60 / (s + ex(3) / 5)).is_zero());
    // a dominant complex pair: the reduced model keeps the pair and G(0)
    core::context c2;
    auto p = resp("(s+20)*10/((s^2+2*s+5)*(s+10)*(s+40))", "step", c2);
    REQUIRE(p.dominant.reduced);
    const ex& s2 = c2.s();
    ex G0 = ex(10 * 20) / (5 * 10 * 40);
    CHECK(GiNaC::normal(p.dominant.reduced_model - G0 * 5 / (s2 * s2 + 2 * s2 + 5)).is_zero());
    CHECK(*p.dominant.ratio == doctest::Approx(10));
    // next poles closer than 5 times: no reduction
    core::context c3;
    auto q = resp("6/((s+1)*(s+2)*(s+3))", "step", c3);
    CHECK_FALSE(q.dominant.reduced);
    CHECK(*q.dominant.ratio == doctest::Approx(2));
    // numeric poles (an irreducible cubic): the ratio from the numeric roots
    core::context c4;
    auto n = resp("1/((s^3+20*s^2+101*s+11)*(s+50))", "step", c4);
    CHECK_FALSE(n.exact);
    REQUIRE(n.dominant.available);
    CHECK(n.dominant.ratio.has_value());
}

TEST_CASE("response: general inputs, delays and non-strictly proper systems") {
    core::context ctx;
    auto r = resp("1/(s+1)", "sin(2*t)", ctx);
    const ex& t = ctx.t();
    REQUIRE(r.has_result);
    CHECK(rt::same_values(r.c_t,
                          ex(2) / 5 * GiNaC::exp(-t) - ex(2) / 5 * GiNaC::cos(2 * t) +
                              ex(1) / 5 * GiNaC::sin(2 * t),
                          ctx));
    CHECK_FALSE(r.final_value.applies);
    // e = r - c
    CHECK(rt::same_values(r.e_t, GiNaC::sin(2 * t) - r.c_t, ctx));
    // 3*step: a named signal inside an expression
    core::context c2;
    auto s3 = resp("1/(s+1)", "3*step", c2);
    CHECK(rt::same_values(s3.c_t, 3 - 3 * GiNaC::exp(-c2.t()), c2));
    // dead time: c(t) = (1 - e^-(t-2)) u(t-2)
    core::context c3;
    auto d = resp("exp(-2*s)/(s+1)", "step", c3);
    const ex& t3 = c3.t();
    for (double tv : {1.0, 2.5, 6.0}) {
        double got = rt::to_double(d.c_t.subs(t3 == GiNaC::numeric(tv)));
        CHECK(got == doctest::Approx(tv < 2 ? 0 : 1 - std::exp(-(tv - 2))));
    }
    CHECK(d.final_value.value.is_equal(1));
    // impulse response of a proper system: an impulse at 0 plus the smooth part
    core::context c4;
    auto i = resp("(s+2)/(s+1)", "impulse", c4);
    CHECK(GiNaC::normal(i.c_t - (core::dirac_delta(c4.t()) + GiNaC::exp(-c4.t()))).is_zero());
    CHECK(GiNaC::normal(i.e_t + GiNaC::exp(-c4.t())).is_zero()); // delta - c
}

TEST_CASE("response: bad inputs") {
    core::context ctx;
    CHECK_THROWS_AS(response::read_input("foo", ctx), input_error);
    CHECK_THROWS_AS(response::read_input("2*", ctx), input_error);
    CHECK_THROWS_AS(response::read_input("s+1", ctx), input_error);
    try {
        response::read_input("2*foo", ctx);
        FAIL("no error");
    } catch (const input_error& e) {
        CHECK(e.column() == 3);
    }
    // a parameter is fine in a signal of t: an offset or an amplitude
    auto a = response::read_input("A*step + B*t", ctx);
    CHECK(
        GiNaC::normal(a.R_s - (*ctx.find("A") / ctx.s() + *ctx.find("B") / GiNaC::pow(ctx.s(), 2)))
            .is_zero());
    auto in = response::read_input(" parabola ", ctx);
    CHECK(in.standard);
    CHECK(GiNaC::normal(in.R_s - GiNaC::pow(ctx.s(), -3)).is_zero());
}

TEST_CASE("response: sampled output from the compiled closed form") {
    core::context ctx;
    auto r = resp("4/(s^2+2*s+4)", "step", ctx);
    auto m = response::compile_response(r);
    CHECK(m.has_final_value);
    CHECK(m.final_value == doctest::Approx(1));
    auto s = response::sample_response(m, 101, 5.0);
    REQUIRE(s.t.size() == 101);
    CHECK(s.t.back() == doctest::Approx(5.0));
    for (size_t i = 0; i < 101; i += 10) {
        double t = s.t[i], w = std::sqrt(3.0);
        double c = 1 - std::exp(-t) * (std::cos(w * t) + std::sin(w * t) / w);
        CHECK(s.c[i] == doctest::Approx(c).epsilon(1e-13));
        CHECK(s.e[i] == doctest::Approx(1 - c).epsilon(1e-12));
    }
    // parameters left: no numbers
    core::context c2;
    auto p = resp("1/(T*s+1)", "step", c2, {"T>0"});
    CHECK_THROWS_AS(response::compile_response(p), unsupported_error);
}

TEST_CASE("response: --verify checks c and e against the transforms") {
    core::context ctx;
    auto r = resp("(s+3)/((s+1)*(s^2+2*s+5))", "ramp", ctx);
    auto v = response::verify_response(r, ctx);
    CHECK(v.done);
    CHECK(v.passed);
    core::context c2;
    auto p = resp("wn^2/(s^2+2*zeta*wn*s+wn^2)", "step", c2, {"zeta>0", "wn>0"});
    auto w = response::verify_response(p, c2);
    CHECK(w.passed);
}
