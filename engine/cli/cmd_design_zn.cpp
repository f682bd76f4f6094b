// sdomain design zn G: Ziegler–Nichols from the exact critical gain (issue 17 item 3).
#include "cli/common.h"
#include "cli/design_commands.h"
#include "core/errors.h"
#include "design/ziegler_nichols.h"
#include "render/zn_render.h"

namespace sdomain::cli {

int run_design_zn(invocation& inv) {
    design_only(inv, {"gain", "subs", "band"}, "design zn");
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_subs(inv, ctx, {&g});
    apply_assumptions(inv, ctx);
    design::zn_options opt;
    opt.steps = inv.out.steps;
    if (inv.has("gain")) opt.gain = inv.value("gain");
    if (inv.has("band")) {
        const std::string& b = inv.value("band");
        if (b != "2" && b != "5") throw input_error("--band: 2 or 5 expected, not '" + b + "'");
        opt.band_percent = b == "2" ? 2 : 5;
    }
    design::zn_result r = design::ziegler_nichols(g, ctx, opt);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = design::verify_zn(r);
    return emit(inv, render::render_ziegler_nichols(r, inv.out), r.check);
}

} // namespace sdomain::cli
