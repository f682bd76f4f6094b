#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "locus/loop.h"

#include <doctest/doctest.h>

using namespace sdomain;
using namespace sdomain::locus;

namespace {

loop_form loop_of(const std::string& text, const std::string& gain = "K") {
    core::context ctx;
    core::parse_options po;
    po.where = core::domain::s_domain;
    po.rational_in_s = true;
    po.allow_delay = true;
    ctx.parameter(gain);
    GiNaC::ex g = core::parse(text, ctx, po).value;
    return make_loop(g, ctx, gain);
}

std::string text_of(const core::qpoly& p) {
    core::context ctx;
    return core::to_text(p.to_expr(ctx.s()));
}

} // namespace

TEST_CASE("locus: the loop K*B/A gives A + K*B with A monic") {
    loop_form l = loop_of("2*K*(s+2)/(3*s^2+6*s+9)");
    CHECK(text_of(l.A) == "s^2 + 2*s + 3");
    CHECK(text_of(l.B) == "2/3*s + 4/3");
    CHECK(l.standard_form);
    CHECK(l.gain_in_input);
}

TEST_CASE("locus: without the gain symbol the gain multiplies the whole loop") {
    loop_form l = loop_of("1/(s*(s+1))");
    CHECK_FALSE(l.gain_in_input);
    CHECK(text_of(l.A) == "s^2 + s");
    CHECK(text_of(l.B) == "1");
    // --gain names another symbol
    loop_form a = loop_of("a/(s*(s+a))", "a");
    CHECK(text_of(a.A) == "s^2");
    CHECK(text_of(a.B) == "s + 1");
    CHECK_FALSE(a.standard_form);
}

TEST_CASE("locus: 1 + G = 0 linear in K but G not of the form K*B/A") {
    loop_form l = loop_of("K/(s*(s+K))"); // s^2 + K s + K = s^2 + K (s + 1)
    CHECK(text_of(l.A) == "s^2");
    CHECK(text_of(l.B) == "s + 1");
    CHECK_FALSE(l.standard_form);
    CHECK_FALSE(l.notes.empty());
}

TEST_CASE("locus: bad and unsupported loops") {
    CHECK_THROWS_AS(loop_of("K^2/(s+1)"), unsupported_error); // K non-linear
    CHECK_THROWS_AS(loop_of("K/(s^2+K^2)"), unsupported_error);
    CHECK_THROWS_AS(loop_of("sqrt(K)/(s+1)"), unsupported_error);
    CHECK_THROWS_AS(loop_of("K*sin(s)/(s+1)"), input_error); // not rational in s
    CHECK_THROWS_AS(loop_of("K*s^(1/2)/(s+1)"), input_error);
    CHECK_THROWS_AS(loop_of("K*exp(-2*s)/(s+1)"), unsupported_error); // dead time
    CHECK_THROWS_AS(loop_of("K*(s+1)^2/(s+2)"), unsupported_error);   // improper
    CHECK_THROWS_AS(loop_of("K*a/(s+1)"), input_error);               // another parameter
    CHECK_THROWS_AS(loop_of("a/(s+1)"), input_error);
    CHECK_THROWS_AS(loop_of("0*K/(s+1)"), input_error);             // zero loop
    CHECK_THROWS_AS(loop_of("K*sqrt(2)/(s+1)"), unsupported_error); // irrational coefficient
    CHECK_THROWS_AS(loop_of("K/(s+1)^41"), unsupported_error);      // over the order limit
    CHECK_THROWS_AS(loop_of("K/(s+1)", "s"), input_error);          // reserved name
    try {
        loop_of("K^2/(s+1)");
    } catch (const unsupported_error& e) {
        CHECK(std::string(e.what()).find("non-linearly") != std::string::npos);
    }
}

TEST_CASE("locus: a common factor of A and B is left out with a note") {
    // 1 + G = 0: s^2 + 3 s - 1 + K (s + 3) + 1 = (s + 3)(s + K): s = -3 for every K
    loop_form l = loop_of("1/(s^2+3*s-1+K*(s+3))");
    CHECK(text_of(l.fixed) == "s + 3");
    CHECK(text_of(l.A) == "s");
    CHECK(text_of(l.B) == "1");
    CHECK_FALSE(l.notes.empty());
}
