#include "locus/locus.h"

#include "locus/steps.h"

#include "core/digits.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/poly.h"
#include "core/refusals.h"
#include "core/print.h"
#include "core/prose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sdomain::locus {

using core::math_line;
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

std::vector<double> to_doubles(const core::qpoly& p) {
    std::vector<double> out;
    for (const auto& c : p.coeffs()) out.push_back(c.to_double());
    return out;
}

std::vector<std::complex<double>> with_multiplicity(const std::vector<algebraic_point>& pts) {
    std::vector<std::complex<double>> out;
    for (const auto& p : pts)
        for (int k = 0; k < p.multiplicity; ++k) out.push_back(p.approx);
    return out;
}

std::string num(double x) { return core::format_significant(x, 6); }

// Features of the picture: poles, zeros, break points on a locus, jw crossings, centroid.
void frame(root_locus& r) {
    std::vector<std::complex<double>> pts = with_multiplicity(r.poles);
    for (const auto& z : r.zeros) pts.push_back(z.approx);
    for (const auto& b : r.breaks.points)
        if (b.kind != point_kind::off && std::abs(b.s.approx) < 1e12) pts.push_back(b.s.approx);
    for (const auto& c : r.jw.crossings)
        if (c.on_locus) {
            pts.push_back({0, c.omega_value});
            pts.push_back({0, -c.omega_value});
        }
    if (r.asymptotes.count > 0) pts.push_back(r.asymptotes.centroid_value);
    double xmin = pts[0].real(), xmax = xmin, ymin = pts[0].imag(), ymax = ymin;
    for (const auto& p : pts) {
        xmin = std::min(xmin, p.real());
        xmax = std::max(xmax, p.real());
        ymin = std::min(ymin, p.imag());
        ymax = std::max(ymax, p.imag());
    }
    std::complex<double> c(0.5 * (xmin + xmax), 0.5 * (ymin + ymax));
    double R = 0.5 * std::hypot(xmax - xmin, ymax - ymin);
    R = std::max(R, 0.25 * std::abs(c));
    if (!(R > 0)) R = 1;
    r.problem.center = c;
    r.problem.radius = R;
    double margin = 0.5 * R;
    r.view = {std::min(xmin, c.real() - R) - margin, std::max(xmax, c.real() + R) + margin,
              std::min(ymin, -R) - margin, std::max(ymax, R) + margin};
}

} // namespace

root_locus analyze_locus(const loop_form& loop, core::context& ctx, const locus_options& opt) {
    if (opt.steps < 1) throw input_error("the number of gain steps must be at least 1");
    if (opt.steps > max_locus_steps)
        throw unsupported_error(std::to_string(opt.steps) + " gain steps is above the limit of " +
                                std::to_string(max_locus_steps));
    if (opt.sign != 1 && opt.sign != -1)
        throw std::invalid_argument("analyze_locus: sign must be +1 or -1");
    root_locus r;
    r.loop = loop;
    r.s = ctx.s();
    r.sign = opt.sign;
    r.notes = loop.notes;
    const core::qpoly &A = loop.A, &B = loop.B;
    r.n = A.degree();
    r.m = B.degree();
    r.poles = roots_of(A, ctx);
    r.zeros = roots_of(B, ctx);
    for (const auto* l : {&r.poles, &r.zeros})
        for (const auto& p : *l) r.exact = r.exact && p.exact;
    int eff = effective_sign(B, r.sign);
    r.segments = real_axis_segments(r.poles, r.zeros, eff);
    r.asymptotes = asymptotes(A, B, eff);
    r.breaks = break_points(A, B, r.sign, ctx);
    r.numerator = B.to_expr(r.s);
    r.denominator = A.to_expr(r.s);
    r.characteristic = r.denominator + loop.gain * r.numerator;
    r.break_polynomial = r.breaks.derivative_numerator.to_expr(r.s);
    r.jw = jw_crossings(A, B, r.sign, ctx);
    r.departures = departure_angles(A, B, r.poles, r.zeros, r.sign);
    r.arrivals = arrival_angles(A, B, r.poles, r.zeros, r.sign);
    r.notes.insert(r.notes.end(), r.breaks.notes.begin(), r.breaks.notes.end());
    r.notes.insert(r.notes.end(), r.jw.notes.begin(), r.jw.notes.end());
    if (!r.exact)
        r.notes.push_back("some poles or zeros are roots of irreducible factors of degree " +
                          core::math(">= 3", "\\ge 3") + ": numeric (exact: false)");

    locus_problem& p = r.problem;
    p.A = to_doubles(A);
    p.B = to_doubles(B);
    p.sign = r.sign;
    p.poles = with_multiplicity(r.poles);
    p.zeros = with_multiplicity(r.zeros);
    p.centroid = r.asymptotes.centroid_value;
    p.asymptote_angles = r.asymptotes.angle_values;
    for (const auto& b : r.breaks.points)
        if (b.on_locus && b.kind != point_kind::pole)
            p.critical_gains.push_back(std::abs(b.K_value.real()));
    for (const auto& c : r.jw.crossings)
        if (c.on_locus) p.critical_gains.push_back(std::abs(c.K_value));
    frame(r);

    if (opt.trace) {
        trace_options to;
        to.steps = opt.steps;
        to.gain_end = opt.gain_end;
        r.trace = trace_branches(p, to);
        r.traced = true;
        if (r.trace.max_residual > 1e-9)
            r.notes.push_back(
                "some traced points are roots of " +
                core::math("A + " + loop.gain_name + "*B",
                           "A + " + core::latex_name(loop.gain_name) + " B") +
                " only to a relative residual of " +
                num(r.trace.max_residual) + " (ill-conditioned clusters of roots)");
        if (!r.trace.complete)
            r.notes.push_back(
                opt.gain_end > 0
                    ? "at " +
                          core::math(loop.gain_name + " = " + num(r.sign * r.trace.gain_end),
                                     core::latex_name(loop.gain_name) + " = " +
                                         num(r.sign * r.trace.gain_end)) +
                          " (--kmax) some branches have not reached their zeros or asymptotes"
                    : "no gain below " + core::math("1e60", "10^{60}") +
                          " brings every branch to its zero or asymptote; the trace stops at " +
                          core::math(loop.gain_name + " = " + num(r.sign * r.trace.gain_end),
                                     core::latex_name(loop.gain_name) + " = " +
                                         num(r.sign * r.trace.gain_end)));
    }
    if (opt.at) {
        r.at = test_point(*opt.at, A, B, r.poles, r.zeros, r.sign);
        if (r.at->on_locus && !r.at->at_pole && !r.at->at_zero)
            r.at->closed_loop_poles = roots_at_gain(p, r.at->K_value);
    }
    r.headline = headline_loop(r);
    describe_locus(r, ctx);
    return r;
}

