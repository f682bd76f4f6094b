// The construction rules on worked examples with known answers (the course notes;
// Ogata, Modern Control Engineering, examples 6-1..6-5).
#include "core/context.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/prose.h"
#include "locus/locus.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain;
using namespace sdomain::locus;
using GiNaC::ex;

namespace {

struct fixture {
    core::context ctx;
    root_locus r;
    fixture(const std::string& g, int sign = 1, bool trace = false) {
        core::parse_options po;
        po.where = core::domain::s_domain;
        po.rational_in_s = true;
        po.allow_delay = true;
        ctx.parameter("K");
        ex e = core::parse(g, ctx, po).value;
        locus_options opt;
        opt.sign = sign;
        opt.trace = trace;
        r = analyze_locus(make_loop(e, ctx, "K"), ctx, opt);
    }
};

// Two exact constants are equal (difference simplifies to 0 numerically at 40 digits).
bool same(const ex& a, const std::string& b) {
    core::context c;
    core::parse_options po;
    po.where = core::domain::constants;
    ex eb = core::parse(b, c, po).value;
    long old = GiNaC::Digits;
    GiNaC::Digits = 40;
    ex d = GiNaC::evalf(a - eb);
    GiNaC::Digits = old;
    return GiNaC::is_a<GiNaC::numeric>(d) &&
           GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(d)) < GiNaC::numeric(1, 1000000000) *
                                                             GiNaC::numeric(1, 1000000000) *
                                                             GiNaC::numeric(1, 1000000000);
}

const break_point* break_at(const root_locus& r, const std::string& s) {
    for (const auto& b : r.breaks.points)
        if (same(b.s.value, s)) return &b;
    return nullptr;
}

} // namespace

TEST_CASE("locus: the course's first example K/(s(s+1)(s+2))") {
    fixture f("K/(s*(s+1)*(s+2))");
    const auto& r = f.r;
    CHECK(r.n == 3);
    CHECK(r.m == 0);
    REQUIRE(r.segments.size() == 2);
    CHECK(r.segments[0].lower_infinite);
    CHECK(same(r.segments[0].upper, "-2"));
    CHECK(same(r.segments[1].lower, "-1"));
    CHECK(same(r.segments[1].upper, "0"));
    CHECK(r.asymptotes.count == 3);
    REQUIRE(r.asymptotes.angles.size() == 3);
    CHECK(r.asymptotes.angles[0].is_equal(60));
    CHECK(r.asymptotes.angles[1].is_equal(180));
    CHECK(r.asymptotes.angles[2].is_equal(-60));
    CHECK(r.asymptotes.centroid.is_equal(-1));
    // dK/ds = -(3s^2 + 6s + 2): s = -1 +- sqrt(3)/3, K = +-2 sqrt(3)/9
    REQUIRE(r.breaks.points.size() == 2);
    const break_point* b = break_at(r, "-1+sqrt(3)/3");
    REQUIRE(b);
    CHECK(b->K_exact);
    CHECK(same(b->K, "2*sqrt(3)/9"));
    CHECK(b->kind == point_kind::locus);
    CHECK(b->on_locus);
    const break_point* c = break_at(r, "-1-sqrt(3)/3");
    REQUIRE(c);
    CHECK(same(c->K, "-2*sqrt(3)/9"));
    CHECK(c->kind == point_kind::complementary);
    CHECK_FALSE(c->on_locus);
    // K - 3 w^2 = 0, 2w - w^3 = 0: w = sqrt(2), K = 6
    int on = 0;
    for (const auto& x : r.jw.crossings) {
        if (!x.on_locus) continue;
        ++on;
        CHECK(same(x.omega, "sqrt(2)"));
        CHECK(same(x.K, "6"));
        CHECK(x.exact);
    }
    CHECK(on == 1);
    CHECK(r.departures.empty());
    CHECK(r.arrivals.empty());
}

