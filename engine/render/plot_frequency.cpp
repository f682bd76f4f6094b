#include "render/plot_frequency.h"

#include "core/print.h"
#include "render/plot_util.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sdomain::render::plot {

namespace {

const char* const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                               "#e377c2", "#17becf", "#7f7f7f", "#bcbd22", "#393b79", "#637939"};
const char* const margin_colour = "#c0392b";
const double nan = std::numeric_limits<double>::quiet_NaN();

std::string colour_of(size_t i, size_t n) {
    return n == 1 ? std::string("#1f4e9c") : std::string(palette[i % 12]);
}

double to_db(std::complex<double> z) {
    return 20 * std::log10(std::abs(z));
}

// --- the frequencies that matter -----------------------------------------------------------

/// A pole (or zero) of L on the imaginary axis at jω0, ω0 > 0, or at the origin (ω0 = 0).
struct axis_point {
    double omega = 0;
    int multiplicity = 1;
    bool zero = false;
};

std::vector<axis_point> axis_points(const frequency_system& s) {
    std::vector<axis_point> out;
    if (s.loop && s.loop->origin_poles != 0)
        out.push_back({0, std::abs(s.loop->origin_poles), s.loop->origin_poles < 0});
    if (s.phase)
        for (const auto& t : s.phase->terms)
            if (t.kind == frequency::phase_term::axis_pair)
                out.push_back({std::abs(t.approx), t.multiplicity, t.zero});
    std::sort(out.begin(), out.end(),
              [](const axis_point& a, const axis_point& b) { return a.omega < b.omega; });
    return out;
}

/// Corner frequencies, the ω of every crossover and crossing, 1/T of a delay.
std::vector<double> feature_frequencies(const frequency_system& s) {
    std::vector<double> out;
    auto add = [&](double w) {
        if (std::isfinite(w) && w > 0) out.push_back(w);
    };
    if (s.phase)
        for (const auto& t : s.phase->terms)
            if (t.kind == frequency::phase_term::real_root ||
                t.kind == frequency::phase_term::complex_pair ||
                t.kind == frequency::phase_term::axis_pair)
                add(std::abs(t.approx));
    if (s.loop && s.loop->delay_value > 0) add(1 / s.loop->delay_value);
    if (s.margins) {
        for (const auto& x : s.margins->phase_crossovers) add(x.omega.value);
        for (const auto& x : s.margins->positive_crossings) add(x.omega.value);
        for (const auto& x : s.margins->gain_crossovers) add(x.omega.value);
    }
    if (s.nyquist)
        for (const auto& x : s.nyquist->crossings) add(x.omega.value);
    return out;
}

// --- adaptive sampling ---------------------------------------------------------------------

class sampler {
public:
    explicit sampler(const frequency_system& s) : s_(s), ev_(*s.loop) {}

    frequency_sample at(double w) const {
        frequency_sample p;
        p.omega = w;
        p.value = ev_(w);
        p.db = to_db(p.value);
        p.phase_deg = s_.phase ? s_.phase->degrees(w) : std::arg(p.value) * 180 / M_PI;
        return p;
    }

    // [a, b] at about 30 samples a decade, each interval refined where the curve bends
    void run(double a, double b, std::vector<frequency_sample>& out) {
        int n = std::max(4, static_cast<int>(std::ceil(30 * std::log10(b / a))));
        frequency_sample prev = at(a);
        out.push_back(prev);
        for (int k = 1; k <= n; ++k) {
            double w = a * std::pow(b / a, static_cast<double>(k) / n);
            frequency_sample next = at(w);
            refine(prev, next, 0, out);
            out.push_back(next);
            prev = next;
        }
    }

private:
    static bool bends(const frequency_sample& a, const frequency_sample& m,
                      const frequency_sample& b) {
        if (!std::isfinite(a.db) || !std::isfinite(b.db) || !std::isfinite(m.db)) return false;
        if (std::abs(b.db - a.db) > 1 || std::abs(b.phase_deg - a.phase_deg) > 3) return true;
        return std::abs(m.db - (a.db + b.db) / 2) > 0.05 ||
               std::abs(m.phase_deg - (a.phase_deg + b.phase_deg) / 2) > 0.3;
    }

    void refine(const frequency_sample& a, const frequency_sample& b, int depth,
                std::vector<frequency_sample>& out) {
        if (depth >= 16 || budget_ <= 0) return;
        --budget_;
        frequency_sample m = at(std::sqrt(a.omega * b.omega));
        if (bends(a, m, b)) {
            refine(a, m, depth + 1, out);
            out.push_back(m);
            refine(m, b, depth + 1, out);
        } else {
            out.push_back(m);
        }
    }

    const frequency_system& s_;
    frequency::evaluator ev_;
    int budget_ = 30000;
};

frequency_sample break_sample() {
    frequency_sample p;
    p.omega = nan;
    p.value = {nan, nan};
    p.db = p.phase_deg = nan;
    return p;
}

bool is_break(const frequency_sample& p) {
    return !std::isfinite(p.omega);
}

// Relative distance kept from a pole or zero on the axis (the curve goes to infinity there).
const double axis_gap = 1e-4;

// --- helpers of the figures ----------------------------------------------------------------

/// An algebraic value for the JSON: its exact form, else its 30 digits.
std::string omega_text(const frequency::algebraic_value& v) {
    if (v.has_exact) return core::to_text(v.exact);
    return v.digits.empty() ? core::to_text(v.best()) : v.digits;
}

/// The same for a fact: the exact form only (the fact's value carries the number).
std::string exact_text(const frequency::algebraic_value& v) {
    return v.has_exact ? core::to_text(v.exact) : std::string();
}

/// The phase crossover that sets the governing gain margin (null when none does).
const frequency::phase_crossover* governing_crossover(const frequency::margins_result& m) {
    if (m.gain_margin_infinite) return nullptr;
    const frequency::phase_crossover* best = nullptr;
    for (const auto& x : m.phase_crossovers)
        if (!best || std::abs(x.gain_margin_value - m.gain_margin_value) <
                         std::abs(best->gain_margin_value - m.gain_margin_value))
            best = &x;
    return best;
}

