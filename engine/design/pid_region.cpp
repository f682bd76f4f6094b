#include "design/pid_region.h"

#include "core/errors.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/qpoly.h"
#include "stability/algebraic.h"
#include "stability/hidden_modes.h"
#include "stability/two_parameter.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sdomain::design {

using core::math;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

// G = N/D, polynomials in s with numeric coefficients; a parameter left is unsupported
// (the region would depend on it), a name of the gains is refused.
void split_plant(pid_region_result& r, const core::context& ctx) {
    std::vector<ex> free = ctx.parameters_in(r.G);
    if (!free.empty()) {
        std::string names;
        for (size_t i = 0; i < free.size(); ++i) names += (i ? ", " : "") + core::to_text(free[i]);
        throw unsupported_error("design pid: G has the free parameter" +
                                std::string(free.size() > 1 ? "s " : " ") + names + ": give " +
                                (free.size() > 1 ? "them values" : "it a value") +
                                " with --subs NAME=VALUE (the region is in two gains)");
    }
    const ex& s = ctx.s();
    ex nd = GiNaC::numer_denom(GiNaC::normal(r.G));
    r.N = GiNaC::expand(nd.op(0));
    r.D = GiNaC::expand(nd.op(1));
    if (!r.N.is_polynomial(s) || !r.D.is_polynomial(s))
        throw input_error("design pid: G must be rational in s");
    if (r.N.is_zero()) throw input_error("design pid: G = 0 (no loop to stabilise)");
    // an improper plant under a PID (derivative on top) is no physical loop, and its
    // characteristic polynomial is of a degree the two-gain decomposition is slow on
    if (r.N.degree(s) > r.D.degree(s))
        throw unsupported_error("design pid needs a proper plant G (degree of the numerator " +
                                std::to_string(r.N.degree(s)) + " > degree of the denominator " +
                                std::to_string(r.D.degree(s)) + ")");
    for (const ex* e : {&r.N, &r.D})
        if (!core::qpoly::rational_from_expr(*e, s))
            throw unsupported_error("design pid: G needs rational coefficients (the region is "
                                    "decided exactly over the rationals): " +
                                    core::to_text(r.G));
    // a positive leading coefficient of D (the course's A(s) = a_0 s^n + ..., a_0 > 0)
    ex lc = r.D.lcoeff(s);
    if (GiNaC::is_a<numeric>(lc) && GiNaC::ex_to<numeric>(lc).is_negative()) {
        r.N = GiNaC::expand(-r.N);
        r.D = GiNaC::expand(-r.D);
    }
}

// Exact sign of an expression at a rational point (nullopt when it does not evaluate to a
// rational number).
std::optional<int> exact_sign(const ex& e, const GiNaC::exmap& at) {
    ex v = GiNaC::normal(e.subs(at));
    if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_rational()) return std::nullopt;
    return GiNaC::ex_to<numeric>(v).csgn();
}

// "Eq(Ki, 11 + ...)" as people read it: "Ki = 11 + ...".
std::string reading_form(const std::string& text) {
    if (text.rfind("Eq(", 0) != 0 || text.back() != ')') return text;
    int depth = 0;
    for (size_t i = 3; i + 1 < text.size(); ++i) {
        char c = text[i];
        if (c == '(')
            ++depth;
        else if (c == ')')
            --depth;
        else if (c == ',' && depth == 0)
            return text.substr(3, i - 3) + " = " + text.substr(i + 2, text.size() - i - 3);
    }
    return text;
}

// Does the polynomial f (in the gains) divide g?
bool divides(const ex& f, const ex& g) {
    if (g.is_zero()) return false;
    ex q;
    try {
        return GiNaC::divide(GiNaC::expand(g), GiNaC::expand(f), q);
    } catch (const std::exception&) { // irrational coefficients: the quotient's denominator
        return GiNaC::is_a<numeric>(GiNaC::denom(GiNaC::normal(g / f)));
    }
}