TEST_CASE("locus: the course's second example K(s+2)/(s^2+2s+3)") {
    fixture f("K*(s+2)/(s^2+2*s+3)");
    const auto& r = f.r;
    REQUIRE(r.segments.size() == 1);
    CHECK(r.segments[0].lower_infinite);
    CHECK(same(r.segments[0].upper, "-2"));
    // the branches break in at -2 - sqrt(3) with K = 2 + 2 sqrt(3)
    const break_point* b = break_at(r, "-2-sqrt(3)");
    REQUIRE(b);
    CHECK(same(b->K, "2+2*sqrt(3)"));
    CHECK(b->on_locus);
    const break_point* c = break_at(r, "-2+sqrt(3)");
    REQUIRE(c);
    CHECK(c->kind == point_kind::complementary);
    // departure pi - pi/2 + atan(sqrt(2)) = 144.7356 deg at -1 + j sqrt(2), and its mirror
    REQUIRE(r.departures.size() == 2);
    for (const auto& d : r.departures) {
        CHECK(d.exact);
        double want = d.at.approx.imag() > 0 ? 90 + std::atan(std::sqrt(2.0)) * 180 / M_PI
                                             : -(90 + std::atan(std::sqrt(2.0)) * 180 / M_PI);
        CHECK(d.angle_value == doctest::Approx(want).epsilon(1e-12));
        CHECK(GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(d.angle)).to_double() ==
              doctest::Approx(want).epsilon(1e-12));
        // the course's angle sum: 180 + angle from the zero - angle from the other pole
        CHECK(std::remainder(180 + d.net - d.angle_value, 360.0) ==
              doctest::Approx(0).epsilon(1e-9));
    }
    CHECK(r.asymptotes.count == 1);
    CHECK(r.asymptotes.angles[0].is_equal(180));
    CHECK(r.jw.crossings.size() == 1); // only the complementary one through the origin
    CHECK_FALSE(r.jw.crossings[0].on_locus);
    CHECK(same(r.jw.crossings[0].K, "-3/2"));
}

TEST_CASE("locus: Ogata's K/(s(s+4)(s^2+4s+20)): complex break points with a real gain") {
    fixture f("K/(s*(s+4)*(s^2+4*s+20))");
    const auto& r = f.r;
    CHECK(r.asymptotes.centroid.is_equal(-2));
    CHECK(r.asymptotes.angles[0].is_equal(45));
    REQUIRE(r.breaks.points.size() == 3);
    const break_point* b = break_at(r, "-2");
    REQUIRE(b);
    CHECK(same(b->K, "64"));
    const break_point* c = break_at(r, "-2+I*sqrt(6)");
    REQUIRE(c);
    CHECK(same(c->K, "100"));
    CHECK(c->kind == point_kind::locus);
    CHECK(c->on_locus);
    bool found = false;
    for (const auto& x : r.jw.crossings)
        if (x.on_locus) found = same(x.omega, "sqrt(10)") && same(x.K, "260");
    CHECK(found);
    REQUIRE(r.departures.size() == 2);
    CHECK(r.departures[0].angle.is_equal(-90)); // at -2 + 4j
    CHECK(r.departures[1].angle.is_equal(90));
}

TEST_CASE("locus: a triple break point where three branches meet") {
    // K(s+1)/(s^2(s+9)): B A' - B' A = 2 s (s + 3)^2
    fixture f("K*(s+1)/(s^2*(s+9))");
    const auto& r = f.r;
    const break_point* b = break_at(r, "-3");
    REQUIRE(b);
    CHECK(same(b->K, "27"));
    CHECK(b->branches == 3);
    const break_point* p = break_at(r, "0");
    REQUIRE(p);
    CHECK(p->kind == point_kind::pole);
    CHECK(p->K.is_zero());
    CHECK(r.asymptotes.centroid.is_equal(-4));
    REQUIRE(r.segments.size() == 1);
    CHECK(same(r.segments[0].lower, "-9"));
    CHECK(same(r.segments[0].upper, "-1"));
}

TEST_CASE("locus: the complementary locus flips the rules") {
    fixture f("K/(s*(s+1)*(s+2))", -1);
    const auto& r = f.r;
    REQUIRE(r.segments.size() == 2);
    CHECK(same(r.segments[0].lower, "-2"));
    CHECK(same(r.segments[0].upper, "-1"));
    CHECK(same(r.segments[1].lower, "0"));
    CHECK(r.segments[1].upper_infinite);
    CHECK(r.asymptotes.angles[0].is_equal(0));
    CHECK(r.asymptotes.angles[1].is_equal(120));
    CHECK(r.asymptotes.angles[2].is_equal(-120));
    const break_point* c = break_at(r, "-1-sqrt(3)/3");
    REQUIRE(c);
    CHECK(c->on_locus);
    for (const auto& x : r.jw.crossings) CHECK_FALSE(x.on_locus);
}

