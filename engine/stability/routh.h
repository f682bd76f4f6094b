// The `routh` and `stability` analyses: the Routh array with its special cases, the
// necessary condition, verified root counts, and for parameters the conditions, the exact
// gain ranges (one parameter) and the cells of the stable region (two parameters).
// Contracts: DESIGN.md §3 (routh, stability); algorithms: §6 and the files they cite.
#pragma once

#include "stability/root_count.h"
#include "stability/routh_table.h"
#include "stability/stable_set.h"

#include "core/derivation.h"
#include "core/poly.h"
#include "core/transfer_function.h"
#include "core/verification.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::stability {

/// Largest degree accepted: 100 with numeric coefficients; with parameters it depends on
/// how many there are (the symbolic array and the Hurwitz determinants grow quickly):
/// 40 with one, 30 with two, 20 with three, 14 with four, 8 with five or more.
constexpr int max_degree = 100;
int max_parametric_degree(int parameters);

struct routh_options {
    bool steps = true; ///< fill the derivation (the CLI asks only with --steps)
    bool has_shift = false;
    GiNaC::ex shift = 0; ///< sigma: s = z - sigma counts the roots right of s = -sigma
};

/// An exact real number as shown: a rational, a radical, or CRootOf(P, i).
struct number_view {
    std::string text, latex;
    double value = 0;
    bool algebraic = false;               ///< CRootOf: the index-th real root of `polynomial`
    std::string polynomial;               ///< minimal polynomial over Q (when algebraic)
    std::string interval_lo, interval_hi; ///< an isolating interval (when algebraic)
};

struct range_view {
    std::optional<number_view> lower, upper; ///< nullopt: unbounded
    bool lower_open = true, upper_open = true;
};

/// What happens at a finite end of a one-parameter range.
struct boundary_view {
    number_view gain;
    std::vector<std::string> kinds; ///< imaginary_axis, origin, infinity, undefined, assumption
    std::vector<std::string> omega, omega_latex; ///< frequencies of the imaginary-axis roots
    std::vector<double> omega_value;
    std::vector<std::string> roots; ///< the roots on the imaginary axis there
    bool exact = true;
    std::string description; ///< what happens there, in words (prose: core/prose.h)
    /// The course's way at a rational critical gain on the imaginary axis: the array at that
    /// gain has a row of zeros (row s^zero_power) and the row above gives the auxiliary
    /// polynomial (3s^2 + 6 for K/(s(s+1)(s+2)) at K = 6), whose roots are on the axis.
    GiNaC::ex auxiliary = 0; ///< in `variable`; 0 when not found
    int auxiliary_power = -1, zero_power = -1;
    core::root_set auxiliary_roots;
    bool auxiliary_solved = false;
};

/// One element of the one-parameter decomposition: an open interval or a critical value.
struct cell_view {
    bool point = false;
    std::optional<number_view> lower, upper; ///< interval ends (point: lower == the value)
    std::string sample;                      ///< interval: the rational sample used
    bool allowed = true, stable = false;
    std::optional<root_counts> counts;
};

/// A stable open cell of the two-parameter decomposition.
struct region_view {
    std::optional<number_view> k1_lower, k1_upper;
    std::string k2_lower, k2_upper; ///< "" = unbounded, else "root i of f(K1, K2)" as text
    std::string k2_lower_curve, k2_upper_curve;
    int k2_lower_index = 0, k2_upper_index = 0;
    std::string sample_k1, sample_k2;
};

/// A parameter point with its exact root counts (for --verify).
struct sample_check {
    std::vector<GiNaC::numeric> values; ///< in the order of `parameters`
    root_counts counts;
};

