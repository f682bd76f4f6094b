// Transient specifications of the unit-step response of a stable system of any order, with
// zeros, any DC gain and a dead time (course: "Transient Response Specifications"):
//   td  delay time, first reach of 50% of the final value
//   tr  rise time, 0-100% when the response overshoots, 10-90% otherwise (both reported)
//   tp  peak time, the first peak above the final value
//   Mp  maximum overshoot (c(tp) - c(oo))/c(oo) at that peak, a fraction (and in %); when
//       a later peak overshoots more (higher-order systems, zeros), Mp_max and t_max give
//       the largest overshoot and its time beside the course's tp and Mp
//   ts  settling time, the last entry into the +-2% (or 5%) band
// Values come from the exact closed form c(t) = L^-1[G(s)/s] (laplace::inverse_laplace,
// compiled modes) by bracketing and Brent refinement (transient.h), never from a sampled
// simulation. The formulas of the canonical first- and second-order systems are given
// beside them: tp = pi/wd, Mp = exp(-zeta pi/sqrt(1 - zeta^2)), tr = (pi - acos zeta)/wd,
// ts ~ 4/(zeta wn) (2%) or 3/(zeta wn) (5%), td ~ (1 + 0.7 zeta)/wn (Ogata §5-3); first
// order: td = T ln 2, tr = T ln 9, ts = T ln 50 (2%) or T ln 20 (5%). With symbolic
// parameters the formulas alone are given.
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/transfer_function.h"
#include "core/verification.h"
#include "laplace/inverse.h"
#include "laplace/modes.h"
#include "response/identify.h"
#include "response/poles.h"
#include "response/transient.h"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace sdomain::response {

struct specs_options {
    int band_percent = 2; ///< 2 or 5
    bool steps = true;
};

/// One specification: the number from the closed form, the exact formula where one exists
/// (with the system's numbers substituted), an approximation where the course gives one.
struct spec_value {
    std::optional<double> value;
    bool has_formula = false;
    GiNaC::ex formula;           ///< exact, in the parameters or numbers
    std::string formula_general; ///< in zeta, wn, wd, sigma, T: "pi/wd"
    std::string formula_general_latex;
    std::string formula_substituted, formula_substituted_latex; ///< the values put in
    bool has_approx = false;
    GiNaC::ex approx;
    std::string approx_general, approx_general_latex;
    std::string approx_substituted, approx_substituted_latex;
    std::string note; ///< why there is no value / what the formula assumes
};

/// A point of the step response worth marking on a plot (times include the dead time).
struct plot_mark {
    std::string name; ///< "td", "t10", "t90", "t100", "tp", "tmax" (the largest peak), "ts"
    double t = 0;
    double c = 0; ///< c(t) there (the level for crossings)
};

struct specs_result {
    GiNaC::ex G;
    core::tf_result tf;
    int order = 0;
    int band_percent = 2;
    double band = 0.02;
    identification id;
    /// zeta, wn, wd, sigma, class: of the second-order system, or of the dominant pair
    bool has_damping = false;
    bool from_dominant = false;
    GiNaC::ex zeta, wn, wd, sigma;
    bool has_wd = false;
    std::string cls;
    std::vector<class_case> class_cases;
    GiNaC::ex time_constant; ///< first order (or a dominant real pole): T
    bool has_time_constant = false;
    std::vector<pole_location> poles;
    stability_verdict stability;
    dominant_result dominant;
    GiNaC::ex final_value; ///< c(oo) = G(0), exact
    GiNaC::ex delay;       ///< dead time (0: none)
    bool numeric = false;  ///< values were computed (no parameters)
    bool exact = true;     ///< the closed form is exact (false: numeric poles)
    spec_value td, tr, tp, Mp, ts; ///< Mp at tp (the first peak)
    /// The largest overshoot and its time, set only when it is at a later peak than tp and
    /// larger than Mp (otherwise Mp is the largest).
    std::optional<double> Mp_max, t_max;
    std::string tr_definition; ///< "0-100%" or "10-90%"
    std::optional<double> tr_0_100, tr_10_90;
    // What a plot needs: the closed form, its modes, the marks, the band.
    laplace::inverse_result step_response; ///< c(t) without the dead time
    laplace::compiled_modes modes;         ///< c(t) with the dead time
    double final_value_number = 0;
    transient_times times; ///< of c/c(oo), without the dead time
    std::vector<plot_mark> marks;
    double t_plot = 0; ///< a span that shows the settling
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

/// Throws unsupported_error for unstable or marginally stable systems (naming the poles),
/// improper ones, G(0) = 0, and systems of order >= 3 with parameters.
specs_result analyze_specs(const GiNaC::ex& G, const core::context& ctx,
                           const specs_options& opt = {});

/// --verify: every time checked against the closed form by evaluation (c at the levels, a
/// zero derivative at tp, the band edge at ts and inside it afterwards on a fine grid).
core::verification verify_specs(const specs_result& r);

} // namespace sdomain::response
