// Numeric roots of a polynomial with rational coefficients: Eigen's eigenvalues of the
// companion matrix as starting values, polished by Newton's method in CLN long floats.
// Used only where exact roots are impossible (irreducible factors of degree >= 3);
// results say so.
#pragma once

#include "core/qpoly.h"

#include <complex>
#include <vector>

namespace sdomain::core {

/// How a numeric solve ended (Eigen style: status as a value, never an exception).
enum class solver_status { ok, not_converged, invalid_input };

struct numeric_roots {
    solver_status status = solver_status::invalid_input;
    /// The roots as CLN long floats (real roots have an exactly zero imaginary part;
    /// complex roots come in exact conjugate pairs), sorted by real part descending.
    std::vector<GiNaC::numeric> roots;
    int digits = 0;           ///< decimal digits the roots were polished to
    double max_residual = 0;  ///< largest |p(r)| / (sum |a_i| |r|^i) at the doubles
};

/// Roots of a square-free polynomial (each once). `digits` >= 16.
numeric_roots solve_numeric(const qpoly& p, int digits = 30);

std::complex<double> to_complex(const GiNaC::numeric& z);

} // namespace sdomain::core
