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
