#include "render/plot_response.h"
#include "render/plot_util.h"

#include "core/print.h"

#include <algorithm>
#include <cmath>

namespace sdomain::render::plot {

namespace {

const char* const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                               "#e377c2", "#17becf", "#7f7f7f", "#bcbd22", "#393b79", "#637939"};

const char* ylabel_of(const std::string& input) {
    if (input == "impulse") return "c(t)  (impulse response)";
    if (input == "ramp") return "c(t)  (ramp response)";
    return "c(t)  (unit-step response)";
}

std::optional<double> mark_time(const response::specs_result& r, const std::string& name,
                                double& c) {
    for (const auto& m : r.marks)
        if (m.name == name) {
            c = m.c;
            return m.t;
        }
    return std::nullopt;
}

std::string formula_text(const response::spec_value& v) {
    return v.has_formula ? core::to_text(v.formula) : std::string();
}

// The dotted guide from a marked point down to the time axis.
svg::line guide(double t, double c, const std::string& name) {
    svg::line l;
    l.a = {t, 0};
    l.b = {t, c};
    l.color = "#777";
    l.dash = "2 3";
    l.width = 1;
    l.info.role = "guide";
    l.info.name = name;
    return l;
}

void add_spec_marks(svg::chart& ch, const response_system& s, const response::specs_result& r,
                    const std::string& col) {
    auto add = [&](const std::string& name, double t, double c, const std::string& label,
                   const response::spec_value* v, svg::marker::shape_t shape) {
        svg::marker m;
        m.at = {t, c};
        m.shape = shape;
        m.size = 4.5;
        m.color = col;
        m.label = label;
        m.info.role = "spec";
        m.info.name = name;
        m.info.values = {{"t", t}, {"c", c}};
        if (v && v->value) m.info.values.push_back({"value", *v->value});
        if (v && v->has_formula) m.info.exact.push_back({"formula", formula_text(*v)});
        ch.markers.push_back(m);
        ch.lines.push_back(guide(t, c, name));
    };
    double c = 0;
    if (auto t = mark_time(r, "td", c); t && r.td.value)
        add("td", *t, c, "t_{d} = " + short_number(*r.td.value), &r.td, svg::marker::diamond);
    if (r.tr.value) {
        bool full = r.tr_definition == "0-100%";
        double c90 = 0, c10 = 0;
        auto t_end = mark_time(r, full ? "t100" : "t90", c90);
        if (!full)
            if (auto t10 = mark_time(r, "t10", c10))
                add("t10", *t10, c10, "", nullptr, svg::marker::dot);
        if (t_end)
            add("tr", *t_end, c90,
                "t_{r} = " + short_number(*r.tr.value) + (full ? "" : " (10-90%)"), &r.tr,
                svg::marker::square);
    }
    if (auto t = mark_time(r, "tp", c); t && r.tp.value) {
        std::string mp = r.Mp.value ? ", M_{p} = " + short_number(100 * *r.Mp.value, 4) + "%" : "";
        add("tp", *t, c, "t_{p} = " + short_number(*r.tp.value) + mp, &r.tp, svg::marker::dot);
        if (r.Mp.value) {
            auto& m = ch.markers.back();
            m.info.values.push_back({"Mp", *r.Mp.value});
            if (r.Mp.has_formula) m.info.exact.push_back({"Mp_formula", formula_text(r.Mp)});
        }
    }
    if (auto t = mark_time(r, "tmax", c); t && r.Mp_max && r.t_max) {
        // a later peak overshoots more than the first: the largest one, labelled as such
        add("tmax", *t, c,
            "t_{max} = " + short_number(*r.t_max) +
                ", M_{p,max} = " + short_number(100 * *r.Mp_max, 4) + "%",
            nullptr, svg::marker::dot);
        auto& m = ch.markers.back();
        m.info.values.push_back({"value", *r.t_max});
        m.info.values.push_back({"Mp_max", *r.Mp_max});
    }
    if (auto t = mark_time(r, "ts", c); t && r.ts.value)
        add("ts", *t, c,
            "t_{s} = " + short_number(*r.ts.value) + " (" + std::to_string(r.band_percent) + "%)",
            &r.ts, svg::marker::circle);
    (void)s;
}

// The limits asked for (plot step --mp/--ts/...): Mp as the level c(oo)(1 + Mp), a time as a
// vertical line; green when the response meets it, red when not.
void add_spec_limits(svg::chart& ch, figure& fig, const response::specs_result& r,
                     const std::vector<spec_limit>& limits) {
    for (const spec_limit& l : limits) {
        svg::line g;
        g.infinite = true;
        bool level = l.name == "Mp";
        double y = r.final_value_number * (1 + l.limit);
        g.a = level ? svg::point{0, y} : svg::point{l.limit, 0};
        g.b = level ? svg::point{1, y} : svg::point{l.limit, 1};
        g.color = l.met ? "#2ca02c" : "#d62728";
        g.dash = "6 3";
        g.width = 1.3;
        std::string what = level ? "M_{p} ≤ " + short_number(100 * l.limit, 4) + "%"
                                 : "t_{" + l.name.substr(1) + "} ≤ " + short_number(l.limit);
        g.label = what + (l.met ? " (met)" : " (not met)");
        g.info.role = "spec_limit";
        g.info.name = l.name;
        g.info.values = {{"limit", l.limit}, {"met", l.met ? 1.0 : 0.0}};
        if (l.value) g.info.values.push_back({"measured", *l.value});
        ch.lines.push_back(g);
        fig.facts.push_back({l.name + "_spec", l.met ? "met" : "not met", l.limit});
    }
}

void add_facts(system_facts& sf, const response_system& s) {
    if (!s.specs) {
        if (s.final_value) sf.facts.push_back({"final_value", "", *s.final_value});
        if (!s.specs_note.empty()) sf.facts.push_back({"specs", s.specs_note, std::nullopt});
        return;
    }
    const auto& r = *s.specs;
    sf.facts.push_back({"final_value", core::to_text(r.final_value), r.final_value_number});
    auto put = [&](const char* key, const response::spec_value& v) {
        if (v.value || v.has_formula) sf.facts.push_back({key, formula_text(v), v.value});
    };
    put("td", r.td);
    put("tr", r.tr);
    put("tp", r.tp);
    put("Mp", r.Mp);
    put("ts", r.ts);
    if (r.Mp_max && r.t_max) {
        sf.facts.push_back({"Mp_max", "", *r.Mp_max});
        sf.facts.push_back({"t_max", "", *r.t_max});
    }
    if (!r.tr_definition.empty())
        sf.facts.push_back({"tr_definition", r.tr_definition, std::nullopt});
    sf.facts.push_back({"band_percent", "", static_cast<double>(r.band_percent)});
}

// The time axis: one system's own span (its specs' t_plot); a family's from its members,
// the same for step, impulse and ramp: the typical member's span (1.3 x the median), not
// the most lightly damped one's (zeta = 0.1 would stretch the picture to 80 s).
double time_span(const std::vector<response_system>& systems, double hint) {
    std::vector<double> spans;
    for (const auto& s : systems) {
        double sp = s.specs && s.specs->t_plot > 0 ? s.specs->t_plot : s.span;
        if (sp > 0 && std::isfinite(sp)) spans.push_back(sp);
    }
    if (spans.empty()) return hint > 0 ? hint : 10;
    std::sort(spans.begin(), spans.end());
    if (systems.size() == 1 || spans.size() <= 2) return spans.back();
    return std::min(spans.back(), 1.3 * spans[spans.size() / 2]);
}

// The ramp response's steady-state error e_ss = lim (t - c(t)): a double arrow from c up to
// r(t) = t late in the picture, labelled with its value, as in the course's figure.
void mark_ramp_lag(svg::chart& ch, const response_system& s, double tmax) {
    if (!s.final_error || !std::isfinite(*s.final_error) || !(std::abs(*s.final_error) > 0)) return;
    double e = *s.final_error, t = 0.78 * tmax;
    if (!(std::abs(e) < 0.9 * t)) return; // the lag is not visible at this span
    double lo = t - e, mid = t - e / 2;
    for (double end : {t, lo}) {
        svg::curve a;
        a.pts = {{t, mid}, {t, end}};
        a.color = "#c0392b";
        a.width = 1.4;
        a.arrow = true;
        a.info.role = "steady_state_error";
        a.info.name = end == t ? "to_r" : "to_c";
        a.info.values = {{"t", t}, {"from", mid}, {"to", end}};
        ch.curves.push_back(a);
    }
    std::string exact = s.final_error_exact.empty() ? short_number(e) : s.final_error_exact;
    svg::text_note n;
    n.at = {t + 0.012 * tmax, mid};
    n.text = "e_{ss} = " +
             (s.final_error_symbolic.empty() ? "" : math_markup(s.final_error_symbolic) + " = ") +
             math_markup(exact) + (exact == short_number(e) ? "" : " ≈ " + short_number(e));
    n.color = "#c0392b";
    n.halo = true;
    n.info.role = "steady_state_error";
    n.info.values = {{"e_ss", e}, {"t", t}, {"r", t}, {"c", lo}};
    if (!s.final_error_exact.empty()) n.info.exact = {{"e_ss", s.final_error_exact}};
    if (!s.final_error_symbolic.empty())
        n.info.exact.push_back({"e_ss_symbolic", s.final_error_symbolic});
    ch.notes.push_back(n);
}

} // namespace

