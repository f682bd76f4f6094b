// sdomain design G --zeta Z | --pole S0: the gain for a damping ratio or a closed-loop pole;
// `design zn|lead|lag|pid G ...` go to their own files (cli/design_commands.h).
#include "cli/common.h"
#include "cli/design_commands.h"
#include "core/errors.h"
#include "design/zeta_ray.h"
#include "render/design_render.h"

namespace sdomain::cli {
namespace {

int run_gain_design(invocation& inv) {
    if (inv.args.size() != 1)
        throw input_error("design takes one transfer function (or zn|lead|lag|pid G)");
    design_only(inv, {"zeta", "wn", "sigma", "pole", "subs"}, "design G");
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_subs(inv, ctx, {&g});
    apply_assumptions(inv, ctx);
    int given = inv.has("zeta") + inv.has("wn") + inv.has("sigma") + inv.has("pole");
    if (given != 1)
        throw input_error("design needs one of --zeta Z, --wn W, --sigma S or --pole S0");
    core::parse_options po;
    po.where = core::domain::constants;
    for (const char* curve : {"zeta", "wn", "sigma"}) {
        if (!inv.has(curve)) continue;
        GiNaC::ex z = parse_argument(inv.value(curve), ctx, po, nullptr, std::string("--") + curve);
        GiNaC::ex zv = GiNaC::evalf(z);
        if (!GiNaC::is_a<GiNaC::numeric>(zv) || !GiNaC::ex_to<GiNaC::numeric>(zv).is_real())
            throw input_error(std::string("--") + curve + ": a number expected, not '" +
                              inv.value(curve) + "'");
        design::zeta_result r = curve[0] == 'z' ? design::gain_for_zeta(g, z, ctx, inv.out.steps)
                                : curve[0] == 'w'
                                    ? design::gain_for_wn(g, z, ctx, inv.out.steps)
                                    : design::gain_for_sigma(g, z, ctx, inv.out.steps);
        r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
        if (inv.verify) r.check = design::verify_zeta(r);
        return emit(inv, render::render_gain_for_zeta(r, inv.out), r.check);
    }
    GiNaC::ex s0 = parse_argument(inv.value("pole"), ctx, po, nullptr, "--pole");
    design::pole_result r = design::gain_for_pole(g, s0, ctx, inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = design::verify_pole(r);
    return emit(inv, render::render_gain_for_pole(r, inv.out), r.check);
}

int run_design(invocation& inv) {
    const std::string& sub = inv.args[0];
    auto rest = [&](int (*run)(invocation&)) {
        if (inv.args.size() != 2)
            throw input_error("design " + sub + " takes one transfer function");
        inv.args.erase(inv.args.begin());
        return run(inv);
    };
    if (sub == "zn") return rest(run_design_zn);
    if (sub == "lead") return rest(run_design_lead);
    if (sub == "lag") return rest(run_design_lag);
    if (sub == "pid") return rest(run_design_pid);
    return run_gain_design(inv);
}

} // namespace

void design_only(const invocation& inv, std::initializer_list<const char*> allowed,
                 const std::string& form) {
    for (const auto& [name, values] : inv.values) {
        bool ok = false;
        for (const char* a : allowed) ok = ok || name == a;
        if (!ok) throw input_error("--" + name + " does not apply to " + form);
    }
}

namespace {

const bool registered = register_command({
    "design",
    "the gain for a damping ratio (the zeta-ray) or for a closed-loop pole, exactly",
    "design G --zeta Z | --pole S0; design zn|lead|lag|pid G ...",
    "G = K*L0(s) (or L0 with the gain as a factor). --zeta Z (0 < Z <= 1): every K > 0 where the\n"
    "root locus meets the ray s = r(-Z + j*sqrt(1 - Z^2)): Im(D(s) N(conj s)) = 0 is a polynomial\n"
    "in r = wn, its positive roots isolated exactly; K = -D(s)/N(s), the other closed-loop poles "
    "and\n"
    "whether the pair dominates (Z = 1: the break points on the negative real axis). --pole S0:\n"
    "the angle criterion at S0 and the gain by the magnitude criterion.\n"
    "Specification sets, Ziegler-Nichols and lead/lag design are not available yet.\n"
    "example: sdomain design \"K/(s*(s+1)*(s+2))\" --zeta 1/2",
    {{"zeta", "Z", "the damping ratio of the closed-loop pair (0 < Z <= 1)"},
     {"wn", "W", "the natural frequency of the closed-loop pair (> 0)"},
     {"sigma", "S", "the real part -S of the closed-loop pair (S > 0)"},
     {"pole", "S0", "a closed-loop pole to place (exact, e.g. -1+j)"},
     {"mp", "X", "the maximum overshoot allowed (10% or 0.1)"},
     {"ts", "T", "the settling time allowed (see --band)"},
     {"tr", "T", "the rise time allowed (10-90 %)"},
     {"tp", "T", "the peak time allowed"},
     {"band", "2|5", "the settling band in percent (default 2)"},
     {"ess-step", "E", "the steady-state error allowed for a unit step"},
     {"ess-ramp", "E", "the steady-state error allowed for a unit ramp"},
     {"ess-parabola", "E", "the steady-state error allowed for a unit parabola"},
     {"gain", "NAME", "the parameter to design (when G has several)"},
     {"at", "S0", "lead: the desired dominant closed-loop pole"},
     {"zero", "Z", "lead/lag: place the compensator zero at s = -Z"},
     {"kd", "D", "pid: the derivative gain held fixed (region of Kp, Ki)"},
     {"ki", "I", "pid: the integral gain held fixed (region of Kp, Kd)"},
     {"subs", "NAME=VALUE", "substitute a value for a parameter", true}},
    1,
    2,
    run_design,
});

} // namespace
} // namespace sdomain::cli
