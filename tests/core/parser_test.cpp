#include "core/context.h"
#include "core/delta.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {
ex value_of(const std::string& text, core::context& ctx, core::parse_options opt = {}) {
    return core::parse(text, ctx, opt).value;
}

int error_column(const std::string& text, core::parse_options opt = {}) {
    core::context ctx;
    try {
        core::parse(text, ctx, opt);
    } catch (const input_error& e) {
        return e.column();
    } catch (const unsupported_error& e) {
        return -e.column();
    }
    return 0;
}

core::parse_options tf_options() {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    o.allow_delay = true;
    return o;
}
} // namespace

TEST_CASE("core: parser reads the arithmetic of DESIGN.md") {
    core::context ctx;
    const ex& s = ctx.s();
    ex K = ctx.parameter("K");
    CHECK((value_of("s^2 + 3*s + 2", ctx) - (s * s + 3 * s + 2)).is_zero());
    CHECK((value_of("s**2", ctx) - s * s).is_zero());
    CHECK((value_of("-s^2", ctx) + s * s).is_zero());         // -(s^2), not (-s)^2
    CHECK((value_of("2^3^2", ctx) - 512).is_zero());          // right associative
    CHECK((value_of("2^-1", ctx) - GiNaC::numeric(1, 2)).is_zero());
    CHECK((value_of("K/(s*(s+1))", ctx) - K / (s * (s + 1))).is_zero());
    CHECK((value_of("1/2*s", ctx) - s / 2).is_zero());
    CHECK(value_of("pi", ctx).is_equal(GiNaC::Pi));
    CHECK(value_of("I^2", ctx).is_equal(-1));
}

TEST_CASE("core: one symbol per name") {
    core::context ctx;
    ex a = value_of("K + K", ctx);
    CHECK(a.is_equal(2 * ctx.parameter("K")));
    ex b = value_of("K1*K2 - K2*K1", ctx);
    CHECK(b.is_zero());
}

TEST_CASE("core: decimals become exact rationals with a note") {
    core::context ctx;
    core::parsed p = core::parse("0.6*s + 1.25e-1", ctx);
    CHECK((p.value - (GiNaC::numeric(3, 5) * ctx.s() + GiNaC::numeric(1, 8))).is_zero());
    REQUIRE(p.notes.size() == 2);
    CHECK(p.notes[0] == "0.6 read as the exact 3/5");
    core::parsed q = core::parse("3", ctx);
    CHECK(q.notes.empty());
}

TEST_CASE("core: functions, Heaviside and DiracDelta") {
    core::context ctx;
    const ex& t = ctx.t();
    ex e = value_of("Heaviside(t-2) + DiracDelta(t) + DiracDelta(t, 2)", ctx);
    CHECK(e.has(GiNaC::step(t - 2)));
    CHECK(e.has(core::dirac_delta(t, 0)));
    CHECK(e.has(core::dirac_delta(t, 2)));
    CHECK(value_of("sqrt(8)", ctx).is_equal(2 * GiNaC::sqrt(ex(2))));
    CHECK(value_of("exp(0)", ctx).is_equal(1));
    CHECK(GiNaC::diff(core::dirac_delta(t, 1), GiNaC::ex_to<GiNaC::symbol>(t)).is_equal(core::dirac_delta(t, 2)));
}

TEST_CASE("core: feedback, series and parallel") {
    core::context ctx;
    const ex& s = ctx.s();
    ex fb = value_of("feedback(10/(s*(s+2)), 1)", ctx);
    CHECK(GiNaC::normal(fb - 10 / (s * s + 2 * s + 10)).is_zero());
    ex pos = value_of("feedback(1/s, 1, +1)", ctx);
    CHECK(GiNaC::normal(pos - 1 / (s - 1)).is_zero());
    ex ser = value_of("series(1/(s+1), 2/(s+2))", ctx);
    CHECK(GiNaC::normal(ser - 2 / ((s + 1) * (s + 2))).is_zero());
    ex par = value_of("parallel(1/(s+1), 1/(s+2))", ctx);
    CHECK(GiNaC::normal(par - (2 * s + 3) / ((s + 1) * (s + 2))).is_zero());
}

