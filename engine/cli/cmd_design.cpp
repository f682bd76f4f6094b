// sdomain design G --zeta Z | --pole S0: the gain for a damping ratio or a closed-loop pole;
// `design zn|lead|lag|pid G ...` go to their own files (cli/design_commands.h).
#include "cli/common.h"
#include "cli/design_commands.h"
#include "core/errors.h"
#include "design/admissible.h"

#include "design/zeta_ray.h"
#include "render/design_render.h"
#include <iterator>
#include <optional>

namespace sdomain::cli {
namespace {

const char* const spec_options[] = {"mp", "ts", "tr", "tp", "ess-step", "ess-ramp", "ess-parabola"};

int run_spec_design(invocation& inv, const GiNaC::ex& g, core::context& ctx,
                    const std::vector<std::string>& notes) {
    design::spec_request q;
    std::optional<GiNaC::numeric>* slots[] = {&q.mp,       &q.ts,       &q.tr,          &q.tp,
                                              &q.ess_step, &q.ess_ramp, &q.ess_parabola};
    for (size_t i = 0; i < std::size(spec_options); ++i)
        if (inv.has(spec_options[i])) *slots[i] = spec_number(inv, spec_options[i], ctx);
    if (inv.has("band")) {
        std::string b = inv.value("band");
        if (b != "2" && b != "5") throw input_error("--band: 2 or 5 (percent), not " + b);
        q.band_percent = b == "2" ? 2 : 5;
    }
    design::admissible_result r = design::admissible_gains(g, q, ctx, inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = design::verify_admissible(r, ctx);
    return emit(inv, render::render_admissible(r, inv.out), r.check);
}

int run_gain_design(invocation& inv) {
    if (inv.args.size() != 1)
        throw input_error("design takes one transfer function (or zn|lead|lag|pid G)");
    design_only(inv,
                {"zeta", "wn", "sigma", "pole", "subs", "band", "mp", "ts", "tr", "tp", "ess-step",
                 "ess-ramp", "ess-parabola"},
                "design G");
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_subs(inv, ctx, {&g});
    apply_assumptions(inv, ctx);
    int given = inv.has("zeta") + inv.has("wn") + inv.has("sigma") + inv.has("pole");
    bool specs = false;
    for (const char* o : spec_options) specs = specs || inv.has(o);
    if (specs && given > 0)
        throw input_error("design: give either specifications (--mp, --ts, --ess-ramp, ...) or "
                          "one of --zeta, --wn, --sigma, --pole");
    if (specs) return run_spec_design(inv, g, ctx, notes);
    if (inv.has("band")) throw input_error("--band applies to specifications (--ts) only");
    if (given != 1)
        throw input_error(
            "design needs one of --zeta Z, --wn W, --sigma S or --pole S0, or "
            "specifications (--mp, --ts, --tr, --tp, --ess-step, --ess-ramp, --ess-parabola)");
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

GiNaC::numeric spec_number(const invocation& inv, const std::string& opt, core::context& ctx) {
    std::string text = inv.value(opt);
    bool percent = !text.empty() && text.back() == '%';
    if (percent) text.pop_back();
    core::parse_options po;
    po.where = core::domain::constants;
    GiNaC::ex v = parse_argument(text, ctx, po, nullptr, "--" + opt);
    if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_rational())
        throw input_error("--" + opt + ": a number expected, not '" + inv.value(opt) + "'");
    GiNaC::numeric x = GiNaC::ex_to<GiNaC::numeric>(v);
    if (percent && opt != "mp")
        throw input_error("--" + opt + ": a percentage applies to --mp only");
    if (opt == "mp" && !percent && x >= 1)
        throw input_error("--mp: write the overshoot as 10% or 0.1, not " + inv.value(opt));
    return percent ? x / 100 : x;
}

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
    "gains and compensators from specifications: the zeta-ray, admissible K, Ziegler-Nichols, "
    "lead/lag, PID regions",
    "design G --zeta Z | --wn W | --sigma S | --pole S0 | --mp X --ts T --ess-ramp E ...; "
    "design zn|lead|lag|pid G ...",
    "G = K*L0(s) (or L0 with the gain as a factor).\n"
    "  --zeta Z (0 < Z <= 1)  every K > 0 where the root locus meets the ray s = r(-Z + j*sqrt(1 - "
    "Z^2)):\n"
    "                         Im(D(s) N(conj s)) = 0 is a polynomial in r = wn, its positive roots "
    "isolated\n"
    "                         exactly; K = -D(s)/N(s), the other closed-loop poles, dominance\n"
    "  --wn W, --sigma S      the same on the circle |s| = W or the line Re s = -S\n"
    "  --pole S0              the angle criterion at S0 and the gain by the magnitude criterion\n"
    "  --mp --ts --tr --tp --ess-step --ess-ramp --ess-parabola [--band 2|5]\n"
    "                         the set of K that keeps the loop stable and meets every spec, which "
    "spec\n"
    "                         bounds each end (exact for e_ss and for Mp, tp of a second-order "
    "loop;\n"
    "                         otherwise bracketed on the exact step response, exact: false)\n"
    "  design zn G            Ziegler-Nichols from the exact critical gain\n"
    "  design lead G --zeta Z --wn W | --at S0 [--zero Z0], design lag G --ess-ramp E\n"
    "  design pid G --kd D | --ki I   the stabilising region of the other two PID gains\n"
    "example: sdomain design \"K/(s*(s+1)*(s+2))\" --zeta 1/2\n"
    "         sdomain design \"K/(s*(s+2))\" --mp 10% --ess-ramp 0.2",
    {{"zeta", "Z", "the damping ratio of the closed-loop pair (0 < Z <= 1)"},
     {"wn", "W", "the natural frequency of the closed-loop pair (> 0)"},
     {"sigma", "S", "the real part -S of the closed-loop pair (S > 0)"},
     {"pole", "S0", "a closed-loop pole to place (exact, e.g. -1+j)"},
     {"mp", "X", "the maximum overshoot allowed (10% or 0.1)"},
     {"ts", "T", "the settling time allowed (see --band)"},
     {"tr", "T", "the rise time allowed (0-100 % when the step overshoots, else 10-90 %)"},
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
