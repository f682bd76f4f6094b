#include "response/specs.h"

#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/radicals.h"
#include "response/decide.h"
#include "response/mode_sum.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sdomain::response {

using core::math;
using core::math_name;
using core::math_line;
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

std::optional<double> number_of(const ex& e) {
    ex v = GiNaC::evalf(e);
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) return std::nullopt;
    return ex_to<numeric>(v).to_double();
}

std::string short_number(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return buf;
}

void formula(spec_value& v, const ex& f, const std::string& general, const std::string& latex) {
    v.has_formula = true;
    v.formula = f;
    v.formula_general = general;
    v.formula_general_latex = latex;
}

void approximation(spec_value& v, const ex& f, const std::string& general,
                   const std::string& latex) {
    v.has_approx = true;
    v.approx = f;
    v.approx_general = general;
    v.approx_general_latex = latex;
}

// zeta, wn, wd, sigma of the dominant pole pair p, conj(p) (exact when p is).
void damping_of_pair(specs_result& r, const pole_location& p, const core::context& ctx) {
    r.has_damping = true;
    r.from_dominant = true;
    r.cls = "underdamped";
    if (p.exact) {
        ex re = GiNaC::normal(p.value.real_part()), im = GiNaC::normal(p.value.imag_part());
        if (decided_sign(im, ctx) == -1) im = -im;
        r.sigma = -re;
        r.wd = im;
        r.wn = core::sqrt_simplified(GiNaC::normal(re * re + im * im), ctx);
        r.zeta = GiNaC::normal(-re / r.wn);
    } else {
        double re = p.approx.real(), im = std::abs(p.approx.imag()), mag = std::abs(p.approx);
        r.sigma = numeric(-re);
        r.wd = numeric(im);
        r.wn = numeric(mag);
        r.zeta = numeric(-re / mag);
    }
    r.has_wd = true;
}

void second_order_formulas(specs_result& r) {
    const ex &sigma = r.sigma, &wd = r.wd, &wn = r.wn, &zeta = r.zeta;
    ex D = r.delay;
    auto plus_delay = [&](const ex& e) { return D.is_zero() ? e : e + D; };
    std::string dt = D.is_zero() ? "" : " + " + substituted(D);
    std::string dl = D.is_zero() ? "" : " + " + substituted_latex(D);
    const std::string z = substituted(zeta), zl = substituted_latex(zeta);
    const std::string w = substituted(wd), wl = substituted_latex(wd);
    const std::string n = substituted(wn), nl = substituted_latex(wn);
    formula(r.tp, plus_delay(GiNaC::Pi / wd), "pi/wd", "\\frac{\\pi}{\\omega_d}");
    r.tp.formula_substituted = "pi/" + w + dt;
    r.tp.formula_substituted_latex = "\\frac{\\pi}{" + core::to_latex(wd) + "}" + dl;
    formula(r.Mp, GiNaC::exp(-sigma * GiNaC::Pi / wd), "exp(-zeta*pi/sqrt(1 - zeta^2))",
            "e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}");
    r.Mp.formula_substituted = "exp(-" + z + "*pi/sqrt(1 - " + z + "^2))";
    r.Mp.formula_substituted_latex = "e^{-" + zl + "\\pi/\\sqrt{1-" + zl + "^2}}";
    formula(r.tr, plus_delay((GiNaC::Pi - GiNaC::acos(zeta)) / wd), "(pi - acos(zeta))/wd",
            "\\frac{\\pi - \\cos^{-1}\\zeta}{\\omega_d}");
    r.tr.formula_substituted = "(pi - acos(" + core::to_text(zeta) + "))/" + w + dt;
    r.tr.formula_substituted_latex =
        "\\frac{\\pi - \\cos^{-1}" + zl + "}{" + core::to_latex(wd) + "}" + dl;
    int k = r.band_percent == 2 ? 4 : 3;
    std::string ks = std::to_string(k);
    approximation(r.ts, plus_delay(k / sigma), ks + "/(zeta*wn)",
                  "\\frac{" + ks + "}{\\zeta\\omega_n}");
    r.ts.approx_substituted = ks + "/(" + z + "*" + n + ")" + dt;
    r.ts.approx_substituted_latex = "\\frac{" + ks + "}{" + zl + "\\cdot " + nl + "}" + dl;
    ex td = (1 + numeric(7, 10) * zeta) / wn, tdn = GiNaC::normal(td);
    if (core::to_text(tdn).size() < core::to_text(td).size()) td = tdn;
    approximation(r.td, plus_delay(td), "(1 + 0.7*zeta)/wn", "\\frac{1 + 0.7\\zeta}{\\omega_n}");
    r.td.approx_substituted = "(1 + 0.7*" + z + ")/" + n + dt;
    r.td.approx_substituted_latex =
        "\\frac{1 + 0.7\\cdot " + zl + "}{" + core::to_latex(wn) + "}" + dl;
}

