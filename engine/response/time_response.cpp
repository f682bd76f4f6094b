#include "response/time_response.h"

#include "core/digits.h"
#include "core/delta.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/radicals.h"
#include "laplace/forward.h"
#include "response/decide.h"
#include "response/mode_sum.h"

#include <algorithm>
#include <cmath>

namespace sdomain::response {

using core::math_line;
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

laplace::theorem_value theorem_from(const laplace::inverse_result& r) {
    return r.final_value;
}

const laplace::inverse_case* find_case(const laplace::inverse_result& r, const std::string& cond) {
    for (const auto& c : r.cases)
        if (c.condition == cond) return &c;
    return nullptr;
}

void append_steps(core::derivation& d, const core::derivation& from, const std::string& prefix) {
    for (const auto& st : from.steps) {
        core::step c = st;
        if (!prefix.empty()) c.title = prefix + c.title;
        d.steps.push_back(std::move(c));
    }
}

// The poles of s F(s) for the final value theorem's check (one pole at 0 cancels).
math_line fvt_poles(const char* name, const char* latex_name, const laplace::inverse_result& r) {
    math_line l;
    l.note(std::string("poles of s ") + name + "(s): ",
           std::string("\\text{poles of } s") + latex_name + "(s):\\ ");
    bool any = false;
    for (const auto& t : r.terms) {
        int m = t.multiplicity;
        if (t.pole.is_zero()) --m;
        if (m <= 0) continue;
        if (any) l.note(", ", ",\\ ");
        any = true;
        l << t.pole;
        if (t.conjugate) l.note(" (and conjugate)", "\\ (\\text{and conjugate})");
        if (m > 1)
            l.note(" (x" + std::to_string(m) + ")", "\\ (\\times " + std::to_string(m) + ")");
    }
    if (!any) l.note("none", "\\text{none}");
    return l;
}

math_line fvt_line(const char* name, const char* latex_name, const laplace::theorem_value& v) {
    math_line l;
    l.note(name, latex_name).eq();
    if (v.applies)
        l << v.value;
    else
        l.note("(does not apply: " + v.note + ")", "\\text{(does not apply)}");
    return l;
}

// The course's four cases of a second-order system whose damping is open but >= 0
// (identify: undamped_split): zeta = 0 transformed with the value put in, the others under
// positive damping, so that each case's final value is decided. False when not split.
bool split_inverse(const second_order& q, const ex& F, const core::context& ctx,
                   const laplace::inverse_options& io, laplace::inverse_result& out) {
    if (!q.undamped_split) return false;
    core::context cp;
    if (!with_condition(ctx, q.positive_condition, cp)) return false;
    GiNaC::exmap at_zero{{q.damping_param, q.damping_zero}};
    laplace::inverse_result zero = laplace::inverse_laplace(GiNaC::normal(F.subs(at_zero)), ctx, io);
    if (!zero.has_result) return false;
    laplace::inverse_result pos = laplace::inverse_laplace(F, cp, io);
    out = laplace::inverse_result{};
    out.input = F;
    out.has_result = false;
    out.exact = zero.exact && pos.exact;
    for (const auto& n : pos.notes) // the count of cases is this split's
        if (n.rfind("the answer depends on the parameters", 0) != 0) out.notes.push_back(n);
    out.cases.push_back({q.zero_condition, q.zero_condition_latex, zero, false});
    if (pos.has_result) {
        out.cases.push_back({q.positive_condition, q.positive_condition_latex, pos, false});
    } else {
        for (auto& c : pos.cases) {
            // "zeta < 1" holds together with the positive damping it was found under
            std::string cond = c.condition, cond_latex = c.condition_latex;
            core::context cc;
            if (!(with_condition(ctx, cond, cc) && decided_sign(q.damping, cc) == 1)) {
                cond = q.positive_condition + " & " + cond;
                cond_latex = q.positive_condition_latex + ",\\ " + cond_latex;
            }
            out.cases.push_back({cond, cond_latex, c.result, c.restricted});
        }
    }
    out.notes.insert(out.notes.begin(),
                     "the answer depends on the parameters: " + std::to_string(out.cases.size()) +
                         " cases, the course's (add " + core::code("--assume") + " to select one)");
    return true;
}

// A condition for reading: "zeta = 0", not the assumption syntax "zeta == 0".
std::string readable_condition(std::string c) {
    for (size_t at; (at = c.find(" == ")) != std::string::npos;) c.replace(at, 4, " = ");
    return c;
}

// The damping class of a second-order system on a case's condition: the discriminant's
// sign there (decided, an equation: 0, or at a sample point of the condition).
std::string case_class(const second_order& q, const std::string& cond, const core::context& ctx) {
    if (cond == q.zero_condition && q.undamped_split) return "undamped";
    core::context cc;
    if (!with_condition(ctx, cond, cc)) return "";
    if (decided_sign(q.a2, cc) == 0) return ""; // wn = 0 there (G = 0 or a pole at 0)
    int sd = decided_sign(q.discriminant, cc);
    if (sd == 2 && cond.find("==") != std::string::npos) sd = 0;
    if (sd == 2) {
        GiNaC::exmap vals;
        if (sample_satisfying(q.discriminant, cc, vals)) {
            ex v = GiNaC::evalf(q.discriminant.subs(vals));
            if (is_a<numeric>(v) && ex_to<numeric>(v).is_real())
                sd = ex_to<numeric>(v).is_zero() ? 0 : ex_to<numeric>(v).is_positive() ? 1 : -1;
        }
    }
    if (sd == 2) return "";
    return sd < 0 ? "underdamped" : sd == 0 ? "critically damped" : "overdamped";
}

// c(t) of the standard second-order system C/R = wn^2/(s^2 + 2 zeta wn s + wn^2) in the
// course's notation for the unit step or impulse, with the names' values.
std::vector<math_line> course_form(const second_order& q, const std::string& cls,
                                   const std::string& input, const core::context& ctx) {
    std::vector<math_line> out;
    if (!q.canonical || q.wn.is_zero() || !GiNaC::normal(q.K - 1).is_zero()) return out;
    if (input != "step" && input != "impulse") return out;
    bool step = input == "step";
    math_line c;
    if (cls == "undamped") {
        if (step)
            c.note("c(t) = 1 - cos(wn t)", "c(t) = 1 - \\cos\\omega_n t");
        else
            c.note("c(t) = wn sin(wn t)", "c(t) = \\omega_n\\sin\\omega_n t");
    } else if (cls == "underdamped") {
        if (step)
            c.note("c(t) = 1 - e^(-sigma t) (cos(wd t) + (sigma/wd) sin(wd t))",
                   "c(t) = 1 - e^{-\\sigma t}\\left(\\cos\\omega_d t + "
                   "\\frac{\\sigma}{\\omega_d}\\sin\\omega_d t\\right)");
        else
            c.note("c(t) = (wn/sqrt(1 - zeta^2)) e^(-sigma t) sin(wd t)",
                   "c(t) = \\frac{\\omega_n}{\\sqrt{1 - \\zeta^2}}\\,e^{-\\sigma t}\\sin\\omega_d t");
    } else if (cls == "critically damped") {
        if (step)
            c.note("c(t) = 1 - e^(-wn t) (1 + wn t)",
                   "c(t) = 1 - e^{-\\omega_n t}\\left(1 + \\omega_n t\\right)");
        else
            c.note("c(t) = wn^2 t e^(-wn t)", "c(t) = \\omega_n^2\\, t\\, e^{-\\omega_n t}");
    } else if (cls == "overdamped") {
        if (step)
            c.note("c(t) = 1 + wn/(2 sqrt(zeta^2 - 1)) (e^(-s1 t)/s1 - e^(-s2 t)/s2)",
                   "c(t) = 1 + \\frac{\\omega_n}{2\\sqrt{\\zeta^2 - 1}}\\left(\\frac{e^{-s_1 "
                   "t}}{s_1} - \\frac{e^{-s_2 t}}{s_2}\\right)");
        else
            c.note("c(t) = wn/(2 sqrt(zeta^2 - 1)) (e^(-s2 t) - e^(-s1 t))",
                   "c(t) = \\frac{\\omega_n}{2\\sqrt{\\zeta^2 - 1}}\\left(e^{-s_2 t} - e^{-s_1 "
                   "t}\\right)");
    } else {
        return out;
    }
    out.push_back(c);
    // the names' values (none for wn and zeta themselves: no "wn = wn")
    bool named = is_a<GiNaC::symbol>(q.wn) && is_a<GiNaC::symbol>(q.zeta);
    auto value = [&](const char* plain, const char* latex, const ex& v) {
        math_line l;
        l.note(plain, latex);
        if (!named) l.eq() << v;
        out.push_back(l);
    };
    if (cls == "underdamped") {
        value("sigma = zeta wn", "\\sigma = \\zeta\\omega_n", q.sigma);
        value("wd = wn sqrt(1 - zeta^2)", "\\omega_d = \\omega_n\\sqrt{1 - \\zeta^2}", q.wd);
    } else if (cls == "overdamped") {
        ex root = core::sqrt_simplified(GiNaC::normal(q.zeta * q.zeta - 1), ctx);
        auto simple = [](const ex& e) {
            ex a = GiNaC::normal(GiNaC::expand(e));
            return core::to_text(a).size() < core::to_text(e).size() ? a : e;
        };
        value("s1 = (zeta + sqrt(zeta^2 - 1)) wn",
              "s_1 = \\left(\\zeta + \\sqrt{\\zeta^2 - 1}\\right)\\omega_n",
              simple((q.zeta + root) * q.wn));
        value("s2 = (zeta - sqrt(zeta^2 - 1)) wn",
              "s_2 = \\left(\\zeta - \\sqrt{\\zeta^2 - 1}\\right)\\omega_n",
              simple((q.zeta - root) * q.wn));
    } else if (!named) {
        value("wn", "\\omega_n", q.wn);
    }
    return out;
}

// The assumption that would let the final value theorem decide: a pole whose real part's
// sign is open, made negative ("T>0" for s = -1/T).
std::vector<std::string> fvt_hints(const std::vector<pole_location>& poles,
                                   const core::context& ctx) {
    std::vector<std::string> out;
    for (const auto& p : poles) {
        if (p.region != 2) continue;
        ex re = GiNaC::normal(p.value.real_part());
        if (decided_sign(re, ctx) != 2) continue;
        std::string c = sign_condition(re, -1, ctx).text;
        if (c.find("==") != std::string::npos) continue;
        c.erase(std::remove(c.begin(), c.end(), ' '), c.end());
        if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    }
    return out;
}

// Each case as the course states it (the identification's condition, its class) with c(t)
// in the course's notation, and the assumption the final value theorem lacks.
void describe_for_course(response_result& r, const core::context& ctx) {
    const second_order& q = r.id.second;
    // each case as the course states it, with c(t) in the course's notation
    for (auto& c : r.cases) {
        c.label = c.condition;
        c.label_latex = c.condition_latex;
        if (r.id.has_second) c.cls = case_class(q, c.condition, ctx);
        c.course_form = course_form(q, c.cls, r.input.name, ctx);
    }
    // the identification's statement of a class, where the cases are the identification's
    // (the transform's extra ones, "K < 1 & K != 0" beside "K < 1 & K == 0", keep their own)
    for (auto& c : r.cases) {
        if (c.cls.empty() || r.cases.size() != q.cases.size()) continue;
        auto same = std::count_if(r.cases.begin(), r.cases.end(),
                                  [&](const response_case& o) { return o.cls == c.cls; });
        if (same != 1) continue;
        for (const auto& k : q.cases)
            if (k.cls == c.cls) {
                c.label = k.condition;
                c.label_latex = k.condition_latex;
            }
    }
    for (auto& c : r.cases) c.label = readable_condition(c.label);
    if (r.has_result && r.id.has_second && !q.cls.empty())
        r.course_form = course_form(q, q.cls, r.input.name, ctx);
    if ((r.has_result && (!r.final_value.applies || !r.final_error.applies)) ||
        std::any_of(r.cases.begin(), r.cases.end(),
                    [](const response_case& c) { return !c.final_value.applies; }))
        r.fvt_hints = fvt_hints(r.poles, ctx);

}

// The derivation: the input, C(s), the inverse transform (per case), e(t), the final value
// theorem, the identification and the dominant poles.
void response_steps(response_result& r, const core::context& ctx) {
    const input_signal& input = r.input;
    core::derivation& d = r.steps;
    {
        core::step& st = d.add("Input", input.standard ? "The test signal and its transform."
                                                       : "The input for " +
                                                             core::math("t >= 0", "t \\ge 0") +
                                                             " and its transform.");
        math_line l;
        l.note("r(t)", "r(t)").eq() << input.r_t;
        st.math.push_back(l);
        math_line m;
        m.note("R(s)", "R(s)").eq() << input.R_s;
        st.math.push_back(m);
    }
    {
        core::step& st = d.add("Output transform",
                               "The output is " + core::math("C(s) = G(s) R(s)", "C(s) = G(s)R(s)") + ".");
        math_line l;
        ex num, den;
        as_written(r.C_shown, num, den);
        l.note("C(s) = G(s) R(s)", "C(s) = G(s)R(s)").eq().frac(num, den);
        if (!r.C_shown.is_equal(r.C_s)) l.eq() << r.C_s;
        st.math.push_back(l);
    }
    if (r.output.has_result) {
        append_steps(d, r.output.steps, "");
    } else {
        for (size_t i = 0; i < r.output.cases.size(); ++i) {
            const auto& c = r.output.cases[i];
            bool paired = i < r.cases.size();
            append_steps(d, c.result.steps,
                         "Case " +
                             core::math(paired ? r.cases[i].label : c.condition,
                                        paired ? r.cases[i].label_latex : c.condition_latex) +
                             ": ");
        }
    }
    {
        core::step& st = d.add(
            "Error", "The error is " + core::math("e(t) = r(t) - c(t)", "e(t) = r(t) - c(t)") +
                         "; its transform is " +
                         core::math("E(s) = R(s) - C(s) = R(s) (1 - G(s))",
                                    "E(s) = R(s) - C(s) = R(s)\\left(1 - G(s)\\right)") +
                         ".");
        math_line l;
        l.note("E(s)", "E(s)").eq() << r.E_s;
        st.math.push_back(l);
        if (r.has_result) {
            math_line m;
            m.note("e(t) = r(t) - c(t)", "e(t) = r(t) - c(t)").eq() << r.e_t;
            st.math.push_back(m);
        } else {
            for (const auto& c : r.cases) {
                math_line m;
                m.note("Case " + c.label + ": e(t)", "\\text{Case } {" + c.label_latex + "}:\\ e(t)")
                        .eq()
                    << c.error;
                st.math.push_back(m);
            }
        }
    }
    {
        core::step& st =
            d.add("Final value theorem",
                  core::math("c(oo) = lim_{s->0} s C(s)", "c(\\infty) = \\lim_{s\\to 0} sC(s)") +
                      " and " +
                      core::math("e(oo) = lim_{s->0} s E(s)", "e(\\infty) = \\lim_{s\\to 0} sE(s)") +
                      " hold only when every pole of " + core::math("s C(s)", "sC(s)") + " (resp. " +
                      core::math("s E(s)", "sE(s)") +
                      ") lies in the open left half-plane; otherwise the limit exists but says "
                      "nothing about the response.");
        if (!r.fvt_hints.empty()) {
            std::string add;
            for (const auto& h : r.fvt_hints) add += (add.empty() ? "" : " ") + core::code("--assume \"" + h + "\"");
            st.text += " Where the assumptions leave the sign of a pole open, " + add +
                       " decides it.";
        }
        if (r.has_result) {
            st.math.push_back(fvt_poles("C", "C", r.output));
            st.math.push_back(fvt_line("c(oo)", "c(\\infty)", r.final_value));
            st.math.push_back(fvt_poles("E", "E", r.error));
            st.math.push_back(fvt_line("e(oo)", "e(\\infty)", r.final_error));
        } else {
            for (const auto& c : r.cases) {
                math_line h;
                h.note("Case " + c.label + ":", "\\text{Case } {" + c.label_latex + "}:");
                st.math.push_back(h);
                st.math.push_back(fvt_line("c(oo)", "c(\\infty)", c.final_value));
                st.math.push_back(fvt_line("e(oo)", "e(\\infty)", c.final_error));
            }
        }
    }
    identification_steps(r.id, ctx, d, r.input.name);
    if (r.dominant.available && !r.dominant.next.empty()) {
        core::step& st =
            d.add("Dominant poles",
                  "The poles nearest the " + core::math("jw", "j\\omega") +
                      " axis decay slowest and dominate the response; when the next poles are at "
                      "least 5 times as far from the axis, the dominant poles alone with the same "
                      "DC gain " + core::math("G(0)", "G(0)") + " approximate " +
                      core::math("G", "G") + ".");
        math_line l;
        l.note("dominant: ", "\\text{dominant: }");
        for (size_t i = 0; i < r.dominant.poles.size(); ++i) {
            if (i) l.note(", ", ",\\ ");
            l << r.dominant.poles[i];
        }
        st.math.push_back(l);
        math_line n;
        n.note("next: ", "\\text{next: }");
        for (size_t i = 0; i < r.dominant.next.size(); ++i) {
            if (i) n.note(", ", ",\\ ");
            n << r.dominant.next[i];
        }
        st.math.push_back(n);
        if (r.dominant.ratio) {
            math_line q;
            q.note("ratio of real parts", "\\text{ratio of real parts}").eq();
            if (r.dominant.has_ratio_exact)
                q << r.dominant.ratio_exact;
            else
                q << numeric(*r.dominant.ratio);
            st.math.push_back(q);
        }
        if (r.dominant.reduced) {
            math_line m;
            m.note("G(s) ~ ", "G(s) \\approx ")
                .frac(r.dominant.reduced_num, r.dominant.reduced_den);
            st.math.push_back(m);
        }
    }
}

} // namespace

