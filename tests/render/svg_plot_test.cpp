#include "render/svg_plot.h"

#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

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

TEST_CASE("render: logarithmic ticks label the decades and mark 2..9 x 10^k") {
    auto t = log_ticks(0.01, 100);
    std::vector<std::string> labels;
    int minor = 0;
    for (const auto& x : t) {
        if (x.major) labels.push_back(x.label);
        minor += x.major ? 0 : 1;
        CHECK(x.major == x.label.size() > 0); // four decades: only the decades labelled
    }
    CHECK(labels == std::vector<std::string>{"0.01", "0.1", "1", "10", "100"});
    CHECK(minor == 4 * 8);
    CHECK(t.front().value == doctest::Approx(0.01));
    CHECK(t[1].value == doctest::Approx(0.02));
    CHECK(t.back().value == doctest::Approx(100));
    // far from 1 the decades are powers
    auto p = log_ticks(1e-6, 1e-4);
    CHECK(p.front().label == "10^{-6}");
    CHECK(p.back().label == "10^{-4}");
    CHECK(log_ticks(1, 1e4).back().label == "10^{4}");
    CHECK(log_ticks(1, 1000).back().label == "1000");
    // less than two decades: 2 and 5 are labelled too
    auto s = log_ticks(1, 20);
    std::vector<std::string> sl;
    for (const auto& x : s)
        if (!x.label.empty()) sl.push_back(x.label);
    CHECK(sl == std::vector<std::string>{"1", "2", "5", "10", "20"});
    // many decades: every second one labelled, no minor ticks
    auto m = log_ticks(1e-10, 1e10);
    CHECK(m.size() == 21);
    CHECK(m[1].label.empty());
    CHECK(m[2].label == "10^{-8}");
    CHECK(log_ticks(0, 10).empty());
    CHECK(log_ticks(10, 1).empty());
}

TEST_CASE("render: a logarithmic axis places decades at equal distances") {
    chart c;
    c.x_log = true;
    c.xmin = 0.1;
    c.xmax = 1000;
    c.ymin = 0;
    c.ymax = 1;
    plot_area a = area_of(c);
    double x01 = to_pixel(c, {0.1, 0}).x, x1 = to_pixel(c, {1, 0}).x, x10 = to_pixel(c, {10, 0}).x,
           x1000 = to_pixel(c, {1000, 0}).x;
    CHECK(x01 == doctest::Approx(a.left));
    CHECK(x1000 == doctest::Approx(a.right));
    CHECK(x10 - x1 == doctest::Approx(x1 - x01));
    CHECK(to_pixel(c, {std::sqrt(10.0), 0}).x == doctest::Approx((x1 + x10) / 2));
    curve cu;
    cu.pts = {{0, 0.5}, {0.5, 0.5}, {5, 0.6}}; // x = 0 is not on the axis: the run starts at 0.5
    c.curves.push_back(cu);
    std::string svg = to_svg(c);
    CHECK(svg.find("data-xscale=\"log\"") != std::string::npos);
    CHECK(svg.find(">0.1</text>") != std::string::npos);
    CHECK(svg.find(">1000</text>") != std::string::npos);
    CHECK(svg.find("nan") == std::string::npos);
    CHECK(svg.find("inf") == std::string::npos);
}

TEST_CASE("render: stacked panels share one document with their own clip paths") {
    chart top, bottom;
    top.title = "Bode";
    top.panel = "magnitude";
    top.x_tick_labels = false;
    top.height = 300;
    bottom.panel = "phase";
    bottom.height = 280;
    for (chart* c : {&top, &bottom}) {
        c->x_log = true;
        c->xmin = 0.01;
        c->xmax = 100;
        curve cu;
        cu.pts = {{0.01, 1}, {100, 2}};
        c->curves.push_back(cu);
    }
    std::string svg = to_svg(std::vector<chart>{top, bottom});
    CHECK(svg.find("height=\"580\"") != std::string::npos);
    CHECK(svg.find("data-panel=\"magnitude\"") != std::string::npos);
    CHECK(svg.find("data-panel=\"phase\" transform=\"translate(0,300)\"") != std::string::npos);
    auto count = [&](const std::string& what) {
        size_t n = 0;
        for (size_t p = svg.find(what); p != std::string::npos; p = svg.find(what, p + 1)) ++n;
        return n;
    };
    CHECK(count("<clipPath id=") == 2);
    CHECK(count("<polyline class=\"curve\"") == 2);
    CHECK(count("<svg ") == 1);
    // the upper panel's ticks carry no labels: "100" is written once, under the phase
    CHECK(count(">100</text>") == 1);
    CHECK(area_of(top).left == area_of(bottom).left);
    CHECK(area_of(top).right == area_of(bottom).right);
}
