// Design timings (issue 17): the gain for a damping ratio on a degree-8 loop (the ray's
// condition polynomial isolated exactly), the circle and the line, and an admissible set of
// specs (exact for a second-order loop; bracketed on the exact step response for a third-order
// one). A plain timed program (not run by CTest):
//   build/tests/bench/bench_design
#include "core/context.h"
#include "core/parser.h"
#include "design/admissible.h"
#include "design/zeta_ray.h"

#include "bench_util.h"

#include <cstdio>
#include <cstdlib>
#include <string>

using namespace sdomain;

namespace {

GiNaC::ex parse_s(const std::string& g, core::context& ctx) {
    core::parse_options po;
    po.where = core::domain::s_domain;
    return core::parse(g, ctx, po).value;
}

const char* degree8 = "K*(s+3)*(s+5)/(s*(s+1)*(s+2)*(s+4)*(s+6)*(s^2+2*s+9)*(s+8))";

double command_ms(const std::string& args) {
    std::string cmd = std::string(SDOMAIN_BIN_PATH) + " " + args + " > /dev/null";
    return best_of(10, [&] {
        if (std::system(cmd.c_str()) != 0) std::printf("command failed: %s\n", cmd.c_str());
    });
}

template <class F> void row(const char* what, int reps, F f) {
    std::printf("%-62s %10.3f\n", what, best_of(reps, f));
}

} // namespace

int main() {
    std::printf("%-62s %10s\n", "workload", "best ms");
    row("design --zeta 1/2 of a degree-8 loop, in-process", 20, [] {
        core::context ctx;
        design::gain_for_zeta(parse_s(degree8, ctx), GiNaC::numeric(1, 2), ctx, false);
    });
    row("design --wn 2 of the degree-8 loop, in-process", 20, [] {
        core::context ctx;
        design::gain_for_wn(parse_s(degree8, ctx), GiNaC::numeric(2), ctx, false);
    });
    row("design --sigma 1/2 of the degree-8 loop, in-process", 20, [] {
        core::context ctx;
        design::gain_for_sigma(parse_s(degree8, ctx), GiNaC::numeric(1, 2), ctx, false);
    });
    row("specs --mp 10% --ess-ramp 0.2 --tp 2 of K/(s(s+2)) (exact)", 50, [] {
        core::context ctx;
        design::spec_request q;
        q.mp = GiNaC::numeric(1, 10);
        q.ess_ramp = GiNaC::numeric(1, 5);
        q.tp = GiNaC::numeric(2);
        design::admissible_gains(parse_s("K/(s*(s+2))", ctx), q, ctx, false);
    });
    row("specs --mp 20% --ts 12 of K/(s(s+1)(s+2)) (bracketed)", 5, [] {
        core::context ctx;
        design::spec_request q;
        q.mp = GiNaC::numeric(1, 5);
        q.ts = GiNaC::numeric(12);
        design::admissible_gains(parse_s("K/(s*(s+1)*(s+2))", ctx), q, ctx, false);
    });
    std::printf("%-62s %10.3f\n", "sdomain design --zeta 1/2 of the degree-8 loop",
                command_ms(std::string("design '") + degree8 + "' --zeta 1/2"));
    return 0;
}