void first_order_formulas(specs_result& r, const ex& T) {
    ex D = r.delay;
    auto plus_delay = [&](const ex& e) { return D.is_zero() ? e : e + D; };
    formula(r.td, plus_delay(T * GiNaC::log(ex(2))), "T*log(2)", "T\\ln 2");
    formula(r.tr, T * GiNaC::log(ex(9)), "T*log(9)", "T\\ln 9");
    ex inv_band = r.band_percent == 2 ? ex(50) : ex(20);
    formula(r.ts, plus_delay(T * GiNaC::log(inv_band)),
            r.band_percent == 2 ? "T*log(50)" : "T*log(20)",
            r.band_percent == 2 ? "T\\ln 50" : "T\\ln 20");
    approximation(r.ts, plus_delay((r.band_percent == 2 ? 4 : 3) * T),
                  r.band_percent == 2 ? "4*T" : "3*T", r.band_percent == 2 ? "4T" : "3T");
    formula(r.Mp, 0, "0", "0");
    r.tp.note = "a first-order system does not overshoot: no peak";
    r.tr_definition = "10-90%";
}

// A dominant-pole model: the course's approximations from the dominant poles alone,
// beside the exact values (ts ~ 4T for a real pole, ts ~ 4/sigma for a pair; 3 for 5%).
void dominant_approximations(specs_result& r) {
    int k = r.band_percent == 2 ? 4 : 3;
    std::string ks = std::to_string(k);
    if (r.has_time_constant) {
        approximation(r.ts, k * r.time_constant, ks + "*T", ks + "T");
        r.ts.approx_substituted = ks + "*" + substituted(r.time_constant);
        r.ts.approx_substituted_latex = ks + "\\cdot " + substituted_latex(r.time_constant);
        r.ts.note = "the approximation is the dominant pole's alone (" +
                    math("s = -1/T", "s = -1/T") + ", the others far to the left)";
    } else if (r.has_damping && !r.sigma.is_zero()) {
        approximation(r.ts, k / r.sigma, ks + "/sigma", "\\frac{" + ks + "}{\\sigma}");
        r.ts.approx_substituted = ks + "/" + substituted(r.sigma);
        r.ts.approx_substituted_latex = "\\frac{" + ks + "}{" + substituted_latex(r.sigma) + "}";
        r.ts.note = "the approximations are the dominant pair's alone (" +
                    math("s = -sigma ± j wd", "s = -\\sigma \\pm j\\omega_d") + ")";
        if (r.has_wd && !r.wd.is_zero()) {
            approximation(r.tp, GiNaC::Pi / r.wd, "pi/wd", "\\frac{\\pi}{\\omega_d}");
            approximation(r.Mp, GiNaC::exp(-r.sigma * GiNaC::Pi / r.wd), "exp(-sigma*pi/wd)",
                          "e^{-\\sigma\\pi/\\omega_d}");
        }
    }
}

