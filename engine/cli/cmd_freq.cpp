// sdomain freq G [--omega W]...: G(jω) exactly, with values at given frequencies.
#include "cli/common.h"
#include "core/errors.h"
#include "core/sign.h"
#include "frequency/freq.h"
#include "frequency/verify.h"
#include "render/frequency_render.h"

namespace sdomain::cli {
namespace {

// --omega W: a non-negative constant (exact: 1, 1/2, sqrt(2)).
GiNaC::ex read_omega(const std::string& text, core::context& ctx, const GiNaC::ex& g) {
    core::parse_options po;
    po.where = core::domain::constants;
    GiNaC::ex w = parse_argument(text, ctx, po, nullptr, "--omega");
    GiNaC::ex v = GiNaC::evalf(w);
    if (GiNaC::is_a<GiNaC::numeric>(v)) {
        if (!GiNaC::ex_to<GiNaC::numeric>(v).is_real())
            throw input_error("--omega: a real number expected, not '" + text + "'");
        if (GiNaC::ex_to<GiNaC::numeric>(v).is_negative())
            throw input_error("--omega: the frequency must be >= 0, not " + text);
        return w;
    }
    // an expression in the system's parameters (omega = wn): real, and not negative
    for (const GiNaC::ex& p : ctx.parameters_in(w))
        if (!g.has(p))
            throw input_error("--omega: '" + text +
                              "' is not a number, nor an expression in the parameters of G");
    if (!w.info(GiNaC::info_flags::real) || core::sign_of(w, ctx) == core::sign::negative)
        throw input_error("--omega: a real number or a non-negative expression in the parameters "
                          "expected, not '" +
                          text + "'");
    return w;
}

int run_freq(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    apply_subs(inv, ctx, {&g});
    apply_assumptions(inv, ctx);
    if (inv.out.fmt == render::format::csv)
        throw input_error("freq has no sampled data: use plot bode --format csv");
    std::vector<GiNaC::ex> omegas;
    for (const auto& w : inv.all("omega")) omegas.push_back(read_omega(w, ctx, g));
    frequency::freq_result r = frequency::analyze_freq(g, omegas, ctx, inv.out.steps);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = frequency::verify_freq(r, ctx.s());
    return emit(inv, render::render_freq(r, inv.out), r.check);
}

const bool registered = register_command({
    "freq",
    "G(jw) exactly: real and imaginary parts, |G|^2, the continuous phase; values at given w",
    "freq G [--omega W]...",
    "Substitutes s = jw: Re and Im of G(jw) as rational functions of w, |G(jw)|^2, and the\n"
    "phase as the exact sum of each factor's angle, continuous in w (-90 deg per pole at the\n"
    "origin, -atan(w/a) per real pole, the right branch for right-half-plane poles and zeros,\n"
    "the continuous form of a quadratic's angle, -wT for a delay exp(-T*s)). With --omega W\n"
    "(repeatable, W >= 0, exact: 1, 1/2, sqrt(2)) the value, |G| (exact and in dB) and the phase "
    "in\n"
    "degrees there (JSON: real, imag, magnitude_squared, phase (radians), at).\n"
    "example: sdomain freq \"1/(s+1)\" --omega 1",
    {{"omega", "W", "a frequency (rad/s, >= 0) to evaluate at", true},
     {"subs", "NAME=VALUE", "substitute a value for a parameter", true}},
    1,
    1,
    run_freq,
});

} // namespace
} // namespace sdomain::cli
