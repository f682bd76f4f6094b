// Loops and forward paths of a signal-flow graph, and the sets of loops that do not touch
// (share no signal) — the combinatorics under Mason's gain formula.
//
// Loops are the elementary circuits of the branch multigraph (two parallel branches give
// two loops), enumerated from their smallest signal within the strongly connected part
// that can return to it (the pruning of Johnson, SIAM J. Comput. 4(1), 1975). Counts are
// bounded: beyond the limits an unsupported_error says so.
#pragma once

#include "blocks/diagram.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sdomain::blocks {

/// A loop or a forward path: the signals in order and the branches between them.
struct chain {
    std::vector<int> signals;  ///< a loop lists its start once (A B C for A->B->C->A)
    std::vector<int> branches; ///< indices into diagram::branches
    GiNaC::ex gain;            ///< the product of the branch gains
};

/// Signals as a bit set, for "touches".
struct signal_set {
    std::vector<std::uint64_t> words;
    explicit signal_set(size_t n = 0) : words((n + 63) / 64, 0) {}
    void add(int i) { words[static_cast<size_t>(i) / 64] |= std::uint64_t(1) << (i % 64); }
    bool meets(const signal_set& o) const;
    void unite(const signal_set& o);
};
signal_set signals_of(const chain& c, size_t n);

/// "E -> U -> F -> Y -> E" for a loop, "R -> E -> U" for a path.
std::string chain_text(const diagram& d, const chain& c, bool loop);

constexpr size_t max_loops = 2000;
constexpr size_t max_paths = 2000;
constexpr size_t max_loop_sets = 200000;

/// Every loop; `limit` bounds the count (throws unsupported_error past it when `strict`,
/// otherwise stops and sets `complete` to false).
std::vector<chain> find_loops(const diagram& d, bool strict, bool* complete = nullptr,
                              const std::vector<bool>* within = nullptr);
/// Every forward path from `input` to `output` (no signal twice).
std::vector<chain> find_paths(const diagram& d, int input, int output);

/// All sets of pairwise non-touching loops (each set's indices ascending), singletons
/// included, grouped by size: sets[k-1] holds the sets of k loops.
std::vector<std::vector<std::vector<int>>> non_touching_sets(const std::vector<chain>& loops,
                                                             size_t n);

/// The signals in the strongly connected components of the graph (Tarjan):
/// component[i] for each signal; components in reverse topological order.
std::vector<int> strong_components(const diagram& d, int* count = nullptr);

} // namespace sdomain::blocks
