// Laplace timings: ilaplace of denominators of degree 4 ... 32 with distinct real poles and
// complex pairs, (s+1)...(s+r) * prod_j (s^2+2s+1+j^2), numerator sum_c (c+1) s^c, in-process
// (parse + inverse, and the inverse alone on the parsed F), plus the forward transform and an
// ODE. A plain timed program (not run by CTest): build/tests/bench/bench_laplace
#include "bench_util.h"
#include "core/context.h"
#include "core/parser.h"
#include "laplace/forward.h"
#include "laplace/inverse.h"
#include "laplace/modes.h"
#include "laplace/ode.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <spawn.h>
#include <string>
#include <sys/wait.h>

using namespace sdomain;

namespace {

// degree 4: (s+1)(s+2)(s^2+2s+2); 8: 4 real + 2 pairs; 12: 6 + 3; 16: 8 + 4; 24: 8 + 8; 32: 8 + 12
std::string workload(int degree) {
    int real = degree <= 16 ? degree / 2 : 8;
    int pairs = (degree - real) / 2;
    std::string den;
    for (int k = 1; k <= real; ++k)
        den += (den.empty() ? "" : "*") + std::string("(s+") + std::to_string(k) + ")";
    for (int j = 1; j <= pairs; ++j) den += "*(s^2+2*s+" + std::to_string(1 + j * j) + ")";
    std::string num;
    for (int c = 0; c < degree; ++c)
        num +=
            (num.empty() ? "" : "+") + std::to_string(c + 1) + (c ? "*s^" + std::to_string(c) : "");
    return "(" + num + ")/(" + den + ")";
}

core::parse_options s_options() {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    o.allow_delay = true;
    return o;
}

} // namespace

int main() {
    std::printf("%-58s %6s %10s\n", "workload", "size", "ms (best)");
    laplace::inverse_options quiet;
    quiet.steps = false;
    for (int n : {4, 8, 12, 16, 24, 32}) {
        std::string F = workload(n);
        double all = best_of(15, [&] {
            core::context ctx;
            GiNaC::ex e = core::parse(F, ctx, s_options()).value;
            laplace::inverse_laplace(e, ctx, quiet);
        });
        core::context ctx;
        GiNaC::ex e = core::parse(F, ctx, s_options()).value;
        double inv = best_of(15, [&] { laplace::inverse_laplace(e, ctx, quiet); });
        double steps = best_of(5, [&] { laplace::inverse_laplace(e, ctx); });
        laplace::inverse_result r = laplace::inverse_laplace(e, ctx, quiet);
        laplace::compiled_modes m = laplace::compile_modes(r);
        double sample = best_of(5, [&] { m.sample(0, 1e-3, 10000); });
        std::printf("%-58s %6d %10.3f\n",
                    "ilaplace, parse + inverse (targets: 16: 3 ms, 32: 15 ms)", n, all);
        std::printf("%-58s %6d %10.3f\n", "ilaplace, inverse of the parsed F", n, inv);
        std::printf("%-58s %6d %10.3f\n", "ilaplace with the derivation (--steps)", n, steps);
        std::printf("%-58s %6d %10.3f\n", "10000 samples of f(t) from the compiled modes", n,
                    sample);
    }
    for (int n : {8, 16}) {
        // the same denominators typed expanded: the factorisation is then GiNaC's
        core::context ctx;
        GiNaC::ex e = core::parse(workload(n), ctx, s_options()).value;
        GiNaC::ex nd = GiNaC::numer_denom(GiNaC::normal(e));
        GiNaC::ex ex_in = GiNaC::expand(nd.op(0)) / GiNaC::expand(nd.op(1));
        double inv = best_of(5, [&] { laplace::inverse_laplace(ex_in, ctx, quiet); });
        std::printf("%-58s %6d %10.3f\n", "ilaplace, expanded denominator", n, inv);
    }
    {
        core::context ctx;
        core::parse_options o;
        o.where = core::domain::t_domain;
        GiNaC::ex f =
            core::parse("3*t^2*exp(-t) + exp(-3*t)*sin(5*t) + t*cos(2*t) + Heaviside(t-1)", ctx, o)
                .value;
        double ms = best_of(
            10, [&] { laplace::laplace_transform(f, ctx, laplace::builtin_rules(), false); });
        std::printf("%-58s %6d %10.3f\n", "laplace of 4 terms (rules compiled per call)", 4, ms);
    }
    {
        double ms = best_of(10, [&] {
            core::context ctx;
            laplace::solve_ode("x'' + 2*x' + 5*x = 3", {"x(0)=0", "x'(0)=0"}, ctx, false);
        });
        std::printf("%-58s %6d %10.3f\n", "ode x'' + 2x' + 5x = 3", 2, ms);
    }
    // The whole command, process start included (target: degree 16 under 10 ms).
    for (int n : {16, 32}) {
        // spawned directly (no shell), stdout to /dev/null
        std::string bin = SDOMAIN_BIN_PATH, F = workload(n);
        char* argv[] = {bin.data(), const_cast<char*>("ilaplace"), F.data(), nullptr};
        posix_spawn_file_actions_t fa;
        posix_spawn_file_actions_init(&fa);
        posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
        double best = 1e9;
        for (int rep = 0; rep < 30; ++rep) {
            auto t0 = std::chrono::steady_clock::now();
            pid_t pid;
            int status = 0;
            if (posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv, environ) != 0 ||
                waitpid(pid, &status, 0) < 0 || status != 0)
                std::fprintf(stderr, "sdomain ilaplace failed\n");
            best = std::min(best, std::chrono::duration<double, std::milli>(
                                      std::chrono::steady_clock::now() - t0)
                                      .count());
        }
        std::printf("%-58s %6d %10.3f\n", "whole `sdomain ilaplace` command (target: 16: 10 ms)", n,
                    best);
        posix_spawn_file_actions_destroy(&fa);
    }
    return 0;
}
