// Lead and lag compensators by the root locus (issue 17 item 4), answers worked by hand.
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "design/compensator.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain;
using GiNaC::ex;
using GiNaC::numeric;

namespace {
ex parse_s(const std::string& g, core::context& ctx) {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    return core::parse(g, ctx, opt).value;
}

bool same(const ex& a, const ex& b) {
    return GiNaC::normal(GiNaC::expand(a - b)).is_zero();
}

const ex r3 = GiNaC::sqrt(ex(3));

design::lead_request spec(const numeric& zeta, const numeric& wn) {
    design::lead_request q;
    q.zeta = zeta;
    q.wn = wn;
    return q;
}
} // namespace

TEST_CASE("lead: Ogata's 4/(s(s+2)) at zeta = 1/2, wn = 4: deficiency 30 deg, bisector zero "
          "4 sqrt(3) - 4, pole 2 + 2 sqrt(3), K = 3 + sqrt(3), third pole -2 sqrt(3)") {
    core::context ctx;
    auto r = design::design_lead(parse_s("4/(s*(s+2))", ctx), spec(numeric(1, 2), 4), ctx, true);
    CHECK(same(r.s0, -2 + 2 * r3 * GiNaC::I));
    REQUIRE(r.terms.size() == 2);
    CHECK(same(r.angle_G.exact, -numeric(7, 6) * GiNaC::Pi));
    CHECK(same(r.deficiency.exact, GiNaC::Pi / 6));
    CHECK(r.deficiency.deg == doctest::Approx(30));
    CHECK(r.method == "bisector");
    REQUIRE(r.designed);
    CHECK(same(r.zero.exact, 4 * r3 - 4));
    CHECK(same(r.pole.exact, 2 + 2 * r3));
    CHECK(same(r.zero_angle.exact, numeric(5, 12) * GiNaC::Pi)); // 75°
    CHECK(same(r.pole_angle.exact, GiNaC::Pi / 4));              // 45°
    CHECK(same(r.K.exact, 3 + r3));
    CHECK(r.s0_is_pole);
    REQUIRE(r.other_poles.size() == 1);
    CHECK(same(r.other_poles[0], -2 * r3));
    CHECK(r.poles_exact);
    CHECK(r.dominant);
    CHECK(r.dominance == doctest::Approx(std::sqrt(3.0)));
    CHECK(r.specs.has_value());
    CHECK(design::verify_lead(r).passed);
}

TEST_CASE("lead: the zero given at -2 cancels the plant pole: pole -4, K = 4, closed loop "
          "(s + 2)(s^2 + 4s + 16)") {
    core::context ctx;
    auto q = spec(numeric(1, 2), 4);
    q.zero = ex(2);
    auto r = design::design_lead(parse_s("4/(s*(s+2))", ctx), q, ctx, false);
    REQUIRE(r.designed);
    CHECK(r.method == "zero");
    CHECK(same(r.pole.exact, 4));
    CHECK(same(r.K.exact, 4));
    CHECK(same(r.pole_angle.exact, GiNaC::Pi / 3));
    REQUIRE(r.other_poles.size() == 1);
    CHECK(same(r.other_poles[0], -2));
    CHECK(r.s0_is_pole);
}

TEST_CASE("lead: --at gives the same design as zeta and wn") {
    core::context ctx;
    design::lead_request q;
    q.at = -2 + 2 * r3 * GiNaC::I;
    auto r = design::design_lead(parse_s("4/(s*(s+2))", ctx), q, ctx, false);
    CHECK(same(r.K.exact, 3 + r3));
    CHECK(same(r.zero.exact, 4 * r3 - 4));
}

TEST_CASE("lead: 1/(s(s+1)(s+2)) at s0 = -1 + j: deficiency 90 deg needs the nested root of "
          "the bisector and still puts s0 exactly on the closed loop") {
    core::context ctx;
    design::lead_request q;
    q.at = -1 + GiNaC::I;
    auto r = design::design_lead(parse_s("1/(s*(s+1)*(s+2))", ctx), q, ctx, false);
    // angles at -1 + j: s: 135°, s + 1: 90°, s + 2: 45°, sum -270°, deficiency 90°
    CHECK(same(r.angle_G.exact, -numeric(3, 2) * GiNaC::Pi));
    CHECK(same(r.deficiency.exact, GiNaC::Pi / 2));
    REQUIRE(r.designed);
    CHECK(r.s0_is_pole);
    CHECK(r.zero_angle.deg == doctest::Approx(112.5));
    CHECK(r.pole_angle.deg == doctest::Approx(22.5));
    // z = 1 + cot 112.5° = 2 - sqrt(2), p = 1 + cot 22.5° = 2 + sqrt(2)
    CHECK(same(r.zero.exact, 2 - GiNaC::sqrt(ex(2))));
    CHECK(same(r.pole.exact, 2 + GiNaC::sqrt(ex(2))));
    CHECK(design::verify_lead(r).passed);
    CHECK(!r.notes.empty()); // more than 60°: two stages suggested
}