response_result analyze_response(const ex& G, const input_signal& input, const core::context& ctx,
                                 const response_options& opt) {
    response_result r;
    r.G = G;
    r.input = input;
    r.tf = core::analyze_tf(G, ctx);
    ex Gn = r.tf.expr;
    r.C_shown = G * input.R_s;
    bool delayed = !r.tf.g.delay.is_zero() || input.R_s.has(GiNaC::exp(GiNaC::wild()));
    if (delayed) {
        r.C_s = Gn * input.R_s;
        r.E_s = input.R_s - r.C_s;
    } else {
        r.C_s = GiNaC::normal(Gn * input.R_s);
        r.E_s = GiNaC::normal(input.R_s * (1 - Gn));
    }
    r.id = identify(r.tf.g, ctx);
    laplace::inverse_options io;
    io.steps = opt.steps;
    io.name = "C";
    io.time_name = "c";
    const second_order& q = r.id.second;
    bool split = !delayed && r.id.has_second && split_inverse(q, r.C_s, ctx, io, r.output);
    if (!split) r.output = laplace::inverse_laplace(r.C_s, ctx, io);
    io.name = "E";
    io.time_name = "e";
    io.steps = false;
    if (!(split && split_inverse(q, r.E_s, ctx, io, r.error)))
        r.error = laplace::inverse_laplace(r.E_s, ctx, io);
    r.exact = r.output.exact && r.error.exact;
    r.parameters = ctx.parameters_in(r.C_s + r.E_s);
    r.has_result = r.output.has_result && r.error.has_result;
    if (r.has_result) {
        r.c_t = r.output.result;
        r.e_t = r.error.result;
        r.final_value = theorem_from(r.output);
        r.final_error = theorem_from(r.error);
    } else {
        // pair the cases of c(t) with those of e(t) (the same questions are asked of the
        // same denominators, so the conditions agree); e = r - c where they do not
        auto add = [&](const std::string& cond, const std::string& cond_latex,
                       const laplace::inverse_result& c, const laplace::inverse_result* e) {
            response_case rc;
            rc.condition = cond;
            rc.condition_latex = cond_latex;
            rc.output = c.result;
            rc.final_value = c.final_value;
            rc.output_inverse = &c;
            if (e) {
                rc.error = e->result;
                rc.final_error = e->final_value;
            } else {
                rc.error = input.r_t - c.result;
                rc.final_error.applies = false;
                rc.final_error.note = "not paired with a case of E(s)";
            }
            r.cases.push_back(rc);
        };
        if (!r.output.has_result) {
            for (const auto& oc : r.output.cases) {
                const laplace::inverse_result* e = nullptr;
                if (r.error.has_result)
                    e = &r.error;
                else if (const auto* ec = find_case(r.error, oc.condition))
                    e = &ec->result;
                add(oc.condition, oc.condition_latex, oc.result, e);
            }
        } else {
            for (const auto& ec : r.error.cases)
                add(ec.condition, ec.condition_latex, r.output, &ec.result);
        }
    }
    if (!r.has_result && !r.cases.empty()) {
        // a final value the cases agree on is the answer whatever the case
        auto common = [&](laplace::theorem_value response_case::*field,
                          laplace::theorem_value& out) {
            for (const auto& c : r.cases)
                if (!(c.*field).applies) return;
            ex v = (r.cases.front().*field).value;
            for (const auto& c : r.cases)
                if (!GiNaC::normal((c.*field).value - v).is_zero()) return;
            out.applies = true;
            out.value = v;
        };
        common(&response_case::final_value, r.final_value);
        common(&response_case::final_error, r.final_error);
        if (r.final_value.applies || r.final_error.applies)
            r.notes.push_back("the final value(s) given are the same in every case");
    }
    r.notes.insert(r.notes.end(), r.tf.notes.begin(), r.tf.notes.end());
    for (const auto& n : r.output.notes) r.notes.push_back(n);
    r.poles = locate_poles(r.tf.poles, ctx);
    r.dominant = dominant_poles(r.tf, r.poles, ctx);
    r.notes.insert(r.notes.end(), r.id.notes.begin(), r.id.notes.end());
    describe_for_course(r, ctx);
    if (opt.steps) response_steps(r, ctx);
    return r;
}

