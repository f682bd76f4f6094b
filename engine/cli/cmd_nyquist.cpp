// sdomain nyquist G [--H H]: the Nyquist criterion from exact crossings, N, P, Z.
#include "cli/common.h"
#include "frequency/nyquist.h"
#include "frequency/verify.h"
#include "render/frequency_render.h"

namespace sdomain::cli {
namespace {

int run_nyquist(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g, h;
    read_open_loop(inv, ctx, g, h, notes, "plot nyquist");
    frequency::nyquist_result r = frequency::analyze_nyquist(g, h, ctx, {inv.out.steps});
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = frequency::verify_nyquist(r);
    return emit(inv, render::render_nyquist(r, inv.out), r.check);
}

const bool registered = register_command({
    "nyquist",
    "the Nyquist criterion exactly: P, N (clockwise encirclements of -1), Z = N + P",
    "nyquist G [--H H] [--subs K=VALUE]",
    "L = G*H. P counts the open-loop poles with Re s > 0 (exact root count). N is counted from\n"
    "the exact real-axis crossings of L(jw) left of -1 and the direction of Im L there (twice,\n"
    "for w and -w), plus the arcs at infinity that the indentations around poles on the\n"
    "imaginary axis map to (any order, at the origin or at +-jw0) - never from sampled phase.\n"
    "Z = N + P is checked against the Routh count of the characteristic polynomial. The table\n"
    "gives N and Z for every range of a gain factor k (or of the symbolic gain K): the point\n"
    "-1/k moves along the real axis between the crossing values.\n"
    "example: sdomain nyquist \"K*(s+1)/(s*(s-1))\"",
    {{"H", "H", "the feedback path H(s) (default 1)"},
     {"subs", "NAME=VALUE", "substitute a value for a parameter", true}},
    1,
    1,
    run_nyquist,
});

} // namespace
} // namespace sdomain::cli