TEST_CASE("lead: no lead where the deficiency is not positive") {
    core::context ctx;
    // 4/(s(s+2)) with zeta = 1/2, wn = 2: s0 = -1 + j sqrt(3) is on the locus (K = 1)
    auto r = design::design_lead(parse_s("4/(s*(s+2))", ctx), spec(numeric(1, 2), 2), ctx, false);
    CHECK(r.method == "gain");
    CHECK(!r.lead_needed);
    CHECK(same(r.K.exact, 1));
    CHECK(same(r.deficiency.exact, 0));
    // s0 = -1/2 + j sqrt(3)/2: the loop has excess angle there
    auto n = design::design_lead(parse_s("4/(s*(s+2))", ctx), spec(numeric(1, 2), 1), ctx, false);
    CHECK(n.method == "none");
    CHECK(n.deficiency.deg < 0);
    CHECK(!n.designed);
}

TEST_CASE("lead: bad input") {
    core::context ctx;
    ex g = parse_s("4/(s*(s+2))", ctx);
    CHECK_THROWS_AS(design::design_lead(g, spec(numeric(3, 2), 4), ctx, false), input_error);
    CHECK_THROWS_AS(design::design_lead(g, spec(0, 4), ctx, false), input_error);
    CHECK_THROWS_AS(design::design_lead(g, spec(1, 4), ctx, false), input_error);
    CHECK_THROWS_AS(design::design_lead(g, spec(numeric(1, 2), -1), ctx, false), input_error);
    auto q = spec(numeric(1, 2), 4);
    q.zero = ex(-1);
    CHECK_THROWS_AS(design::design_lead(g, q, ctx, false), input_error);
    q.zero = ex(10); // the zero at -10 adds about 14°, less than 30°
    CHECK_THROWS_AS(design::design_lead(g, q, ctx, false), input_error);
    design::lead_request a;
    a.at = ex(1) + GiNaC::I;
    CHECK_THROWS_AS(design::design_lead(g, a, ctx, false), input_error);
    // 1/s^3 at -1 + j: the deficiency is 225° - 180° ... three poles at the origin give
    // -405° = -45°, deficiency -135°: no lead
    a.at = -1 + GiNaC::I;
    auto r = design::design_lead(parse_s("1/s^3", ctx), a, ctx, false);
    CHECK(r.method == "none");
    // 1/(s^2 (s + 10)) at -1 + j: 2*135° + atan(1/9) = 276.3°: deficiency 96.3°, the bisector
    // still works (96.3° < 135°)
    auto b = design::design_lead(parse_s("1/(s^2*(s+10))", ctx), a, ctx, false);
    CHECK(b.designed);
    CHECK(b.s0_is_pole);
}

TEST_CASE("lag: K/(s(s+2)) at zeta = 1/2 (K = 4, Kv = 2), e_ss = 1/20 for the ramp: beta = 10, "
          "zero -1/10, pole -1/100, angle -atan(30 sqrt(3)/1297)") {
    core::context ctx;
    design::lag_request q;
    q.order = 1;
    q.ess = numeric(1, 20);
    q.zeta = numeric(1, 2);
    auto r = design::design_lag(parse_s("K/(s*(s+2))", ctx), q, ctx, true);
    CHECK(same(r.K, 4));
    CHECK(same(r.s0, -1 + r3 * GiNaC::I));
    CHECK(same(r.constant_now, 2));
    CHECK(same(r.constant_needed, 20));
    CHECK(same(r.beta, 10));
    CHECK(same(r.zero, numeric(1, 10)));
    CHECK(same(r.pole, numeric(1, 100)));
    CHECK(same(r.angle.exact, -GiNaC::atan(30 * r3 / 1297)));
    CHECK(r.angle.deg == doctest::Approx(-2.2940).epsilon(1e-4));
    CHECK(r.closed_loop_poles.size() == 3);
    CHECK(r.new_zeta == doctest::Approx(0.5).epsilon(0.05));
    CHECK(design::verify_lag(r).passed);
}