compiled_response compile_response(const response_result& r) {
    if (!r.has_result)
        throw unsupported_error("the response is split into parameter cases; add assumptions "
                                "(--assume) that select one before sampling");
    if (!r.parameters.empty()) {
        std::string names;
        for (const auto& p : r.parameters) names += (names.empty() ? "" : ", ") + core::to_text(p);
        throw unsupported_error("sampling needs numbers: the response depends on " + names +
                                " (put the values into G)");
    }
    compiled_response m;
    m.output = laplace::compile_modes(r.output);
    m.error = laplace::compile_modes(r.error);
    m.c = mode_sum(m.output);
    m.e = mode_sum(m.error);
    auto fv = [](const laplace::theorem_value& v, bool& has, double& x) {
        if (!v.applies) return;
        ex f = GiNaC::evalf(v.value);
        if (!is_a<numeric>(f) || !ex_to<numeric>(f).is_real()) return;
        has = true;
        x = ex_to<numeric>(f).to_double();
    };
    fv(r.final_value, m.has_final_value, m.final_value);
    fv(r.final_error, m.has_final_error, m.final_error);
    return m;
}

void sample_block(const compiled_response& m, std::size_t first, std::size_t count, double dt,
                  sampled_response& s) {
    s.t.resize(count);
    s.c.resize(count);
    s.e.resize(count);
    for (std::size_t i = 0; i < count; ++i) s.t[i] = dt * static_cast<double>(first + i);
    double t0 = dt * static_cast<double>(first);
    m.c.sample(t0, dt, count, s.c.data());
    m.e.sample(t0, dt, count, s.e.data());
}

