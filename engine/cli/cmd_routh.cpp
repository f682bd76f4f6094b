// sdomain routh POLY [--shift SIGMA]: the Routh array, its special cases, verified root
// counts, and for parameters the stability conditions and gain ranges.
#include "cli/common.h"
#include "core/errors.h"
#include "render/stability_render.h"
#include "stability/routh.h"

namespace sdomain::cli {
namespace {

// 'epsilon' names the Routh epsilon; a parameter may not use it.
core::parse_options polynomial_options() {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    opt.rational_in_s = true;
    opt.allow_tf_ops = false;
    opt.rational_parameters = true;
    reserve_routh_epsilon(opt);
    return opt;
}

int run_routh(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex p = parse_argument(inv.args[0], ctx, polynomial_options(), &notes);
    stability::routh_options ro;
    ro.steps = inv.out.steps;
    if (inv.has("shift")) {
        core::parse_options so = polynomial_options();
        so.where = core::domain::constants;
        ro.has_shift = true;
        ro.shift = parse_argument(inv.value("shift"), ctx, so, &notes, "--shift");
    }
    apply_assumptions(inv, ctx);
    stability::routh_result r = stability::analyze_routh(p, ctx, ro);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = stability::verify_routh(r, ctx);
    return emit(inv, render::render_routh(r, inv.out), r.check);
}

const bool registered = register_command({
    "routh",
    "Routh array, special cases, verified root counts, conditions and gain ranges",
    "routh POLY",
    "POLY is the polynomial A(s) to test; coefficients may contain parameters (K, K1, K2,\n"
    "...). Special cases are done exactly: a zero first element becomes epsilon (judged as\n"
    "epsilon -> 0+), a zero row is replaced by the derivative of the auxiliary polynomial\n"
    "p(s) formed from the row above. Root counts {rhp, lhp, jw} are verified by\n"
    "gcd(A(s), A(-s)) and a Sturm chain (shown with --steps=proof; --steps shows the\n"
    "course's method).\n"
    "With one parameter, `ranges` gives the exact stable set; with two, the conditions are\n"
    "minimal on a cylindrical decomposition. Degree limits: 100 with numeric coefficients;\n"
    "40 with one parameter, 30 with two, 20 with three, 14 with four, 8 with more.\n"
    "--shift SIGMA substitutes s = z - SIGMA: the counts are then right/left of s = -SIGMA.\n"
    "example: sdomain routh \"s^3 + 3*s^2 + 2*s + K\"",
    {{"shift", "SIGMA",
      "substitute s = z - SIGMA (roots right of s = -SIGMA; numeric or symbolic)"}},
    1,
    1,
    run_routh,
});

} // namespace
} // namespace sdomain::cli
