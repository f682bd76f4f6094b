#include "core/context.h"
#include "core/delta.h"
#include "core/parser.h"
#include "core/print.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {
std::string round(const std::string& text) {
    core::context ctx;
    return core::to_text(core::parse(text, ctx).value);
}
} // namespace

TEST_CASE("core: text printer, textbook order") {
    CHECK(round("2 + s^2 + 3*s") == "s^2 + 3*s + 2");
    CHECK(round("K + s^3 + 2*s + 3*s^2") == "s^3 + 3*s^2 + 2*s + K");
    CHECK(round("-exp(-2*t) + 2*exp(-t)") == "2*exp(-t) - exp(-2*t)");
    CHECK(round("3/5 - 3/10*exp(-t)*sin(2*t) - 3/5*exp(-t)*cos(2*t)") ==
          "3/5 - 3/5*exp(-t)*cos(2*t) - 3/10*exp(-t)*sin(2*t)");
    CHECK(round("(s+3)/(s+1)") == "(s + 3)/(s + 1)");
    CHECK(round("1/(s*(s+1))") == "1/(s*(s + 1))");
    CHECK(round("-1 + I*sqrt(2)") == "-1 + I*sqrt(2)");
    CHECK(round("-I") == "-I");
    CHECK(round("2*I") == "2*I");
    CHECK(round("a/s^2") == "a/s^2");
    CHECK(round("Heaviside(t-2)") == "Heaviside(t - 2)");
    CHECK(round("DiracDelta(t) + 2*DiracDelta(t, 1) + exp(-t)") == "2*DiracDelta(t, 1) + DiracDelta(t) + exp(-t)");
    CHECK(round("pi/2") == "pi/2");
    CHECK(round("sqrt(3)/3 - 1") == "-1 + sqrt(3)/3");
    CHECK(round("(-2)^3") == "-8");
    CHECK(round("x^(1/3)") == "x^(1/3)");
    CHECK(round("1/sqrt(1-zeta^2)") == "1/sqrt(1 - zeta^2)");
}

TEST_CASE("core: text form reads back to the same expression") {
    const char* cases[] = {"(s+3)/((s+1)*(s+2))", "wn^2/(s^2+2*zeta*wn*s+wn^2)", "-3/10*exp(-t)*sin(2*t)",
                           "exp(-a*t)*(cos(w*t) - 2*sin(w*t))", "(1+2*I)*x", "-(s+1)^(-2)",
                           "K1*K2/(1+K1)", "2^(1/2)*3^(1/2)", "t^2*exp(-t)/2", "1/(2*J)*(-F + sqrt(F^2-4*J*K))",
                           "DiracDelta(t, 3) - 2*Heaviside(t - 1)", "-(a+b)", "-1/(-K-1)"};
    for (const char* c : cases) {
        core::context ctx;
        ex e = core::parse(c, ctx).value;
        std::string txt = core::to_text(e);
        ex back = core::parse(txt, ctx).value;
        INFO(c << " -> " << txt);
        CHECK(GiNaC::normal(GiNaC::expand(back - e)).is_zero());
    }
}

TEST_CASE("core: floats print in their shortest round-trip form") {
    CHECK(core::format_double(0.1) == "0.1");
    CHECK(core::format_double(-2.5) == "-2.5");
    CHECK(core::format_double(1e-20) == "1e-20");
    CHECK(core::format_double(0.8774388331233464) == "0.8774388331233464");
}

TEST_CASE("core: LaTeX printer uses the course notation") {
    core::context ctx;
    auto tex = [&](const char* s) { return core::to_latex(core::parse(s, ctx).value); };
    CHECK(tex("wn^2") == "\\omega_{n}^{2}");
    CHECK(tex("zeta") == "\\zeta");
    CHECK(tex("K1") == "K_{1}");
    CHECK(tex("Kp") == "K_{p}");
    CHECK(tex("exp(-t)") == "e^{-t}");
    CHECK(tex("1/(s+1)") == "\\frac{1}{s + 1}");
    CHECK(tex("(s+3)/(s+1)") == "\\frac{s + 3}{s + 1}");
    CHECK(tex("sqrt(2)") == "\\sqrt{2}");
    CHECK(tex("DiracDelta(t, 1)") == "\\delta'\\left(t\\right)");
    CHECK(tex("Heaviside(t)") == "u\\left(t\\right)");
    CHECK(tex("3/2") == "\\frac{3}{2}");
}

TEST_CASE("core: fractions print as written") {
    core::context ctx;
    const ex& s = ctx.s();
    CHECK(core::fraction_text(ex(GiNaC::numeric(3, 5)), s + GiNaC::numeric(1, 2)) == "(3/5)/(s + 1/2)");
    CHECK(core::fraction_text(s + 3, s * s + 3 * s + 2) == "(s + 3)/(s^2 + 3*s + 2)");
    CHECK(core::fraction_text(ex(10), s * s + 2 * s + 10) == "10/(s^2 + 2*s + 10)");
    CHECK(core::fraction_text(ex(4), ex(1)) == "4");
}
