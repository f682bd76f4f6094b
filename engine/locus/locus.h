// The `locus` analysis: the root locus of A(s) + K*B(s) = 0 with every construction rule
// computed exactly, the branches traced numerically, the angle and magnitude criteria
// at a test point, and the derivation as the course writes it.
//
// The result is complete for drawing (engine/render plots it without computing):
// branches as complex points with their gains, the asymptote lines (centroid and
// angles), the marked points (poles, zeros, break points, jw crossings) and a view box.
#pragma once

#include "core/derivation.h"
#include "core/verification.h"
#include "locus/criterion.h"
#include "locus/loop.h"
#include "locus/rules.h"
#include "locus/trace.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::locus {

struct locus_options {
    int sign = 1;        ///< +1: the root locus (K >= 0); -1: the complementary locus (--negative)
    int steps = 400;     ///< gain steps of the trace
    double gain_end = 0; ///< |K| at the end of the trace; 0 chooses it
    bool trace = true;   ///< trace the branches
    std::optional<GiNaC::ex> at; ///< test point s0 (--at)
};

/// Largest number of gain steps accepted.
constexpr int max_locus_steps = 200000;

/// A rectangle of the s-plane that holds every marked point with a margin.
struct view_box {
    double xmin = -1, xmax = 1, ymin = -1, ymax = 1;
};

struct root_locus {
    loop_form loop;
    /// The open loop as the headline shows it (steps.h: headline_loop): the student's own
    /// factored form, K/(s*(s + 1)*(s + 2)), not the expanded K*B/A.
    GiNaC::ex headline;
    GiNaC::ex s; ///< the context's s
    /// The equivalent loop K*numerator/denominator, A + K*B and B*A' - B'*A in s.
    GiNaC::ex numerator, denominator, characteristic, break_polynomial;
    int sign = 1;
    int n = 0, m = 0;                             ///< open-loop poles, zeros
    std::vector<algebraic_point> poles, zeros;    ///< distinct, with multiplicities
    bool exact = true;                            ///< every pole and zero exact
    std::vector<axis_segment> segments;           ///< rule 3
    asymptote_rule asymptotes;                    ///< rules 4, 5
    break_rule breaks;                            ///< rule 6
    jw_rule jw;                                   ///< jw crossings (every sign of K)
    std::vector<angle_rule> departures, arrivals; ///< rule 7
    locus_problem problem;                        ///< the numeric data the trace used
    bool traced = false;
    trace_result trace;
    std::optional<point_test> at;
    view_box view;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< filled by verify_locus (--verify)
};

/// Everything for the loop. Throws input_error for a bad option (fewer than 1 step) and
/// unsupported_error over a limit (more than max_locus_steps).
root_locus analyze_locus(const loop_form& loop, core::context& ctx, const locus_options& opt);

/// --verify: break points are roots of B*A' - B'*A with K = -A/B; jw crossings satisfy
/// A(jw) + K*B(jw) = 0; traced points satisfy A + K*B = 0 (relative residual <= 1e-9);
/// each evaluated independently in 40-digit floats from the exact values.
core::verification verify_locus(const root_locus& r);

} // namespace sdomain::locus