// A curve linear in y whose coefficient depends on x, read as y = (its rational function
// of x): Kd = (Kp^2 - 54*Kp - 324)/(6*Kp + 36) rather than a polynomial in both = 0.
void solve_for_y(pid_curve& c, const ex& x, const ex& y) {
    ex f = GiNaC::expand(c.f);
    if (f.degree(y) != 1) return;
    ex a1 = f.coeff(y, 1), a0 = f.coeff(y, 0);
    if (GiNaC::is_a<numeric>(a1) || !a1.has(x)) return; // solved already
    ex rhs = GiNaC::normal(-a0 / a1);
    c.plain = core::to_text(y) + " = " + core::to_text(rhs);
    c.latex = core::to_latex(y) + " = " + core::to_latex(rhs);
}

// f with a positive leading coefficient in y (then in x): Ki - 4*Kp - 8, not 8 - Ki + 4*Kp.
ex oriented(const ex& f, const ex& x, const ex& y) {
    ex e = GiNaC::expand(f);
    ex lc = e.has(y) ? e.lcoeff(y) : e;
    lc = GiNaC::expand(lc);
    if (lc.has(x)) lc = GiNaC::expand(lc).lcoeff(x);
    bool negative = GiNaC::is_a<numeric>(lc) && GiNaC::ex_to<numeric>(lc).is_negative();
    return negative ? GiNaC::expand(-e) : e;
}

// How the roots cross the curve f = 0 (see pid_curve::kind), and the words for it.
void classify(pid_curve& c, const std::optional<stability::two_parameter_analysis>& a, const ex& a0,
              const ex& an, int n) {
    const std::string k = std::to_string(n - 1);
    if (divides(c.f, an)) {
        c.kind = "real_root";
        c.description = "a real root crosses the imaginary axis at " + math("s = 0", "s = 0") +
                        " (" + math("A(0) = 0", "A(0) = 0") + ")";
    } else if (divides(c.f, a0)) {
        c.kind = "infinite_root";
        c.description = "the degree of " + math("A(s)", "A(s)") +
                        " drops: a root goes through infinity (" + math("a0 = 0", "a_0 = 0") + ")";
    } else if (a && divides(c.f, GiNaC::numer(GiNaC::normal(a->hurwitz)))) {
        c.kind = "complex_root";
        c.description = "a pair of roots crosses the imaginary axis at " +
                        math("s = ±jω", "s = \\pm j\\omega") + " (the Hurwitz determinant " +
                        math("D_" + k, "\\Delta_{" + k + "}") + " vanishes)";
    } else {
        c.kind = "other";
        c.description = "a factor of the Routh first column";
    }
}

// The boundary curves: the irreducible factors of the conditions, each once, with their kind.
void boundary_curves(pid_region_result& r,
                     const std::optional<stability::two_parameter_analysis>& a) {
    const std::vector<ex> params{r.x, r.y};
    const core::poly& p = r.routh.polynomial;
    ex a0 = GiNaC::numer(GiNaC::normal(p.leading()));
    ex an = GiNaC::numer(GiNaC::normal(p.trailing()));
    std::vector<ex> seen;
    for (const auto& c : r.routh.conditions.conditions) {
        if (c.text == "False" || !c.rhs_exact) continue;
        ex g = GiNaC::numer(GiNaC::normal(c.lhs - c.rhs));
        for (const ex& f : stability::parameter_factors(g, params)) {
            if (!f.has(r.x) && !f.has(r.y)) continue;
            bool dup = false;
            for (const auto& e : seen) dup = dup || e.is_equal(f);
            if (dup) continue;
            seen.push_back(f);
            pid_curve pc;
            pc.f = oriented(f, r.x, r.y);
            stability::condition eq =
                stability::polynomial_condition(f, core::relation::eq, params);
            pc.equation = eq.text;
            pc.plain = reading_form(eq.text);
            pc.latex = eq.latex;
            solve_for_y(pc, r.x, r.y);
            classify(pc, a, a0, an, p.degree());
            // Roots change half-plane only through these three kinds of curve (the
            // D-decomposition): a condition on another factor of the first column only
            // cuts off a part of the plane the others already exclude near it.
            if (pc.kind != "other") r.boundary.push_back(pc);
        }
    }
    std::sort(r.boundary.begin(), r.boundary.end(),
              [](const pid_curve& u, const pid_curve& v) { return u.plain < v.plain; });
}

