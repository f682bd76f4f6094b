#include "frequency/freq.h"
#include "frequency/freq_symbolic.h"

#include "frequency/numbers.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/radicals.h"
#include "core/transfer_function.h"

#include <cmath>
#include <optional>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// Simplify an exact real number built from rationals and square roots.
ex tidy(const ex& e) {
    return GiNaC::normal(GiNaC::expand(e));
}

// The angle θ = pπ/q (q in 1, 2, 3, 4, 6) when the exact value z has that argument:
// Im(z·e^(−jθ)) = 0 exactly, Re > 0. atan(√3) is π/3, which GiNaC does not see itself.
std::optional<ex> rational_angle(const ex& z, double approx) {
    if (!std::isfinite(approx)) return std::nullopt;
    double d = approx / pi;
    for (int q : {1, 2, 3, 4, 6}) {
        double pq = std::round(d * q);
        if (std::abs(d - pq / q) > 1e-9) continue;
        ex theta = numeric(static_cast<long>(pq), q) * GiNaC::Pi;
        ex rotated = GiNaC::expand(z * (GiNaC::cos(theta) - GiNaC::I * GiNaC::sin(theta)));
        ex im = GiNaC::normal(GiNaC::expand(rotated.imag_part()));
        ex re = GiNaC::evalf(rotated.real_part());
        if (im.is_zero() && GiNaC::is_a<numeric>(re) && GiNaC::ex_to<numeric>(re).is_positive())
            return theta;
        return std::nullopt;
    }
    return std::nullopt;
}

freq_point evaluate_at(const freq_result& r, const axis_split& split, const ex& w0) {
    freq_point p;
    p.omega = w0;
    p.omega_value = real_double(w0);
    const ex& w = r.omega;
    ex M = split.M.to_expr(w).subs(w == w0);
    if (tidy(M).is_zero()) {
        p.at_pole = true;
        p.exact = true;
        return p;
    }
    ex re = tidy(split.R.to_expr(w).subs(w == w0) / M);
    ex im = tidy(split.I.to_expr(w).subs(w == w0) / M);
    ex mag2 = tidy(split.A.to_expr(w).subs(w == w0) / M);
    ex k = r.loop.gain;
    ex value = k * (re + GiNaC::I * im);
    ex magnitude = GiNaC::is_a<numeric>(mag2) ? core::sqrt_simplified(GiNaC::ex_to<numeric>(mag2))
                                              : GiNaC::sqrt(mag2);
    magnitude = k * magnitude;
    if (r.loop.delay_value != 0) value = value * GiNaC::exp(-GiNaC::I * r.loop.delay * w0);
    ex phase = r.phase.expr.subs(w == w0);
    if (p.omega_value == 0) phase = numeric(r.phase.low);
    if (!r.phase.exact) phase = numeric(r.phase.at(p.omega_value));
    p.value = value;
    p.magnitude = magnitude;
    p.phase = GiNaC::normal(phase);
    p.phase_deg = GiNaC::normal(phase * 180 / GiNaC::Pi);
    bool rational_pi = GiNaC::is_a<numeric>(GiNaC::normal(phase / GiNaC::Pi));
    if (!rational_pi) {
        if (auto exact = rational_angle(re + GiNaC::I * im, real_double(phase))) {
            p.phase = *exact;
            p.phase_deg = GiNaC::normal(*exact * 180 / GiNaC::Pi);
            rational_pi = true;
        } else {
            p.phase_deg = numeric(real_double(phase) * 180 / pi);
        }
    }
    // numbers (the symbolic gain, if any, at 1)
    ex k1 = r.loop.symbolic_gain ? ex(1) : k;
    ex v1 = value.subs(r.loop.gain == k1);
    ex vv = GiNaC::evalf(v1);
    if (GiNaC::is_a<numeric>(vv))
        p.value_approx = {GiNaC::ex_to<numeric>(vv).real().to_double(),
                          GiNaC::ex_to<numeric>(vv).imag().to_double()};
    p.magnitude_value = real_double(magnitude.subs(r.loop.gain == k1));
    p.magnitude_db = 20 * std::log10(p.magnitude_value);
    p.phase_deg_value = r.phase.degrees(p.omega_value);
    if (p.omega_value == 0) p.phase_deg_value = r.phase.low * 180 / pi;
    p.exact = r.phase.exact && rational_pi;
    return p;
}

