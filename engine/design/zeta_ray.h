// The gain for a damping ratio, exactly (DESIGN.md §6 "Gain for a damping ratio"; issue 17
// item 1). On the ζ-ray s = r(−ζ + j√(1 − ζ²)), r > 0, the characteristic equation
// D(s) + K·N(s) = 0 has a real K exactly where Im(D(s)·N(s̄)) = 0. With (−ζ + jc)^k = a_k + jc·β_k
// (c² = 1 − ζ² rational, a_k and β_k rational) both D and N become Dr(r) + jc·Di(r), so the
// condition is the polynomial Di·Nr − Dr·Ni over Q in r = ωn: its positive roots (isolated
// exactly) give K = −(Dr Nr + c² Di Ni)/(Nr² + c² Ni²) > 0 and the other closed-loop poles.
// ζ = 1 (critical damping) is a double real pole: the break points D N' − D' N = 0 at s = −r.
// `--wn W` is the same on the circle |s| = W, parametrised by ζ: s = W(−ζ + j√(1 − ζ²)), the
// split polynomials in ζ ∈ (0, 1) (Chebyshev's recurrence); `--sigma S` on the vertical line
// s = −S + jω, the shifted polynomials split on the axis, in u = ω² > 0.
// `--pole S0`: the gain that puts a closed-loop pole at S0 by the magnitude criterion, when the
// angle criterion holds there.
#pragma once

#include "core/derivation.h"
#include "core/verification.h"
#include "frequency/crossings.h"
#include "frequency/open_loop.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::design {

/// The curve the closed-loop pair is asked to lie on.
enum class curve_kind { zeta_ray, wn_circle, sigma_line };

struct ray_gain {
    frequency::algebraic_value wn;   ///< r = |s|: the natural frequency of the pair
    frequency::algebraic_value zeta; ///< its damping ratio (the given one on the ζ-ray)
    frequency::algebraic_value K;    ///< the gain (> 0)
    GiNaC::ex pole;                  ///< the pole on the ray (upper half-plane), exact where r is
    std::vector<GiNaC::ex> poles;    ///< every closed-loop pole at that K
    std::vector<GiNaC::ex> others;   ///< the poles other than the pair on the ray
    bool exact = true;
    bool dominant = false; ///< every other pole lies left of the pair
    double dominance = 0;  ///< min |Re other| / |Re pair| (0 when there is no other)
};

struct zeta_result {
    curve_kind kind = curve_kind::zeta_ray;
    frequency::open_loop loop;
    GiNaC::ex zeta;              ///< as given (0 < zeta <= 1; the ζ-ray only)
    GiNaC::ex c;                 ///< sqrt(1 - zeta^2), exact (the ζ-ray only)
    GiNaC::ex target;            ///< the given ζ, ωn or σ
    std::string variable;        ///< of the condition: "r", "zeta" or "omega^2"
    core::qpoly condition;       ///< its roots in range are the curve's crossings
    std::vector<ray_gain> gains; ///< K > 0, increasing r
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< --verify
};

/// `zeta` a number in (0, 1] (checked here: input_error otherwise).
zeta_result gain_for_zeta(const GiNaC::ex& G, const GiNaC::ex& zeta, core::context& ctx,
                          bool steps);
/// Every K > 0 with a closed-loop pole on |s| = wn (wn > 0 rational), upper half of the left
/// half-plane, s = −wn included.
zeta_result gain_for_wn(const GiNaC::ex& G, const GiNaC::ex& wn, core::context& ctx, bool steps);
/// Every K > 0 with a closed-loop pole on Re s = −sigma (sigma > 0 rational), Im s >= 0.
zeta_result gain_for_sigma(const GiNaC::ex& G, const GiNaC::ex& sigma, core::context& ctx,
                           bool steps);

struct pole_result {
    frequency::open_loop loop;
    GiNaC::ex s0;
    GiNaC::ex value; ///< -D(s0)/N(s0): real > 0 when s0 is on the locus
    bool on_locus = false;
    double angle_deg = 0; ///< the angle of L0(s0) (180 on the locus of K > 0)
    GiNaC::ex K;
    std::vector<GiNaC::ex> poles; ///< every closed-loop pole at K (when on the locus)
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< --verify
};

/// --verify: each pole on the ray (its angle) and a root of D + K N at its K, in doubles.
core::verification verify_zeta(const zeta_result& r);

pole_result gain_for_pole(const GiNaC::ex& G, const GiNaC::ex& s0, core::context& ctx, bool steps);

/// --verify: the angle of L0(s0) in doubles, and D(s0) + K N(s0) = 0 on the locus.
core::verification verify_pole(const pole_result& r);

} // namespace sdomain::design