int height(const numeric& q) {
    numeric h = GiNaC::abs(q.numer()) + q.denom();
    return h > 1000000 ? 1000000 : h.to_int();
}

// Can the K2-root `factor` of a cell blow up at a finite end of the cell's K1 interval?
// Only where its leading coefficient in K2 vanishes (an end is a root of it, exactly).
bool may_blow_up(const stability::two_parameter_analysis& a, int factor, size_t i) {
    ex lc = GiNaC::expand(a.factors[static_cast<size_t>(factor)]).lcoeff(a.k2);
    if (GiNaC::is_a<numeric>(lc)) return false;
    core::qpoly q = core::qpoly::from_expr(lc, a.k1);
    for (size_t e : {i - 1, i}) {
        stability::real_number end = a.k1_critical[e];
        if (stability::sign_at(q, end) == 0) return true;
    }
    return false;
}

// A stable point with small positive integer gains, when there is one (the cells' samples
// are one per interval of x, often negative): inside an open cell (every boundary factor
// nonzero), where the conditions decide exactly.
void positive_sample(pid_region_result& r, const stability::two_parameter_analysis& a) {
    if (!r.routh.conditions.exact || r.routh.conditions.form != "conjunction") return;
    for (int k = 1; k <= 40; ++k)
        for (int i = 1; i <= k; ++i)
            for (const auto& [x, y] : {std::make_pair(i, k), std::make_pair(k, i)}) {
                const GiNaC::exmap at{{r.x, x}, {r.y, y}};
                bool open = true;
                for (const auto& f : a.factors) open = open && !f.subs(at).is_zero();
                if (open && pid_region_contains(r, x, y)) {
                    r.sample = std::make_pair(numeric(x), numeric(y));
                    return;
                }
            }
}

// Bounded, empty, a sample and the cell samples, on the decomposition with x first.
void decide_shape(pid_region_result& r, const stability::two_parameter_analysis& a) {
    bool any = false, unbounded = false, undecided = false;
    int best = -1;
    const size_t m = a.k1_critical.size();
    for (const auto& c : a.cells) {
        if (!c.allowed) continue;
        r.cell_samples.push_back({{c.k1, c.k2}, c.stable});
        if (!c.stable) continue;
        any = true;
        size_t i = static_cast<size_t>(c.k1_cell);
        if (i == 0 || i == m || c.below_factor < 0 || c.above_factor < 0)
            unbounded = true;
        else if (may_blow_up(a, c.below_factor, i) || may_blow_up(a, c.above_factor, i))
            undecided = true;
        // practical gains first: a sample with both gains positive, then the simplest
        int h = std::max(height(c.k1), height(c.k2));
        if (!(c.k1.is_positive() && c.k2.is_positive())) h += 1000000;
        if (best < 0 || h < best) {
            best = h;
            r.sample = std::make_pair(c.k1, c.k2);
        }
    }
    if (r.sample && !(r.sample->first.is_positive() && r.sample->second.is_positive()))
        positive_sample(r, a);
    r.empty = !any;
    if (any) {
        if (unbounded)
            r.bounded = false;
        else if (!undecided)
            r.bounded = true;
    }
}

pid_end end_of(const stability::real_number& v) {
    pid_end e;
    e.finite = true;
    e.exact = v.has_exact;
    e.value = v.has_exact ? v.exact : ex(0);
    e.approx = v.approx;
    return e;
}

