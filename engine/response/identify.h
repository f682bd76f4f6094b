// First- and second-order identification of a transfer function C(s)/R(s), from any
// equivalent form: K/(T s + 1), wn^2/(s^2 + 2 zeta wn s + wn^2), K/(J s^2 + F s + K), the
// PD form (Kp + Kd s)/(J s^2 + (F + Kd) s + Kp), velocity feedback K/(J s^2 + (F + K Kh) s
// + K) ... The denominator is compared with the standard one (Ogata, Modern Control
// Engineering, 5th ed., §5-3) in the course's convention, a0 the LEADING coefficient:
// a0 s^2 + a1 s + a2 gives wn^2 = a2/a0, 2 zeta wn = a1/a0, so wn = sqrt(a2/a0),
// zeta = a1/(2 sqrt(a0 a2)), sigma = zeta wn, wd = wn sqrt(1 - zeta^2).
// Symbolic where the coefficients are; the damping class is decided under the assumptions
// or split into cases.
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/transfer_function.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::response {

/// "undamped", "underdamped", "critically damped", "overdamped", "unstable" (negative
/// damping or a pole at or right of 0), or "" when the assumptions leave it open.
struct class_case {
    std::string condition, condition_latex;
    std::string cls;
};

struct first_order {
    GiNaC::ex T;           ///< time constant a1/a0
    GiNaC::ex K;           ///< DC gain b0/a0
    GiNaC::ex c0;          ///< c(0+) of the unit-step response (b1/a1; 0 when canonical)
    GiNaC::ex cT;          ///< c(T) = K - (K - c0)/e (1 - e^-1 = 0.632 for K/(Ts+1), K = 1)
    GiNaC::ex slope;       ///< initial slope (K - c0)/T
    GiNaC::ex half_life;   ///< T ln 2: the transient halves every T ln 2
    GiNaC::ex impulse_c0;  ///< K/T: c(0+) of the unit-impulse response, its peak
    bool canonical = true; ///< the numerator is a constant
    bool stable = true;    ///< T > 0 known (false: not known or not)
};

struct second_order {
    GiNaC::ex a0, a1, a2; ///< the denominator a0 s^2 + a1 s + a2 (a0 leading, as the course)
    GiNaC::ex wn, zeta, sigma, wd;
    bool has_wd = false;    ///< wd is real: underdamped, or open (then valid when underdamped)
    GiNaC::ex K;            ///< DC gain
    GiNaC::ex discriminant; ///< a1^2 - 4 a0 a2: its sign decides the class
    GiNaC::ex damping;      ///< 2 zeta wn = a1/a0 (its sign: the damping's)
    int damping_sign = 1;   ///< decided_sign of `damping` (2: open)
    std::string cls;        ///< "" when open
    std::vector<class_case> cases;
    /// The damping is open but known >= 0: zeta = 0 (undamped) is a case of its own, the
    /// others hold under positive damping (0 < zeta < 1, zeta = 1, zeta > 1).
    bool undamped_split = false;
    GiNaC::ex damping_param, damping_zero; ///< the damping is 0 at damping_param = damping_zero
    std::string zero_condition, zero_condition_latex;         ///< "zeta == 0"
    std::string positive_condition, positive_condition_latex; ///< "zeta > 0"
    bool canonical = true; ///< the numerator is a constant
    std::vector<GiNaC::ex> zeros;
    /// The first peak of the unit-impulse response of an underdamped canonical system (the
    /// course's t0 = tan^-1(sqrt(1 - zeta^2)/zeta)/wd = acos(zeta)/wd and
    /// c(t0) = K wn exp(-zeta acos(zeta)/sqrt(1 - zeta^2))).
    bool has_impulse_peak = false;
    GiNaC::ex impulse_t0, impulse_peak;
};

struct identification {
    int order = 0; ///< degree of the denominator (after cancellation)
    bool has_first = false, has_second = false;
    first_order first;
    second_order second;
    std::vector<std::string> notes;
};

/// Identify G = N/D (cancelled). Orders other than 1 and 2 give only `order`.
identification identify(const core::rational_function& g, const core::context& ctx);

/// Append the derivation: the comparison with the standard form, each formula with its
/// substitution, the class (the course's order: wn, zeta, then the poles -sigma +- j wd).
/// `input` ("step", "ramp", "impulse", ...) picks the first-order facts that belong to it.
void identification_steps(const identification& id, const core::context& ctx, core::derivation& d,
                          const std::string& input = "step");

} // namespace sdomain::response
