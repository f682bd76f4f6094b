// The continuous phase: the exact sum of the factors' angles, never unwrapped samples.
#include "core/context.h"
#include "core/parser.h"
#include "core/print.h"
#include "frequency/freq.h"
#include "frequency/phase.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain;

namespace {
struct phase_case {
    core::context ctx;
    frequency::open_loop loop;
    frequency::phase_function ph;
    explicit phase_case(const std::string& g) {
        core::parse_options opt;
        opt.where = core::domain::s_domain;
        GiNaC::ex G = core::parse(g, ctx, opt).value;
        loop = frequency::make_open_loop(G, 1, ctx, {"freq", false, true});
        ph = frequency::continuous_phase(loop, frequency::omega_symbol(ctx), ctx);
    }
};
} // namespace

TEST_CASE("phase: 1/s^3 is -270 deg at every frequency (not +90)") {
    phase_case c("1/s^3");
    CHECK(c.ph.low * 180 / M_PI == doctest::Approx(-270));
    CHECK(c.ph.degrees(0.01) == doctest::Approx(-270));
    CHECK(c.ph.degrees(100) == doctest::Approx(-270));
}

TEST_CASE("phase: type 2, 1/(s^2 (s+1)), falls continuously from -180 to -270 deg") {
    phase_case c("1/(s^2*(s+1))");
    CHECK(c.ph.degrees(1e-6) == doctest::Approx(-180).epsilon(1e-5));
    CHECK(c.ph.degrees(1) == doctest::Approx(-225));
    CHECK(c.ph.degrees(1e6) == doctest::Approx(-270).epsilon(1e-5));
    CHECK(core::to_text(c.ph.expr) == "-pi - atan(omega)");
}

TEST_CASE("phase: K/(s(s+1)(s+2)) from -90 to -270 deg without a jump, -180 at sqrt(2)") {
    phase_case c("K/(s*(s+1)*(s+2))");
    double prev = c.ph.degrees(1e-3);
    for (double w = 1e-3; w < 1e3; w *= 1.05) {
        double d = c.ph.degrees(w);
        CHECK(d <= prev + 1e-12);
        CHECK(std::abs(d - prev) < 5);
        prev = d;
    }
    CHECK(c.ph.degrees(std::sqrt(2.0)) == doctest::Approx(-180));
}

TEST_CASE("phase: right-half-plane pole and zero take the right branch") {
    phase_case p("1/(s-1)"); // -180 + atan(w)
    CHECK(p.ph.low * 180 / M_PI == doctest::Approx(-180));
    CHECK(p.ph.degrees(1) == doctest::Approx(-135));
    phase_case z("(1-s)/(1+s)"); // all-pass: 0 to -180
    CHECK(z.ph.degrees(1e-9) == doctest::Approx(0).epsilon(1e-6));
    CHECK(z.ph.degrees(1) == doctest::Approx(-90));
    CHECK(z.ph.degrees(1e9) == doctest::Approx(-180).epsilon(1e-6));
}

TEST_CASE("phase: an underdamped pair passes -90 deg at wn continuously, and a RHP pair turns the "
          "other way") {
    phase_case c("1/(s^2+s+4)");
    CHECK(c.ph.degrees(2) == doctest::Approx(-90));
    CHECK(c.ph.degrees(1.99) > -90);
    CHECK(c.ph.degrees(2.01) < -90);
    CHECK(c.ph.degrees(1e6) == doctest::Approx(-180).epsilon(1e-5));
    phase_case r("1/(s^2-s+4)");
    CHECK(r.ph.degrees(2) == doctest::Approx(90));
    CHECK(r.ph.degrees(1e6) == doctest::Approx(180).epsilon(1e-5));
}

TEST_CASE("phase: a delay adds -wT, poles on the axis turn it by -180 deg") {
    phase_case d("exp(-s)/(s+1)");
    CHECK(d.ph.at(1) == doctest::Approx(-M_PI / 4 - 1));
    phase_case a("1/(s^2+4)");
    CHECK(a.ph.degrees(1) == doctest::Approx(0));
    CHECK(a.ph.degrees(3) == doctest::Approx(-180));
}

TEST_CASE("freq: 1/(s+1) at w = 1 is |G| = sqrt(2)/2 and -45 deg, exactly") {
    core::context ctx;
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    GiNaC::ex G = core::parse("1/(s+1)", ctx, opt).value;
    auto r = frequency::analyze_freq(G, {GiNaC::ex(1), GiNaC::sqrt(GiNaC::ex(3))}, ctx, false);
    REQUIRE(r.at.size() == 2);
    CHECK(core::to_text(r.at[0].magnitude) == "sqrt(2)/2");
    CHECK(core::to_text(r.at[0].phase_deg) == "-45");
    CHECK(core::to_text(r.at[0].value) == "1/2 - 1/2*I");
    CHECK(core::to_text(r.at[1].phase_deg) == "-60");
    CHECK(core::to_text(r.real) == "1/(omega^2 + 1)");
    CHECK(core::to_text(r.imag) == "-omega/(omega^2 + 1)");
}
