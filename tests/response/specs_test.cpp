#include "core/errors.h"
#include "core/poly.h"
#include "core/transfer_function.h"
#include "response/specs.h"
#include "response_test_util.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {

response::specs_result specs(const std::string& G, core::context& ctx, int band = 2) {
    response::specs_options o;
    o.band_percent = band;
    return response::analyze_specs(rt::s_expr(G, ctx), ctx, o);
}

std::vector<double> coefficients(const core::poly& p) {
    std::vector<double> c;
    for (const auto& x : p.coeffs()) c.push_back(rt::to_double(x));
    return c;
}

// The engine's specs against the independent simulation, each to 1e-4 relative.
void against_simulation(const std::string& G, double h, double t_end, int band = 2) {
    core::context ctx;
    response::specs_result r = specs(G, ctx, band);
    rt::simulated_specs s = rt::simulate_step(coefficients(r.tf.g.num), coefficients(r.tf.g.den), h,
                                              t_end, band / 100.0);
    INFO(G);
    const double tol = 1e-4;
    REQUIRE(r.td.value);
    REQUIRE(s.td);
    CHECK(rt::close(*r.td.value, *s.td, tol));
    REQUIRE(r.tr_10_90);
    CHECK(rt::close(*r.tr_10_90, *s.t90 - *s.t10, tol));
    CHECK(r.tr_0_100.has_value() == s.t100.has_value());
    if (r.tr_0_100 && s.t100) CHECK(rt::close(*r.tr_0_100, *s.t100, tol));
    CHECK(r.tp.value.has_value() == s.tp.has_value());
    if (r.tp.value && s.tp) CHECK(rt::close(*r.tp.value, *s.tp, tol));
    REQUIRE(r.Mp.value);
    CHECK(rt::close(*r.Mp.value, s.Mp, tol)); // at the first peak
    // the largest overshoot is reported apart exactly when a later peak is higher
    CHECK(r.Mp_max.has_value() == (s.t_max && s.tp && *s.t_max > *s.tp + 1e-2));
    if (r.Mp_max && s.t_max) {
        CHECK(rt::close(*r.Mp_max, s.Mp_max, tol));
        CHECK(rt::close(*r.t_max, *s.t_max, tol));
    }
    REQUIRE(r.ts.value);
    CHECK(rt::close(*r.ts.value, s.ts, tol));
    CHECK(rt::close(r.final_value_number, s.final_value, 1e-12));
}

} // namespace

TEST_CASE("response: specs of the canonical second-order system, formulas and values") {
    core::context ctx;
    auto r = specs("4/(s^2+2*s+4)", ctx);
    CHECK(r.order == 2);
    CHECK(core::to_text(r.zeta) == "1/2");
    CHECK(core::to_text(r.wn) == "2");
    CHECK(core::to_text(r.wd) == "sqrt(3)");
    CHECK(core::to_text(r.sigma) == "1");
    CHECK(r.cls == "underdamped");
    // tp = pi/wd, Mp = exp(-zeta pi/sqrt(1 - zeta^2)), tr = (pi - acos zeta)/wd, exactly
    double wd = std::sqrt(3.0), pi = M_PI;
    REQUIRE(r.tp.value);
    CHECK(*r.tp.value == doctest::Approx(pi / wd).epsilon(1e-12));
    CHECK(*r.Mp.value == doctest::Approx(std::exp(-pi / std::sqrt(3.0))).epsilon(1e-12));
    CHECK(*r.tr.value == doctest::Approx((pi - std::acos(0.5)) / wd).epsilon(1e-12));
    CHECK(r.tr_definition == "0-100%");
    CHECK(GiNaC::normal(r.tp.formula - GiNaC::Pi / GiNaC::sqrt(ex(3))).is_zero());
    CHECK(GiNaC::normal(r.tr.formula - 2 * GiNaC::Pi / (3 * GiNaC::sqrt(ex(3)))).is_zero());
    CHECK(rt::to_double(r.Mp.formula) == doctest::Approx(std::exp(-pi / std::sqrt(3.0))));
    // the envelope approximation 4/(zeta wn) = 4 beside the exact 2% settling time
    CHECK(rt::to_double(r.ts.approx) == doctest::Approx(4));
    CHECK(*r.ts.value > 3.5);
    CHECK(*r.ts.value < 4.5);
    // the exact ts: the last time |c - 1| = 0.02
    double t = *r.ts.value;
    double c = 1 - std::exp(-t) * (std::cos(wd * t) + std::sin(wd * t) / wd);
    CHECK(std::abs(std::abs(c - 1) - 0.02) < 1e-12);
    auto r5 = specs("4/(s^2+2*s+4)", ctx, 5);
    CHECK(rt::to_double(r5.ts.approx) == doctest::Approx(3));
    CHECK(*r5.ts.value < *r.ts.value);
}

