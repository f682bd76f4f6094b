// G(jω) of a transfer function with parameters (1/(T s + 1), ωn²/(s² + 2ζωn s + ωn²)): the
// real and imaginary parts and |G|² as rational functions of ω and the parameters, and the
// phase as a sum of each factor's angle where the assumptions decide the signs it needs
// (T > 0: −atan(Tω); 0 < ζ, ωn > 0: −(90° + atan((ω² − ωn²)/(2ζωn ω)))).
#pragma once

#include "frequency/freq.h"

namespace sdomain::frequency {

/// True when G has parameters other than one multiplicative gain (then this path applies).
bool has_parameters(const GiNaC::ex& G, const core::context& ctx);

/// The freq analysis with parameters (omega already made by the caller).
freq_result analyze_freq_symbolic(const GiNaC::ex& G, const std::vector<GiNaC::ex>& omegas,
                                  core::context& ctx, const GiNaC::ex& omega);

} // namespace sdomain::frequency
