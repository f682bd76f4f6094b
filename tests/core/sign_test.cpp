#include "core/assumptions.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/radicals.h"
#include "core/print.h"
#include "core/sign.h"

#include <doctest/doctest.h>

using namespace sdomain;
using namespace sdomain::core;
using GiNaC::ex;

namespace {
sign sign_with(const std::string& e, std::vector<std::string> assumptions) {
    context ctx;
    ex x = parse(e, ctx).value;
    for (const auto& a : assumptions) add_assumption(ctx, a);
    return sign_of(x, ctx);
}
} // namespace

TEST_CASE("core: sign of numbers and constants") {
    CHECK(sign_with("3/5", {}) == sign::positive);
    CHECK(sign_with("-2", {}) == sign::negative);
    CHECK(sign_with("0", {}) == sign::zero);
    CHECK(sign_with("sqrt(2) - 1", {}) == sign::positive);
    CHECK(sign_with("pi - 22/7", {}) == sign::negative);
}

TEST_CASE("core: sign under assumptions") {
    CHECK(sign_with("K", {"K>0"}) == sign::positive);
    CHECK(sign_with("K", {}) == sign::unknown);
    CHECK(sign_with("K", {"K>=0"}) == sign::nonnegative);
    CHECK(sign_with("K^2", {}) == sign::nonnegative);
    CHECK(sign_with("K^2 + 1", {}) == sign::positive);
    CHECK(sign_with("J*s", {"J>0"}) == sign::unknown); // s is complex
    CHECK(sign_with("1 - zeta^2", {"0<zeta<1"}) == sign::positive);
    CHECK(sign_with("zeta^2 - 1", {"0<zeta<1"}) == sign::negative);
    CHECK(sign_with("zeta^2 - 1", {"zeta>1"}) == sign::positive);
    CHECK(sign_with("zeta^2 - 1", {"zeta>0"}) == sign::unknown);
    CHECK(sign_with("F/(2*sqrt(J*K))", {"J>0", "K>0", "F>0"}) == sign::positive);
    CHECK(sign_with("wn*(zeta - 1)", {"wn>0", "zeta<1"}) == sign::negative);
    CHECK(sign_with("a - b", {"a > b"}) == sign::positive);
    CHECK(sign_with("b - a", {"a > b"}) == sign::negative);
    CHECK(sign_with("a - b", {"a != b"}) == sign::nonzero);
    CHECK(sign_with("exp(-T)", {}) == sign::positive);
    CHECK(sign_with("K^3 - 6*K^2 + 11*K - 6", {"K>3"}) == sign::positive);  // (K-1)(K-2)(K-3)
    CHECK(sign_with("K^3 - 6*K^2 + 11*K - 6", {"1<K<2"}) == sign::positive);
    CHECK(sign_with("K^3 - 6*K^2 + 11*K - 6", {"2<K<3"}) == sign::negative);
    CHECK(sign_with("K^2 - 2", {"K>2"}) == sign::positive);
}

TEST_CASE("core: assumptions parse, chain and contradict") {
    context ctx;
    ctx.parameter("zeta");
    add_assumption(ctx, "0 < zeta < 1");
    bounds b = ctx.bounds_of(*ctx.find("zeta"));
    REQUIRE(b.lower);
    REQUIRE(b.upper);
    CHECK(*b.lower == 0);
    CHECK(*b.upper == 1);
    CHECK(b.lower_open);
    CHECK_THROWS_AS(add_assumption(ctx, "zeta > 2"), input_error);
    context c2;
    CHECK_THROWS_AS(add_assumption(c2, "K"), parse_error);
    CHECK_THROWS_AS(add_assumption(c2, "1 > 2"), input_error);
    CHECK_THROWS_AS(add_assumption(c2, "s > 0"), input_error);
    CHECK_NOTHROW(add_assumption(c2, "2*K + 1 >= 3"));
    bounds k = c2.bounds_of(*c2.find("K"));
    REQUIRE(k.lower);
    CHECK(*k.lower == 1);
    CHECK_FALSE(k.lower_open);
}