TEST_CASE("response: specs with symbolic parameters give the formulas only") {
    core::context ctx;
    ex G = rt::s_expr("wn^2/(s^2+2*zeta*wn*s+wn^2)", ctx);
    core::add_assumption(ctx, "0<zeta<1");
    core::add_assumption(ctx, "wn>0");
    auto r = response::analyze_specs(G, ctx);
    ex zeta = *ctx.find("zeta"), wn = *ctx.find("wn");
    CHECK(r.cls == "underdamped");
    CHECK_FALSE(r.tp.value);
    CHECK_FALSE(r.td.value);
    ex wd = wn * GiNaC::sqrt(1 - zeta * zeta);
    CHECK(GiNaC::normal(r.tp.formula - GiNaC::Pi / wd).is_zero());
    CHECK(GiNaC::normal(r.Mp.formula - GiNaC::exp(-zeta * GiNaC::Pi / GiNaC::sqrt(1 - zeta * zeta)))
              .is_zero());
    CHECK(GiNaC::normal(r.tr.formula - (GiNaC::Pi - GiNaC::acos(zeta)) / wd).is_zero());
    CHECK(GiNaC::normal(r.ts.approx - 4 / (zeta * wn)).is_zero());
}

TEST_CASE("response: specs of the servo and first-order forms") {
    core::context ctx;
    ex G = rt::s_expr("K/(J*s^2+F*s+K)", ctx);
    for (const char* a : {"J>0", "F>0", "K>0"}) core::add_assumption(ctx, a);
    auto r = response::analyze_specs(G, ctx);
    ex J = *ctx.find("J"), F = *ctx.find("F"), K = *ctx.find("K");
    GiNaC::exmap at{{J, 2}, {F, 3}, {K, 5}};
    CHECK(rt::to_double(r.wn.subs(at)) == doctest::Approx(std::sqrt(2.5)));
    CHECK(rt::to_double(r.zeta.subs(at)) == doctest::Approx(3 / (2 * std::sqrt(10.0))));
    CHECK(r.cls.empty()); // F^2 - 4 J K open
    REQUIRE(r.class_cases.size() == 3);
    CHECK(r.class_cases[0].cls == "underdamped");
    CHECK(r.stability.stable == true);

    core::context c2;
    ex G1 = rt::s_expr("3/(T*s+1)", c2);
    core::add_assumption(c2, "T>0");
    auto f = response::analyze_specs(G1, c2);
    ex T = *c2.find("T");
    CHECK(GiNaC::normal(f.td.formula - T * GiNaC::log(ex(2))).is_zero());
    CHECK(GiNaC::normal(f.tr.formula - T * GiNaC::log(ex(9))).is_zero());
    CHECK(GiNaC::normal(f.ts.formula - T * GiNaC::log(ex(50))).is_zero());
    CHECK(f.Mp.value == 0.0);
    // numeric first order: the values equal the formulas
    core::context c3;
    auto n = specs("3/(2*s+1)", c3);
    CHECK(*n.td.value == doctest::Approx(2 * std::log(2.0)).epsilon(1e-12));
    CHECK(*n.tr.value == doctest::Approx(2 * std::log(9.0)).epsilon(1e-12));
    CHECK(*n.ts.value == doctest::Approx(2 * std::log(50.0)).epsilon(1e-12));
    CHECK(n.tr_definition == "10-90%");
    CHECK_FALSE(n.tp.value);
    CHECK(*n.Mp.value == 0);
}

