// sdomain laplace f(t): the forward transform by the rules in rules/laplace.txt.
#include "cli/common.h"
#include "laplace/forward.h"
#include "render/laplace_render.h"

namespace sdomain::cli {
namespace {

int run_laplace(invocation& inv) {
    core::context ctx;
    core::parse_options opt;
    opt.where = core::domain::t_domain;
    opt.allow_tf_ops = false;
    laplace::add_time_function_hooks(opt, ctx);
    std::vector<std::string> notes;
    GiNaC::ex f = parse_argument(inv.args[0], ctx, opt, &notes);
    apply_assumptions(inv, ctx);
    laplace::forward_result r =
        laplace::laplace_transform(f, ctx, laplace::builtin_rules(), inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = laplace::verify_transform(r, ctx);
    return emit(inv, render::render_laplace(r, inv.out), r.check);
}

const bool registered = register_command({
    "laplace",
    "the Laplace transform of f(t), by the transform pairs and theorems",
    "laplace f(t)",
    "f(t) is a function of t >= 0 built from constants, t^n, exp, sin, cos, sinh, cosh,\n"
    "Heaviside(t - a), DiracDelta(t - a[, n]), diff(EXPR, t[, n]) and integral(EXPR) (from 0 to "
    "t).\n"
    "The pairs, properties and identities are data (rules/laplace.txt): powers and products of\n"
    "sin, cos, sinh, cosh go by power reduction and product to sum; --steps shows which rule\n"
    "gave each term.\n"
    "A single small letter called with one argument, f(t), g(t - T), is an abstract function;\n"
    "its transform is the capital letter, F(s), and the theorems apply to it:\n"
    "diff(f(t), t, 2) -> s^2*F(s) - s*f(0) - Subs(Derivative(f(t), t), t, 0) (f'(0), as SymPy\n"
    "writes it; LaTeX writes f'(0)). Not s, t, u (the unit step), e, i, n, o, q; the letter and\n"
    "its capital cannot also be parameters.\n"
    "example: sdomain laplace \"exp(-3*t)*sin(5*t)\"",
    {},
    1,
    1,
    run_laplace,
});

} // namespace
} // namespace sdomain::cli