// Why the formula column is empty for a system with a zero.
std::string zero_note(const specs_result& r) {
    std::string zs;
    for (const auto& z : r.tf.zeros.values_with_multiplicity())
        zs += (zs.empty() ? "" : ", ") + math("s = " + core::to_display(z), "s = " + core::to_latex(z));
    std::string which = r.id.has_second ? "second-order" : "first-order";
    return "G(s) has a zero (" + zs + "): the standard formulas (" +
           (r.id.has_second ? math("tp = pi/wd", "t_p = \\pi/\\omega_d") + ", " +
                                  math("Mp = e^(-zeta pi/sqrt(1 - zeta^2))",
                                       "M_p = e^{-\\zeta\\pi/\\sqrt{1-\\zeta^2}}")
                            : math("tr = T ln 9", "t_r = T\\ln 9")) +
           ", ...) hold for the zero-free " + which +
           " system only, so the formula column is empty; the values are the exact response's";
}

math_line formula_line(const std::string& name, const std::string& latex_name, const spec_value& v,
                       bool approx, bool numeric) {
    math_line l;
    const std::string& g = approx ? v.approx_general : v.formula_general;
    const std::string& gl = approx ? v.approx_general_latex : v.formula_general_latex;
    const std::string& su = approx ? v.approx_substituted : v.formula_substituted;
    const std::string& sl = approx ? v.approx_substituted_latex : v.formula_substituted_latex;
    const ex& f = approx ? v.approx : v.formula;
    l.note(name + (approx ? " ~ " : " = ") + g, latex_name + (approx ? " \\approx " : " = ") + gl);
    if (numeric && !su.empty()) l.note(" = " + su, " = " + sl);
    l.eq() << f;
    if (!core::has_symbol(f)) {
        auto x = number_of(f);
        std::string t = x ? short_number(*x) : "";
        if (!t.empty() && t != core::to_text(f)) l.note(" = " + t, " = " + t);
    }
    return l;
}

} // namespace

