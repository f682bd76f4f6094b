#include "core/context.h"
#include "core/parser.h"
#include "core/print.h"
#include "locus/locus.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain;
using namespace sdomain::locus;
using GiNaC::ex;

namespace {

point_test at(const std::string& loop, const std::string& s0, int sign = 1) {
    core::context ctx;
    core::parse_options po;
    po.where = core::domain::s_domain;
    po.rational_in_s = true;
    ctx.parameter("K");
    ex g = core::parse(loop, ctx, po).value;
    core::parse_options pc;
    pc.where = core::domain::constants;
    locus_options opt;
    opt.trace = false;
    opt.sign = sign;
    opt.at = core::parse(s0, ctx, pc).value;
    root_locus r = analyze_locus(make_loop(g, ctx, "K"), ctx, opt);
    REQUIRE(r.at);
    return *r.at;
}

} // namespace

TEST_CASE("locus: angle and magnitude criteria at test points") {
    const char* g = "K/(s*(s+1)*(s+2))";
    // the jw crossing: on the locus with K = 6
    point_test c = at(g, "I*sqrt(2)");
    CHECK(c.exact);
    CHECK(c.on_locus);
    CHECK(c.K.is_equal(6));
    CHECK(c.K_magnitude.is_equal(6));
    CHECK(c.angle.is_equal(180));
    // on the real-axis segment (-oo, -2]: K = 6 at s = -3
    point_test r = at(g, "-3");
    CHECK(r.on_locus);
    CHECK(r.K.is_equal(6));
    // -3/2 lies on the complementary locus: K = -3/8
    point_test q = at(g, "-3/2");
    CHECK_FALSE(q.on_locus);
    CHECK(q.kind == point_kind::complementary);
    CHECK(q.K.is_equal(GiNaC::numeric(-3, 8)));
    CHECK(q.angle.is_equal(0));
    CHECK(at(g, "-3/2", -1).on_locus);
    // -1 + j: A = -2j, K = -A/B = 2j is not real: off the locus; |K| = 2, angle of G = 90
    point_test o = at(g, "-1+I");
    CHECK_FALSE(o.on_locus);
    CHECK(o.kind == point_kind::off);
    CHECK(o.K_magnitude.is_equal(2));
    CHECK(o.angle.is_equal(90));
    CHECK(o.angle_value == doctest::Approx(90));
    // the angle sum of the course equals the exact angle (mod 360)
    double sum = 0;
    for (const auto& t : o.terms) sum += (t.is_zero ? 1 : -1) * t.multiplicity * t.angle;
    CHECK(std::remainder(sum - o.angle_value, 360.0) == doctest::Approx(0).epsilon(1e-9));
    // an open-loop pole
    point_test p = at(g, "-1");
    CHECK(p.at_pole);
    CHECK(p.on_locus);
}

TEST_CASE("locus: the criteria at a complex point on the locus, and numerically") {
    // Ogata: -2 + j sqrt(6) is a break point with K = 100
    point_test b = at("K/(s*(s+4)*(s^2+4*s+20))", "-2+I*sqrt(6)");
    CHECK(b.exact);
    CHECK(b.on_locus);
    CHECK(b.K.is_equal(100));
    REQUIRE(b.closed_loop_poles.size() == 4);
    // two of the closed-loop poles at K = 100 sit at the break point
    int there = 0;
    for (auto z : b.closed_loop_poles)
        if (std::abs(z - std::complex<double>(-2, std::sqrt(6.0))) < 1e-6) ++there;
    CHECK(there == 2);
    // a point outside any quadratic field is decided numerically
    point_test n = at("K/(s*(s+1)*(s+2))", "sqrt(2)*I + sqrt(3)");
    CHECK_FALSE(n.exact);
    CHECK_FALSE(n.on_locus);
    std::complex<double> s0(std::sqrt(3.0), std::sqrt(2.0)), A = s0 * (s0 + 1.0) * (s0 + 2.0);
    CHECK(n.K_magnitude_value == doctest::Approx(std::abs(A)).epsilon(1e-12));
    CHECK(n.angle_value == doctest::Approx(-std::arg(A) * 180 / M_PI).epsilon(1e-12));
}
