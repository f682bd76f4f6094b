// The routh/stability analyses: shift, closed loop, necessary condition, the derivation,
// bad input, and the self-check.
#include "stability/routh.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/prose.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {

ex parse_s(const std::string& text, core::context& ctx) {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    return core::parse(text, ctx, o).value;
}

ex parse_c(const std::string& text, core::context& ctx) {
    core::parse_options o;
    o.where = core::domain::constants;
    return core::parse(text, ctx, o).value;
}

bool has_step(const stability::routh_result& r, const std::string& title_start) {
    for (const auto& st : r.steps.steps)
        if (core::prose_text(st.title).rfind(title_start, 0) == 0) return true;
    return false;
}

} // namespace

TEST_CASE("stability: necessary condition and verified counts (numeric)") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^3-s^2+s+1", ctx), ctx);
    REQUIRE(r.necessary);
    CHECK(!*r.necessary);
    CHECK(*r.coefficient_sign_change);
    REQUIRE(r.stable);
    CHECK(!*r.stable);
    REQUIRE(r.roots);
    CHECK(r.roots->rhp == 2);
    CHECK(r.roots->lhp == 1);
    CHECK(has_step(r, "Necessary condition"));
    CHECK(has_step(r, "Exact root count"));

    core::context c2;
    auto q = stability::analyze_routh(parse_s("s^4+2*s^3+3*s+1", c2), c2);
    CHECK(q.missing_powers == std::vector<int>{2});
    CHECK(!*q.necessary);
}

TEST_CASE("stability: the epsilon method alone miscounts; the verified counts do not") {
    // s^4 + s^3 + 2 s^2 + s + 1... use (s^2 + 1)^2 (s + 1): repeated imaginary roots
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("(s^2+1)^2*(s+1)", ctx), ctx);
    REQUIRE(r.roots);
    CHECK(r.roots->jw == 4);
    CHECK(r.roots->lhp == 1);
    CHECK(r.roots->rhp == 0);
    // roots at the origin are stripped before the array and counted
    core::context c2;
    auto z = stability::analyze_routh(parse_s("s^2*(s+1)*(s-2)", c2), c2);
    CHECK(z.origin == 2);
    REQUIRE(z.roots);
    CHECK(z.roots->jw == 2);
    CHECK(z.roots->origin == 2);
    CHECK(z.roots->rhp == 1);
    CHECK(z.table.rows.front().power == 2);
}

TEST_CASE("stability: --shift counts the roots right of s = -sigma") {
    core::context ctx;
    stability::routh_options o;
    o.has_shift = true;
    o.shift = 1;
    // roots -1/2, -2, -3: one right of -1, two left
    auto r = stability::analyze_routh(parse_s("(2*s+1)*(s+2)*(s+3)", ctx), ctx, o);
    REQUIRE(r.roots);
    CHECK(r.roots->rhp == 1);
    CHECK(r.roots->lhp == 2);
    CHECK(GiNaC::ex_to<GiNaC::symbol>(r.variable).get_name() == "z");
    // with a gain: all poles left of -1 for 8 < K < 18 (K/(s(s+3)(s+5)))
    core::context c2;
    stability::routh_options o2;
    o2.has_shift = true;
    o2.shift = 1;
    auto g = stability::analyze_stability(parse_s("K/(s*(s+3)*(s+5))", c2), 1, false, c2, o2);
    REQUIRE(g.ranges.size() == 1);
    CHECK(g.ranges[0].lower->text == "8");
    CHECK(g.ranges[0].upper->text == "18");
    REQUIRE(g.boundary.size() == 2);
    CHECK(g.boundary[1].roots == std::vector<std::string>{"-1 + I*sqrt(2)", "-1 - I*sqrt(2)"});
    // a symbolic shift: (s+2)(s+3) has every root left of -sigma iff sigma < 2
    core::context c3;
    stability::routh_options o3;
    o3.has_shift = true;
    o3.shift = parse_c("sigma", c3);
    auto s = stability::analyze_routh(parse_s("(s+2)*(s+3)", c3), c3, o3);
    REQUIRE(s.ranges.size() == 1);
    CHECK(!s.ranges[0].lower);
    CHECK(s.ranges[0].upper->text == "2");
}

