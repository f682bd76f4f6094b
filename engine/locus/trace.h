// Numeric tracing of the root-locus branches: the roots of A(s) + K*B(s) on an adaptive
// grid of gains from K = 0 (the open-loop poles) to a gain where every branch has reached
// a zero or is well out on its asymptote.
//
// Each gain's roots come from the previous gain's by Aberth-Ehrlich iterations (a
// simultaneous Newton method with mutual repulsion; Aberth 1973), with a companion-matrix
// eigenvalue solve as the fallback. The grid is refined by bisection where the roots move
// most (in the plane, relative to the size of the picture and to the distance between
// roots), so it is finest near break points, where dK/ds = 0 and the roots move fastest;
// the break-point and jw-crossing gains are nodes of the grid. Consecutive root sets are
// matched by minimum-cost assignment, so branches never swap.
#pragma once

#include <complex>
#include <vector>

namespace sdomain::locus {

/// The numeric data of a locus (everything in doubles).
struct locus_problem {
    std::vector<double> A, B;                ///< coefficients, lowest power first; A monic
    int sign = 1;                            ///< +1: K >= 0; -1: K <= 0
    std::vector<std::complex<double>> poles; ///< the roots of A, repeated by multiplicity
    std::vector<std::complex<double>> zeros; ///< the roots of B, repeated by multiplicity
    std::complex<double> center;             ///< middle of the interesting region
    double radius = 1;                       ///< its size (poles, zeros, break points, crossings)
    double centroid = 0;                     ///< of the asymptotes (when n > m)
    std::vector<double> asymptote_angles;    ///< degrees
    std::vector<double> critical_gains;      ///< |K| of break points and crossings on the locus
};

struct trace_options {
    int steps = 400;     ///< gain steps (intervals of the grid)
    double gain_end = 0; ///< |K| at the end; 0 chooses it (choose_gain_end)
};

struct traced_branch {
    std::vector<std::complex<double>> s; ///< the root at each gain of trace_result::gains
    int from_pole = -1;                  ///< index into locus_problem::poles
    int to_zero = -1;                    ///< index into locus_problem::zeros, or -1
    bool to_infinity = false;            ///< leaves along an asymptote
    double asymptote_angle = 0;          ///< degrees (when to_infinity)
    bool through_infinity = false;       ///< passes through s = oo at a finite gain (n = m)
};

struct trace_result {
    std::vector<double> gains; ///< K at each node (signed), |K| increasing
    std::vector<traced_branch> branches;
    double gain_end = 0;      ///< |K| at the end
    double infinity_gain = 0; ///< |K| where a root passes through oo (0: none)
    double max_residual = 0;  ///< max |A + K*B| / sum |coeff|*|s|^i over all points
    int fallbacks = 0;        ///< eigenvalue solves (Aberth did not converge)
    bool complete = true;     ///< every branch ends at a zero or out on an asymptote
};

/// A gain range that shows every branch's limit: each root within 2% of the picture's
/// size from a zero, or beyond 2.5 times that size on an asymptote. Sets `complete` false
/// when no such gain below 1e60 exists.
double choose_gain_end(const locus_problem& p, bool* complete = nullptr);

/// Trace the branches. Throws std::invalid_argument for an inconsistent problem.
trace_result trace_branches(const locus_problem& p, const trace_options& opt);

/// The roots of A + K*B at one gain (companion-matrix eigenvalues, polished).
std::vector<std::complex<double>> roots_at_gain(const locus_problem& p, double K);

/// |A(s) + K*B(s)| / sum |a_i + K*b_i| * |s|^i.
double relative_residual(const locus_problem& p, double K, std::complex<double> s);

} // namespace sdomain::locus
