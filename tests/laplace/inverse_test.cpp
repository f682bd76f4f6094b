#include "core/errors.h"
#include "core/prose.h"
#include "laplace/inverse.h"
#include "laplace/modes.h"
#include "laplace_test_util.h"

#include <doctest/doctest.h>

#include <algorithm>

using namespace sdomain;
using GiNaC::ex;

namespace {

laplace::inverse_result inv(const std::string& F, core::context& ctx, bool time_domain = true) {
    laplace::inverse_options o;
    o.time_domain = time_domain;
    return laplace::inverse_laplace(lt::s_expr(F, ctx), ctx, o);
}

// f(t) equals `want` at sample times, and its transform is F
void check_pair(const std::string& F, const std::string& want) {
    core::context ctx;
    laplace::inverse_result r = inv(F, ctx);
    INFO(F << " -> " << core::to_text(r.result));
    REQUIRE(r.has_result);
    CHECK_FALSE(r.result.has(GiNaC::I));
    CHECK(lt::same_values(r.result, lt::t_expr(want, ctx), ctx));
    CHECK(lt::same(r.expansion, r.input));
}

} // namespace

TEST_CASE("laplace: inverse of the course examples") {
    check_pair("(s+3)/((s+1)*(s+2))", "2*exp(-t) - exp(-2*t)");
    check_pair("(s^2+2*s+3)/(s+1)^3", "exp(-t) + t^2*exp(-t)");
    check_pair("3/(s*(s^2+2*s+5))", "3/5 - 3/10*exp(-t)*sin(2*t) - 3/5*exp(-t)*cos(2*t)");
    core::context ctx;
    auto r = inv("(s^3+5*s^2+9*s+7)/((s+1)*(s+2))", ctx);
    CHECK(core::to_text(r.result) == "DiracDelta(t, 1) + 2*DiracDelta(t) + 2*exp(-t) - exp(-2*t)");
    REQUIRE(r.impulses.size() == 2);
    CHECK(r.impulses[0].order == 0);
    CHECK(r.impulses[0].coefficient == 2);
    CHECK(r.impulses[1].order == 1);
}

TEST_CASE("laplace: residues, poles and real forms") {
    core::context ctx;
    auto r = inv("(s+3)/((s+1)*(s+2))", ctx);
    REQUIRE(r.terms.size() == 2);
    CHECK(r.terms[0].pole == -1); // slowest first
    CHECK(r.terms[0].coefficients == std::vector<ex>{2});
    CHECK(r.terms[1].pole == -2);
    CHECK(r.terms[1].coefficients == std::vector<ex>{-1});
    // repeated: Laurent coefficients 1, 0, 2 over (s+1), (s+1)^2, (s+1)^3
    r = inv("(s^2+2*s+3)/(s+1)^3", ctx);
    REQUIRE(r.terms.size() == 1);
    CHECK(r.terms[0].multiplicity == 3);
    CHECK(r.terms[0].coefficients == std::vector<ex>{1, 0, 2});
    // complex pair: one term standing for both, residue (A p + B)/(p - conj p)
    r = inv("3/(s*(s^2+2*s+5))", ctx);
    REQUIRE(r.terms.size() == 2);
    CHECK(r.terms[1].conjugate);
    CHECK(r.terms[1].pole == -1 + 2 * GiNaC::I);
    CHECK(lt::same(r.terms[1].coefficients[0],
                   ex(GiNaC::numeric(-3, 10)) + GiNaC::numeric(3, 20) * GiNaC::I));
    REQUIRE(r.factors.size() == 2);
    CHECK(r.factors[1].kind == laplace::factor_term::complex_pair);
    CHECK(r.factors[1].alpha == 1);
    CHECK(r.factors[1].beta == 2);
    CHECK(lt::same(r.factors[1].numerators[0], lt::s_expr("-3/5*s - 6/5", ctx)));
}

