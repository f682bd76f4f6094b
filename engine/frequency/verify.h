// --verify for the frequency domain: each answer re-checked by a different, numeric route.
//   freq:    the parts, |G|² and the phase against G(jω) evaluated in complex doubles;
//   margins: each crossover against L(jω) (real there, |L| = 1 there), the margins against
//            the phase of L, the closed-loop verdict against numeric closed-loop poles;
//   nyquist: N against the winding number of 1 + L(s) summed along the indented contour,
//            Z against the numeric closed-loop poles (for each gain range, at a gain inside).
#pragma once

#include "core/verification.h"
#include "frequency/freq.h"
#include "frequency/margins.h"
#include "frequency/nyquist.h"

namespace sdomain::frequency {

/// `s`: the Laplace variable of the context.
core::verification verify_freq(const freq_result& r, const GiNaC::ex& s);
core::verification verify_margins(const margins_result& r);
core::verification verify_nyquist(const nyquist_result& r);

} // namespace sdomain::frequency
