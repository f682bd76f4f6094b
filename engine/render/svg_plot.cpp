#include "render/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace sdomain::render::svg {

namespace {

const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

// Plot area inside the canvas.
struct frame {
    double left, top, right, bottom; // pixels
    double xmin, xmax, ymin, ymax;   // data
    double px(double x) const { return left + (x - xmin) / (xmax - xmin) * (right - left); }
    double py(double y) const { return bottom - (y - ymin) / (ymax - ymin) * (bottom - top); }
};

double nice_number(double x, bool round) {
    double e = std::floor(std::log10(x)), f = x / std::pow(10.0, e), n;
    if (round) n = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
    else n = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
    return n * std::pow(10.0, e);
}

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        default: o += c;
        }
    }
    return o;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    std::string s = b;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

void data_bounds(const chart& c, double& x0, double& x1, double& y0, double& y1) {
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -std::numeric_limits<double>::infinity();
    auto take = [&](point p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    };
    for (const auto& cu : c.curves)
        for (auto p : cu.pts) take(p);
    for (const auto& m : c.markers) take(m.at);
    for (const auto& r : c.regions)
        for (auto p : r.outline) take(p);
    for (const auto& l : c.lines)
        if (!l.infinite) {
            take(l.a);
            take(l.b);
        }
    if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
}

frame make_frame(const chart& c) {
    frame f;
    f.left = 70;
    f.right = c.width - 20;
    f.top = c.title.empty() ? 20 : 44;
    f.bottom = c.height - 52;
    resolve_ranges(c, f.xmin, f.xmax, f.ymin, f.ymax);
    if (c.equal_aspect) {
        // widen one range so that one unit is as long on both axes
        double sx = (f.right - f.left) / (f.xmax - f.xmin), sy = (f.bottom - f.top) / (f.ymax - f.ymin);
        if (sx > sy) {
            double w = (f.right - f.left) / sy, mid = (f.xmin + f.xmax) / 2;
            f.xmin = mid - w / 2;
            f.xmax = mid + w / 2;
        } else {
            double h = (f.bottom - f.top) / sx, mid = (f.ymin + f.ymax) / 2;
            f.ymin = mid - h / 2;
            f.ymax = mid + h / 2;
        }
    }
    return f;
}

// Clip the infinite line through a, b to the frame's data box (Liang-Barsky style).
bool clip_infinite(const frame& f, point a, point b, point& p, point& q) {
    double dx = b.x - a.x, dy = b.y - a.y;
    double t0 = -1e300, t1 = 1e300;
    auto edge = [&](double d, double lo, double hi, double base) {
        if (std::abs(d) < 1e-300) return base >= lo && base <= hi;
        double ta = (lo - base) / d, tb = (hi - base) / d;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        return t0 <= t1;
    };
    if (!edge(dx, f.xmin, f.xmax, a.x) || !edge(dy, f.ymin, f.ymax, a.y)) return false;
    p = {a.x + t0 * dx, a.y + t0 * dy};
    q = {a.x + t1 * dx, a.y + t1 * dy};
    return true;
}

} // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
    std::vector<double> out;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
    double range = nice_number(hi - lo, false);
    double step = nice_number(range / std::max(1, target - 1), true);
    double first = std::ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + step * 1e-9; v += step) out.push_back(std::abs(v) < step * 1e-9 ? 0 : v);
    return out;
}

std::string tick_label(double v, double step) {
    int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    char b[40];
    if (std::abs(v) >= 1e6 || (std::abs(v) < 1e-4 && v != 0)) std::snprintf(b, sizeof b, "%.3g", v);
    else std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    if (s == "-0" || s == "-0.0" || s == "-0.00") s = "0";
    return s;
}

void resolve_ranges(const chart& c, double& xmin, double& xmax, double& ymin, double& ymax) {
    double x0, x1, y0, y1;
    data_bounds(c, x0, x1, y0, y1);
    auto pad = [](double& a, double& b, double frac) {
        if (b - a < 1e-12) {
            double m = std::max(1.0, std::abs(a)) * 0.5;
            a -= m;
            b += m;
            return;
        }
        double d = (b - a) * frac;
        a -= d;
        b += d;
    };
    if (c.xmin < c.xmax) xmin = c.xmin, xmax = c.xmax;
    else {
        xmin = x0, xmax = x1;
        pad(xmin, xmax, 0.0);
    }
    if (c.ymin < c.ymax) ymin = c.ymin, ymax = c.ymax;
    else {
        ymin = y0, ymax = y1;
        pad(ymin, ymax, 0.06);
    }
}

point to_pixel(const chart& c, point p) {
    frame f = make_frame(c);
    return {f.px(p.x), f.py(p.y)};
}