struct routh_result {
    std::string command = "routh";
    GiNaC::ex input = 0;   ///< the polynomial as given (in s)
    core::poly polynomial; ///< the polynomial analysed (after a shift), in ctx.s()
    GiNaC::ex variable;    ///< the variable shown: s, or z after a shift
    GiNaC::ex shown = 0;   ///< the analysed polynomial in `variable`
    bool shifted = false;
    GiNaC::ex sigma = 0;
    int origin = 0;    ///< roots at 0 that are factors for every parameter value
    routh_table table; ///< of polynomial / variable^origin
    // Necessary condition (all coefficients present and of one sign).
    std::vector<int> missing_powers;
    std::optional<bool> coefficient_sign_change; ///< nullopt: depends on the parameters
    std::optional<bool> necessary;               ///< the condition holds
    std::vector<GiNaC::ex> parameters;
    bool assumed = false; ///< some --assume restricts the parameters
    std::optional<root_counts> roots;  ///< verified counts (nullopt: open)
    std::optional<mirror_split> split; ///< the §6 decomposition (numeric case)
    std::optional<bool> stable;
    condition_result conditions;
    std::vector<std::string> candidate_conditions; ///< the first column's conditions, factored
    std::vector<std::string> candidate_conditions_latex; ///< the same in LaTeX
    bool one_parameter = false, two_parameters = false;
    std::vector<range_view> ranges;
    std::vector<boundary_view> boundary;
    std::vector<cell_view> cells;
    std::vector<region_view> regions;
    std::vector<sample_check> samples; ///< cell samples with their counts
    // stability
    GiNaC::ex open_loop = 0; ///< G*H
    GiNaC::ex characteristic = 0;
    /// The modes cancelled while G and H were built (hidden from G*H, but closed-loop
    /// poles all the same); those not known to be stable are factors of `characteristic`.
    std::vector<core::hidden_mode> hidden_modes;
    GiNaC::ex reduced_characteristic = 0; ///< D_G D_H +- N_G N_H of the reduced G, H (when it differs)
    GiNaC::ex hidden_factor = 1;          ///< characteristic = reduced_characteristic * hidden_factor
    bool positive_feedback = false;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

/// The Routh analysis of a polynomial in ctx.s(). Throws input_error (not a polynomial,
/// the zero polynomial, complex coefficients) and unsupported_error (degree limits).
routh_result analyze_routh(const GiNaC::ex& p, const core::context& ctx,
                           const routh_options& opt = {});

/// The closed loop of G with feedback H (negative, or positive with `positive`): the
/// characteristic polynomial D_G D_H +- N_G N_H, then analyze_routh. `cancelled`: the
/// pole-zero cancellations met while G and H were built (core::parse with
/// track_cancellations); a cancelled factor not known to be stable is a closed-loop mode
/// and stays in the characteristic polynomial, one with a root in Re s >= 0 for every
/// parameter value makes the loop never internally stable.
routh_result analyze_stability(const GiNaC::ex& g, const GiNaC::ex& h, bool positive,
                               const core::context& ctx, const routh_options& opt = {},
                               const std::vector<core::cancellation>& cancelled = {});

/// What the signs around an epsilon say (prose), with the pair of roots from the row above
/// where the epsilon stands for a row of zeros: "... agree: a pair of imaginary roots, from
/// the row above: p(s) = 2*s^2 + 2 = 0, s = ±j."
std::string epsilon_meaning(const routh_result& r, const special_case& sc);

/// The roots of an auxiliary polynomial as the course writes them (prose): s = ±1, ±5j.
std::string auxiliary_roots_prose(const core::root_set& rs, const GiNaC::ex& var);

/// After a shift: the substitution's right-hand side, z - 1/2 (z + 2 for sigma = -2).
void shift_forms(const routh_result& r, std::string& plain, std::string& latex);

/// The stable set in words (prose with inline mathematics, core/prose.h), as the course
/// writes it: "0 < K < 6" (one parameter, one range), "K1 > 0 and K2 > 0"; "" when no
/// parameter or never stable.
std::string stable_set_prose(const routh_result& r);

/// --verify: the counts against numeric roots (30 digits), and for parameters the verdict
/// at every cell sample against numeric roots.
core::verification verify_routh(const routh_result& r, const core::context& ctx);

} // namespace sdomain::stability
