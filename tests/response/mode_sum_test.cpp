#include "laplace/inverse.h"
#include "laplace/modes.h"
#include "response/mode_sum.h"
#include "response_test_util.h"

#include <doctest/doctest.h>

#include <random>

using namespace sdomain;

namespace {

response::mode_sum modes_of(const std::string& F, core::context& ctx) {
    laplace::inverse_options o;
    o.steps = false;
    auto r = laplace::inverse_laplace(rt::s_expr(F, ctx), ctx, o);
    return response::mode_sum(laplace::compile_modes(r));
}

} // namespace

TEST_CASE("response: mode sums evaluate the closed form") {
    core::context ctx;
    // 3/(s(s^2+2s+5)) -> 3/5 - 3/10 e^-t sin 2t - 3/5 e^-t cos 2t
    auto m = modes_of("3/(s*(s^2+2*s+5))", ctx);
    for (double t : {0.0, 0.4, 1.7, 5.0}) {
        double want =
            0.6 - 0.3 * std::exp(-t) * std::sin(2 * t) - 0.6 * std::exp(-t) * std::cos(2 * t);
        CHECK(m.value(t) == doctest::Approx(want).epsilon(1e-13));
        double dwant = 0.3 * std::exp(-t) * std::sin(2 * t) - 0.6 * std::exp(-t) * std::cos(2 * t) +
                       1.2 * std::exp(-t) * std::sin(2 * t) + 0.6 * std::exp(-t) * std::cos(2 * t);
        CHECK(m.derivative(t) == doctest::Approx(dwant).epsilon(1e-12));
    }
    CHECK(m.constant() == doctest::Approx(0.6));
    CHECK(m.decays());
    // the envelope bounds the transient
    for (double t : {0.0, 0.5, 2.0, 7.0})
        CHECK(std::abs(m.value(t) - 0.6) <= m.envelope(t) + 1e-15);
    double T = m.settled_after(1e-6);
    for (double t = T; t < T + 20; t += 0.01) CHECK(std::abs(m.value(t) - 0.6) < 1e-6);
    // repeated poles: t^k terms
    auto r = modes_of("1/(s*(s+1)^3)", ctx);
    for (double t : {0.3, 2.0, 9.0})
        CHECK(r.value(t) == doctest::Approx(1 - std::exp(-t) * (1 + t + t * t / 2)).epsilon(1e-13));
}

TEST_CASE("response: sampling by the recurrence matches direct evaluation") {
    core::context ctx;
    auto m = modes_of("(s^3+2*s+7)/(s*(s+1)^2*(s+3)*(s^2+s+4)*(s^2+4*s+13)*(s+10))", ctx);
    const size_t n = 100000;
    const double dt = 3e-4;
    std::vector<double> v = m.sample(0.5, dt, n);
    double worst = 0;
    for (size_t i = 0; i < n; i += 97)
        worst = std::max(worst, std::abs(v[i] - m.value(0.5 + dt * static_cast<double>(i))));
    CHECK(worst < 1e-14);
    // a delayed mode switches on at its delay
    laplace::compiled_modes cm;
    laplace::mode a;
    a.coefficient = 2;
    a.pole = -1;
    a.delay = 1.0;
    cm.modes.push_back(a);
    response::mode_sum d(cm);
    auto w = d.sample(0, 0.25, 12);
    for (size_t i = 0; i < 12; ++i) {
        double t = 0.25 * static_cast<double>(i);
        CHECK(w[i] == doctest::Approx(t < 1 ? 0.0 : 2 * std::exp(-(t - 1))).epsilon(1e-14));
    }
    // decayed modes are dropped without subnormal numbers, and the result is right
    auto fast = modes_of("1/((s+1000)*(s+1))", ctx);
    auto big = fast.sample(0, 0.1, 5000);
    for (size_t i = 1; i < 5000; i += 499) {
        double t = 0.1 * static_cast<double>(i);
        CHECK(big[i] == doctest::Approx(fast.value(t)).epsilon(1e-12));
    }
}
