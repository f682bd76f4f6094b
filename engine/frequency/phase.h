// The phase of L(jω) as a continuous function of ω >= 0: the exact sum of each factor's
// contribution, never unwrapped from samples (DESIGN.md §6):
//   a pole at the origin −90° (a zero +90°), per multiplicity;
//   a real pole p < 0: −atan(ω/|p|); a right-half-plane pole p > 0: −(180° − atan(ω/p));
//   a complex pair s² + a s + b (a > 0): −(90° + atan((ω² − b)/(aω))), continuous through
//   ω = √b (the two-argument angle of b − ω² + jaω); a > 0 changes to a < 0 with the sign;
//   an imaginary-axis pair s² + ω0²: −180° past ω0 (the indentation to the right of the
//   pole turns the phase by −180°);
//   a delay e^(−Ts): −ωT; and the gain's sign, chosen so that the phase at ω → 0+ of the
//   factors other than those at the origin lies in [−180°, 180°).
#pragma once

#include "frequency/open_loop.h"

#include <ginac/ginac.h>

#include <complex>
#include <vector>

namespace sdomain::frequency {

struct phase_term {
    enum kind_t { gain_sign, origin, real_root, complex_pair, axis_pair, delay } kind = gain_sign;
    bool zero = false; ///< a zero (adds phase) or a pole (subtracts)
    int multiplicity = 1;
    GiNaC::ex root;    ///< real_root: the root; pairs: the root with positive imaginary part
    GiNaC::ex a, b;    ///< pairs: the real factor s² + a·s + b
    bool exact = true; ///< false: the root is a numeric approximation
    std::complex<double> approx;   ///< the root's value
    GiNaC::ex contribution;        ///< radians, an expression in ω valid for ω > 0
    double at(double omega) const; ///< the contribution in radians (ω >= 0)
};

struct phase_function {
    std::vector<phase_term> terms;
    GiNaC::ex expr;                ///< the sum in radians, an expression in ω (ω > 0)
    bool exact = true;             ///< false when some root is numeric
    double low = 0;                ///< the limit at ω → 0+ (radians)
    double at(double omega) const; ///< radians, continuous in ω > 0 (jumps only at axis poles)
    double degrees(double omega) const;
};

/// The phase of L = k·L0·e^(−Ts) for k > 0 (a symbolic gain taken positive).
phase_function continuous_phase(const open_loop& loop, const GiNaC::ex& omega,
                                const core::context& ctx);

} // namespace sdomain::frequency
