// Admissible gains for several specifications at once (issue 17 item 2).
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "design/admissible.h"
#include "response/specs.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain;

namespace {
GiNaC::ex parse_s(const std::string& g, core::context& ctx) {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    return core::parse(g, ctx, opt).value;
}

const design::spec_constraint& spec(const design::admissible_result& r, const std::string& name) {
    for (const auto& c : r.specs)
        if (c.name == name) return c;
    FAIL("no spec " << name);
    return r.specs.front();
}

} // namespace

TEST_CASE("design specs: K/(s(s+2)) cannot have e_ss <= 0.2 (K >= 10) and Mp <= 10 % (K <= 1 + "
          "pi^2/ln^2 10)") {
    core::context ctx;
    design::spec_request q;
    q.mp = GiNaC::numeric(1, 10);
    q.ess_ramp = GiNaC::numeric(1, 5);
    auto r = design::admissible_gains(parse_s("K/(s*(s+2))", ctx), q, ctx, false);
    CHECK(r.admissible.empty());
    const auto& e = spec(r, "ess_ramp");
    REQUIRE(e.set.size() == 1);
    CHECK(core::to_text(e.set[0].lower.exact) == "10");
    CHECK_FALSE(e.set[0].lower.open);
    const auto& m = spec(r, "Mp");
    REQUIRE(m.set.size() == 1);
    CHECK(m.exact);
    CHECK(core::to_text(m.set[0].upper.exact) == "1 + pi^2/log(10)^2");
    CHECK(m.set[0].upper.value == doctest::Approx(2.861522835).epsilon(1e-9));
}

TEST_CASE("design specs: K/(s(s+2)) with e_ss <= 1 and Mp <= 20 % admits 2 <= K <= 1 + "
          "pi^2/ln^2 5") {
    core::context ctx;
    design::spec_request q;
    q.mp = GiNaC::numeric(1, 5);
    q.ess_ramp = GiNaC::numeric(1);
    auto r = design::admissible_gains(parse_s("K/(s*(s+2))", ctx), q, ctx, false);
    REQUIRE(r.admissible.size() == 1);
    const auto& iv = r.admissible[0];
    CHECK(core::to_text(iv.lower.exact) == "2");
    CHECK(iv.lower.reason == "ess_ramp");
    CHECK(core::to_text(iv.upper.exact) == "1 + pi^2/log(5)^2");
    CHECK(iv.upper.reason == "Mp");
    CHECK(r.exact);
}

TEST_CASE("design specs: K/(s(s+1)(s+2)) with e_ss <= 1 is 2 <= K < 6, the upper end stability's") {
    core::context ctx;
    design::spec_request q;
    q.ess_ramp = GiNaC::numeric(1);
    auto r = design::admissible_gains(parse_s("K/(s*(s+1)*(s+2))", ctx), q, ctx, false);
    REQUIRE(r.admissible.size() == 1);
    CHECK(core::to_text(r.admissible[0].lower.exact) == "2");
    CHECK(core::to_text(r.admissible[0].upper.exact) == "6");
    CHECK(r.admissible[0].upper.open);
    CHECK(r.admissible[0].upper.reason == "stability");
}

TEST_CASE("design specs: a unit step on a type-0 loop 2K/((s+1)(s+2)) needs K >= 9 for e_ss <= "
          "1/10; a ramp cannot be followed") {
    core::context ctx;
    design::spec_request q;
    q.ess_step = GiNaC::numeric(1, 10);
    auto r = design::admissible_gains(parse_s("2*K/((s+1)*(s+2))", ctx), q, ctx, false);
    REQUIRE(r.admissible.size() == 1);
    CHECK(core::to_text(r.admissible[0].lower.exact) == "9"); // 1/(1 + K) <= 1/10
    q.ess_step.reset();
    q.ess_ramp = GiNaC::numeric(1);
    CHECK(design::admissible_gains(parse_s("2*K/((s+1)*(s+2))", ctx), q, ctx, false)
              .admissible.empty());
}

TEST_CASE("design specs: Mp <= 20 % of K/(s(s+1)(s+2)) from the exact response: the end brackets "
          "Mp = 20 %") {
    core::context ctx;
    design::spec_request q;
    q.mp = GiNaC::numeric(1, 5);
    auto r = design::admissible_gains(parse_s("K/(s*(s+1)*(s+2))", ctx), q, ctx, false);
    REQUIRE(r.admissible.size() == 1);
    const auto& up = r.admissible[0].upper;
    CHECK_FALSE(r.exact);
    CHECK(up.reason == "Mp");
    auto mp = [&](double k) {
        GiNaC::numeric kk(static_cast<long>(std::llround(k * 1e9)), 1000000000);
        GiNaC::ex T = kk / (GiNaC::pow(ctx.s(), 3) + 3 * GiNaC::pow(ctx.s(), 2) + 2 * ctx.s() + kk);
        return *response::analyze_specs(T, ctx, {2, false}).Mp.value;
    };
    CHECK(mp(up.value * (1 - 1e-6)) <= 0.2);
    CHECK(mp(up.value * (1 + 1e-6)) > 0.2);
    CHECK(up.value == doctest::Approx(1.1958).epsilon(1e-3));
}

TEST_CASE("design specs: an Mp of 100 % or more and a non-positive time are bad input") {
    core::context ctx;
    GiNaC::ex g = parse_s("K/(s*(s+2))", ctx);
    design::spec_request q;
    q.mp = GiNaC::numeric(1);
    CHECK_THROWS_AS(design::admissible_gains(g, q, ctx, false), sdomain::input_error);
    q.mp.reset();
    q.ts = GiNaC::numeric(0);
    CHECK_THROWS_AS(design::admissible_gains(g, q, ctx, false), sdomain::input_error);
}

TEST_CASE("design specs: a zero of the loop at s = 0 leaves e_ss = 1 for a step, not a division "
          "by zero (fuzz)") {
    core::context ctx;
    design::spec_request q;
    q.ess_step = GiNaC::numeric(1, 2);
    auto r =
        design::admissible_gains(parse_s("5*K*s*(s+7)/((s+5)*(s+3/4)*(s-3))", ctx), q, ctx, false);
    CHECK(r.admissible.empty());
    q.ess_step = GiNaC::numeric(1);
    r = design::admissible_gains(parse_s("5*K*s*(s+7)/((s+5)*(s+3/4)*(s-3))", ctx), q, ctx, false);
    REQUIRE(r.admissible.size() == r.specs.front().set.size());
    CHECK(spec(r, "ess_step").set.size() == 1); // every K > 0
}
