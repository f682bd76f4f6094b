// The root-locus construction rules, computed exactly for A(s) + K*B(s) = 0 (A monic,
// A and B coprime with rational coefficients, deg B <= deg A):
//   rule 3  real-axis segments: an odd number of real poles + zeros to the right
//   rules 4, 5  asymptotes: angles (2k+1)*180/(n-m), centroid (sum p - sum z)/(n-m)
//   rule 6  break points: roots of B*A' - B'*A = 0 (dK/ds = 0), with K = -A/B there
//           jw crossings: A(jw) + K*B(jw) = 0, real and imaginary parts
//   rule 7  departure angles at complex poles, arrival angles at complex zeros
// (Ogata, Modern Control Engineering, ch. 6; the course notes, "Root Locus"). Exact
// values come from linear and quadratic factors over Q (quadratic fields); roots of
// higher irreducible factors are numeric (30 digits) and say so.
//
// `sign` is +1 for the root locus (K > 0) and -1 for the complementary locus (K < 0).
#pragma once

#include "core/derivation.h"
#include "core/qpoly.h"
#include "locus/quadratic.h"

#include <complex>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::locus {

/// A root of a polynomial over Q: exact (rational or in a quadratic field, or a
/// biquadratic's radical), or numeric.
struct algebraic_point {
    GiNaC::ex value; ///< exact expression, or a complex float when !exact
    std::complex<double> approx;
    GiNaC::numeric numeric_value; ///< 30 significant digits (complex)
    bool exact = true;
    bool has_quad = false; ///< q holds the value exactly
    quad q;
    int multiplicity = 1;
    core::qpoly factor; ///< its irreducible factor over Q (monic)
    bool real = true;   ///< decided exactly
};

/// The distinct roots of p with multiplicities, sorted by real part (descending), then
/// imaginary part (descending).
std::vector<algebraic_point> roots_of(const core::qpoly& p, const core::context& ctx);

/// The distinct irreducible factors (monic) of the points' polynomial with multiplicities.
std::vector<std::pair<core::qpoly, int>> factors_of(const std::vector<algebraic_point>& roots);

/// lc * prod f_i(x)^m_i with each factor scaled to integer coefficients (content and sign
/// moved into the constant): the factored form GiNaC's factor() prints, without factoring
/// again.
GiNaC::ex factored_expr(const GiNaC::numeric& lc,
                        const std::vector<std::pair<core::qpoly, int>>& factors,
                        const GiNaC::ex& x);

/// A closed part of the real axis on the locus; an infinite end has no value.
struct axis_segment {
    bool lower_infinite = false, upper_infinite = false;
    GiNaC::ex lower, upper;
    double lower_value = 0, upper_value = 0;
};

/// The sign that decides rules 3 and 4: sign * sign of B's leading coefficient (A is
/// monic). +1: the usual rules; -1: their complementary form (even counts, 360k/(n-m)).
int effective_sign(const core::qpoly& B, int sign);

std::vector<axis_segment> real_axis_segments(const std::vector<algebraic_point>& poles,
                                             const std::vector<algebraic_point>& zeros,
                                             int eff_sign);

struct asymptote_rule {
    int count = 0;                 ///< n - m
    std::vector<GiNaC::ex> angles; ///< degrees in (-180, 180], k = 0, 1, ...
    std::vector<double> angle_values;
    GiNaC::ex centroid; ///< sigma_A (exact: from the coefficients)
    double centroid_value = 0;
    GiNaC::ex pole_sum, zero_sum; ///< sum of poles, sum of zeros (for the steps)
};

asymptote_rule asymptotes(const core::qpoly& A, const core::qpoly& B, int eff_sign);

/// Where a point sits relative to the loci: on the root locus (K > 0), on the
/// complementary locus (K < 0), off both (complex K), or an open-loop pole (K = 0).
enum class point_kind { locus, complementary, off, pole };
const char* to_string(point_kind k);

struct break_point {
    algebraic_point s;
    GiNaC::ex K; ///< exact when K_exact
    std::complex<double> K_value;
    bool K_exact = true;
    point_kind kind = point_kind::off;
    bool on_locus = false; ///< on the locus of the requested sign
    int branches = 2;      ///< branches that meet there (multiplicity + 1)
};

struct break_rule {
    core::qpoly derivative_numerator;                 ///< B*A' - B'*A
    std::vector<std::pair<core::qpoly, int>> factors; ///< its irreducible factors
    std::vector<break_point> points;
    std::vector<std::string> notes; ///< e.g. multiple zeros (K infinite) left out
};

break_rule break_points(const core::qpoly& A, const core::qpoly& B, int sign,
                        const core::context& ctx);

struct jw_crossing {
    GiNaC::ex omega; ///< >= 0; the roots are s = +-j*omega
    double omega_value = 0;
    GiNaC::ex K;
    double K_value = 0;
    bool exact = true;
    bool on_locus = false; ///< K has the requested sign
};

struct jw_rule {
    /// A(jw) + K*B(jw) = re + j*im with re = RA(w^2) + K*RB(w^2), im = w*(IA(w^2) + K*IB(w^2)).
    core::qpoly RA, IA, RB, IB;
    /// IA*RB - RA*IB in u = w^2: its roots u > 0 (and w = 0) are the crossings.
    core::qpoly eliminant;
    std::vector<std::pair<core::qpoly, int>> eliminant_factors;
    bool whole_axis = false;            ///< eliminant identically zero: A(jw)B(-jw) real for all w
    std::vector<jw_crossing> crossings; ///< every sign of K, increasing omega
    std::vector<std::string> notes;
};

jw_rule jw_crossings(const core::qpoly& A, const core::qpoly& B, int sign,
                     const core::context& ctx);

/// One angle term of rule 7: the vector from a pole or zero to the point.
struct angle_term {
    GiNaC::ex from;       ///< the other pole or zero
    bool is_zero = false; ///< from a zero (else from a pole)
    int multiplicity = 1;
    std::complex<double> vector;
    double angle = 0; ///< degrees in (-180, 180]
};

/// Departure (at a pole) or arrival (at a zero) angle of one branch, degrees in (-180, 180].
struct angle_rule {
    algebraic_point at;
    GiNaC::ex angle;
    double angle_value = 0;
    bool exact = true;
    int branch = 0;                ///< 0..multiplicity-1 for a multiple pole/zero
    std::vector<angle_term> terms; ///< the angle sum of the course (for the steps)
    /// The net angle phi of the course (degrees): at a pole, sum of zero angles - sum of
    /// the other pole angles; at a zero, sum of pole angles - sum of the other zero angles.
    double net = 0;
};

/// Departure angles at the complex poles (one per branch leaving each pole).
std::vector<angle_rule> departure_angles(const core::qpoly& A, const core::qpoly& B,
                                         const std::vector<algebraic_point>& poles,
                                         const std::vector<algebraic_point>& zeros, int sign);
/// Arrival angles at the complex zeros.
std::vector<angle_rule> arrival_angles(const core::qpoly& A, const core::qpoly& B,
                                       const std::vector<algebraic_point>& poles,
                                       const std::vector<algebraic_point>& zeros, int sign);

/// An angle in degrees brought into (-180, 180] (exact for rational angles).
GiNaC::ex normalize_degrees(const GiNaC::ex& angle, double value, double* normalized);

/// The angle of a complex number in degrees, in (-180, 180].
double degrees_of(std::complex<double> z);

} // namespace sdomain::locus
