// The Nyquist criterion without sampling (DESIGN.md §6 "Nyquist count without sampling"):
// N, the clockwise encirclements of −1 by L(s) as s runs up the imaginary axis (small
// semicircles to the right of the poles on it) and back along the infinite semicircle, is
// the signed number of times the curve crosses the ray (−∞, −1):
//   - at each exact real-axis crossing ω > 0 with L(jω) < −1, the direction in which Im L
//     passes through zero (counted twice: ω and −ω cross alike), and at ω = 0 and ω = ∞;
//   - on each indentation around a pole jω0 of multiplicity m, whose image is an arc at
//     infinity turning clockwise by m·180°: its crossings of the negative real axis, found
//     from the quadrants of L just below and just above ω0 (exact signs of R and I).
// Z = N + P (P: open-loop poles with Re s > 0, by the exact root counter) is checked
// against the Routh count of the characteristic polynomial D + K·N.
// With a symbolic gain K the point −1/K moves along the real axis: N and Z are constant
// between the crossing values, so the count is given per interval of K.
#pragma once

#include "core/derivation.h"
#include "core/verification.h"
#include "frequency/crossings.h"
#include "frequency/open_loop.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::frequency {

/// An indentation around a pole jω0 (ω0 >= 0) of L on the imaginary axis.
struct indentation {
    algebraic_value omega;
    int multiplicity = 1;
    /// The arc's image, at infinity: its angle (degrees) where it begins and ends; it turns
    /// clockwise by 180°·multiplicity.
    double start_deg = 0, end_deg = 0;
    /// Its crossings of the negative real axis (with the arc at −jω0 for ω0 > 0).
    int encirclements = 0;
};

/// An interval of the gain factor k (L = k·L0): open ends are the crossing values −1/v.
struct gain_interval {
    bool lower_infinite = false, upper_infinite = false;
    GiNaC::ex lower, upper; ///< exact where the crossing value is
    double lower_value = 0, upper_value = 0;
    int N = 0, Z = 0;    ///< the count inside the interval
    bool stable = false; ///< Z = 0
    int routh_rhp = 0;   ///< the Routh count at a gain inside
    double sample = 0;   ///< that gain
};

struct nyquist_result {
    open_loop loop;
    axis_split split;
    int P = 0;                            ///< open-loop poles with Re s > 0
    int axis_poles = 0;                   ///< open-loop poles on the imaginary axis (with mult.)
    std::vector<axis_crossing> crossings; ///< ω >= 0, increasing
    bool crosses_at_infinity = false;     ///< biproper: L(∞) real non-zero
    double value_at_infinity = 0;
    std::vector<indentation> indentations;

    /// Numeric gain: the count at k = 1.
    std::optional<int> N, Z; ///< nullopt when the curve passes through −1
    bool through_minus_one = false;
    double through_omega = 0;        ///< where it does
    int routh_rhp = 0, routh_jw = 0; ///< the characteristic polynomial's Routh count
    bool routh_agrees = true;

    /// Every interval of the real gain factor k (both signs; k = 1 is in one of them); for
    /// a symbolic gain these are the intervals of K.
    std::vector<gain_interval> ranges;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< filled by --verify
};

struct nyquist_options {
    bool steps = false;
};

nyquist_result analyze_nyquist(const GiNaC::ex& G, const GiNaC::ex& H, core::context& ctx,
                               const nyquist_options& opt);

/// The quadrant 0 (+,+), 1 (−,+), 2 (−,−), 3 (+,−) of a point with real and imaginary
/// parts of signs sr, si (non-zero).
int quadrant(int sr, int si);
/// The signed crossings of the negative real axis by a path at infinity that turns by
/// about −m·180° (an indentation's image) from quadrant `from` to quadrant `to`.
int arc_crossings(int from, int to, int m);

/// The count for an already built loop (margins uses it for the governing margins). With
/// `routh_every_range` false a numeric loop is checked by Routh at k = 1 only (each range's
/// routh_rhp is then its Z).
nyquist_result count_encirclements(const open_loop& loop, bool steps,
                                   bool routh_every_range = true);

} // namespace sdomain::frequency
