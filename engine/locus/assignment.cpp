#include "locus/assignment.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace sdomain::locus {

std::vector<int> min_cost_assignment(const std::vector<double>& cost, int n) {
    if (static_cast<int>(cost.size()) != n * n)
        throw std::invalid_argument("min_cost_assignment: not n x n");
    // Shortest augmenting paths with row/column potentials u, v (1-based; column 0 is
    // the virtual start). p[j] is the row matched to column j.
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(n + 1, 0), v(n + 1, 0), minv(n + 1);
    std::vector<int> p(n + 1, 0), way(n + 1, 0);
    std::vector<char> used(n + 1);
    for (int i = 1; i <= n; ++i) {
        p[0] = i;
        int j0 = 0;
        std::fill(minv.begin(), minv.end(), inf);
        std::fill(used.begin(), used.end(), 0);
        do {
            used[j0] = 1;
            int i0 = p[j0], j1 = 0;
            double delta = inf;
            for (int j = 1; j <= n; ++j) {
                if (used[j]) continue;
                double cur = cost[(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
                if (cur < minv[j]) {
                    minv[j] = cur;
                    way[j] = j0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    j1 = j;
                }
            }
            if (j1 == 0) throw std::runtime_error("min_cost_assignment: non-finite costs");
            for (int j = 0; j <= n; ++j) {
                if (used[j]) {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (p[j0] != 0);
        do {
            int j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
        } while (j0);
    }
    std::vector<int> row_to_col(n, -1);
    for (int j = 1; j <= n; ++j)
        if (p[j] > 0) row_to_col[p[j] - 1] = j - 1;
    return row_to_col;
}

void match_roots(const std::vector<std::complex<double>>& prev,
                 std::vector<std::complex<double>>& next) {
    int n = static_cast<int>(prev.size());
    if (static_cast<int>(next.size()) != n)
        throw std::invalid_argument("match_roots: sizes differ");
    std::vector<int> nearest(n);
    std::vector<char> taken(n, 0);
    bool bijective = true;
    for (int i = 0; i < n && bijective; ++i) {
        int best = 0;
        double bd = std::numeric_limits<double>::infinity();
        for (int j = 0; j < n; ++j) {
            double d = std::norm(prev[i] - next[j]);
            if (d < bd) {
                bd = d;
                best = j;
            }
        }
        if (taken[best]) bijective = false;
        taken[best] = 1;
        nearest[i] = best;
    }
    if (!bijective) {
        std::vector<double> cost(static_cast<size_t>(n) * n);
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) cost[i * n + j] = std::norm(prev[i] - next[j]);
        nearest = min_cost_assignment(cost, n);
    }
    std::vector<std::complex<double>> out(n);
    for (int i = 0; i < n; ++i) out[i] = next[nearest[i]];
    next.swap(out);
}

} // namespace sdomain::locus