TEST_CASE("laplace: repeated quadratics, irrational poles, high multiplicity") {
    check_pair("1/(s^2+1)^2", "(sin(t) - t*cos(t))/2");
    check_pair("s/(s^2+1)^2", "t*sin(t)/2");
    check_pair("1/(s^2+4)^3", "((3 - 4*t^2)*sin(2*t) - 6*t*cos(2*t))/256");
    check_pair("1/((s+1)^2+4)^2", "exp(-t)*(sin(2*t) - 2*t*cos(2*t))/16");
    check_pair("1/(s^2-2)", "(exp(sqrt(2)*t) - exp(-sqrt(2)*t))/(2*sqrt(2))");
    check_pair("1/(s^2-2)^2", "(sqrt(2)*t*cosh(sqrt(2)*t) - sinh(sqrt(2)*t))/(4*sqrt(2))");
    check_pair("(s+1)/(s^2+2*s-1)", "exp(-t)*cosh(sqrt(2)*t)");
    check_pair("1/(s+2)^7", "t^6*exp(-2*t)/720");
    check_pair("1/s^4", "t^3/6");
    check_pair("5/(s*(s+1)^2*(s^2+1)^2)",
               "5/4*(-t - 3)*exp(-t) + 5/4*(t*cos(t) - 3*sin(t) - cos(t) + 4)");
}

TEST_CASE("laplace: improper functions give impulses; delays give shifted terms") {
    check_pair("(s^2+1)/(s^2+3*s+2)", "DiracDelta(t) + 2*exp(-t) - 5*exp(-2*t)");
    core::context ctx;
    auto r = inv("exp(-2*s)/(s+1) + 1/s", ctx);
    REQUIRE(r.has_result);
    CHECK(lt::same(r.result, lt::t_expr("1 + exp(-(t-2))*Heaviside(t-2)", ctx)));
    r = inv("(1-exp(-s))/s", ctx);
    CHECK(lt::same(r.result, lt::t_expr("1 - Heaviside(t-1)", ctx)));
    r = inv("s*exp(-3*s)/(s+1)", ctx);
    CHECK(lt::same(r.result, lt::t_expr("DiracDelta(t-3) - exp(3-t)*Heaviside(t-3)", ctx)));
    REQUIRE(r.impulses.size() == 1);
    CHECK(r.impulses[0].delay == 3);
    r = inv("exp(-T*s)/(s+1)", ctx);
    CHECK(r.conditions == std::vector<std::string>{"T >= 0"});
    CHECK(lt::same(r.result, lt::t_expr("exp(T-t)*Heaviside(t-T)", ctx)));
}

TEST_CASE("laplace: irreducible cubic -> numeric poles, the factor kept exactly") {
    core::context ctx;
    auto r = inv("1/(s^3+s+1)", ctx);
    REQUIRE(r.has_result);
    CHECK_FALSE(r.exact);
    REQUIRE(r.factors.size() == 1);
    CHECK(r.factors[0].kind == laplace::factor_term::numeric_roots);
    CHECK(lt::same(r.factors[0].factor, lt::s_expr("s^3+s+1", ctx)));
    CHECK(lt::same(r.factors[0].numerators[0], ex(1)));
    REQUIRE(r.terms.size() == 2); // one real root, one complex pair
    CHECK_FALSE(r.result.has(GiNaC::I));
    // residues sum to zero (deg N <= deg D - 2): c_real + 2 Re c_pair = 0
    laplace::compiled_modes m = laplace::compile_modes(r);
    double sum = 0;
    for (const auto& md : m.modes)
        sum += md.conjugate ? 2 * md.coefficient.real() : md.coefficient.real();
    CHECK(std::abs(sum) < 1e-14);
    // f''(0+) = 1 for 1/(s^3+s+1): check f at small t, f ~ t^2/2
    CHECK(std::abs(m(1e-3) - 0.5e-6) < 1e-9);
    // parfrac stays exact over Q: -1/(s+1) + (s^2 - s + 3)/(s^3 + s + 1)
    auto p = inv("(s+2)/((s+1)*(s^3+s+1))", ctx, false);
    CHECK(lt::same(p.expansion, p.input));
    REQUIRE(p.factors.size() == 2);
    for (const auto& f : p.factors) {
        if (f.degree == 1)
            CHECK(lt::same(f.numerators[0], ex(-1)));
        else
            CHECK(lt::same(f.numerators[0], lt::s_expr("s^2 - s + 3", ctx)));
    }
}

