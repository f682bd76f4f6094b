// Small helpers shared by the plot builders (plot_*.cpp): numbers of exact values, and
// polylines cut to a box so that nothing far outside the picture is drawn.
#pragma once

#include "render/svg_plot.h"

#include <ginac/ginac.h>

#include <complex>
#include <string>
#include <limits>
#include <vector>

namespace sdomain::render::plot {

/// The complex value of a constant expression (NaN when it is not a number).
std::complex<double> complex_value(const GiNaC::ex& e);

/// A rectangle of the plane.
struct view_box {
    double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
    double width() const { return xmax - xmin; }
    double height() const { return ymax - ymin; }
    bool contains(svg::point p) const {
        return p.x >= xmin && p.x <= xmax && p.y >= ymin && p.y <= ymax;
    }
    /// The box grown by `frac` of its size on every side.
    view_box grown(double frac) const;
};

/// The parts of a polyline inside `box`, as one point list with NaN points between the
/// parts; a segment that crosses the edge ends (or starts) on the edge.
std::vector<svg::point> clip_polyline(const std::vector<svg::point>& pts, const view_box& box);

/// A NaN point (a break in a curve).
inline svg::point gap() {
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
}

} // namespace sdomain::render::plot

namespace sdomain::render::plot {

/// An expression for a plot title or legend in the SVG markup (svg::chart::markup): the
/// course's symbols (zeta -> ζ, wn -> ω_{n}, sigma -> σ, K1 -> K_{1}, sqrt -> √),
/// powers as superscripts (s^{2}), products by juxtaposition (2ζω_{n}s, s(s+1)(s+2)) with
/// a middle dot between numbers, j for the imaginary unit.
std::string math_markup(const GiNaC::ex& e);
/// The same from an expression's text (core::to_text or core::to_display).
std::string math_markup(const std::string& text);

/// A parameter's name in the markup: zeta -> ζ, wn -> ω_{n}, K1 -> K_{1}, T -> T.
std::string name_markup(const std::string& name);

} // namespace sdomain::render::plot
