#include "core/abstract_function.h"
#include "core/errors.h"
#include "core/prose.h"
#include "laplace/ode.h"
#include "laplace_test_util.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {

laplace::ode_result ode(const std::string& eq, const std::vector<std::string>& ics,
                        core::context& ctx) {
    return laplace::solve_ode(eq, ics, ctx);
}

void check_solution(const std::string& eq, const std::vector<std::string>& ics,
                    const std::string& want) {
    core::context ctx;
    laplace::ode_result r = ode(eq, ics, ctx);
    INFO(eq << " -> " << core::to_text(r.result));
    REQUIRE(r.has_result);
    CHECK(lt::same_values(r.result, lt::t_expr(want, ctx), ctx));
    core::verification v = laplace::verify_ode(r, ctx);
    CHECK(v.passed);
}

} // namespace

TEST_CASE("laplace: the course's ODEs") {
    core::context ctx;
    auto r = ode("x'' + 3*x' + 2*x = 0", {"x(0)=a", "x'(0)=b"}, ctx);
    REQUIRE(r.has_result);
    CHECK(r.order == 2);
    CHECK(lt::same(r.result, lt::t_expr("(2*a+b)*exp(-t) - (a+b)*exp(-2*t)", ctx)));
    CHECK(lt::same(r.transform, lt::s_expr("((s+3)*a+b)/(s^2+3*s+2)", ctx)));
    CHECK(lt::same(r.characteristic, lt::s_expr("s^2+3*s+2", ctx)));
    check_solution("x'' + 2*x' + 5*x = 3", {"x(0)=0", "x'(0)=0"},
                   "3/5 - 3/10*exp(-t)*sin(2*t) - 3/5*exp(-t)*cos(2*t)");
}

TEST_CASE("laplace: ODEs of other orders and right sides") {
    check_solution("x' + 2*x = 1", {"x(0)=0"}, "(1 - exp(-2*t))/2");
    check_solution("diff(y(t), t, 3) + 6*diff(y(t), t, 2) + 11*diff(y(t), t) + 6*y(t) = 0",
                   {"y(0)=1", "y'(0)=0", "y''(0)=0"}, "3*exp(-t) - 3*exp(-2*t) + exp(-3*t)");
    check_solution("x'' + x = t", {"x(0)=0", "x'(0)=0"}, "t - sin(t)");
    check_solution("x'' + 4*x = sin(2*t)", {"x(0)=0", "x'(0)=0"}, "(sin(2*t) - 2*t*cos(2*t))/8");
    check_solution("x' + x = exp(-t)", {"x(0)=1"}, "(1 + t)*exp(-t)");
    check_solution("x'' + 3*x' + 2*x = DiracDelta(t)", {"x(0)=0", "x'(0)=0"},
                   "exp(-t) - exp(-2*t)");
    check_solution("x' + x = Heaviside(t - 2)", {"x(0)=0"}, "(1 - exp(2 - t))*Heaviside(t - 2)");
    check_solution("2*x'' - 2*x = 0", {"x(0)=1", "x'(0)=0"}, "cosh(t)");
    check_solution("x''(t) + x(t) = 0", {"x(0)=0", "x'(0)=1"}, "sin(t)");
}

TEST_CASE("laplace: missing initial values are zero, with a note") {
    core::context ctx;
    auto r = ode("x'' + x = 1", {"x(0)=2"}, ctx);
    REQUIRE(r.has_result);
    CHECK(lt::same_values(r.result, lt::t_expr("1 + cos(t)", ctx), ctx));
    REQUIRE(!r.notes.empty());
    CHECK(r.notes[0] == "x'(0) not given: taken as 0");
}