TEST_CASE("response: specs of third- and eighth-order systems agree with a simulation") {
    // third order, no zeros: a lightly damped dominant pair and a real pole
    against_simulation("6/((s+3)*(s^2+s+2))", 1e-3, 40);
    // third order with a zero near the axis (large overshoot), DC gain 1/2
    against_simulation("8*(s+1/2)/((s+2)*(s^2+2*s+4))", 1e-3, 40);
    // third order with a zero, dominant real pole: no overshoot, DC gain 25/8
    against_simulation("5*(s+2)/((s+2/5)*(s^2+2*s+4))*(1/2)", 1e-3, 60);
    // third order, non-minimum phase zero (undershoot first)
    against_simulation("4*(1-s/2)/((s+1)*(s^2+s+4))", 1e-3, 40);
    // eighth order, mixed real poles and complex pairs, no zeros
    against_simulation("2016/((s+1)*(s+2)*(s+3)*(s+4)*(s^2+s+4)*(s^2+4*s+13))*(1)", 1e-3, 40);
    // eighth order with zeros (including a complex pair of zeros), negative DC gain
    against_simulation(
        "-(s+5)*(s^2+2*s+10)/((s+1)*(s+2)*(s+6)*(s+8)*(s^2+s+1)*(s^2+3*s+9))*(6*8*9*2/50)", 5e-4,
        40);
    // not strictly proper: the response jumps at t = 0
    against_simulation("(s^2+3*s+5)/(s^2+2*s+5)", 1e-3, 30);
    // 5% band
    against_simulation("6/((s+3)*(s^2+s+2))", 1e-3, 40, 5);
}

TEST_CASE("response: specs of a delayed system are the delay-free ones shifted") {
    core::context ctx;
    auto a = specs("4/(s^2+2*s+4)", ctx);
    auto b = specs("exp(-3/2*s)*4/(s^2+2*s+4)", ctx);
    CHECK(*b.td.value == doctest::Approx(*a.td.value + 1.5));
    CHECK(*b.tp.value == doctest::Approx(*a.tp.value + 1.5));
    CHECK(*b.ts.value == doctest::Approx(*a.ts.value + 1.5));
    CHECK(*b.tr.value == doctest::Approx(*a.tr.value + 1.5)); // 0-100% is measured from t = 0
    CHECK(*b.tr_10_90 == doctest::Approx(*a.tr_10_90));
    CHECK(*b.Mp.value == doctest::Approx(*a.Mp.value));
    // the plot marks sit on the delayed response
    for (const auto& m : b.marks)
        if (m.name == "tp") CHECK(m.t == doctest::Approx(*b.tp.value));
}

TEST_CASE("response: specs refuse unstable, marginal, improper and zero-gain systems") {
    core::context ctx;
    try {
        specs("1/(s^2-s+1)", ctx);
        FAIL("no error");
    } catch (const unsupported_error& e) {
        std::string m = e.what();
        CHECK(m.find("right half-plane") != std::string::npos);
        CHECK(m.find("1/2 + I*sqrt(3)/2") != std::string::npos);
    }
    try {
        specs("4/(s^2+4)", ctx);
        FAIL("no error");
    } catch (const unsupported_error& e) {
        CHECK(std::string(e.what()).find("imaginary axis") != std::string::npos);
    }
    CHECK_THROWS_AS(specs("1/(s*(s+1))", ctx), unsupported_error);
    CHECK_THROWS_AS(specs("s^2/(s+1)", ctx), unsupported_error);
    CHECK_THROWS_AS(specs("s/(s^2+2*s+1)", ctx), unsupported_error);
    // an irreducible quartic with a root pair on the axis, found exactly (even factor)
    CHECK_THROWS_AS(specs("1/((s^4+s^2-1)*(s+1))", ctx), unsupported_error);
    CHECK_THROWS_AS(specs("K/(s^3+2*s^2+3*s+K)", ctx), unsupported_error); // order 3, symbolic
}

