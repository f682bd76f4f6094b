// Root-locus timings (issue 6 target: the rules plus a traced tenth-order locus with 2,000
// gain steps in under 50 ms). A plain timed program (not run by CTest):
//   build/tests/bench/bench_locus
#include "core/context.h"
#include "core/parser.h"
#include "locus/locus.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace sdomain;

namespace {

template <class F> void timed(const char* what, int size, int reps, F f) {
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        auto t1 = std::chrono::steady_clock::now();
        t.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
    std::sort(t.begin(), t.end());
    std::printf("%-58s %6d %10.3f %10.3f\n", what, size, t.front(), t[t.size() / 2]);
}

locus::root_locus run(const std::string& g, int steps, bool trace) {
    core::context ctx;
    core::parse_options po;
    po.where = core::domain::s_domain;
    po.rational_in_s = true;
    ctx.parameter("K");
    GiNaC::ex e = core::parse(g, ctx, po).value;
    locus::locus_options opt;
    opt.steps = steps;
    opt.trace = trace;
    return locus::analyze_locus(locus::make_loop(e, ctx, "K"), ctx, opt);
}

} // namespace

int main() {
    struct workload {
        const char* name;
        std::string loop;
    };
    std::vector<workload> loops = {
        {"course K/(s(s+1)(s+2))", "K/(s*(s+1)*(s+2))"},
        {"10th order, 3 zeros (mixed real/complex)",
         "K*(s+1)*(s^2+2*s+5)/(s*(s+2)*(s+3)^2*(s^2+s+4)*(s^2+6*s+10)*(s+1/2)*(s+4))"},
        {"10th order, no zeros, distinct real poles",
         "K/((s+1)*(s+2)*(s+3)*(s+4)*(s+5)*(s+6)*(s+7)*(s+8)*(s+9)*(s+10))"},
        {"10th order, 5 zeros, irreducible cubic factors",
         "K*(s^3+2*s^2+3*s+5)*(s^2+s+1)/((s^3+3*s^2+4*s+1)*(s^3+s+7)*(s^4+2*s^3+6*s^2+3*s+2))"},
    };
    std::printf("%-58s %6s %10s %10s\n", "workload", "steps", "ms (best)", "ms (median)");
    for (const auto& w : loops) {
        std::printf("%s\n", w.name);
        timed("  rules only (exact)", 0, 7, [&] { run(w.loop, 1, false); });
        for (int steps : {400, 2000}) {
            timed("  rules + traced branches", steps, 7, [&] { run(w.loop, steps, true); });
        }
        locus::root_locus r = run(w.loop, 2000, true);
        std::printf("  order %d, K_end %.4g, %zu nodes, max residual %.2e, eigen fallbacks %d\n",
                    r.n, r.trace.gain_end, r.trace.gains.size(), r.trace.max_residual,
                    r.trace.fallbacks);
    }
    return 0;
}