TEST_CASE("laplace: symbolic coefficients") {
    core::context ctx;
    auto r = inv("((s+3)*a+b)/(s^2+3*s+2)", ctx);
    REQUIRE(r.has_result);
    CHECK(lt::same(r.result, lt::t_expr("(2*a+b)*exp(-t) - (a+b)*exp(-2*t)", ctx)));
    // a != b and a = b: both branches, never a silent generic answer
    r = inv("1/((s+a)*(s+b))", ctx);
    REQUIRE_FALSE(r.has_result);
    REQUIRE(r.cases.size() == 2);
    CHECK(r.cases[0].condition == "a != b");
    CHECK(lt::same(r.cases[0].result.result, lt::t_expr("(exp(-a*t) - exp(-b*t))/(b-a)", ctx)));
    CHECK(r.cases[1].condition == "a == b");
    CHECK(lt::same(r.cases[1].result.result, lt::t_expr("t*exp(-b*t)", ctx)));
    // a pole rational in the parameters
    r = inv("K/(T*s+1)", ctx);
    REQUIRE(r.has_result);
    CHECK(lt::same(r.result, lt::t_expr("K/T*exp(-t/T)", ctx)));
    CHECK(r.conditions == std::vector<std::string>{"T != 0"});
}

// Issue 14 item 9: a parameter value that turns s^2 + b^2 into s^2 (the pair +-jb meets at
// the origin) or makes two quadratics equal is a case of its own; the generic answer is
// 0/0 there.
TEST_CASE("laplace: a parameter that puts a pole at the origin is a case of its own") {
    core::context ctx;
    auto r = inv("1/((s+a)*(s^2+b^2))", ctx);
    REQUIRE_FALSE(r.has_result);
    REQUIRE(r.cases.size() == 3);
    CHECK(r.cases[0].condition == "b != 0");
    CHECK(lt::same(r.cases[0].result.result,
                   lt::t_expr("(exp(-a*t) - cos(b*t) + a*sin(b*t)/b)/(a^2+b^2)", ctx)));
    CHECK(r.cases[1].condition == "b == 0 & a != 0");
    CHECK(lt::same(r.cases[1].result.result, lt::t_expr("t/a - 1/a^2 + exp(-a*t)/a^2", ctx)));
    CHECK(r.cases[2].condition == "b == 0 & a == 0");
    CHECK(lt::same(r.cases[2].result.result, lt::t_expr("t^2/2", ctx)));
    for (const auto& c : r.cases) CHECK(c.result.conditions.empty());

    // two quadratics: a^2 == b^2 is one coincidence (F depends on a only through a^2). The
    // order of the questions follows GiNaC's term order (symbol history), so the cases are
    // looked up by their conditions, each a set of conjuncts.
    r = inv("1/((s^2+a^2)*(s^2+b^2))", ctx);
    REQUIRE_FALSE(r.has_result);
    auto conjuncts = [](const std::string& c) {
        std::vector<std::string> out;
        size_t at = 0;
        while (true) {
            size_t amp = c.find(" & ", at);
            out.push_back(c.substr(at, amp - at));
            if (amp == std::string::npos) break;
            at = amp + 3;
        }
        std::sort(out.begin(), out.end());
        return out;
    };
    auto result_for = [&](std::vector<std::string> want) -> ex {
        std::sort(want.begin(), want.end());
        for (const auto& c : r.cases)
            if (conjuncts(c.condition) == want) return c.result.result;
        FAIL("no case " << want.size());
        return 0;
    };
    REQUIRE(r.cases.size() == 5);
    CHECK(lt::same(result_for({"a != 0", "b != 0", "a^2 != b^2"}),
                   lt::t_expr("(sin(b*t)/b - sin(a*t)/a)/(a^2-b^2)", ctx)));
    CHECK(lt::same(result_for({"a != 0", "b != 0", "a^2 == b^2"}),
                   lt::t_expr("(sin(b*t) - b*t*cos(b*t))/(2*b^3)", ctx)));
    CHECK(lt::same(result_for({"a != 0", "b == 0"}), lt::t_expr("t/a^2 - sin(a*t)/a^3", ctx)));
    CHECK(lt::same(result_for({"a == 0", "b != 0"}), lt::t_expr("t/b^2 - sin(b*t)/b^3", ctx)));
    CHECK(lt::same(result_for({"a == 0", "b == 0"}), lt::t_expr("t^3/6", ctx)));

    // the real pair s^2 - b^2 meets at the origin too
    r = inv("1/(s^2-b^2)", ctx);
    REQUIRE(r.cases.size() == 2);
    CHECK(r.cases[1].condition == "b == 0");
    CHECK(lt::same(r.cases[1].result.result, lt::t_expr("t", ctx)));
    // assumptions that keep b away from 0 leave one answer, sin(b t)/b with no sqrt(b^2)
    core::context c2;
    ex F = lt::s_expr("1/(s^2+b^2)", c2);
    core::add_assumption(c2, "b!=0");
    auto r2 = laplace::inverse_laplace(F, c2);
    REQUIRE(r2.has_result);
    CHECK(core::to_text(r2.result) == "sin(b*t)/b");
}

