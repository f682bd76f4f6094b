// Plot titles and legends typeset the course's names (issue 15.6): ζ, ω_n, powers as
// superscripts, products by juxtaposition in the course's order (2ζω_n s).
#include "core/context.h"
#include "core/parser.h"
#include "render/plot_util.h"

#include <doctest/doctest.h>

using namespace sdomain;

namespace {
std::string markup_of(const std::string& text) {
    core::context ctx;
    core::parse_options o;
    o.where = core::domain::s_domain;
    return render::plot::math_markup(core::parse(text, ctx, o).value);
}
} // namespace

TEST_CASE("render: plot titles in the course's notation (issue 15.6)") {
    CHECK(markup_of("4/(s^2+2*s+4)") == "4/(s^{2} + 2s + 4)");
    CHECK(markup_of("wn^2/(s^2+2*zeta*wn*s+wn^2)") == "ω_{n}^{2}/(s^{2} + 2ζω_{n}s + ω_{n}^{2})");
    CHECK(markup_of("K1/(s+1)") == "K_{1}/(s + 1)");
    CHECK(render::plot::math_markup("sqrt(1 - zeta^2)") == "√(1 - ζ^{2})");
    CHECK(render::plot::math_markup("2*3*s") == "2·3s");
    CHECK(render::plot::math_markup("exp(-2*s)/(s^(-2) + I)") == "exp(-2s)/(s^{-2} + j)");
    // factors free of s before s, factors in s after it (the course's s(s + 1)(s + 2))
    CHECK(render::plot::math_markup("s^2*(2 + K1) + K1") == "(2 + K_{1})s^{2} + K_{1}");
    CHECK(render::plot::math_markup("K/(s*(s + 1)*(s + 2))") == "K/(s(s + 1)(s + 2))");
    CHECK(render::plot::math_markup("(s + 2)*K") == "K(s + 2)");
    CHECK(render::plot::math_markup("1/2*s + 1") == "1/2·s + 1");
    CHECK(render::plot::name_markup("zeta") == "ζ");
    CHECK(render::plot::name_markup("wn") == "ω_{n}");
    CHECK(render::plot::name_markup("sigma") == "σ");
    CHECK(render::plot::name_markup("T_2") == "T_{2}");
    CHECK(render::plot::name_markup("Kp") == "Kp");
}
