// Gain and phase margins, exactly (DESIGN.md §3 margins, §6):
//   phase crossovers: the real-axis crossings of L(jω) on the negative side, each with its
//   gain margin −1/L(jω) (the factor by which the gain may grow before a closed-loop root
//   reaches the crossing); crossings of the positive side bound how far the gain may be
//   lowered or negated (the downward margin);
//   gain crossovers: the positive roots of |N(jω)|² − |D(jω)|² = 0 (a polynomial in ω²),
//   each with its phase margin 180° + ∠L(jω) and delay margin PM/ω;
//   the governing margins: the interval of gain factors k around k = 1 for which the closed
//   loop of k·L is stable (from the Nyquist count, nyquist.h), and the smallest phase margin;
//   with a symbolic gain K: GM(K) = −1/(K·L0(jω_pc)) for K > 0, the crossovers not depending
//   on K; it equals the Routh critical gain over K.
//   A delay makes the phase crossovers transcendental: bracketed on the exact continuous
//   phase and refined by Brent (exact: false); the gain crossovers stay exact.
#pragma once

#include "core/derivation.h"
#include "core/verification.h"
#include "frequency/crossings.h"
#include "frequency/nyquist.h"
#include "frequency/open_loop.h"
#include "frequency/phase.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::frequency {

struct phase_crossover {
    algebraic_value omega;
    algebraic_value value;        ///< L0(jω) (real; times K for a symbolic gain)
    GiNaC::ex gain_margin;        ///< −1/L(jω): a number, or an expression in K
    double gain_margin_value = 0; ///< of −1/L0(jω) (the critical gain for a symbolic K)
    double gain_margin_db = 0;    ///< 20 log10 of gain_margin_value
    bool exact = true;            ///< false for a delay's transcendental crossover
};

struct gain_crossover {
    algebraic_value omega;
    double phase_deg = 0;         ///< ∠L(jω), continuous
    double phase_margin = 0;      ///< degrees, 180° + ∠L(jω) reduced to (−180°, 180°]
    GiNaC::ex phase_margin_exact; ///< radians, when ω is exact (else 0 and has_exact false)
    bool has_exact = false;
    double delay_margin = 0; ///< seconds: the PM in radians (taken in [0, 2π)) over ω
};

struct margins_result {
    open_loop loop;
    axis_split split;
    phase_function phase;
    std::vector<phase_crossover> phase_crossovers;   ///< L(jω) < 0
    std::vector<phase_crossover> positive_crossings; ///< L(jω) > 0 (downward margins)
    std::vector<gain_crossover> gain_crossovers;     ///< numeric gain only
    core::qpoly gain_crossover_polynomial;           ///< A(u) − M(u) (u = ω²), numeric gain

    /// The governing margins. gain_margin: the factor to the nearest instability above 1
    /// ("oo": none); gain_margin_lower: the factor below 1 (0 when the gain can go to zero,
    /// negative when it can even be negated down to it; "oo" none).
    bool gain_margin_infinite = true;
    GiNaC::ex gain_margin;
    double gain_margin_value = 0, gain_margin_db = 0;
    std::string gain_margin_reason; ///< why "oo" (or why none)
    bool gain_margin_none = false;  ///< no stable gain to measure a margin from (symbolic K)
    bool lower_margin_unbounded = true;
    GiNaC::ex gain_margin_lower;
    double gain_margin_lower_value = 0;
    bool phase_margin_infinite = true;
    double phase_margin = 0, phase_margin_omega = 0, delay_margin = 0;
    std::string phase_margin_reason;
    std::optional<bool> stable; ///< the closed loop (nullopt: depends on K)

    /// Symbolic gain K: the stable intervals of K (from the Nyquist count over K) and the
    /// Routh analysis of the characteristic polynomial, which must agree.
    std::vector<gain_interval> gain_ranges;
    /// Symbolic gain: the phase margin as a function of K, at K values across the first
    /// stable range (each exact: the roots of K²|N(jω)|² − |D(jω)|², the smallest PM).
    struct pm_point {
        double K = 0, omega = 0, phase_margin = 0, delay_margin = 0;
    };
    std::vector<pm_point> phase_margin_curve;
    bool routh_agrees = true;
    bool exact = true;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< filled by --verify
};

struct margins_options {
    bool steps = false;
};

margins_result analyze_margins(const GiNaC::ex& G, const GiNaC::ex& H, core::context& ctx,
                               const margins_options& opt);

} // namespace sdomain::frequency
