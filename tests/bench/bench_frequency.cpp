// Frequency-domain timings (issue 16 targets: G(jw) of a degree-10 G at 10^6 frequencies in
// <= 20 ms in-process; margins of a degree-10 loop <= 1 ms in-process, the whole command
// <= 10 ms). A plain timed program (not run by CTest):
//   build/tests/bench/bench_frequency
#include "core/context.h"
#include "core/parser.h"
#include "frequency/margins.h"
#include "frequency/nyquist.h"
#include "frequency/open_loop.h"

#include "bench_util.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace sdomain;

namespace {

GiNaC::ex parse_s(const std::string& g, core::context& ctx) {
    core::parse_options po;
    po.where = core::domain::s_domain;
    return core::parse(g, ctx, po).value;
}

// A degree-10 loop with a zero pair, real poles and two underdamped pairs.
const char* degree10 = "50*(s+3)*(s+5)/(s*(s+1)*(s+2)*(s+4)*(s+6)*(s+8)*(s^2+s+4)*(s^2+2*s+9))";

double command_ms(const std::string& args) {
    std::string cmd = std::string(SDOMAIN_BIN_PATH) + " " + args + " > /dev/null";
    return best_of(20, [&] {
        if (std::system(cmd.c_str()) != 0) std::printf("command failed: %s\n", cmd.c_str());
    });
}

} // namespace

int main() {
    std::printf("%-62s %10s\n", "workload", "best ms");
    {
        core::context ctx;
        frequency::open_loop loop =
            frequency::make_open_loop(parse_s(degree10, ctx), 1, ctx, {"bench", true, true});
        frequency::evaluator L(loop);
        const std::size_t n = 1000000;
        std::vector<double> w(n);
        for (std::size_t i = 0; i < n; ++i)
            w[i] = std::pow(10.0, -3 + 6.0 * double(i) / double(n - 1));
        std::vector<std::complex<double>> out(n);
        double t = best_of(10, [&] { L.evaluate(w.data(), n, out.data()); });
        std::printf("%-62s %10.3f\n", "G(jw) of a degree-10 G at 10^6 frequencies (target 20)", t);
    }
    {
        double t = best_of(50, [] {
            core::context ctx;
            GiNaC::ex g = parse_s(degree10, ctx);
            frequency::analyze_margins(g, 1, ctx, {});
        });
        std::printf("%-62s %10.3f\n", "margins of the degree-10 loop, in-process (target 1)", t);
    }
    {
        double t = best_of(50, [] {
            core::context ctx;
            GiNaC::ex g = parse_s("K/(s*(s+1)*(s+2))", ctx);
            frequency::analyze_margins(g, 1, ctx, {});
        });
        std::printf("%-62s %10.3f\n", "margins of K/(s(s+1)(s+2)) (GM(K)), in-process", t);
    }
    {
        double t = best_of(50, [] {
            core::context ctx;
            GiNaC::ex g = parse_s(degree10, ctx);
            frequency::analyze_nyquist(g, 1, ctx, {});
        });
        std::printf("%-62s %10.3f\n", "nyquist of the degree-10 loop, in-process", t);
    }
    std::printf("%-62s %10.3f\n", "sdomain margins of the degree-10 loop (target 10)",
                command_ms(std::string("margins '") + degree10 + "'"));
    std::printf("%-62s %10.3f\n", "sdomain nyquist of the degree-10 loop",
                command_ms(std::string("nyquist '") + degree10 + "'"));
    return 0;
}
