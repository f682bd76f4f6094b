// Admissible gains for several specifications at once (issue 17 item 2): the set of K > 0
// that keeps the loop 1 + K·L0 stable and meets every spec, with which spec bounds each end
// — the course's compromise ("large K reduces e(∞) but also leads to small ζ and large Mp")
// stated exactly.
//   - stability: the intervals of K between the Nyquist crossing values (exact, Routh-checked,
//     frequency/nyquist.h);
//   - e_ss through the static error constants (course: "Steady-State Errors"): a unit step
//     1/(1 + Kp), a ramp 1/Kv, a parabola 1/Ka with Kp, Kv, Ka linear in K — a bound on K;
//   - Mp and tp of a second-order closed loop without zeros (D(s) of degree 2, N constant):
//     ζ = d1/(2√(d2(d0 + K n0))), ωd² = (d0 + K n0)/d2 − d1²/(4 d2²) — the bounds in closed
//     form (π and ln Mp in them);
//   - otherwise Mp, tp, ts, tr from the exact step response at each gain (response/specs.h):
//     sampled on a geometric grid of K over the stable intervals, each change of verdict
//     bracketed and bisected to 1e-9 (relative) on exact rational gains; exact: false.
#pragma once

#include "core/derivation.h"
#include "core/verification.h"
#include "frequency/open_loop.h"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace sdomain::design {

/// The specifications asked for (each optional); Mp a fraction (0.1 for 10 %).
struct spec_request {
    std::optional<GiNaC::numeric> mp, ts, tr, tp, ess_step, ess_ramp, ess_parabola;
    int band_percent = 2;
};

/// One end of an interval of K.
struct gain_end {
    bool infinite = false;
    GiNaC::ex exact; ///< valid when has_exact
    bool has_exact = true;
    double value = 0;
    bool open = true;
    std::string reason; ///< the spec that puts the end there: "stability", "K > 0", "Mp", ...
};

struct gain_interval_set {
    gain_end lower, upper;
};

/// What one specification alone allows.
struct spec_constraint {
    std::string
        name; ///< "stability", "Mp", "ts", "tr", "tp", "ess_step", "ess_ramp", "ess_parabola"
    GiNaC::ex limit;                    ///< the number asked for (0 for stability)
    std::vector<gain_interval_set> set; ///< K > 0 meeting it (times: where the exact specs hold)
    bool exact = true;
    std::string method;   ///< prose: how the set was found
    bool searched = true; ///< false: not looked at (the exact specs leave no gain already)
    std::vector<std::string> notes;
};

struct admissible_result {
    frequency::open_loop loop;
    GiNaC::ex gain;                     ///< the symbol designed (K), or 1 for a numeric loop (k·G)
    int type = 0;                       ///< of L0
    GiNaC::ex error_constant;           ///< the Kp/Kv/Ka of L0 that e_ss uses (K times it)
    std::vector<spec_constraint> specs; ///< stability first
    std::vector<gain_interval_set> admissible;
    bool exact = true;
    int band_percent = 2;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< --verify
};

/// Throws input_error for a spec out of range (Mp outside [0, 1), a time or an error <= 0)
/// and unsupported_error for loops the Nyquist count refuses (a delay, improper).
admissible_result admissible_gains(const GiNaC::ex& G, const spec_request& req, core::context& ctx,
                                   bool steps);

/// --verify, independently of how the set was found: stability at a gain inside each
/// admissible interval by numeric roots (Eigen), every spec met there, and each end a spec
/// puts: the spec's value equal to its limit (exact ends) or the verdict changing across it
/// (bracketed ends, 1e-6 either side).
core::verification verify_admissible(const admissible_result& r, const core::context& ctx);

} // namespace sdomain::design
