// A plot as data: the chart that is drawn (every curve, marker, region and guide line with
// what it stands for) and the facts it shows (the specs of a step response, the gains of
// a root locus's crossings, the conditions of a stable region). The builders
// (plot_response.h, plot_pzmap.h, plot_locus.h, plot_region.h) compute figures from the
// engine's results; svg::to_svg draws them; the writers here give the same figure as
// JSON (--format json: curve points, markers with their values), CSV or a short report.
#pragma once

#include "render/options.h"
#include "render/svg_plot.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::render::plot {

/// One fact of a figure: an exact text (an expression string, or words) and the number.
struct fact {
    std::string key;
    std::string text; ///< exact form or words ("" when there is only the number)
    std::optional<double> value;
};

/// One system drawn in the figure (a transfer function, a polynomial).
struct system_facts {
    std::string label;      ///< as in the legend
    std::string expression; ///< the system in canonical text form
    std::vector<fact> facts;
};

/// Sampled data of one system (a frequency response: omega, re, im, db, phase_deg), given
/// by --format csv/json as columns.
struct data_table {
    std::string label;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;
};

struct figure {
    std::string kind; ///< step, impulse, ramp, pzmap, locus, region, bode, nyquist, nichols
    svg::chart chart;
    /// Panels drawn below `chart` in the same picture, sharing its horizontal axis (the
    /// phase under a Bode magnitude).
    std::vector<svg::chart> below;
    std::vector<data_table> tables;
    std::vector<system_facts> systems;
    std::vector<fact> facts; ///< of the figure as a whole
    std::vector<std::string> notes;
};

/// Largest number of systems in one figure (several G, or a family).
constexpr int max_systems = 24;

/// The figure's picture: its chart, with the panels below it stacked under it.
std::string figure_svg(const figure& f);
/// The picture's width in pixels.
double figure_width(const figure& f);

/// The figure as text, Markdown, LaTeX, JSON or CSV. `file` names the picture written
/// (empty: none).
std::string render_figure(const figure& f, const options& opt, const std::string& file);

/// A number for labels: 4 significant digits, no trailing zeros ("1.814", "0.5", "-2").
std::string short_number(double v, int digits = 4);
/// A complex number for labels: "-1 + 1.732j", "-2", "2.5j".
std::string short_complex(double re, double im, int digits = 4);

} // namespace sdomain::render::plot
