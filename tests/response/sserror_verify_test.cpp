#include "response/steady_state.h"
#include "support/expr.h"

#include <doctest/doctest.h>

using namespace sdomain;

namespace {
GiNaC::ex tf(const char* text, sdomain::core::context& ctx) {
    return test_support::s_expr(text, ctx);
}
} // namespace

TEST_CASE("sserror --verify: the table against the closed-loop limit, a wrong entry fails") {
    core::context ctx;
    response::sserror_result r = response::analyze_sserror(tf("K/(s*(s+1)*(s+2))", ctx), 1, ctx);
    core::verification v = response::verify_sserror(r, ctx);
    CHECK(v.done);
    CHECK(v.passed);
    r.equivalent.ramp.value = tf("1/K", ctx); // the right answer is 2/K
    CHECK_FALSE(response::verify_sserror(r, ctx).passed);

    response::sserror_result h =
        response::analyze_sserror(tf("10/(s+1)", ctx), tf("2/(s+2)", ctx), ctx);
    CHECK(response::verify_sserror(h, ctx).passed);
    h.stable = false; // numeric: the verdict is checked against the roots
    CHECK_FALSE(response::verify_sserror(h, ctx).passed);
}

TEST_CASE("sserror --verify checks both errors of a non-unity loop (issue 14.3)") {
    // G = 10/(s(s+2)), H = 1/(s+5): E = R - HC has e_ss(step) = 0, e_ss(ramp) = 1 (type 1 G H,
    // Kv = 1); r - c has e_ss(step) = -4 (G_eq = 10(s+5)/(s^3+7s^2-40), type 0, Kp = -5/4)
    core::context ctx;
    response::sserror_result r =
        response::analyze_sserror(tf("10/(s*(s+2))", ctx), tf("1/(s+5)", ctx), ctx);
    CHECK(r.loop.type == 1);
    CHECK(r.loop.step.value.is_zero());
    CHECK(r.loop.ramp.value.is_equal(1));
    CHECK(r.equivalent.type == 0);
    CHECK(r.equivalent.Kp.value.is_equal(GiNaC::numeric(-5, 4)));
    CHECK(r.equivalent.step.value.is_equal(-4));
    CHECK(response::verify_sserror(r, ctx).passed);
    response::sserror_result a = r;
    a.loop.step.value = -4; // the r - c value in the actuating row: caught
    CHECK_FALSE(response::verify_sserror(a, ctx).passed);
    response::sserror_result o = r;
    o.equivalent.step.value = 0; // the actuating value in the r - c row: caught
    CHECK_FALSE(response::verify_sserror(o, ctx).passed);
}
