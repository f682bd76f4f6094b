// sdomain ilaplace F(s): the exact inverse transform of a rational function (with delays).
#include "cli/common.h"
#include "laplace/inverse.h"
#include "render/laplace_render.h"

namespace sdomain::cli {
namespace {

int run_ilaplace(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    core::parse_options opt = transfer_function_options();
    opt.allow_tf_ops = true;
    opt.rational_parameters = true;
    GiNaC::ex F = parse_argument(inv.args[0], ctx, opt, &notes);
    apply_assumptions(inv, ctx);
    laplace::inverse_options io;
    io.steps = inv.out.steps;
    laplace::inverse_result r = laplace::inverse_laplace(F, ctx, io);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = laplace::verify_expansion(r, ctx);
    return emit(inv, render::render_ilaplace(r, inv.out), r.check);
}

const bool registered = register_command({
    "ilaplace",
    "the inverse Laplace transform f(t) of F(s), exact and in real form",
    "ilaplace F(s)",
    "F(s) is rational in s, or a sum of rational functions times delays exp(-T*s).\n"
    "Partial fractions over the rationals (residues by Laurent expansion), complex pairs as\n"
    "e^(-a t)(A cos(b t) + B sin(b t)), impulses for the polynomial part, numeric poles only for\n"
    "irreducible factors of degree >= 3 (exact: false). With parameters the answer is split into\n"
    "cases where it depends on them (--assume narrows it). Also gives f(0+) and f(oo) by the\n"
    "initial and final value theorems.\n"
    "example: sdomain ilaplace \"3/(s*(s^2+2*s+5))\"",
    {},
    1,
    1,
    run_ilaplace,
});

} // namespace
} // namespace sdomain::cli
