// The derivation of a root locus as the course writes it: the characteristic equation,
// the open-loop poles and zeros, rules 3-7 (real-axis segments, asymptotes and centroid,
// break points from dK/ds = 0, the jw crossings from A(jw) + K B(jw) = (...) + j(...),
// departure and arrival angles), the branches and the criteria at a test point. Prose
// marks its mathematics (core/prose.h) so LaTeX and Markdown typeset it.
#pragma once

#include "locus/locus.h"

namespace sdomain::locus {

/// Fill r.steps from the computed rules (r must be analysed).
void describe_locus(root_locus& r, core::context& ctx);

/// A pole, zero or break point as people read it: exact when it is, else its decimal to six
/// significant digits (0.375977 + 1.07653j, not the 17 digits JSON keeps).
core::math_line& shown_point(core::math_line& l, const algebraic_point& p);

/// An expression with its floating-point numbers (the numeric roots of factors of degree
/// >= 3) cut to six significant digits, for people; exact numbers are left alone.
GiNaC::ex short_floats(const GiNaC::ex& e);

/// The open loop as the headline shows it: the student's own form when it reads K*B/A as
/// typed (K/(s*(s + 1)*(s + 2)), never expanded), else the equivalent loop K*B/A with A and
/// B factored over Q.
GiNaC::ex headline_loop(const root_locus& r);

} // namespace sdomain::locus