void add_margin_facts(system_facts& sf, const frequency::margins_result& m) {
    if (m.gain_margin_infinite) {
        sf.facts.push_back({"gain_margin", "oo", std::nullopt});
        if (!m.gain_margin_reason.empty())
            sf.facts.push_back({"gain_margin_reason", m.gain_margin_reason, std::nullopt});
    } else {
        sf.facts.push_back({"gain_margin", core::to_text(m.gain_margin), m.gain_margin_value});
        sf.facts.push_back({"gain_margin_db", "", m.gain_margin_db});
        if (const auto* x = governing_crossover(m))
            sf.facts.push_back({"phase_crossover", exact_text(x->omega), x->omega.value});
    }
    if (m.phase_margin_infinite) {
        sf.facts.push_back({"phase_margin", "oo", std::nullopt});
        if (!m.phase_margin_reason.empty())
            sf.facts.push_back({"phase_margin_reason", m.phase_margin_reason, std::nullopt});
    } else {
        sf.facts.push_back({"phase_margin", "", m.phase_margin});
        std::string w;
        for (const auto& x : m.gain_crossovers)
            if (std::abs(x.omega.value - m.phase_margin_omega) <=
                1e-12 * std::max(1.0, m.phase_margin_omega))
                w = exact_text(x.omega);
        sf.facts.push_back({"gain_crossover", w, m.phase_margin_omega});
        sf.facts.push_back({"delay_margin", "", m.delay_margin});
    }
    if (m.stable) sf.facts.push_back({"stable", *m.stable ? "true" : "false", std::nullopt});
}

void add_nyquist_facts(system_facts& sf, const frequency::nyquist_result& n) {
    sf.facts.push_back({"P", "", static_cast<double>(n.P)});
    if (n.N) sf.facts.push_back({"N", "", static_cast<double>(*n.N)});
    if (n.Z) sf.facts.push_back({"Z", "", static_cast<double>(*n.Z)});
    if (n.through_minus_one)
        sf.facts.push_back({"through_minus_one", "the curve passes through -1", n.through_omega});
    sf.facts.push_back({"routh_agrees", n.routh_agrees ? "true" : "false", std::nullopt});
}

system_facts facts_of(const frequency_system& s) {
    system_facts sf;
    sf.label = s.label;
    sf.expression = s.expression;
    if (s.margins) add_margin_facts(sf, *s.margins);
    if (s.nyquist) add_nyquist_facts(sf, *s.nyquist);
    return sf;
}

data_table table_of(const frequency_system& s, const std::vector<frequency_sample>& pts) {
    data_table t;
    t.label = s.label;
    t.columns = {"omega", "re", "im", "db", "phase_deg"};
    for (const auto& p : pts)
        if (!is_break(p))
            t.rows.push_back({p.omega, p.value.real(), p.value.imag(), p.db, p.phase_deg});
    return t;
}

bool near_axis_point(double w, const std::vector<axis_point>& ap) {
    for (const auto& a : ap)
        if (a.omega > 0 && std::abs(w - a.omega) < 0.02 * a.omega) return true;
    return false;
}

/// The dB range drawn: the samples away from the axis poles, at multiples of 20 dB, with
/// 0 dB in it.
void db_range(const std::vector<std::vector<frequency_sample>>& all,
              const std::vector<std::vector<axis_point>>& aps, double& lo, double& hi) {
    lo = 0;
    hi = 0;
    for (size_t i = 0; i < all.size(); ++i)
        for (const auto& p : all[i])
            if (!is_break(p) && std::isfinite(p.db) && !near_axis_point(p.omega, aps[i])) {
                lo = std::min(lo, p.db);
                hi = std::max(hi, p.db);
            }
    lo = std::max(lo, hi - 300);
    lo = std::floor((lo - 1) / 20) * 20;
    hi = std::ceil((hi + 1) / 20) * 20;
}

/// The phase range (degrees) at multiples of 45°, with −180° in it when the phase comes
/// within 90° of it or a phase margin is measured from it.
void phase_range(const std::vector<std::vector<frequency_sample>>& all,
                 const std::vector<frequency_system>& systems, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const auto& pts : all)
        for (const auto& p : pts)
            if (!is_break(p) && std::isfinite(p.phase_deg)) {
                lo = std::min(lo, p.phase_deg);
                hi = std::max(hi, p.phase_deg);
            }
    if (!std::isfinite(lo)) lo = -180, hi = 0;
    double data_lo = lo, data_hi = hi;
    if (lo < -90 && lo > -180) lo = -180;
    if (hi > -270 - 1e-9 && hi < -180) hi = -180;
    for (const auto& s : systems)
        if (s.margins)
            for (const auto& g : s.margins->gain_crossovers) {
                double ref = g.phase_deg - g.phase_margin;
                lo = std::min(lo, ref);
                hi = std::max(hi, ref);
            }
    lo = std::floor((lo + 1e-6) / 45) * 45;
    hi = std::ceil((hi - 1e-6) / 45) * 45;
    // a stretch of constant phase on an edge (1/s^3 at -270°, a pair on the axis) is drawn
    // inside the frame, not on it
    if (std::abs(data_lo - lo) < 0.05) lo -= 45;
    if (std::abs(data_hi - hi) < 0.05) hi += 45;
    if (hi - lo < 90) hi = lo + 90;
}

double angle_step(double span) {
    return span <= 400 ? 45 : span <= 800 ? 90 : span <= 1600 ? 180 : 0;
}

