// sdomain roots POLY: exact roots where radicals suffice, numeric ones otherwise.
#include "cli/common.h"
#include "core/roots.h"
#include "core/verify.h"
#include "render/tf_render.h"

namespace sdomain::cli {
namespace {

int run_roots(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    opt.rational_in_s = true;
    GiNaC::ex p = parse_argument(inv.args[0], ctx, opt, &notes);
    apply_assumptions(inv, ctx);
    core::roots_result r = core::analyze_roots(p, ctx);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = core::verify_roots(r.p, r.roots);
    return emit(inv, render::render_roots(r, inv.out), r.check);
}

const bool registered = register_command({
    "roots",
    "roots of a polynomial in s with multiplicities (exact where possible)",
    "roots POLY",
    "Factors over the rationals: linear and quadratic factors, binomials a*s^n + c and\n"
    "biquadratics a*s^4 + b*s^2 + c (also with parameters) give exact roots in radicals; when\n"
    "the sign of -c/a is open, the principal roots and the real form for each sign (cases).\n"
    "Other irreducible factors are solved numerically (companion-matrix eigenvalues polished\n"
    "to 30 digits, exact: false), or, with parameters, kept as the factor (no closed form).\n"
    "example: sdomain roots \"s^5+s+1\"",
    {},
    1,
    1,
    run_roots,
});

} // namespace
} // namespace sdomain::cli