TEST_CASE("laplace: a parameter-dependent discriminant is decided by the assumptions, else split") {
    {
        core::context ctx;
        ex F = lt::s_expr("wn^2/(s^2+2*zeta*wn*s+wn^2)", ctx);
        core::add_assumption(ctx, "0<zeta<1");
        core::add_assumption(ctx, "wn>0");
        auto r = laplace::inverse_laplace(F, ctx);
        REQUIRE(r.has_result);
        CHECK(lt::same(
            r.result,
            lt::t_expr("wn/sqrt(1-zeta^2)*exp(-zeta*wn*t)*sin(wn*sqrt(1-zeta^2)*t)", ctx)));
        CHECK(r.factors[0].kind == laplace::factor_term::complex_pair);
        CHECK(r.final_value.applies);
        CHECK(r.final_value.value == 0);
    }
    {
        core::context ctx;
        ex F = lt::s_expr("wn^2/(s^2+2*zeta*wn*s+wn^2)", ctx);
        core::add_assumption(ctx, "zeta>0");
        core::add_assumption(ctx, "wn>0");
        auto r = laplace::inverse_laplace(F, ctx);
        REQUIRE_FALSE(r.has_result);
        REQUIRE(r.cases.size() == 3);
        CHECK(r.cases[0].condition == "zeta < 1");
        CHECK(r.cases[1].condition == "zeta == 1");
        CHECK(r.cases[2].condition == "zeta > 1");
        CHECK(lt::same(r.cases[1].result.result, lt::t_expr("wn^2*t*exp(-wn*t)", ctx)));
        // zeta > 1: two real poles, exponentials
        GiNaC::exmap at{{ctx.parameter("zeta"), 2}, {ctx.parameter("wn"), 3}};
        CHECK(lt::same_values(
            r.cases[2].result.result.subs(at),
            lt::t_expr("9/(2*sqrt(27))*(exp((-6+sqrt(27))*t) - exp((-6-sqrt(27))*t))", ctx), ctx));
        CHECK_FALSE(r.cases[0].result.result.has(GiNaC::I));
    }
    {
        core::context ctx; // no assumption at all: every branch, also zeta < -1
        auto r = inv("1/(s^2+2*zeta*s+1)", ctx);
        REQUIRE_FALSE(r.has_result);
        CHECK(r.cases.size() == 5);
    }
    {
        core::context ctx; // two parameters: the discriminant itself is the condition
        ex F = lt::s_expr("K/(J*s^2+F*s+K)", ctx);
        for (const char* a : {"J>0", "F>0", "K>0"}) core::add_assumption(ctx, a);
        auto r = laplace::inverse_laplace(F, ctx);
        REQUIRE_FALSE(r.has_result);
        REQUIRE(r.cases.size() == 3);
        CHECK(r.cases[0].condition == "F^2 - 4*J*K < 0");
        CHECK(r.cases[1].condition == "J == F^2/(4*K)");
        CHECK(r.cases[2].condition == "F^2 - 4*J*K > 0");
        CHECK(lt::same(r.cases[1].result.result, lt::t_expr("4*K^2/F^2*t*exp(-2*K/F*t)", ctx)));
    }
}