// The extent of the stable cells along the first gain of a decomposition.
std::optional<pid_extent> extent_along(const stability::two_parameter_analysis& a) {
    const size_t m = a.k1_critical.size();
    size_t lo = m + 1, hi = 0;
    for (const auto& c : a.cells)
        if (c.allowed && c.stable) {
            lo = std::min(lo, static_cast<size_t>(c.k1_cell));
            hi = std::max(hi, static_cast<size_t>(c.k1_cell));
        }
    if (lo > m) return std::nullopt;
    pid_extent e;
    e.gain = a.k1;
    if (lo > 0) e.lower = end_of(a.k1_critical[lo - 1]);
    if (hi < m) e.upper = end_of(a.k1_critical[hi]);
    return e;
}

// One axis of the plot: the extent with 10 % on each side; an unbounded end as far again
// as the finite part reaches (at least 10); the origin kept in view when it is near.
std::pair<double, double> plot_range(const std::optional<pid_extent>& e, double sample) {
    double lo = e && e->lower.finite ? e->lower.approx : std::nan("");
    double hi = e && e->upper.finite ? e->upper.approx : std::nan("");
    if (std::isnan(lo) && std::isnan(hi)) {
        lo = sample - 10;
        hi = sample + 10;
    } else if (std::isnan(lo)) {
        lo = hi - std::max({20.0, 2 * std::abs(hi - sample), std::abs(hi)});
    } else if (std::isnan(hi)) {
        hi = lo + std::max({20.0, 2 * std::abs(sample - lo), std::abs(lo)});
    }
    double w = std::max(hi - lo, 1e-6);
    lo -= 0.1 * w;
    hi += 0.1 * w;
    if (lo > 0 && lo < 0.5 * w) lo = 0 - 0.05 * w;
    if (hi < 0 && -hi < 0.5 * w) hi = 0.05 * w;
    // two significant digits of the width
    double step = std::pow(10.0, std::floor(std::log10(hi - lo)) - 1);
    return {std::floor(lo / step) * step, std::ceil(hi / step) * step};
}

std::string gain_name(const ex& k) {
    return core::to_text(k);
}

void add_controller_steps(pid_region_result& r, const core::context& ctx) {
    const ex& s = ctx.s();
    const std::string fixed = gain_name(r.fixed_param) + " = " + core::to_text(r.fixed_value);
    const std::string fixed_l =
        core::to_latex(r.fixed_param) + " = " + core::to_latex(r.fixed_value);
    core::step& c = r.steps.add(
        "PID controller",
        "The controller " + math("C(s) = Kp + Ki/s + Kd*s", "C(s) = K_p + \\frac{K_i}{s} + K_d s") +
            " over one denominator, with " + math(fixed, fixed_l) +
            (r.pd ? " (no integral term: a PD controller, without the pole at " +
                        math("s = 0", "s = 0") + "):"
                  : ":"));
    core::math_line l;
    l.note("C(s) = (Kd*s^2 + Kp*s + Ki)/s = ", "C(s) = \\frac{K_d s^2 + K_p s + K_i}{s} = ")
        << r.controller;
    c.math.push_back(l);
    core::step& e = r.steps.add(
        "Characteristic equation",
        "The closed-loop poles are the roots of " + math("1 + C(s)G(s) = 0", "1 + C(s)G(s) = 0") +
            "; with " + math("G(s) = N(s)/D(s)", "G(s) = N(s)/D(s)") + ", multiplied by " +
            (r.pd ? math("D(s)", "D(s)") : math("s D(s)", "s\\,D(s)")) +
            (r.hidden_factor.is_equal(1) ? ":"
                                         : "; the factor cancelled inside " + math("G(s)", "G(s)") +
                                               " is a mode of the loop all the same and stays in " +
                                               math("A(s)", "A(s)") + ":"));
    core::math_line g;
    g.note("G(s) = ", "G(s) = ") << r.G;
    e.math.push_back(g);
    core::math_line a;
    if (r.pd)
        a.note("A(s) = D(s) + (Kd*s + Kp)*N(s) = ", "A(s) = D(s) + (K_d s + K_p)\\,N(s) = ");
    else
        a.note("A(s) = s*D(s) + (Kd*s^2 + Kp*s + Ki)*N(s) = ",
               "A(s) = s\\,D(s) + (K_d s^2 + K_p s + K_i)\\,N(s) = ");
    ex cnum = GiNaC::numer(GiNaC::normal(r.controller));
    ex sd = r.pd ? r.D : s * r.D;
    a << (r.N.is_equal(1) ? sd + cnum : sd + cnum * r.N);
    e.math.push_back(a);
    if (!r.hidden_factor.is_equal(1)) {
        core::math_line h;
        h.note("A(s) = (", "A(s) = \\left(") << GiNaC::collect(GiNaC::expand(sd + cnum * r.N), s);
        h.note(")*(", "\\right)\\left(") << r.hidden_factor;
        h.note(")", "\\right)");
        e.math.push_back(h);
    }
    core::math_line b;
    b.note("A(s) = ", "A(s) = ") << r.characteristic;
    e.math.push_back(b);
}

