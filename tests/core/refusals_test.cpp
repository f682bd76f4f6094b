// Regression (issue 14 item 19): a fallback catches only what GiNaC and CLN throw when they
// refuse; the time limit, the size limits and bad_alloc pass through every fallback instead
// of turning into a weaker answer.
#include "core/deadline.h"
#include "core/errors.h"
#include "core/qpoly.h"
#include "core/refusals.h"

#include <doctest/doctest.h>

#include <new>

using namespace sdomain::core;
using sdomain::input_error;
using sdomain::unsupported_error;
using GiNaC::ex;
using GiNaC::symbol;

TEST_CASE("core: rational_or falls back on coefficients beyond Q and divisions by zero") {
    symbol x("x");
    auto fallback = [] { return -1; };
    CHECK(rational_or([&] { return qpoly::from_expr(x * x - 2, x).degree(); }, fallback) == 2);
    CHECK(rational_or([&] { return qpoly::from_expr(GiNaC::Pi * x - 2, x).degree(); }, fallback) ==
          -1);
    CHECK(rational_or([&] { return GiNaC::normal(ex(1) / (x - x)).nops() > 0 ? 1 : 0; }, fallback) ==
          -1);
}

TEST_CASE("core: the time limit, limits and bad_alloc pass through the fallbacks") {
    auto fallback = [] { return 0; };
    CHECK_THROWS_AS(rational_or([]() -> int { throw time_limit_error(); }, fallback), time_limit_error);
    CHECK_THROWS_AS(defined_or([]() -> int { throw time_limit_error(); }, fallback), time_limit_error);
    CHECK_THROWS_AS(over_rationals_or([]() -> int { throw time_limit_error(); }, fallback),
                    time_limit_error);
    CHECK_THROWS_AS(rational_or([]() -> int { throw unsupported_error("degree over the limit"); }, fallback),
                    unsupported_error);
    CHECK_THROWS_AS(defined_or([]() -> int { throw std::bad_alloc(); }, fallback), std::bad_alloc);
    // over_rationals_or lets the engine's own input errors through (they are the user's)
    CHECK_THROWS_AS(over_rationals_or([]() -> int { throw input_error("bad"); }, fallback), input_error);
}

TEST_CASE("core: defined_or falls back on GiNaC's exact division by zero and on poles") {
    symbol x("x");
    CHECK(defined_or([&] { return GiNaC::normal(ex(1) / (x - x)).is_zero() ? 1 : 2; }, [] { return 0; }) == 0);
    CHECK(defined_or([&] { return ex(GiNaC::log(ex(0))).is_zero() ? 1 : 2; }, [] { return 0; }) == 0);
}

TEST_CASE("core: qpoly::rational_from_expr is nothing beyond Q") {
    symbol x("x"), a("a");
    CHECK(qpoly::rational_from_expr(x * x + GiNaC::numeric(1, 2), x)->degree() == 2);
    CHECK_FALSE(qpoly::rational_from_expr(x * x + GiNaC::sqrt(ex(2)), x));
    CHECK_FALSE(qpoly::rational_from_expr(x + a, x));
    CHECK_FALSE(qpoly::rational_from_expr(1 / x, x));
}
