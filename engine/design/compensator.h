// Lead and lag compensators by the root locus (issue 17 item 4).
//
// Lead: the desired dominant pole s0 = −ζωn + jωn√(1 − ζ²) (or given), the angle of G at s0
// as the course writes it (φ_i of the zeros minus θ_i of the poles), the angle deficiency
// φ = −180° − ∠G(s0) the compensator Gc(s) = K (s + z)/(s + p) must add, the zero and pole by
// the bisector construction (or the zero given, the pole from the angle condition), K by the
// magnitude criterion |Gc(s0) G(s0)| = 1, and the closed loop at that K: its characteristic
// polynomial divided by (s − s0)(s − s̄0) leaves no remainder (s0 is a closed-loop pole,
// exactly), the other poles, dominance, the step specs.
//
// Exactness: s0 has its real and imaginary parts in Q(√d) (ζ, ωn rational); the bisector
// needs one more square root, |s0 · (−D(s0) N(s̄0))|, so every number of the design (z, p, K,
// the closed loop's coefficients) is computed exactly in Q(√d)(√e), e ∈ Q(√d), with an exact
// zero and sign test there.
//
// Lag: the static error constant needed (Kv = 1/e_ss for a ramp), the one at the loop's gain,
// β = needed/now, the pair zero −z (default z = |Re s0|/10) and pole −z/β, the angle it costs
// at s0, and the closed loop (numeric roots: the lag moves s0 a little off its place).
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/verification.h"
#include "frequency/crossings.h"
#include "frequency/open_loop.h"
#include "response/specs.h"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace sdomain::design {

/// An angle: the exact value in radians where one is known (π/6, π − atan(√3/5)), and
/// degrees as a float.
struct angle_value {
    GiNaC::ex exact; ///< radians
    bool has_exact = false;
    double deg = 0;
    /// Degrees for people: the exact multiple of π in degrees (30), else the float.
    GiNaC::ex degrees_shown() const;
};

/// The angle one pole or zero of G contributes at s0 (the course's θ_i, φ_i).
struct angle_term {
    bool is_zero = false; ///< a zero (φ_i, counted +) or a pole (θ_i, counted −)
    GiNaC::ex root;       ///< the pole or zero of G (exact or numeric)
    GiNaC::ex factor;     ///< s0 − root, the vector from the root to s0
    angle_value angle;    ///< ∠(s0 − root)
    int multiplicity = 1;
};

struct lead_request {
    GiNaC::ex zeta, wn;            ///< --zeta --wn (both) or
    std::optional<GiNaC::ex> at;   ///< --at S0
    std::optional<GiNaC::ex> zero; ///< --zero z: the compensator zero at s = −z
};

struct lead_result {
    frequency::open_loop loop;
    lead_request request;
    GiNaC::ex s0;                  ///< the desired pole (upper half-plane), exact
    std::vector<angle_term> terms; ///< sorted: zeros first, then poles, by printed form
    angle_value angle_G;           ///< ∠G(s0) (in (−360°, 0°] as the sum is written)
    angle_value deficiency;        ///< φ in (−180°, 180°]
    angle_value theta;             ///< ∠s0 (the line from the origin to s0)
    bool lead_needed = false;      ///< φ > 0
    bool designed = false;         ///< a zero, pole and K were found
    std::string method;            ///< "bisector", "zero" or "gain" (φ = 0)
    frequency::algebraic_value zero, pole, K; ///< z, p (Gc = K (s + z)/(s + p)), K
    angle_value zero_angle, pole_angle;       ///< ∠(s0 + z), ∠(s0 + p)
    GiNaC::ex compensator;                    ///< K*(s + z)/(s + p), exact where possible
    GiNaC::ex magnitude_G;                    ///< |G(s0)|, exact
    GiNaC::ex characteristic;                 ///< D(s)(s + p) + K N(s)(s + z)
    GiNaC::ex pair_factor;                    ///< s^2 + 2ζωn s + ωn^2
    GiNaC::ex quotient;                       ///< characteristic / pair_factor
    bool s0_is_pole = false;                  ///< the remainder is exactly zero
    std::vector<GiNaC::ex> closed_loop_poles; ///< s0, s̄0 and the others
    std::vector<GiNaC::ex> other_poles;
    bool poles_exact = true;
    bool dominant = false;
    double dominance = 0;  ///< min |Re other| / |Re s0| (0: no other pole)
    GiNaC::ex closed_loop; ///< T(s) (numeric coefficients when they are not rational)
    std::optional<response::specs_result> specs;
    std::string specs_note;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

/// `design lead G`: input_error for ζ outside (0, 1), ωn <= 0, s0 not in the left
/// half-plane or on the real axis, a zero that leaves no pole; unsupported_error when the bisector
/// cannot (φ >= ∠s0), the deficiency is 180° or more (one stage cannot) or s0 is not exact in
/// Q(√d).
lead_result design_lead(const GiNaC::ex& G, const lead_request& req, core::context& ctx,
                        bool steps);

/// --verify: in doubles, s0 is a root of the closed loop's characteristic polynomial and the
/// angle of Gc(s0) G(s0) is ±180°.
core::verification verify_lead(const lead_result& r);

struct lag_request {
    int order = 1;                 ///< 0 step, 1 ramp, 2 parabola
    GiNaC::ex ess;                 ///< the error allowed
    std::optional<GiNaC::ex> zeta; ///< the loop's gain for this damping ratio
    std::optional<GiNaC::ex> zero; ///< --zero z
};

struct lag_result {
    frequency::open_loop loop;
    lag_request request;
    int type = 0;         ///< the loop's type
    std::string constant; ///< "Kp", "Kv" or "Ka"
    GiNaC::ex K;          ///< the loop's gain (from --zeta or as given)
    bool K_exact = true;
    std::string K_source; ///< "zeta" or "given"
    GiNaC::ex s0;         ///< the dominant pole at K (upper half-plane)
    GiNaC::ex constant_now, constant_needed, beta;
    bool constant_infinite = false; ///< the type exceeds the order: e_ss = 0 already
    bool lag_needed = false;
    GiNaC::ex zero, pole;  ///< z, p = z/β (Gc = (s + z)/(s + p))
    std::string zero_rule; ///< how z was chosen
    GiNaC::ex compensator;
    angle_value angle;        ///< ∠(s0 + z) − ∠(s0 + p), the angle the lag costs at s0
    double magnitude = 1;     ///< |s0 + z|/|s0 + p|
    GiNaC::ex characteristic; ///< D(s)(s + p) + K N(s)(s + z)
    std::vector<GiNaC::ex> characteristic_coeffs; ///< its coefficients, low first
    GiNaC::ex s_symbol;
    std::vector<GiNaC::ex> closed_loop_poles; ///< with the lag, at the same K
    bool poles_exact = false;
    GiNaC::ex new_pole; ///< the dominant pair with the lag (upper one)
    double new_zeta = 0;
    double shift = 0; ///< |new pole − s0|
    GiNaC::ex closed_loop;
    std::optional<response::specs_result> specs;
    std::string specs_note;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

lag_result design_lag(const GiNaC::ex& G, const lag_request& req, core::context& ctx, bool steps);

/// --verify: the closed-loop poles are roots of D(s)(s + p) + K N(s)(s + z) in doubles, and
/// the error constant with the lag is β times the one without.
core::verification verify_lag(const lag_result& r);

} // namespace sdomain::design
