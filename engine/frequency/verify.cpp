#include "frequency/verify.h"

#include "frequency/numbers.h"

#include "core/numeric_roots.h"
#include "frequency/numbers.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using cplx = std::complex<double>;

double rel(double got, double want) {
    return std::abs(got - want) / std::max(1.0, std::abs(want));
}

void note(core::verification& v, double err, double tol) {
    v.done = true;
    v.max_error = std::max(v.max_error, err);
    if (!(err <= tol)) v.passed = false;
}

// The angle a − b reduced to (−180°, 180°].
double angle_diff(double a, double b) {
    double d = std::fmod(a - b, 360.0);
    if (d > 180) d -= 360;
    if (d <= -180) d += 360;
    return d;
}

// Closed-loop poles of D + k N with Re s > 0, counted with multiplicity, numerically.
int numeric_rhp(const open_loop& loop, double k) {
    core::qpoly chr = loop.den + loop.num * numeric(k);
    int count = 0;
    std::vector<core::qpoly> parts = core::squarefree_decomposition(chr);
    for (size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].degree() < 1) continue;
        core::numeric_roots nr = core::solve_numeric(parts[i], 20);
        for (const numeric& z : nr.roots)
            if (core::to_complex(z).real() > 1e-9) count += static_cast<int>(i + 1);
    }
    return count;
}

// The winding number of 1 + k L0(s) about 0 as s runs up the imaginary axis from −jW to jW,
// around each pole on it by a semicircle of radius ε to the right, and back along the
// infinite semicircle (where 1 + kL tends to a constant): clockwise positive.
int sampled_winding(const open_loop& loop, double k, const std::vector<double>& axis_poles) {
    evaluator L(loop);
    auto f = [&](cplx s) {
        // L0(s) for a complex s by Horner on the exact coefficients' doubles
        cplx n = 0, d = 0;
        for (int i = loop.num.degree(); i >= 0; --i) n = n * s + loop.num.coeff(i).to_double();
        for (int i = loop.den.degree(); i >= 0; --i) d = d * s + loop.den.coeff(i).to_double();
        return 1.0 + k * n / d;
    };
    double W = 1e6;
    for (int i = 0; i <= loop.den.degree(); ++i)
        W = std::max(W, 1e4 * std::abs(loop.den.coeff(i).to_double()));
    std::vector<double> poles = axis_poles; // ω0 on the axis, both signs
    std::sort(poles.begin(), poles.end());
    double eps = 1e-5;
    for (size_t i = 1; i < poles.size(); ++i) eps = std::min(eps, (poles[i] - poles[i - 1]) / 10);
    // the path as a list of segments in s
    std::vector<std::pair<cplx, cplx>> legs;
    std::vector<cplx> arcs_centre;
    double from = -W;
    for (double w0 : poles) {
        legs.push_back({cplx(0, from), cplx(0, w0 - eps)});
        arcs_centre.push_back(cplx(0, w0));
        from = w0 + eps;
    }
    legs.push_back({cplx(0, from), cplx(0, W)});
    double total = 0;
    auto walk = [&](auto point, double t0, double t1) {
        // adaptive: split until each step turns the argument by less than 0.3 rad
        std::vector<std::pair<double, double>> todo{{t0, t1}};
        while (!todo.empty()) {
            auto [a, b] = todo.back();
            todo.pop_back();
            cplx fa = f(point(a)), fb = f(point(b));
            double d = std::arg(fb / fa);
            if (std::abs(d) > 0.3 && b - a > 1e-12 * std::max(1.0, std::abs(a))) {
                double m = 0.5 * (a + b);
                todo.push_back({m, b});
                todo.push_back({a, m});
                continue;
            }
            total += d;
        }
    };
    for (size_t i = 0; i < legs.size(); ++i) {
        cplx a = legs[i].first, b = legs[i].second;
        // on a logarithmic scale in |ω| is not needed: the adaptive split refines where needed
        walk([&](double t) { return a + (b - a) * t; }, 0.0, 1.0);
        if (i < arcs_centre.size()) {
            cplx c = arcs_centre[i];
            walk([&](double t) { return c + eps * std::polar(1.0, t); }, -pi / 2, pi / 2);
        }
    }
    // the infinite semicircle, clockwise from jW to −jW
    walk([&](double t) { return std::polar(W, t); }, pi / 2, -pi / 2);
    return static_cast<int>(std::lround(-total / (2 * pi)));
}

std::vector<double> axis_pole_frequencies(const nyquist_result& r) {
    std::vector<double> out;
    for (const indentation& ind : r.indentations) {
        out.push_back(ind.omega.value);
        if (ind.omega.value > 0) out.push_back(-ind.omega.value);
    }
    return out;
}

} // namespace

namespace {

void collect_symbols(const ex& e, GiNaC::exset& out) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) out.insert(e);
    for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

