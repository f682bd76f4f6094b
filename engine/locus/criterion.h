// The angle and magnitude criteria at a test point s0 (the course, "Root Locus"):
//   angle criterion      arg G(s0) = 180 deg (2k + 1)   (0 deg (mod 360) for K < 0)
//   magnitude criterion  |K| |B(s0)/A(s0)| = 1
// s0 lies on the locus exactly when K = -A(s0)/B(s0) is real with the sign of the
// locus; the magnitude criterion then gives that K.
#pragma once

#include "core/qpoly.h"
#include "locus/rules.h"

#include <complex>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::locus {

struct point_test {
    GiNaC::ex s0;
    std::complex<double> s0_value;
    bool exact = true; ///< decided exactly (s0 in a quadratic field); else at 50 digits
    GiNaC::ex angle;   ///< arg(B(s0)/A(s0)) in degrees, (-180, 180] (the angle of G at K > 0)
    double angle_value = 0;
    bool on_locus = false; ///< on the locus of the requested sign
    point_kind kind = point_kind::off;
    bool at_pole = false, at_zero = false;
    GiNaC::ex K_magnitude; ///< |A(s0)/B(s0)|: the gain by the magnitude criterion
    double K_magnitude_value = 0;
    GiNaC::ex K; ///< -A(s0)/B(s0) when real (on a locus), else undefined
    double K_value = 0;
    std::vector<angle_term> terms; ///< angles and lengths of the vectors from poles and zeros
    std::vector<double> lengths;   ///< |s0 - pole/zero| in the order of terms
    /// The closed-loop poles at that gain (numeric), when s0 is on the locus.
    std::vector<std::complex<double>> closed_loop_poles;
};

/// Test s0 (a constant expression). Throws input_error when s0 is not a number.
point_test test_point(const GiNaC::ex& s0, const core::qpoly& A, const core::qpoly& B,
                      const std::vector<algebraic_point>& poles,
                      const std::vector<algebraic_point>& zeros, int sign);

} // namespace sdomain::locus
