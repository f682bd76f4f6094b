#include "core/abstract_function.h"
#include "core/errors.h"
#include "core/prose.h"
#include "laplace/forward.h"
#include "laplace_test_util.h"

#include <doctest/doctest.h>

#include <algorithm>

using namespace sdomain;
using GiNaC::ex;

namespace {

laplace::forward_result L(const std::string& f, core::context& ctx) {
    return laplace::laplace_transform(lt::t_expr(f, ctx), ctx);
}

bool used(const laplace::forward_result& r, const std::string& name) {
    return std::find(r.rules_used.begin(), r.rules_used.end(), name) != r.rules_used.end();
}

} // namespace

TEST_CASE("laplace: forward transforms of the table and the properties") {
    struct row {
        const char* f;
        const char* F;
    };
    const row rows[] = {
        {"exp(-a*t)", "1/(s+a)"},
        {"exp(a*t)", "1/(s-a)"},
        {"a*t", "a/s^2"},
        {"A*Heaviside(t)", "A/s"},
        {"7", "7/s"},
        {"DiracDelta(t)", "1"},
        {"DiracDelta(t, 2)", "s^2"},
        {"diff(DiracDelta(t), t, 3)", "s^3"},
        {"sin(w*t)", "w/(s^2+w^2)"},
        {"cos(3*t)", "s/(s^2+9)"},
        {"sinh(2*t)", "2/(s^2-4)"},
        {"cosh(w*t)", "s/(s^2-w^2)"},
        {"exp(-3*t)*sin(5*t)", "5/((s+3)^2+25)"},
        {"exp(-3*t)*cos(5*t)", "(s+3)/((s+3)^2+25)"},
        {"t*sin(w*t)", "2*s*w/(s^2+w^2)^2"},
        {"t^3*exp(-2*t)", "6/(s+2)^4"},
        {"t^2", "2/s^3"},
        {"t*exp(-t)*sin(t)", "2*(s+1)/((s+1)^2+1)^2"},
        {"t^2*cos(t)", "2*s*(s^2-3)/(s^2+1)^3"},
        {"exp(-t)*cosh(2*t)", "(s+1)/((s+1)^2-4)"},
        {"sin(t-1)*Heaviside(t-1)", "exp(-s)/(s^2+1)"},
        {"t*Heaviside(t-1)", "exp(-s)*(1/s^2 + 1/s)"},
        {"Heaviside(t-2)", "exp(-2*s)/s"},
        {"Heaviside(t+2)", "1/s"},
        {"Heaviside(2-t)", "(1-exp(-2*s))/s"},
        {"exp(-t)*DiracDelta(t-1)", "exp(-1)*exp(-s)"},
        {"t^2*DiracDelta(t-2)", "4*exp(-2*s)"},
        {"DiracDelta(t+1)", "0"},
        {"sin(2*t+1)", "(s*sin(1)+2*cos(1))/(s^2+4)"},
        {"integral(sin(t))", "1/(s*(s^2+1))"},
        {"exp(2-3*t)", "exp(2)/(s+3)"},
        {"3*exp(-t) - 2*t + 5", "3/(s+1) - 2/s^2 + 5/s"},
        {"(1 + t)^2", "2/s^3 + 2/s^2 + 1/s"},
    };
    for (const auto& r : rows) {
        core::context ctx;
        laplace::forward_result got = L(r.f, ctx);
        INFO(r.f << " -> " << core::to_text(got.result));
        REQUIRE(got.has_result);
        CHECK(lt::same(got.result, lt::s_expr(r.F, ctx)));
    }
}

TEST_CASE("laplace: the rule that gave each term is recorded") {
    core::context ctx;
    auto r = L("exp(-3*t)*sin(5*t)", ctx);
    CHECK(r.rules_used == std::vector<std::string>{"damped sine"});
    r = L("t*sin(w*t)", ctx);
    CHECK(used(r, "multiplication by a power of t"));
    CHECK(used(r, "sine"));
    r = L("t*exp(-t)*sin(t)", ctx);
    CHECK(used(r, "frequency shift"));
    core::add_assumption(ctx, "alpha>0");
    r = L("(Heaviside(t)-Heaviside(t-alpha))/alpha", ctx);
    CHECK(r.rules_used == std::vector<std::string>{"rectangular pulse"});
    CHECK(lt::same(r.result, lt::s_expr("(1-exp(-alpha*s))/(alpha*s)", ctx)));
    REQUIRE(!r.steps.steps.empty());
    bool mentions = false;
    for (const auto& st : r.steps.steps)
        mentions = mentions || st.title == "Pair: rectangular pulse";
    CHECK(mentions);
}