TEST_CASE("response: Mp is the overshoot at the first peak tp; a later, larger one is Mp_max") {
    // c(0+) = 1.05 falling (the first peak is at t = 0), then a slow oscillation that goes
    // higher
    core::context ctx;
    auto r = specs("(21/20*s^2+1)/(s^2+s/5+1)", ctx);
    REQUIRE(r.tp.value);
    CHECK(*r.tp.value == 0);
    CHECK(r.times.y_tp == doctest::Approx(1.05));
    REQUIRE(r.Mp.value);
    CHECK(*r.Mp.value == doctest::Approx(0.05)); // Mp at tp = 0
    REQUIRE(r.Mp_max);
    REQUIRE(r.t_max);
    CHECK(*r.t_max > 4);
    rt::simulated_specs s =
        rt::simulate_step(coefficients(r.tf.g.num), coefficients(r.tf.g.den), 1e-3, 80, 0.02);
    CHECK(rt::close(*r.Mp.value, s.Mp, 1e-4));
    CHECK(rt::close(*r.Mp_max, s.Mp_max, 1e-4));
    CHECK(rt::close(*r.t_max, *s.t_max, 1e-4));
    CHECK(*r.Mp_max > 0.1);
    CHECK(rt::close(*r.ts.value, s.ts, 1e-4));
    CHECK(response::verify_specs(r).passed);
}

TEST_CASE("response: tp and Mp describe the same peak (issue 14.4)") {
    // (s^2+5s+5)/(s^4+1.65s^3+5s^2+6.5s+2): first peak at 5.107 s, the largest overshoot
    // (7.51 %) at the second, 8.084 s. tp and Mp are the first peak's, Mp_max/t_max the other.
    core::context ctx;
    auto r = specs("(s^2+5*s+5)/(s^4+33/20*s^3+5*s^2+13/2*s+2)", ctx);
    rt::simulated_specs s =
        rt::simulate_step(coefficients(r.tf.g.num), coefficients(r.tf.g.den), 1e-3, 120, 0.02);
    REQUIRE(r.tp.value);
    REQUIRE(s.tp);
    CHECK(rt::close(*r.tp.value, *s.tp, 1e-4));
    CHECK(*r.tp.value == doctest::Approx(5.107).epsilon(1e-3));
    REQUIRE(r.Mp.value);
    CHECK(rt::close(*r.Mp.value, s.Mp, 1e-4));
    // the response at tp is 1 + Mp of the final value
    {
        response::mode_sum y = response::mode_sum(r.modes, 1 / r.final_value_number).undelayed();
        CHECK(y.value(*r.tp.value) - 1 == doctest::Approx(*r.Mp.value).epsilon(1e-12));
    }
    CHECK(*r.Mp.value < 0.0751);
    REQUIRE(r.Mp_max);
    REQUIRE(r.t_max);
    CHECK(rt::close(*r.Mp_max, s.Mp_max, 1e-4));
    CHECK(rt::close(*r.t_max, *s.t_max, 1e-4));
    CHECK(*r.Mp_max == doctest::Approx(0.0751298917).epsilon(1e-8));
    CHECK(*r.t_max == doctest::Approx(8.0839238012).epsilon(1e-8));
    // the plot marks both peaks
    bool tp_mark = false, tmax_mark = false;
    for (const auto& m : r.marks) {
        if (m.name == "tp") tp_mark = m.t == doctest::Approx(*r.tp.value);
        if (m.name == "tmax") tmax_mark = m.t == doctest::Approx(*r.t_max);
    }
    CHECK(tp_mark);
    CHECK(tmax_mark);
    CHECK(response::verify_specs(r).passed);
    // a second-order system: the first peak is the largest, no Mp_max
    core::context c2;
    auto q = specs("4/(s^2+2*s+4)", c2);
    CHECK_FALSE(q.Mp_max);
    CHECK_FALSE(q.t_max);
}
