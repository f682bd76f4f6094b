// sdomain sserror G [--H H]: system type, static error constants, steady-state errors.
#include "cli/common.h"
#include "core/errors.h"
#include "render/response_render.h"
#include "response/steady_state.h"

namespace sdomain::cli {
namespace {

int run_sserror(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    GiNaC::ex h = 1;
    if (inv.has("H")) {
        core::parse_options o = transfer_function_options();
        h = parse_argument(inv.value("H"), ctx, o, &notes, "--H");
    }
    apply_assumptions(inv, ctx);
    if (inv.out.fmt == render::format::csv)
        throw input_error("sserror has no sampled data: use text, json, latex or markdown");
    response::sserror_result r = response::analyze_sserror(g, h, ctx, inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = response::verify_sserror(r, ctx);
    return emit(inv, render::render_sserror(r, inv.out), r.check);
}

const bool registered = register_command({
    "sserror",
    "system type, Kp, Kv, Ka and the steady-state errors to step, ramp and parabola",
    "sserror G [--H H]",
    "G is the forward path of a negative feedback loop, H the feedback path (default 1).\n"
    "The type N is the number of poles of G(s)H(s) at s = 0; Kp = lim G H, Kv = lim s G H,\n"
    "Ka = lim s^2 G H as s -> 0 (oo for infinity); e_ss for the unit step 1/(1 + Kp), ramp 1/Kv\n"
    "and parabola t^2/2 1/Ka: the course's actuating error E = R - H*C (JSON: type, Kp, Kv,\n"
    "Ka, ess). With H != 1 the output error r - c differs: it is given beside it with the type\n"
    "and constants of the equivalent unity loop G/(1 + G(H - 1)) (JSON: output_error). The\n"
    "closed loop must be stable for the table to hold: it is checked (with parameters, the\n"
    "condition is given).\n"
    "example: sdomain sserror \"K/(s*(T1*s+1))\" --assume \"K>0\" --assume \"T1>0\"",
    {{"H", "H", "the feedback path H(s) (default 1)"}},
    1,
    1,
    run_sserror,
});

} // namespace
} // namespace sdomain::cli