/// The lines at −180° + k·360° inside [lo, hi] (horizontal, or vertical for Nichols).
void add_critical_phase_lines(svg::chart& c, double lo, double hi, bool vertical) {
    std::vector<double> at;
    for (double k = std::ceil((lo + 180) / 360 - 1e-9); - 180 + 360 * k <= hi + 1e-9; k += 1)
        at.push_back(-180 + 360 * k);
    if (at.size() > 3) at = {-180}; // a delay's phase: the one line of the first crossing
    for (double v : at) {
        if (v < lo - 1e-9 || v > hi + 1e-9) continue;
        svg::line l;
        l.a = vertical ? svg::point{v, 0} : svg::point{1, v};
        l.b = vertical ? svg::point{v, 1} : svg::point{10, v};
        l.infinite = true;
        l.color = "#888";
        l.dash = "5 4";
        l.info.role = "guide";
        l.info.name = short_number(v) + " deg";
        c.lines.push_back(l);
    }
}

svg::line zero_db_line(bool nichols) {
    svg::line l;
    l.a = nichols ? svg::point{-180, 0} : svg::point{1, 0};
    l.b = nichols ? svg::point{0, 0} : svg::point{10, 0};
    l.infinite = true;
    l.color = "#888";
    l.dash = "5 4";
    l.info.role = "guide";
    l.info.name = "0 dB";
    return l;
}

/// A curve of (x, y) pairs from the samples, with breaks, clipped to the box (x in log10
/// for a logarithmic axis).
std::vector<svg::point> clipped(const std::vector<svg::point>& pts, const view_box& box,
                                bool log_x) {
    if (!log_x) return clip_polyline(pts, box);
    std::vector<svg::point> lp;
    for (auto p : pts) lp.push_back({std::isfinite(p.x) && p.x > 0 ? std::log10(p.x) : nan, p.y});
    view_box lb{std::log10(box.xmin), std::log10(box.xmax), box.ymin, box.ymax};
    std::vector<svg::point> out = clip_polyline(lp, lb);
    for (auto& p : out)
        if (std::isfinite(p.x)) p.x = std::pow(10.0, p.x);
    return out;
}

svg::marker margin_marker(svg::point at, const std::string& label, const std::string& role,
                          const std::string& col) {
    svg::marker m;
    m.at = at;
    m.shape = svg::marker::dot;
    m.size = 5;
    m.color = col;
    m.label = label;
    m.info.role = role;
    return m;
}

svg::line vertical_guide(double x, double y0, double y1, const std::string& role) {
    svg::line l;
    l.a = {x, y0};
    l.b = {x, y1};
    l.color = margin_colour;
    l.dash = "3 3";
    l.width = 1.4;
    l.info.role = role;
    return l;
}

// The gain margins (magnitude panel) and phase margins (phase panel) of one system.
void mark_bode_margins(svg::chart& mag, svg::chart& ph, const frequency_system& s,
                       const std::string& col, bool single) {
    const auto& m = *s.margins;
    sampler at(s);
    std::string mc = single ? std::string(margin_colour) : col;
    for (const auto& x : m.phase_crossovers) {
        double w = x.omega.value;
        if (!(w > 0)) continue; // ω = 0 is not on a logarithmic axis
        frequency_sample p = at.at(w);
        svg::line g = vertical_guide(w, p.db, 0, "gain_margin_guide");
        g.color = mc;
        mag.lines.push_back(g);
        svg::marker mk = margin_marker({w, p.db},
                                       "GM = " + short_number(x.gain_margin_db) +
                                           " dB (ω_{pc} = " + short_number(w) + ")",
                                       "gain_margin", mc);
        mk.info.name = "GM";
        mk.info.values = {{"omega", w}, {"db", x.gain_margin_db}, {"ratio", x.gain_margin_value}};
        mk.info.exact = {{"omega", omega_text(x.omega)},
                         {"gain_margin", core::to_text(x.gain_margin)}};
        mag.markers.push_back(mk);
        svg::marker pc = margin_marker({w, p.phase_deg}, "", "phase_crossover", mc);
        pc.size = 4;
        pc.info.values = {{"omega", w}, {"phase_deg", p.phase_deg}};
        ph.markers.push_back(pc);
    }
    for (const auto& x : m.gain_crossovers) {
        double w = x.omega.value;
        if (!(w > 0)) continue;
        double ref = x.phase_deg - x.phase_margin;
        svg::line g = vertical_guide(w, ref, x.phase_deg, "phase_margin_guide");
        g.color = mc;
        ph.lines.push_back(g);
        svg::marker mk = margin_marker({w, x.phase_deg},
                                       "PM = " + short_number(x.phase_margin) +
                                           "° (ω_{gc} = " + short_number(w) + ")",
                                       "phase_margin", mc);
        mk.info.name = "PM";
        mk.info.values = {{"omega", w},
                          {"phase_deg", x.phase_deg},
                          {"phase_margin", x.phase_margin},
                          {"delay_margin", x.delay_margin}};
        mk.info.exact = {{"omega", omega_text(x.omega)}};
        ph.markers.push_back(mk);
        svg::marker gc = margin_marker({w, 0}, "", "gain_crossover", mc);
        gc.size = 4;
        gc.info.values = {{"omega", w}};
        mag.markers.push_back(gc);
    }
}

// The straight-line asymptote as one dashed line over the drawn range (a phase asymptote
// shifted by the multiple of 360° that puts it on the continuous phase).
void add_asymptote(svg::chart& c, const std::vector<asymptote_piece>& pieces,
                   const std::string& role, const std::string& col, const frequency_system& s,
                   double lo, double hi, bool legend, const view_box& box,
                   const frequency::phase_function* phase) {
    if (pieces.empty()) return;
    double a = lo / 10, b = hi * 10, shift = 0;
    std::vector<svg::point> pts;
    for (const auto& p : pieces) {
        double w0 = std::max(p.omega0, a), w1 = std::min(p.omega1, b);
        if (!(w1 >= w0)) continue;
        if (phase && pts.empty()) {
            double w = std::max(w0, lo);
            shift = 360 * std::round((phase->degrees(w) - p.at(w)) / 360);
        }
        svg::point p0{w0, p.at(w0) + shift}, p1{w1, p.at(w1) + shift};
        // the pieces meet end to end: each joint once (a repeated point draws a stray cap)
        if (pts.empty() || std::abs(pts.back().x - p0.x) > 1e-12 * p0.x ||
            std::abs(pts.back().y - p0.y) > 1e-9)
            pts.push_back(p0);
        pts.push_back(p1);
    }
    svg::curve cu;
    cu.pts = clipped(pts, box, true);
    cu.color = col;
    cu.width = 1.3;
    cu.dash = "6 4";
    cu.info.role = role;
    cu.info.name = s.label;
    if (legend) cu.label = "asymptotes";
    c.curves.push_back(cu);
}