figure response_figure(const std::vector<response_system>& systems,
                       const response_plot_options& opt, double tmax_hint) {
    figure fig;
    fig.kind = opt.input;
    svg::chart& ch = fig.chart;
    ch.markup = true;
    ch.place_labels = true;
    ch.xlabel = "t  (s)";
    ch.ylabel = ylabel_of(opt.input);
    bool single = systems.size() == 1;
    if (!opt.title.empty())
        ch.title = opt.title;
    else if (single)
        ch.title = (opt.input == "step"      ? "Step"
                    : opt.input == "impulse" ? "Impulse"
                                             : "Ramp") +
                   std::string(" response of G(s) = ") + math_markup(systems[0].expression);
    else
        ch.title = (opt.input == "step"      ? "Step"
                    : opt.input == "impulse" ? "Impulse"
                                             : "Ramp") +
                   std::string(" responses");
    ch.legend =
        systems.size() > 6 ? svg::legend_place::outside_right : svg::legend_place::automatic;
    if (systems.size() > 6) ch.width = 760;

    double tmax = opt.tmax;
    if (!(tmax > 0)) tmax = time_span(systems, tmax_hint);
    ch.xmin = 0;
    ch.xmax = tmax;

    int n = std::max(50, opt.samples);
    double dt = tmax / (n - 1);
    double ymin = 0, ymax = 0;
    for (size_t i = 0; i < systems.size(); ++i) {
        const auto& s = systems[i];
        std::string col = single ? "#1f4e9c" : palette[i % 12];
        svg::curve cu;
        std::vector<double> y = s.c.sample(0, dt, static_cast<std::size_t>(n));
        for (int k = 0; k < n; ++k) {
            cu.pts.push_back({k * dt, y[static_cast<size_t>(k)]});
            if (std::isfinite(y[static_cast<size_t>(k)])) {
                ymin = std::min(ymin, y[static_cast<size_t>(k)]);
                ymax = std::max(ymax, y[static_cast<size_t>(k)]);
            }
        }
        cu.color = col;
        cu.width = single ? 2.2 : 1.8;
        cu.label = single ? "c(t)" : s.label;
        cu.info.role = "response";
        cu.info.name = s.label;
        ch.curves.push_back(cu);

        system_facts sf;
        sf.label = s.label;
        sf.expression = s.expression;
        add_facts(sf, s);
        fig.systems.push_back(sf);
        if (s.impulses > 0)
            fig.notes.push_back(s.label + ": c(t) has " + std::to_string(s.impulses) +
                                " impulse term(s) at t = 0, not drawn");

        if (!s.specs) continue;
        const auto& r = *s.specs;
        if (single) {
            if (opt.marks) add_spec_marks(ch, s, r, "#c0392b");
            add_spec_limits(ch, fig, r, opt.limits);
        } else if (opt.marks && r.tp.value) {
            double c = 0;
            if (auto t = mark_time(r, "tp", c)) { // the peak of each curve, unlabelled
                svg::marker m;
                m.at = {*t, c};
                m.size = 3.5;
                m.color = col;
                m.info.role = "spec";
                m.info.name = "tp";
                m.info.values = {{"t", *t}, {"c", c}, {"value", *r.tp.value}};
                if (r.Mp.value) m.info.values.push_back({"Mp", *r.Mp.value});
                ch.markers.push_back(m);
            }
        }
    }

    // final value, band and envelope of a single step response
    if (single && opt.input == "step") {
        const auto& s = systems[0];
        std::optional<double> fv =
            s.specs ? std::optional<double>(s.specs->final_value_number) : s.final_value;
        if (fv) {
            svg::line l;
            l.a = {0, *fv};
            l.b = {tmax, *fv};
            l.color = "#555";
            l.dash = "6 4";
            l.width = 1.2;
            l.label = "c(∞) = " + short_number(*fv);
            l.info.role = "final_value";
            l.info.values = {{"c", *fv}};
            if (s.specs) l.info.exact = {{"c", core::to_text(s.specs->final_value)}};
            ch.lines.push_back(l);
            if (opt.band && s.specs) {
                double b = s.specs->band;
                svg::region band;
                band.outline = {{0, *fv * (1 - b)},
                                {tmax, *fv * (1 - b)},
                                {tmax, *fv * (1 + b)},
                                {0, *fv * (1 + b)}};
                band.color = "#2ca02c";
                band.opacity = 0.16;
                band.label = "±" + std::to_string(s.specs->band_percent) + "% band";
                band.info.role = "band";
                band.info.values = {{"lower", *fv * (1 - b)}, {"upper", *fv * (1 + b)}};
                ch.regions.push_back(band);
            }
        }
        if (opt.envelope) {
            if (!s.zeta || !s.wn || !fv) {
                fig.notes.push_back("--envelope: drawn for an underdamped second-order system "
                                    "wn^2/(s^2 + 2 zeta wn s + wn^2) (times a gain) only");
            } else {
                double z = *s.zeta, w = *s.wn, a = 1 / std::sqrt(1 - z * z);
                for (int sign : {1, -1}) {
                    svg::curve e;
                    for (int k = 0; k < n; ++k) {
                        double t = k * dt;
                        e.pts.push_back({t, *fv * (1 + sign * a * std::exp(-z * w * t))});
                    }
                    e.color = "#8e44ad";
                    e.dash = "5 3";
                    e.width = 1.3;
                    if (sign > 0) e.label = "envelope 1 ± e^{-σt}/√(1-ζ^{2}), σ = ζω_{n}";
                    e.info.role = "envelope";
                    e.info.name = sign > 0 ? "upper" : "lower";
                    e.info.values = {{"zeta", z}, {"wn", w}};
                    ch.curves.push_back(e);
                }
                ymax = std::max(ymax, *fv * (1 + a));
            }
        }
    }
    if (opt.input == "ramp") {
        svg::line r;
        r.a = {0, 0};
        r.b = {tmax, tmax};
        r.color = "#777";
        r.dash = "6 4";
        r.label = "r(t) = t";
        r.info.role = "input";
        ch.lines.push_back(r);
        ymax = std::max(ymax, tmax);
        if (single) mark_ramp_lag(ch, systems[0], tmax);
    }
    // the vertical range: the curves (an envelope may start far above)
    double span = ymax - ymin;
    if (!(span > 0)) span = 1;
    ch.ymin = ymin < 0 ? ymin - 0.06 * span : 0;
    ch.ymax = ymax + 0.08 * span;
    if (single && opt.envelope && systems[0].specs)
        ch.ymax = std::min(ch.ymax, 2.2 * std::max(systems[0].specs->final_value_number, 1e-300));
    return fig;
}

} // namespace sdomain::render::plot
