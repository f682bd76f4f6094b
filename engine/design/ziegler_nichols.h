// Ziegler–Nichols tuning from the exact critical gain (issue 17 item 3): the closed-loop
// ("ultimate gain") method. The loop is G = K·L0(s), K the gain a proportional controller
// would set; a loop without a parameter K is multiplied by one, 1 + K·G(s) = 0, so Ku is then
// the proportional gain that multiplies G (10/(2s³ + 12s² + 22s + 12): Ku = 12, ω_u = √11).
//
// Ku is the upper end of the first stable range of K > 0 (the range that holds small K, when
// there is one), where a pair of closed-loop poles crosses the imaginary axis at ω_u ≠ 0:
// D(jω) + K·N(jω) = 0. With numeric coefficients the exact stable ranges come from the
// one-parameter Routh analysis (stability/routh.h); with symbolic parameters the crossing is
// solved from Re = Im = 0 (K eliminated: a condition linear in ω² is required) and the signs
// ω_u² > 0, Ku > 0 are decided under the assumptions or stated as conditions.
//
// Table (Ziegler & Nichols 1942): P: Kp = Ku/2; PI: Kp = 9Ku/20, Ti = Pu/1.2;
// PID: Kp = 3Ku/5, Ti = Pu/2, Td = Pu/8; Pu = 2π/ω_u, Ki = Kp/Ti, Kd = Kp·Td,
// C(s) = Kp(1 + 1/(Ti s) + Td s).
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/verification.h"
#include "response/specs.h"

#include <ginac/ginac.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sdomain::design {

struct zn_row {
    std::string controller;      ///< "P", "PI", "PID"
    GiNaC::ex Kp, Ti, Td, Ki, Kd; ///< exact (or floats when !exact); Ti = Td = Ki = Kd = 0 unused
    bool has_ti = false, has_td = false;
    GiNaC::ex C;                 ///< C(s) = Kp + Ki/s + Kd s
    /// The step specs of the tuned unity loop C·L0/(1 + C·L0) (numeric loops only).
    std::shared_ptr<response::specs_result> specs;
    std::string specs_note; ///< why there are none (unstable tuned loop, ...)
    bool unstable = false;  ///< the tuned loop has a closed-loop pole with Re s >= 0
};

/// Another finite end of a stable range of K > 0 (a conditionally stable loop).
struct zn_crossing {
    GiNaC::ex K, omega;
    double K_value = 0, omega_value = 0;
    std::string kind; ///< "imaginary_axis", "origin", ...
};

struct zn_result {
    GiNaC::ex G;              ///< as given
    GiNaC::ex s;              ///< the variable of D and N
    GiNaC::ex gain;           ///< K (a parameter of G, or the multiplier of G)
    bool gain_in_loop = true; ///< K is a factor of G (false: 1 + K·G)
    GiNaC::ex L0, N, D;       ///< L0 = N/D, the loop without K
    GiNaC::ex characteristic; ///< D + K·N
    bool symbolic = false;    ///< parameters other than K
    bool found = false;       ///< an ultimate gain exists
    std::string none_reason;  ///< prose, when !found
    bool stays_stable = false; ///< !found because the loop is stable for every larger K
    bool exact = true;        ///< Ku, omega_u exact (false: numeric)
    GiNaC::ex Ku, omega_u, Pu;
    std::string Ku_text, Ku_latex; ///< CRootOf form when !exact and Ku is algebraic
    double Ku_value = 0, omega_u_value = 0, Pu_value = 0;
    GiNaC::ex stable_lower = 0; ///< the stable range is (stable_lower, Ku)
    double stable_lower_value = 0;
    std::vector<zn_crossing> others;
    std::vector<std::string> conditions; ///< prose: what the symbolic answer requires
    std::vector<zn_row> table;
    int band_percent = 2;
    // For the course's steps (numeric loops): the Routh row that vanishes at Ku and the
    // auxiliary polynomial of the row above.
    std::vector<std::pair<int, GiNaC::ex>> first_column; ///< (power, entry) in K
    GiNaC::ex auxiliary = 0;
    int auxiliary_power = -1, zero_power = -1;
    GiNaC::ex omega_square = 0; ///< symbolic loops: the crossing condition's root ω²
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

struct zn_options {
    std::string gain;    ///< --gain NAME ("" = the one gain factor of G, or a multiplier)
    int band_percent = 2; ///< for the specs of the tuned loops
    bool steps = false;
};

/// Throws input_error (not a transfer function), unsupported_error (a dead time, an improper
/// loop, a gain that is not a factor, several candidate gains without --gain, a crossing
/// condition of degree > 1 in ω² with symbolic parameters).
zn_result ziegler_nichols(const GiNaC::ex& G, core::context& ctx, const zn_options& opt);

/// The stable range of the proportional gain below Ku as prose ("0 < K < 6").
std::string stable_range(const zn_result& r);

/// --verify: |D(jω_u) + Ku N(jω_u)| in doubles (relative to the size of the terms), and the
/// table rows against the rule.
core::verification verify_zn(const zn_result& r);

} // namespace sdomain::design