// With parameters: the parts and |G|² against G(jω) itself, at positive values of the
// parameters (an identity in them; the phase depends on their signs and is not checked).
core::verification verify_freq_symbolic(const freq_result& r, const ex& s) {
    core::verification v;
    GiNaC::exset syms;
    collect_symbols(r.loop.L, syms);
    GiNaC::exmap values;
    double x = 0.7;
    for (const ex& sym : syms)
        if (!sym.is_equal(s)) {
            values[sym] = numeric(x);
            x += 0.6;
        }
    for (double w : {0.3, 1.1, 2.9}) {
        GiNaC::exmap at = values;
        at[r.omega] = numeric(w);
        ex g = GiNaC::evalf(r.loop.L.subs(values).subs(s == GiNaC::I * numeric(w)));
        if (!GiNaC::is_a<numeric>(g)) continue;
        cplx want(GiNaC::ex_to<numeric>(g).real().to_double(),
                  GiNaC::ex_to<numeric>(g).imag().to_double());
        double re = real_double(r.real.subs(at)), im = real_double(r.imag.subs(at));
        double m2 = real_double(r.magnitude_squared.subs(at));
        note(v, std::abs(cplx(re, im) - want) / std::max(1.0, std::abs(want)), 1e-9);
        note(v, std::abs(m2 - std::norm(want)) / std::max(1.0, std::norm(want)), 1e-9);
    }
    v.what = "the parts and |G|^2 against G(jw) at positive values of the parameters";
    return v;
}

} // namespace

core::verification verify_freq(const freq_result& r, const ex& s) {
    if (r.symbolic) return verify_freq_symbolic(r, s);
    core::verification v;
    evaluator L(r.loop);
    GiNaC::exmap at_one;
    if (r.loop.symbolic_gain) at_one[r.loop.gain] = 1;
    for (double w : {0.1, 0.7, 1.3, 4.0, 17.0}) {
        cplx want = L(w); // a symbolic gain at 1
        if (!std::isfinite(want.real())) continue;
        ex wsym = r.omega;
        double re = real_double(r.real.subs(at_one).subs(wsym == w));
        double im = real_double(r.imag.subs(at_one).subs(wsym == w));
        double m2 = real_double(r.magnitude_squared.subs(at_one).subs(wsym == w));
        double scale = std::max(1.0, std::abs(want));
        note(v, std::abs(cplx(re, im) - want) / scale, 1e-9);
        note(v, std::abs(m2 - std::norm(want)) / std::max(1.0, std::norm(want)), 1e-9);
        note(v, std::abs(angle_diff(r.phase.degrees(w), std::arg(want) * 180 / pi)) / 180, 1e-9);
    }
    for (const freq_point& p : r.at) {
        if (p.at_pole || p.omega_value == 0) continue;
        cplx want = L(p.omega_value);
        note(v, std::abs(p.value_approx - want) / std::max(1.0, std::abs(want)), 1e-9);
        note(v, rel(p.magnitude_value, std::abs(want)), 1e-9);
        note(v, std::abs(angle_diff(p.phase_deg_value, std::arg(want) * 180 / pi)) / 180, 1e-9);
    }
    v.what = "G(jw) in complex doubles at 5 frequencies and at each --omega: the parts, |G|^2, the "
             "phase";
    return v;
}

core::verification verify_margins(const margins_result& r) {
    core::verification v;
    evaluator L(r.loop);
    for (const auto* list : {&r.phase_crossovers, &r.positive_crossings})
        for (const phase_crossover& p : *list) {
            cplx z = L(p.omega.value);
            note(v, std::abs(z.imag()) / std::max(1.0, std::abs(z)), 1e-7);
            note(v, std::abs(p.gain_margin_value * z.real() + 1), 1e-7);
        }
    for (const gain_crossover& g : r.gain_crossovers) {
        cplx z = L(g.omega.value);
        note(v, std::abs(std::abs(z) - 1), 1e-9);
        note(v, std::abs(angle_diff(g.phase_margin, 180 + std::arg(z) * 180 / pi)) / 180, 1e-9);
    }
    if (r.stable && r.loop.delay_value == 0)
        note(v, (numeric_rhp(r.loop, 1) == 0) == *r.stable ? 0 : 1, 0.5);
    for (const gain_interval& g : r.gain_ranges)
        note(v, numeric_rhp(r.loop, g.sample) == g.Z ? 0 : 1, 0.5);
    v.what = "each crossover on L(jw) in complex doubles (real there with GM*L = -1; |L| = 1 with "
             "the phase "
             "margin from arg L); the closed-loop verdict against numeric closed-loop poles";
    return v;
}

core::verification verify_nyquist(const nyquist_result& r) {
    core::verification v;
    std::vector<double> poles = axis_pole_frequencies(r);
    if (r.N && !r.loop.symbolic_gain) {
        note(v, sampled_winding(r.loop, 1, poles) == *r.N ? 0 : 1, 0.5);
        note(v, numeric_rhp(r.loop, 1) == *r.Z ? 0 : 1, 0.5);
    }
    for (const gain_interval& g : r.ranges) {
        note(v, sampled_winding(r.loop, g.sample, poles) == g.N ? 0 : 1, 0.5);
        note(v, numeric_rhp(r.loop, g.sample) == g.Z ? 0 : 1, 0.5);
    }
    v.what = "N against the winding number of 1 + kL summed along the indented contour, Z against "
             "numeric "
             "closed-loop poles, at k = 1 and at a gain inside each range";
    return v;
}

} // namespace sdomain::frequency
