// Self-checks of a result (--verify): numeric re-evaluation of what was computed exactly.
#pragma once

#include "core/roots.h"
#include "core/verification.h"

namespace sdomain::core {

/// Every listed root r of p satisfies |p(r)| <= tol * sum |a_i| |r|^i (40-digit evaluation).
verification verify_roots(const poly& p, const root_set& roots, double tol = 1e-20);

} // namespace sdomain::core
