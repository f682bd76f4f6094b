// A small SVG plotting module: a chart is data (axes, curves, markers, regions, labels)
// and `to_svg` draws it — axes with "nice" ticks (Heckbert, Graphics Gems I, 1990), grid,
// a legend, markers with labels, shaded polygons, arrows. Self-contained SVG that renders
// the same in browsers and in Jupyter, readable at 600 px.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace sdomain::render::svg {

struct point {
    double x = 0, y = 0;
};

/// What a drawn element stands for: not drawn itself, but written as data-role /
/// data-name attributes (so a test can find "the tp marker" in the SVG) and used by the
/// plot JSON (values such as {"t", 1.81}, exact forms such as {"t", "pi*sqrt(3)/3"}).
struct meta {
    std::string role; ///< e.g. "response", "spec", "pole", "boundary"
    std::string name; ///< e.g. "tp", "K1=0"
    std::vector<std::pair<std::string, double>> values;
    std::vector<std::pair<std::string, std::string>> exact;
};

struct curve {
    std::vector<point> pts;
    std::string label; ///< legend entry (empty: none)
    std::string color; ///< empty: next palette colour
    double width = 2;
    std::string dash;   ///< SVG dasharray, e.g. "6 4"
    bool arrow = false; ///< an arrow head at the last point
    /// Arrow heads along the curve, at these fractions (0..1) of its length (drawn as
    /// filled triangles in the curve's colour: direction of increasing parameter).
    std::vector<double> arrows_at;
    meta info;
};

struct marker {
    point at;
    enum shape_t { dot, cross, circle, square, diamond } shape = dot;
    std::string label; ///< text next to the marker
    std::string color;
    double size = 5;
    meta info;
};

struct region {
    std::vector<point> outline; ///< closed polygon
    /// More polygons filled as part of the same element (one path: cells that share an
    /// edge are composited once, without seams).
    std::vector<std::vector<point>> parts;
    std::string color;
    double opacity = 0.25;
    std::string label;
    std::string stroke; ///< outline colour (empty: none)
    meta info;
};

struct line {
    point a, b; ///< an infinite line through a and b is clipped to the axes
    bool infinite = false;
    std::string color = "#888";
    std::string dash = "4 4";
    std::string label;
    double width = 1.2;
    meta info;
};

struct text_note {
    point at;
    std::string text;
    std::string anchor = "start"; ///< start | middle | end
    std::string color = "#333";
    double size = 11;
    bool halo = false; ///< a white outline behind the text (readable over curves)
    meta info;
};

/// Where the legend goes.
enum class legend_place {
    top_right, ///< inside the plot area (the default)
    top_left,
    bottom_right,
    bottom_left,
    automatic,    ///< the inside corner that covers the fewest drawn points
    outside_right ///< right of the plot area (the plot area narrows to make room)
};

struct chart {
    std::string title, xlabel, ylabel;
    double width = 640, height = 420;
    /// Axis ranges; when lo >= hi they are taken from the data (with a margin).
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    bool equal_aspect = false; ///< same scale on both axes (s-plane pictures)
    bool grid = true;
    bool y_ticks = true; ///< false: no ticks on the vertical axis (a gain axis has no y)
    /// A logarithmic horizontal axis (x > 0; the ranges are the values, not their logs):
    /// decades labelled 0.1, 1, 10 (10^k beyond 10^±3), minor ticks at 2…9 × 10^k.
    bool x_log = false;
    /// Linear axes: ticks at the multiples of these steps when > 0 (45° for a phase axis),
    /// otherwise "nice" ticks.
    double x_step = 0, y_step = 0;
    bool x_tick_labels = true; ///< false: ticks without labels (an upper panel sharing x)
    std::string panel;         ///< the panel's name in a stacked figure ("magnitude")
    legend_place legend = legend_place::top_right;
    /// Place marker labels where they overlap nothing (other labels, markers, the legend,
    /// curves) and stay inside the plot area; otherwise they go up and right of the marker.
    bool place_labels = false;
    /// Text markup: "t_{r}" is drawn with r as a subscript, "s^{2}" as a superscript.
    bool markup = false;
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

/// A tick of a logarithmic axis: the decades (major, labelled) and 2…9 × 10^k (minor;
/// labelled 2 and 5 when the range spans less than two decades).
struct log_tick {
    double value = 0;
    bool major = false;
    std::string label; ///< markup ("10^{-4}", "0.1", "1", "100"), empty for unlabelled
};
/// The ticks of a logarithmic axis over [lo, hi] (0 < lo < hi); more than 12 decades label
/// every second (or fifth) decade.
std::vector<log_tick> log_ticks(double lo, double hi);

/// The ranges the chart is drawn with (explicit, or from the data), after nice rounding.
void resolve_ranges(const chart& c, double& xmin, double& xmax, double& ymin, double& ymax);

/// Draw the chart as a standalone SVG document.
std::string to_svg(const chart& c);

/// Charts stacked from top to bottom in one SVG document (each panel a group translated
/// down by the heights above it; a Bode magnitude over its phase). The width is the
/// widest panel's.
std::string to_svg(const std::vector<chart>& panels);

/// Pixel position of a data point in the drawn chart (for tests of what is drawn).
point to_pixel(const chart& c, point p);

/// The plot area in pixels and the data ranges it shows (after equal aspect and the room
/// an outside legend takes).
struct plot_area {
    double left = 0, top = 0, right = 0, bottom = 0;
    double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
};
plot_area area_of(const chart& c);

/// A placed marker label (pixels; y is the text baseline) - what to_svg draws.
struct placed_label {
    double x = 0, y = 0;
    std::string anchor = "start";
    double box_x0 = 0, box_y0 = 0, box_x1 = 0, box_y1 = 0; ///< its estimated extent
};
/// The positions of the marker labels (one per marker; empty label: zero box).
std::vector<placed_label> place_marker_labels(const chart& c);

/// Text as shown (markup removed when c.markup): for width estimates and tests.
std::string plain_text(const chart& c, const std::string& s);

} // namespace sdomain::render::svg
