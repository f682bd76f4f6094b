// Ziegler–Nichols from the exact critical gain (issue 17 item 3).
#include "core/assumptions.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "design/ziegler_nichols.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain;

namespace {
GiNaC::ex parse_s(const std::string& g, core::context& ctx) {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    opt.rational_in_s = true;
    return core::parse(g, ctx, opt).value;
}

design::zn_result zn(const std::string& g, core::context& ctx, bool steps = false) {
    design::zn_options o;
    o.steps = steps;
    return design::ziegler_nichols(parse_s(g, ctx), ctx, o);
}

std::string text(const GiNaC::ex& e) {
    return core::to_text(e);
}
} // namespace

TEST_CASE("zn: K/(s(s+1)(s+2)) has Ku = 6, omega_u = sqrt(2), Pu = sqrt(2)*pi and the PID row "
          "Kp = 18/5, Ti = sqrt(2)*pi/2, Td = sqrt(2)*pi/8") {
    core::context ctx;
    auto r = zn("K/(s*(s+1)*(s+2))", ctx, true);
    REQUIRE(r.found);
    CHECK(r.exact);
    CHECK(r.gain_in_loop);
    CHECK(text(r.Ku) == "6");
    CHECK(text(r.omega_u) == "sqrt(2)");
    CHECK(GiNaC::normal(r.Pu - GiNaC::sqrt(GiNaC::ex(2)) * GiNaC::Pi).is_zero());
    CHECK(r.Pu_value == doctest::Approx(std::sqrt(2.0) * M_PI));
    REQUIRE(r.table.size() == 3);
    CHECK(r.table[0].controller == "P");
    CHECK(text(r.table[0].Kp) == "3");
    CHECK(!r.table[0].has_ti);
    CHECK(r.table[1].controller == "PI");
    CHECK(text(r.table[1].Kp) == "27/10");
    CHECK(GiNaC::normal(r.table[1].Ti - 5 * GiNaC::sqrt(GiNaC::ex(2)) * GiNaC::Pi / 6).is_zero());
    const auto& pid = r.table[2];
    CHECK(pid.controller == "PID");
    CHECK(text(pid.Kp) == "18/5");
    CHECK(GiNaC::normal(pid.Ti - GiNaC::sqrt(GiNaC::ex(2)) * GiNaC::Pi / 2).is_zero());
    CHECK(GiNaC::normal(pid.Td - GiNaC::sqrt(GiNaC::ex(2)) * GiNaC::Pi / 8).is_zero());
    CHECK(GiNaC::normal(pid.Ki - pid.Kp / pid.Ti).is_zero());
    CHECK(GiNaC::normal(pid.Kd - pid.Kp * pid.Td).is_zero());
    // the course's way: row s^1 vanishes at K = 6, A(s) = 3s^2 + 6 from row s^2
    CHECK(r.zero_power == 1);
    CHECK(r.auxiliary_power == 2);
    CHECK(text(r.auxiliary) == "3*s^2 + 6");
    CHECK(verify_zn(r).passed);
}

TEST_CASE(
    "zn: 10/(2s^3+12s^2+22s+12) has the critical loop-gain multiplier 12 at omega = sqrt(11)") {
    core::context ctx;
    auto r = zn("10/(2*s^3+12*s^2+22*s+12)", ctx);
    REQUIRE(r.found);
    CHECK_FALSE(r.gain_in_loop); // 1 + K*G(s) = 0: K multiplies the given loop
    CHECK(text(r.Ku) == "12");
    CHECK(text(r.omega_u) == "sqrt(11)");
    CHECK(r.Pu_value == doctest::Approx(2 * M_PI / std::sqrt(11.0)));
    CHECK(text(r.table[2].Kp) == "36/5");
    // the tuned loops' step specs are computed (numeric)
    for (const auto& row : r.table) CHECK((row.specs != nullptr || !row.specs_note.empty()));
    REQUIRE(r.table[0].specs);
    CHECK(r.table[0].specs->Mp.value.has_value());
    CHECK(verify_zn(r).passed);
}

TEST_CASE("zn: K/(s(s+a)(s+b)) with a, b > 0 has Ku = ab(a+b) and omega_u = sqrt(ab)") {
    core::context ctx;
    GiNaC::ex g = parse_s("K/(s*(s+a)*(s+b))", ctx);
    core::add_assumption(ctx, "a>0");
    core::add_assumption(ctx, "b>0");
    design::zn_options o;
    auto r = design::ziegler_nichols(g, ctx, o);
    REQUIRE(r.found);
    CHECK(r.symbolic);
    GiNaC::ex a = *ctx.find("a"), b = *ctx.find("b");
    CHECK(GiNaC::normal(r.Ku - a * b * (a + b)).is_zero());
    CHECK(GiNaC::normal(GiNaC::pow(r.omega_u, 2) - a * b).is_zero());
    CHECK(r.conditions.empty()); // decided by the assumptions
    CHECK(GiNaC::normal(r.table[2].Kp - GiNaC::numeric(3, 5) * a * b * (a + b)).is_zero());
    CHECK(r.table[2].specs == nullptr); // symbolic: the table alone
    CHECK(verify_zn(r).passed);
}