std::vector<frequency_sample> sample_between(const frequency_system& s, double lo, double hi) {
    std::vector<frequency_sample> out;
    sampler sm(s);
    double a = lo;
    for (const auto& p : axis_points(s)) {
        if (!(p.omega > lo && p.omega < hi)) continue;
        double b = p.omega * (1 - axis_gap);
        if (b > a) sm.run(a, b, out);
        out.push_back(break_sample());
        a = p.omega * (1 + axis_gap);
    }
    if (hi > a) sm.run(a, hi, out);
    return out;
}

svg::chart frequency_chart(const frequency_plot_options& opt, const std::string& title) {
    svg::chart c;
    c.title = opt.title.empty() ? title : opt.title;
    c.markup = true;
    c.place_labels = true;
    c.legend = svg::legend_place::automatic;
    return c;
}

} // namespace

std::vector<frequency_sample> sample_loop(const frequency_system& s, double lo, double hi) {
    return sample_between(s, lo, hi);
}

void frequency_range(const std::vector<frequency_system>& systems,
                     const frequency_plot_options& opt, double& lo, double& hi) {
    std::vector<double> w;
    for (const auto& s : systems) {
        auto f = feature_frequencies(s);
        w.insert(w.end(), f.begin(), f.end());
    }
    double wmin = w.empty() ? 1 : *std::min_element(w.begin(), w.end());
    double wmax = w.empty() ? 1 : *std::max_element(w.begin(), w.end());
    lo = std::pow(10.0, std::floor(std::log10(wmin) - 1.5));
    hi = std::pow(10.0, std::ceil(std::log10(wmax) + 1.5));
    if (opt.omega_min > 0) lo = opt.omega_min;
    if (opt.omega_max > 0) hi = opt.omega_max;
    if (!(hi > lo)) hi = lo * 1000;
}

figure bode_figure(const std::vector<frequency_system>& systems,
                   const frequency_plot_options& opt) {
    figure fig;
    fig.kind = "bode";
    double lo, hi;
    frequency_range(systems, opt, lo, hi);
    svg::chart mag = frequency_chart(opt, "Bode diagram");
    mag.panel = "magnitude";
    mag.height = 300;
    mag.x_log = true;
    mag.x_tick_labels = false;
    mag.ylabel = "|G(jω)|  (dB)";
    svg::chart ph = frequency_chart(opt, "");
    ph.title.clear();
    ph.panel = "phase";
    ph.height = 290;
    ph.x_log = true;
    ph.xlabel = "ω  (rad/s)";
    ph.ylabel = "∠G(jω)  (°)";
    mag.xmin = ph.xmin = lo;
    mag.xmax = ph.xmax = hi;

    std::vector<std::vector<frequency_sample>> all;
    std::vector<std::vector<axis_point>> aps;
    for (const auto& s : systems) {
        all.push_back(sample_between(s, lo, hi));
        aps.push_back(axis_points(s));
    }
    db_range(all, aps, mag.ymin, mag.ymax);
    phase_range(all, systems, ph.ymin, ph.ymax);
    mag.y_step = mag.ymax - mag.ymin <= 160 ? 20 : mag.ymax - mag.ymin <= 400 ? 40 : 0;
    ph.y_step = angle_step(ph.ymax - ph.ymin);
    mag.lines.push_back(zero_db_line(false));
    add_critical_phase_lines(ph, ph.ymin, ph.ymax, false);
    view_box mbox{lo, hi, mag.ymin, mag.ymax}, pbox{lo, hi, ph.ymin, ph.ymax};
    mbox = {lo, hi, mbox.ymin - 0.02 * mbox.height(), mbox.ymax + 0.02 * mbox.height()};

    bool single = systems.size() == 1;
    for (size_t i = 0; i < systems.size(); ++i) {
        const auto& s = systems[i];
        std::string col = colour_of(i, systems.size());
        std::vector<svg::point> mp, pp;
        for (const auto& p : all[i]) {
            mp.push_back(is_break(p) ? gap() : svg::point{p.omega, p.db});
            pp.push_back(is_break(p) ? gap() : svg::point{p.omega, p.phase_deg});
        }
        svg::curve cm;
        cm.pts = clipped(mp, mbox, true);
        cm.color = col;
        cm.label = single ? "" : s.label;
        cm.info.role = "magnitude";
        cm.info.name = s.label;
        mag.curves.push_back(cm);
        svg::curve cp;
        cp.pts = pp;
        cp.color = col;
        cp.info.role = "phase";
        cp.info.name = s.label;
        ph.curves.push_back(cp);
        if (opt.asymptotes) {
            add_asymptote(mag, s.magnitude_asymptotes, "magnitude_asymptote", col, s, lo, hi,
                          single, mbox, nullptr);
            add_asymptote(ph, s.phase_asymptotes, "phase_asymptote", col, s, lo, hi, false, pbox,
                          s.phase);
        }
        if (opt.margins && s.margins) mark_bode_margins(mag, ph, s, col, single);
        fig.systems.push_back(facts_of(s));
        fig.tables.push_back(table_of(s, all[i]));
        for (const auto& n : s.notes) fig.notes.push_back(n);
    }
    fig.chart = mag;
    fig.below.push_back(ph);
    return fig;
}