void add_steps(freq_result& r) {
    using core::math;
    auto& s1 = r.steps.add("Substitute " + math("s = j*omega", "s = j\\omega"));
    s1.math.push_back(core::math_line()
                          .note("G(j*omega) = ", "G(j\\omega) = ")
                          .note(core::fraction_text(r.G_jw_num, r.G_jw_den, true),
                                core::fraction_latex(r.G_jw_num, r.G_jw_den)));
    auto& s2 =
        r.steps.add("Real and imaginary parts",
                    "Multiply numerator and denominator by the conjugate of the denominator, " +
                        math("D(-j*omega)", "D(-j\\omega)") + ":");
    core::math_line re, im;
    re.note("Re G(j*omega) = ", "\\operatorname{Re} G(j\\omega) = ") << r.real;
    im.note("Im G(j*omega) = ", "\\operatorname{Im} G(j\\omega) = ") << r.imag;
    s2.math = {re, im};
    auto& s3 = r.steps.add("Magnitude");
    s3.math.push_back(core::math_line().note("|G(j*omega)|^2 = ", "|G(j\\omega)|^2 = ")
                      << r.magnitude_squared);
    if (!r.phase_known) {
        r.steps.add("Phase", "Not given: " + r.phase_note + ".");
        return;
    }
    auto& s4 = r.steps.add("Phase", "The sum of each factor's angle, continuous in " +
                                        math("omega", "\\omega") + " (radians):");
    s4.math.push_back(core::math_line().note("arg G(j*omega) = ", "\\angle G(j\\omega) = ")
                      << r.phase.expr);
}

} // namespace

void substituted_parts(freq_result& r, const core::context& ctx) {
    core::rational_function rf = core::make_rational_function(r.loop.L, ctx);
    ex jw = GiNaC::I * r.omega;
    r.G_jw_num = GiNaC::expand(rf.num.to_expr(ctx.s()).subs(ctx.s() == jw));
    r.G_jw_den = GiNaC::expand(rf.den.to_expr(ctx.s()).subs(ctx.s() == jw));
    if (!rf.delay.is_zero()) r.G_jw_num = r.G_jw_num * GiNaC::exp(-rf.delay * jw);
}

freq_result analyze_freq(const ex& G, const std::vector<ex>& omegas, core::context& ctx,
                         bool steps) {
    freq_result r;
    r.omega = omega_symbol(ctx); // first: a parameter called omega is bad input
    if (has_parameters(G, ctx)) {
        freq_result sr = analyze_freq_symbolic(G, omegas, ctx, r.omega);
        sr.symbolic = true;
        if (steps) add_steps(sr);
        return sr;
    }
    r.loop = make_open_loop(G, 1, ctx, {"freq", false, true});
    const ex& w = r.omega;
    r.G_jw = r.loop.L.subs(ctx.s() == GiNaC::I * w);
    substituted_parts(r, ctx);
    axis_split split = split_on_axis(r.loop.num, r.loop.den);
    ex M = split.M.to_expr(w);
    ex k = r.loop.gain;
    ex re = k * split.R.to_expr(w), im = k * split.I.to_expr(w);
    if (r.loop.delay_value != 0) {
        ex c = GiNaC::cos(r.loop.delay * w), s = GiNaC::sin(r.loop.delay * w);
        ex re2 = re * c + im * s, im2 = im * c - re * s; // (re + j im)(cos − j sin)
        re = re2;
        im = im2;
    }
    // common factors of the parts and M (ω² for a pole at the origin) cancelled
    r.real = GiNaC::normal(re / M);
    r.imag = GiNaC::normal(im / M);
    r.magnitude_squared = GiNaC::normal(k * k * split.A.to_expr(w) / M);
    r.phase = continuous_phase(r.loop, w, ctx);
    for (const ex& w0 : omegas) r.at.push_back(evaluate_at(r, split, w0));
    if (r.loop.symbolic_gain)
        r.notes.push_back("The phase is that of " + core::math(r.loop.gain > 0) + ".");
    if (!r.phase.exact)
        r.notes.push_back("Some roots are numeric: the phase terms carry their decimal values.");
    if (steps) add_steps(r);
    return r;
}

} // namespace sdomain::frequency
