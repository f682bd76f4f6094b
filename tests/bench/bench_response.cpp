// Response timings: 10^6 samples of an eighth-order step response (four real poles, two
// complex pairs, a zero) from the compiled closed form (target: under 15 ms after the closed
// form is built), the closed form itself, the transient specs of the same system, and the
// whole `sdomain response ... --samples 1000000 --format csv` command (the binary next to
// this one, output to /dev/null). A plain timed program (not run by CTest):
//   build/tests/bench/bench_response
#include "bench_util.h"
#include "core/context.h"
#include "core/parser.h"
#include "laplace/inverse.h"
#include "laplace/modes.h"
#include "render/response_render.h"
#include "response/mode_sum.h"
#include "response/signals.h"
#include "response/specs.h"
#include "response/time_response.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

using namespace sdomain;

namespace {

const char* system8 = "(s+5)*10080/((s+1)*(s+2)*(s+3)*(s+4)*(s^2+s+4)*(s^2+4*s+13))/5";

core::parse_options s_options() {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    o.allow_delay = true;
    return o;
}

std::string binary_path() {
    char buf[4096];
    ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) return "sdomain";
    std::string self(buf, static_cast<size_t>(n));
    // build/tests/bench/bench_response -> build/sdomain
    for (int up = 0; up < 3; ++up) self = self.substr(0, self.rfind('/'));
    return self + "/sdomain";
}

} // namespace

int main() {
    std::printf("%-64s %10s\n", "workload (8th order: 4 real poles, 2 pairs, 1 zero)", "ms (best)");
    core::context ctx;
    GiNaC::ex G = core::parse(system8, ctx, s_options()).value;
    response::input_signal step = response::read_input("step", ctx);
    response::response_options quiet;
    quiet.steps = false;
    double closed = best_of(10, [&] { response::analyze_response(G, step, ctx, quiet); });
    response::response_result r = response::analyze_response(G, step, ctx, quiet);
    response::compiled_response m = response::compile_response(r);
    response::mode_sum c(m.output);
    std::printf("%-64s %10.3f\n", "closed form c(t), e(t) (inverse Laplace of C and E, poles)",
                closed);
    std::printf("  modes of c(t): %zu (pole 0, 4 real, 2 conjugate pairs)\n", c.terms().size());
    const size_t n = 1000000;
    std::vector<double> out(n);
    double dt = 20.0 / (n - 1);
    double recur = best_of(20, [&] { c.sample(0, dt, n, out.data()); });
    std::printf("%-64s %10.3f\n", "10^6 samples of c(t), recurrence (target: < 15 ms)", recur);
    response::sampled_response block;
    double blocks = best_of(10, [&] {
        for (size_t first = 0; first < n; first += 8192)
            response::sample_block(m, first, std::min<size_t>(8192, n - first), dt, block);
    });
    std::printf("%-64s %10.3f\n", "10^6 samples of t, c(t), e(t) in blocks of 8192 (as the CLI)",
                blocks);
    std::vector<char> text(8192 * render::csv_row_chars);
    double csv = best_of(5, [&] {
        for (size_t first = 0; first < n; first += 8192) {
            response::sample_block(m, first, std::min<size_t>(8192, n - first), dt, block);
            render::write_response_csv(block, text.data());
        }
    });
    std::printf("%-64s %10.3f\n", "the same written as CSV text (to_chars, as the CLI)", csv);
    double both = best_of(10, [&] { response::sample_response(m, n, 20.0); });
    std::printf("%-64s %10.3f\n", "the same into three fresh 8 MB arrays (page faults included)",
                both);
    double direct = best_of(3, [&] {
        for (size_t i = 0; i < n; ++i) out[i] = c.value(dt * static_cast<double>(i));
    });
    std::printf("%-64s %10.3f\n", "10^6 samples of c(t), one exp per mode per sample", direct);
    double lap = best_of(5, [&] { m.output.sample(0, dt, n); });
    std::printf("%-64s %10.3f\n", "10^6 samples by laplace::compiled_modes::sample", lap);
    response::specs_options so;
    so.steps = false;
    double spec = best_of(10, [&] { response::analyze_specs(G, ctx, so); });
    std::printf("%-64s %10.3f\n", "specs (closed form + bracketing + Brent)", spec);
    so.steps = true;
    double spec_steps = best_of(5, [&] { response::analyze_specs(G, ctx, so); });
    std::printf("%-64s %10.3f\n", "specs with the derivation (--steps)", spec_steps);

    std::string cmd = "'" + binary_path() + "' response '" + system8 +
                      "' --input step --samples 1000000 --tmax 20 --format csv > /dev/null";
    double whole = best_of(3, [&] {
        if (std::system(cmd.c_str()) != 0) std::printf("  (command failed: %s)\n", cmd.c_str());
    });
    std::printf("%-64s %10.3f\n", "whole command: response --samples 1000000 --format csv", whole);
    std::string cmd2 = "'" + binary_path() + "' specs '" + system8 + "' --format json > /dev/null";
    double whole2 = best_of(5, [&] { (void)std::system(cmd2.c_str()); });
    std::printf("%-64s %10.3f\n", "whole command: specs --format json", whole2);
    return 0;
}
