// Two and more parameters: minimal exact conditions, checked by sampling against Eigen.
#include "stability/routh.h"

#include "core/context.h"
#include "core/parser.h"

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <random>

using namespace sdomain;
using GiNaC::ex;

namespace {

stability::routh_result routh_of(const std::string& text, core::context& ctx) {
    core::parse_options o;
    o.where = core::domain::s_domain;
    o.rational_in_s = true;
    return stability::analyze_routh(core::parse(text, ctx, o).value, ctx);
}

// Largest real part of the roots at a parameter point (Eigen); nan for a degree drop.
double max_real_part(const stability::routh_result& r, const GiNaC::exmap& at) {
    int n = r.polynomial.degree();
    std::vector<double> c; // highest first
    for (int k = n; k >= 0; --k)
        c.push_back(
            GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(r.polynomial.coeff(k).subs(at))).to_double());
    if (std::abs(c[0]) < 1e-12) return std::nan("");
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) C(0, i) = -c[i + 1] / c[0];
    for (int i = 1; i < n; ++i) C(i, i - 1) = 1;
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
    double m = -1e300;
    for (int i = 0; i < n; ++i) m = std::max(m, es.eigenvalues()[i].real());
    return m;
}

// The conjunction of the conditions agrees with the roots at random points (skipping
// points where a root is within `margin` of the axis).
int check_by_sampling(const stability::routh_result& r, double box, int points, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-box, box);
    int checked = 0;
    for (int t = 0; t < points; ++t) {
        GiNaC::exmap at;
        for (const auto& p : r.parameters) at[p] = GiNaC::numeric(u(rng));
        double m = max_real_part(r, at);
        if (std::isnan(m) || std::abs(m) < 1e-6) continue;
        bool all = true;
        for (const auto& c : r.conditions.conditions) all = all && stability::holds_at(c, at);
        if (all != (m < 0)) {
            std::string where;
            for (const auto& [k, v] : at)
                where += GiNaC::ex_to<GiNaC::symbol>(k).get_name() + "=" +
                         std::to_string(GiNaC::ex_to<GiNaC::numeric>(v).to_double()) + " ";
            INFO("at " << where << "max Re " << m);
            CHECK(all == (m < 0));
        }
        ++checked;
    }
    return checked;
}

std::vector<std::string> texts(const stability::routh_result& r) {
    std::vector<std::string> out;
    for (const auto& c : r.conditions.conditions) out.push_back(c.text);
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST_CASE("stability: the course's two gains give K1 > 0 and K2 > 0") {
    core::context ctx;
    auto r = routh_of("s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)", ctx);
    REQUIRE(r.two_parameters);
    CHECK(texts(r) == std::vector<std::string>{"K1 > 0", "K2 > 0"});
    CHECK(r.conditions.exact);
    CHECK(r.conditions.minimal);
    CHECK(!r.regions.empty());
    CHECK(check_by_sampling(r, 5, 1500, 1) > 1400);
}

TEST_CASE("stability: s^3 + 2s^2 + (1+K1)s + K2 gives K2 > 0 and K2 < 2 + 2 K1") {
    core::context ctx;
    auto r = routh_of("s^3+2*s^2+(1+K1)*s+K2", ctx);
    REQUIRE(r.two_parameters);
    CHECK(texts(r) == std::vector<std::string>{"K2 < 2*K1 + 2", "K2 > 0"});
    CHECK(check_by_sampling(r, 6, 1500, 2) > 1400);
}

TEST_CASE("stability: (s+1)^n + K1 s + K2, exact conditions by sampling") {
    for (int n : {3, 4, 5, 6}) {
        core::context ctx;
        auto r = routh_of("(s+1)^" + std::to_string(n) + "+K1*s+K2", ctx);
        INFO("n = " << n);
        REQUIRE(r.two_parameters);
        CHECK(r.conditions.conditions.size() <= 3);
        check_by_sampling(r, 4.0 * n, 600, 3 + n);
    }
}

TEST_CASE("stability: three parameters, Lienard-Chipart: s^3 + a s^2 + b s + c") {
    core::context ctx;
    auto r = routh_of("s^3+a*s^2+b*s+c", ctx);
    CHECK(!r.two_parameters);
    CHECK(r.conditions.exact);
    // a > 0, c > 0, c < a b (b > 0 follows)
    CHECK(r.conditions.conditions.size() == 3);
    CHECK(check_by_sampling(r, 4, 1500, 9) > 1300);
    core::context ctx4;
    auto r4 = routh_of("s^4+a*s^3+b*s^2+c*s+d", ctx4);
    CHECK(r4.conditions.conditions.size() == 4);
    CHECK(check_by_sampling(r4, 4, 1500, 10) > 1300);
}

TEST_CASE("stability: random two-parameter families against Eigen") {
    std::mt19937 rng(99);
    auto uni = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    int done = 0;
    for (int trial = 0; trial < 25; ++trial) {
        int d = uni(2, 5);
        std::string p;
        for (int i = d; i >= 0; --i) {
            int a = i == d ? 1 : uni(0, 6);
            if (a) p += "+" + std::to_string(a) + "*s^" + std::to_string(i);
        }
        int i1 = uni(0, d - 1), i2 = uni(0, d - 1);
        if (i1 == i2) i2 = (i1 + 1) % d;
        std::string text = p + "+K1*s^" + std::to_string(i1) + "+K2*s^" + std::to_string(i2) +
                           (uni(0, 1) ? "+K1*K2*s^" + std::to_string(uni(0, d - 1)) : "");
        core::context ctx;
        auto r = routh_of(text, ctx);
        INFO("family " << text);
        if (r.parameters.size() != 2) continue;
        CHECK(r.conditions.exact);
        check_by_sampling(r, 6, 300, 100 + trial);
        ++done;
    }
    CHECK(done > 20);
}
