// Margins, exactly: the examples of issue 16 and MATLAB's allmargin.
#include "core/context.h"
#include "core/parser.h"
#include "core/print.h"
#include "frequency/margins.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace sdomain;

namespace {
frequency::margins_result margins_of(const std::string& g, core::context& ctx) {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    GiNaC::ex G = core::parse(g, ctx, opt).value;
    return frequency::analyze_margins(G, 1, ctx, {});
}
} // namespace

TEST_CASE("margins: K/(s(s+1)(s+2)) has GM = 6/K at w = sqrt(2), the Routh critical gain") {
    core::context ctx;
    auto r = margins_of("K/(s*(s+1)*(s+2))", ctx);
    REQUIRE(r.phase_crossovers.size() == 1);
    CHECK(core::to_text(r.phase_crossovers[0].omega.exact) == "sqrt(2)");
    CHECK(core::to_text(r.gain_margin) == "6/K");
    REQUIRE_FALSE(r.gain_ranges.empty());
    CHECK(r.routh_agrees);
}

TEST_CASE(
    "margins: 1/(s(s+1)(s+2)) has PM 53.4107861777 deg, w_gc^2 a root of x^3 + 5x^2 + 4x - 1") {
    core::context ctx;
    auto r = margins_of("1/(s*(s+1)*(s+2))", ctx);
    CHECK(core::to_text(r.gain_margin) == "6");
    REQUIRE(r.gain_crossovers.size() == 1);
    CHECK(r.gain_crossovers[0].phase_margin == doctest::Approx(53.4107861777).epsilon(1e-11));
    core::qpoly f = r.gain_crossover_polynomial;
    CHECK(f.degree() == 3);
    CHECK(f.coeff(2) / f.coeff(3) == 5);
    CHECK(f.coeff(1) / f.coeff(3) == 4);
    CHECK(f.coeff(0) / f.coeff(3) == -1);
    CHECK(r.stable.value());
}

TEST_CASE("margins: MATLAB's allmargin example 25/(s^3+10s^2+10s+10)") {
    core::context ctx;
    auto r = margins_of("25/(s^3+10*s^2+10*s+10)", ctx);
    REQUIRE(r.phase_crossovers.size() == 1);
    CHECK(core::to_text(r.phase_crossovers[0].omega.exact) == "sqrt(10)");
    CHECK(core::to_text(r.gain_margin) == "18/5");
    REQUIRE(r.gain_crossovers.size() == 1);
    CHECK(r.phase_margin == doctest::Approx(29.1103691304).epsilon(1e-11));
    CHECK(r.delay_margin == doctest::Approx(0.2847241).epsilon(1e-6));
}
