#include "frequency/margins.h"

#include "frequency/numbers.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/print.h"
#include "core/prose.h"
#include "response/brent.inl"
#include "stability/root_count.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

double db(double ratio) {
    return 20 * std::log10(std::abs(ratio));
}

// 180° + the phase, reduced to (−180°, 180°].
double phase_margin_of(double phase_deg) {
    double pm = 180 + phase_deg;
    return pm - 360 * std::ceil((pm - 180) / 360);
}

// The delay that uses up the phase margin: PM in radians, taken in [0, 2π), over ω.
double delay_margin_of(double pm_deg, double omega) {
    return std::fmod(pm_deg * pi / 180 + 2 * pi, 2 * pi) / omega;
}

// The phase crossovers and the positive-axis crossings of a rational loop: exact.
void split_crossings(margins_result& r, const std::vector<axis_crossing>& crossings) {
    for (const axis_crossing& c : crossings) {
        phase_crossover p;
        p.omega = c.omega;
        p.value = c.value;
        p.gain_margin_value = -1 / c.value.value;
        p.gain_margin_db = db(p.gain_margin_value);
        ex v = c.value.best();
        p.gain_margin = GiNaC::normal(-1 / (v * r.loop.gain));
        if (!c.value.has_exact) r.exact = false;
        (c.value.value < 0 ? r.phase_crossovers : r.positive_crossings).push_back(p);
    }
}

// Gain crossovers: the positive roots u = ω² of Ã(u) − M̃(u) (|L0| = 1), each with the
// continuous phase and the phase and delay margins.
void find_gain_crossovers(margins_result& r, const ex& omega) {
    core::qpoly f = in_square(r.split.A) - in_square(r.split.M);
    if (f.leading() < 0) f = f * numeric(-1);
    r.gain_crossover_polynomial = f;
    if (f.is_zero()) {
        r.phase_margin_reason =
            core::math("|L(j*omega)| = 1", "|L(j\\omega)| = 1") + " at every frequency";
        return;
    }
    for (core::real_root& u : positive_roots(f)) {
        gain_crossover g;
        g.omega = frequency_from_square(u);
        g.phase_deg = r.phase.degrees(g.omega.value);
        g.phase_margin = phase_margin_of(g.phase_deg);
        g.delay_margin = delay_margin_of(g.phase_margin, g.omega.value);
        if (g.omega.has_exact && r.phase.exact) {
            g.phase_margin_exact = GiNaC::Pi + r.phase.expr.subs(omega == g.omega.exact);
            g.has_exact = true;
        }
        r.gain_crossovers.push_back(g);
    }
}

// The phase crossovers with a delay: ∠L(jω) = −180° − k·360° (and 0° − k·360° for the
// positive axis) on the exact continuous phase, bracketed on a logarithmic grid and
// refined by Brent's method (exact: false). The Nyquist count from the same crossings (left
// of −1, twice for ±ω) and the indentation arcs, with numeric signs.
struct delay_crossing {
    double omega, value;
    int direction; ///< sign change of Im L as ω increases
};

int sign_of(double x) {
    return x > 0 ? 1 : x < 0 ? -1 : 0;
}

std::vector<delay_crossing> delay_crossings(const margins_result& r, const evaluator& L, double low,
                                            double top, int n) {
    std::vector<delay_crossing> out;
    auto level = [&](double w) { return (r.phase.at(w) + pi) / pi; }; // integers: real axis
    double prev_w = low, prev = level(low);
    for (int i = 1; i <= n; ++i) {
        double w = low * std::pow(top / low, double(i) / n);
        double cur = level(w);
        if (std::floor(prev) != std::floor(cur)) {
            double target = std::floor(std::max(prev, cur));
            auto f = [&](double x) { return level(x) - target; };
            double root = response::brent_root(f, prev_w, w, f(prev_w), f(w));
            double h = 1e-7 * root;
            int dir = (sign_of(L(root + h).imag()) - sign_of(L(root - h).imag())) / 2;
            out.push_back({root, L(root).real(), dir});
        }
        prev = cur;
        prev_w = w;
    }
    return out;
}

