// Routh-Hurwitz timings (issue #3 targets, measured on this machine):
//   one parameter, table + exact range, s(s+1)...(s+n-1) + K: n = 10 under 30 ms, n = 12
//   under 90 ms; two parameters (s+1)^n + K1*s + K2: n = 8 under 1 s.
// A plain timed program (not run by CTest): build/tests/bench/bench_stability
#include "bench_util.h"
#include "core/context.h"
#include "core/parser.h"
#include "core/qpoly.h"
#include "stability/batch_hurwitz.h"
#include "stability/root_count.h"
#include "stability/routh.h"

#include <chrono>
#include <cstdio>
#include <random>
#include <string>

using namespace sdomain;

namespace {
std::string falling(int n) { // s(s+1)...(s+n-1)
    std::string e = "s";
    for (int k = 1; k < n; ++k) e += "*(s+" + std::to_string(k) + ")";
    return e;
}

// What `sdomain routh TEXT` computes (without --steps unless `steps`).
stability::routh_result analyse(const std::string& text, bool steps = false) {
    core::context ctx;
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    GiNaC::ex p = core::parse(text, ctx, o).value;
    stability::routh_options ro;
    ro.steps = steps;
    return stability::analyze_routh(p, ctx, ro);
}
// 10^6 random degree-8 rows through the batch: ns per row, and the rows the filter left
// to the exact pass (integer Routh arrays, then the exact counter).
void batch_rows() {
    const size_t rows = 1000000, cols = 9;
    std::mt19937_64 rng(18);
    std::uniform_int_distribution<int> digit(1, 9);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<std::int64_t> ints(rows * cols);
    std::vector<double> floats(rows * cols);
    for (auto& v : ints) v = digit(rng);
    for (auto& v : floats) v = unit(rng);
    std::vector<std::uint8_t> stable(rows);
    std::vector<stability::filter_status> status(rows);
    stability::batch_output out;
    out.stable = stable.data();
    auto report = [&](const char* what, auto* data) {
        double filter_ms =
            best_of(3, [&] { stability::hurwitz_filter(data, rows, cols, status.data(), out); });
        stability::batch_report r;
        double ms = best_of(3, [&] { r = stability::hurwitz_batch(data, rows, cols, out); });
        size_t n_stable = 0;
        for (auto s : stable) n_stable += s;
        std::printf(
            "%-46s %6d %10.2f  filter %.1f ns/row, %.1f ns/row in all; %zu rows to the exact "
            "pass, %zu stable\n",
            what, 8, ms, filter_ms * 1e6 / rows, ms * 1e6 / rows, r.exact, n_stable);
    };
    report("batch: 10^6 rows, integers 1..9", ints.data());
    report("batch: 10^6 rows, floats in (0, 1)", floats.data());
}
} // namespace

int main() {
    std::printf("%-46s %6s %10s  %s\n", "workload", "n", "ms (best)", "result");
    for (int n = 3; n <= 14; ++n) {
        std::string text = falling(n) + "+K";
        stability::routh_result r;
        double ms = best_of(n <= 10 ? 5 : 3, [&] { r = analyse(text); });
        std::string res;
        for (const auto& c : r.conditions.conditions) res += (res.empty() ? "" : " and ") + c.text;
        if (res.size() > 60) res = res.substr(0, 57) + "...";
        std::printf("%-46s %6d %10.2f  %s\n", "one parameter: s(s+1)...(s+n-1) + K", n, ms,
                    res.c_str());
    }
    for (int n : {10, 12}) {
        std::string text = falling(n) + "+K";
        double ms = best_of(3, [&] { analyse(text, true); });
        std::printf("%-46s %6d %10.2f\n", "  the same with the derivation (--steps)", n, ms);
    }
    for (int n = 3; n <= 10; ++n) {
        std::string text = "(s+1)^" + std::to_string(n) + "+K1*s+K2";
        stability::routh_result r;
        double ms = best_of(n <= 8 ? 3 : 1, [&] { r = analyse(text); });
        std::printf("%-46s %6d %10.2f  %zu conditions, %zu stable cells%s\n",
                    "two parameters: (s+1)^n + K1*s + K2", n, ms, r.conditions.conditions.size(),
                    r.regions.size(), r.two_parameters ? "" : " (fallback: Lienard-Chipart)");
    }
    // The exact counter alone: 10,000 random integer polynomials of degree 1..12.
    std::mt19937 rng(7);
    std::vector<core::qpoly> polys;
    for (int i = 0; i < 10000; ++i) {
        int n = 1 + static_cast<int>(rng() % 12);
        std::vector<GiNaC::numeric> c;
        for (int k = 0; k <= n; ++k) c.push_back(GiNaC::numeric(static_cast<int>(rng() % 19) - 9));
        if (c.back().is_zero()) c.back() = 1;
        polys.emplace_back(c);
    }
    double ms = best_of(1, [&] {
        for (const auto& p : polys) stability::count_roots(p);
    });
    std::printf("%-46s %6s %10.2f\n", "exact counts, 10,000 random polynomials", "1-12", ms);
    batch_rows();
    return 0;
}
