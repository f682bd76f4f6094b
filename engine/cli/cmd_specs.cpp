// sdomain specs G [--band 2|5]: transient specifications of the unit-step response.
#include "cli/common.h"
#include "core/errors.h"
#include "render/response_render.h"
#include "response/specs.h"

namespace sdomain::cli {
namespace {

int run_specs(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_assumptions(inv, ctx);
    response::specs_options so;
    std::string band = inv.value("band", "2");
    if (band == "2" || band == "2%")
        so.band_percent = 2;
    else if (band == "5" || band == "5%")
        so.band_percent = 5;
    else
        throw input_error("--band: 2 or 5 (percent), not '" + band + "'");
    so.steps = inv.out.steps;
    response::specs_result r = response::analyze_specs(g, ctx, so);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = response::verify_specs(r);
    if (inv.out.fmt == render::format::csv)
        throw input_error("specs has no sampled data: use text, json, latex or markdown");
    return emit(inv, render::render_specs(r, inv.out), r.check);
}

const bool registered = register_command({
    "specs",
    "transient specifications td, tr, tp, Mp, ts of the step response, with the formulas",
    "specs G [--band 2|5]",
    "G is the transfer function C(s)/R(s) of a stable system of any order (zeros, any DC gain,\n"
    "a dead time allowed). Gives the order, zeta, wn, wd, sigma and the damping class (of the\n"
    "dominant poles beyond second order), and td (50%), tr (0-100% when the response\n"
    "overshoots, else 10-90%; both where both exist), tp (first peak), Mp (fraction and %),\n"
    "ts (last entry into the band), found on the exact closed form to machine precision, beside\n"
    "the formulas of the standard first- and second-order systems (tp = pi/wd, ...). With\n"
    "symbolic parameters (orders 1 and 2) the formulas alone. Unstable systems: exit 3.\n"
    "example: sdomain specs \"4/(s^2+2*s+4)\"",
    {{"band", "2|5", "the settling band in percent (default 2)"}},
    1,
    1,
    run_specs,
});

} // namespace
} // namespace sdomain::cli
