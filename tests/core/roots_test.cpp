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
    CHECK(texts(r) == std::vector<std::string>{"-zeta*wn + I*wn*sqrt(1 - zeta^2)", "-zeta*wn - I*wn*sqrt(1 - zeta^2)"});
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
    CHECK(sdomain::core::factoring_is_cheap(GiNaC::pow(a, 200) + a + 1)); // up to the degree limit
    // fuzz campaign 2026-12-22: roots "s^53+96*Is^535-50" factored 96*Is^535 - 50 to decide a
    // sign (seconds; a parameter's power is not held to the degree limit)
    CHECK_FALSE(sdomain::core::factoring_is_cheap(96 * GiNaC::pow(a, 535) - 50));
    // ... but a high power keeps its structure: the square-free parts first ((s + 1)^250
    // went to the numeric root finder as a degree-250 polynomial: 34 s, a CI timeout)
    GiNaC::ex high = sdomain::core::factor_or_self(GiNaC::expand(GiNaC::pow(a + 1, 250) * (a - 2)));
    CHECK(high.is_equal(GiNaC::pow(a + 1, 250) * (a - 2)));
}

namespace {

// The roots of p (an expression in s and the parameters) at numeric parameter values, by
// the engine's independent numeric solver (companion matrix, polished).
std::vector<std::complex<double>> numeric_roots_at(const ex& p, const GiNaC::exmap& at,
                                                   const context& ctx) {
    ex q = GiNaC::expand(p.subs(at));
    std::vector<std::complex<double>> out;
    for (const auto& z : solve_numeric(qpoly::from_expr(q, ctx.s()), 30).roots)
        out.push_back(to_complex(GiNaC::ex_to<GiNaC::numeric>(z)));
    return out;
}

// Each value (evaluated at `at`) matches a distinct numeric root (a multiset comparison).
bool same_roots(const std::vector<ex>& values, int multiplicity, const ex& p,
                const GiNaC::exmap& at, const context& ctx) {
    std::vector<std::complex<double>> want = numeric_roots_at(p, at, ctx);
    std::vector<std::complex<double>> got;
    for (const auto& v : values) {
        ex z = GiNaC::evalf(v.subs(at));
        if (!GiNaC::is_a<GiNaC::numeric>(z)) return false;
        for (int k = 0; k < multiplicity; ++k)
            got.push_back(to_complex(GiNaC::ex_to<GiNaC::numeric>(z)));
    }
    if (got.size() != want.size()) return false;
    for (const auto& g : got) {
        auto it = std::min_element(want.begin(), want.end(), [&](const auto& a, const auto& b) {
            return std::abs(a - g) < std::abs(b - g);
        });
        if (it == want.end() || std::abs(*it - g) > 1e-9 * std::max(1.0, std::abs(g))) return false;
        want.erase(it);
    }
    return true;
}

// "LHS > RHS" or "LHS < RHS" at numeric parameter values.
bool condition_holds(const std::string& cond, const GiNaC::exmap& at, context& ctx) {
    bool greater = cond.find(" > ") != std::string::npos;
    size_t k = cond.find(greater ? " > " : " < ");
    REQUIRE(k != std::string::npos);
    ex lhs = parse(cond.substr(0, k), ctx).value, rhs = parse(cond.substr(k + 3), ctx).value;
    double d = GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf((lhs - rhs).subs(at))).to_double();
    return greater ? d > 0 : d < 0;
}

} // namespace

TEST_CASE("regression: binomials with parametric coefficients have their roots (issue 14.5)") {
    // s^4 - k, s^3 - k, 7 s^3 + q, r - a1 s^3 gave no roots at all ("poles": [])
    for (const char* text : {"s^4-k", "s^3-k", "7*s^3+q", "r-a1*s^3", "2*k*s^5+3"}) {
        context ctx;
        ex p = parse(text, ctx).value;
        root_set rs = find_roots(poly::from_expr(p, ctx.s()), ctx);
        INFO(text);
        CHECK(rs.complete);
        CHECK(rs.exact);
        REQUIRE(rs.factors.size() == 1);
        const poly_factor& f = rs.factors[0];
        CHECK(f.method == "binomial");
        CHECK(rs.count() == f.degree);
        // the sign of -c/a is open: the principal form, and the real forms for each sign
        REQUIRE(f.cases.size() == 2);
        std::vector<ex> params = ctx.parameters_in(p);
        const int samples[4][2] = {{17, 3}, {-6, 5}, {23, -7}, {-31, -2}};
        for (const auto& sample : samples) {
            GiNaC::exmap at;
            for (size_t i = 0; i < params.size(); ++i)
                at[params[i]] = GiNaC::numeric(sample[i], 10);
            CHECK(same_roots(rs.values_with_multiplicity(), 1, p, at, ctx));
            // the case whose condition holds at this point gives the same roots
            int held = 0;
            for (const auto& c : f.cases)
                if (condition_holds(c.condition, at, ctx)) {
                    ++held;
                    CHECK(same_roots(c.values, f.multiplicity, p, at, ctx));
                }
            CHECK(held == 1);
        }
    }
}

TEST_CASE("regression: a binomial whose sign is assumed has the real form and no cases") {
    context ctx;
    add_assumption(ctx, "k>0");
    auto r = roots_of("s^4-k", ctx);
    REQUIRE(r.factors.size() == 1);
    CHECK(r.factors[0].cases.empty());
    CHECK(texts(r) == std::vector<std::string>{"k^(1/4)", "-k^(1/4)", "I*k^(1/4)", "-I*k^(1/4)"});
    context c2;
    add_assumption(c2, "k>0");
    auto n = roots_of("s^3+k", c2); // s^3 = -k < 0: the real root -k^(1/3)
    CHECK(n.factors[0].cases.empty());
    CHECK(texts(n)[0] == "-k^(1/3)");
    // rational binomials are exact too (were numeric): s^3 - 2
    context c3;
    auto q = roots_of("s^3-2", c3);
    CHECK(q.exact);
    CHECK(q.factors[0].method == "binomial");
    ex p = parse("s^3-2", c3).value;
    CHECK(same_roots(q.values_with_multiplicity(), 1, p, {}, c3));
}

TEST_CASE("regression: parametric biquadratics by the quadratic in s^2 (issue 14.5)") {
    context ctx;
    ex p = parse("s^4+a*s^2+b", ctx).value;
    root_set rs = find_roots(poly::from_expr(p, ctx.s()), ctx);
    REQUIRE(rs.factors.size() == 1);
    CHECK(rs.factors[0].method == "biquadratic");
    CHECK(rs.complete);
    CHECK(rs.count() == 4);
    ex a = *ctx.find("a"), b = *ctx.find("b");
    // real and complex u = s^2 (a^2 - 4b of both signs), b of both signs
    for (auto [av, bv] :
         std::vector<std::pair<int, int>>{{3, 1}, {1, 3}, {-3, 1}, {2, -5}, {-1, -2}})
        CHECK(same_roots(rs.values_with_multiplicity(), 1, p, {{a, av}, {b, bv}}, ctx));
}

TEST_CASE("regression: a factor without a closed form is kept, never dropped (issue 14.5)") {
    context ctx;
    auto r = roots_of("(s+1)*(s^3+a*s+1)", ctx);
    CHECK_FALSE(r.complete);
    REQUIRE(r.factors.size() == 2);
    CHECK(r.factors[1].method == "none");
    CHECK_FALSE(r.factors[1].solved);
    CHECK(to_text(r.factors[1].expr) == "s^3 + a*s + 1");
    CHECK(texts(r) == std::vector<std::string>{"-1"});
}
