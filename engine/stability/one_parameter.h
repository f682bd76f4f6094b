// The exact stable set of a polynomial in s with one parameter K (DESIGN.md §6).
//
// Stability can only change where a root crosses the imaginary axis or escapes to
// infinity: at the real roots of a0(K) (leading coefficient), an(K) (a root through 0),
// D_(n-1)(K) (the (n-1)-th Hurwitz determinant: by Orlando's formula it vanishes iff two
// roots sum to 0, as every pair +-jw does) and of the denominators of the coefficients.
// These critical values are isolated exactly (Sturm over Q); between two of them the
// root counts are constant and are decided at one rational sample with the exact counter
// (root_count.h); the critical values are decided too (a degree drop can be stable).
// The factors of the candidate conditions (the Routh first column) join the critical set
// so that every candidate keeps one sign per cell.
#pragma once

#include "stability/algebraic.h"
#include "stability/root_count.h"

#include "core/poly.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::stability {

/// Why a value of K is critical (bit flags).
enum critical_source : unsigned {
    src_leading = 1,     ///< a0(K) = 0: the degree drops (a root goes to infinity)
    src_constant = 2,    ///< an(K) = 0: a root at s = 0
    src_hurwitz = 4,     ///< D_(n-1)(K) = 0: a pair r, -r (a pair on the imaginary axis)
    src_denominator = 8, ///< a coefficient is undefined
    src_assumption = 16, ///< an end of the range allowed by --assume
    src_candidate = 32   ///< a root of a factor of a candidate condition
};

struct critical_value {
    real_number at;
    unsigned sources = 0;
    bool allowed = true;    ///< under the assumptions
    bool undefined = false; ///< a coefficient's denominator vanishes, or p = 0 there
    bool vanishes = false;  ///< p is the zero polynomial there
    bool stable = false;
    std::optional<root_counts> counts; ///< exact, when the value is rational and defined
    int degree = -1;                   ///< degree in s there (when known)
};

struct open_cell {
    GiNaC::numeric sample;
    bool allowed = true;
    bool stable = false;
    root_counts counts;
};

/// A maximal interval of stable values; ends index `critical` (nullopt: unbounded).
struct stable_range {
    std::optional<int> lower, upper;
    bool lower_open = true, upper_open = true;
};

/// What happens at a finite end of a stable range.
struct boundary_point {
    int critical = 0; ///< index into `critical`
    std::vector<std::string>
        kinds; ///< "imaginary_axis", "origin", "infinity", "undefined", "assumption"
    std::vector<GiNaC::ex> omega; ///< frequencies of the imaginary-axis pairs there
    std::vector<double> omega_value;
    bool exact = true;    ///< omega exact (false: numeric values only)
    bool in_root = false; ///< omega is written in root_placeholder() = the critical value
};

struct one_parameter_analysis {
    GiNaC::ex param;
    std::vector<core::qpoly> coeffs;        ///< D(K) * p(s, K), highest power of s first
    core::qpoly denominator;                ///< D(K) (1 when the coefficients are polynomial)
    core::qpoly leading, constant, hurwitz; ///< a0(K), an(K), D_(n-1)(K) of D*p
    bool hurwitz_vanishes = false;          ///< some D_k is identically 0 (no stable cell)
    std::vector<core::qpoly> factors;       ///< the irreducible factors of the critical set
    std::vector<unsigned> factor_sources;
    std::vector<critical_value> critical; ///< increasing
    std::vector<open_cell> cells;         ///< cells[i] lies below critical[i]; one more
    std::vector<stable_range> ranges;
    std::vector<boundary_point> boundary;
    bool always = false, never = false;         ///< stable on the whole allowed set / nowhere
    std::optional<root_counts> constant_counts; ///< when the counts are the same everywhere
};

/// The analysis, or nullopt when a coefficient is not a rational function of K over Q.
/// `candidates` are expressions in K whose factors should keep one sign per cell.
std::optional<one_parameter_analysis>
analyze_one_parameter(const core::poly& p, const GiNaC::ex& k, const core::context& ctx,
                      const std::vector<GiNaC::ex>& candidates);

/// q = unit * prod factors[index[i]]^mult[i] (unit: the sign of the constant left over);
/// false when q has a factor outside the critical set.
bool factor_over(const one_parameter_analysis& a, const core::qpoly& q, std::vector<int>& index,
                 std::vector<int>& mult, int& unit);

/// The symbol standing for an algebraic critical value inside boundary omegas.
const GiNaC::symbol& root_placeholder();

/// Exact sign of a rational function num/den of K on an element: a cell (index i of
/// `cells`) or a critical value.
int sign_on_cell(const core::qpoly& f, const open_cell& c);
int sign_on_critical(const core::qpoly& f, critical_value& c);

} // namespace sdomain::stability
