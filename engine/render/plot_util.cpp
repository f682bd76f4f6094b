#include "render/plot_util.h"

#include "core/refusals.h"

#include <cmath>

namespace sdomain::render::plot {

std::complex<double> complex_value(const GiNaC::ex& e) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::optional<GiNaC::numeric> z = core::numeric_value(e);
    if (!z) return {nan, nan};
    return {GiNaC::real(*z).to_double(), GiNaC::imag(*z).to_double()};
}

view_box view_box::grown(double frac) const {
    double dx = frac * width(), dy = frac * height();
    return {xmin - dx, xmax + dx, ymin - dy, ymax + dy};
}

namespace {

// Liang-Barsky: the part [t0, t1] of a -> b inside the box; false when none.
bool clip_segment(svg::point a, svg::point b, const view_box& box, double& t0, double& t1) {
    t0 = 0;
    t1 = 1;
    double dx = b.x - a.x, dy = b.y - a.y;
    auto edge = [&](double p, double q) {
        if (p == 0) return q >= 0;
        double r = q / p;
        if (p < 0) {
            if (r > t1) return false;
            if (r > t0) t0 = r;
        } else {
            if (r < t0) return false;
            if (r < t1) t1 = r;
        }
        return true;
    };
    return edge(-dx, a.x - box.xmin) && edge(dx, box.xmax - a.x) && edge(-dy, a.y - box.ymin) &&
           edge(dy, box.ymax - a.y);
}

bool finite(svg::point p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

} // namespace

std::vector<svg::point> clip_polyline(const std::vector<svg::point>& pts, const view_box& box) {
    std::vector<svg::point> out;
    bool open = false; // the last point written continues the current part
    auto brk = [&] {
        if (open) out.push_back(gap());
        open = false;
    };
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        svg::point a = pts[i], b = pts[i + 1];
        if (!finite(a) || !finite(b)) {
            brk();
            continue;
        }
        double t0, t1;
        if (!clip_segment(a, b, box, t0, t1)) {
            brk();
            continue;
        }
        svg::point p{a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y)};
        svg::point q{a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y)};
        if (!open || t0 > 0) {
            brk();
            out.push_back(p);
        }
        out.push_back(q);
        open = t1 >= 1;
        if (!open) out.push_back(gap());
    }
    if (pts.size() == 1 && finite(pts[0]) && box.contains(pts[0])) out.push_back(pts[0]);
    while (!out.empty() && !finite(out.back())) out.pop_back();
    return out;
}

} // namespace sdomain::render::plot