std::string to_svg(const chart& c) {
    frame f = make_frame(c);
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(c.width) << "\" height=\"" << num(c.height)
      << "\" viewBox=\"0 0 " << num(c.width) << " " << num(c.height)
      << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
    o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    o << "<defs><clipPath id=\"plot\"><rect x=\"" << num(f.left) << "\" y=\"" << num(f.top) << "\" width=\""
      << num(f.right - f.left) << "\" height=\"" << num(f.bottom - f.top) << "\"/></clipPath>"
      << "<marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
         "orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"context-stroke\"/></marker></defs>\n";
    if (!c.title.empty())
        o << "<text class=\"title\" x=\"" << num(c.width / 2) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
          << esc(c.title) << "</text>\n";

    // grid and ticks
    auto xt = nice_ticks(f.xmin, f.xmax, 8), yt = nice_ticks(f.ymin, f.ymax, 6);
    double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    o << "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">\n";
    if (c.grid) {
        for (double x : xt)
            o << "<line x1=\"" << num(f.px(x)) << "\" y1=\"" << num(f.top) << "\" x2=\"" << num(f.px(x)) << "\" y2=\""
              << num(f.bottom) << "\"/>\n";
        for (double y : yt)
            o << "<line x1=\"" << num(f.left) << "\" y1=\"" << num(f.py(y)) << "\" x2=\"" << num(f.right) << "\" y2=\""
              << num(f.py(y)) << "\"/>\n";
    }
    o << "</g>\n";
    // zero axes inside the range
    o << "<g class=\"axes\" stroke=\"#555\" stroke-width=\"1\">\n";
    if (f.ymin < 0 && f.ymax > 0)
        o << "<line x1=\"" << num(f.left) << "\" y1=\"" << num(f.py(0)) << "\" x2=\"" << num(f.right) << "\" y2=\""
          << num(f.py(0)) << "\"/>\n";
    if (f.xmin < 0 && f.xmax > 0)
        o << "<line x1=\"" << num(f.px(0)) << "\" y1=\"" << num(f.top) << "\" x2=\"" << num(f.px(0)) << "\" y2=\""
          << num(f.bottom) << "\"/>\n";
    o << "<rect x=\"" << num(f.left) << "\" y=\"" << num(f.top) << "\" width=\"" << num(f.right - f.left)
      << "\" height=\"" << num(f.bottom - f.top) << "\" fill=\"none\"/>\n</g>\n";
    o << "<g class=\"ticks\" fill=\"#333\">\n";
    for (double x : xt)
        o << "<text x=\"" << num(f.px(x)) << "\" y=\"" << num(f.bottom + 16) << "\" text-anchor=\"middle\">"
          << tick_label(x, xstep) << "</text>\n";
    for (double y : yt)
        o << "<text x=\"" << num(f.left - 6) << "\" y=\"" << num(f.py(y) + 4) << "\" text-anchor=\"end\">"
          << tick_label(y, ystep) << "</text>\n";
    o << "</g>\n";
    if (!c.xlabel.empty())
        o << "<text class=\"xlabel\" x=\"" << num((f.left + f.right) / 2) << "\" y=\"" << num(c.height - 14)
          << "\" text-anchor=\"middle\">" << esc(c.xlabel) << "</text>\n";
    if (!c.ylabel.empty())
        o << "<text class=\"ylabel\" transform=\"translate(16," << num((f.top + f.bottom) / 2)
          << ") rotate(-90)\" text-anchor=\"middle\">" << esc(c.ylabel) << "</text>\n";

    o << "<g clip-path=\"url(#plot)\">\n";
    size_t colour = 0;
    auto next_colour = [&](const std::string& given) {
        return given.empty() ? std::string(palette[colour++ % 10]) : given;
    };
    std::vector<std::pair<std::string, std::string>> legend; // label, colour
    for (const auto& r : c.regions) {
        std::string col = next_colour(r.color);
        o << "<polygon class=\"region\" points=\"";
        for (auto p : r.outline) o << num(f.px(p.x)) << "," << num(f.py(p.y)) << " ";
        o << "\" fill=\"" << col << "\" fill-opacity=\"" << num(r.opacity) << "\" stroke=\"none\"/>\n";
        if (!r.label.empty()) legend.emplace_back(r.label, col);
    }
    for (const auto& l : c.lines) {
        point p = l.a, q = l.b;
        if (l.infinite && !clip_infinite(f, l.a, l.b, p, q)) continue;
        o << "<line class=\"guide\" x1=\"" << num(f.px(p.x)) << "\" y1=\"" << num(f.py(p.y)) << "\" x2=\""
          << num(f.px(q.x)) << "\" y2=\"" << num(f.py(q.y)) << "\" stroke=\"" << l.color << "\" stroke-width=\"1.2\"";
        if (!l.dash.empty()) o << " stroke-dasharray=\"" << l.dash << "\"";
        o << "/>\n";
        if (!l.label.empty()) legend.emplace_back(l.label, l.color);
    }
    for (const auto& cu : c.curves) {
        std::string col = next_colour(cu.color);
        // split at non-finite points
        std::vector<std::vector<point>> runs(1);
        for (auto p : cu.pts) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
                if (!runs.back().empty()) runs.emplace_back();
                continue;
            }
            runs.back().push_back(p);
        }
        for (size_t k = 0; k < runs.size(); ++k) {
            if (runs[k].size() < 2) continue;
            o << "<polyline class=\"curve\" fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << num(cu.width)
              << "\" stroke-linejoin=\"round\"";
            if (!cu.dash.empty()) o << " stroke-dasharray=\"" << cu.dash << "\"";
            if (cu.arrow && k + 1 == runs.size()) o << " marker-end=\"url(#arrow)\"";
            o << " points=\"";
            for (auto p : runs[k]) o << num(f.px(p.x)) << "," << num(f.py(p.y)) << " ";
            o << "\"/>\n";
        }
        if (!cu.label.empty()) legend.emplace_back(cu.label, col);
    }
    o << "</g>\n<g class=\"markers\">\n";
    for (const auto& m : c.markers) {
        if (!std::isfinite(m.at.x) || !std::isfinite(m.at.y)) continue;
        double x = f.px(m.at.x), y = f.py(m.at.y), r = m.size;
        std::string col = m.color.empty() ? "#222" : m.color;
        switch (m.shape) {
        case marker::dot:
            o << "<circle class=\"marker\" cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r * 0.7)
              << "\" fill=\"" << col << "\"/>\n";
            break;
        case marker::circle:
            o << "<circle class=\"marker\" cx=\"" << num(x) << "\" cy=\"" << num(y) << "\" r=\"" << num(r)
              << "\" fill=\"white\" stroke=\"" << col << "\" stroke-width=\"1.8\"/>\n";
            break;
        case marker::cross:
            o << "<path class=\"marker\" d=\"M" << num(x - r) << "," << num(y - r) << " L" << num(x + r) << ","
              << num(y + r) << " M" << num(x - r) << "," << num(y + r) << " L" << num(x + r) << "," << num(y - r)
              << "\" stroke=\"" << col << "\" stroke-width=\"2\"/>\n";
            break;
        case marker::square:
            o << "<rect class=\"marker\" x=\"" << num(x - r) << "\" y=\"" << num(y - r) << "\" width=\""
              << num(2 * r) << "\" height=\"" << num(2 * r) << "\" fill=\"" << col << "\"/>\n";
            break;
        case marker::diamond:
            o << "<path class=\"marker\" d=\"M" << num(x) << "," << num(y - r) << " L" << num(x + r) << "," << num(y)
              << " L" << num(x) << "," << num(y + r) << " L" << num(x - r) << "," << num(y) << " z\" fill=\"" << col
              << "\"/>\n";
            break;
        }
        if (!m.label.empty())
            o << "<text class=\"marker-label\" x=\"" << num(x + r + 3) << "\" y=\"" << num(y - r - 2)
              << "\" fill=\"" << col << "\" font-size=\"11\">" << esc(m.label) << "</text>\n";
    }
    o << "</g>\n";
    for (const auto& n : c.notes)
        o << "<text class=\"note\" x=\"" << num(f.px(n.at.x)) << "\" y=\"" << num(f.py(n.at.y)) << "\" text-anchor=\""
          << n.anchor << "\" fill=\"" << n.color << "\" font-size=\"11\">" << esc(n.text) << "</text>\n";
    if (!legend.empty()) {
        double w = 0;
        for (const auto& [label, col] : legend) w = std::max(w, 7.0 * static_cast<double>(label.size()));
        double x = f.right - w - 40, y = f.top + 8;
        o << "<g class=\"legend\"><rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\"" << num(w + 34)
          << "\" height=\"" << num(18.0 * static_cast<double>(legend.size()) + 6)
          << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#ccc\"/>\n";
        for (size_t i = 0; i < legend.size(); ++i) {
            double yy = y + 15 + 18.0 * static_cast<double>(i);
            o << "<line x1=\"" << num(x + 6) << "\" y1=\"" << num(yy - 4) << "\" x2=\"" << num(x + 24) << "\" y2=\""
              << num(yy - 4) << "\" stroke=\"" << legend[i].second << "\" stroke-width=\"3\"/>"
              << "<text x=\"" << num(x + 28) << "\" y=\"" << num(yy) << "\">" << esc(legend[i].first) << "</text>\n";
        }
        o << "</g>\n";
    }
    o << "</svg>\n";
    return o.str();
}

} // namespace sdomain::render::svg
