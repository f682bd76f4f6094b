#include "core/assumptions.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/transfer_function.h"

#include <doctest/doctest.h>

using namespace sdomain;
using namespace sdomain::core;
using GiNaC::ex;

namespace {
tf_result tf(const std::string& text, context& ctx) {
    parse_options o;
    o.where = domain::s_domain;
    o.rational_in_s = true;
    o.allow_delay = true;
    return analyze_tf(parse(text, ctx, o).value, ctx);
}

std::vector<std::string> texts(const root_set& rs) {
    std::vector<std::string> out;
    for (const auto& v : rs.values_with_multiplicity()) out.push_back(to_text(v));
    return out;
}
} // namespace

TEST_CASE("core: tf of (s+3)/((s+1)(s+2))") {
    context ctx;
    auto r = tf("(s+3)/((s+1)*(s+2))", ctx);
    CHECK(to_text(r.numerator) == "s + 3");
    CHECK(to_text(r.denominator) == "s^2 + 3*s + 2");
    CHECK(texts(r.poles) == std::vector<std::string>{"-1", "-2"});
    CHECK(texts(r.zeros) == std::vector<std::string>{"-3"});
    CHECK(r.dc_gain.is_equal(GiNaC::numeric(3, 2)));
    CHECK(r.type == 0);
    CHECK(r.order == 2);
    CHECK(r.strictly_proper);
}

TEST_CASE("core: tf type, cancellation, feedback") {
    context c1;
    auto a = tf("K/(s*(s+1)*(s+2))", c1);
    CHECK(a.type == 1);
    CHECK(a.order == 3);
    CHECK(a.dc_gain_infinite);
    context c2;
    auto b = tf("(s^2-1)/((s+1)*(s+4)*(s-2))", c2);
    CHECK(texts(b.poles) == std::vector<std::string>{"2", "-4"});
    CHECK(texts(b.zeros) == std::vector<std::string>{"1"});
    CHECK(to_text(b.g.cancelled) == "s + 1");
    context c3;
    auto c = tf("feedback(10/(s*(s+2)), 1)", c3);
    CHECK(to_text(c.denominator) == "s^2 + 2*s + 10");
    context c4;
    auto d = tf("(s^3+1)/(s+2)", c4);
    CHECK_FALSE(d.proper);
    CHECK(d.relative_degree == -2);
    context c5;
    auto e = tf("4/(2*s^2+4*s+8)", c5);
    CHECK(to_text(e.denominator) == "s^2 + 2*s + 4"); // monic
    CHECK(to_text(e.numerator) == "2");
}

TEST_CASE("core: tf delays and errors") {
    context c1;
    auto a = tf("exp(-2*s)/(s+1)", c1);
    CHECK(a.g.delay.is_equal(2));
    CHECK(a.dc_gain.is_equal(1));
    context c2;
    CHECK_THROWS_AS(tf("exp(2*s)/(s+1)", c2), unsupported_error);
    context c3;
    CHECK_THROWS_AS(tf("exp(-s)/(s+1) + 1/s", c3), unsupported_error);
    context c4;
    CHECK_THROWS_AS(tf("s^(1/2)", c4), input_error);
}