// Prose only (it wraps): each curve with how the roots cross it, the extent, a stable point.
void add_boundary_step(pid_region_result& r) {
    if (r.empty && *r.empty) return;
    std::string text;
    for (size_t i = 0; i < r.boundary.size(); ++i) {
        const pid_curve& c = r.boundary[i];
        text += std::string(i == 0 ? "The conditions turn into equalities on " : "; on ") +
                math(c.plain, c.latex) + ", where " + c.description;
    }
    text = text.empty() ? "No curve bounds the stable set." : text + ".";
    if (r.x_extent && r.y_extent && r.bounded)
        text += std::string(" The set is ") + (*r.bounded ? "bounded" : "unbounded") +
                "; its gains range over " +
                math(extent_text(*r.x_extent, false) + ", " + extent_text(*r.y_extent, false),
                     extent_text(*r.x_extent, true) + ",\\ " + extent_text(*r.y_extent, true)) +
                ".";
    if (r.sample)
        text += " A stable point: " +
                math(gain_name(r.x) + " = " + core::to_text(r.sample->first) + ", " +
                         gain_name(r.y) + " = " + core::to_text(r.sample->second),
                     core::to_latex(r.x) + " = " + core::to_latex(r.sample->first) + ",\\ " +
                         core::to_latex(r.y) + " = " + core::to_latex(r.sample->second)) +
                ".";
    r.steps.add("Boundary of the stable set", text);
}

std::string plot_command(const pid_region_result& r) {
    std::string g = core::to_text(r.G);
    if (!r.hidden_factor.is_equal(1)) { // written so that plot region sees the cancellation
        const std::string h = core::to_text(r.hidden_factor);
        g = "(" + h + ")*(" + g + ")/(" + h + ")";
    }
    g.erase(std::remove(g.begin(), g.end(), ' '), g.end());
    std::string cmd = "sdomain plot region \"(Kd*s^2+Kp*s+Ki)/s*(" + g + ")\" --subs " +
                      gain_name(r.fixed_param) + "=" + core::to_text(r.fixed_value) + " --x " +
                      gain_name(r.x) + " --y " + gain_name(r.y);
    if (r.plot_box.size() == 4) {
        std::string b;
        for (double v : r.plot_box) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.6g", v);
            b += (b.empty() ? "" : ",") + std::string(buf);
        }
        cmd += " --box " + b;
    }
    return cmd;
}

} // namespace

