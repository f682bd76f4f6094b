#include "render/plot_locus.h"

#include "core/print.h"
#include "render/plot_util.h"

#include <algorithm>
#include <cmath>

namespace sdomain::render::plot {

namespace {

const char* const branch_colour = "#1f77b4";

std::string gain_label(const std::string& gain, double k) {
    return gain + " = " + short_number(k, 4);
}

// The departure (arrival) angle drawn where it is measured: a short ray from the pole in
// the direction the branch leaves it (for a zero: the direction the branch arrives from, so
// the arrow points into the zero), with a dotted horizontal reference the angle is taken from.
void add_angle_ray(svg::chart& c, const view_box& view, std::complex<double> at, double degrees,
                   bool departure) {
    double len = 0.13 * std::min(view.width(), view.height());
    double a = degrees * M_PI / 180;
    svg::point p{at.real(), at.imag()},
        q{at.real() + len * std::cos(a), at.imag() + len * std::sin(a)};
    svg::curve ray;
    ray.pts = departure ? std::vector<svg::point>{p, q} : std::vector<svg::point>{q, p};
    ray.color = "#e67e22";
    ray.width = 1.6;
    ray.arrow = true;
    ray.info.role = departure ? "departure_ray" : "arrival_ray";
    ray.info.values = {{"angle", degrees}, {"re", at.real()}, {"im", at.imag()}};
    c.curves.push_back(ray);
    svg::line ref;
    ref.a = p;
    ref.b = {at.real() + len, at.imag()};
    ref.color = "#e67e22";
    ref.dash = "2 2";
    ref.width = 1;
    ref.info.role = "angle_reference";
    c.lines.push_back(ref);
}

// The ζ-ray (both halves, from the origin out of the view) and the design points on it.
void add_design(svg::chart& c, figure& fig, const view_box& view, const std::string& kn,
                const locus_plot_options& opt) {
    if (!opt.zeta) return;
    double z = *opt.zeta, im = std::sqrt(std::max(0.0, 1 - z * z));
    double far = 8 * std::max(view.width(), view.height());
    for (int sign : {1, -1}) {
        svg::line l;
        l.a = {0, 0};
        l.b = {-z * far, sign * im * far};
        l.color = "#9467bd";
        l.dash = "6 3";
        l.width = 1.2;
        l.info.role = "zeta_ray";
        if (sign > 0) l.label = "ζ = " + short_number(z);
        l.info.name = "zeta=" + short_number(z);
        l.info.values = {{"zeta", z}};
        c.lines.push_back(l);
    }
    for (const design_point& d : opt.designs)
        for (int sign : {1, -1}) {
            if (sign < 0 && d.im == 0) continue;
            svg::marker m;
            m.at = {d.re, sign * d.im};
            m.shape = svg::marker::dot;
            m.size = 6;
            m.color = "#9467bd";
            if (sign > 0) m.label = gain_label(kn, d.K);
            m.info.role = "design_point";
            m.info.exact = {{"s", d.s_text}, {"K", d.K_text}};
            m.info.values = {{"re", d.re}, {"im", sign * d.im}, {"K", d.K}, {"zeta", z}};
            c.markers.push_back(m);
        }
    for (size_t i = 0; i < opt.designs.size(); ++i) {
        const design_point& d = opt.designs[i];
        std::string key =
            opt.designs.size() == 1 ? "design_point" : "design_point_" + std::to_string(i + 1);
        fig.facts.push_back({key, kn + " = " + d.K_text + ", s = " + d.s_text, d.K});
    }
}

} // namespace

figure locus_figure(const locus::root_locus& r, const locus_plot_options& opt) {
    figure fig;
    fig.kind = "locus";
    svg::chart& c = fig.chart;
    const std::string& kn = r.loop.gain_name;
    bool pos = r.sign > 0;
    c.title = opt.title.empty() ? "Root locus of " + math_markup(r.loop.loop_expr(r.s)) : opt.title;
    c.xlabel = "Re s  (σ, 1/s)";
    c.ylabel = "Im s  (jω, rad/s)";
    c.equal_aspect = true;
    c.place_labels = true;
    c.markup = true;
    c.legend = svg::legend_place::automatic;
    view_box view{r.view.xmin, r.view.xmax, r.view.ymin, r.view.ymax};
    c.xmin = view.xmin;
    c.xmax = view.xmax;
    c.ymin = view.ymin;
    c.ymax = view.ymax;

    system_facts sf;
    sf.label = "G(s)H(s)";
    sf.expression = core::to_text(r.loop.loop_expr(r.s));
    sf.facts.push_back({"characteristic", core::to_text(r.characteristic), std::nullopt});
    sf.facts.push_back({"gain", kn, std::nullopt});
    sf.facts.push_back({"gain_range", pos ? kn + " >= 0" : kn + " <= 0", std::nullopt});
    if (r.traced) sf.facts.push_back({"gain_end", "", r.trace.gain_end});
    fig.systems.push_back(sf);

    // asymptotes: rays from the centroid
    if (r.asymptotes.count > 1) { // one asymptote is the negative (or positive) real axis itself
        double far = 8 * std::max(view.width(), view.height());
        double sx = r.asymptotes.centroid_value;
        for (size_t k = 0; k < r.asymptotes.angle_values.size(); ++k) {
            double a = r.asymptotes.angle_values[k] * M_PI / 180;
            svg::line l;
            l.a = {sx, 0};
            l.b = {sx + far * std::cos(a), far * std::sin(a)};
            l.color = "#9a9a9a";
            l.dash = "6 4";
            l.width = 1.2;
            l.info.role = "asymptote";
            l.info.name = short_number(r.asymptotes.angle_values[k]) + " deg";
            l.info.values = {{"angle", r.asymptotes.angle_values[k]}, {"centroid", sx}};
            l.info.exact = {{"angle", core::to_text(r.asymptotes.angles[k])},
                            {"centroid", core::to_text(r.asymptotes.centroid)}};
            if (k == 0) l.label = "asymptotes";
            c.lines.push_back(l);
        }
        svg::marker m;
        m.at = {sx, 0};
        m.shape = svg::marker::diamond;
        m.size = 4.5;
        m.color = "#666";
        m.label = "σ_{A} = " + short_number(sx);
        m.info.role = "centroid";
        m.info.values = {{"s", sx}};
        m.info.exact = {{"s", core::to_text(r.asymptotes.centroid)}};
        c.markers.push_back(m);
    }

    // branches
    if (r.traced) {
        view_box clip = view.grown(0.05);
        for (size_t b = 0; b < r.trace.branches.size(); ++b) {
            const auto& br = r.trace.branches[b];
            std::vector<svg::point> pts;
            for (const auto& z : br.s) pts.push_back({z.real(), z.imag()});
            svg::curve cu;
            cu.pts = clip_polyline(pts, clip);
            cu.color = branch_colour;
            cu.width = 2;
            cu.arrows_at = {0.3, 0.72};
            if (b == 0) cu.label = std::string("root locus (") + kn + (pos ? " > 0)" : " < 0)");
            cu.info.role = "branch";
            cu.info.name = "branch " + std::to_string(b + 1);
            if (br.from_pole >= 0 && br.from_pole < static_cast<int>(r.problem.poles.size())) {
                auto p = r.problem.poles[static_cast<size_t>(br.from_pole)];
                cu.info.values.push_back({"from_re", p.real()});
                cu.info.values.push_back({"from_im", p.imag()});
            }
            if (br.to_zero >= 0 && br.to_zero < static_cast<int>(r.problem.zeros.size())) {
                auto z = r.problem.zeros[static_cast<size_t>(br.to_zero)];
                cu.info.values.push_back({"to_re", z.real()});
                cu.info.values.push_back({"to_im", z.imag()});
            } else if (br.to_infinity) {
                cu.info.values.push_back({"asymptote_angle", br.asymptote_angle});
            }
            c.curves.push_back(cu);
        }
    }

    // open-loop poles and zeros, with departure / arrival angles at complex ones
    auto angle_at = [](const std::vector<locus::angle_rule>& rules, std::complex<double> z) {
        for (const auto& a : rules)
            if (std::abs(a.at.approx - z) <= 1e-9 * std::max(1.0, std::abs(z)) && a.branch == 0)
                return &a;
        return static_cast<const locus::angle_rule*>(nullptr);
    };
    auto add_point = [&](const locus::algebraic_point& p, bool is_pole) {
        svg::marker m;
        m.at = {p.approx.real(), p.approx.imag()};
        m.shape = is_pole ? svg::marker::cross : svg::marker::circle;
        m.size = 6;
        m.color = "#111";
        m.info.role = is_pole ? "pole" : "zero";
        m.info.exact = {{"s", core::to_text(p.value)}};
        m.info.values = {{"re", p.approx.real()},
                         {"im", p.approx.imag()},
                         {"multiplicity", static_cast<double>(p.multiplicity)}};
        if (p.multiplicity > 1) m.label = "×" + std::to_string(p.multiplicity);
        if (const auto* a = angle_at(is_pole ? r.departures : r.arrivals, p.approx)) {
            m.label = std::string(is_pole ? "θ_{d}" : "θ_{a}") + " = " +
                      short_number(a->angle_value, 4) + "°";
            m.info.values.push_back({"angle", a->angle_value});
            m.info.exact.push_back({"angle", core::to_text(a->angle)});
            add_angle_ray(c, view, p.approx, a->angle_value, is_pole);
        }
        c.markers.push_back(m);
    };
    for (const auto& p : r.poles) add_point(p, true);
    for (const auto& z : r.zeros) add_point(z, false);

    // break points on the locus
    for (const auto& b : r.breaks.points) {
        if (!b.on_locus) continue;
        svg::marker m;
        m.at = {b.s.approx.real(), b.s.approx.imag()};
        m.shape = svg::marker::square;
        m.size = 4;
        m.color = "#2ca02c";
        m.label = "s = " + short_complex(m.at.x, m.at.y) + ", " + gain_label(kn, b.K_value.real());
        m.info.role = "break_point";
        m.info.exact = {{"s", core::to_text(b.s.value)}, {"K", core::to_text(b.K)}};
        m.info.values = {{"re", m.at.x}, {"im", m.at.y}, {"K", b.K_value.real()}};
        c.markers.push_back(m);
    }
    // jw crossings on the locus
    for (const auto& x : r.jw.crossings) {
        if (!x.on_locus) continue;
        for (int sign : {1, -1}) {
            if (sign < 0 && x.omega_value == 0) continue;
            svg::marker m;
            m.at = {0, sign * x.omega_value};
            m.shape = svg::marker::dot;
            m.size = 5;
            m.color = "#d62728";
            if (sign > 0)
                m.label = gain_label(kn, x.K_value) + ", ω = " + short_number(x.omega_value);
            m.info.role = "jw_crossing";
            m.info.exact = {{"omega", core::to_text(x.omega)}, {"K", core::to_text(x.K)}};
            m.info.values = {{"omega", sign * x.omega_value}, {"K", x.K_value}};
            c.markers.push_back(m);
        }
    }
    add_design(c, fig, view, kn, opt);
    for (const auto& x : r.jw.crossings)
        if (x.on_locus)
            fig.facts.push_back(
                {"jw_crossing",
                 kn + " = " + core::to_display(x.K) + ", omega = " + core::to_display(x.omega),
                 x.omega_value}); // the approximation is omega's: K's is in the text or exact
    for (const auto& n : r.notes) fig.notes.push_back(n);
    if (r.traced && !r.trace.complete)
        fig.notes.push_back("the traced gain range does not reach every branch's end");
    return fig;
}

} // namespace sdomain::render::plot
