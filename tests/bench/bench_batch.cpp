// Throughput of `sdomain batch`: 100,000 numeric degree-8 stability checks (hurwitz lines,
// random integer coefficients, stable and unstable mixed) with --jobs 1 and --jobs 2,
// and the same checks as full `routh` lines for comparison (fewer of them).
// Then a mixed 100,000-line file (hurwitz, tf, routh, laplace and bad lines): the output
// of --jobs 1 and --jobs 2 must be identical, one line per input line, every bad line
// reported in its place (exit 1 from the benchmark otherwise).
// Run: build/tests/bench/bench_batch [PATH_TO_SDOMAIN]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {
double run_batch(const std::string& bin, const std::string& file, int jobs, int lines) {
    std::string cmd =
        bin + " batch " + file + " --jobs " + std::to_string(jobs) + " --quiet > /dev/null";
    auto t0 = std::chrono::steady_clock::now();
    int rc = std::system(cmd.c_str());
    auto t1 = std::chrono::steady_clock::now();
    if (rc != 0) std::fprintf(stderr, "batch failed (%d)\n", rc);
    double secs = std::chrono::duration<double>(t1 - t0).count();
    std::printf("%-40s %8d lines  jobs %d  %8.3f s  %10.0f checks/s\n", file.c_str(), lines, jobs,
                secs, lines / secs);
    return secs;
}
} // namespace

int main(int argc, char** argv) {
    std::string bin = argc > 1 ? argv[1] : SDOMAIN_BIN_PATH;
    std::mt19937 rng(8);
    const int n = 100000;
    std::string hurwitz = "/tmp/sdomain_bench_hurwitz.jsonl",
                routh = "/tmp/sdomain_bench_routh.jsonl";
    {
        std::ofstream h(hurwitz), r(routh);
        for (int i = 0; i < n; ++i) {
            std::string coeffs, poly;
            for (int k = 8; k >= 0; --k) {
                int c = k == 8 ? 1 : 1 + static_cast<int>(rng() % 60) - (i % 4 == 0 ? 20 : 0);
                coeffs += (k < 8 ? " " : "") + std::to_string(c);
                poly += (k < 8 ? "+" : "") + std::string("(") + std::to_string(c) + ")*s^" +
                        std::to_string(k);
            }
            h << "{\"command\": \"hurwitz\", \"args\": [\"" << coeffs << "\"]}\n";
            if (i < 2000) r << "{\"command\": \"routh\", \"args\": [\"" << poly << "\"]}\n";
        }
    }
    std::printf("sdomain batch throughput (numeric degree-8 stability checks)\n");
    run_batch(bin, hurwitz, 1, n);
    run_batch(bin, hurwitz, 2, n);
    run_batch(bin, routh, 2, 2000);

    // the mixed file
    std::string mixed = "/tmp/sdomain_bench_mixed.jsonl";
    std::vector<int> bad;
    {
        std::ofstream m(mixed);
        for (int i = 0; i < n; ++i) {
            int kind = static_cast<int>(rng() % 100);
            if (kind < 1) {
                bad.push_back(i + 1);
                m << (i % 2 ? "{\"command\": \"tf\", \"args\": [\"(s+1\"]}\n"
                            : "not json at all\n");
            } else if (kind < 4) {
                m << "{\"command\": \"routh\", \"args\": [\"s^3+" << 1 + i % 7
                  << "*s^2+2*s+K\"]}\n";
            } else if (kind < 8) {
                m << "{\"command\": \"tf\", \"args\": [\"" << 1 + i % 9 << "/((s+1)*(s+"
                  << 2 + i % 5 << "))\"]}\n";
            } else if (kind < 10) {
                m << "{\"command\": \"laplace\", \"args\": [\"t^" << i % 4 << "*exp(-" << 1 + i % 3
                  << "*t)\"]}\n";
            } else {
                m << "{\"command\": \"hurwitz\", \"args\": [\"1 " << 1 + i % 5 << " " << 1 + i % 11
                  << " " << i % 13 << "\"]}\n";
            }
        }
    }
    auto run_to = [&](int jobs, const std::string& out) {
        std::string cmd =
            bin + " batch " + mixed + " --jobs " + std::to_string(jobs) + " --quiet > " + out;
        auto t0 = std::chrono::steady_clock::now();
        int rc = std::system(cmd.c_str());
        double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%-40s %8d lines  jobs %d  %8.3f s  %10.0f lines/s (mixed)\n", mixed.c_str(), n,
                    jobs, secs, n / secs);
        return rc;
    };
    int rc1 = run_to(1, "/tmp/sdomain_bench_mixed.1"),
        rc2 = run_to(2, "/tmp/sdomain_bench_mixed.2");
    std::ifstream a("/tmp/sdomain_bench_mixed.1"), b("/tmp/sdomain_bench_mixed.2");
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    std::vector<std::string> lines;
    for (std::string l; std::getline(sa, l);) lines.push_back(l);
    bool ok = rc1 == 0 && rc2 == 0 && sa.str() == sb.str() && static_cast<int>(lines.size()) == n;
    size_t bad_seen = 0;
    for (int at : bad)
        if (at <= static_cast<int>(lines.size()) &&
            lines[at - 1].find("\"status\":2") != std::string::npos &&
            lines[at - 1].find("\"line\":" + std::to_string(at) + ",") != std::string::npos)
            ++bad_seen;
    ok = ok && bad_seen == bad.size();
    std::printf(
        "mixed: %zu lines out, --jobs 1 and 2 %s, %zu of %zu bad lines reported in place: %s\n",
        lines.size(), sa.str() == sb.str() ? "identical" : "DIFFER", bad_seen, bad.size(),
        ok ? "ok" : "FAILED");
    return ok ? 0 : 1;
}
