// Positive real roots by Descartes' rule of signs with bisection (the Vincent–Collins–Akritas
// method: Collins and Akritas, "Polynomial real root isolation using Descartes' rule of
// signs", SYMSAC 1976), in integer arithmetic: no Sturm chain, whose rational remainders
// dominate the cost for the degree-10 polynomials of the frequency domain. And a modular
// test that p is square-free, which the rule needs.
#pragma once

#include "core/qpoly.h"

#include <vector>

namespace sdomain::core {

/// The roots u > 0 of the square-free p (throws std::invalid_argument otherwise), increasing,
/// each isolated in an open interval (lo, hi) free of other roots, or exact (lo == hi) when
/// a bisection point hit it.
std::vector<real_root> descartes_positive_roots(const qpoly& p);

/// p with each root once: p itself when a gcd modulo a large prime shows p and p' coprime
/// (the usual case, found without rational arithmetic), else squarefree_part(p).
qpoly squarefree_fast(const qpoly& p);

/// true when a gcd modulo a large prime shows a and b coprime over Q (false: they may not be).
bool coprime_fast(const qpoly& a, const qpoly& b);

} // namespace sdomain::core