// N with numeric signs: the crossings left of −1 and the indentation arcs.
// N for the gain factor k > 0 (k·L crosses left of −1 where k·value < −1).
int delay_count(const margins_result& r, const evaluator& L, const std::vector<delay_crossing>& cs,
                double k = 1) {
    int N = 0;
    for (const delay_crossing& c : cs)
        if (k * c.value < -1) N += 2 * c.direction;
    if (r.loop.origin_poles == 0) {
        std::complex<double> v0 = L(0);
        if (k * v0.real() < -1) N += sign_of(L(1e-9).imag());
    }
    auto quad = [](std::complex<double> z) {
        return quadrant(sign_of(z.real()), sign_of(z.imag()));
    };
    if (r.loop.origin_poles > 0) {
        std::complex<double> above = L(1e-9);
        N += arc_crossings(quad(std::conj(above)), quad(above), r.loop.origin_poles);
    }
    for (const phase_term& t : r.phase.terms)
        if (t.kind == phase_term::axis_pair && !t.zero) {
            double w0 = std::abs(t.approx.imag()), h = 1e-7 * w0;
            N += 2 * arc_crossings(quad(L(w0 - h)), quad(L(w0 + h)), t.multiplicity);
        }
    return N;
}

phase_crossover delay_crossover(double omega, double value) {
    phase_crossover p;
    p.exact = false;
    p.omega.value = omega;
    p.omega.digits = core::format_significant(omega, 12);
    p.value.value = value;
    p.value.digits = core::format_significant(value, 12);
    p.gain_margin_value = -1 / value;
    p.gain_margin_db = db(p.gain_margin_value);
    p.gain_margin = numeric(p.gain_margin_value);
    return p;
}

// With a symbolic gain K > 0: the count between the critical gains −1/v of the crossings
// left of the origin (all those found, listed or not), numeric like the crossings.
void delay_gain_ranges(margins_result& r, const evaluator& L, const std::vector<delay_crossing>& cs,
                       int P) {
    std::vector<double> crit;
    for (const delay_crossing& c : cs)
        if (c.value < 0) crit.push_back(-1 / c.value);
    if (r.loop.origin_poles == 0 && L(0).real() < 0) crit.push_back(-1 / L(0).real());
    std::sort(crit.begin(), crit.end());
    double lo = 0;
    for (size_t i = 0; i <= crit.size(); ++i) {
        gain_interval g;
        g.lower = numeric(lo);
        g.lower_value = lo;
        g.upper_infinite = i == crit.size();
        if (!g.upper_infinite) {
            g.upper = numeric(crit[i]);
            g.upper_value = crit[i];
        }
        g.sample = g.upper_infinite ? lo * 2 + 1 : 0.5 * (lo + crit[i]);
        g.N = delay_count(r, L, cs, g.sample);
        g.Z = g.N + P;
        g.stable = g.Z == 0;
        g.routh_rhp = g.Z;
        r.gain_ranges.push_back(g);
        if (!g.upper_infinite) lo = crit[i];
    }
}

