// A cheap, certain "this expression is not identically zero" test: evaluate it at random
// points modulo a large prime (Schwartz-Zippel). A non-zero value proves the rational
// function non-zero; a zero value or a node the evaluator cannot handle (pi, sqrt(2),
// functions) leaves the question open and the caller falls back to normal().
#pragma once

#include <ginac/ginac.h>

namespace sdomain::core {

/// True when e is certainly not the zero function; false means "not known" (it may still
/// be non-zero). Cost: linear in the size of the expression tree, logarithmic in exponents.
bool provably_nonzero(const GiNaC::ex& e);

} // namespace sdomain::core
