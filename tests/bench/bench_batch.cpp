// Throughput of `sdomain batch`: 100,000 numeric degree-8 stability checks (hurwitz lines,
// random integer coefficients, stable and unstable mixed) with --jobs 1 and --jobs 2,
// and the same checks as full `routh` lines for comparison (fewer of them).
// Run: build/tests/bench/bench_batch [PATH_TO_SDOMAIN]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

namespace {
double run_batch(const std::string& bin, const std::string& file, int jobs, int lines) {
    std::string cmd = bin + " batch " + file + " --jobs " + std::to_string(jobs) + " --quiet > /dev/null";
    auto t0 = std::chrono::steady_clock::now();
    int rc = std::system(cmd.c_str());
    auto t1 = std::chrono::steady_clock::now();
    if (rc != 0) std::fprintf(stderr, "batch failed (%d)\n", rc);
    double secs = std::chrono::duration<double>(t1 - t0).count();
    std::printf("%-40s %8d lines  jobs %d  %8.3f s  %10.0f checks/s\n", file.c_str(), lines, jobs, secs,
                lines / secs);
    return secs;
}
} // namespace

int main(int argc, char** argv) {
    std::string bin = argc > 1 ? argv[1] : SDOMAIN_BIN_PATH;
    std::mt19937 rng(8);
    const int n = 100000;
    std::string hurwitz = "/tmp/sdomain_bench_hurwitz.jsonl", routh = "/tmp/sdomain_bench_routh.jsonl";
    {
        std::ofstream h(hurwitz), r(routh);
        for (int i = 0; i < n; ++i) {
            std::string coeffs, poly;
            for (int k = 8; k >= 0; --k) {
                int c = k == 8 ? 1 : 1 + static_cast<int>(rng() % 60) - (i % 4 == 0 ? 20 : 0);
                coeffs += (k < 8 ? " " : "") + std::to_string(c);
                poly += (k < 8 ? "+" : "") + std::string("(") + std::to_string(c) + ")*s^" + std::to_string(k);
            }
            h << "{\"command\": \"hurwitz\", \"args\": [\"" << coeffs << "\"]}\n";
            if (i < 2000) r << "{\"command\": \"routh\", \"args\": [\"" << poly << "\"]}\n";
        }
    }
    std::printf("sdomain batch throughput (numeric degree-8 stability checks)\n");
    run_batch(bin, hurwitz, 1, n);
    run_batch(bin, hurwitz, 2, n);
    run_batch(bin, routh, 2, 2000);
    return 0;
}
