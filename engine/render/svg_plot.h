// A small SVG plotting module: a chart is data (axes, curves, markers, regions, labels)
// and `to_svg` draws it — axes with "nice" ticks (Heckbert, Graphics Gems I, 1990), grid,
// a legend, markers with labels, shaded polygons, arrows. Self-contained SVG that renders
// the same in browsers and in Jupyter, readable at 600 px.
#pragma once

#include <string>
#include <vector>

namespace sdomain::render::svg {

struct point {
    double x = 0, y = 0;
};

struct curve {
    std::vector<point> pts;
    std::string label;        ///< legend entry (empty: none)
    std::string color;        ///< empty: next palette colour
    double width = 2;
    std::string dash;         ///< SVG dasharray, e.g. "6 4"
    bool arrow = false;       ///< an arrow head at the last point
};

struct marker {
    point at;
    enum shape_t { dot, cross, circle, square, diamond } shape = dot;
    std::string label;        ///< text next to the marker
    std::string color;
    double size = 5;
};

struct region {
    std::vector<point> outline; ///< closed polygon
    std::string color;
    double opacity = 0.25;
    std::string label;
};

struct line {
    point a, b;               ///< an infinite line through a and b is clipped to the axes
    bool infinite = false;
    std::string color = "#888";
    std::string dash = "4 4";
    std::string label;
};

struct text_note {
    point at;
    std::string text;
    std::string anchor = "start"; ///< start | middle | end
    std::string color = "#333";
};

struct chart {
    std::string title, xlabel, ylabel;
    double width = 640, height = 420;
    /// Axis ranges; when lo >= hi they are taken from the data (with a margin).
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    bool equal_aspect = false; ///< same scale on both axes (s-plane pictures)
    bool grid = true;
    std::vector<region> regions;
    std::vector<line> lines;
    std::vector<curve> curves;
    std::vector<marker> markers;
    std::vector<text_note> notes;
};

/// Tick positions covering [lo, hi] with about `target` intervals of 1, 2 or 5 x 10^k.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
/// A tick label: shortest decimal form at the tick spacing ("0.5", "10", "-2").
std::string tick_label(double v, double step);

/// The ranges the chart is drawn with (explicit, or from the data), after nice rounding.
void resolve_ranges(const chart& c, double& xmin, double& xmax, double& ymin, double& ymax);

/// Draw the chart as a standalone SVG document.
std::string to_svg(const chart& c);

/// Pixel position of a data point in the drawn chart (for tests of what is drawn).
point to_pixel(const chart& c, point p);

} // namespace sdomain::render::svg
