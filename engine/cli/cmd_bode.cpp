// sdomain bode G: the Bode construction, exact (Bode gain, type, corners, straight lines).
#include "cli/common.h"
#include "core/errors.h"
#include "frequency/bode.h"
#include "render/bode_render.h"

namespace sdomain::cli {
namespace {

int run_bode(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_assumptions(inv, ctx);
    if (inv.out.fmt == render::format::csv)
        throw input_error(
            "bode has no sampled data: use text, json, latex or markdown (plot bode for curves)");
    frequency::bode_result r = frequency::analyze_bode(g, ctx, inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = frequency::verify_bode(r, ctx);
    return emit(inv, render::render_bode(r, inv.out), r.check);
}

const bool registered = register_command({
    "bode",
    "Bode form, corner frequencies, straight-line magnitude and phase, resonance, bandwidth",
    "bode G",
    "G(s) is written in Bode form K_B s^(-N) prod (1 + s/w_c)^(+-1) prod (1 + 2 zeta s/wn +\n"
    "s^2/wn^2)^(+-1): the Bode gain K_B (JSON: bode_gain; a parameter may be a gain, never a\n"
    "corner), the type N, the corners (corner_frequencies: omega, kind pole|zero, order,\n"
    "factor real|quadratic, zeta), the straight-line magnitude (magnitude_asymptotes: from, to,\n"
    "slope_db_per_decade, levels in dB) and phase (phase_asymptotes, Nise's straight lines: a\n"
    "decade either side of each corner), the resonance of an underdamped pole pair (w_r, M_r)\n"
    "and the bandwidth of the unity loop G/(1 + G), exact where the polynomial allows.\n"
    "example: sdomain bode \"100*(s+1)/(s*(s^2+4*s+100))\" --steps",
    {},
    1,
    1,
    run_bode,
});

} // namespace
} // namespace sdomain::cli
