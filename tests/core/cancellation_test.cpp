// Pole-zero cancellations recorded while a transfer function is built from parts (issue 14,
// item 2): the factor, where it cancelled, and nothing where nothing cancels.
#include "core/cancellation.h"

#include "core/context.h"
#include "core/parser.h"
#include "core/print.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {

core::parsed parse_tracked(const std::string& text, core::context& ctx, bool track = true) {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    o.track_cancellations = track;
    return core::parse(text, ctx, o);
}

std::vector<std::string> factors(const core::parsed& p) {
    std::vector<std::string> out;
    for (const auto& c : p.cancellations)
        out.push_back(core::to_text(c.factor) +
                      (c.multiplicity > 1 ? "^" + std::to_string(c.multiplicity) : ""));
    return out;
}

} // namespace

TEST_CASE("cancelled_unstable_pole: the parser records what a quotient, product or loop cancels") {
    SUBCASE("a quotient as written: K*(s-1)/((s-1)*(s+2))") {
        core::context ctx;
        auto p = parse_tracked("K*(s-1)/((s-1)*(s+2))", ctx);
        CHECK(factors(p) == std::vector<std::string>{"s - 1"});
        CHECK(p.cancellations[0].where.find("K*(s - 1)") != std::string::npos);
        CHECK(p.cancellations[0].column == 8); // the '/'
        CHECK(p.cancellations_complete);
    }
    SUBCASE("a product: (s-1)/(s+2) * 1/(s-1), and a repeated factor") {
        core::context ctx;
        CHECK(factors(parse_tracked("(s-1)/(s+2)*(1/(s-1))", ctx)) ==
              std::vector<std::string>{"s - 1"});
        CHECK(factors(parse_tracked("(s+3)^2/(s+1)*(s+1)^2/(s+3)^3", ctx)) ==
              std::vector<std::string>{"s + 1", "s + 3^2"});
    }
    SUBCASE("closing a loop: feedback((s-1)/(s+2), 1/(s-1)) = (s-1)/(s+3) hides s = 1") {
        core::context ctx;
        auto p = parse_tracked("feedback((s-1)/(s+2), 1/(s-1))", ctx);
        CHECK(factors(p) == std::vector<std::string>{"s - 1"});
        CHECK(p.cancellations[0].where.find("feedback(") != std::string::npos);
        CHECK(GiNaC::normal(p.value - (ctx.s() - 1) / (ctx.s() + 3)).is_zero());
    }
    SUBCASE("series and parallel") {
        core::context ctx;
        CHECK(factors(parse_tracked("series((s+1)/s, s/(s+2))", ctx)) ==
              std::vector<std::string>{"s"});
        CHECK(factors(parse_tracked("parallel(1/(s+1), 2/(s+1))", ctx)) ==
              std::vector<std::string>{"s + 1"});
    }
    SUBCASE("nothing cancels, or nobody asked") {
        core::context ctx;
        CHECK(parse_tracked("feedback(10/(s*(s+2)), 1)", ctx).cancellations.empty());
        CHECK(parse_tracked("(s+1)/(s+2)*K/(s+3)", ctx).cancellations.empty());
        CHECK(parse_tracked("1/s + 1/s^2", ctx).cancellations.empty()); // a sum as written
        CHECK(parse_tracked("K*(s-1)/((s-1)*(s+2))", ctx, false).cancellations.empty());
    }
    SUBCASE("irrational coefficients and a delay (GiNaC's gcd works over Q: stand-ins)") {
        core::context ctx;
        CHECK(factors(parse_tracked("sqrt(2)*(s-sqrt(2))/((s-sqrt(2))*(s+1))", ctx)) ==
              std::vector<std::string>{"s - sqrt(2)"});
        core::parse_options o;
        o.where = core::domain::s_domain;
        o.rational_in_s = true;
        o.allow_delay = true;
        o.track_cancellations = true;
        CHECK(factors(core::parse("exp(-s)*(s+1)/(s+1)", ctx, o)) ==
              std::vector<std::string>{"s + 1"});
    }
    SUBCASE("a factor with a parameter") {
        core::context ctx;
        CHECK(factors(parse_tracked("(s+a)/((s+a)*(s+2))", ctx)) ==
              std::vector<std::string>{"s + a"});
    }
}

TEST_CASE("cancellations: the checks are bounded by a size budget, not a clock") {
    core::context ctx;
    std::string text = "1";
    for (int k = 0; k < core::max_cancellation_checks + 5; ++k) text += "*(s+1)/(s+1)";
    auto p = parse_tracked(text, ctx);
    CHECK(!p.cancellations_complete);
    CHECK(static_cast<int>(p.cancellations.size()) <= core::max_cancellation_checks);
}

// Regression: the gcd works over Q, so a factor with a complex coefficient was never found;
// I stands in as a symbol now.
TEST_CASE("regression: cancellations with complex coefficients (s - I)/(s - I)") {
    core::context ctx;
    CHECK(factors(parse_tracked("K*(s-I)/((s-I)*(s+2))", ctx)) == std::vector<std::string>{"s - I"});
    core::context ctx2;
    CHECK(factors(parse_tracked("(s+1+2*I)*(s+3)/((s+1+2*I)*(s+5))", ctx2)) ==
          std::vector<std::string>{"s + 1 + 2*I"});
    core::context ctx3; // s^2 + 1 and s - I share a root only through I^2 = -1: not claimed
    CHECK(factors(parse_tracked("(s-I)/(s^2+1)", ctx3)).empty());
}