TEST_CASE("core: simplified square roots") {
    context ctx;
    CHECK(to_text(sqrt_simplified(GiNaC::numeric(8))) == "2*sqrt(2)");
    CHECK(to_text(sqrt_simplified(GiNaC::numeric(-12))) == "2*I*sqrt(3)");
    CHECK(to_text(sqrt_simplified(GiNaC::numeric(9, 4))) == "3/2");
    CHECK(to_text(sqrt_simplified(GiNaC::numeric(1, 2))) == "sqrt(2)/2");
    ex e = parse("4*wn^2*(zeta^2-1)", ctx).value;
    add_assumption(ctx, "wn>0");
    add_assumption(ctx, "0<zeta<1");
    CHECK(to_text(sqrt_simplified(e, ctx)) == "2*I*wn*sqrt(1 - zeta^2)");
    context c2;
    ex f = parse("K^2*x", c2).value;
    // sqrt(K^2) is |K| for the real K (issue 14, item 1: was sqrt(K^2*x), printed as nested powers)
    CHECK(to_text(sqrt_simplified(f, c2)) == "Abs(K)*sqrt(x)");
    CHECK(to_text(sqrt_simplified(f, c2, true)) == "K*sqrt(x)");
}

// Issue 14, item 1: sqrt(b^2) stayed sqrt(b^2) for a real b of unknown sign, and its powers
// (b^2)^(3/2) were printed b^2^(3/2). The root of an even power of a real expression is |x|,
// or x, -x when the assumptions give its sign.
TEST_CASE("core: roots of even powers are absolute values (real_abs, even_root_simplified)") {
    context ctx;
    ex b = parse("b", ctx).value, s = ctx.s();
    auto q = [](int p, int r) { return ex(GiNaC::numeric(p, r)); };
    CHECK(sqrt_simplified(parse("b^2", ctx).value, ctx) == GiNaC::abs(b));
    CHECK(to_text(sqrt_simplified(parse("4*b^2*c", ctx).value, ctx)) == "2*Abs(b)*sqrt(c)");
    CHECK(to_text(sqrt_simplified(parse("(a - b)^2", ctx).value, ctx)) == "Abs(a - b)");
    CHECK(real_abs(-2 * b) == 2 * GiNaC::abs(b));
    CHECK(!real_abs(s)); // sqrt(s^2) is no |s| for the complex s
    CHECK(even_root_simplified(GiNaC::pow(GiNaC::pow(b, 2), q(3, 2))) == GiNaC::pow(GiNaC::abs(b), 3));
    CHECK(even_root_simplified(GiNaC::pow(GiNaC::pow(b, 4), q(1, 2))) == GiNaC::pow(b, 2));
    CHECK(even_root_simplified(GiNaC::pow(GiNaC::pow(s, 2), q(1, 2))) == GiNaC::sqrt(GiNaC::pow(s, 2)));
    CHECK(even_root_simplified(GiNaC::pow(GiNaC::pow(b, 3), q(1, 3))) == GiNaC::pow(GiNaC::pow(b, 3), q(1, 3)));
    CHECK(to_text(even_roots_simplified(parse("sin(t*sqrt(b^2))/(2*(b^2)^(3/2))", ctx).value)) ==
          "sin(Abs(b)*t)/(2*Abs(b)^3)");
    // under b > 0 it is b itself, under b < 0 it is -b
    context pos;
    add_assumption(pos, "b > 0");
    ex bp = parse("b", pos).value;
    CHECK(sqrt_simplified(parse("b^2", pos).value, pos) == bp);
    CHECK(even_root_simplified(parse("(b^2)^(3/2)", pos).value, &pos) == GiNaC::pow(bp, 3));
    CHECK(even_root_simplified(parse("(b^3)^(2/3)", pos).value, &pos) == GiNaC::pow(bp, 2));
    context neg;
    add_assumption(neg, "b < 0");
    ex bn = parse("b", neg).value;
    CHECK(sqrt_simplified(parse("b^2", neg).value, neg) == -bn);
    CHECK(even_root_simplified(parse("(b^2)^(3/2)", neg).value, &neg) == -GiNaC::pow(bn, 3));
}
