// An inverse transform compiled for fast sampling (DESIGN.md §5): f(t) as a list of modes
// c * t^k * e^(p t) in std::complex<double>, delayed by T (switched on at t = T), plus the
// impulses of the polynomial part. Sampling never goes through evalf.
#pragma once

#include "laplace/inverse.h"

#include <ginac/ginac.h>

#include <complex>
#include <vector>

namespace sdomain::laplace {

struct mode {
    std::complex<double> coefficient; ///< c
    int power = 0;                    ///< k
    std::complex<double> pole;        ///< p
    /// true: the mode stands for itself plus its conjugate, 2 Re(c t^k e^(p t)).
    bool conjugate = false;
    double delay = 0; ///< T: the mode is c (t-T)^k e^(p (t-T)) for t >= T
};

struct impulse {
    int order = 0;
    double coefficient = 0;
    double delay = 0;
};

struct compiled_modes {
    std::vector<mode> modes;
    std::vector<impulse> impulses; ///< not part of the samples (they live at t = delay)

    /// The smooth part of f at t (t > 0).
    double operator()(double t) const;
    /// f at t0, t0 + dt, ..., n samples, by the recurrence e^(p(t+dt)) = e^(pt) e^(p dt)
    /// re-anchored every 1024 samples.
    std::vector<double> sample(double t0, double dt, size_t n) const;
};

/// Compile a (leaf) inverse result; parameters are given values by `values`. Throws
/// unsupported_error when symbols remain, or when the result is split into cases (compile
/// the case's result instead).
compiled_modes compile_modes(const inverse_result& r, const GiNaC::exmap& values = {});

} // namespace sdomain::laplace
