// Stability regions in the plane of two parameters by the parameter-space method
// (D-decomposition: Neimark 1948; Ackermann, Robust Control, 2nd ed., ch. 3 and 5).
// A root of a(s; K1, K2) can cross from one half-plane to the other only through
//   the real-root boundary      a(0; K1, K2) = 0            (a root through s = 0),
//   the complex-root boundary   Re a(jw) = Im a(jw) = 0, w > 0 (a pair through +-jw),
//   the infinite-root boundary  a0(K1, K2) = 0              (the degree drops),
// so these curves cut the plane into regions of constant root counts. When every
// coefficient is affine in (K1, K2) the complex-root boundary is traced in w by solving the
// 2x2 linear system Re a(jw) = 0, Im a(jw)/w = 0 for each w (adaptive in w); otherwise it
// is drawn as the part of the curve D_(n-1)(K1, K2) = 0 (Orlando: a pair r, -r) where a has
// roots on the axis. The other two are algebraic curves drawn by marching squares with
// bisection on the cell edges. Each region is labelled with its number of right-half-plane
// roots, counted exactly (stability::count_roots) at a rational sample inside it; the
// stable set is shaded, column by column, with its ends refined by bisection.
//
// One parameter: the gain axis with the stable intervals and the critical values from
// engine/stability's exact decomposition (routh_result::cells).
#pragma once

#include "render/plot_figure.h"
#include "stability/routh.h"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace sdomain::render::plot {

struct region_plot_options {
    std::optional<std::vector<double>> box; ///< x0, x1, y0, y1 (nullopt: chosen)
    std::string title;
    int columns = 241, rows = 181; ///< the sampling grid of the counts and the shading
};

/// `p`: the characteristic polynomial in `s` with coefficients polynomial in x and y
/// (the two parameters). `routh`: its Routh analysis (for the exact conditions), or null.
figure region_figure(const GiNaC::ex& p, const GiNaC::ex& s, const GiNaC::ex& x, const GiNaC::ex& y,
                     const stability::routh_result* routh, const region_plot_options& opt);

/// One parameter: the stable intervals of `routh` (a one-parameter analysis).
figure gain_axis_figure(const stability::routh_result& routh, const region_plot_options& opt);

} // namespace sdomain::render::plot
