// Exact root counts of a polynomial with rational coefficients: how many roots lie in the
// open right half-plane, the open left half-plane and on the imaginary axis (DESIGN.md §6).
//
//   1. p = s^z p1 strips the roots at the origin.
//   2. g = gcd(p1(s), p1(-s)) holds every root r whose mirror -r is also a root; g is even,
//      g(s) = h(s^2). A real root u < 0 of h is a pair +-j*sqrt(-u); every other root of h
//      gives one root in each half-plane.
//   3. q = p1/g has no mirrored roots (so none on the imaginary axis); its right-half-plane
//      count comes from the argument principle as a Cauchy index, computed by a Sturm chain
//      (Gantmacher, The Theory of Matrices II, ch. XV §3). The chain is Routh's algorithm
//      with the degree drops that the epsilon method only imitates, so it is exact.
#pragma once

#include "core/qpoly.h"

namespace sdomain::stability {

/// Roots counted with multiplicity. `jw` includes the roots at the origin.
struct root_counts {
    int rhp = 0, lhp = 0, jw = 0;
    int origin = 0; ///< roots at s = 0 (counted in jw as well)

    bool stable() const { return rhp == 0 && jw == 0; }
    bool operator==(const root_counts& o) const {
        return rhp == o.rhp && lhp == o.lhp && jw == o.jw && origin == o.origin;
    }
    bool operator!=(const root_counts& o) const { return !(*this == o); }
};

/// The decomposition p = s^origin * g(s) * q(s) of step 1-3, with the counts.
struct mirror_split {
    int origin = 0;
    core::qpoly p1;     ///< p / s^origin
    core::qpoly g;      ///< gcd(p1(s), p1(-s)), monic and even (1 when there is none)
    core::qpoly h;      ///< g(s) = h(s^2)
    core::qpoly q;      ///< p1 / g: no two roots r, -r
    int h_negative = 0; ///< real roots u < 0 of h, with multiplicity: the jw pairs
    int rhp_q = 0;      ///< roots of q with positive real part
    root_counts counts;
};

/// Counts of a non-zero polynomial (throws std::invalid_argument for the zero polynomial).
mirror_split split_and_count(const core::qpoly& p);
root_counts count_roots(const core::qpoly& p);

/// Roots with positive real part of a polynomial without roots on the imaginary axis
/// (p(0) != 0 and no pair +-j*w): the Cauchy index of Im p(jw) / Re p(jw) by Sturm.
int rhp_without_axis_roots(const core::qpoly& p);

} // namespace sdomain::stability