specs_result analyze_specs(const ex& G, const core::context& ctx, const specs_options& opt) {
    specs_result r;
    const ex& s = ctx.s();
    r.G = G;
    r.band_percent = opt.band_percent;
    r.band = opt.band_percent / 100.0;
    r.tf = core::analyze_tf(G, ctx);
    r.order = r.tf.order;
    r.delay = r.tf.g.delay;
    r.notes = r.tf.notes;
    if (r.tf.g.num.is_zero()) throw unsupported_error("G(s) = 0: the step response is 0");
    if (r.tf.relative_degree < 0)
        throw unsupported_error("G(s) is improper (numerator degree above the denominator's): "
                                "its step response contains impulses, so no specifications");
    r.poles = locate_poles(r.tf.poles, ctx);
    r.stability = decide_stability(r.tf.g.den, r.poles, ctx);
    if (r.stability.stable && !*r.stability.stable)
        throw unsupported_error("specs need a stable system, and G(s) is not: " +
                                r.stability.reason + "; the step response does not settle");
    std::vector<ex> params = ctx.parameters_in(r.tf.expr);
    r.numeric = params.empty();
    if (!r.numeric && r.order >= 3)
        throw unsupported_error("specs of a system of order " + std::to_string(r.order) +
                                " with parameters: beyond second order there are no closed-form "
                                "specifications; give the parameters values");
    if (!r.tf.dc_gain_infinite && decided_sign(r.tf.dc_gain, ctx) == 0)
        throw unsupported_error("G(0) = 0: the step response returns to 0, so specifications "
                                "relative to the final value are undefined");
    r.final_value = r.tf.dc_gain;
    r.id = identify(r.tf.g, ctx);
    r.notes.insert(r.notes.end(), r.id.notes.begin(), r.id.notes.end());
    r.dominant = dominant_poles(r.tf, r.poles, ctx);

    // damping / time constant: the system's own (orders 1, 2) or its dominant poles'
    if (r.id.has_second) {
        const second_order& q = r.id.second;
        r.has_damping = !q.wn.is_zero();
        r.zeta = q.zeta;
        r.wn = q.wn;
        r.sigma = q.sigma;
        r.wd = q.wd;
        r.has_wd = q.has_wd;
        r.cls = q.cls;
        r.class_cases = q.cases;
    } else if (r.id.has_first) {
        r.time_constant = r.id.first.T;
        r.has_time_constant = true;
    } else if (r.order >= 3 && r.dominant.available && !r.dominant.poles.empty()) {
        const pole_location* p = nullptr;
        for (const auto& x : r.poles)
            if (x.value.is_equal(r.dominant.poles[0])) p = &x;
        if (p && p->approx.imag() != 0) {
            damping_of_pair(r, *p, ctx);
        } else if (p) {
            r.time_constant =
                p->exact ? ex(GiNaC::normal(-1 / p->value)) : ex(numeric(-1 / p->approx.real()));
            r.has_time_constant = true;
            r.from_dominant = true;
        }
    }

    // formulas of the canonical forms
    bool canonical_second = r.id.has_second && r.id.second.canonical && r.has_damping;
    bool canonical_first = r.id.has_first && r.id.first.canonical;
    if (canonical_second && (r.cls == "underdamped" || (r.cls.empty() && r.has_wd))) {
        second_order_formulas(r);
        r.tr_definition = "0-100%";
        const class_case* under = nullptr; // the case the formulas hold in
        for (const auto& c : r.class_cases)
            if (c.cls == "underdamped") under = &c;
        if (r.cls.empty() && under)
            for (auto* v : {&r.tp, &r.Mp, &r.tr, &r.ts, &r.td})
                v->note = "the formula holds when the system is underdamped (" +
                          math(under->condition, under->condition_latex) + ")";
    } else if (canonical_second && (r.cls == "critically damped" || r.cls == "overdamped")) {
        formula(r.Mp, 0, "0", "0");
        r.tp.note = "no overshoot (" + r.cls + "): no peak";
        r.tr_definition = "10-90%";
    } else if (canonical_first) {
        first_order_formulas(r, r.id.first.T);
    } else if (r.from_dominant) {
        dominant_approximations(r);
    }
    if ((r.id.has_second && !r.id.second.canonical) || (r.id.has_first && !r.id.first.canonical))
        r.notes.push_back(zero_note(r));
    if (!r.stability.stable) {
        std::string c;
        const auto& sc = r.stability.conditions;
        for (size_t i = 0; i < sc.size(); ++i)
            c += (c.empty() ? "" : " and ") +
                 math(sc[i], i < r.stability.conditions_latex.size() ? r.stability.conditions_latex[i]
                                                                      : sc[i]);
        r.notes.push_back("stable only when " +
                          (c.empty() ? std::string("the poles are in the left half-plane") : c) +
                          ": the specifications assume it");
    }

    if (r.numeric) {
        // the exact closed form of the unit-step response, without the dead time
        laplace::inverse_options io;
        io.steps = opt.steps;
        io.name = "C";
        io.time_name = "c";
        ex C = GiNaC::normal(r.tf.g.rational_part(s) / s);
        r.step_response = laplace::inverse_laplace(C, ctx, io);
        r.exact = r.step_response.exact;
        laplace::compiled_modes m = laplace::compile_modes(r.step_response);
        auto fv = number_of(r.final_value);
        if (!fv || *fv == 0) throw unsupported_error("the final value is not a non-zero number");
        r.final_value_number = *fv;
        mode_sum y(m, 1 / *fv);
        r.times = find_transient_times(y, r.band);
        double D = number_of(r.delay).value_or(0);
        const transient_times& T = r.times;
        r.td.value = *T.td + D;
        bool overshoots = T.overshoot > 0 && T.t100;
        if (T.t100) r.tr_0_100 = *T.t100 + D;
        if (T.t10 && T.t90) r.tr_10_90 = *T.t90 - *T.t10;
        if (r.tr_definition.empty()) r.tr_definition = overshoots ? "0-100%" : "10-90%";
        if (r.tr_definition == "0-100%" && !r.tr_0_100) r.tr_definition = "10-90%";
        r.tr.value = r.tr_definition == "0-100%" ? r.tr_0_100 : r.tr_10_90;
        if (T.tp) {
            r.tp.value = *T.tp + D;
        } else if (r.tp.note.empty()) {
            r.tp.note = "the response does not overshoot: no peak";
        }
        r.Mp.value = T.overshoot;
        r.ts.value = T.ts + D;
        bool later_max = T.t_max && T.tp && T.overshoot_max > T.overshoot &&
                         std::abs(*T.t_max - *T.tp) > 1e-9 * std::max(1.0, *T.tp);
        if (later_max) {
            r.Mp_max = T.overshoot_max;
            r.t_max = *T.t_max + D;
            r.notes.push_back("the largest overshoot is at a later peak: " +
                              math("Mp_max = " + short_number(100 * T.overshoot_max),
                                   "M_{p,max} = " + short_number(100 * T.overshoot_max)) +
                              "% at " +
                              math("t_max = " + short_number(*r.t_max),
                                   "t_{max} = " + short_number(*r.t_max)) +
                              " (" + math("tp", "t_p") + " and " + math("Mp", "M_p") +
                              " are the first peak's)");
        }
        // for a plot: the modes with the dead time, the marks and a span
        r.modes = m;
        for (auto& x : r.modes.modes) x.delay = D;
        auto mark = [&](const char* name, std::optional<double> t) {
            if (!t) return;
            r.marks.push_back({name, *t + D, *fv * y.value(*t)});
        };
        mark("td", T.td);
        mark("t10", T.t10);
        mark("t90", T.t90);
        mark("t100", T.t100);
        mark("tp", T.tp);
        if (later_max) mark("tmax", T.t_max);
        mark("ts", T.ts);
        r.t_plot = std::max(
            {1.5 * (T.ts + D), T.tp ? 2 * (*T.tp + D) : 0.0, later_max ? 1.2 * *r.t_max : 0.0});
        if (!(r.t_plot > 0)) r.t_plot = 1;
    } else {
        for (auto* v : {&r.td, &r.tr, &r.tp, &r.Mp, &r.ts})
            if (!v->has_formula && !v->has_approx && v->note.empty())
                v->note = "no closed form for this system with symbolic parameters; give the "
                          "parameters values for the number";
        if (r.Mp.has_formula && r.Mp.formula.is_zero()) r.Mp.value = 0.0;
    }

    if (!opt.steps) return r;
    core::derivation& d = r.steps;
    {
        core::step& st = d.add("The system", "Every pole of " + math("G(s)", "G(s)") +
                                                 " must lie in the open left half-plane for "
                                                 "the step response to settle.");
        math_line l;
        ex num, den;
        as_written(r.G, num, den);
        l.note("G(s)", "G(s)").eq().frac(num, den);
        st.math.push_back(l);
        math_line p;
        p.note("poles: ", "\\text{poles: }");
        bool first = true;
        for (const auto& x : r.poles) {
            if (!first) p.note(", ", ",\\ ");
            first = false;
            p << x.value;
        }
        st.math.push_back(p);
        math_line c;
        c.note("c(oo) = G(0)", "c(\\infty) = G(0)").eq() << r.final_value;
        st.math.push_back(c);
    }
    identification_steps(r.id, ctx, d);
    if (r.from_dominant) {
        core::step& st = d.add(
            "Dominant poles",
            "The specifications of a higher-order system are governed by the poles nearest the " +
                math("jw", "j\\omega") + " axis" +
                (r.has_damping ? "; their " + math_name("zeta") + " and " + math_name("wn") +
                                     " describe it."
                               : "; a real one alone is a first-order system with " +
                                     math("T = -1/p", "T = -1/p") + "."));
        math_line l;
        l.note("dominant: ", "\\text{dominant: }");
        for (size_t i = 0; i < r.dominant.poles.size(); ++i) {
            if (i) l.note(", ", ",\\ ");
            l << r.dominant.poles[i];
        }
        st.math.push_back(l);
        if (r.has_damping) {
            math_line z;
            z.note("wn = |p|", "\\omega_n = |p|").eq() << r.wn;
            z.note(",  zeta = -Re(p)/|p|", ",\\quad \\zeta = -\\mathrm{Re}(p)/|p|").eq() << r.zeta;
            st.math.push_back(z);
        } else if (r.has_time_constant) {
            math_line t;
            t.note("T = -1/p", "T = -1/p").eq() << r.time_constant;
            st.math.push_back(t);
        }
    }
    bool any_formula = false;
    for (const auto* v : {&r.td, &r.tr, &r.tp, &r.Mp, &r.ts})
        any_formula = any_formula || v->has_formula || v->has_approx;
    if (any_formula) {
        std::string why =
            canonical_first
                ? "For " + math("C/R = K/(T s + 1)", "C/R = \\frac{K}{Ts + 1}") +
                      " the unit-step response is " +
                      math("K (1 - e^(-t/T))", "K\\left(1 - e^{-t/T}\\right)") +
                      ", so a level " + math("L", "L") + " of the final value is reached at " +
                      math("T ln(1/(1 - L))", "T\\ln\\frac{1}{1 - L}") + "."
            : r.from_dominant
                ? "The dominant poles alone, as the course approximates a higher-order system."
                : "For the standard second-order system " +
                      math("c(t) = 1 - e^(-sigma t)(cos wd t + zeta/sqrt(1 - zeta^2) sin wd t)",
                           "c(t) = 1 - e^{-\\sigma t}\\left(\\cos\\omega_d t + "
                           "\\frac{\\zeta}{\\sqrt{1 - \\zeta^2}}\\sin\\omega_d t\\right)") +
                      ": " + math("c = 1", "c = 1") + " first at " + math("tr", "t_r") + ", " +
                      math("c' = 0", "\\dot c = 0") + " first at " +
                      math("tp = pi/wd", "t_p = \\pi/\\omega_d") + ", the envelope " +
                      math("1 ± e^(-sigma t)/sqrt(1 - zeta^2)",
                           "1 \\pm e^{-\\sigma t}/\\sqrt{1 - \\zeta^2}") +
                      " gives " + math("ts", "t_s") + ".";
        core::step& st = d.add("Formulas", why);
        auto add = [&](const char* n, const char* nl, const spec_value& v) {
            if (v.has_formula) st.math.push_back(formula_line(n, nl, v, false, r.numeric));
            if (v.has_approx) st.math.push_back(formula_line(n, nl, v, true, r.numeric));
        };
        add("td", "t_d", r.td);
        add("tr", "t_r", r.tr);
        add("tp", "t_p", r.tp);
        add("Mp", "M_p", r.Mp);
        add("ts", "t_s", r.ts);
    }
    if (r.numeric) {
        core::step& st = d.add(
            "Exact values on the closed form",
            "The unit-step response " + math("c(t) = L^-1[G(s)/s]", "c(t) = \\mathcal{L}^{-1}[G(s)/s]") +
                (r.delay.is_zero() ? "" : " (below, without the dead time)") +
                "; each time is where it reaches its level, its first peak or its last exit "
                "from the band.");
        math_line c;
        c.note("c(t)", "c(t)").eq() << r.step_response.result;
        st.math.push_back(c);
        auto val = [&](const char* n, const char* nl, std::optional<double> v) {
            if (!v) return;
            math_line l;
            l.note(std::string(n) + " = " + short_number(*v),
                   std::string(nl) + " = " + short_number(*v));
            st.math.push_back(l);
        };
        val("td", "t_d", r.td.value);
        val("tr (0-100%)", "t_r\\ (0\\text{--}100\\%)", r.tr_0_100);
        val("tr (10-90%)", "t_r\\ (10\\text{--}90\\%)", r.tr_10_90);
        val("tp", "t_p", r.tp.value);
        val("Mp = c(tp)/c(oo) - 1", "M_p = c(t_p)/c(\\infty) - 1", r.Mp.value);
        val("t_max (the largest peak)", "t_{max}\\ (\\text{the largest peak})", r.t_max);
        val("Mp_max", "M_{p,max}", r.Mp_max);
        val(r.band_percent == 2 ? "ts (2%)" : "ts (5%)",
            r.band_percent == 2 ? "t_s\\ (2\\%)" : "t_s\\ (5\\%)", r.ts.value);
        d.add_proof("Root finding on the closed form",
                    "Each time is bracketed on a grid of 1/10 of the fastest time constant still "
                    "present and refined by Brent's method to machine precision; " +
                        math("ts", "t_s") +
                        " is the last exit from the band, searched up to where " +
                        math("sum |c| t^k e^(Re p t) < 1e-10",
                             "\\sum |c|\\, t^k e^{\\mathrm{Re}(p)\\, t} < 10^{-10}") +
                        ".");
    }
    return r;
}