TEST_CASE("locus: arrival angles at complex zeros and departure at a double complex pole") {
    // zeros -1 +- j: arrival = 180 + sum(angles from poles) - angle from the other zero
    fixture f("K*(s^2+2*s+2)/(s*(s+3)*(s+4))");
    const auto& r = f.r;
    REQUIRE(r.arrivals.size() == 2);
    std::complex<double> z(-1, 1);
    double want = 180 + std::arg(z) * 180 / M_PI + std::arg(z + 3.0) * 180 / M_PI +
                  std::arg(z + 4.0) * 180 / M_PI -
                  std::arg(z - std::complex<double>(-1, -1)) * 180 / M_PI;
    want = std::remainder(want, 360.0);
    const auto& a = r.arrivals[0].at.approx.imag() > 0 ? r.arrivals[0] : r.arrivals[1];
    CHECK(a.angle_value == doctest::Approx(want).epsilon(1e-12));
    CHECK(a.exact);
    // (s^2 + 1)^2 s: two branches leave j, at (180 + phi + 360 j)/2
    fixture g("K/(s*(s^2+1)^2)");
    int at_j = 0;
    for (const auto& d : g.r.departures) {
        if (d.at.approx.imag() <= 0) continue;
        ++at_j;
        // phi = -angle(j - 0) - 2 angle(j + j) = -90 - 180 = -270: 2 theta = -90 + 360 j
        double t = d.angle_value;
        CHECK((std::abs(t - (-45)) < 1e-9 || std::abs(t - 135) < 1e-9));
    }
    CHECK(at_j == 2);
}

TEST_CASE("locus: numeric break points of a higher-order loop carry their exact polynomial") {
    // B A' - B' A = 3 s^4 + 26 s^3 + 77 s^2 + 88 s + 24 ... irreducible factors of degree >= 3
    fixture f("K*(s+3)/(s*(s+1)*(s+2)*(s+4))");
    const auto& r = f.r;
    CHECK(r.breaks.derivative_numerator.degree() == 4);
    int real_on = 0;
    for (const auto& b : r.breaks.points) {
        // every reported point is a root of B A' - B' A and K = -A/B there
        std::complex<double> s = b.s.approx, A = s * (s + 1.0) * (s + 2.0) * (s + 4.0), B = s + 3.0;
        std::complex<double> dA = (s + 1.0) * (s + 2.0) * (s + 4.0) + s * (s + 2.0) * (s + 4.0) +
                                  s * (s + 1.0) * (s + 4.0) + s * (s + 1.0) * (s + 2.0);
        CHECK(std::abs(B * dA - A) < 1e-9 * (1 + std::abs(A)));
        CHECK(std::abs(b.K_value + A / B) < 1e-9 * (1 + std::abs(A / B)));
        if (b.on_locus) ++real_on;
    }
    CHECK(real_on >= 1); // between 0 and -1
}

TEST_CASE("locus: the headline keeps the student's factored loop (issue 15, review defect 9)") {
    fixture f("K/(s*(s+1)*(s+2))");
    CHECK(core::to_text(f.r.headline) == "K/(s*(s + 1)*(s + 2))");
    fixture g("K*(s+2)/(s^2+2*s+3)");
    CHECK(core::to_text(g.r.headline) == "K*(s + 2)/(s^2 + 2*s + 3)");
    // a loop without K in it: K times the loop, factored
    fixture h("1/(s^2+3*s+2)");
    CHECK(core::to_text(h.r.headline) == "K/((s + 1)*(s + 2))");
}

TEST_CASE("locus: the steps' prose marks its mathematics (issue 15, review defect 2)") {
    fixture f("K/(s*(s+1)*(s+2))");
    bool any = false;
    for (const auto& st : f.r.steps.steps) {
        std::string words = core::prose_text(st.text);
        bool bare_arrow = words.find("->") != std::string::npos && !core::has_math(st.text);
        CHECK_FALSE(bare_arrow);
        any = any || core::has_math(st.text);
    }
    CHECK(any);
    CHECK(core::prose_latex(f.r.steps.steps[4].text).find("$dK/ds = 0$") != std::string::npos);
}
