// The root-locus picture from a complete `locus` result: the traced branches with arrows
// for increasing |K|, the open-loop poles (x) and zeros (o), the asymptotes from the
// centroid, the break points and the jw crossings marked with their gains, the departure
// and arrival angles at complex poles and zeros. Nothing is computed here that engine/locus
// has not computed; the branches are only cut to the view.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "locus/locus.h"
#include "render/plot_figure.h"

#include <string>

namespace sdomain::render::plot {

/// A design point to mark: a closed-loop pole (upper half-plane; its conjugate is marked
/// too) at the gain K (design --zeta / plot locus --zeta).
struct design_point {
    double re = 0, im = 0;
    double K = 0;
    std::string K_text, s_text; ///< exact, for the data
};

struct locus_plot_options {
    std::string title;
    std::optional<double> zeta;        ///< draw the ray of this damping ratio
    std::vector<design_point> designs; ///< where the locus meets it
};

figure locus_figure(const locus::root_locus& r, const locus_plot_options& opt);

} // namespace sdomain::render::plot
