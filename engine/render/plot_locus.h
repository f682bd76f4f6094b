// The root-locus picture from a complete `locus` result: the traced branches with arrows
// for increasing |K|, the open-loop poles (x) and zeros (o), the asymptotes from the
// centroid, the break points and the jw crossings marked with their gains, the departure
// and arrival angles at complex poles and zeros. Nothing is computed here that engine/locus
// has not computed; the branches are only cut to the view.
#pragma once

#include "locus/locus.h"
#include "render/plot_figure.h"

#include <string>

namespace sdomain::render::plot {

struct locus_plot_options {
    std::string title;
};

figure locus_figure(const locus::root_locus& r, const locus_plot_options& opt);

} // namespace sdomain::render::plot