pid_region_result pid_region(const GiNaC::ex& G, pid_fixed fixed, const GiNaC::ex& value,
                             core::context& ctx, bool steps,
                             const std::vector<core::cancellation>& cancelled) {
    pid_region_result r;
    r.G = G;
    split_plant(r, ctx);
    if (!GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_rational())
        throw input_error(std::string("--") + (fixed == pid_fixed::kd ? "kd" : "ki") +
                          ": a rational number expected, not " + core::to_text(value));
    r.kp = ctx.parameter("Kp");
    r.ki = ctx.parameter("Ki");
    r.kd = ctx.parameter("Kd");
    r.fixed = fixed;
    r.fixed_param = fixed == pid_fixed::kd ? r.kd : r.ki;
    r.fixed_value = value;
    r.x = r.kp;
    r.y = fixed == pid_fixed::kd ? r.ki : r.kd;
    const ex& s = ctx.s();
    const GiNaC::exmap fix{{r.fixed_param, value}};
    // Ki = 0: C(s) = Kd s + Kp has no pole at s = 0 (s*D would add a root there that the
    // loop does not have)
    r.pd = fixed == pid_fixed::ki && value.is_zero();
    ex cnum = r.pd ? r.kd * s + r.kp : (r.kd * s * s + r.kp * s + r.ki).subs(fix);
    r.controller = r.pd ? cnum : cnum / s;
    const ex reduced = (r.pd ? r.D : s * r.D) + cnum * r.N;
    std::vector<core::hidden_mode> modes = stability::classify_hidden_modes(cancelled, ctx);
    r.hidden_factor = stability::unstable_part(modes);
    for (const auto& m : modes)
        r.notes.push_back(core::hidden_mode_note(
            m, m.stable && *m.stable
                   ? std::string()
                   : "a closed-loop pole for every gain, so no gains stabilise the loop"));
    r.characteristic = GiNaC::collect(GiNaC::expand(reduced * r.hidden_factor), s);
    if (steps) add_controller_steps(r, ctx);

    stability::routh_options ro;
    ro.steps = steps;
    r.routh = stability::analyze_routh(r.characteristic, ctx, ro);
    r.routh.command = "stability";
    r.routh.open_loop = r.controller * r.G;
    r.routh.characteristic = r.characteristic;
    for (auto& st : r.routh.steps.steps) r.steps.steps.push_back(st);
    r.routh.hidden_modes = modes;
    r.notes.insert(r.notes.end(), r.routh.notes.begin(), r.routh.notes.end());

    // The same polynomial decomposed with Kp first: the cells over Kp intervals say
    // whether the set is bounded, and give its samples in (x, y).
    std::vector<ex> fc;
    for (const auto& f : r.routh.table.first_column) fc.push_back(f.sign_expr);
    std::optional<stability::two_parameter_analysis> a =
        stability::analyze_two_parameters(r.routh.polynomial, r.x, r.y, ctx, fc);
    if (a) {
        decide_shape(r, *a);
        r.x_extent = extent_along(*a);
        // the other way round for the extent along y
        auto b = stability::analyze_two_parameters(r.routh.polynomial, r.y, r.x, ctx, fc);
        if (b) r.y_extent = extent_along(*b);
        // bounded exactly when both projections are (decided on the cells, whatever the
        // curves do at the ends of an interval)
        if (r.x_extent && r.y_extent)
            r.bounded = r.x_extent->lower.finite && r.x_extent->upper.finite &&
                        r.y_extent->lower.finite && r.y_extent->upper.finite;
        if (r.sample) {
            auto [x0, x1] = plot_range(r.x_extent, r.sample->first.to_double());
            auto [y0, y1] = plot_range(r.y_extent, r.sample->second.to_double());
            r.plot_box = {x0, x1, y0, y1};
        }
    } else
        r.notes.push_back("the decomposition in (" + math(r.x) + ", " + math(r.y) +
                          ") was not possible (non-rational coefficients or size limits): "
                          "whether the set is bounded is left open");
    const auto& cs = r.routh.conditions.conditions;
    if (cs.size() == 1 && cs[0].text == "False") r.empty = true;
    boundary_curves(r, a);
    if (steps) add_boundary_step(r);
    r.plot_command = plot_command(r);
    return r;
}

