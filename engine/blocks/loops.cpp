#include "blocks/loops.h"

#include "core/deadline.h"
#include "core/errors.h"

#include <algorithm>
#include <functional>

namespace sdomain::blocks {

using GiNaC::ex;

bool signal_set::meets(const signal_set& o) const {
    for (size_t k = 0; k < words.size() && k < o.words.size(); ++k)
        if (words[k] & o.words[k]) return true;
    return false;
}

void signal_set::unite(const signal_set& o) {
    for (size_t k = 0; k < words.size() && k < o.words.size(); ++k) words[k] |= o.words[k];
}

signal_set signals_of(const chain& c, size_t n) {
    signal_set s(n);
    for (int i : c.signals) s.add(i);
    return s;
}

std::string chain_text(const diagram& d, const chain& c, bool loop) {
    std::string s;
    for (size_t k = 0; k < c.signals.size(); ++k)
        s += (k ? " -> " : "") + d.signals[c.signals[k]].name;
    if (loop) s += " -> " + d.signals[c.signals.front()].name;
    return s;
}

namespace {

// Work bound for the searches (branch visits), so a dense graph cannot hang the CLI.
constexpr size_t max_visits = 20000000;

ex product(const diagram& d, const std::vector<int>& branches) {
    ex g = 1;
    for (int b : branches) g *= d.branches[b].gain;
    return g;
}

} // namespace

std::vector<chain> find_loops(const diagram& d, bool strict, bool* complete,
                              const std::vector<bool>* within) {
    const int n = static_cast<int>(d.signals.size());
    std::vector<std::vector<int>> out(n);
    for (size_t k = 0; k < d.branches.size(); ++k)
        out[d.branches[k].from].push_back(static_cast<int>(k));
    std::vector<chain> loops;
    if (complete) *complete = true;
    size_t visits = 0;
    bool stop = false;
    auto over = [&](const std::string& what) {
        if (strict)
            throw unsupported_error("the diagram has more than " + what +
                                    " for Mason's gain formula (solve it without --mason)");
        stop = true;
        if (complete) *complete = false;
    };
    auto allowed = [&](int v) { return !within || (*within)[v]; };
    for (int start = 0; start < n && !stop; ++start) {
        if (!allowed(start)) continue;
        // Signals >= start that can return to start through signals >= start.
        std::vector<bool> back(n, false);
        std::vector<int> stack = {start};
        back[start] = true;
        while (!stack.empty()) {
            int v = stack.back();
            stack.pop_back();
            for (const auto& b : d.branches)
                if (b.to == v && b.from > start && allowed(b.from) && !back[b.from]) {
                    back[b.from] = true;
                    stack.push_back(b.from);
                }
        }
        std::vector<bool> on(n, false);
        std::vector<int> sig = {start}, br;
        on[start] = true;
        std::function<void(int)> dfs = [&](int v) {
            for (int k : out[v]) {
                if (stop) return;
                if ((++visits & 4095) == 0) core::check_deadline();
                if (visits > max_visits) {
                    over("a searchable number of loops");
                    return;
                }
                int w = d.branches[k].to;
                if (w == start) {
                    br.push_back(k);
                    loops.push_back({sig, br, product(d, br)});
                    br.pop_back();
                    if (loops.size() > max_loops) {
                        over(std::to_string(max_loops) + " loops");
                        loops.pop_back();
                        return;
                    }
                    continue;
                }
                if (w < start || on[w] || !back[w]) continue;
                on[w] = true;
                sig.push_back(w);
                br.push_back(k);
                dfs(w);
                br.pop_back();
                sig.pop_back();
                on[w] = false;
            }
        };
        dfs(start);
    }
    return loops;
}

std::vector<chain> find_paths(const diagram& d, int input, int output) {
    const int n = static_cast<int>(d.signals.size());
    std::vector<std::vector<int>> out(n);
    for (size_t k = 0; k < d.branches.size(); ++k)
        out[d.branches[k].from].push_back(static_cast<int>(k));
    // Signals from which the output can be reached.
    std::vector<bool> reach(n, false);
    std::vector<int> stack = {output};
    reach[output] = true;
    while (!stack.empty()) {
        int v = stack.back();
        stack.pop_back();
        for (const auto& b : d.branches)
            if (b.to == v && !reach[b.from]) {
                reach[b.from] = true;
                stack.push_back(b.from);
            }
    }
    std::vector<chain> paths;
    if (!reach[input] || input == output) return paths;
    std::vector<bool> on(n, false);
    std::vector<int> sig = {input}, br;
    on[input] = true;
    size_t visits = 0;
    std::function<void(int)> dfs = [&](int v) {
        for (int k : out[v]) {
            if (++visits > max_visits)
                throw unsupported_error(
                    "the diagram has too many forward paths for Mason's gain formula "
                    "(solve it without --mason)");
            int w = d.branches[k].to;
            if (on[w] || !reach[w]) continue;
            sig.push_back(w);
            br.push_back(k);
            if (w == output) {
                paths.push_back({sig, br, product(d, br)});
                if (paths.size() > max_paths)
                    throw unsupported_error(
                        "the diagram has more than " + std::to_string(max_paths) +
                        " forward paths for Mason's gain formula (solve it without --mason)");
            } else {
                on[w] = true;
                dfs(w);
                on[w] = false;
            }
            br.pop_back();
            sig.pop_back();
        }
    };
    dfs(input);
    return paths;
}

std::vector<std::vector<std::vector<int>>> non_touching_sets(const std::vector<chain>& loops,
                                                             size_t n) {
    std::vector<signal_set> sets;
    for (const auto& l : loops) sets.push_back(signals_of(l, n));
    std::vector<std::vector<std::vector<int>>> by_size;
    size_t count = 0;
    std::vector<int> cur;
    std::function<void(int, const signal_set&)> grow = [&](int from, const signal_set& used) {
        for (int j = from; j < static_cast<int>(loops.size()); ++j) {
            if (used.meets(sets[j])) continue;
            cur.push_back(j);
            if (by_size.size() < cur.size()) by_size.resize(cur.size());
            by_size[cur.size() - 1].push_back(cur);
            if (++count > max_loop_sets)
                throw unsupported_error(
                    "the diagram has more than " + std::to_string(max_loop_sets) +
                    " sets of non-touching loops for Mason's gain formula (solve it "
                    "without --mason)");
            signal_set u = used;
            u.unite(sets[j]);
            grow(j + 1, u);
            cur.pop_back();
        }
    };
    grow(0, signal_set(n));
    return by_size;
}

std::vector<int> strong_components(const diagram& d, int* count) {
    const int n = static_cast<int>(d.signals.size());
    std::vector<std::vector<int>> succ(n);
    for (const auto& b : d.branches) succ[b.from].push_back(b.to);
    std::vector<int> index(n, -1), low(n, 0), comp(n, -1), stack;
    std::vector<bool> on(n, false);
    int next = 0, ncomp = 0;
    std::function<void(int)> visit = [&](int v) {
        index[v] = low[v] = next++;
        stack.push_back(v);
        on[v] = true;
        for (int w : succ[v]) {
            if (index[w] < 0) {
                visit(w);
                low[v] = std::min(low[v], low[w]);
            } else if (on[w]) {
                low[v] = std::min(low[v], index[w]);
            }
        }
        if (low[v] == index[v]) {
            while (true) {
                int w = stack.back();
                stack.pop_back();
                on[w] = false;
                comp[w] = ncomp;
                if (w == v) break;
            }
            ++ncomp;
        }
    };
    for (int v = 0; v < n; ++v)
        if (index[v] < 0) visit(v);
    if (count) *count = ncomp;
    return comp;
}

} // namespace sdomain::blocks