TEST_CASE("laplace: initial and final value theorems") {
    core::context ctx;
    auto r = inv("3/(s*(s^2+2*s+5))", ctx);
    CHECK(r.initial_value.applies);
    CHECK(r.initial_value.value == 0);
    CHECK(r.final_value.applies);
    CHECK(r.final_value.value == GiNaC::numeric(3, 5));
    r = inv("(s+3)/((s+1)*(s+2))", ctx);
    CHECK(r.initial_value.value == 1);
    r = inv("1/(s^2+4)", ctx);
    CHECK_FALSE(r.final_value.applies);
    // the note's maths is marked (core/prose.h); read as the text report prints it
    CHECK(core::prose_text(r.final_value.note) ==
          "pole at s = ±2j: the final value theorem does not apply (f(t) keeps oscillating)");
    CHECK(core::prose_latex(r.final_value.note) ==
          "pole at $s = \\pm 2j$: the final value theorem does not apply ($f(t)$ keeps "
          "oscillating)");
    r = inv("1/(s*(s-1))", ctx);
    CHECK_FALSE(r.final_value.applies);
    CHECK(core::prose_text(r.final_value.note).find("pole at s = 1 in the right half-plane") == 0);
    r = inv("1/s^2", ctx);
    CHECK_FALSE(r.final_value.applies);
    CHECK(core::prose_text(r.final_value.note).find("double pole at s = 0") == 0);
    r = inv("s/(s+1)", ctx);
    CHECK_FALSE(r.initial_value.applies);
    CHECK(r.final_value.applies);
    r = inv("1/(s^2+2*s-1)", ctx);
    CHECK_FALSE(r.final_value.applies);
    CHECK(r.final_value.note.find("right half-plane") != std::string::npos);
    r = inv("1/(s*(s^3+s^2+2*s+1))", ctx); // stable cubic (Routh: 1*2 > 1*1)
    CHECK(r.final_value.applies);
    CHECK(r.final_value.value == 1);
    r = inv("1/(s+a)", ctx);
    CHECK_FALSE(r.final_value.applies);
    CHECK(r.final_value.note.find("not decided by the assumptions") != std::string::npos);
}

TEST_CASE("laplace: parfrac over Q") {
    core::context ctx;
    auto p = inv("(s+3)/((s+1)*(s+2))", ctx, false);
    CHECK(core::to_text(p.expansion) == "2/(s + 1) - 1/(s + 2)");
    p = inv("(s^2+2*s+3)/(s+1)^3", ctx, false);
    CHECK(core::to_text(p.expansion) == "1/(s + 1) + 2/(s + 1)^3");
    p = inv("(s^4+1)/(s^2*(s^2+1)^2)", ctx, false);
    CHECK(lt::same(p.expansion, p.input));
    REQUIRE(p.factors.size() == 2);
    CHECK(lt::same(p.expansion, lt::s_expr("1/s^2 - 2/(s^2+1)^2", ctx)));
    p = inv("1/((s+a)*(s+b))", ctx, false);
    REQUIRE(p.cases.size() == 2);
    CHECK(lt::same(p.cases[1].result.expansion, lt::s_expr("1/(s+b)^2", ctx)));
}