std::string extent_text(const pid_extent& e, bool latex) {
    auto end = [&](const pid_end& v) {
        if (v.exact) return latex ? core::to_latex(v.value) : core::to_text(v.value);
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g", v.approx);
        return (latex ? "\\approx " : "~") + std::string(buf);
    };
    const std::string k = latex ? core::to_latex(e.gain) : core::to_text(e.gain);
    if (e.lower.finite && e.upper.finite) return end(e.lower) + " < " + k + " < " + end(e.upper);
    if (e.lower.finite) return k + " > " + end(e.lower);
    if (e.upper.finite) return k + " < " + end(e.upper);
    return latex ? "\\text{every } " + k : "every " + k;
}

bool pid_region_contains(const pid_region_result& r, const numeric& x, const numeric& y) {
    const GiNaC::exmap at{{r.x, x}, {r.y, y}};
    for (const auto& c : r.routh.conditions.conditions) {
        if (c.text == "False") return false;
        std::optional<int> sg = c.rhs_exact ? exact_sign(c.lhs - c.rhs, at) : std::optional<int>();
        bool ok = sg ? stability::holds(*sg, c.rel) : stability::holds_at(c, at);
        if (!ok) return false;
    }
    return true;
}

double pid_max_real_part(const pid_region_result& r, double x, double y) {
    const core::poly& p = r.routh.polynomial;
    const int n = p.degree();
    const GiNaC::exmap at{{r.x, numeric(x)}, {r.y, numeric(y)}};
    std::vector<double> c; // highest power first
    for (int k = n; k >= 0; --k)
        c.push_back(GiNaC::ex_to<numeric>(GiNaC::evalf(p.coeff(k).subs(at))).to_double());
    double scale = 0;
    for (double v : c) scale = std::max(scale, std::abs(v));
    if (n < 1 || std::abs(c[0]) <= 1e-12 * scale) return std::nan("");
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) C(0, i) = -c[static_cast<size_t>(i) + 1] / c[0];
    for (int i = 1; i < n; ++i) C(i, i - 1) = 1;
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
    double m = -1e300;
    for (int i = 0; i < n; ++i) m = std::max(m, es.eigenvalues()[i].real());
    return m;
}

core::verification verify_pid_region(const pid_region_result& r, const core::context& ctx) {
    core::verification v = stability::verify_routh(r.routh, ctx);
    std::vector<std::pair<std::pair<numeric, numeric>, bool>> points;
    if (r.sample) points.push_back({*r.sample, true});
    const size_t most = 24;
    for (size_t i = 0; i < r.cell_samples.size() && points.size() < most + 1; ++i)
        points.push_back(r.cell_samples[i]);
    int checked = 0;
    bool passed = true;
    for (const auto& [pt, stable] : points) {
        double m = pid_max_real_part(r, pt.first.to_double(), pt.second.to_double());
        if (std::isnan(m) || std::abs(m) < 1e-9) continue; // a root on the axis: no verdict
        ++checked;
        bool numeric_stable = m < 0;
        bool by_conditions = pid_region_contains(r, pt.first, pt.second);
        if (numeric_stable != stable || by_conditions != stable) passed = false;
    }
    v.done = true;
    v.passed = v.passed && passed;
    v.what = (v.what.empty() ? std::string() : v.what + "; ") + "the stable sample and " +
             std::to_string(checked > 0 ? checked - (r.sample ? 1 : 0) : 0) +
             " cell samples of the (" + math(r.x) + ", " + math(r.y) +
             ") plane: the largest real part of the numeric roots (Eigen) has the sign of the "
             "exact verdict and of the conditions";
    return v;
}

} // namespace sdomain::design
