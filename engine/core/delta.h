// The Dirac delta and its derivatives as a GiNaC function: DiracDelta(x, n) is the n-th
// derivative of the delta at x (GiNaC has step() for Heaviside, but no delta).
#pragma once

#include <ginac/ginac.h>

namespace GiNaC {
DECLARE_FUNCTION_2P(DiracDelta)
}

namespace sdomain::core {

/// DiracDelta(x, n): the n-th derivative of delta at x.
GiNaC::ex dirac_delta(const GiNaC::ex& x, int n = 0);
/// True if e is a DiracDelta(...) call; `order` receives n.
bool is_dirac_delta(const GiNaC::ex& e, int* order = nullptr);
/// True if e is step(...) (Heaviside).
bool is_heaviside(const GiNaC::ex& e);

} // namespace sdomain::core
