#include "render/plot_figure.h"
#include "render/plot_util.h"

#include <doctest/doctest.h>

#include <cmath>

using sdomain::render::plot::clip_polyline;
using sdomain::render::plot::short_number;
using sdomain::render::plot::view_box;

TEST_CASE("render: polylines cut to a box end on its edges") {
    view_box box{0, 1, 0, 1};
    // from outside left, through the box, out at the top, back in, ending inside
    auto out = clip_polyline({{-1, 0.5}, {0.5, 0.5}, {0.5, 2}, {0.8, 0.5}}, box);
    REQUIRE(out.size() == 6);
    CHECK(out[0].x == doctest::Approx(0));
    CHECK(out[0].y == doctest::Approx(0.5));
    CHECK(out[1].x == doctest::Approx(0.5));
    CHECK(out[2].y == doctest::Approx(1)); // leaves through the top edge
    CHECK(std::isnan(out[3].x));           // a break while outside
    CHECK(out[4].y == doctest::Approx(1)); // comes back through the top edge
    CHECK(out[4].x == doctest::Approx(0.5 + 0.3 * (1.0 / 1.5)));
    CHECK(out[5].x == doctest::Approx(0.8));
    CHECK(clip_polyline({{2, 2}, {3, 3}}, box).empty());
}

TEST_CASE("render: plot label numbers") {
    CHECK(short_number(1.8137993642342176) == "1.814");
    CHECK(short_number(0.5) == "0.5");
    CHECK(short_number(-2) == "-2");
    CHECK(short_number(1e-15) == "0");
}
