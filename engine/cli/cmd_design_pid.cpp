// sdomain design pid G --kd D | --ki I: the PID stabilising set in the (Kp, Ki) plane for a
// given Kd, or in the (Kp, Kd) plane for a given Ki (issue 17 item 5).
#include "cli/common.h"
#include "cli/design_commands.h"
#include "core/errors.h"
#include "design/pid_region.h"
#include "render/pid_render.h"

namespace sdomain::cli {

int run_design_pid(invocation& inv) {
    design_only(inv, {"kd", "ki", "subs"}, "design pid");
    if (inv.has("kd") == inv.has("ki"))
        throw input_error("design pid needs one of --kd D (the (Kp, Ki) plane) or --ki I (the "
                          "(Kp, Kd) plane)");
    if (!inv.assumptions.empty())
        throw input_error("--assume does not apply to design pid (the region is in the gains)");
    core::context ctx;
    std::vector<std::string> notes;
    core::parse_options po = transfer_function_options();
    po.rational_parameters = true;
    po.allow_delay = false;
    std::vector<core::cancellation> cancelled; // hidden modes of G
    GiNaC::ex g = parse_argument(inv.args[0], ctx, po, &notes, {}, &cancelled);
    apply_subs(inv, ctx, {&g});
    const bool kd = inv.has("kd");
    const char* opt = kd ? "kd" : "ki";
    core::parse_options co;
    co.where = core::domain::constants;
    GiNaC::ex value = parse_argument(inv.value(opt), ctx, co, &notes, std::string("--") + opt);
    design::pid_region_result r = design::pid_region(
        g, kd ? design::pid_fixed::kd : design::pid_fixed::ki, value, ctx, inv.out.steps,
        cancelled);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = design::verify_pid_region(r, ctx);
    return emit(inv, render::render_pid_region(r, inv.out), r.check);
}

} // namespace sdomain::cli