void delay_crossovers(margins_result& r) {
    evaluator L(r.loop);
    double top = 1;
    for (const phase_term& t : r.phase.terms)
        if (t.kind != phase_term::gain_sign && t.kind != phase_term::delay)
            top = std::max(top, std::abs(t.approx));
    top = std::max(top, 1 / r.loop.delay_value) * 100;
    double low = 1e-4 * std::min(1.0, 1 / top);
    std::vector<delay_crossing> cs = delay_crossings(r, L, low, top, 20000);
    int N = delay_count(r, L, cs);
    int P = stability::count_roots(r.loop.den).rhp;
    r.stable = N + P == 0;
    // list the first crossings of each side; beyond them |L| only falls when the loop is
    // strictly proper, so the margins there are larger
    size_t shown_neg = 0, shown_pos = 0, hidden = 0;
    if (r.loop.origin_poles == 0) {
        double v0 = L(0).real();
        (v0 < 0 ? r.phase_crossovers : r.positive_crossings).push_back(delay_crossover(0, v0));
    }
    for (const delay_crossing& c : cs) {
        bool neg = c.value < 0;
        size_t& shown = neg ? shown_neg : shown_pos;
        if (shown >= 3 && r.loop.strictly_proper) {
            ++hidden;
            continue;
        }
        ++shown;
        (neg ? r.phase_crossovers : r.positive_crossings)
            .push_back(delay_crossover(c.omega, c.value));
    }
    if (r.loop.symbolic_gain) { // the margins are critical gains over K; the verdict depends on K
        for (auto* list : {&r.phase_crossovers, &r.positive_crossings})
            for (phase_crossover& p : *list) p.gain_margin = p.gain_margin / r.loop.gain;
        r.stable.reset();
        delay_gain_ranges(r, L, cs, P);
        r.phase_margin_reason = "the gain crossovers depend on " + core::math(r.loop.gain) +
                                ": give its value with --subs";
    }
    r.exact = false;
    r.notes.push_back(
        "With the delay the phase crossovers solve a transcendental equation: found on the exact "
        "phase on a grid of 20000 frequencies up to " +
        core::math(numeric(top)) + " and refined by Brent's method (not exact)." +
        (r.loop.symbolic_gain
             ? std::string()
             : " The Nyquist count " +
                   core::math("N = " + std::to_string(N), "N = " + std::to_string(N)) + " with " +
                   core::math("P = " + std::to_string(P), "P = " + std::to_string(P)) +
                   " comes from them."));
    if (hidden > 0)
        r.notes.push_back(
            std::to_string(hidden) +
            " further crossings at higher frequencies are not listed: there the magnitude "
            "is smaller, so their margins are larger.");
}

// The governing margins from the stable interval of gain factors around k = 1.
void governing_margins(margins_result& r, const nyquist_result& ny) {
    const gain_interval* here = nullptr;
    for (const gain_interval& g : ny.ranges) {
        bool above = g.lower_infinite || g.lower_value < 1;
        bool below = g.upper_infinite || g.upper_value > 1;
        if (above && below) here = &g;
    }
    r.stable = ny.Z ? std::optional<bool>(*ny.Z == 0 && !ny.through_minus_one)
                    : std::optional<bool>(false);
    if (here && here->stable) {
        r.gain_margin_infinite = here->upper_infinite;
        if (!here->upper_infinite) {
            r.gain_margin = here->upper;
            r.gain_margin_value = here->upper_value;
            r.gain_margin_db = db(here->upper_value);
        } else {
            r.gain_margin_reason =
                r.phase_crossovers.empty()
                    ? "the phase never reaches " + core::math("-180°", "-180^\\circ")
                    : "no gain above the present one makes the closed loop unstable";
        }
        // the stable set may go on through k = 0 when the open loop is stable
        const gain_interval* lowest = here;
        for (auto it = ny.ranges.rbegin(); it != ny.ranges.rend(); ++it)
            if (&*it == lowest && it + 1 != ny.ranges.rend() && (it + 1)->stable)
                lowest = &*(it + 1);
        r.lower_margin_unbounded = lowest->lower_infinite;
        if (!lowest->lower_infinite) {
            r.gain_margin_lower = lowest->lower;
            r.gain_margin_lower_value = lowest->lower_value;
        }
        return;
    }
    // unstable (or through −1): the crossover nearest to instability in dB
    const phase_crossover* best = nullptr;
    for (const phase_crossover& p : r.phase_crossovers)
        if (!best || std::abs(p.gain_margin_db) < std::abs(best->gain_margin_db)) best = &p;
    if (best) {
        r.gain_margin_infinite = false;
        r.gain_margin = best->gain_margin;
        r.gain_margin_value = best->gain_margin_value;
        r.gain_margin_db = best->gain_margin_db;
    } else {
        r.gain_margin_reason = "the phase never reaches " + core::math("-180°", "-180^\\circ");
    }
}

void governing_phase_margin(margins_result& r) {
    if (r.gain_crossovers.empty()) {
        if (r.phase_margin_reason.empty())
            r.phase_margin_reason =
                r.split.A.degree() >= 0
                    ? core::math("|L(j*omega)|", "|L(j\\omega)|") + " never equals 1"
                    : "";
        return;
    }
    const gain_crossover* best = &r.gain_crossovers[0];
    for (const gain_crossover& g : r.gain_crossovers)
        if (g.phase_margin < best->phase_margin) best = &g;
    r.phase_margin_infinite = false;
    r.phase_margin = best->phase_margin;
    r.phase_margin_omega = best->omega.value;
    r.delay_margin = best->delay_margin;
}

