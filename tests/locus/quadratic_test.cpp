#include "core/context.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/qpoly.h"
#include "locus/quadratic.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain::locus;
using GiNaC::ex;
using GiNaC::numeric;

TEST_CASE("locus: arithmetic in Q(sqrt(d)) is exact and rationalises denominators") {
    quad r3 = quad::sqrt_of(3); // sqrt(3)
    CHECK(r3.a == 0);
    CHECK(r3.b == 1);
    CHECK(r3.d == 3);
    quad x = quad(-1) + r3 * quad(numeric(1, 3)); // -1 + sqrt(3)/3
    // x^2 = 1 - 2 sqrt(3)/3 + 1/3
    quad x2 = x * x;
    CHECK(x2.a == numeric(4, 3));
    CHECK(x2.b == numeric(-2, 3));
    // 1/(1 + sqrt(3)) = (sqrt(3) - 1)/2
    quad inv = quad(1) / (quad(1) + r3);
    CHECK(inv.a == numeric(-1, 2));
    CHECK(inv.b == numeric(1, 2));
    CHECK((inv * (quad(1) + r3)) == quad(1));
    // sqrt(12) = 2 sqrt(3); sqrt(-8) = 2 I sqrt(2); sqrt(9/4) = 3/2
    CHECK(quad::sqrt_of(12) == quad(0, 2, 3));
    CHECK(quad::sqrt_of(-8) == quad(0, 2, -2));
    CHECK(quad::sqrt_of(numeric(9, 4)) == quad(numeric(3, 2)));
    CHECK(quad::sqrt_of(-1) == quad(0, 1, -1));
    CHECK_THROWS_AS(quad::sqrt_of(2) + quad::sqrt_of(3), std::logic_error);
    CHECK_THROWS_AS(quad(1) / quad(0), std::domain_error);
}

TEST_CASE("locus: exact signs of real quadratic irrationals") {
    CHECK(quad(-2, 1, 3).sign() == -1);               // -2 + sqrt(3) = -0.27
    CHECK(quad(2, -1, 3).sign() == 1);                // 2 - sqrt(3)
    CHECK(quad(-1, 1, 2).sign() == 1);                // -1 + sqrt(2)
    CHECK(quad(numeric(-17, 12), 1, 2).sign() == -1); // -17/12 + sqrt(2) = -0.0025
    CHECK(quad(0, -3, 5).sign() == -1);
    CHECK(quad(0).sign() == 0);
    CHECK_THROWS_AS(quad(0, 1, -1).sign(), std::logic_error);
}

TEST_CASE("locus: roots of rational quadratics and evaluation") {
    // 3 s^2 + 6 s + 2 = 0: s = -1 +- sqrt(3)/3
    sdomain::core::qpoly f({2, 6, 3});
    auto r = quadratic_roots(f);
    CHECK(r[0] == quad(-1, numeric(1, 3), 3));
    CHECK(r[1] == quad(-1, numeric(-1, 3), 3));
    CHECK(eval(f, r[0]).is_zero());
    CHECK(eval(f, r[1]).is_zero());
    // s^2 + 2 s + 3: -1 +- I sqrt(2)
    auto c = quadratic_roots(sdomain::core::qpoly({3, 2, 1}));
    CHECK(c[0] == quad(-1, 1, -2));
    CHECK(sdomain::core::to_text(c[0].to_ex()) == "-1 + I*sqrt(2)");
    CHECK(c[0].conjugate() == c[1]);
    CHECK(c[0].imag_part().is_equal(GiNaC::sqrt(ex(2))));
}

TEST_CASE("locus: square roots are denested when possible") {
    // sqrt(3 + 2 sqrt(2)) = 1 + sqrt(2)
    ex e = sqrt_ex(quad(3, 2, 2));
    CHECK(GiNaC::expand(e - (1 + GiNaC::sqrt(ex(2)))).is_zero());
    // sqrt(5 - 2 sqrt(6)) = sqrt(3) - sqrt(2)
    ex f = sqrt_ex(quad(5, -2, 6));
    CHECK(GiNaC::expand(f - (GiNaC::sqrt(ex(3)) - GiNaC::sqrt(ex(2)))).is_zero());
    // sqrt(2 + sqrt(3)) stays nested but has the right value
    ex g = sqrt_ex(quad(2, 1, 3));
    double v = GiNaC::ex_to<numeric>(GiNaC::evalf(g)).to_double();
    CHECK(v == doctest::Approx(std::sqrt(2 + std::sqrt(3.0))).epsilon(1e-14));
    CHECK(sdomain::core::to_text(sqrt_ex(quad(2))) == "sqrt(2)");
}

TEST_CASE("locus: exact angles of quadratic numbers") {
    double v;
    CHECK(arg_degrees(quad(1, 1, -1), &v).is_equal(45)); // 1 + I
    CHECK(v == 45);
    CHECK(arg_degrees(quad(-1, 1, -3), &v).is_equal(120)); // -1 + I sqrt(3)
    CHECK(arg_degrees(quad(-1, -1, -1), &v).is_equal(-135));
    CHECK(v == -135);
    CHECK(arg_degrees(quad(0, -2, -5), &v).is_equal(-90));
    CHECK(arg_degrees(quad(-3), &v).is_equal(180));
    CHECK(arg_degrees(quad(numeric(1, 2)), &v).is_equal(0));
    // -1/2 + I sqrt(2)/4 (the departure direction of the course's second example)
    ex a = arg_degrees(quad(numeric(-1, 2), numeric(1, 4), -2), &v);
    CHECK(v == doctest::Approx(144.7356103172453).epsilon(1e-13));
    double check = GiNaC::ex_to<numeric>(GiNaC::evalf(a)).to_double();
    CHECK(check == doctest::Approx(v).epsilon(1e-14));
    CHECK(sdomain::core::to_text(a) == "180 - 180*atan(sqrt(2)/2)/pi");
}

TEST_CASE("locus: recognising quadratic numbers in expressions") {
    sdomain::core::context ctx;
    sdomain::core::parse_options po;
    po.where = sdomain::core::domain::constants;
    auto q = [&](const std::string& t, quad& out) {
        return to_quad(sdomain::core::parse(t, ctx, po).value, out);
    };
    quad out;
    REQUIRE(q("-1+2*I", out));
    CHECK(out == quad(-1, 2, -1));
    REQUIRE(q("-1+I*sqrt(2)", out));
    CHECK(out == quad(-1, 1, -2));
    REQUIRE(q("(-3+sqrt(12))/2", out));
    CHECK(out == quad(numeric(-3, 2), 1, 3));
    REQUIRE(q("1/sqrt(2)", out));
    CHECK(out == quad(0, numeric(1, 2), 2));
    REQUIRE(q("2.5", out));
    CHECK(out == quad(numeric(5, 2)));
    REQUIRE(q("sqrt(-3)", out));
    CHECK(out.d == -3);
    CHECK_FALSE(q("sqrt(2)+sqrt(3)", out));
    CHECK_FALSE(q("sqrt(2)+I", out));
    CHECK_FALSE(q("exp(1)", out));
    CHECK_FALSE(q("sqrt(1+sqrt(2))", out));
}