namespace {

// The parts of a polyline inside the disc |z| <= r (NaN points between the parts).
std::vector<svg::point> clip_disc(const std::vector<svg::point>& pts, double r) {
    std::vector<svg::point> out;
    auto inside = [&](svg::point p) { return std::hypot(p.x, p.y) <= r; };
    // where the segment a -> b meets the circle (t in [0, 1])
    auto meet = [&](svg::point a, svg::point b, bool entering) {
        double dx = b.x - a.x, dy = b.y - a.y;
        double A = dx * dx + dy * dy, B = 2 * (a.x * dx + a.y * dy),
               C = a.x * a.x + a.y * a.y - r * r;
        double d = std::sqrt(std::max(0.0, B * B - 4 * A * C));
        double t = entering ? (-B - d) / (2 * A) : (-B + d) / (2 * A);
        t = std::min(1.0, std::max(0.0, t));
        return svg::point{a.x + t * dx, a.y + t * dy};
    };
    bool open = false;
    for (size_t i = 0; i < pts.size(); ++i) {
        svg::point p = pts[i];
        bool ok = std::isfinite(p.x) && std::isfinite(p.y);
        bool prev_ok = i > 0 && std::isfinite(pts[i - 1].x) && std::isfinite(pts[i - 1].y);
        if (!ok) {
            if (open) out.push_back(gap());
            open = false;
            continue;
        }
        if (inside(p)) {
            if (!open) {
                if (!out.empty()) out.push_back(gap());
                if (prev_ok && !inside(pts[i - 1])) out.push_back(meet(pts[i - 1], p, true));
            }
            out.push_back(p);
            open = true;
        } else if (open) {
            out.push_back(meet(pts[i - 1], p, false));
            out.push_back(gap());
            open = false;
        }
    }
    while (!out.empty() && !std::isfinite(out.back().x)) out.pop_back();
    return out;
}

double degrees_of(svg::point p) {
    return std::atan2(p.y, p.x) * 180 / M_PI;
}

// The arc of radius r from angle a (degrees) turning clockwise by `sweep` degrees.
std::vector<svg::point> clockwise_arc(double r, double a, double sweep) {
    std::vector<svg::point> out;
    int n = std::max(8, static_cast<int>(std::abs(sweep) / 2));
    for (int k = 0; k <= n; ++k) {
        double t = (a - sweep * k / n) * M_PI / 180;
        out.push_back({r * std::cos(t), r * std::sin(t)});
    }
    return out;
}

// Clockwise sweep from angle `from` to angle `to` closest to 180°·m.
double sweep_near(double from, double to, int m) {
    double target = 180.0 * m, d = from - to;
    return target + std::remainder(d - target, 360.0);
}

struct nyquist_view {
    double radius = 1; ///< the disc the curve is drawn in (the arcs at infinity on its edge)
    bool arcs = false;
};

nyquist_view view_of(const frequency_system& s, const std::vector<frequency_sample>& pts) {
    double f = 1;
    if (s.nyquist) {
        for (const auto& x : s.nyquist->crossings) f = std::max(f, std::abs(x.value.value));
        if (s.nyquist->crosses_at_infinity) f = std::max(f, std::abs(s.nyquist->value_at_infinity));
    }
    double most = 0;
    for (const auto& p : pts)
        if (!is_break(p) && std::isfinite(std::abs(p.value)))
            most = std::max(most, std::abs(p.value));
    nyquist_view v;
    for (const auto& a : axis_points(s))
        if (!a.zero) v.arcs = true;
    v.radius = v.arcs ? 2.5 * f : std::min(std::max(1.1 * f, 1.02 * most), 20 * f);
    return v;
}

/// An arc at infinity as drawn: the image of a stretch of the path outside the disc that
/// passes through infinity at poles on the axis, drawn on the disc's edge from where the
/// curve leaves the disc to where it comes back, turning as the whole stretch does.
struct infinity_arc {
    std::vector<svg::point> pts;
    double sweep = 0;     ///< clockwise, degrees
    bool mirrored = true; ///< false: the stretch through ω = 0 (its own mirror image)
    std::vector<std::pair<double, int>> poles; ///< ω0 >= 0 and multiplicity of each pole passed
};

struct nyquist_parts {
    std::vector<svg::point> positive; ///< ω > 0, clipped to the disc, breaks between the parts
    std::vector<infinity_arc> arcs;   ///< for ω > 0 (the mirror images are drawn from them)
};

double angle_change(svg::point a, svg::point b) {
    return std::remainder(degrees_of(b) - degrees_of(a), 360.0);
}

// Walks the path for ω > 0 (pieces between the poles on the axis), counting the angle it
// turns through outside the disc of radius r: each pole passed turns it clockwise by about
// 180°·m (from the samples just before to just after), the samples outside add their own
// turning. A stretch outside that began at ω = 0 (a pole at the origin, or L(0) outside the
// disc) is symmetric: the mirror image before ω = 0 turns as much.
class arc_walk {
public:
    arc_walk(double r, nyquist_parts& out) : r_(r), out_(out) {}

    void start(svg::point first, const axis_point* origin) {
        if (inside(first) && !origin) return;
        running_ = true;
        symmetric_ = true;
        turned_ = 0;
        poles_.clear();
        prev_ = first;
        // from the mirror image's last sample (the conjugate) to the first
        svg::point conj{first.x, -first.y};
        if (origin) {
            turned_ = -sweep_near(degrees_of(conj), degrees_of(first), origin->multiplicity) / 2;
            poles_.push_back({0, origin->multiplicity});
        } else {
            turned_ = angle_change(conj, first) / 2;
        }
        if (inside(first)) finish(first); // the samples near ω = 0 inside (a very large disc)
    }

    void step(svg::point a, svg::point b) { // consecutive samples of one piece
        bool ia = inside(a), ib = inside(b);
        if (running_) {
            if (ib) {
                svg::point entry = meet(a, b, true);
                turned_ += angle_change(prev_, entry);
                finish(entry);
            } else {
                turned_ += angle_change(prev_, b);
                prev_ = b;
            }
        } else if (ia && !ib) {
            exit_ = meet(a, b, false);
            running_ = true;
            symmetric_ = false;
            turned_ = angle_change(exit_, b);
            poles_.clear();
            prev_ = b;
        }
    }

