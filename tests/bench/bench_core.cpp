// Core timings: parsing + tf normalisation, exact/numeric roots, real-root isolation.
// A plain timed program (not run by CTest): build/tests/bench/bench_core
#include "core/context.h"
#include "core/parser.h"
#include "core/qpoly.h"
#include "core/roots.h"
#include "core/transfer_function.h"

#include <chrono>
#include <cstdio>
#include <string>

using namespace sdomain::core;

namespace {
template <class F>
double best_of(int reps, F f) {
    double best = 1e99;
    for (int r = 0; r < reps; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    return best;
}

std::string product_of_roots(int n) { // (s+1)(s+2)...(s+n)
    std::string e;
    for (int k = 1; k <= n; ++k) e += (k > 1 ? "*" : "") + std::string("(s+") + std::to_string(k) + ")";
    return e;
}
} // namespace

int main() {
    std::printf("%-44s %8s %10s\n", "workload", "size", "ms (best)");
    for (int n : {4, 8, 12, 16, 24}) {
        std::string g = "1/(" + product_of_roots(n) + ")";
        double ms = best_of(5, [&] {
            context ctx;
            parse_options o;
            o.rational_in_s = true;
            analyze_tf(parse(g, ctx, o).value, ctx);
        });
        std::printf("%-44s %8d %10.3f\n", "tf 1/((s+1)...(s+n)) (exact poles)", n, ms);
    }
    for (int n : {5, 8, 12, 16, 20}) {
        std::string p = "s^" + std::to_string(n) + "+s+1";
        double ms = best_of(5, [&] {
            context ctx;
            analyze_roots(parse(p, ctx).value, ctx);
        });
        std::printf("%-44s %8d %10.3f\n", "roots s^n+s+1 (numeric, 30 digits)", n, ms);
    }
    for (int n : {4, 8, 12, 16}) {
        context ctx;
        qpoly p = qpoly::from_expr(GiNaC::expand(parse(product_of_roots(n), ctx).value), ctx.s());
        double ms = best_of(5, [&] { isolate_real_roots(p); });
        std::printf("%-44s %8d %10.3f\n", "isolate real roots of (s+1)...(s+n)", n, ms);
    }
    return 0;
}
