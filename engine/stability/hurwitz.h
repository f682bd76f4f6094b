// Hurwitz determinants by fraction-free elimination (Bareiss 1968): exact over Q[K]
// (qpoly in one parameter) or over Q[parameters] (GiNaC polynomials).
//
// For p = a0 s^n + a1 s^(n-1) + ... + an the Hurwitz matrix is H[i][j] = a_{2j-i+1}
// (0-based, a_k = 0 outside 0..n). Its leading principal minors D_1 ... D_n give the
// Routh first column a0, D_1, D_2/D_1, ..., D_n/D_(n-1), and (Hurwitz 1895) p with
// a0 > 0 is stable iff every D_k > 0. By Orlando's formula
// D_(n-1) = (-1)^(n(n-1)/2) a0^(n-1) prod_{i<j} (r_i + r_j): it vanishes exactly when two
// roots sum to zero, which every pair of imaginary-axis roots does.
#pragma once

#include "core/qpoly.h"

#include <ginac/ginac.h>

#include <vector>

namespace sdomain::stability {

/// The leading principal minors D_1 ... D_n of the Hurwitz matrix of the coefficients
/// (highest power first). When some D_k is identically zero the list stops with it (a 0).
std::vector<core::qpoly> hurwitz_minors(const std::vector<core::qpoly>& coeffs);
std::vector<GiNaC::ex> hurwitz_minors(const std::vector<GiNaC::ex>& coeffs);

/// D_k alone (with row pivoting, so also when an earlier minor vanishes); 1 for k = 0.
core::qpoly hurwitz_determinant(const std::vector<core::qpoly>& coeffs, int k);
GiNaC::ex hurwitz_determinant(const std::vector<GiNaC::ex>& coeffs, int k);

} // namespace sdomain::stability
