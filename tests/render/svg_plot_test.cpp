#include "render/svg_plot.h"

#include <doctest/doctest.h>

using namespace sdomain::render::svg;

TEST_CASE("render: nice ticks") {
    auto t = nice_ticks(0, 1, 6);
    REQUIRE(t.size() == 6);
    CHECK(t.front() == doctest::Approx(0));
    CHECK(t[1] == doctest::Approx(0.2));
    CHECK(t.back() == doctest::Approx(1));
    auto u = nice_ticks(-3.7, 12.2, 8);
    CHECK(u.front() == doctest::Approx(-2));
    CHECK(u[1] - u[0] == doctest::Approx(2));
    CHECK(u.back() == doctest::Approx(12));
    CHECK(nice_ticks(1, 1).empty());
    CHECK(tick_label(0.5, 0.1) == "0.5");
    CHECK(tick_label(10, 5) == "10");
    CHECK(tick_label(-2, 1) == "-2");
    CHECK(tick_label(-0.0, 0.5) == "0");
}

TEST_CASE("render: chart coordinates and drawn content") {
    chart c;
    c.xmin = 0;
    c.xmax = 10;
    c.ymin = -1;
    c.ymax = 1;
    c.title = "step <response>";
    curve k;
    k.pts = {{0, 0}, {5, 1}, {10, -1}};
    k.label = "c(t)";
    c.curves.push_back(k);
    marker m;
    m.at = {5, 1};
    m.label = "tp";
    c.markers.push_back(m);
    point a = to_pixel(c, {0, -1}), b = to_pixel(c, {10, 1});
    CHECK(a.x < b.x);
    CHECK(a.y > b.y); // y grows upwards
    point mid = to_pixel(c, {5, 0});
    CHECK(mid.x == doctest::Approx((a.x + b.x) / 2));
    CHECK(mid.y == doctest::Approx((a.y + b.y) / 2));
    std::string s = to_svg(c);
    CHECK(s.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(s.find("step &lt;response&gt;") != std::string::npos);  // escaped
    CHECK(s.find("<polyline class=\"curve\"") != std::string::npos);
    CHECK(s.find(">tp</text>") != std::string::npos);
    CHECK(s.find(">c(t)</text>") != std::string::npos);               // legend
    CHECK(s.substr(s.size() - 7) == "</svg>\n");
}

TEST_CASE("render: equal aspect keeps one unit the same length on both axes") {
    chart c;
    c.equal_aspect = true;
    c.xmin = -4;
    c.xmax = 1;
    c.ymin = -2;
    c.ymax = 2;
    point o = to_pixel(c, {0, 0}), x1 = to_pixel(c, {1, 0}), y1 = to_pixel(c, {0, 1});
    CHECK(x1.x - o.x == doctest::Approx(o.y - y1.y));
}

// Regression (issue 14 review of the plots): a long G(s) in the title ran off both edges
// (Step response of G(s) = 20*(s^2 + 5*s + 5)/(20*s^4 + ...)); it is set smaller to fit.
TEST_CASE("render: a long title is set smaller to fit the width") {
    chart c;
    c.xmin = 0;
    c.xmax = 1;
    c.ymin = 0;
    c.ymax = 1;
    c.title = "Step response of G(s) = 20*(s^2 + 5*s + 5)/(20*s^4 + 33*s^3 + 100*s^2 + 130*s + 40)";
    std::string s = to_svg(c);
    size_t at = s.find("class=\"title\"");
    REQUIRE(at != std::string::npos);
    size_t fs = s.find("font-size=\"", at) + 11;
    double size = std::stod(s.substr(fs, s.find('"', fs) - fs));
    CHECK(size < 15);
    CHECK(size >= 7);
    c.title = "Step response";
    s = to_svg(c);
    at = s.find("class=\"title\"");
    CHECK(s.find("font-size=\"15\"", at) == s.find("font-size=", at));
}

TEST_CASE("render: plain text keeps powers as ^ and runs subscripts on") {
    chart c;
    c.markup = true;
    CHECK(plain_text(c, "t_{r} = 1") == "tr = 1");
    CHECK(plain_text(c, "ω_{n}^{2}/(s^{2} + 2ζω_{n}s)") == "ωn^2/(s^2 + 2ζωn s)");
    CHECK(plain_text(c, "K_{2}s^{3} + K_{1}") == "K2 s^3 + K1");
    CHECK(plain_text(c, "e^{-σt}") == "e^(-σt)");
    c.markup = false;
    CHECK(plain_text(c, "s^{2}") == "s^{2}");
}