    void pole(svg::point before, svg::point after, const axis_point& p) {
        if (!running_) { // the samples beside the pole are inside (a very large disc)
            exit_ = before;
            running_ = true;
            symmetric_ = false;
            turned_ = 0;
            poles_.clear();
        } else {
            turned_ += angle_change(prev_, before);
        }
        turned_ -= sweep_near(degrees_of(before), degrees_of(after), p.multiplicity);
        poles_.push_back({p.omega, p.multiplicity});
        prev_ = after;
        if (inside(after)) finish(after);
    }

private:
    bool inside(svg::point p) const { return std::hypot(p.x, p.y) <= r_; }

    // where the segment a -> b meets the circle (entering: the first meeting)
    svg::point meet(svg::point a, svg::point b, bool entering) const {
        double dx = b.x - a.x, dy = b.y - a.y;
        double A = dx * dx + dy * dy, B = 2 * (a.x * dx + a.y * dy),
               C = a.x * a.x + a.y * a.y - r_ * r_;
        double d = std::sqrt(std::max(0.0, B * B - 4 * A * C));
        double t = entering ? (-B - d) / (2 * A) : (-B + d) / (2 * A);
        t = std::min(1.0, std::max(0.0, t));
        return {a.x + t * dx, a.y + t * dy};
    }

    void finish(svg::point entry) {
        running_ = false;
        if (poles_.empty()) return; // a finite excursion out of the disc: left as a gap
        infinity_arc arc;
        arc.poles = poles_;
        arc.mirrored = !symmetric_;
        // counter-clockwise turning of the stretch; the arc turns clockwise by its negative
        double total = symmetric_ ? 2 * turned_ : turned_;
        arc.sweep = -total;
        double from = symmetric_ ? -degrees_of(entry) : degrees_of(exit_);
        arc.pts = clockwise_arc(r_, from, arc.sweep);
        out_.arcs.push_back(arc);
    }

    double r_;
    nyquist_parts& out_;
    bool running_ = false, symmetric_ = false;
    double turned_ = 0;
    svg::point prev_{}, exit_{};
    std::vector<std::pair<double, int>> poles_;
};

// The clipped curve for ω > 0 and the arcs at infinity joining its parts.
nyquist_parts nyquist_curve(const frequency_system& s, const std::vector<frequency_sample>& pts,
                            double r) {
    nyquist_parts out;
    std::vector<std::vector<svg::point>> pieces(1);
    for (const auto& p : pts) {
        if (is_break(p)) {
            pieces.emplace_back();
            continue;
        }
        pieces.back().push_back({p.value.real(), p.value.imag()});
    }
    for (size_t k = 0; k < pieces.size(); ++k) {
        std::vector<svg::point> c = clip_disc(pieces[k], r);
        if (!out.positive.empty() && !c.empty()) out.positive.push_back(gap());
        out.positive.insert(out.positive.end(), c.begin(), c.end());
    }
    // the poles between the pieces, in the order sample_between broke the samples
    std::vector<axis_point> ap = axis_points(s);
    const axis_point* origin = nullptr;
    std::vector<const axis_point*> between;
    for (const auto& a : ap) {
        if (a.omega == 0) {
            if (!a.zero) origin = &a;
        } else if (a.omega > pts.front().omega && a.omega < pts.back().omega) {
            between.push_back(&a);
        }
    }
    arc_walk walk(r, out);
    bool started = false;
    for (size_t k = 0; k < pieces.size(); ++k) {
        const auto& pc = pieces[k];
        if (pc.empty()) continue;
        if (!started) {
            walk.start(pc.front(), origin);
            started = true;
        } else if (k - 1 < between.size() && !between[k - 1]->zero && !pieces[k - 1].empty()) {
            walk.pole(pieces[k - 1].back(), pc.front(), *between[k - 1]);
        }
        for (size_t i = 0; i + 1 < pc.size(); ++i) walk.step(pc[i], pc[i + 1]);
    }
    return out;
}

// The crossings of the real axis inside the disc drawn, marked with their values; those
// outside it listed in a note.
void add_crossing_markers(svg::chart& c, const frequency::nyquist_result& n, double radius,
                          const std::string& col, std::vector<std::string>& notes) {
    std::string outside;
    for (const auto& x : n.crossings) {
        if (std::abs(x.value.value) > radius * (1 + 1e-9)) {
            outside += (outside.empty() ? "" : ", ") + short_number(x.value.value) +
                       " (ω = " + short_number(x.omega.value) + ")";
            continue;
        }
        svg::marker m;
        m.at = {x.value.value, 0};
        m.shape = svg::marker::diamond;
        m.size = 4.5;
        m.color = col;
        m.label = short_number(x.value.value) +
                  (x.omega.value == 0 ? " (ω = 0)" : " (ω = " + short_number(x.omega.value) + ")");
        m.info.role = "real_axis_crossing";
        m.info.values = {{"omega", x.omega.value},
                         {"value", x.value.value},
                         {"direction", static_cast<double>(x.direction)}};
        m.info.exact = {{"omega", omega_text(x.omega)}, {"value", omega_text(x.value)}};
        c.markers.push_back(m);
    }
    if (n.crosses_at_infinity) {
        svg::marker m;
        m.at = {n.value_at_infinity, 0};
        m.shape = svg::marker::diamond;
        m.size = 4.5;
        m.color = col;
        m.label = short_number(n.value_at_infinity) + " (ω = ∞)";
        m.info.role = "real_axis_crossing";
        m.info.name = "infinity";
        m.info.values = {{"value", n.value_at_infinity}};
        if (std::abs(n.value_at_infinity) <= radius * (1 + 1e-9)) c.markers.push_back(m);
    }
    if (!outside.empty())
        notes.push_back("real-axis crossings outside the drawn disc (radius " +
                        short_number(radius) + "): " + outside);
}

} // namespace

