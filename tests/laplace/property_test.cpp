// Seeded property tests of the inverse transform on random rational functions:
//   1. laplace(ilaplace(F)) - F normalises to 0 (the forward transform by the rules),
//   2. ilaplace(F) agrees at sample times with an independent numeric inversion: the impulse
//      response of a state-space realisation, e^(A t) B by scaling and squaring of a
//      Taylor series in long double,
//   3. the compiled modes agree with the exact result, and the result has no I.
#include "core/context.h"
#include "core/print.h"
#include "laplace/forward.h"
#include "laplace/inverse.h"
#include "laplace/modes.h"

#include <Eigen/Dense>
#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace sdomain;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
using VecL = Eigen::Matrix<long double, Eigen::Dynamic, 1>;

// e^(A h) by a Taylor series with h scaled down to ||A h|| <= 1/2, then squared back.
MatL expm(const MatL& A, long double h) {
    long double norm = A.cwiseAbs().rowwise().sum().maxCoeff() * h;
    int squarings = 0;
    while (norm > 0.5L) {
        norm /= 2;
        h /= 2;
        ++squarings;
    }
    MatL X = A * h, E = MatL::Identity(A.rows(), A.cols()), term = E;
    for (int k = 1; k <= 40; ++k) {
        term = term * X / static_cast<long double>(k);
        E += term;
    }
    for (int i = 0; i < squarings; ++i) E = E * E;
    return E;
}

// Impulse response of N/D (D monic of degree n, deg N < n) at t = dt, 2 dt, ..., steps*dt,
// from the controllable canonical form x' = A x + B u, y = C x.
std::vector<long double> impulse_response(const std::vector<long double>& num,
                                          const std::vector<long double>& den, long double dt,
                                          int steps) {
    int n = static_cast<int>(den.size()) - 1;
    MatL A = MatL::Zero(n, n);
    for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1;
    for (int j = 0; j < n; ++j) A(n - 1, j) = -den[j];
    VecL x = VecL::Zero(n);
    x(n - 1) = 1; // x(0+) = B after a unit impulse
    MatL E = expm(A, dt);
    std::vector<long double> out;
    for (int k = 1; k <= steps; ++k) {
        x = E * x;
        long double y = 0;
        for (int j = 0; j < n && j < static_cast<int>(num.size()); ++j) y += num[j] * x(j);
        out.push_back(y);
    }
    return out;
}

struct random_case {
    ex F;
    std::vector<long double> num, den; // low first
};

random_case make_case(std::mt19937& rng, const core::context& ctx) {
    const ex& s = ctx.s();
    auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    int target = uni(1, 10);
    ex D = 1;
    int deg = 0;
    while (deg < target) {
        int kind = uni(0, 9);
        int room = target - deg;
        if (kind <= 4 || room < 2) { // real pole, maybe repeated
            int m = std::min(room, uni(0, 3) == 0 ? uni(2, 3) : 1);
            D *= GiNaC::pow(s + uni(-2, 5), m);
            deg += m;
        } else if (kind <= 8) { // complex pair (s + a)^2 + b^2, maybe repeated
            int m = (room >= 4 && uni(0, 3) == 0) ? 2 : 1;
            int a = uni(-1, 3), b = uni(1, 4);
            D *= GiNaC::pow(GiNaC::pow(s + a, 2) + b * b, m);
            deg += 2 * m;
        } else { // irrational real pair: s^2 + 2 a s + a^2 - q, q not a square
            int a = uni(0, 3);
            int q = std::vector<int>{2, 3, 5, 6, 7}[uni(0, 4)];
            D *= GiNaC::pow(s + a, 2) - q;
            deg += 2;
        }
    }
    ex De = GiNaC::expand(D);
    ex N = 0;
    int dn = uni(0, deg - 1);
    for (int k = 0; k <= dn; ++k) N += uni(-5, 5) * GiNaC::pow(s, k);
    if (N.is_zero()) N = 1;
    random_case rc;
    // half of them with the denominator as typed (factored), half expanded
    rc.F = uni(0, 1) ? N / D : N / De;
    for (int k = 0; k <= deg; ++k)
        rc.den.push_back(GiNaC::ex_to<numeric>(De.coeff(s, k)).to_double());
    ex Ne = GiNaC::expand(N);
    for (int k = 0; k <= Ne.degree(s); ++k)
        rc.num.push_back(GiNaC::ex_to<numeric>(Ne.coeff(s, k)).to_double());
    return rc;
}

double eval_at(const ex& f, const ex& t, double at) {
    ex v = GiNaC::evalf(f.subs(t == numeric(at)));
    return GiNaC::ex_to<numeric>(v).to_double();
}

} // namespace