// The smallest phase margin of k·L0 (k > 0 rational): the positive roots of
// k²Ã(u) − M̃(u), exact; nullopt when |kL0| never equals 1.
std::optional<margins_result::pm_point> phase_margin_at(const margins_result& r, const numeric& k) {
    core::qpoly f = in_square(r.split.A) * (k * k) - in_square(r.split.M);
    std::optional<margins_result::pm_point> best;
    for (core::real_root& u : positive_roots(f)) {
        double w = frequency_from_square(u).value;
        double pm = phase_margin_of(r.phase.degrees(w));
        if (!best || pm < best->phase_margin)
            best = margins_result::pm_point{k.to_double(), w, pm, delay_margin_of(pm, w)};
    }
    return best;
}

// PM(K) on a grid over the first stable range (0, Kc): Kc·i/10, i = 1..10 (K = Kc gives
// PM = 0); an unbounded range: decades from 10^-2 to 10^2 times its lower end (or 1).
void phase_margin_curve(margins_result& r, const gain_interval& range) {
    std::vector<numeric> ks;
    if (!range.upper_infinite) {
        numeric top = rational_of_decimal(core::format_significant(range.upper_value, 15));
        if (GiNaC::is_a<numeric>(range.upper) && GiNaC::ex_to<numeric>(range.upper).is_rational())
            top = GiNaC::ex_to<numeric>(range.upper);
        for (int i = 1; i <= 10; ++i) ks.push_back(top * numeric(i, 10));
    } else {
        numeric base =
            range.lower_infinite || range.lower_value <= 0
                ? numeric(1)
                : rational_of_decimal(core::format_significant(range.lower_value, 15)) * 2;
        for (int e = -2; e <= 2; ++e) ks.push_back(base * numeric(10).power(e));
    }
    for (const numeric& k : ks)
        if (auto p = phase_margin_at(r, k)) r.phase_margin_curve.push_back(*p);
}

// L(jω) real at every ω (an even L) and negative somewhere: −180° over a whole band, no
// isolated phase crossover to give a margin at.
void refuse_negative_band(const margins_result& r) {
    if (!r.split.I.is_zero()) return;
    core::qpoly Rt = in_square(r.split.R);
    // one point in each gap between the positive roots of R̃ (its sign is constant there)
    std::vector<numeric> points;
    numeric prev = 0;
    for (const core::real_root& u : positive_roots(Rt)) {
        points.push_back((prev + u.lo) / 2);
        prev = u.hi;
    }
    points.push_back(prev + 1);
    for (const numeric& x : points)
        if (Rt.sign_at(x) < 0)
            throw unsupported_error(
                "L(jw) is real at every w and negative over a band of frequencies: the "
                "phase is -180 deg there, with no isolated crossover for a margin");
}

// Symbolic gain: the stable intervals of K > 0 and GM(K) on the first of them.
void symbolic_margins(margins_result& r, const nyquist_result& ny) {
    r.gain_ranges = ny.ranges;
    r.routh_agrees = ny.routh_agrees;
    const gain_interval* first = nullptr;
    for (const gain_interval& g : ny.ranges)
        if (g.stable && (g.upper_infinite || g.upper_value > 0) && !first) first = &g;
    if (!first) {
        r.gain_margin_infinite = false;
        r.gain_margin_none = true;
        r.gain_margin_reason = "no K > 0 makes the closed loop stable";
        r.phase_margin_reason = r.gain_margin_reason;
        return;
    }
    r.gain_margin_infinite = first->upper_infinite;
    if (!first->upper_infinite) {
        r.gain_margin = GiNaC::normal(first->upper / r.loop.gain);
        r.gain_margin_value = first->upper_value;
        r.gain_margin_db = db(first->upper_value);
    } else {
        r.gain_margin_reason =
            "the closed loop is stable for every K above " + core::to_display(first->lower);
    }
    if (!first->lower_infinite && first->lower_value > 0) {
        r.lower_margin_unbounded = false;
        r.gain_margin_lower = GiNaC::normal(first->lower / r.loop.gain);
        r.gain_margin_lower_value = first->lower_value;
    }
    r.phase_margin_reason = "the gain crossovers depend on " + core::math(r.loop.gain) +
                            ": the phase margin over " + core::math(r.loop.gain) +
                            " is tabulated below, or give its value with --subs";
    phase_margin_curve(r, *first);
}

