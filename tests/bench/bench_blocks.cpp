// Timing of the blocks engine: the course's diagrams, random diagrams like the property
// test's (equations, Mason, the rule-based reduction), and growing ladders/loop chains.
//   build/tests/bench/bench_blocks
#include "blocks/blocks.h"
#include "core/context.h"
#include "core/errors.h"

#include <chrono>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>

using namespace sdomain;
using namespace sdomain::blocks;

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

blocks_options opts(const std::string& inputs, const std::string& outputs, bool with_mason,
                    bool steps) {
    blocks_options o;
    o.io.have_inputs = !inputs.empty();
    o.io.inputs = inputs;
    o.io.have_outputs = !outputs.empty();
    o.io.outputs = outputs;
    o.mason = with_mason;
    o.steps = steps;
    return o;
}

void time_one(const char* label, const std::string& text, const blocks_options& o, int reps) {
    double t0 = now();
    size_t tfs = 0;
    for (int k = 0; k < reps; ++k) {
        core::context ctx;
        tfs = analyze_blocks(text, ctx, o).sol.tfs.size();
    }
    std::printf("%-44s %3zu tfs  %9.3f ms\n", label, tfs, (now() - t0) / reps * 1e3);
}

const char* const pool[] = {"G1",      "G2",      "G3",           "H1",      "H2",
                            "K",       "-H1",     "-1",           "2",       "1/2",
                            "-3",      "1/(s+1)", "10/(s*(s+2))", "s/(s+3)", "(s+1)/(s+2)",
                            "K/(s+1)", "-G2",     "G1*H2",        "1"};

std::string random_diagram(std::mt19937& rng, int n) {
    std::uniform_int_distribution<int> nterms(1, 3), pick(0, sizeof(pool) / sizeof(pool[0]) - 1);
    std::uniform_int_distribution<int> src(0, n);
    std::ostringstream os;
    for (int i = 1; i <= n; ++i) {
        os << "X" << i << " = " << (i == 1 ? "R + " : "");
        int k = nterms(rng);
        for (int t = 0; t < k; ++t) {
            int s = src(rng);
            os << (t ? " + " : "") << "(" << pool[pick(rng)] << ")*"
               << (s == 0 ? std::string("R") : "X" + std::to_string(s));
        }
        os << "\n";
    }
    return os.str();
}

// n cascaded loops E_k = Y_{k-1} - H_k*Y_k, Y_k = G_k*E_k (non-touching loops: Mason's
// sets grow as 2^n).
std::string loop_chain(int n) {
    std::ostringstream os;
    for (int k = 1; k <= n; ++k) {
        os << "E" << k << " = " << (k == 1 ? std::string("R") : "Y" + std::to_string(k - 1))
           << " - H" << k << "*Y" << k << "\nY" << k << " = G" << k << "*E" << k << "\n";
    }
    return os.str();
}

// An RC ladder of n sections, numeric: V_k = (I_k - I_{k+1})/(s), I_k = V_{k-1} - V_k.
std::string ladder(int n) {
    std::ostringstream os;
    for (int k = 1; k <= n; ++k) {
        os << "I" << k << " = " << (k == 1 ? std::string("Vin") : "V" + std::to_string(k - 1))
           << " - V" << k << "\n";
        os << "V" << k << " = 1/s*I" << k;
        if (k < n) os << " - 1/s*I" << k + 1;
        os << "\n";
    }
    return os.str();
}

} // namespace

int main() {
    std::printf("course diagrams\n");
    time_one("disturbance (4 signals)", "E = R - H*Y; U = C*E; F = D + U; Y = G*F",
             opts("R,D", "", false, false), 50);
    time_one("disturbance --steps", "E = R - H*Y; U = C*E; F = D + U; Y = G*F",
             opts("R,D", "", false, true), 20);
    time_one("disturbance --mason --steps", "E = R - H*Y; U = C*E; F = D + U; Y = G*F",
             opts("R,D", "", true, true), 20);
    const char* ogata =
        "E1 = R - C\nE2 = E1 + H1*X2\nX1 = G1*E2\nE3 = X1 - H2*C\nX2 = G2*E3\nC = G3*X2";
    time_one("Ogata multi-loop (6 signals)", ogata, opts("R", "C", false, false), 50);
    time_one("Ogata multi-loop --mason --steps", ogata, opts("R", "C", true, true), 20);

    std::printf("\nrandom diagrams like the property test (200 each)\n");
    for (bool m : {false, true}) {
        for (int n : {4, 8}) {
            std::mt19937 rng(7);
            double t0 = now();
            int ok = 0, singular = 0;
            for (int k = 0; k < 200; ++k) {
                std::string text = random_diagram(rng, n);
                core::context ctx;
                try {
                    analyze_blocks(text, ctx, opts("R", "", m, false));
                    ++ok;
                } catch (const unsupported_error&) {
                    ++singular;
                }
            }
            std::printf("%d signals, %-12s %3d solved %2d singular  %8.2f ms each\n", n,
                        m ? "with Mason" : "elimination", ok, singular, (now() - t0) / 200 * 1e3);
        }
    }

    std::printf("\nnon-touching loop chains (Mason's sets grow as 2^n)\n");
    for (int n : {2, 4, 6, 8, 10}) {
        char label[64];
        std::snprintf(label, sizeof label, "%d loops, elimination", n);
        time_one(label, loop_chain(n), opts("R", "Y" + std::to_string(n), false, false), 5);
        std::snprintf(label, sizeof label, "%d loops, Mason", n);
        time_one(label, loop_chain(n), opts("R", "Y" + std::to_string(n), true, false), 3);
    }

    std::printf("\nRC ladders (numeric blocks)\n");
    for (int n : {2, 4, 8, 16, 24}) {
        char label[64];
        std::snprintf(label, sizeof label, "%d sections (%d signals)", n, 2 * n + 1);
        time_one(label, ladder(n), opts("Vin", "V" + std::to_string(n), false, false), 3);
    }
    return 0;
}
