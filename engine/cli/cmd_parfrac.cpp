// sdomain parfrac F(s): partial fractions over the rationals.
#include "cli/common.h"
#include "laplace/inverse.h"
#include "render/laplace_render.h"

namespace sdomain::cli {
namespace {

int run_parfrac(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    core::parse_options opt = transfer_function_options();
    GiNaC::ex F = parse_argument(inv.args[0], ctx, opt, &notes);
    apply_assumptions(inv, ctx);
    laplace::inverse_options io;
    io.steps = inv.out.steps;
    io.time_domain = false;
    laplace::inverse_result r = laplace::inverse_laplace(F, ctx, io);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = laplace::verify_expansion(r, ctx);
    return emit(inv, render::render_parfrac(r, inv.out), r.check);
}

const bool registered = register_command({
    "parfrac",
    "partial fractions of a rational function F(s) over the rationals",
    "parfrac F(s)",
    "Every irreducible factor of the denominator gets its fractions A/(s-p)^k or\n"
    "(A s + B)/q(s)^k; the polynomial part of an improper F comes first. The poles and\n"
    "residues are listed as well (numeric for factors of degree >= 3).\n"
    "example: sdomain parfrac \"(s^2+2*s+3)/(s+1)^3\"",
    {},
    1,
    1,
    run_parfrac,
});

} // namespace
} // namespace sdomain::cli
