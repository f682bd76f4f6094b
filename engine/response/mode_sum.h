// A compiled time response f(t) = sum c * (t - T)^k * e^(p (t - T)) (laplace::compiled_modes)
// prepared for the two numeric jobs of this area: the transient-spec search (values,
// derivatives and a decay bound at any t) and fast uniform sampling (DESIGN.md §5/§6).
//
// Sampling uses the recurrence e^(p(t+dt)) = e^(pt) e^(p dt) in four interleaved lanes per
// mode (each lane steps by e^(4 p dt), so the multiplications do not wait on each other),
// re-anchored with an exact exp every 1024 samples to keep rounding near 1e-15; a mode
// that has decayed below 1e-250 is dropped instead of running into subnormal numbers.
#pragma once

#include "laplace/modes.h"

#include <complex>
#include <cstddef>
#include <vector>

namespace sdomain::response {

class mode_sum {
public:
    struct term {
        std::complex<double> c; ///< coefficient (already divided by k!)
        std::complex<double> p; ///< pole
        int k = 0;              ///< power of (t - delay)
        double weight = 1;      ///< 2 for a mode standing for itself and its conjugate
        double delay = 0;
    };

    mode_sum() = default;
    /// The smooth part of `m` times `scale` (the impulses are not part of it).
    explicit mode_sum(const laplace::compiled_modes& m, double scale = 1);

    const std::vector<term>& terms() const { return terms_; }
    /// The same response without its delays (every mode switched on at t = 0).
    mode_sum undelayed() const;
    /// The largest delay of a mode (0 when none).
    double max_delay() const;

    double value(double t) const;
    /// f'(t) (the smooth part; a jump at a delay is not included).
    double derivative(double t) const;
    void value_and_derivative(double t, double& f, double& df) const;
    /// The sum of the constant modes (pole 0, power 0): the final value of a stable response.
    double constant() const;
    /// True when every non-constant mode decays (Re p < 0).
    bool decays() const;
    /// A bound on |f(t) - constant()|: sum of w |c| (t-T)^k e^(Re p (t-T)).
    double envelope(double t) const;
    /// A time after which envelope() stays below eps (it decreases from there on); requires
    /// decays().
    double settled_after(double eps) const;
    /// The largest |p| among the modes that still matter at t (their bound above 1e-14 of
    /// `scale`), 0 when none does: the grid step of the spec search is a fraction of 1/rate.
    double fastest_rate(double t, double scale) const;

    /// f at t0, t0 + dt, ..., n samples, into out[0..n) (overwritten).
    void sample(double t0, double dt, std::size_t n, double* out) const;
    std::vector<double> sample(double t0, double dt, std::size_t n) const;

private:
    std::vector<term> terms_;
};

} // namespace sdomain::response