// What the margins mean for the loop: how far the gain may move before a closed-loop pole
// reaches the imaginary axis (from the Nyquist count over the gain, checked by Routh).
void add_governing_step(margins_result& r) {
    using core::math;
    std::string t;
    if (r.loop.symbolic_gain) {
        if (r.gain_margin_infinite) return;
        t = "The gain margin is the factor by which " + math(r.loop.gain) +
            " may grow before the closed loop becomes unstable: " +
            math(core::math_line().note("GM = ", "GM = ") << r.gain_margin) +
            ", which is 1 at the Routh critical gain.";
    } else if (r.stable && *r.stable) {
        t = r.gain_margin_infinite
                ? "No increase of the gain makes the closed loop unstable."
                : "The gain may grow by the factor " + math(shown_number(r.gain_margin)) + " (" +
                      core::format_significant(r.gain_margin_db, 6) +
                      " dB) before a closed-loop pole reaches the imaginary axis.";
        if (!r.phase_margin_infinite)
            t += " The phase may lag by " + core::format_significant(r.phase_margin, 10) + "" +
                 core::math("°", "^\\circ") + " more (a delay of " +
                 core::format_significant(r.delay_margin, 7) + " s) before it does.";
    } else if (r.stable) {
        t = "The closed loop is unstable: the margins say how far the loop is from the boundary.";
    }
    if (!t.empty()) r.steps.add("The margins", t);
}

void add_steps(margins_result& r, const ex& omega) {
    using core::math;
    core::derivation& st = r.steps;
    auto& s1 =
        st.add("Substitute " + math("s = j*omega", "s = j\\omega"),
               math("L(j*omega) = (R + j*I)/M",
                    "L(j\\omega) = \\frac{R(\\omega) + jI(\\omega)}{M(\\omega)}") +
                   " with " +
                   math("R + j*I = N(j*omega)*D(-j*omega)", "R + jI = N(j\\omega)D(-j\\omega)") +
                   " and " + math("M = |D(j*omega)|^2", "M = |D(j\\omega)|^2") + ".");
    core::math_line lr, li, lm;
    lr.note("R(omega) = ", "R(\\omega) = ") << r.split.R.to_expr(omega);
    li.note("I(omega) = ", "I(\\omega) = ") << r.split.I.to_expr(omega);
    lm.note("M(omega) = ", "M(\\omega) = ") << r.split.M.to_expr(omega);
    s1.math = {lr, li, lm};
    if (r.loop.delay_value == 0) {
        auto& s2 = st.add("Phase crossovers",
                          "The phase is " + math("-180°", "-180^\\circ") + " where " +
                              math("L(j*omega)", "L(j\\omega)") +
                              " is real and negative: " + math("I(omega) = 0", "I(\\omega) = 0") +
                              " with " + math("R(omega) < 0", "R(\\omega) < 0") +
                              ". The gain margin there is " +
                              math("GM = -1/L(j*omega)", "GM = -1/L(j\\omega)") + ".");
        for (const phase_crossover& p : r.phase_crossovers) {
            core::math_line m;
            m.note("omega_pc = ", "\\omega_{pc} = ") << p.omega.shown();
            m.note(":  L(j*omega_pc) = ", ":\\quad L(j\\omega_{pc}) = ")
                << (p.value.shown() * r.loop.gain);
            m.note(",  GM = ", ",\\quad GM = ") << shown_number(p.gain_margin);
            s2.math.push_back(m);
        }
        if (r.phase_crossovers.empty())
            s2.text +=
                " There is none: the phase never reaches " + math("-180°", "-180^\\circ") + ".";
    }
    if (!r.loop.symbolic_gain) {
        auto& s3 = st.add(
            "Gain crossovers",
            "The magnitude is 1 where " +
                math("|N(j*omega)|^2 = |D(j*omega)|^2", "|N(j\\omega)|^2 = |D(j\\omega)|^2") +
                ", a polynomial equation in " + math("omega^2", "\\omega^2") + ": with " +
                math("x = omega^2", "x = \\omega^2") + ", the positive roots of " +
                math("P(x) = 0", "P(x) = 0") + ".");
        core::math_line eq;
        eq.note("|N(j*omega)|^2 - |D(j*omega)|^2 = ", "|N(j\\omega)|^2 - |D(j\\omega)|^2 = ")
            << (r.split.A - r.split.M).to_expr(omega);
        s3.math.push_back(eq);
        if (r.gain_crossover_polynomial.degree() >= 1) {
            GiNaC::symbol x("x");
            core::math_line in_x;
            in_x.note("P(x) = ", "P(x) = ") << r.gain_crossover_polynomial.to_expr(x);
            s3.math.push_back(in_x);
        }
        for (const gain_crossover& g : r.gain_crossovers) {
            core::math_line m;
            m.note("omega_gc = ", "\\omega_{gc} = ") << g.omega.shown();
            m.note(":  phase " + core::format_significant(g.phase_deg, 10) +
                       "°,  PM = " + core::format_significant(g.phase_margin, 10) + "°",
                   ":\\quad \\angle L = " + core::format_significant(g.phase_deg, 10) +
                       "^\\circ,\\quad PM = " + core::format_significant(g.phase_margin, 10) +
                       "^\\circ");
            s3.math.push_back(m);
        }
    }
    add_governing_step(r);
}

