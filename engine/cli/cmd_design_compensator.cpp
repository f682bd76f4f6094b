// sdomain design lead|lag G: compensators by the root locus (issue 17 item 4).
#include "cli/common.h"
#include "cli/design_commands.h"
#include "core/errors.h"
#include "design/compensator.h"
#include "render/compensator_render.h"

namespace sdomain::cli {
namespace {

GiNaC::ex number_option(invocation& inv, core::context& ctx, const std::string& name) {
    core::parse_options po;
    po.where = core::domain::constants;
    GiNaC::ex v = parse_argument(inv.value(name), ctx, po, nullptr, "--" + name);
    if (!GiNaC::is_a<GiNaC::numeric>(GiNaC::evalf(v)))
        throw input_error("--" + name + ": a number expected, not '" + inv.value(name) + "'");
    return v;
}

} // namespace

int run_design_lead(invocation& inv) {
    design_only(inv, {"zeta", "wn", "at", "zero", "subs"}, "design lead");
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_subs(inv, ctx, {&g});
    apply_assumptions(inv, ctx);
    design::lead_request req;
    bool spec = inv.has("zeta") || inv.has("wn");
    if (spec == inv.has("at"))
        throw input_error("design lead needs --zeta Z --wn W or --at S0 (the desired pole)");
    if (spec) {
        if (!inv.has("zeta") || !inv.has("wn"))
            throw input_error("design lead needs both --zeta Z and --wn W");
        req.zeta = number_option(inv, ctx, "zeta");
        req.wn = number_option(inv, ctx, "wn");
    } else {
        req.at = number_option(inv, ctx, "at");
    }
    if (inv.has("zero")) req.zero = number_option(inv, ctx, "zero");
    design::lead_result r = design::design_lead(g, req, ctx, inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = design::verify_lead(r);
    return emit(inv, render::render_lead(r, inv.out), r.check);
}

int run_design_lag(invocation& inv) {
    design_only(inv, {"ess-step", "ess-ramp", "ess-parabola", "zero", "zeta", "subs"},
                "design lag");
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_subs(inv, ctx, {&g});
    apply_assumptions(inv, ctx);
    design::lag_request req;
    int given = 0;
    const char* names[] = {"ess-step", "ess-ramp", "ess-parabola"};
    for (int k = 0; k < 3; ++k)
        if (inv.has(names[k])) {
            ++given;
            req.order = k;
            req.ess = number_option(inv, ctx, names[k]);
        }
    if (given != 1)
        throw input_error("design lag needs one of --ess-step, --ess-ramp or --ess-parabola E");
    if (inv.has("zeta")) req.zeta = number_option(inv, ctx, "zeta");
    if (inv.has("zero")) req.zero = number_option(inv, ctx, "zero");
    design::lag_result r = design::design_lag(g, req, ctx, inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = design::verify_lag(r);
    return emit(inv, render::render_lag(r, inv.out), r.check);
}

} // namespace sdomain::cli