namespace {

// The curve for ω > 0 and its mirror image for ω < 0 (conjugate, traversed from ω = −∞).
void add_nyquist_curves(svg::chart& c, const frequency_system& s, const nyquist_parts& parts,
                        const std::string& col, bool single) {
    svg::curve pos;
    pos.pts = parts.positive;
    pos.color = col;
    pos.label = single ? "ω > 0" : s.label;
    pos.arrows_at = {0.25, 0.6};
    pos.info.role = "nyquist";
    pos.info.name = s.label;
    svg::curve neg;
    for (auto it = parts.positive.rbegin(); it != parts.positive.rend(); ++it)
        neg.pts.push_back({it->x, -it->y});
    neg.color = col;
    neg.width = 1.4;
    neg.dash = "6 4";
    neg.label = single ? "ω < 0" : "";
    neg.arrows_at = {0.4, 0.75};
    neg.info.role = "nyquist_mirror";
    neg.info.name = s.label;
    c.curves.push_back(pos);
    c.curves.push_back(neg);
}

svg::curve arc_curve(const std::vector<svg::point>& pts, double omega, int multiplicity,
                     double radius, const std::string& col) {
    svg::curve cu;
    cu.pts = pts;
    cu.color = col;
    cu.width = 1.4;
    cu.dash = "2 3";
    cu.arrows_at = {0.5};
    cu.info.role = "indentation_arc";
    cu.info.name = short_number(omega);
    cu.info.values = {{"omega", omega},
                      {"multiplicity", static_cast<double>(multiplicity)},
                      {"radius", radius},
                      {"sweep_deg", 180.0 * multiplicity}};
    return cu;
}

// What an arc stands for, written inside it off the real axis (where the crossings are).
svg::text_note arc_note(const std::vector<svg::point>& arc, const std::string& poles, double radius,
                        const std::string& col) {
    svg::point mid = arc[arc.size() * 3 / 8];
    if (std::abs(mid.y) < 0.25 * radius) mid = arc[arc.size() * 5 / 8];
    svg::text_note note;
    note.at = {0.9 * mid.x, 0.9 * mid.y};
    note.text = "arc at ∞ (s = " + poles + ")";
    note.anchor = mid.x < -0.3 * radius ? "start" : mid.x > 0.3 * radius ? "end" : "middle";
    note.color = col;
    note.size = 10;
    note.info.role = "indentation_note";
    return note;
}

std::string poles_text(const std::vector<std::pair<double, int>>& poles) {
    std::string t;
    for (const auto& [w0, m] : poles)
        t += (t.empty() ? "" : ", ") + (w0 == 0 ? std::string("0") : "±" + short_number(w0) + "j") +
             (m > 1 ? " ×" + std::to_string(m) : "");
    return t;
}

// The arcs at infinity of one system (with their mirror images for ω < 0), a note for each
// not noted yet (a family shares its poles).
void add_arcs(svg::chart& c, const nyquist_parts& parts, const frequency::nyquist_result* n,
              double radius, const std::string& col, std::vector<std::string>& noted) {
    for (const auto& arc : parts.arcs) {
        double w0 = arc.poles.front().first;
        int mult = arc.poles.front().second;
        svg::curve cu = arc_curve(arc.pts, w0, mult, radius, col);
        cu.info.values.push_back({"turn_deg", arc.sweep});
        // the engine's indentation: the arc's angles at infinity and its crossings of the
        // negative real axis (the drawn arc joins the curve where it leaves the disc)
        if (n && arc.poles.size() == 1)
            for (const auto& ind : n->indentations)
                if (std::abs(ind.omega.value - w0) <= 1e-9 * std::max(1.0, w0)) {
                    cu.info.values.push_back({"start_deg", ind.start_deg});
                    cu.info.values.push_back({"end_deg", ind.end_deg});
                    cu.info.values.push_back(
                        {"encirclements", static_cast<double>(ind.encirclements)});
                }
        c.curves.push_back(cu);
        if (arc.mirrored) {
            std::vector<svg::point> m;
            for (auto it = arc.pts.rbegin(); it != arc.pts.rend(); ++it)
                m.push_back({it->x, -it->y});
            svg::curve mc = arc_curve(m, -w0, mult, radius, col);
            mc.info.values.push_back({"turn_deg", arc.sweep});
            c.curves.push_back(mc);
        }
        std::string what = poles_text(arc.poles);
        if (std::find(noted.begin(), noted.end(), what) != noted.end()) continue;
        noted.push_back(what);
        c.notes.push_back(arc_note(arc.pts, what, radius, col));
    }
}

void add_unit_circle_and_critical_point(svg::chart& c) {
    // the real axis as a guide (drawn over the chart's axis): labels keep off it
    svg::line axis;
    axis.a = {0, 0};
    axis.b = {1, 0};
    axis.infinite = true;
    axis.color = "#555";
    axis.dash.clear();
    axis.width = 1;
    axis.info.role = "real_axis";
    c.lines.push_back(axis);
    svg::curve unit;
    unit.pts = clockwise_arc(1, 0, -360);
    unit.color = "#999";
    unit.width = 1;
    unit.dash = "3 3";
    unit.info.role = "unit_circle";
    c.curves.insert(c.curves.begin(), unit);
    svg::marker m1;
    m1.at = {-1, 0};
    m1.shape = svg::marker::cross;
    m1.size = 5;
    m1.color = margin_colour;
    m1.label = "−1";
    m1.info.role = "critical_point";
    c.markers.insert(c.markers.begin(), m1);
}

// The drawn box: every drawn point and its mirror image, the unit circle, a margin.
void fit_box(svg::chart& c, const std::vector<nyquist_parts>& all) {
    view_box box{-1, 1, -1, 1};
    auto take = [&](svg::point p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        box.xmin = std::min(box.xmin, p.x);
        box.xmax = std::max(box.xmax, p.x);
        box.ymin = std::min({box.ymin, p.y, -p.y});
        box.ymax = std::max({box.ymax, p.y, -p.y});
    };
    for (const auto& parts : all) {
        for (auto p : parts.positive) take(p);
        for (const auto& a : parts.arcs)
            for (auto p : a.pts) take(p);
    }
    box = box.grown(0.06);
    c.xmin = box.xmin;
    c.xmax = box.xmax;
    c.ymin = box.ymin;
    c.ymax = box.ymax;
}

} // namespace