TEST_CASE("lag: the gain as given, the step error, and the refusals") {
    core::context ctx;
    design::lag_request q;
    q.order = 0;
    q.ess = numeric(1, 11); // Kp = 10 needed
    auto r = design::design_lag(parse_s("8/((s+1)*(s+4))", ctx), q, ctx, false);
    CHECK(same(r.constant_now, 2));
    CHECK(same(r.beta, 5));
    q.order = 1;
    CHECK_THROWS_AS(design::design_lag(parse_s("8/((s+1)*(s+4))", ctx), q, ctx, false),
                    unsupported_error);
    q.order = 0;
    CHECK_THROWS_AS(design::design_lag(parse_s("K/((s+1)*(s+4))", ctx), q, ctx, false),
                    input_error);
    auto z = design::design_lag(parse_s("8/(s*(s+4))", ctx), q, ctx, false);
    CHECK(!z.lag_needed);
}

TEST_CASE("lead: complex plant poles -1 +- 2j at s0 = -3/2 + j 3 sqrt(3)/2: zero 4 - sqrt(13), "
          "pole 12 + 3 sqrt(13), K = 13 + 4 sqrt(13)") {
    core::context ctx;
    auto r = design::design_lead(parse_s("(s+3)/(s*(s^2+2*s+5))", ctx), spec(numeric(1, 2), 3), ctx,
                                 false);
    REQUIRE(r.designed);
    CHECK(r.terms.size() == 4); // the zero -3 and the poles 0, -1 +- 2j
    CHECK(same(r.deficiency.exact, GiNaC::Pi - GiNaC::atan(2 * r3)));
    CHECK(same(r.zero.exact, 4 - GiNaC::sqrt(ex(13))));
    CHECK(same(r.pole.exact, 12 + 3 * GiNaC::sqrt(ex(13))));
    CHECK(same(r.K.exact, 13 + 4 * GiNaC::sqrt(ex(13))));
    CHECK(r.s0_is_pole);
}

TEST_CASE("lead: a closed-loop pole nearly cancelled by the compensator zero does not spoil "
          "dominance") {
    core::context ctx;
    // 10/(s(s+1)(s+5)) at zeta = 0.6, wn = 2: a closed-loop pole at -1.0143 beside the zero
    // at -1.0078, right of s0 = -1.2 + 1.6j
    auto r =
        design::design_lead(parse_s("10/(s*(s+1)*(s+5))", ctx), spec(numeric(3, 5), 2), ctx, false);
    REQUIRE(r.designed);
    CHECK(r.s0_is_pole);
    CHECK(r.dominant);
}

TEST_CASE("lead: a deficiency above the angle of s0 leaves the bisector no pole: unsupported") {
    core::context ctx;
    auto g = parse_s("5/((s+1)^2*(s+3)*(s+6))", ctx);
    CHECK_THROWS_AS(design::design_lead(g, spec(numeric(7, 10), 3), ctx, false), unsupported_error);
}

TEST_CASE("lag: a numeric dominant pole gives decimals, not an exact-looking float angle") {
    core::context ctx;
    design::lag_request q;
    q.order = 1;
    q.ess = numeric(1, 20);
    auto r = design::design_lag(parse_s("10/(s*(s+1)*(s+5))", ctx), q, ctx, false);
    REQUIRE(r.lag_needed);
    CHECK(same(r.beta, 10));
    CHECK(!r.angle.has_exact);
    CHECK(r.angle.deg == doctest::Approx(-1.0845).epsilon(1e-3));
    CHECK(design::verify_lag(r).passed);
}

TEST_CASE("lead: s0 at a pole of G is refused, not a division by zero (fuzz)") {
    core::context ctx;
    // zeta = 1/2, wn = 1 puts s0 on s^2 + s + 1, a factor of the plant's denominator
    CHECK_THROWS_AS(design::design_lead(parse_s("(s+9)/(s*(s^2+s+1)*(s+7))", ctx),
                                        spec(numeric(1, 2), numeric(1)), ctx, false),
                    sdomain::unsupported_error);
}

TEST_CASE("lead: an improper loop is refused, not an internal error (fuzz)") {
    core::context ctx;
    CHECK_THROWS_AS(design::design_lead(parse_s("5*s*(s-9)*(s+1)/(s+2)", ctx),
                                        spec(numeric(1, 2), numeric(2)), ctx, false),
                    sdomain::unsupported_error);
}
