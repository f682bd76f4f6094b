#include "render/plot_pzmap.h"

#include "core/errors.h"
#include "core/print.h"
#include "render/plot_util.h"

#include <algorithm>
#include <cmath>

namespace sdomain::render::plot {

namespace {

const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

struct located {
    std::complex<double> z;
    const core::root* r;
};

std::vector<located> locate(const core::root_set& rs, const std::string& what) {
    std::vector<located> out;
    for (const auto& r : rs.roots) {
        std::complex<double> z = r.has_approx ? r.approx : complex_value(r.value);
        if (!std::isfinite(z.real()) || !std::isfinite(z.imag()))
            throw input_error(
                "pzmap: the " + what + " " + core::to_text(r.value) +
                " is not a number (give the parameters values with --subs NAME=VALUE)");
        out.push_back({z, &r});
    }
    return out;
}

// A label's extent in pixels (anchor middle, y the baseline), with the text_width estimate
// of the SVG writer (0.6 em a character).
struct pixel_box {
    double x0, y0, x1, y1;
    bool meets(const pixel_box& o, double pad) const {
        return x0 - pad < o.x1 && o.x0 < x1 + pad && y0 - pad < o.y1 && o.y0 < y1 + pad;
    }
};

pixel_box label_box(const svg::chart& c, svg::point at, const std::string& text, double fs) {
    svg::point p = svg::to_pixel(c, at);
    double w = 0.6 * fs * static_cast<double>(svg::plain_text(c, text).size() -
                                              (text.find("ζ") != std::string::npos ||
                                                       text.find("ω") != std::string::npos
                                                   ? 1
                                                   : 0));
    return {p.x - w / 2, p.y - 0.8 * fs, p.x + w / 2, p.y + 0.25 * fs};
}

// The zeta-line and wn-circle labels, placed once the view is known: each on its own line
// or circle, inside the plot box, clear of the other labels and of the poles and zeros (a
// label slides inwards along its ray, or round its circle, until it fits).
void grid_labels(svg::chart& c, const std::vector<double>& zetas, const std::vector<double>& wns) {
    const double fs = 10;
    svg::plot_area a = svg::area_of(c);
    std::vector<pixel_box> taken;
    for (const auto& m : c.markers) {
        svg::point p = svg::to_pixel(c, m.at);
        taken.push_back({p.x - 9, p.y - 9, p.x + 9, p.y + 9});
        if (!m.label.empty()) // its label goes up and right of the marker, as a rule
            taken.push_back({p.x + 4, p.y - 18, p.x + 4 + 6.6 * static_cast<double>(m.label.size()), p.y - 4});
    }
    auto inside = [&](const pixel_box& b) {
        return b.x0 >= a.left + 3 && b.x1 <= a.right - 3 && b.y0 >= a.top + 3 && b.y1 <= a.bottom - 3;
    };
    auto place = [&](const std::vector<svg::point>& candidates, const std::string& text,
                     const std::string& role, double value) {
        if (candidates.empty()) return;
        svg::point best = candidates.front();
        bool found = false;
        for (int pad : {4, 1}) { // first with room to spare, then touching
            for (const auto& q : candidates) {
                pixel_box b = label_box(c, q, text, fs);
                if (!inside(b)) continue;
                bool clear = true;
                for (const auto& t : taken) clear = clear && !b.meets(t, pad);
                if (clear) {
                    best = q;
                    found = true;
                    break;
                }
            }
            if (found) break;
        }
        if (!found) return; // no room: the line is still drawn, unlabelled
        taken.push_back(label_box(c, best, text, fs));
        svg::text_note n;
        n.at = best;
        n.text = text;
        n.anchor = "middle";
        n.color = "#666";
        n.size = fs;
        n.halo = true;
        n.info.role = role;
        n.info.values = {{role == "zeta_label" ? "zeta" : "wn", value}};
        c.notes.push_back(n);
    };
    for (double z : zetas) {
        // the upper ray s = r(-zeta + j sqrt(1 - zeta^2)) from where it leaves the box inwards
        double im = std::sqrt(std::max(0.0, 1 - z * z));
        double t = 1e300;
        if (z > 0) t = std::min(t, -a.xmin / z);
        if (im > 0) t = std::min(t, a.ymax / im);
        if (!(t < 1e300)) continue;
        std::vector<svg::point> along;
        for (int k = 0; k < 40; ++k) {
            double r = t * (0.97 - 0.02 * k);
            along.push_back({-z * r, im * r});
        }
        place(along, "ζ = " + short_number(z), "zeta_label", z);
    }
    for (double w : wns) {
        std::vector<svg::point> round;
        for (int k = 0; k <= 30; ++k) {
            double ang = M_PI * (0.6 + 0.012 * k);
            round.push_back({w * std::cos(ang), w * std::sin(ang)});
        }
        for (int k = 1; k <= 10; ++k) { // then below the axis
            double ang = M_PI * (1.05 + 0.03 * k);
            round.push_back({w * std::cos(ang), w * std::sin(ang)});
        }
        place(round, "ω_{n} = " + short_number(w), "wn_label", w);
    }
}

} // namespace

figure pzmap_figure(const std::vector<pzmap_system>& systems, const pzmap_options& opt) {
    figure fig;
    fig.kind = "pzmap";
    svg::chart& c = fig.chart;
    c.title = opt.title.empty() ? "Pole-zero map" : opt.title;
    c.xlabel = "Re s  (σ, 1/s)";
    c.ylabel = "Im s  (jω, rad/s)";
    c.equal_aspect = true;
    c.place_labels = true;
    c.markup = true;
    c.legend = systems.size() > 1 ? svg::legend_place::outside_right : svg::legend_place::automatic;
    if (systems.size() > 1) c.width = 800;

    double xmin = 0, xmax = 0, ymax = 0;
    std::vector<std::vector<located>> poles, zeros;
    for (const auto& s : systems) {
        poles.push_back(locate(s.tf->poles, "pole"));
        zeros.push_back(locate(s.tf->zeros, "zero"));
        for (const auto* set : {&poles.back(), &zeros.back()})
            for (const auto& p : *set) {
                xmin = std::min(xmin, p.z.real());
                xmax = std::max(xmax, p.z.real());
                ymax = std::max(ymax, std::abs(p.z.imag()));
            }
    }
    double span = std::max({xmax - xmin, 2 * ymax, 1.0});
    double pad = 0.22 * span;
    view_box view{xmin - pad, xmax + pad, -ymax - pad, ymax + pad};
    // ensure a little of the right half-plane shows (the imaginary axis is the reference)
    view.xmax = std::max(view.xmax, 0.15 * span);

    std::vector<double> zetas = opt.zeta, wns = opt.wn;
    double radius = std::max(std::hypot(view.xmin, view.ymax), std::hypot(view.xmax, view.ymax));
    if (opt.grid) {
        if (zetas.empty()) zetas = {0.2, 0.4, 0.6, 0.8};
        if (wns.empty())
            for (double w : svg::nice_ticks(0, std::max(std::abs(view.xmin), view.ymax), 5))
                if (w > 0) wns.push_back(w);
    }
    // constant-damping rays: s = r * (-zeta +- j sqrt(1 - zeta^2)), r >= 0
    for (double z : zetas) {
        double im = std::sqrt(std::max(0.0, 1 - z * z));
        for (int sign : {1, -1}) {
            svg::line l;
            l.a = {0, 0};
            l.b = {-z * 4 * radius, sign * im * 4 * radius};
            l.color = "#8a8a8a";
            l.dash = "5 4";
            l.width = 1;
            l.info.role = "zeta_line";
            l.info.name = "zeta=" + short_number(z);
            l.info.values = {{"zeta", z}};
            c.lines.push_back(l);
        }
    }
    // constant-wn circles (the left half)
    for (double w : wns) {
        svg::curve cu;
        for (int k = 0; k <= 180; ++k) {
            double a = M_PI / 2 + M_PI * k / 180.0;
            cu.pts.push_back({w * std::cos(a), w * std::sin(a)});
        }
        cu.color = "#8a8a8a";
        cu.dash = "2 3";
        cu.width = 1;
        cu.info.role = "wn_circle";
        cu.info.name = "wn=" + short_number(w);
        cu.info.values = {{"wn", w}};
        c.curves.push_back(cu);
    }

    for (size_t i = 0; i < systems.size(); ++i) {
        std::string col = systems.size() == 1 ? "#1f4e9c" : palette[i % 10];
        system_facts sf;
        sf.label = systems[i].label;
        sf.expression = core::to_text(systems[i].tf->expr);
        sf.facts.push_back({"order", std::to_string(systems[i].tf->order), std::nullopt});
        if (!systems[i].tf->dc_gain_infinite)
            sf.facts.push_back({"dc_gain", core::to_text(systems[i].tf->dc_gain),
                                complex_value(systems[i].tf->dc_gain).real()});
        fig.systems.push_back(sf);
        if (systems.size() > 1) {
            svg::curve legend; // an entry for the legend only
            legend.label = systems[i].label;
            legend.color = col;
            legend.info.role = "legend";
            c.curves.push_back(legend);
        }
        auto add = [&](const located& p, bool is_pole) {
            svg::marker m;
            m.at = {p.z.real(), p.z.imag()};
            m.shape = is_pole ? svg::marker::cross : svg::marker::circle;
            m.size = 6;
            m.color = col;
            double w = std::abs(p.z);
            m.info.role = is_pole ? "pole" : "zero";
            m.info.name = systems[i].label;
            m.info.exact = {{"s", core::to_text(p.r->value)}};
            m.info.values = {{"re", p.z.real()}, {"im", p.z.imag()}, {"wn", w}};
            if (w > 0) m.info.values.push_back({"zeta", -p.z.real() / w});
            m.info.values.push_back({"multiplicity", static_cast<double>(p.r->multiplicity)});
            // a conjugate pair is labelled once, at the upper root
            bool lower_of_pair = p.z.imag() < 0;
            if (!lower_of_pair) {
                m.label = p.z.imag() > 0 ? short_number(p.z.real(), 4) + " ± " +
                                               short_number(p.z.imag(), 4) + "j"
                                         : short_number(p.z.real(), 4);
                if (p.r->multiplicity > 1)
                    m.label += " (×" + std::to_string(p.r->multiplicity) + ")";
            }
            c.markers.push_back(m);
        };
        for (const auto& p : poles[i]) add(p, true);
        for (const auto& z : zeros[i]) add(z, false);
    }
    c.xmin = view.xmin;
    c.xmax = view.xmax;
    c.ymin = view.ymin;
    c.ymax = view.ymax;
    grid_labels(c, zetas, wns);
    return fig;
}

} // namespace sdomain::render::plot
