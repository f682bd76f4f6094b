#include "core/context.h"
#include "core/expr_util.h"
#include "core/assumptions.h"
#include "core/numeric_roots.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/roots.h"
#include "core/verify.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <complex>
#include <random>

using namespace sdomain::core;
using GiNaC::ex;

namespace {
root_set roots_of(const std::string& text, context& ctx) {
    ex e = parse(text, ctx).value;
    return find_roots(poly::from_expr(e, ctx.s()), ctx);
}

std::vector<std::string> texts(const root_set& rs) {
    std::vector<std::string> out;
    for (const auto& v : rs.values_with_multiplicity()) out.push_back(to_text(v));
    return out;
}
} // namespace

TEST_CASE("core: exact roots from linear and quadratic factors") {
    context ctx;
    auto r = roots_of("s^3+2*s^2+s+2", ctx);
    CHECK(r.exact);
    CHECK(texts(r) == std::vector<std::string>{"I", "-I", "-2"});
    auto q = roots_of("(s+1)^3*(s^2+4)", ctx);
    CHECK(texts(q) == std::vector<std::string>{"2*I", "-2*I", "-1", "-1", "-1"});
    auto d = roots_of("s^2+2*s+3", ctx);
    CHECK(texts(d) == std::vector<std::string>{"-1 + I*sqrt(2)", "-1 - I*sqrt(2)"});
    auto z = roots_of("s^2*(s-1/2)", ctx);
    CHECK(texts(z) == std::vector<std::string>{"1/2", "0", "0"});
}

TEST_CASE("core: numeric roots for irreducible factors of degree >= 3") {
    context ctx;
    auto r = roots_of("s^5+s+1", ctx);
    CHECK_FALSE(r.exact);
    REQUIRE(r.count() == 5);
    int exact = 0;
    for (const auto& rt : r.roots) {
        if (rt.exact) ++exact;
        // p(r) = 0 to 1e-12
        std::complex<double> z = rt.approx, v = std::pow(z, 5) + z + 1.0;
        CHECK(std::abs(v) < 1e-12);
    }
    CHECK(exact == 2);
    REQUIRE(r.factors.size() == 2);
}

TEST_CASE("core: biquadratics are solved exactly") {
    context ctx;
    auto r = roots_of("s^4+1", ctx);
    CHECK(r.exact);
    for (const auto& rt : r.roots) CHECK(std::abs(std::pow(rt.approx, 4) + 1.0) < 1e-14);
    auto b = roots_of("s^4-10*s^2+1", ctx);
    for (const auto& rt : b.roots) {
        std::complex<double> z = rt.approx;
        CHECK(std::abs(std::pow(z, 4) - 10.0 * z * z + 1.0) < 1e-12);
    }
}

TEST_CASE("core: symbolic roots use the assumptions") {
    context ctx;
    ex e = parse("s^2+2*zeta*wn*s+wn^2", ctx).value;
    add_assumption(ctx, "0<zeta<1");
    add_assumption(ctx, "wn>0");
    auto r = find_roots(poly::from_expr(e, ctx.s()), ctx);
    CHECK(texts(r) == std::vector<std::string>{"-wn*zeta + I*wn*sqrt(1 - zeta^2)", "-wn*zeta - I*wn*sqrt(1 - zeta^2)"});
    context c2;
    auto t = roots_of("T1*s^2 + s", c2);
    auto tt = texts(t);
    std::sort(tt.begin(), tt.end());
    CHECK(tt == std::vector<std::string>{"-1/T1", "0"});
    context c3;
    auto u = roots_of("s^3 + K*s + 1", c3);
    CHECK_FALSE(u.complete);
}

TEST_CASE("core: property: numeric roots of random integer polynomials") {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 200; ++trial) {
        int n = 3 + static_cast<int>(rng() % 10);
        std::vector<GiNaC::numeric> c;
        for (int i = 0; i < n; ++i) c.push_back(static_cast<int>(rng() % 21) - 10);
        c.push_back(1 + rng() % 5);
        qpoly p = squarefree_part(qpoly(c));
        if (p.degree() < 1) continue;
        numeric_roots nr = solve_numeric(p, 30);
        CHECK(nr.status == solver_status::ok);
        REQUIRE(static_cast<int>(nr.roots.size()) == p.degree());
        for (const auto& z : nr.roots) {
            // residual in 40-digit arithmetic, relative to the coefficient scale
            GiNaC::numeric v = 0, scale = 0, az = GiNaC::abs(z), pw = 1;
            for (int i = p.degree(); i >= 0; --i) v = v * z + p.coeff(i);
            for (int i = 0; i <= p.degree(); ++i) {
                scale += GiNaC::abs(p.coeff(i)) * pw;
                pw *= az;
            }
            if (!v.is_zero()) CHECK(GiNaC::abs(v / scale).to_double() < 1e-25);
        }
    }
}

TEST_CASE("roots: regression fuzz a99f4877 -- huge and tiny roots together (no overflow)") {
    // s^25 + 484 s^3 + 48^24 s + 451: 24 roots of modulus about 48 and one real root
    // -451/48^24 (about -2.0155e-38); Newton from the double eigenvalues diverged into a CLN
    // floating-point overflow, and the tiny real root needed a relative refinement.
    sdomain::core::context ctx;
    sdomain::core::parse_options o;
    o.where = sdomain::core::domain::s_domain;
    o.rational_in_s = true;
    GiNaC::ex p = sdomain::core::parse("s^25+48^24*s+484*s^3+451", ctx, o).value;
    sdomain::core::poly q = sdomain::core::poly::from_expr(p, ctx.s());
    sdomain::core::root_set r = sdomain::core::find_roots(q, ctx);
    sdomain::core::verification v = sdomain::core::verify_roots(q, r);
    CHECK(v.passed);
    CHECK(v.max_error < 1e-30);
    int real = 0;
    for (const auto& x : r.roots) {
        REQUIRE(x.has_approx);
        std::complex<double> z = x.approx;
        if (z.imag() == 0) {
            ++real;
            CHECK(z.real() == doctest::Approx(-2.0155187601838413e-38).epsilon(1e-12));
        } else {
            CHECK(std::abs(z) == doctest::Approx(48).epsilon(0.05));
        }
    }
    CHECK(real == 1);
}

TEST_CASE("regression: factoring_is_cheap bounds total degree and terms, not per-variable degree") {
    // issue 14, item 15: (a+...+h)^6 (8 symbols, degree 6 in each) passed the old
    // per-variable bound and took GiNaC's factor more than 50 s; a^40 - b^40 too.
    GiNaC::symbol a("a"), b("b"), c("c"), d("d"), e("e"), f("f"), g("g"), h("h");
    CHECK_FALSE(sdomain::core::factoring_is_cheap(GiNaC::pow(a + b + c + d + e + f + g + h, 6)));
    CHECK_FALSE(sdomain::core::factoring_is_cheap(GiNaC::pow(a, 40) - GiNaC::pow(b, 40)));
    CHECK_FALSE(sdomain::core::factoring_is_cheap(GiNaC::pow(a, 322) * b + 1));
    CHECK(sdomain::core::factoring_is_cheap(a * d - b * c + a * b * c * d));
    CHECK(sdomain::core::factoring_is_cheap(GiNaC::pow(a + b + c, 4)));
    CHECK(sdomain::core::factoring_is_cheap(GiNaC::pow(a, 100) + 1)); // one symbol
}
