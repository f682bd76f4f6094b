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
    CHECK(round("pi^2/4") == "pi^2/4"); // not 1/4*pi^2 (design: tp <= T needs K >= 1 + pi^2/4)
    CHECK(round("sqrt(3)/3 - 1") == "-1 + sqrt(3)/3");
    CHECK(round("(-2)^3") == "-8");
    CHECK(round("x^(1/3)") == "x^(1/3)");
    CHECK(round("1/sqrt(1-zeta^2)") == "1/sqrt(1 - zeta^2)");
}

// Review defect 9: the course writes coefficients before the power of s and its parameters
// in the order it introduces them.
TEST_CASE("core: the course's factor and term order (teaching review, defect 9)") {
    CHECK(round("2*s*wn*zeta") == "2*zeta*wn*s");                       // 2 zeta wn s
    CHECK(round("C*L*s^2 + C*R*s + 1") == "L*C*s^2 + R*C*s + 1");       // the course's LCs^2 + RCs + 1
    CHECK(round("G*C*H") == "C*G*H");                                   // otherwise by name
    CHECK(round("sqrt(zeta^2-1)") == "sqrt(zeta^2 - 1)");               // not sqrt(-1 + zeta^2)
    CHECK(round("sqrt(1-zeta^2)") == "sqrt(1 - zeta^2)");
    CHECK(round("K^2-4*K+4 + K^0") == "K^2 - 4*K + 5");                 // descending powers of K
    CHECK(round("-1 + K") == "K - 1");
    CHECK(round("s*(F + K*Kh)") == "(F + K*Kh)*s");                     // a coefficient before s
    CHECK(round("(s + 1)*K*s") == "K*s*(s + 1)");
    CHECK(round("1 - exp(-t)") == "1 - exp(-t)");
    // a sum and its negation print alike up to the sign in front (GiNaC may hold either)
    core::context ctx;
    ex k = core::parse("(K^4 - 8*K^3 + 24*K^2 - 32*K + 15)*s", ctx).value;
    CHECK(core::to_text(k) == core::to_text(-(-k)));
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

// Issue 14, item 1: (b^2)^(3/2) was printed b^2^(3/2), which every parser (sdomain's, SymPy's,
// Python's) reads as b^(2^(3/2)), and b^{2}^{\frac{3}{2}} in LaTeX (a double superscript).
TEST_CASE("core: nested powers print with the base of a power parenthesised") {
    core::context ctx;
    ex a = ctx.parameter("a"), b = ctx.parameter("b");
    const ex& s = ctx.s();
    const ex& t = ctx.t();
    auto half = [](int p, int q) { return ex(GiNaC::numeric(p, q)); };
    struct golden {
        ex e;
        const char *text, *latex;
    };
    const golden cases[] = {
        // a power as the base (s is complex: sqrt(s^2) is no |s|)
        {GiNaC::pow(GiNaC::pow(s, 2), half(3, 2)), "(s^2)^(3/2)", "\\left(s^{2}\\right)^{\\frac{3}{2}}"},
        {GiNaC::pow(GiNaC::pow(b, 3), half(2, 3)), "(b^3)^(2/3)", "\\left(b^{3}\\right)^{\\frac{2}{3}}"},
        {GiNaC::pow(GiNaC::pow(b, 3), a), "(b^3)^a", "\\left(b^{3}\\right)^{a}"},
        {GiNaC::pow(GiNaC::pow(s, 2), half(-3, 2)), "1/(s^2)^(3/2)", "\\frac{1}{\\left(s^{2}\\right)^{\\frac{3}{2}}}"},
        // a product, a quotient, a sum as the base
        {GiNaC::pow(a * b, half(1, 3)), "(a*b)^(1/3)", "\\left(a b\\right)^{\\frac{1}{3}}"},
        {GiNaC::pow(a / b, half(1, 3)), "(a/b)^(1/3)", "\\left(\\frac{a}{b}\\right)^{\\frac{1}{3}}"},
        {GiNaC::pow(a + b, half(1, 3)), "(a + b)^(1/3)", "\\left(a + b\\right)^{\\frac{1}{3}}"},
        // a negative number, a negative product, a fraction as the base
        {GiNaC::pow(ex(-2), half(1, 3)), "(-2)^(1/3)", "\\left(-2\\right)^{\\frac{1}{3}}"},
        {GiNaC::pow(-b, half(1, 3)), "(-b)^(1/3)", "\\left(-b\\right)^{\\frac{1}{3}}"},
        {GiNaC::pow(half(1, 2), t), "(1/2)^t", "\\left(\\frac{1}{2}\\right)^{t}"},
        {GiNaC::pow(half(-1, 2), half(1, 3)), "(-1/2)^(1/3)", "\\left(-\\frac{1}{2}\\right)^{\\frac{1}{3}}"},
        {GiNaC::pow(2 * GiNaC::I, t), "(2*I)^t", "\\left(2j\\right)^{t}"},
        // e^{a} as a base, exponents that are not atoms
        {GiNaC::pow(GiNaC::exp(a), b), "exp(a)^b", "\\left(e^{a}\\right)^{b}"},
        {GiNaC::pow(b, half(3, 2)), "b^(3/2)", "b^{\\frac{3}{2}}"},
        {GiNaC::pow(b, 2 * a), "b^(2*a)", "b^{2 a}"},
        {GiNaC::pow(b, -t), "b^(-t)", "b^{-t}"},
        // what needed no parentheses still has none
        {GiNaC::pow(GiNaC::sin(b), 2), "sin(b)^2", "\\sin\\left(b\\right)^{2}"},
        {a / GiNaC::pow(b, 2), "a/b^2", "\\frac{a}{b^{2}}"},
        {GiNaC::pow(s + 1, -2), "1/(s + 1)^2", "\\frac{1}{\\left(s + 1\\right)^{2}}"},
    };
    for (const auto& c : cases) {
        INFO(c.e);
        CHECK(core::to_text(c.e) == c.text);
        CHECK(core::to_latex(c.e) == c.latex);
        // and the text reads back as the same expression
        CHECK(GiNaC::normal(core::parse(c.text, ctx).value - c.e).is_zero());
    }
    // base^expo as written, for derivations (Routh row labels, completing the square)
    CHECK(core::power_text(s, 0) == "s^0");
    CHECK(core::power_text(s + 1, 2) == "(s + 1)^2");
    CHECK(core::power_text(ex(GiNaC::numeric(3, 2)), 2) == "(3/2)^2");
    CHECK(core::power_text(2 * b, 2) == "(2*b)^2");
    CHECK(core::power_latex(GiNaC::pow(b, 2), 3) == "\\left(b^{2}\\right)^{3}");
    CHECK(core::power_latex(s, 4) == "s^{4}");
}

// Issue 14, item 1: sqrt(b^2) of a real b is |b|, which the parser reads back.
TEST_CASE("core: roots of even powers of real expressions print as absolute values") {
    core::context ctx;
    ex a = ctx.parameter("a"), b = ctx.parameter("b");
    const ex& s = ctx.s();
    auto q = [](int p, int r) { return ex(GiNaC::numeric(p, r)); };
    struct golden {
        ex e;
        const char *text, *latex;
    };
    const golden cases[] = {
        {GiNaC::sqrt(GiNaC::pow(b, 2)), "Abs(b)", "\\left|b\\right|"},
        {GiNaC::pow(GiNaC::pow(b, 2), q(3, 2)), "Abs(b)^3", "\\left|b\\right|^{3}"},
        {GiNaC::pow(GiNaC::pow(b, 2), q(-3, 2)), "1/Abs(b)^3", "\\frac{1}{\\left|b\\right|^{3}}"},
        {GiNaC::pow(GiNaC::pow(b, 2), q(1, 3)), "Abs(b)^(2/3)", "\\left|b\\right|^{\\frac{2}{3}}"},
        {GiNaC::sqrt(GiNaC::pow(b, 4)), "b^2", "b^{2}"},
        {GiNaC::sqrt(GiNaC::pow(b, 2)) / 2, "Abs(b)/2", "\\frac{\\left|b\\right|}{2}"},
        {3 * GiNaC::pow(GiNaC::pow(b, 2), q(3, 2)) / 4, "3*Abs(b)^3/4", "\\frac{3 \\left|b\\right|^{3}}{4}"},
        {GiNaC::sqrt(GiNaC::pow(a, 2) * b), "Abs(a)*sqrt(b)", "\\left|a\\right| \\sqrt{b}"},
        {GiNaC::sqrt(GiNaC::pow(a - b, 2)), "Abs(a - b)", "\\left|a - b\\right|"},
        {GiNaC::sqrt(GiNaC::pow(b - a, 2)), "Abs(a - b)", "\\left|a - b\\right|"},
        {GiNaC::sin(GiNaC::sqrt(GiNaC::pow(b, 2)) * ctx.t()), "sin(Abs(b)*t)", "\\sin\\left(\\left|b\\right| t\\right)"},
        // s is complex: sqrt(s^2) is not |s|
        {GiNaC::sqrt(GiNaC::pow(s, 2)), "sqrt(s^2)", "\\sqrt{s^{2}}"},
    };
    for (const auto& c : cases) {
        INFO(c.e);
        CHECK(core::to_text(c.e) == c.text);
        CHECK(core::to_latex(c.e) == c.latex);
    }
    CHECK(core::parse("Abs(b)", ctx).value == GiNaC::abs(b));
    CHECK(core::parse("abs(b)^3", ctx).value == GiNaC::pow(GiNaC::abs(b), 3));
}

// Regression (issue 14): the printer's term order looked t and s up by copying the found
// symbol as a GiNaC::symbol, which sliced the context's realsymbol: the copy equalled no
// term, so t - 2 printed as -2 + t whenever the pointer it replaced was not used.
TEST_CASE("regression: term order finds the context's real symbols s and t") {
    core::context ctx;
    ex t = ctx.t(), s = ctx.s();
    CHECK(core::to_text(t - 2) == "t - 2");
    CHECK(core::to_text(GiNaC::exp(-t) * 2 - GiNaC::exp(-2 * t)) == "2*exp(-t) - exp(-2*t)");
    CHECK(core::to_text(3 + s * s + 2 * s) == "s^2 + 2*s + 3");
}