TEST_CASE("laplace: bad ODEs") {
    core::context ctx;
    CHECK_THROWS_AS(ode("x'' + x", {}, ctx), parse_error);
    CHECK_THROWS_AS(ode("x'' + x*x' = 0", {}, ctx), unsupported_error);
    CHECK_THROWS_AS(ode("x'' + t*x = 0", {}, ctx), unsupported_error);
    CHECK_THROWS_AS(ode("x' + y' = 0", {}, ctx), unsupported_error);
    CHECK_THROWS_AS(ode("x'' + x = 0", {"x''(0)=1"}, ctx), input_error);
    CHECK_THROWS_AS(ode("x'' + x = 0", {"y(0)=1"}, ctx), input_error);
    CHECK_THROWS_AS(ode("x'' + x = 0", {"x(1)=1"}, ctx), parse_error);
    CHECK_THROWS_AS(ode("x'' + x = 0", {"x(0)=1", "x(0)=2"}, ctx), input_error);
    CHECK_THROWS_AS(ode("x'' + x = log(t)", {}, ctx), unsupported_error);
    CHECK_THROWS_AS(ode("x = 1", {}, ctx), input_error);
    try {
        ode("x'' + 3*x' + = 0", {}, ctx);
        CHECK(false);
    } catch (const parse_error& e) {
        CHECK(e.column() == 14); // where the left side ends: the = sign
    }
}

TEST_CASE("laplace: transfer function of an ODE") {
    core::context ctx;
    laplace::ode_tf g = laplace::ode_transfer_function("y'' + 3*y' + 2*y = u' + u", ctx);
    CHECK(g.output == "y");
    CHECK(g.input == "u");
    CHECK(core::to_text(g.tf) == "(s + 1)/(s^2 + 3*s + 2)");
    g = laplace::ode_transfer_function("diff(y(t),t,2) + 2*y(t) = 5*u", ctx);
    CHECK(lt::same(g.tf, lt::s_expr("5/(s^2+2)", ctx)));
    CHECK_THROWS_AS(laplace::ode_transfer_function("y'' + y = 1", ctx), input_error);
}

// Issue 14 item 11: a right side left abstract, g(t): Y(s) in terms of G(s), no time function.
TEST_CASE("laplace: an ODE with an abstract input gives the transform in terms of G(s)") {
    core::context ctx;
    auto r = ode("y'' + 3*y' + 2*y = g(t)", {"y(0)=a"}, ctx);
    CHECK(r.unknown == "y");
    CHECK(r.transform_name == "Y");
    CHECK_FALSE(r.has_result);
    CHECK(r.cases.empty());
    ex G = core::abstract_function('G', 0, ctx.s());
    CHECK(lt::same(r.transform, (lt::s_expr("a*(s+3)", ctx) + G) / lt::s_expr("s^2+3*s+2", ctx)));
    // the note's maths is marked (core/prose.h): read it as the text report prints it
    std::string note = core::prose_text(r.result_note);
    CHECK(note.find("y(t) needs g(t)") != std::string::npos);
    CHECK(note.find("exp(-t) - exp(-2*t)") != std::string::npos); // h(t)
    // --verify puts a test function in for g and checks the solution that gives
    core::verification v = laplace::verify_ode(r, ctx);
    CHECK(v.done);
    CHECK(v.passed);
    CHECK(v.what.find("abstract input taken as g(t)") != std::string::npos);
    core::context c4;
    auto r4 = ode("y'' + 3*y' + 2*y = g(t) + f'(t)", {"y(0)=1"}, c4);
    CHECK(laplace::verify_ode(r4, c4).passed);
    // an input written differentiated: x'' = y' has the unknown x on the left
    core::context c2;
    auto r2 = ode("x'' = y'", {}, c2);
    CHECK(r2.unknown == "x");
    ex Y = core::abstract_function('Y', 0, c2.s());
    CHECK(lt::same(r2.transform,
                   (c2.s() * Y - core::abstract_function('y', 0, 0)) / GiNaC::pow(c2.s(), 2)));
    // two differentiated unknowns on the left are still a system
    core::context c3;
    CHECK_THROWS_AS(ode("x'' + y' = 0", {}, c3), unsupported_error);
}
