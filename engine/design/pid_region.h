// PID stabilising sets (issue 17 item 5). For the loop C(s)·G(s) with
// C(s) = (Kd s² + Kp s + Ki)/s and G = N/D numeric, the closed-loop poles are the roots of
//   A(s) = s·D(s) + (Kd s² + Kp s + Ki)·N(s),
// affine in the gains. With one gain fixed (Kd for the (Kp, Ki) plane, Ki for the (Kp, Kd)
// plane) A has two parameters, and the stability analysis decides the stable set exactly
// (stability/routh.h: the Routh array, the minimal conditions chosen on the cells of
// stability/two_parameter.h). Here: the boundary curves of that set (the factors of its
// conditions, each named by how the roots cross it: through s = 0, a pair through ±jω, or
// through infinity), whether it is empty or bounded (decided on a decomposition with the
// horizontal gain Kp first), a stable sample, and the `plot region` command that draws it.
#pragma once

#include "core/cancellation.h"
#include "core/context.h"
#include "core/derivation.h"
#include "core/verification.h"
#include "stability/routh.h"

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

namespace sdomain::design {

/// Which gain is fixed: Kd (the region is in the (Kp, Ki) plane) or Ki (the (Kp, Kd) plane).
enum class pid_fixed { kd, ki };

/// One boundary curve f(x, y) = 0 of the stable set.
struct pid_curve {
    GiNaC::ex f;                 ///< irreducible, primitive, in the two gains
    std::string equation;        ///< SymPy-readable: Eq(Ki, -Kp**2/36 + ...) or Eq(f, 0)
    std::string plain, latex;    ///< as people read it: Ki = -1/36*Kp^2 + 5/3*Kp + 11
    /// real_root (a root through s = 0: A(0) = 0), complex_root (a pair through ±jω: the
    /// Hurwitz determinant D_(n-1) vanishes) or infinite_root (the degree drops: a_0 = 0).
    /// A factor of the conditions that is none of these is no boundary (roots cross the
    /// imaginary axis only there) and is not listed.
    std::string kind;
    std::string description; ///< prose (core/prose.h)
};

/// One end of the stable set's extent along a gain (the infimum or supremum there).
struct pid_end {
    bool finite = false;
    bool exact = true;  ///< `value` exact (a rational or radical); else only `approx`
    GiNaC::ex value = 0;
    double approx = 0;
};

/// The stable set lies between these values of one gain, and reaches both.
struct pid_extent {
    GiNaC::ex gain;
    pid_end lower, upper;
};

struct pid_region_result {
    GiNaC::ex G, N, D;       ///< the plant and its numerator and denominator
    pid_fixed fixed = pid_fixed::kd;
    GiNaC::ex kp, ki, kd;    ///< the gains (parameters of the context)
    GiNaC::ex fixed_param;   ///< kd or ki
    GiNaC::ex fixed_value;   ///< its value (rational)
    GiNaC::ex x, y;          ///< the plane: (Kp, Ki) or (Kp, Kd)
    GiNaC::ex controller;    ///< C(s) with the fixed gain substituted
    bool pd = false;         ///< Ki = 0: C(s) = Kd s + Kp, A(s) = D(s) + (Kd s + Kp) N(s)
    GiNaC::ex characteristic = 0; ///< A(s), expanded, in s, x, y
    GiNaC::ex hidden_factor = 1;  ///< the cancelled modes of G kept in A(s) (1: none)
    stability::routh_result routh; ///< its stability analysis (the conditions)
    std::vector<pid_curve> boundary;
    std::optional<bool> empty, bounded; ///< nullopt: not decided
    /// Its extent along x and along y (from a decomposition with that gain first); nullopt
    /// when the decomposition was not possible or the set is empty.
    std::optional<pid_extent> x_extent, y_extent;
    /// The part of the plane the plot draws: the extent with a margin (unbounded ends:
    /// as far again as the finite part).
    std::vector<double> plot_box;
    /// A point of the stable set (a sample of a stable cell, x then y).
    std::optional<std::pair<GiNaC::numeric, GiNaC::numeric>> sample;
    /// The (x, y) cell samples with the exact verdict there (for --verify and the tests).
    std::vector<std::pair<std::pair<GiNaC::numeric, GiNaC::numeric>, bool>> cell_samples;
    std::string plot_command; ///< `sdomain plot region ...` that draws the same region
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< --verify
};

/// An extent as a chain, "-6 < Kp < 66", "Kp > -2" ("Kp" alone when unbounded both ways);
/// an end known only numerically is written ~12.3 (LaTeX \approx 12.3).
std::string extent_text(const pid_extent& e, bool latex);

/// The stable set of the PID loop with G numeric (no parameter: unsupported_error naming
/// them), `value` the fixed gain (a rational number: input_error otherwise). The gains are
/// created in `ctx` as Kp, Ki, Kd (G must not use these names).
/// `cancelled`: the pole-zero cancellations met while G was built (core::parse with
/// track_cancellations); a cancelled factor not known to be stable is a closed-loop mode
/// and stays in A(s) (as in stability::analyze_stability), so one with a root in Re s >= 0
/// leaves no stable gains.
pid_region_result pid_region(const GiNaC::ex& G, pid_fixed fixed, const GiNaC::ex& value,
                             core::context& ctx, bool steps,
                             const std::vector<core::cancellation>& cancelled = {});

/// Does the stable set contain (x, y)? By the conditions (exact at rational points).
bool pid_region_contains(const pid_region_result& r, const GiNaC::numeric& x,
                         const GiNaC::numeric& y);

/// Largest real part of the roots of A(s) at (x, y) by Eigen's eigenvalues of the companion
/// matrix (doubles); nan when the leading coefficient vanishes there.
double pid_max_real_part(const pid_region_result& r, double x, double y);

/// --verify: the stable sample and the cell samples by numeric roots (their verdict and the
/// conditions' agree with the sign of the largest real part), and the stability analysis'
/// own check (stability::verify_routh).
core::verification verify_pid_region(const pid_region_result& r, const core::context& ctx);

} // namespace sdomain::design