TEST_CASE("laplace: bad input") {
    core::context ctx;
    CHECK_THROWS_AS(lt::s_expr("sin(s)/s", ctx), input_error);
    CHECK_THROWS_AS(inv("exp(2*s)/(s+1)", ctx), unsupported_error);
    try {
        inv("exp(2*s)/(s+1)", ctx);
    } catch (const unsupported_error& e) {
        CHECK(std::string(e.what()).find("time advance") != std::string::npos);
    }
    core::context c2;
    ex periodic = lt::any_expr("1/(s*(1-exp(-s)))", c2);
    CHECK_THROWS_AS(laplace::inverse_laplace(periodic, c2), unsupported_error);
    CHECK_THROWS_AS(inv("1/(s^3+a*s+1)", ctx), unsupported_error);
}

TEST_CASE("laplace: compiled modes sample the exact result") {
    core::context ctx;
    auto r = inv("(2*s^2+3)/((s+1)^2*(s^2+2*s+5))*exp(-s/2) + 1/(s+3)", ctx);
    REQUIRE(r.has_result);
    laplace::compiled_modes m = laplace::compile_modes(r);
    std::vector<double> samples = m.sample(0.0, 0.01, 500);
    double worst = 0;
    long old = GiNaC::Digits;
    GiNaC::Digits = 25;
    for (int i : {0, 7, 49, 50, 51, 123, 499}) {
        double t = 0.01 * i;
        ex v = GiNaC::evalf(r.result.subs(ctx.t() == GiNaC::numeric(i, 100)));
        double exact = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
        if (i == 50) continue; // the switching instant t = 1/2
        worst = std::max({worst, std::abs(samples[i] - exact), std::abs(m(t) - exact)});
    }
    GiNaC::Digits = old;
    CHECK(worst < 1e-12);
    // parameters need values
    core::context c2;
    auto p = inv("1/(s+a)", c2);
    CHECK_THROWS_AS(laplace::compile_modes(p), unsupported_error);
    laplace::compiled_modes mp = laplace::compile_modes(p, {{c2.parameter("a"), 2}});
    CHECK(std::abs(mp(1.0) - std::exp(-2.0)) < 1e-15);
}

TEST_CASE("laplace: --verify recombines the partial fractions") {
    core::context ctx;
    auto r = inv("(s^2+1)/((s+1)^2*(s^2+2*s+5))", ctx);
    core::verification v = laplace::verify_expansion(r, ctx);
    CHECK(v.done);
    CHECK(v.passed);
    r.expansion += 1 / (ctx.s() + 7); // a wrong answer is caught
    CHECK_FALSE(laplace::verify_expansion(r, ctx).passed);
}

