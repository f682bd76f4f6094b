#include "response/transient.h"

#include "core/errors.h"

#include <algorithm>
#include <cmath>

namespace sdomain::response {

namespace {

constexpr double cell_fraction = 0.1; ///< grid step = this / (fastest |p| still alive)
constexpr long max_cells = 50000000;
constexpr double levels[4] = {0.1, 0.5, 0.9, 1.0};

struct scanner {
    const mode_sum& y;
    double band;
    transient_times r;
    std::optional<double> found[4];
    bool outside_now = false;
    std::optional<double> last_exit;

    bool outside(double v) const { return std::abs(v - 1) > band; }

    double root_of_value(double level, double u, double v, double yu, double yv) const {
        return brent_root([&](double t) { return y.value(t) - level; }, u, v, yu - level,
                          yv - level);
    }

    // A monotone piece [u, v] of y.
    void piece(double u, double v, double yu, double yv) {
        for (int i = 0; i < 4; ++i)
            if (!found[i] && yu < levels[i] && yv >= levels[i])
                found[i] = root_of_value(levels[i], u, v, yu, yv);
        bool ou = outside(yu), ov = outside(yv);
        if (ou && !ov) {
            double edge = yu > 1 ? 1 + band : 1 - band;
            last_exit = root_of_value(edge, u, v, yu, yv);
        } else if (ov) {
            last_exit.reset();
        }
        outside_now = ov;
    }

    void extremum(double t, double v, bool maximum) {
        if (!maximum || v <= 1) return;
        if (!r.tp) {
            r.tp = t;
            r.y_tp = v;
            r.overshoot = v - 1;
        }
        if (v - 1 > r.overshoot_max) {
            r.overshoot_max = v - 1;
            r.t_max = t;
        }
    }

    void cell(double a, double b, double ya, double ha, double yb, double hb) {
        bool up_down = ha > 0 && hb <= 0, down_up = ha < 0 && hb >= 0;
        if (up_down || down_up) {
            double te =
                hb == 0 ? b : brent_root([&](double t) { return y.derivative(t); }, a, b, ha, hb);
            double ye = y.value(te);
            piece(a, te, ya, ye);
            extremum(te, ye, up_down);
            piece(te, b, ye, yb);
        } else {
            piece(a, b, ya, yb);
        }
    }
};

} // namespace

transient_times find_transient_times(const mode_sum& y, double band) {
    scanner sc{y, band, {}, {}, false, {}};
    transient_times& r = sc.r;
    r.band = band;
    double t_end = y.settled_after(1e-10);
    if (!std::isfinite(t_end))
        throw unsupported_error("the step response does not settle: no transient specifications");
    r.t_end = t_end;
    double ya, ha;
    y.value_and_derivative(0, ya, ha);
    r.y0 = ya;
    for (int i = 0; i < 4; ++i)
        if (ya >= levels[i]) sc.found[i] = 0.0;
    if (ya > 1 && ha <= 0) sc.extremum(0, ya, true);
    sc.outside_now = sc.outside(ya);
    if (!sc.outside_now) sc.last_exit = 0.0;
    double a = 0;
    while (a < t_end) {
        double rate = y.fastest_rate(a, 1);
        if (rate == 0) break; // only the constant is left
        double b = std::min(t_end, a + cell_fraction / rate);
        if (!(b > a)) break;
        double yb, hb;
        y.value_and_derivative(b, yb, hb);
        sc.cell(a, b, ya, ha, yb, hb);
        if (++r.cells > max_cells)
            throw unsupported_error("the step response needs more than 5e7 grid cells to resolve "
                                    "(poles too far apart)");
        a = b;
        ya = yb;
        ha = hb;
    }
    r.td = sc.found[1];
    r.t10 = sc.found[0];
    r.t90 = sc.found[2];
    r.t100 = sc.found[3];
    r.ts = sc.outside_now || !sc.last_exit ? a : *sc.last_exit;
    return r;
}

} // namespace sdomain::response
