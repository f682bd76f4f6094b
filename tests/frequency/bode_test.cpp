// The Bode construction (frequency/bode.h): Bode gain, type, corners, straight lines,
// resonance and closed-loop bandwidth, exact.
#include "core/errors.h"
#include "core/print.h"
#include "frequency/bode.h"
#include "support/expr.h"

#include <doctest/doctest.h>

#include <cmath>
#include <complex>

using namespace sdomain;
using GiNaC::ex;

namespace {

frequency::bode_result bode(const std::string& G, core::context& ctx) {
    return frequency::analyze_bode(test_support::s_expr(G, ctx), ctx, true);
}

std::string txt(const ex& e) {
    return core::to_text(e);
}

std::vector<int> slopes(const frequency::bode_result& r) {
    std::vector<int> v;
    for (const auto& m : r.magnitude) v.push_back(m.slope);
    return v;
}

} // namespace

TEST_CASE("bode: type 1 with one real pole, 10/(s(s + 10))") {
    core::context ctx;
    auto r = bode("10/(s*(s+10))", ctx);
    CHECK(txt(r.bode_gain) == "1");
    CHECK(r.type == 1);
    REQUIRE(r.corners.size() == 1);
    CHECK(txt(r.corners[0].omega) == "10");
    CHECK(r.corners[0].pole);
    CHECK(r.corners[0].order == 1);
    CHECK(!r.corners[0].quadratic);
    CHECK(r.corners[0].factor_text == "1 + s/10");
    CHECK(r.bode_form_text == "1/(s*(1 + s/10))");
    CHECK(slopes(r) == std::vector<int>{-20, -40});
    CHECK(txt(r.magnitude[1].from) == "10");
    CHECK(r.magnitude[1].to_infinite);
    CHECK(txt(r.magnitude[0].to_magnitude) == "1/10"); // the asymptote at w = 10: -20 dB
    CHECK(r.magnitude[0].to_db == doctest::Approx(-20));
    CHECK(txt(r.low_phase) == "-90");
    CHECK(txt(r.high_phase) == "-180");
    // Nise: -90 until w = 1, -45 deg/decade to -180 at w = 100
    REQUIRE(r.phase.size() == 3);
    CHECK(txt(r.phase[1].from) == "1");
    CHECK(txt(r.phase[1].to) == "100");
    CHECK(txt(r.phase[1].slope) == "-45");
    // T = 10/(s^2 + 10 s + 10): x^2 + 80 x - 100 = 0, w_BW = sqrt(10 sqrt(17) - 40)
    REQUIRE(r.bandwidth.computed);
    CHECK(txt(r.bandwidth.equation) == "x^2 + 80*x - 100");
    CHECK(r.bandwidth.crossings[0].exact);
    CHECK(txt(r.bandwidth.crossings[0].omega) == "sqrt(-40 + 10*sqrt(17))");
    CHECK(r.bandwidth.crossings[0].omega_value ==
          doctest::Approx(std::sqrt(10 * std::sqrt(17.0) - 40)));
}

TEST_CASE("bode: a zero and an underdamped pair, 100(s + 1)/(s(s^2 + 4s + 100))") {
    core::context ctx;
    auto r = bode("100*(s+1)/(s*(s^2+4*s+100))", ctx);
    CHECK(txt(r.bode_gain) == "1");
    CHECK(r.type == 1);
    REQUIRE(r.corners.size() == 2);
    CHECK(txt(r.corners[0].omega) == "1");
    CHECK(!r.corners[0].pole);
    CHECK(txt(r.corners[1].omega) == "10");
    CHECK(r.corners[1].quadratic);
    CHECK(r.corners[1].order == 2);
    CHECK(txt(r.corners[1].zeta) == "1/5");
    CHECK(r.corners[1].factor_text == "1 + s/25 + s^2/100");
    CHECK(slopes(r) == std::vector<int>{-20, 0, -40});
    CHECK(txt(r.high_phase) == "-180");
    // w_r = 10 sqrt(1 - 2/25) = 2 sqrt(23), M_r = 1/(2/5 sqrt(24/25)) = 25 sqrt(6)/24
    REQUIRE(r.resonances.size() == 1);
    CHECK(txt(r.resonances[0].omega_r) == "2*sqrt(23)");
    CHECK(txt(r.resonances[0].M_r) == "25*sqrt(6)/24");
    CHECK(r.resonances[0].M_r_db == doctest::Approx(20 * std::log10(25 * std::sqrt(6.0) / 24)));
    // the bandwidth polynomial is a cubic in w^2: a value, checked against |T(jw)| directly
    REQUIRE(r.bandwidth.computed);
    CHECK(!r.bandwidth.crossings[0].exact);
    double w = r.bandwidth.crossings[0].omega_value;
    std::complex<double> s(0, w), G = 100.0 * (s + 1.0) / (s * (s * s + 4.0 * s + 100.0));
    CHECK(std::abs(G / (1.0 + G)) == doctest::Approx(1 / std::sqrt(2.0)).epsilon(1e-12));
}

TEST_CASE("bode: 1/s^3 falls at -60 dB/decade with the phase -270 deg (not +90)") {
    core::context ctx;
    auto r = bode("1/s^3", ctx);
    CHECK(r.type == 3);
    CHECK(r.corners.empty());
    CHECK(slopes(r) == std::vector<int>{-60});
    CHECK(txt(r.low_phase) == "-270");
    CHECK(txt(r.high_phase) == "-270");
    CHECK(!r.bandwidth.computed); // s^3 + 1 is unstable
}

