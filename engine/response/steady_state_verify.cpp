// --verify for `sserror`: every e_ss recomputed by another route -- limits at s = 0 from the
// closed loop T = G/(1 + G H) itself (one normal form, no type or error constants): the
// actuating error E = R - HC as lim s R(s)(1 - H(s)T(s)), the output error r - c as
// lim s R(s)(1 - T(s)) -- compared exactly; and, without parameters, the stability verdict
// against the numeric roots of the characteristic polynomial.
#include "response/steady_state.h"

#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/qpoly.h"

#include <cmath>

namespace sdomain::response {

namespace {

using GiNaC::ex;

// lim_{s->0} X(s) for a rational X: {infinite?, value}.
limit_value limit_at_zero(const ex& X, const ex& s) {
    ex nd = GiNaC::numer_denom(GiNaC::normal(X));
    ex n0 = GiNaC::normal(nd.op(0).subs(s == 0)), d0 = GiNaC::normal(nd.op(1).subs(s == 0));
    limit_value v;
    if (d0.is_zero()) {
        v.infinite = true;
        return v;
    }
    v.value = GiNaC::normal(n0 / d0);
    return v;
}

} // namespace

core::verification verify_sserror(const sserror_result& r, const core::context& ctx) {
    core::verification v;
    const ex& s = ctx.s();
    if (r.G.has(GiNaC::exp(GiNaC::wild())) || r.H.has(GiNaC::exp(GiNaC::wild()))) {
        v.what = "nothing checked (a dead time)";
        return v;
    }
    v.done = true;
    v.what = "e_ss of E = R - HC as lim s R(s)(1 - H(s)T(s)) and of r - c as lim s R(s)(1 - T(s)) "
             "at s = 0 from the closed loop T = G/(1 + GH) (exact)";
    ex T = GiNaC::normal(r.G / (1 + r.G * r.H));
    auto agrees = [&](const ex& error_over_R, const error_constants& c) {
        const limit_value* claimed[] = {&c.step, &c.ramp, &c.parabola};
        for (int k = 1; k <= 3; ++k) {
            limit_value got = limit_at_zero(s * GiNaC::pow(s, -k) * error_over_R, s);
            const limit_value& want = *claimed[k - 1];
            if (got.infinite != want.infinite ||
                (!got.infinite && !GiNaC::normal(got.value - want.value).is_zero()))
                return false;
        }
        return true;
    };
    if (!agrees(1 - r.H * T, r.loop) || !agrees(1 - T, r.equivalent)) v.passed = false;
    // the stability verdict, where it is a plain yes/no for numbers
    if (r.stable && ctx.parameters_in(r.characteristic).empty()) {
        // coefficients beyond Q (e.g. pi): the exact verdict stands unchecked
        if (auto q = core::qpoly::rational_from_expr(GiNaC::expand(r.characteristic), s)) {
            core::numeric_roots nr = core::solve_numeric(*q, 30);
            bool stable = true;
            for (const auto& z : nr.roots)
                if (!(GiNaC::real(z).to_double() < -1e-12)) stable = false;
            if (stable != *r.stable) v.passed = false;
            v.what += "; stability against the numeric roots of the characteristic polynomial";
        }
    }
    return v;
}

} // namespace sdomain::response