sampled_response sample_response(const compiled_response& m, std::size_t n, double tmax) {
    if (n == 0) return {};
    double dt = n > 1 ? tmax / static_cast<double>(n - 1) : 0;
    sampled_response s;
    sample_block(m, 0, n, dt, s);
    return s;
}

double default_tmax(const response_result& r) {
    double slow = 0;
    bool any = false;
    for (const auto& p : r.poles) {
        if (!p.numeric) return 10;
        double re = std::abs(p.approx.real());
        double mag = std::abs(p.approx);
        double rate = p.region == -1 ? re : (mag > 0 ? mag : 1);
        if (!any || rate < slow) slow = rate;
        any = true;
    }
    if (!any || !(slow > 0)) return 10;
    double T = 8 / slow;
    if (!r.tf.g.delay.is_zero()) {
        ex d = GiNaC::evalf(r.tf.g.delay);
        if (is_a<numeric>(d)) T += ex_to<numeric>(d).to_double();
    }
    return T;
}

core::verification verify_response(const response_result& r, const core::context& ctx) {
    core::verification v;
    v.done = true;
    v.what = "c(t) and e(t) transformed back by the rules against C(s) and E(s) at 4 complex "
             "points, and c + e = r at 3 times (40 digits)";
    const ex &s = ctx.s(), &t = ctx.t();
    struct item {
        ex c, e;
        std::string condition;
    };
    std::vector<item> items;
    if (r.has_result)
        items.push_back({r.c_t, r.e_t, ""});
    else
        for (size_t i = 0; i < r.cases.size(); ++i) {
            if (r.output.cases.size() > i && r.output.cases[i].restricted) continue;
            items.push_back({r.cases[i].output, r.cases[i].error, r.cases[i].condition});
        }
    int skipped = 0;
    core::digits_guard digits(40);
    auto rel = [](const ex& a, const ex& b) {
        ex x = GiNaC::evalf(a), y = GiNaC::evalf(b);
        if (!is_a<numeric>(x) || !is_a<numeric>(y)) return 1.0;
        std::complex<double> p = core::to_complex(ex_to<numeric>(x)),
                             q = core::to_complex(ex_to<numeric>(y));
        return std::abs(p - q) / std::max(1.0, std::abs(q));
    };
    try {
        for (const auto& it : items) {
            core::context cc;
            GiNaC::exmap vals;
            if (!with_condition(ctx, it.condition, cc) ||
                !sample_satisfying(r.C_s + r.E_s + it.c + it.e, cc, vals)) {
                ++skipped;
                continue;
            }
            for (int which = 0; which < 2; ++which) {
                ex f = which == 0 ? it.c : it.e, F = which == 0 ? r.C_s : r.E_s;
                laplace::forward_result fr =
                    laplace::laplace_transform(f, ctx, laplace::builtin_rules(), false);
                if (!fr.has_result) {
                    v.passed = false;
                    continue;
                }
                for (int k = 0; k < 4; ++k) {
                    GiNaC::exmap m = vals;
                    m[s] = numeric(9 + 4 * k, 10) + GiNaC::I * numeric(3 + 5 * k, 10);
                    double e = rel(fr.result.subs(m), F.subs(m));
                    v.max_error = std::max(v.max_error, e);
                    if (!(e <= 1e-12)) v.passed = false;
                }
            }
            // c + e = r away from t = 0 (impulses are at t = 0 or at a delay)
            for (double tv : {0.37, 1.3, 2.9}) {
                GiNaC::exmap m = vals;
                m[t] = numeric(tv);
                ex sum = (it.c + it.e).subs(m), want = r.input.r_t.subs(m);
                auto drop = [](const ex& e) {
                    return e.subs(GiNaC::lst{GiNaC::DiracDelta(GiNaC::wild(0), GiNaC::wild(1))},
                                  GiNaC::lst{0});
                };
                double e = rel(drop(sum), drop(want));
                v.max_error = std::max(v.max_error, e);
                if (!(e <= 1e-12)) v.passed = false;
            }
        }
    } catch (const unsupported_error& ex_) { // no transform of the answer: not verified
        v.passed = false;
        v.what += std::string(" (failed: ") + ex_.what() + ")";
    } catch (const std::domain_error& ex_) { // a sample value undefined
        v.passed = false;
        v.what += std::string(" (failed: ") + ex_.what() + ")";
    }
    if (skipped) v.what += "; " + std::to_string(skipped) + " case(s) without a sample point";
    return v;
}

} // namespace sdomain::response
