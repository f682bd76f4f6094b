// Mason's gain formula (S. J. Mason, "Feedback theory: further properties of signal flow
// graphs", Proc. IRE 44(7), 1956; Ogata, Modern Control Engineering, sec. on signal flow
// graphs):
//     T = sum_k P_k * Delta_k / Delta,
//     Delta = 1 - sum L_i + sum L_i L_j - sum L_i L_j L_k + ...   (products over loops
//             that touch pairwise nowhere),
// P_k the forward path gains and Delta_k the Delta of the loops not touching path k.
#pragma once

#include "blocks/loops.h"
#include "blocks/solve.h"
#include "core/derivation.h"

#include <vector>

namespace sdomain::blocks {

struct mason_path {
    chain path;
    GiNaC::ex cofactor;         ///< Delta_k, simplified
    std::vector<int> untouched; ///< the loops (indices) that do not touch the path
};

struct mason_pair {
    int output = 0, input = 0;
    std::vector<mason_path> paths;
    GiNaC::ex numerator; ///< sum P_k Delta_k (simplified)
    GiNaC::ex tf;        ///< numerator / Delta (simplified)
};

struct mason_result {
    std::vector<chain> loops;
    /// sets[k-1]: the sets of k loops that touch pairwise nowhere (k = 1: every loop).
    std::vector<std::vector<std::vector<int>>> sets;
    GiNaC::ex delta;               ///< simplified
    GiNaC::ex delta_written;       ///< 1 - (L1 + L2) + L1*L2 ... in the loop gains, unsimplified
    std::vector<mason_pair> pairs; ///< every output, every input
};

/// Mason's formula for every output/input pair of the diagram. Throws unsupported_error
/// past the loop/path limits and for Delta = 0 (a singular diagram).
mason_result mason(const diagram& d);

/// The --steps terms as the course writes them: loops, non-touching sets,
/// Delta = 1 - (sum of loop gains) + ..., each path P_k with its Delta_k, and
/// T = (sum P_k Delta_k)/Delta over the Delta printed (the transfer functions of `sol`
/// where they read differently).
void mason_steps(const diagram& d, const mason_result& m, const solution& sol,
                 core::derivation& steps);

} // namespace sdomain::blocks
