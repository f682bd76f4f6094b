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
    opt.on_function = [&ctx](const std::string& name, const std::vector<GiNaC::ex>& args, int,
                             GiNaC::ex& result) {
        return laplace::time_function_hook(name, args, ctx, result);
    };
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
    "example: sdomain laplace \"exp(-3*t)*sin(5*t)\"",
    {},
    1,
    1,
    run_laplace,
});

} // namespace
} // namespace sdomain::cli