// The governing gain margin of a delayed loop: the smallest above 1 among the crossovers (or
// the one nearest to 0 dB when none is); with a symbolic gain K, Kc/K with Kc the smallest
// critical gain, and the closed loop's verdict left open.
void governing_delay_margins(margins_result& r) {
    const phase_crossover* best = nullptr;
    double floor_value = r.loop.symbolic_gain ? 0 : 1;
    for (const phase_crossover& p : r.phase_crossovers)
        if (p.gain_margin_value > floor_value &&
            (!best || p.gain_margin_value < best->gain_margin_value))
            best = &p;
    if (!best && !r.loop.symbolic_gain)
        for (const phase_crossover& p : r.phase_crossovers)
            if (!best || std::abs(p.gain_margin_db) < std::abs(best->gain_margin_db)) best = &p;
    if (!best) {
        r.gain_margin_reason = "the phase never reaches " + core::math("-180°", "-180^\\circ");
        return;
    }
    r.gain_margin_infinite = false;
    r.gain_margin = best->gain_margin;
    r.gain_margin_value = best->gain_margin_value;
    r.gain_margin_db = best->gain_margin_db;
}

} // namespace

margins_result analyze_margins(const ex& G, const ex& H, core::context& ctx,
                               const margins_options& opt) {
    margins_result r;
    ex omega = omega_symbol(ctx); // first: a parameter called omega is bad input
    r.loop = make_open_loop(G, H, ctx, {"margins", true, true});
    r.split = split_on_axis(r.loop.num, r.loop.den);
    r.phase = continuous_phase(r.loop, omega, ctx);
    if (r.loop.delay_value != 0) {
        delay_crossovers(r);
    } else {
        refuse_negative_band(r);
        nyquist_result ny = count_encirclements(r.loop, false, false);
        split_crossings(r, ny.crossings);
        if (r.loop.symbolic_gain) {
            symbolic_margins(r, ny);
        } else {
            governing_margins(r, ny);
            r.routh_agrees = ny.routh_agrees;
        }
    }
    if (!r.loop.symbolic_gain) {
        find_gain_crossovers(r, omega);
        governing_phase_margin(r);
    }
    if (r.loop.delay_value != 0) governing_delay_margins(r);
    if (opt.steps) add_steps(r, omega);
    return r;
}

} // namespace sdomain::frequency