TEST_CASE(
    "laplace: random functions with a parameter agree with the numeric inverse at a value of it") {
    // poles -a, -(a + k) (never equal), a quadratic with a parameter-free negative
    // discriminant, and a numerator in a: no case split, the parametric arithmetic alone
    std::mt19937 rng(7);
    auto uni = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    for (int i = 0; i < 200; ++i) {
        core::context ctx;
        const ex &s = ctx.s(), &t = ctx.t();
        ex a = ctx.parameter("a");
        ex D = GiNaC::pow(s + a, uni(1, 3)) * (s + a + uni(1, 4));
        if (uni(0, 1)) D *= GiNaC::pow(GiNaC::pow(s + uni(0, 2), 2) + uni(1, 9), uni(1, 2));
        if (uni(0, 1)) D *= s + uni(1, 5);
        int deg = GiNaC::expand(D).degree(s);
        ex N = 0;
        for (int k = 0; k < deg; ++k) N += (uni(-3, 3) + uni(0, 2) * a) * GiNaC::pow(s, k);
        if (GiNaC::normal(N).is_zero()) N = a;
        ex F = N / D;
        laplace::inverse_options opt;
        opt.steps = false;
        laplace::inverse_result r = laplace::inverse_laplace(F, ctx, opt);
        INFO("F(s) = " << core::to_text(F));
        INFO("f(t) = " << core::to_text(r.result));
        if (!r.has_result) {
            // a pole -a coincides with a fixed pole for one value of a: pick the generic case
            REQUIRE(!r.cases.empty());
            CHECK(r.cases[0].condition.find("!=") != std::string::npos);
            laplace::inverse_result generic = r.cases[0].result;
            r = generic;
        }
        CHECK_FALSE(r.result.has(GiNaC::I));
        numeric av(7, 10);
        core::context c2;
        ex Fa = F.subs(GiNaC::lst{a, s}, GiNaC::lst{av, c2.s()});
        laplace::inverse_result ra = laplace::inverse_laplace(Fa, c2, opt);
        long old = GiNaC::Digits;
        GiNaC::Digits = 25;
        for (double tv : {0.4, 1.3, 2.6}) {
            double x = eval_at(r.result.subs(a == av), t, tv), y = eval_at(ra.result, c2.t(), tv);
            CHECK(std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(y)));
        }
        GiNaC::Digits = old;
    }
}

TEST_CASE(
    "laplace: 2000 random proper rational functions invert exactly and agree with a simulation") {
    std::mt19937 rng(20261213);
    const int count = 2000;
    int checked = 0;
    long old = GiNaC::Digits;
    for (int i = 0; i < count; ++i) {
        core::context ctx;
        random_case rc = make_case(rng, ctx);
        const ex &t = ctx.t(), &s = ctx.s();
        laplace::inverse_options opt;
        opt.steps = false;
        laplace::inverse_result r = laplace::inverse_laplace(rc.F, ctx, opt);
        INFO("F(s) = " << core::to_text(rc.F));
        INFO("f(t) = " << core::to_text(r.result));
        REQUIRE(r.has_result);
        CHECK(r.exact);
        CHECK_FALSE(r.result.has(GiNaC::I));
        // 1. back through the forward rules
        laplace::forward_result back =
            laplace::laplace_transform(r.result, ctx, laplace::builtin_rules(), false);
        REQUIRE(back.has_result);
        CHECK(GiNaC::normal(back.result - rc.F).is_zero());
        // 2. a state-space simulation, at t = 0.25, 0.75, 1.5, 3
        const long double dt = 0.25L;
        std::vector<long double> sim = impulse_response(rc.num, rc.den, dt, 12);
        laplace::compiled_modes modes = laplace::compile_modes(r);
        GiNaC::Digits = 25;
        for (int k : {1, 3, 6, 12}) {
            double at = static_cast<double>(dt * k);
            double exact = eval_at(r.result, t, at);
            double scale = 1;
            for (const auto& m : modes.modes)
                scale += std::abs(m.coefficient) * std::pow(at, m.power) *
                         std::exp(m.pole.real() * at) * (m.conjugate ? 2 : 1);
            INFO("t = " << at << ": ilaplace " << exact << ", simulation "
                        << static_cast<double>(sim[k - 1]));
            CHECK(std::abs(exact - static_cast<double>(sim[k - 1])) <= 1e-9 * scale);
            CHECK(std::abs(modes(at) - exact) <= 1e-12 * scale);
        }
        GiNaC::Digits = old;
        (void)s;
        ++checked;
    }
    CHECK(checked == count);
}
