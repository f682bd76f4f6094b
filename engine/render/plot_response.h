// Time-response pictures: the step, impulse or ramp response of one or more systems drawn
// from their compiled closed forms (response::mode_sum: the exact c(t) as a list of modes,
// sampled by the recurrence of DESIGN.md §5, never by evaluating an expression per point).
// A step response of one system carries the course's marks: the final value, the +-2% (5%)
// band, td, tr, tp with Mp and ts from response::analyze_specs, and on request the envelope
// 1 +- e^(-zeta wn t)/sqrt(1 - zeta^2) of an underdamped second-order system.
#pragma once

#include "render/plot_figure.h"
#include "response/specs.h"
#include "response/time_response.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::render::plot {

/// One system of the picture: its closed form, with the specs when they exist (stable step
/// responses with a non-zero final value).
struct response_system {
    std::string label;      ///< legend entry
    std::string expression; ///< G in canonical text
    response::mode_sum c;   ///< the smooth part of c(t)
    int impulses = 0;       ///< impulses of c(t) not drawn (an improper G times R)
    std::optional<double> final_value;
    const response::specs_result* specs = nullptr; ///< step responses: marks and values
    std::string specs_note;                        ///< why there are no specs
    /// zeta, wn of an underdamped canonical second-order system (for --envelope)
    std::optional<double> zeta, wn;
    /// The time this system needs to settle (its step response's span, specs t_plot, or the
    /// slowest pole's 8 time constants): a family's time axis is chosen from these.
    double span = 0;
    /// e(oo) = lim (r - c), when finite (a ramp response's steady-state lag), and its exact text
    std::optional<double> final_error;
    std::string final_error_exact;
    std::string final_error_symbolic; ///< before --subs: "T" (the label reads e_ss = T = 2)
};

/// A specification drawn on a step response: its limit (a level for Mp, a time for the
/// others) and whether the response meets it (design::check_specs).
struct spec_limit {
    std::string name; ///< "Mp", "ts", "tp", "tr"
    double limit = 0;
    std::optional<double> value;
    bool met = false;
};

struct response_plot_options {
    std::string input = "step"; ///< step, impulse, ramp
    int band_percent = 2;
    bool band = true;  ///< the settling band (one step response)
    bool marks = true; ///< td, tr, tp, ts (one step response)
    bool envelope = false;
    double tmax = 0; ///< 0: from the systems (specs' span, or the slowest pole)
    std::string title;
    int samples = 600;
    std::vector<spec_limit> limits; ///< one step response: the specs to mark
};

/// `tmax_hint`: a span from the engine (default_tmax) used when no specs give one.
figure response_figure(const std::vector<response_system>& systems,
                       const response_plot_options& opt, double tmax_hint);

} // namespace sdomain::render::plot
