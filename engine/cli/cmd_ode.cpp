// sdomain ode "EQ" --ic "x(0)=a" ...: a linear constant-coefficient ODE by the Laplace transform.
#include "cli/common.h"
#include "laplace/ode.h"
#include "render/laplace_render.h"

namespace sdomain::cli {
namespace {

int run_ode(invocation& inv) {
    core::context ctx;
    const std::string& eq = inv.args[0];
    laplace::ode_result r =
        laplace::solve_ode(eq, inv.all("ic"), ctx, inv.out.steps,
                           [&inv](core::context& c) { apply_assumptions(inv, c); });
    if (inv.verify) r.check = laplace::verify_ode(r, ctx);
    return emit(inv, render::render_ode(r, eq, inv.out), r.check);
}

const bool registered = register_command({
    "ode",
    "a linear ODE with constant coefficients solved by the Laplace transform",
    "ode \"EQ\" [--ic \"x(0)=a\" ...]",
    "EQ is LEFT = RIGHT in one unknown function x of t, its derivatives written x', x'', ...\n"
    "or diff(x(t), t, n); the right side may be any transformable function of t (constants, t^n,\n"
    "exp, sin, cos, DiracDelta, Heaviside(t - c), ...). Initial values may be symbolic; missing\n"
    "ones are 0. The answer gives x(t), its transform X(s) and (--steps) the derivation.\n"
    "A single small letter on the right, g(t), is an abstract input: the answer is then X(s)\n"
    "in terms of G(s) (x(t) would need g; the note names the impulse response).\n"
    "example: sdomain ode \"x'' + 3*x' + 2*x = 0\" --ic \"x(0)=a\" --ic \"x'(0)=b\"",
    {{"ic", "X(0)=V", "an initial value x(0)=a, x'(0)=b, ... (repeatable)", true}},
    1,
    1,
    run_ode,
});

} // namespace
} // namespace sdomain::cli