TEST_CASE("core: parse errors carry the column") {
    CHECK(error_column("(s+1))/(s+2") == 6);
    CHECK(error_column("") == 1);
    CHECK(error_column("1/0") == 2);
    CHECK(error_column("foo(s)/(s+1)") == 1);
    CHECK(error_column("1/(s-s)") == 2);
    CHECK(error_column("s^3 + 2*s^^2") == 11);
    CHECK(error_column("2s") == 2);
    CHECK(error_column("(s+1)(s+2)") == 6);
    CHECK(error_column("(s+1") == 1);
    CHECK(error_column("s + ") == 5);
    CHECK(error_column("sin(s, 2)") == 1);
    CHECK(error_column("x'") == 2);
    CHECK(error_column("exp") == 1);
    CHECK(error_column("s $ 2") == 3);
    CHECK(error_column("s^2000") == -2);  // over a limit: unsupported
}

TEST_CASE("core: rational-in-s and domain checks") {
    CHECK(error_column("s^(1/2)", tf_options()) == 2);
    CHECK(error_column("sin(s)/s", tf_options()) == 1);
    CHECK(error_column("1/(s+t)", tf_options()) == 6);
    CHECK(error_column("2^s", tf_options()) == 2);
    CHECK(error_column("exp(-2*s)/(s+1)", tf_options()) == 0);
    CHECK(error_column("exp(-2*s+1)/(s+1)", tf_options()) == 1);
    core::parse_options t;
    t.where = core::domain::t_domain;
    CHECK(error_column("exp(-s*t)", t) == 6);
    core::parse_options c;
    c.where = core::domain::constants;
    CHECK(error_column("K > s", c) == 3);  // '>' is not an operator of expressions
}

TEST_CASE("core: reserved names cannot be parameters") {
    core::context ctx;
    CHECK_THROWS_AS(ctx.parameter("s"), input_error);
    CHECK_THROWS_AS(ctx.parameter("exp"), input_error);
    CHECK_NOTHROW(ctx.parameter("K"));
}

TEST_CASE("core: the column offset shifts every column") {
    core::parse_options o;
    o.column_offset = 10;
    CHECK(error_column("1/0", o) == 12);
}

TEST_CASE("parser: regression fuzz 1bd7d51d -- a huge rational exponent is refused before GiNaC computes it") {
    // 55.55^266366555.5 made GiNaC compute (1111/20)^266366555 exactly (out of memory)
    sdomain::core::context ctx;
    CHECK_THROWS_AS(sdomain::core::parse("(000**t^55.55^266366555.5)", ctx), sdomain::unsupported_error);
    CHECK_THROWS_AS(sdomain::core::parse("(5/3)^(2001/2)", ctx), sdomain::unsupported_error);
    CHECK(sdomain::core::parse("4^(3/2)", ctx).value == 8);
}

// teaching review defect 21: the course writes j for the imaginary unit, and engineers 2j
TEST_CASE("core: parser reads j and 2j, 0.5j, -1+j as imaginary numbers (review defect 21)") {
    core::context ctx;
    const ex I = GiNaC::I;
    CHECK(value_of("j", ctx).is_equal(I));
    CHECK(value_of("2j", ctx).is_equal(2 * I));
    CHECK(value_of("1j", ctx).is_equal(I));
    CHECK(value_of("-1+j", ctx).is_equal(-1 + I));
    CHECK(value_of("-1+1j", ctx).is_equal(-1 + I));
    CHECK(value_of("0.5j", ctx).is_equal(I / 2));
    CHECK(value_of("1e-3j", ctx).is_equal(I / 1000));
    CHECK(value_of("3*j*2", ctx).is_equal(6 * I));
    CHECK(ctx.parameters().empty()); // j is no parameter
    CHECK(core::context::is_reserved("j"));
    // 2jw is not 2j*w: a number directly before a name
    CHECK(error_column("2jw") == 2);
}

// teaching review defect 22: s(s+1) is meant as s*(s+1)
TEST_CASE("core: a variable or parameter before ( suggests the product (review defect 22)") {
    auto message = [](const std::string& text) {
        core::context ctx;
        try {
            core::parse(text, ctx, tf_options());
        } catch (const input_error& e) {
            return std::string(e.what()) + " @" + std::to_string(e.column());
        }
        return std::string("no error");
    };
    CHECK(message("s(s+1)") == "'s' is not a function: for a product write s*(s+1) @1");
    CHECK(message("1/(s*(s+1)*s(s+2))") == "'s' is not a function: for a product write s*(s+2) @12");
    CHECK(message("K(s+1)/s") == "unknown function 'K' (for a product write K*(s+1)) @1");
    CHECK(message("T1(s+1)") == "unknown function 'T1' (for a product write T1*(s+1)) @1");
    CHECK(message("foo(s)") == "unknown function 'foo' @1");
}