core::verification verify_specs(const specs_result& r) {
    core::verification v;
    v.done = true;
    v.what = "each time re-evaluated on the closed form (levels, c' = 0 at tp and t_max, Mp = "
             "c(tp)/c(oo) - 1, no larger overshoot and the band after ts on a fine grid)";
    if (!r.numeric) {
        v.done = false;
        v.what = "nothing numeric to check (symbolic parameters)";
        return v;
    }
    mode_sum y = mode_sum(r.modes, 1 / r.final_value_number).undelayed();
    auto check = [&](double got, double want) {
        double e = std::abs(got - want);
        v.max_error = std::max(v.max_error, e);
        if (!(e <= 1e-9)) v.passed = false;
    };
    const transient_times& T = r.times;
    if (T.td && *T.td > 0) check(y.value(*T.td), 0.5);
    if (T.t10 && *T.t10 > 0) check(y.value(*T.t10), 0.1);
    if (T.t90 && *T.t90 > 0) check(y.value(*T.t90), 0.9);
    if (T.t100 && *T.t100 > 0) check(y.value(*T.t100), 1.0);
    if (T.tp && *T.tp > 0) check(y.derivative(*T.tp) / std::max(1.0, y.fastest_rate(0, 1)), 0);
    if (T.tp && r.Mp.value) check(y.value(*T.tp) - 1, *r.Mp.value); // Mp is the first peak's
    if (T.t_max && *T.t_max > 0)
        check(y.derivative(*T.t_max) / std::max(1.0, y.fastest_rate(0, 1)), 0);
    // no sample of the response overshoots more than the largest peak reported
    double largest = r.Mp_max ? *r.Mp_max : r.Mp.value.value_or(0);
    double g = T.t_end / 20000;
    for (int i = 0; i <= 20000 && g > 0; ++i)
        if (y.value(i * g) - 1 > largest + 1e-9) v.passed = false;
    if (T.ts > 0) check(std::abs(y.value(T.ts) - 1), r.band);
    // inside the band after ts (fine grid up to the end of the scan)
    double h = (T.t_end - T.ts) / 20000;
    for (int i = 1; i <= 20000 && h > 0; ++i)
        if (std::abs(y.value(T.ts + i * h) - 1) > r.band * (1 + 1e-9)) v.passed = false;
    return v;
}

} // namespace sdomain::response