// Issue 14 item 10: a factor free of s is a constant, however the parameters enter it; the
// round trip of L[exp(-a*t - b)] = exp(-b)/(s + a) comes back.
TEST_CASE("laplace: a factor free of s is a constant of the inverse transform") {
    core::context ctx;
    ex F = lt::any_expr("exp(-b)/(s+a)", ctx);
    CHECK(laplace::constant_factors_split(F, ctx));
    auto r = laplace::inverse_laplace(F, ctx);
    REQUIRE(r.has_result);
    CHECK(core::to_text(r.result) == "exp(-a*t - b)");
    REQUIRE(r.terms.size() == 1);
    CHECK(lt::same(r.terms[0].coefficients[0], GiNaC::exp(-lt::any_expr("b", ctx))));
    CHECK(lt::same(r.initial_value.value, GiNaC::exp(-lt::any_expr("b", ctx))));
    r.check = laplace::verify_expansion(r, ctx);
    CHECK(r.check.passed);
    // the forward transform and back
    auto fw = laplace::laplace_transform(lt::t_expr("exp(-a*t-b)", ctx), ctx);
    auto back = laplace::inverse_laplace(fw.result, ctx);
    REQUIRE(back.has_result);
    CHECK(lt::same(back.result, lt::t_expr("exp(-a*t-b)", ctx)));
    // constants beside a delay and several constants: each part keeps its own
    r = laplace::inverse_laplace(lt::any_expr("(sqrt(K)*s + exp(-b))/((s+1)*(s+2))", ctx), ctx);
    REQUIRE(r.has_result);
    CHECK(lt::same_values(
        r.result,
        lt::t_expr("sqrt(K)*(2*exp(-2*t) - exp(-t)) + exp(-b)*(exp(-t) - exp(-2*t))", ctx), ctx,
        {{lt::any_expr("K", ctx), 2}, {lt::any_expr("b", ctx), GiNaC::numeric(1, 3)}}));
    r = laplace::inverse_laplace(lt::any_expr("exp(-2*s-2)/(s+1)", ctx), ctx);
    CHECK(core::to_text(r.result) == "exp(-t)*Heaviside(t - 2)");
    // a parameter inside a pole is not a constant factor
    ex bad = lt::any_expr("1/(s+exp(-b))", ctx);
    CHECK_FALSE(laplace::constant_factors_split(bad, ctx));
    CHECK_THROWS_AS(laplace::inverse_laplace(bad, ctx), unsupported_error);
}

// Teaching review defect 13 (issue 15 item 5): the derivation names the transform and the
// time function of the object, C(s)/c(t) for a response, F(s)/f(t) by default.
TEST_CASE("defect 13: inverse_laplace names the transform and the time function") {
    core::context ctx;
    laplace::inverse_options o;
    o.name = "C";
    o.time_name = "c";
    auto r = laplace::inverse_laplace(lt::s_expr("1/(s*(s+1))", ctx), ctx, o);
    CHECK(r.transform_label == "C(s)");
    CHECK(r.time_label == "c(t)");
    std::string all;
    for (const auto& st : r.steps.steps) {
        all += core::prose_text(st.title) + "\n" + core::prose_text(st.text) + "\n";
        for (const auto& m : st.math) all += core::prose_text(core::math(m)) + "\n";
    }
    CHECK(all.find("a1 = [s*C(s)] at s = 0") != std::string::npos);
    CHECK(all.find("c(t) = ") != std::string::npos);
    CHECK(all.find("F(s)") == std::string::npos);
    CHECK(all.find("f(t)") == std::string::npos);
    laplace::inverse_options d;
    CHECK(d.transform_label() == "F(s)");
    CHECK(d.time_label() == "f(t)");
    d.name = "X";
    CHECK(d.time_label() == "x(t)");
}

// Teaching review defect 10: the engine's own methods are proof steps, the course's are not.
TEST_CASE("defect 10: series and extended Euclid are --steps=proof steps") {
    core::context ctx;
    for (const char* F : {"(s^2+2*s+3)/(s+1)^3", "3/(s*(s^2+2*s+5))"}) {
        auto r = inv(F, ctx);
        bool proof = false;
        for (const auto& st : r.steps.steps) {
            std::string t = core::prose_text(st.text);
            bool engine = t.find("extended Euclid") != std::string::npos ||
                          t.find("truncated series") != std::string::npos;
            CHECK(engine == st.proof);
            proof = proof || st.proof;
        }
        CHECK(proof);
    }
}

// Teaching review defect 9 (improper row): the polynomial part first in the headline.
TEST_CASE("defect 9: the expansion line puts the polynomial part first") {
    core::context ctx;
    auto r = inv("(s^3+5*s^2+9*s+7)/((s+1)*(s+2))", ctx);
    CHECK(core::prose_text(core::math(r.expansion_line)) == "s + 2 + 2/(s + 1) - 1/(s + 2)");
}