TEST_CASE("stability: closed loop, feedback H and positive feedback") {
    core::context ctx;
    auto r = stability::analyze_stability(parse_s("K/(s*(s+1)*(s+2))", ctx), 1, false, ctx);
    CHECK(GiNaC::normal(r.characteristic - parse_s("s^3+3*s^2+2*s+K", ctx)).is_zero());
    CHECK(r.command == "stability");
    CHECK(has_step(r, "Characteristic equation"));
    // H = 1/(s+4): (s^3 + 3 s^2 + 2 s)(s + 4) + K
    core::context c2;
    ex g = parse_s("K/(s*(s+1)*(s+2))", c2), h = parse_s("1/(s+4)", c2);
    auto q = stability::analyze_stability(g, h, false, c2);
    CHECK(GiNaC::normal(q.characteristic - parse_s("(s^3+3*s^2+2*s)*(s+4)+K", c2)).is_zero());
    // positive feedback: s^2 + 3 s + 2 - K, stable for K < 2
    core::context c3;
    auto p = stability::analyze_stability(parse_s("K/((s+1)*(s+2))", c3), 1, true, c3);
    CHECK(GiNaC::normal(p.characteristic - parse_s("s^2+3*s+2-K", c3)).is_zero());
    REQUIRE(p.ranges.size() == 1);
    CHECK(!p.ranges[0].lower);
    CHECK(p.ranges[0].upper->text == "2");
    // a dead time cannot be handled by the Routh test
    core::context c4;
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    o.allow_delay = true;
    ex d = core::parse("K*exp(-s)/(s+1)", c4, o).value;
    CHECK_THROWS_AS(stability::analyze_stability(d, 1, false, c4), unsupported_error);
}

TEST_CASE("stability: bad input") {
    core::context ctx;
    CHECK_THROWS_AS(stability::analyze_routh(parse_s("1/s + 1", ctx), ctx), input_error);
    CHECK_THROWS_AS(stability::analyze_routh(parse_s("s - s", ctx), ctx), input_error);
    CHECK_THROWS_AS(stability::analyze_routh(parse_s("(s+1)^101", ctx), ctx), unsupported_error);
    CHECK_THROWS_AS(stability::analyze_routh(parse_s("s^2+I*s+1", ctx), ctx), unsupported_error);
    core::context c2;
    CHECK_THROWS_AS(stability::analyze_routh(parse_s("(s+K)^41", c2), c2), unsupported_error);
    // 'epsilon' is the Routh epsilon
    core::context c3;
    CHECK_THROWS_AS(stability::analyze_routh(parse_s("s^2+epsilon*s+1", c3), c3), input_error);
}

TEST_CASE("stability: --verify re-counts with numeric roots") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^5+2*s^4+24*s^3+48*s^2-25*s-50", ctx), ctx);
    auto v = stability::verify_routh(r, ctx);
    CHECK(v.done);
    CHECK(v.passed);
    core::context c2;
    auto q = stability::analyze_routh(parse_s("s^4+6*s^3+11*s^2+6*s+K", c2), c2);
    auto w = stability::verify_routh(q, c2);
    CHECK(w.done);
    CHECK(w.passed);
    // a wrong claim is caught
    r.roots->rhp += 1;
    r.roots->lhp -= 1;
    CHECK(!stability::verify_routh(r, ctx).passed);
}

TEST_CASE("stability: the derivation follows the course") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^5+2*s^4+24*s^3+48*s^2-25*s-50", ctx), ctx);
    CHECK(has_step(r, "Rows s^5 and s^4"));
    CHECK(has_step(r, "Row s^3: a row of zeros"));
    CHECK(has_step(r, "First column"));
    bool formula = false;
    for (const auto& st : r.steps.steps)
        for (const auto& m : st.math)
            for (const auto& pc : m.pieces)
                if (!pc.is_expr &&
                    pc.plain.find("b1 = -(1/a1)*|a0 a2; a1 a3| = (a1*a2 - a0*a3)/a1 = (2*24 - 1*48)/2 = ") == 0)
                    formula = true;
    CHECK(formula);
    core::context c2;
    auto e = stability::analyze_routh(parse_s("s^3-3*s+2", c2), c2);
    CHECK(has_step(e, "Row s^2: a zero first element"));
}
