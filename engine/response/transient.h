// The transient specifications of a step response, found on its closed form (DESIGN.md §6
// "Transient specs"): y(t) = c(t)/c(oo) as compiled modes is scanned on a grid fine
// relative to the fastest mode still alive (1/10 of its time constant, so each cell holds
// at most one extremum), every level crossing and every extremum is bracketed by a sign
// change of y - L or of y' and refined by Brent's method (Brent, Algorithms for
// Minimization without Derivatives, 1973, ch. 4) to machine precision. The scan ends where
// the envelope sum |c| t^k e^(Re p t) has fallen below 1e-10, after which neither an
// overshoot nor a band crossing can occur.
#pragma once

#include "response/mode_sum.h"

#include <optional>

namespace sdomain::response {

struct transient_times {
    double band = 0.02;                   ///< the settling band, a fraction of the final value
    double y0 = 0;                        ///< y(0+) (non-zero when G is not strictly proper)
    std::optional<double> td;             ///< first y >= 1/2
    std::optional<double> t10, t90, t100; ///< first y >= 0.1, 0.9, 1
    std::optional<double> tp;             ///< first peak above the final value
    double y_tp = 0;                      ///< y(tp)
    double overshoot = 0;                 ///< y(tp) - 1, the course's Mp (0 without a peak)
    double overshoot_max = 0;             ///< the largest y - 1 over all peaks (>= overshoot)
    std::optional<double> t_max;          ///< where the largest overshoot is
    double ts = 0;                        ///< last entry into |y - 1| <= band
    double t_end = 0;                     ///< the scan ended here
    long cells = 0;                       ///< grid cells scanned
};

/// The times of a normalised step response (y.constant() == 1, every mode decaying, no
/// delays). Throws unsupported_error when the grid would need more than 5e7 cells.
transient_times find_transient_times(const mode_sum& y, double band);

/// A root of f in [a, b] with f(a), f(b) of opposite signs (or one of them zero), to
/// machine precision (Brent's zeroin).
template <class F> double brent_root(F f, double a, double b, double fa, double fb);

} // namespace sdomain::response

#include "response/brent.inl"
