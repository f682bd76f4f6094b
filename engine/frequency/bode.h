// The Bode construction, exact (issue 16 item 4; DESIGN.md §3 `bode`). G(s) is written in
// Bode form
//   G(s) = K_B s^(-N) prod (1 + s/w_i)^(+-1) prod (1 + 2 zeta s/wn + s^2/wn^2)^(+-1) e^(-T s)
// (a right-half-plane real factor as 1 - s/w_i, a right-half-plane pair with zeta < 0), and
// from it: the corner frequencies, the straight-line magnitude (segments with their slopes in
// dB/decade and their levels), the straight-line phase (Nise's approximation: a first-order
// factor goes linearly in log w from 0 at w_c/10 to +-90 degrees at 10 w_c, a quadratic from 0
// at wn/10 to +-180 degrees at 10 wn; an undamped pair jumps by +-180 degrees at wn), the
// resonance of each underdamped pole pair and the bandwidth of the unity loop G/(1 + G).
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/verification.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::frequency {

/// One corner: a real pole/zero |p| (factor "real") or a quadratic pair wn, zeta ("quadratic").
struct bode_corner {
    GiNaC::ex omega; ///< exact (or a float when the root was numeric)
    double omega_value = 0;
    bool pole = true;       ///< kind: pole or zero
    bool quadratic = false; ///< factor: "quadratic" (a complex or imaginary pair)
    int multiplicity = 1;   ///< of the factor
    int order = 1;          ///< degree in s: multiplicity (real) or 2 multiplicity (quadratic)
    GiNaC::ex zeta;         ///< quadratic only (negative: right half-plane; 0: on the jw-axis)
    double zeta_value = 0;
    bool right_half_plane = false; ///< phase of the opposite sign
    bool exact = true;
    GiNaC::ex factor; ///< the Bode-form factor, e.g. 1 + s/10, s^2/100 + s/25 + 1
    std::string factor_text, factor_latex; ///< as the course writes it: 1 + s/10
    int slope_change = 0;                  ///< dB/decade added at the corner (+-20 order)
    int phase_change = 0;                  ///< degrees the factor adds from low to high frequency
};

/// A straight-line magnitude segment on [from, to] ("oo" for the last to).
struct magnitude_segment {
    GiNaC::ex from, to; ///< to is infinity for the last
    bool to_infinite = false;
    int slope = 0; ///< dB/decade
    /// The asymptote's |G| at `from` (exact, |K_B| with a parameter), its dB value (NaN for
    /// from = 0 or a parameter); the same at `to` for a finite end.
    GiNaC::ex from_magnitude, to_magnitude;
    double from_db = 0, to_db = 0;
    bool from_db_known = false, to_db_known = false;
};

/// A straight-line phase segment: linear in log10 w from `from` to `to`.
struct phase_segment {
    GiNaC::ex from, to;
    bool to_infinite = false;
    GiNaC::ex from_phase, to_phase; ///< degrees, exact
    double from_phase_value = 0, to_phase_value = 0;
    GiNaC::ex slope; ///< degrees per decade (0 on the flat pieces)
    double slope_value = 0;
    bool jump = false; ///< from == to: an undamped pair's step of +-180 degrees
};

/// The resonance of an underdamped pole pair, 0 < zeta < 1/sqrt(2).
struct bode_resonance {
    GiNaC::ex omega_n, zeta;
    GiNaC::ex omega_r; ///< wn sqrt(1 - 2 zeta^2)
    GiNaC::ex M_r;     ///< 1/(2 zeta sqrt(1 - zeta^2)): the factor's own peak
    double omega_r_value = 0, M_r_value = 0, M_r_db = 0;
    bool exact = true;
};

/// A crossing of |T(jw)|^2 = |T(0)|^2/2.
struct bandwidth_root {
    GiNaC::ex omega; ///< exact (radicals), or the value as a float
    double omega_value = 0;
    bool exact = true;
    GiNaC::ex factor;     ///< the irreducible factor of the equation in x it is a root of
    GiNaC::ex x_lo, x_hi; ///< its isolating interval in x (Sturm), before refinement
};

struct bode_bandwidth {
    bool computed = false;
    std::string reason; ///< why it is skipped (prose)
    GiNaC::ex T;        ///< closed loop N/(N + D)
    GiNaC::ex T0;       ///< T(0)
    GiNaC::ex equation; ///< the polynomial in x = w^2 whose positive roots are listed
    std::vector<bandwidth_root> crossings; ///< sorted; the first is the bandwidth
    int closed_loop_degree = 0;            ///< of N + D, counted stable exactly (root_count.h)
};

struct bode_result {
    GiNaC::ex G;         ///< as given (rational part times the delay)
    GiNaC::ex bode_gain; ///< K_B = lim s^N G(s)
    double bode_gain_value = 0;
    bool bode_gain_numeric = true; ///< no parameter in K_B
    int bode_gain_sign = 1;        ///< -1, 1, 0 when a parameter leaves it open (taken > 0)
    int type = 0;                  ///< N: poles at the origin minus zeros at the origin
    GiNaC::ex delay = 0;           ///< T of e^(-Ts)
    GiNaC::ex bode_form;           ///< K_B s^(-N) prod factors (delay apart), normalised
    std::string bode_form_text, bode_form_latex; ///< the same as written: 1/(s*(1 + s/10))
    std::vector<bode_corner> corners;            ///< sorted by omega
    std::vector<magnitude_segment> magnitude;
    std::vector<phase_segment> phase;
    int low_slope = 0, high_slope = 0; ///< dB/decade
    GiNaC::ex low_phase, high_phase;   ///< degrees (the delay's -wT apart)
    GiNaC::ex low_magnitude_at_1;      ///< |K_B|: the low-frequency line at w = 1
    double low_db_at_1 = 0;
    /// The low-frequency line in dB as a function of omega: 20 log10|K_B| - 20 N log10(omega).
    GiNaC::ex low_line_db;
    bool low_db_known = false;
    std::vector<bode_resonance> resonances;
    bode_bandwidth bandwidth;
    bool exact = true;        ///< every corner exact
    core::verification check; ///< --verify
    std::vector<std::string> notes;
    core::derivation steps;
};

/// --verify: the Bode form times the delay equals G (exactly, or at sample points for numeric
/// corners); |G(jw)| in dB meets the first and last straight lines six decades beyond the
/// corners; each bandwidth crossing has |T(jw)| = |T(0)|/sqrt(2). Without parameters only.
core::verification verify_bode(const bode_result& r, const core::context& ctx);

/// Throws input_error when G is not rational in s (times a delay), unsupported_error when a
/// parameter enters a corner frequency (a parameter may only be a gain).
bode_result analyze_bode(const GiNaC::ex& G, const core::context& ctx, bool steps = true);

} // namespace sdomain::frequency
