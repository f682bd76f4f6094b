// Shared by the benchmarks: the best wall time of `reps` runs of f, in milliseconds.
#pragma once

#include <algorithm>
#include <chrono>

template <class F> double best_of(int reps, F f) {
    double best = 1e99;
    for (int r = 0; r < reps; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    return best;
}