TEST_CASE("zn: without assumptions the symbolic answer states what it requires") {
    core::context ctx;
    auto r = zn("K/(s*(s+a)*(s+b))", ctx);
    REQUIRE(r.found);
    CHECK(r.conditions.size() == 2);
}

TEST_CASE("zn: K/(s+1)^2 is stable for every K > 0: no ultimate gain") {
    core::context ctx;
    auto r = zn("K/(s+1)^2", ctx);
    CHECK_FALSE(r.found);
    CHECK(r.table.empty());
    CHECK(r.none_reason.find("stable") != std::string::npos);
}

TEST_CASE("zn: a loop that goes unstable through s = 0 has no ultimate gain") {
    core::context ctx;
    auto r = zn("K*(s-1)/((s+1)*(s+2))", ctx);
    CHECK_FALSE(r.found);
    CHECK(r.none_reason.find("no ultimate gain") != std::string::npos);
}

TEST_CASE("zn: the conditionally stable K(s^2+2s+4)/(s(s+4)(s+6)(s^2+1.4s+1)) takes the first "
          "end, Ku ~ 15.61, and lists the others") {
    core::context ctx;
    auto r = zn("K*(s^2+2*s+4)/(s*(s+4)*(s+6)*(s^2+7/5*s+1))", ctx);
    REQUIRE(r.found);
    CHECK(r.Ku_value == doctest::Approx(15.6106).epsilon(1e-4));
    REQUIRE(r.others.size() == 2);
    CHECK(r.others[0].K_value == doctest::Approx(67.512).epsilon(1e-3));
    CHECK(r.others[1].K_value == doctest::Approx(163.555).epsilon(1e-3));
    CHECK(verify_zn(r).passed);
}

TEST_CASE("zn: a dead time, two gains, or a gain that is not a factor are refused") {
    core::context c1, c2, c3;
    CHECK_THROWS_AS(zn("K*T/(s*(s+1)*(s+2))", c1), sdomain::unsupported_error);
    CHECK_THROWS_AS(zn("1/(s^2+K*s+1)", c2), sdomain::unsupported_error);
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    opt.rational_in_s = true;
    opt.allow_delay = true;
    GiNaC::ex g = core::parse("K*exp(-s)/(s+1)", c3, opt).value;
    CHECK_THROWS_AS(design::ziegler_nichols(g, c3, {}), sdomain::unsupported_error);
}

TEST_CASE("zn: an open-loop unstable K(s+1)/(s(s-1)(s+6)(s+10)) is stable only between two "
          "gains; Ku is the upper end and a tuned loop that is unstable says so") {
    core::context ctx;
    auto r = zn("K*(s+1)/(s*(s-1)*(s+6)*(s+10))", ctx);
    REQUIRE(r.found);
    CHECK(r.exact);
    CHECK(GiNaC::normal(r.Ku - (GiNaC::numeric(555, 2) + 15 * GiNaC::sqrt(GiNaC::ex(601)) / 2))
              .is_zero());
    CHECK(r.stable_lower_value == doctest::Approx(555.0 / 2 - 15 * std::sqrt(601.0) / 2));
    REQUIRE(r.others.size() == 1); // the lower end, where the loop becomes stable
    CHECK(r.others[0].omega_value > 0);
    REQUIRE(r.table.size() == 3);
    CHECK(r.table[1].unstable); // ZN's PI destabilises this loop
    CHECK(r.table[1].specs == nullptr);
    CHECK(r.table[1].specs_note.find("unstable") != std::string::npos);
    CHECK(verify_zn(r).passed);
}

TEST_CASE(
    "zn: a nested radical omega_u keeps Pu real: K/(s+1)^10 gives Pu = 2*pi/sqrt(1 - 2*sqrt(5)/5), "
    "not a form with j") {
    core::context ctx;
    auto r = zn("K/(s+1)^10", ctx);
    REQUIRE(r.found);
    CHECK(r.exact);
    CHECK(text(r.omega_u) == "sqrt(1 - 2*sqrt(5)/5)");
    CHECK_FALSE(r.Pu.has(GiNaC::I));
    for (const auto& row : r.table)
        for (const GiNaC::ex& e : {row.Kp, row.Ti, row.Td, row.Ki, row.Kd})
            CHECK_FALSE(e.has(GiNaC::I));
    CHECK(r.Pu_value == doctest::Approx(2 * M_PI / std::sqrt(1 - 2 * std::sqrt(5.0) / 5)));
    CHECK(verify_zn(r).passed);
}

TEST_CASE("zn: a static gain has no poles to move: refused") {
    core::context ctx;
    CHECK_THROWS_AS(zn("5", ctx), sdomain::unsupported_error);
}

TEST_CASE("zn: a loop that becomes stable at K = 57/7 and stays so has no ultimate gain, and its "
          "check samples above 57/7 (fuzz: --verify failed)") {
    core::context ctx;
    auto r = zn("K*s*(s+7)/((s-8)*(s-1)*(s+1))", ctx);
    CHECK_FALSE(r.found);
    CHECK(r.stays_stable);
    CHECK(r.stable_lower_value == doctest::Approx(57.0 / 7));
    CHECK(r.none_reason.find("becomes stable") != std::string::npos);
    auto v = design::verify_zn(r);
    CHECK(v.done);
    CHECK(v.passed);
}