TEST_CASE("bode: the all-pass (1 - s)/(1 + s) is flat, its phase goes from 0 to -180 deg") {
    core::context ctx;
    auto r = bode("(1-s)/(1+s)", ctx);
    CHECK(txt(r.bode_gain) == "1");
    CHECK(r.type == 0);
    REQUIRE(r.corners.size() == 2);
    CHECK(r.corners[0].right_half_plane != r.corners[1].right_half_plane);
    CHECK(slopes(r) == std::vector<int>{0, 0});
    CHECK(txt(r.low_phase) == "0");
    CHECK(txt(r.high_phase) == "-180");
    CHECK(r.bode_form_text == "(1 - s)/(1 + s)");
}

TEST_CASE("bode: a symbolic gain is the Bode gain; a parameter in a corner is refused") {
    core::context ctx;
    auto r = bode("K/(s*(s+1))", ctx);
    CHECK(txt(r.bode_gain) == "K");
    CHECK(r.type == 1);
    CHECK(slopes(r) == std::vector<int>{-20, -40});
    CHECK(!r.bandwidth.computed);
    core::context c2;
    CHECK_THROWS_AS(bode("1/(s*(T*s+1))", c2), unsupported_error);
}

TEST_CASE("bode: zeros at the origin, a negative gain, right-half-plane factors") {
    core::context ctx;
    auto r = bode("-2*s^2*(s+3)/((s-2)*(s^2-s+4))", ctx);
    CHECK(r.type == -2);
    CHECK(txt(r.bode_gain) == "3/4");
    CHECK(slopes(r) == std::vector<int>{40, -20, 0});
    // corner 2: a RHP real pole (+90) and a RHP pair, zeta = -1/4 (+180); corner 3: a zero (+90)
    REQUIRE(r.corners.size() == 3);
    CHECK(txt(r.corners[1].zeta) == "-1/4");
    CHECK(r.corners[0].factor_text == "1 - s/2");
    CHECK(txt(r.low_phase) == "180");
    CHECK(txt(r.high_phase) == "540");
    core::context c2;
    auto n = bode("-1/(s+1)", c2);
    CHECK(txt(n.low_phase) == "-180");
    CHECK(txt(n.high_phase) == "-270");
}

TEST_CASE("bode: an undamped pair jumps by -180 deg at wn; a delay leaves the magnitude") {
    core::context ctx;
    auto r = bode("1/(s^2+4)", ctx);
    REQUIRE(r.corners.size() == 1);
    CHECK(txt(r.corners[0].zeta) == "0");
    CHECK(txt(r.corners[0].omega) == "2");
    bool jump = false;
    for (const auto& p : r.phase)
        if (p.jump)
            jump = txt(p.from) == "2" && txt(p.from_phase) == "0" && txt(p.to_phase) == "-180";
    CHECK(jump);
    core::context c2;
    auto d = bode("exp(-2*s)/(s+1)", c2);
    CHECK(txt(d.delay) == "2");
    CHECK(slopes(d) == std::vector<int>{0, -20});
    CHECK(txt(d.high_phase) == "-90");
}

TEST_CASE("bode: G not rational in s is bad input") {
    core::context ctx;
    GiNaC::ex g = test_support::any_expr("sin(s)", ctx);
    CHECK_THROWS_AS(frequency::analyze_bode(g, ctx, false), input_error);
}

TEST_CASE("bode: a biquadratic factor gives its pairs in radicals, not through conjugates") {
    core::context ctx;
    auto r = bode("1/(s^4+3*s^2+1)", ctx);
    REQUIRE(r.corners.size() == 2);
    CHECK(r.exact);
    CHECK(txt(r.corners[0].omega) == "sqrt(3/2 - sqrt(5)/2)");
    CHECK(txt(r.corners[0].zeta) == "0");
    CHECK(txt(r.corners[1].omega) == "sqrt(3/2 + sqrt(5)/2)");
    core::context c2;
    auto q = bode("1/(s^4+s^2+1)", c2); // (s^2 + s + 1)(s^2 - s + 1)
    REQUIRE(q.corners.size() == 2);
    CHECK(txt(q.corners[0].omega) == "1");
    CHECK(txt(q.corners[0].zeta) == "1/2");
    CHECK(txt(q.corners[1].zeta) == "-1/2");
    CHECK(txt(q.high_phase) == "0"); // -180 + 180: the right half-plane pair turns the other way
}

TEST_CASE("bode: a repeated underdamped pair peaks at the same w_r, M_r to the power m") {
    core::context ctx;
    auto r = bode("1/(s^2+2*s+4)^2", ctx);
    REQUIRE(r.corners.size() == 1);
    CHECK(r.corners[0].order == 4);
    CHECK(r.corners[0].multiplicity == 2);
    CHECK(slopes(r) == std::vector<int>{0, -80});
    REQUIRE(r.resonances.size() == 1);
    CHECK(txt(r.resonances[0].omega_r) == "sqrt(2)");
    CHECK(txt(r.resonances[0].M_r) == "4/3");
    CHECK(r.bode_form_text == "(1/16)/(1 + s/2 + s^2/4)^2");
}

TEST_CASE("bode: the self-check holds for exact, numeric and right-half-plane corners") {
    for (const char* g : {"10/(s*(s+10))", "1/(s^7+s+1)", "-2*s^2*(s+3)/((s-2)*(s^2-s+4))",
                          "100*(s+1)/(s*(s^2+4*s+100))"}) {
        core::context ctx;
        auto r = bode(g, ctx);
        core::verification v = frequency::verify_bode(r, ctx);
        CAPTURE(g);
        CHECK(v.done);
        CHECK(v.passed);
        CHECK(v.max_error < 1e-9);
    }
}