TEST_CASE("laplace: a shift of unknown sign gives both cases") {
    core::context ctx;
    auto r = L("Heaviside(t-c)", ctx);
    REQUIRE_FALSE(r.has_result);
    REQUIRE(r.cases.size() == 2);
    CHECK(r.cases[0].condition == "c >= 0");
    CHECK(lt::same(r.cases[0].result.result, lt::s_expr("exp(-c*s)/s", ctx)));
    CHECK(r.cases[1].condition == "c < 0");
    CHECK(lt::same(r.cases[1].result.result, lt::s_expr("1/s", ctx)));
    core::context c2;
    core::add_assumption(c2, "c>0");
    auto d = L("Heaviside(t-c)", c2);
    CHECK(d.has_result);
}

TEST_CASE("laplace: no rule -> unsupported, naming the part") {
    auto message = [](const std::string& f) {
        core::context ctx;
        try {
            L(f, ctx);
        } catch (const unsupported_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message("tan(t)").find("no transform rule covers tan(t)") == 0);
    CHECK(message("sin(t)^2*log(t)").find("log(t)") != std::string::npos);
    CHECK(message("1/t").find("no transform rule covers 1/t") == 0);
    std::string m = message("exp(-t) + t*log(t)");
    CHECK(m.find("no transform rule covers log(t) (in the term t*log(t))") == 0);
    CHECK(message("sin(t^2)").find("sin(t^2)") != std::string::npos);
}

// Issue 14 item 10: powers and products of sin, cos, sinh, cosh by the identities of
// rules/laplace.txt (power reduction, product to sum), then the pairs; sinh and cosh with a
// phase by their pairs.
TEST_CASE("laplace: powers and products of sin, cos, sinh, cosh by the identities") {
    struct row {
        const char* f;
        const char* F;
        const char* rule;
    };
    const row rows[] = {
        {"sin(t)^2", "2/(s*(s^2+4))", "power reduction of the sine"},
        {"cos(w*t)^2", "(s^2+2*w^2)/(s*(s^2+4*w^2))", "power reduction of the cosine"},
        {"sin(t)^4", "24/(s*(s^2+4)*(s^2+16))", "power reduction of the sine"},
        {"sinh(2*t)^2", "8/(s*(s^2-16))", "power reduction of the hyperbolic sine"},
        {"cosh(t)^2", "(s^2-2)/(s*(s^2-4))", "power reduction of the hyperbolic cosine"},
        {"sin(t)*sin(3*t)", "6*s/((s^2+4)*(s^2+16))", "product of two sines"},
        {"cos(2*t)*sin(t)", "(s^2-3)/((s^2+1)*(s^2+9))", "product of a sine and a cosine"},
        {"cos(a*t)*cos(b*t)", "(s/(s^2+(a-b)^2) + s/(s^2+(a+b)^2))/2", "product of two cosines"},
        {"sinh(t)*cosh(2*t)", "(s^2+3)/((s^2-1)*(s^2-9))",
         "product of a hyperbolic sine and a hyperbolic cosine"},
        {"sin(t)^3*cosh(t)",
         "6*(s^4+16*s^2+20)/((s^2+2*s+2)*(s^2+2*s+10)*(s^2-2*s+2)*(s^2-2*s+10))",
         "hyperbolic cosine beside a sine"},
        {"exp(a*t)*sin(b*t)^2", "2*b^2/((s-a)*((s-a)^2+4*b^2))", "power reduction of the sine"},
        {"t*cos(t)^2", "1/(2*s^2) + (s^2-4)/(2*(s^2+4)^2)", "power reduction of the cosine"},
        {"sin(2*t)*sinh(3*t)", "12*s/((s^2+6*s+13)*(s^2-6*s+13))", "hyperbolic sine beside a sine"},
        {"sin(t)*cos(t)", "1/(s^2+4)", "product of a sine and a cosine"},
        {"sinh(t+c)", "(s*sinh(c)+cosh(c))/(s^2-1)", "hyperbolic sine with a phase"},
        {"cosh(2*t+c)", "(s*cosh(c)+2*sinh(c))/(s^2-4)", "hyperbolic cosine with a phase"},
    };
    for (const auto& r : rows) {
        core::context ctx;
        auto x = L(r.f, ctx);
        INFO(r.f << " -> " << core::to_text(x.result));
        REQUIRE(x.has_result);
        CHECK(lt::same(x.result, lt::s_expr(r.F, ctx)));
        CHECK(used(x, r.rule));
        x.check = laplace::verify_transform(x, ctx);
        CHECK(x.check.passed);
    }
    // high powers stay small: like terms are collected after every round of rewriting
    core::context ctx;
    auto big = L("sin(t)^20", ctx);
    REQUIRE(big.has_result);
    CHECK(
        GiNaC::normal(big.combined - lt::s_expr("2432902008176640000/(s*(s^2+4)*(s^2+16)*(s^2+36)*"
                                                "(s^2+64)*(s^2+100)*(s^2+144)*(s^2+196)*"
                                                "(s^2+256)*(s^2+324)*(s^2+400))",
                                                ctx))
            .is_zero());
}

// Issue 14 item 11: the theorems of rules/laplace.txt on an abstract function f(t) whose
// transform is F(s); the forms print for SymPy (and back into sdomain) and for the course.
TEST_CASE("laplace: theorems on an abstract function") {
    using core::abstract_function;
    core::context ctx;
    const ex& s = ctx.s();
    ex F = abstract_function('F', 0, s), dF = abstract_function('F', 1, s);
    ex f0 = abstract_function('f', 0, 0), df0 = abstract_function('f', 1, 0);
    struct row {
        const char* f;
        ex want;
        const char* rule;
        const char* text;
        const char* latex;
    };
    ex T = lt::any_expr("T", ctx), a = lt::any_expr("a", ctx);
    const row rows[] = {
        {"diff(f(t), t, 2)", s * s * F - s * f0 - df0, "derivative",
         "s^2*F(s) - s*f(0) - Subs(Derivative(f(t), t), t, 0)",
         "s^{2} F\\left(s\\right) - s f\\left(0\\right) - f'\\left(0\\right)"},
        {"t*f(t)", -dF, "multiplication by a power of t", "-Derivative(F(s), s)",
         "-\\frac{dF(s)}{ds}"},
        {"exp(-a*t)*f(t)", abstract_function('F', 0, s + a), "frequency shift", "F(s + a)",
         "F\\left(s + a\\right)"},
        {"integral(f(t))", F / s, "integral", "F(s)/s", nullptr},
        {"f(t-T)*Heaviside(t-T)", GiNaC::exp(-T * s) * F, "time delay", "exp(-T*s)*F(s)", nullptr},
        {"f(3*t)", abstract_function('F', 0, s / 3) / 3, "time scaling", nullptr, nullptr},
        {"diff(g(t), t) + 2*g(t)",
         s * abstract_function('G', 0, s) - abstract_function('g', 0, 0) +
             2 * abstract_function('G', 0, s),
         "derivative", nullptr, nullptr},
        {"t^2*f(t)", abstract_function('F', 2, s), "multiplication by a power of t",
         "Derivative(F(s), s, 2)", "\\frac{d^{2}F(s)}{ds^{2}}"},
    };
    for (const auto& r : rows) {
        auto x = L(r.f, ctx);
        INFO(r.f << " -> " << core::to_text(x.result));
        REQUIRE(x.has_result);
        CHECK(lt::same(x.result, r.want));
        CHECK(used(x, r.rule));
        CHECK(used(x, "transform of an abstract function"));
        if (r.text) CHECK(core::to_text(x.result) == r.text);
        if (r.latex) CHECK(core::to_latex(x.result) == r.latex);
        // the text reads back into sdomain as the same expression
        core::parse_options po;
        core::context back = ctx;
        laplace::add_time_function_hooks(po, back, false);
        CHECK(lt::same(core::parse(core::to_text(x.result), back, po).value, x.result));
        // --verify puts test functions in for f and checks the theorems on them
        if (std::string(r.f) != "integral(f(t))") {
            x.check = laplace::verify_transform(x, ctx);
            CHECK(x.check.done);
            CHECK(x.check.passed);
        }
    }
    // a delay of unknown sign: the case T < 0 (f advanced in time) has no rule, so the answer
    // holds for T >= 0 and says so; with T > 0 assumed it is plain
    auto d = L("f(t-T)*Heaviside(t-T)", ctx);
    CHECK(d.conditions == std::vector<std::string>{"T >= 0"});
    core::context c2;
    ex e2 = lt::t_expr("f(t-T)*Heaviside(t-T)", c2);
    core::add_assumption(c2, "T>0");
    CHECK(laplace::laplace_transform(e2, c2).conditions.empty());
    // derivatives at 0 in LaTeX as the course writes them
    CHECK(core::to_latex(abstract_function('f', 2, 0)) == "f''\\left(0\\right)");
    CHECK(core::to_latex(abstract_function('f', 4, 0)) == "f^{(4)}\\left(0\\right)");
    CHECK(core::to_text(abstract_function('f', 2, 0)) == "Subs(Derivative(f(t), t, 2), t, 0)");
}

TEST_CASE("laplace: abstract functions: the letters and their misuse") {
    auto status = [](const std::string& f) {
        core::context ctx;
        try {
            L(f, ctx);
        } catch (const input_error& e) {
            return std::string("input: ") + e.what();
        } catch (const unsupported_error& e) {
            return std::string("unsupported: ") + e.what();
        }
        return std::string("ok");
    };
    CHECK(status("F(t)").find("input: 'F' is a capital letter") == 0);
    CHECK(status("f*f(t)").find("input: 'f' is used both") == 0);
    CHECK(status("f(t)*f").find("input: 'f' is used both") == 0);
    CHECK(status("F*f(t)").find("input: 'F' names the transform of f(t)") == 0);
    CHECK(status("i(t)").find("input: 'i' cannot name an abstract function") == 0);
    CHECK(status("u(t-1)").find("input: u(t) is the unit step") == 0);
    CHECK(status("f(t, 2)").find("input: the abstract function f takes one argument") == 0);
    CHECK(status("f(t)^2").find("unsupported: no transform rule covers f(t)^2") == 0);
    CHECK(status("f(-t)").find("unsupported: no transform rule covers f(-t)") == 0);
    CHECK(status("f(t)*g(t)").find("unsupported") == 0);
    CHECK(status("x(t) + 2*y(t)") == "ok");
}

// d/dt integral(g) = g: GiNaC's chain rule knows no integral operator (it gave
// cos(t)*integral(sin(t)) for diff(integral(sin(t)), t)); a kept condition is sampled by --verify.
TEST_CASE("laplace: the derivative of an integral, and --verify inside a derived condition") {
    core::context ctx;
    CHECK(lt::same(L("diff(integral(sin(t)), t)", ctx).result, lt::s_expr("1/(s^2+1)", ctx)));
    CHECK(lt::same(L("diff(integral(integral(cos(t))), t)", ctx).result,
                   lt::s_expr("1/(s^2+1)", ctx)));
    CHECK(lt::same(L("diff(exp(-t)*integral(sin(t)), t)", ctx).result,
                   lt::s_expr("s/((s+1)*(s^2+2*s+2))", ctx)));
    CHECK(lt::same(L("Derivative(integral(f(t)), t)", ctx).result,
                   core::abstract_function('F', 0, ctx.s())));
    // f(t) u(t - T): for T >= 0 f(t + T) would be needed (no rule), for T < 0 it is F(s)
    auto r = L("f(t)*Heaviside(t-T)", ctx);
    REQUIRE(r.has_result);
    CHECK(r.conditions == std::vector<std::string>{"T < 0"});
    r.check = laplace::verify_transform(r, ctx);
    CHECK(r.check.done);
    CHECK(r.check.passed);
}

// Teaching review defect 12: one term has no linearity step, the pair is not repeated for
// the rule as written, and no identity binding (a = a) is named.
TEST_CASE("defect 12: laplace exp(-a*t) --steps has one step") {
    core::context ctx;
    auto r = L("exp(-a*t)", ctx);
    REQUIRE(r.steps.steps.size() == 1);
    const auto& st = r.steps.steps[0];
    CHECK(core::prose_text(st.title) == "Pair: exponential");
    CHECK(core::prose_text(st.text) == "The table entry exp(-a*t) <-> 1/(s + a).");
    CHECK(core::prose_latex(st.text) ==
          "The table entry $e^{-at} \\leftrightarrow \\frac{1}{s+a}$.");
    CHECK(st.math.size() == 1);
}

// Teaching review defect 15: multiplication by t shows -d/ds of the transform before the result.
TEST_CASE("defect 15: t*sin(w*t) shows -d/ds[w/(s^2 + w^2)]") {
    core::context ctx;
    auto r = L("t*sin(w*t)", ctx);
    bool found = false;
    for (const auto& st : r.steps.steps)
        for (const auto& m : st.math) {
            std::string t = core::prose_text(core::math(m));
            if (t.find("= -d/ds [w/(s^2 + w^2)] = ") != std::string::npos) found = true;
        }
    CHECK(found);
}
