// sdomain stability G [--H H] [--positive] [--shift SIGMA]: the closed loop's
// characteristic polynomial, its Routh array, and the stable gains.
#include "cli/common.h"
#include "core/errors.h"
#include "render/stability_render.h"
#include "stability/routh.h"

namespace sdomain::cli {
namespace {

core::parse_options tf_options() {
    core::parse_options opt = transfer_function_options();
    opt.rational_parameters = true;
    reserve_routh_epsilon(opt);
    return opt;
}

int run_stability(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    std::vector<core::cancellation> cancelled; // hidden modes of G and H
    GiNaC::ex g = parse_argument(inv.args[0], ctx, tf_options(), &notes, {}, &cancelled);
    GiNaC::ex h = 1;
    if (inv.has("H"))
        h = parse_argument(inv.value("H"), ctx, tf_options(), &notes, "--H", &cancelled);
    stability::routh_options ro;
    ro.steps = inv.out.steps;
    if (inv.has("shift")) {
        core::parse_options so = tf_options();
        so.where = core::domain::constants;
        so.rational_in_s = false;
        so.allow_delay = false;
        ro.has_shift = true;
        ro.shift = parse_argument(inv.value("shift"), ctx, so, &notes, "--shift");
    }
    apply_assumptions(inv, ctx);
    stability::routh_result r =
        stability::analyze_stability(g, h, inv.has("positive"), ctx, ro, cancelled);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = stability::verify_routh(r, ctx);
    return emit(inv, render::render_routh(r, inv.out), r.check);
}

const bool registered = register_command({
    "stability",
    "closed-loop stability: characteristic equation, Routh array, stable gain ranges",
    "stability G",
    "The characteristic polynomial of the loop G with feedback H (default 1) is\n"
    "D_G*D_H + N_G*N_H (D_G*D_H - N_G*N_H with --positive), the numerator of 1 +- G*H.\n"
    "Then as `routh`: verified root counts, conditions, and for one gain the exact stable\n"
    "ranges with what happens at each end (`boundary`: the gain, the frequency omega of the\n"
    "imaginary-axis roots, 0 for a root through the origin).\n"
    "A factor cancelled inside G or H (K*(s-1)/((s-1)*(s+2))) is a closed-loop mode all\n"
    "the same: unless it is stable it stays in the characteristic polynomial, and one with a\n"
    "root in Re s >= 0 makes the loop never internally stable (hidden_modes).\n"
    "--shift SIGMA asks for every pole left of s = -SIGMA (relative stability).\n"
    "example: sdomain stability \"K/(s*(s+1)*(s+2))\"",
    {{"H", "H", "the feedback path H(s) (default 1)"},
     {"positive", "", "positive feedback: 1 - G*H"},
     {"shift", "SIGMA", "count the poles right of s = -SIGMA (numeric or symbolic)"}},
    1,
    1,
    run_stability,
});

} // namespace
} // namespace sdomain::cli
