// Minimum-cost assignment (the Hungarian method; Kuhn 1955, Munkres 1957), used to match
// the roots at one gain to the roots at the next so that traced branches never swap.
#pragma once

#include <complex>
#include <vector>

namespace sdomain::locus {

/// For an n x n cost matrix (row-major), the column assigned to each row with the least
/// total cost. O(n^3).
std::vector<int> min_cost_assignment(const std::vector<double>& cost, int n);

/// Reorder `next` so that next[i] continues prev[i]: the assignment minimising the sum of
/// squared distances. When every root's nearest neighbour is distinct (the usual case for
/// small steps) that is the nearest-neighbour map, found without the O(n^3) method.
void match_roots(const std::vector<std::complex<double>>& prev,
                 std::vector<std::complex<double>>& next);

} // namespace sdomain::locus