figure nyquist_figure(const std::vector<frequency_system>& systems,
                      const frequency_plot_options& opt) {
    figure fig;
    fig.kind = "nyquist";
    double lo, hi;
    frequency_range(systems, opt, lo, hi);
    if (opt.omega_min <= 0) lo /= 100; // towards ω = 0 and ω = ∞: the curve's ends
    svg::chart c = frequency_chart(opt, "Nyquist diagram");
    c.xlabel = "Re G(jω)";
    c.ylabel = "Im G(jω)";
    c.equal_aspect = true;
    c.height = 560;
    // the samples, and one radius for every system (a family's arcs coincide)
    std::vector<std::vector<frequency_sample>> all;
    double radius = 1;
    bool arcs = false;
    for (const auto& s : systems) {
        double top = hi;
        if (opt.omega_max <= 0)
            top = s.loop->delay_value > 0 ? std::max(hi, 50 / s.loop->delay_value) : hi * 100;
        all.push_back(sample_between(s, lo, top));
        nyquist_view v = view_of(s, all.back());
        radius = std::max(radius, v.radius);
        arcs = arcs || v.arcs;
    }
    if (opt.radius > 0) radius = opt.radius;
    std::vector<nyquist_parts> drawn;
    std::vector<std::string> noted;
    for (size_t i = 0; i < systems.size(); ++i) {
        const auto& s = systems[i];
        std::string col = colour_of(i, systems.size());
        drawn.push_back(nyquist_curve(s, all[i], radius));
        add_nyquist_curves(c, s, drawn.back(), col, systems.size() == 1);
        add_arcs(c, drawn.back(), s.nyquist, radius, col, noted);
        if (s.nyquist) add_crossing_markers(c, *s.nyquist, radius, col, fig.notes);
        fig.systems.push_back(facts_of(s));
        fig.tables.push_back(table_of(s, all[i]));
        for (const auto& n : s.notes) fig.notes.push_back(n);
    }
    add_unit_circle_and_critical_point(c);
    fit_box(c, drawn);
    if (arcs)
        fig.notes.push_back("the arcs at infinity (the images of the small semicircles around the "
                            "poles on the jω axis) are drawn at radius " +
                            short_number(radius) + ", turning clockwise by 180° per multiplicity");
    fig.chart = c;
    return fig;
}

figure nichols_figure(const std::vector<frequency_system>& systems,
                      const frequency_plot_options& opt) {
    figure fig;
    fig.kind = "nichols";
    double lo, hi;
    frequency_range(systems, opt, lo, hi);
    svg::chart c = frequency_chart(opt, "Nichols chart");
    c.xlabel = "∠G(jω)  (°)";
    c.ylabel = "|G(jω)|  (dB)";
    c.height = 480;
    std::vector<std::vector<frequency_sample>> all;
    std::vector<std::vector<axis_point>> aps;
    for (const auto& s : systems) {
        all.push_back(sample_between(s, lo, hi));
        aps.push_back(axis_points(s));
    }
    db_range(all, aps, c.ymin, c.ymax);
    phase_range(all, systems, c.xmin, c.xmax);
    c.x_step = angle_step(c.xmax - c.xmin);
    c.y_step = c.ymax - c.ymin <= 160 ? 20 : c.ymax - c.ymin <= 400 ? 40 : 0;
    c.lines.push_back(zero_db_line(true));
    add_critical_phase_lines(c, c.xmin, c.xmax, true);
    view_box box{c.xmin, c.xmax, c.ymin, c.ymax};
    bool single = systems.size() == 1;
    for (size_t i = 0; i < systems.size(); ++i) {
        const auto& s = systems[i];
        std::string col = colour_of(i, systems.size());
        std::vector<svg::point> pts;
        for (const auto& p : all[i])
            pts.push_back(is_break(p) ? gap() : svg::point{p.phase_deg, p.db});
        svg::curve cu;
        cu.pts = clip_polyline(pts, box.grown(0.02));
        cu.color = col;
        cu.label = single ? "" : s.label;
        cu.arrows_at = {0.3, 0.7};
        cu.info.role = "nichols";
        cu.info.name = s.label;
        c.curves.push_back(cu);
        if (opt.margins && s.margins) {
            sampler at(s);
            std::string mc = single ? std::string(margin_colour) : col;
            for (const auto& x : s.margins->phase_crossovers) {
                if (!(x.omega.value > 0)) continue;
                frequency_sample p = at.at(x.omega.value);
                svg::marker mk = margin_marker({p.phase_deg, p.db},
                                               "GM = " + short_number(x.gain_margin_db) + " dB",
                                               "gain_margin", mc);
                mk.info.name = "GM";
                mk.info.values = {{"omega", x.omega.value}, {"db", x.gain_margin_db}};
                c.markers.push_back(mk);
            }
            for (const auto& x : s.margins->gain_crossovers) {
                svg::marker mk =
                    margin_marker({x.phase_deg, 0}, "PM = " + short_number(x.phase_margin) + "°",
                                  "phase_margin", mc);
                mk.info.name = "PM";
                mk.info.values = {{"omega", x.omega.value}, {"phase_margin", x.phase_margin}};
                c.markers.push_back(mk);
            }
        }
        fig.systems.push_back(facts_of(s));
        fig.tables.push_back(table_of(s, all[i]));
        for (const auto& n : s.notes) fig.notes.push_back(n);
    }
    for (double k = std::ceil((c.xmin + 180) / 360 - 1e-9); - 180 + 360 * k <= c.xmax + 1e-9;
         k += 1) {
        svg::marker m;
        m.at = {-180 + 360 * k, 0};
        m.shape = svg::marker::cross;
        m.size = 5;
        m.color = margin_colour;
        m.label = "(" + short_number(-180 + 360 * k) + "°, 0 dB)";
        m.info.role = "critical_point";
        c.markers.push_back(m);
    }
    fig.chart = c;
    return fig;
}

} // namespace sdomain::render::plot
