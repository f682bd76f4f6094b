// sdomain margins G [--H H]: gain and phase margins, exactly; with a symbolic gain, GM(K).
#include "cli/common.h"
#include "frequency/margins.h"
#include "frequency/verify.h"
#include "render/frequency_render.h"

namespace sdomain::cli {
namespace {

int run_margins(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g, h;
    read_open_loop(inv, ctx, g, h, notes, "plot bode");
    frequency::margins_result r = frequency::analyze_margins(g, h, ctx, {inv.out.steps});
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = frequency::verify_margins(r);
    return emit(inv, render::render_margins(r, inv.out), r.check);
}

const bool registered = register_command({
    "margins",
    "gain and phase margins exactly (phase/gain crossovers, delay margin); GM(K) for a gain K",
    "margins G [--H H] [--subs K=VALUE]",
    "L = G*H is the open loop of a negative feedback loop. Phase crossovers: every w >= 0 where\n"
    "L(jw) is real and negative (roots of Im N(jw)D(-jw), a polynomial in w^2, isolated exactly),\n"
    "each with its gain margin -1/L(jw); crossings of the positive real axis bound how far the\n"
    "gain may be lowered. Gain crossovers: |N(jw)|^2 = |D(jw)|^2, with the phase margin\n"
    "180 deg + arg L(jw) and the delay margin PM/w. The governing margins come from the exact\n"
    "Nyquist count over the gain (the interval of gain factors around 1 that keeps the loop\n"
    "stable). With one symbolic gain K (L = K*L0, K > 0) the crossovers do not depend on K and\n"
    "GM = Kcrit/K; the stable K ranges agree with Routh. A delay exp(-T*s) makes the phase\n"
    "crossovers transcendental (found numerically, exact: false).\n"
    "example: sdomain margins \"K/(s*(s+1)*(s+2))\"",
    {{"H", "H", "the feedback path H(s) (default 1)"},
     {"subs", "NAME=VALUE", "substitute a value for a parameter", true}},
    1,
    1,
    run_margins,
});

} // namespace
} // namespace sdomain::cli
