// The loop of a frequency-domain question, L(s) = G(s)H(s), split for exact work on the
// imaginary axis s = jω (DESIGN.md §6 "Frequency response and margins"):
//
//   L(s) = k · L0(s) · e^(−Ts),  L0 = N/D with rational coefficients,
//   L0(jω) = (R(ω) + j·I(ω)) / M(ω),  R + jI = N(jω)·D(−jω),  M = |D(jω)|²,  A = |N(jω)|²,
//
// R, M, A even and I odd in ω, so every crossover is a root of a polynomial in ω² with
// rational coefficients: isolated exactly by core's real-root isolation. `k` is 1, or the
// one symbolic gain K when L = K·L0 (the phase crossovers do not depend on it).
#pragma once

#include "core/qpoly.h"

#include <ginac/ginac.h>

#include <complex>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::frequency {

struct open_loop {
    GiNaC::ex G, H; ///< as given (H = 1 for a unity loop)
    GiNaC::ex L;    ///< G·H reduced (with its delay factor)
    GiNaC::ex L0;   ///< L without the symbolic gain and the delay: num/den
    GiNaC::ex gain; ///< the symbolic gain K with L = K·L0·e^(−Ts), or 1
    bool symbolic_gain = false;
    core::qpoly num, den; ///< L0 = num/den in s, rational coefficients, den's leading > 0
    GiNaC::ex delay = 0;  ///< T (a non-negative number) of e^(−Ts)
    double delay_value = 0;
    int origin_poles = 0; ///< poles of L0 at s = 0 minus zeros there (the type, when >= 0)
    bool proper = true, strictly_proper = true;
};

/// What the caller accepts.
struct loop_options {
    std::string command;        ///< for messages: "margins", "nyquist", "freq"
    bool require_proper = true; ///< an improper loop is unsupported (exit 3)
    bool allow_gain = true;     ///< one symbolic gain K allowed (L = K·L0)
};

/// Build the loop from G and H (H = 1 for none). Parameters other than one multiplicative
/// gain (or any with allow_gain false) are unsupported (exit 3: "give --subs"); the
/// coefficients of L0 must be rational numbers; the delay a non-negative number.
open_loop make_open_loop(const GiNaC::ex& G, const GiNaC::ex& H, const core::context& ctx,
                         const loop_options& opt);

/// L0(jω) = (R + jI)/M with |N(jω)|² = A (polynomials in ω, rational coefficients).
struct axis_split {
    core::qpoly R, I, M, A;
};
axis_split split_on_axis(const core::qpoly& num, const core::qpoly& den);

/// p(jω) = re(ω) + j·im(ω) for a real polynomial p(s).
void on_axis(const core::qpoly& p, core::qpoly& re, core::qpoly& im);

/// The even polynomial q(ω) as a polynomial in u = ω² (q(ω) = q̃(ω²)).
core::qpoly in_square(const core::qpoly& even);

/// L0(jω)·e^(−jωT) in double precision (Horner in complex arithmetic; the symbolic gain not
/// included), one frequency or many at once for plots and samples.
class evaluator {
public:
    explicit evaluator(const open_loop& loop);
    std::complex<double> operator()(double omega) const;
    void evaluate(const double* omega, std::size_t n, std::complex<double>* out) const;

private:
    std::vector<double> num_, den_; ///< highest power first
    double delay_ = 0;
};

/// The frequency symbol ω of ctx (a real parameter named omega; input error when the system
/// already uses the name).
GiNaC::ex omega_symbol(core::context& ctx);

} // namespace sdomain::frequency
