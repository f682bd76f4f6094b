#include "laplace/forward.h"
#include "laplace_test_util.h"

#include <doctest/doctest.h>

using namespace sdomain;

TEST_CASE("laplace --verify: the transforms pass the integral check, a wrong one fails") {
    core::context ctx;
    for (const char* f : {"sin(3*t)", "t^4*exp(-t)", "Heaviside(t-2)*cos(t)",
                          "DiracDelta(t-1, 1) + t", "exp(2*t)*sinh(t)"}) {
        laplace::forward_result r = laplace::laplace_transform(lt::t_expr(f, ctx), ctx);
        core::verification v = laplace::verify_transform(r, ctx);
        CAPTURE(f);
        CHECK(v.done);
        CHECK(v.passed);
        CHECK(v.max_error < 1e-9);
    }
    laplace::forward_result wrong = laplace::laplace_transform(lt::t_expr("sin(t)", ctx), ctx);
    wrong.result = lt::s_expr("1/(s^2+1.01)", ctx);
    core::verification v = laplace::verify_transform(wrong, ctx);
    CHECK(v.done);
    CHECK_FALSE(v.passed);
    // a delay the wrong way round
    laplace::forward_result late =
        laplace::laplace_transform(lt::t_expr("Heaviside(t-1)", ctx), ctx);
    late.result = lt::s_expr("exp(-2*s)/s", ctx);
    CHECK_FALSE(laplace::verify_transform(late, ctx).passed);
}