core::verification verify_locus(const root_locus& r) {
    core::verification v;
    v.done = true;
    v.what = "break points: B*A' - B'*A = 0 and K = -A/B; jw crossings: A(jw) + K*B(jw) = 0 (40 "
             "digits); "
             "traced points: |A + K*B| relative residual <= 1e-9";
    core::digits_guard digits(40);
    auto rel = [](const core::qpoly& p, const numeric& x) { // |p(x)| / sum |c_i| |x|^i
        numeric val = 0, size = 0, ax = GiNaC::abs(x);
        const auto& c = p.coeffs();
        for (auto it = c.rbegin(); it != c.rend(); ++it) {
            val = val * x + *it;
            size = size * ax + GiNaC::abs(*it);
        }
        return size.is_zero() ? 0.0 : (GiNaC::abs(val) / size).to_double();
    };
    // a value that does not evaluate to a number fails the check (caught below)
    auto value = [](const ex& e) {
        std::optional<numeric> v = core::numeric_value(e);
        if (!v) throw std::domain_error("not a number: " + core::to_text(e));
        return *v;
    };
    auto closed = [](const core::qpoly& A, const core::qpoly& B, const numeric& K,
                     const numeric& x) {
        // |A(x) + K*B(x)| / (sum |a_i| |x|^i + |K| sum |b_i| |x|^i)
        numeric va = 0, vb = 0, sa = 0, sb = 0, ax = GiNaC::abs(x);
        for (auto it = A.coeffs().rbegin(); it != A.coeffs().rend(); ++it) {
            va = va * x + *it;
            sa = sa * ax + GiNaC::abs(*it);
        }
        for (auto it = B.coeffs().rbegin(); it != B.coeffs().rend(); ++it) {
            vb = vb * x + *it;
            sb = sb * ax + GiNaC::abs(*it);
        }
        return (GiNaC::abs(va + K * vb) / (sa + GiNaC::abs(K) * sb)).to_double();
    };
    try {
        const core::qpoly &A = r.loop.A, &B = r.loop.B;
        for (const auto& b : r.breaks.points) {
            numeric s = value(b.s.value);
            v.max_error = std::max(v.max_error, rel(r.breaks.derivative_numerator, s));
            if (b.kind == point_kind::pole) continue;
            numeric K = value(b.K);
            v.max_error =
                std::max(v.max_error, closed(A, B, K, s)); // K = -A/B: s is a root of A + K*B
        }
        for (const auto& c : r.jw.crossings) {
            numeric s = GiNaC::I * value(c.omega), K = value(c.K);
            v.max_error = std::max(v.max_error, closed(A, B, K, s));
        }
    } catch (const std::domain_error&) { // a value that is not a number
        v.passed = false;
    }
    if (v.max_error > 1e-20) v.passed = false;
    if (r.traced && r.trace.max_residual > 1e-9) v.passed = false;
    if (r.traced) v.max_error = std::max(v.max_error, r.trace.max_residual);
    return v;
}

} // namespace sdomain::locus
