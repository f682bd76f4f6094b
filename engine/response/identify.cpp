#include "response/identify.h"

#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/radicals.h"
#include "response/decide.h"

namespace sdomain::response {

using core::math_line;
using GiNaC::ex;
using GiNaC::is_a;

namespace {

// The shorter printed form of two equal expressions.
ex shorter(const ex& a, const ex& b) {
    return core::to_text(b).size() < core::to_text(a).size() ? b : a;
}

ex tidy(const ex& e) {
    ex n = GiNaC::normal(e);
    return shorter(e, n);
}

std::string sub(const ex& e) {
    return substituted(e);
}
std::string sub_latex(const ex& e) {
    return substituted_latex(e);
}

std::string class_of_discriminant(int sd) {
    return sd < 0 ? "underdamped" : sd == 0 ? "critically damped" : "overdamped";
}

// The class condition on the discriminant: solved for a parameter where it is linear
// ("zeta < 1"), else the course's a1^2 - 4 a0 a2 unexpanded, so (F + Kd)^2 stays a square
// ("(F + Kd)^2 - 4*J*Kp < 0", the critical case "== 0" in the same form).
condition_text discriminant_condition(const second_order& q, const ex& dn, int sg,
                                      const core::context& ctx) {
    condition_text c = sign_condition(dn, sg, ctx);
    bool flip = false;
    ex E = GiNaC::expand(open_factor(dn, ctx, flip));
    auto solved_for_parameter = [&] {
        for (const auto& p : ctx.parameters_in(E))
            if (E.is_polynomial(p) && E.degree(p) == 1 && is_a<GiNaC::numeric>(E.coeff(p, 1)))
                return true;
        return false;
    };
    if (E.is_zero() || solved_for_parameter()) return c;
    ex D = GiNaC::pow(q.a1, 2) - 4 * q.a0 * q.a2;
    ex ratio = GiNaC::normal(E / GiNaC::expand(D));
    if (!is_a<GiNaC::numeric>(ratio) || ratio.is_zero()) return c;
    int rel = sg * (flip ? -1 : 1) * (GiNaC::ex_to<GiNaC::numeric>(ratio).is_negative() ? -1 : 1);
    const char* r = rel < 0 ? " < " : rel > 0 ? " > " : " == ";
    const char* rl = rel < 0 ? " < " : rel > 0 ? " > " : " = ";
    return {core::to_text(D) + r + "0", core::to_latex(D) + rl + "0"};
}

// Is the damping known to be >= 0 (a negative one contradicts the assumptions)?
bool nonnegative(const ex& damping, const core::context& ctx) {
    condition_text neg = sign_condition(damping, -1, ctx);
    core::context cc;
    return !with_condition(ctx, neg.text, cc);
}

// "zeta > 0" and "zeta < 1" as the chain "0 < zeta < 1"; other pairs joined.
class_case joined(const second_order& q, const condition_text& c, const std::string& cls,
                  const ex& damping, const core::context& ctx) {
    core::context cc; // "zeta == 1", "zeta > 1" imply positive damping: no "zeta > 0 & "
    if (with_condition(ctx, c.text, cc) && decided_sign(damping, cc) == 1) return {c.text, c.latex, cls};
    std::string p = core::to_text(q.damping_param) + " < ";
    if (c.text.compare(0, p.size(), p) == 0)
        return {core::to_text(q.damping_zero) + " < " + c.text,
                core::to_latex(q.damping_zero) + " < " + c.latex, cls};
    return {q.positive_condition + " & " + c.text, q.positive_condition_latex + ",\\ " + c.latex,
            cls};
}

// The course's four cases when the damping is open but >= 0: zeta = 0 apart, then the
// discriminant's sign under positive damping. False when the damping is not of that kind.
bool split_undamped(second_order& q, const ex& damping, const ex& dn, const core::context& ctx) {
    ex p, v;
    if (!nonnegative(damping, ctx) || !linear_root(damping, ctx, p, v)) return false;
    condition_text zero = sign_condition(damping, 0, ctx), pos = sign_condition(damping, 1, ctx);
    core::context cp;
    if (!with_condition(ctx, pos.text, cp)) return false;
    q.undamped_split = true;
    q.damping_param = p;
    q.damping_zero = v;
    q.zero_condition = zero.text;
    q.zero_condition_latex = zero.latex;
    q.positive_condition = pos.text;
    q.positive_condition_latex = pos.latex;
    q.cases.push_back({zero.text, zero.latex, "undamped"});
    int sd = decided_sign(dn, cp);
    if (sd != 2) {
        q.cases.push_back({pos.text, pos.latex, class_of_discriminant(sd)});
        return true;
    }
    for (int sg : {-1, 0, 1}) {
        condition_text c = discriminant_condition(q, dn, sg, cp);
        core::context cc; // "zeta > 1" under 0 <= zeta <= 1: no such case
        if (!with_condition(cp, c.text, cc)) continue;
        q.cases.push_back(joined(q, c, class_of_discriminant(sg), damping, ctx));
    }
    return true;
}

} // namespace

// The course's first peak of the impulse response: c(t) = K wn/sqrt(1 - zeta^2)
// e^(-zeta wn t) sin(wd t) has c'(t0) = 0 at tan(wd t0) = sqrt(1 - zeta^2)/zeta, i.e.
// wd t0 = acos(zeta), where sin(wd t0) = sqrt(1 - zeta^2).
void impulse_peak(second_order& q, const core::context& ctx) {
    ex phi = GiNaC::acos(q.zeta);
    q.impulse_t0 = tidy(phi / q.wd);
    q.impulse_peak = tidy(q.K * q.wn * GiNaC::exp(-q.zeta * phi / core::sqrt_simplified(tidy(1 - q.zeta * q.zeta), ctx)));
    q.has_impulse_peak = true;
}

identification identify(const core::rational_function& g, const core::context& ctx) {
    identification id;
    const core::poly &num = g.num, &den = g.den;
    id.order = den.degree();
    if (num.is_zero()) return id;
    if (num.degree() > den.degree()) {
        id.notes.push_back("G(s) is improper: no first- or second-order form");
        return id;
    }
    if (id.order == 1) {
        first_order& f = id.first;
        ex a1 = den.coeff(1), a0 = den.coeff(0);
        if (a0.is_zero()) {
            id.notes.push_back("a pole at s = 0 (an integrator): no time constant");
            return id;
        }
        id.has_first = true;
        f.T = tidy(a1 / a0);
        f.K = tidy(num.coeff(0) / a0);
        f.canonical = num.degree() == 0;
        f.c0 = f.canonical ? ex(0) : tidy(num.coeff(1) / a1);
        f.cT = tidy(f.K - (f.K - f.c0) * GiNaC::exp(ex(-1)));
        f.slope = tidy((f.K - f.c0) / f.T);
        f.half_life = f.T * GiNaC::log(ex(2));
        f.impulse_c0 = tidy(f.K / f.T);
        f.stable = decided_sign(f.T, ctx) == 1;
        return id;
    }
    if (id.order != 2) return id;
    second_order& q = id.second;
    id.has_second = true;
    q.a0 = den.coeff(2);
    q.a1 = den.coeff(1);
    q.a2 = den.coeff(0);
    q.canonical = num.degree() == 0;
    if (!q.a2.is_zero()) q.K = tidy(num.coeff(0) / q.a2);
    if (num.degree() == 1) q.zeros.push_back(tidy(-num.coeff(0) / num.coeff(1)));
    ex r1 = tidy(q.a1 / q.a0), r0 = tidy(q.a2 / q.a0);
    q.damping = r1;
    q.discriminant = tidy(q.a1 * q.a1 - 4 * q.a0 * q.a2);
    int s0 = decided_sign(r0, ctx), s1 = decided_sign(r1, ctx);
    q.damping_sign = s1;
    if (s0 == 0 || s0 == -1) {
        q.cls = "unstable";
        id.notes.push_back(s0 == 0 ? "a pole at s = 0: no natural frequency"
                                   : core::math("a2/a0 < 0", "a_2/a_0 < 0") +
                                         ": a real pole in the right half-plane (no natural "
                                         "frequency)");
        return id;
    }
    q.wn = core::sqrt_simplified(r0, ctx);
    if (core::has_symbol(r0)) q.wn = shorter(q.wn, GiNaC::sqrt(r0)); // sqrt(K/J)
    q.zeta = shorter(tidy(r1 / (2 * core::sqrt_simplified(r0, ctx))),
                     tidy(q.a1 / (2 * core::sqrt_simplified(tidy(q.a0 * q.a2), ctx))));
    q.sigma = tidy(r1 / 2);
    if (s0 == 2)
        id.notes.push_back(core::math("wn = sqrt(a2/a0)", "\\omega_n = \\sqrt{a_2/a_0}") +
                           " needs " + core::math("a2/a0 > 0", "a_2/a_0 > 0") + ": " +
                           core::math(core::to_text(r0) + " > 0", core::to_latex(r0) + " > 0") +
                           " is taken");
    ex dn = tidy(r1 * r1 - 4 * r0); // the discriminant over a2^2
    int sd = decided_sign(dn, ctx);
    if (s1 == -1) {
        q.cls = "unstable";
        id.notes.push_back("negative damping (" + core::math("zeta < 0", "\\zeta < 0") +
                           "): the response grows");
    } else if (s1 == 0) {
        q.cls = "undamped";
    } else if (s1 == 2 && split_undamped(q, r1, dn, ctx)) {
        // the course's four cases: zeta = 0 and the three of positive damping
    } else if (sd != 2) {
        q.cls = class_of_discriminant(sd);
    } else {
        for (int sg : {-1, 0, 1}) {
            condition_text c = discriminant_condition(q, dn, sg, ctx);
            q.cases.push_back({c.text, c.latex, class_of_discriminant(sg)});
        }
        if (s1 == 2)
            id.notes.push_back("the class assumes positive damping " +
                               core::math(core::to_text(r1) + " > 0", core::to_latex(r1) + " > 0"));
    }
    if (q.cls == "underdamped" || q.cls == "undamped" || q.cls.empty()) {
        ex w1 = q.wn * core::sqrt_simplified(tidy(1 - q.zeta * q.zeta), ctx);
        ex w2 = core::sqrt_simplified(tidy(r0 - r1 * r1 / 4), ctx);
        q.wd = shorter(w1, w2);
        q.has_wd = true;
    }
    if (q.cls == "underdamped" && q.canonical) impulse_peak(q, ctx);
    return id;
}

namespace {

// The first-order facts of the input: the step's c(T) and initial slope, the ramp's lag T,
// the impulse's c(0+) (its peak). Other inputs get the time constant and the gain only.
void first_order_steps(const first_order& f, const std::string& input, core::derivation& d) {
    using core::math;
    core::step& st = d.add(
        "First-order system",
        "Compare with " + math("C(s)/R(s) = K/(T s + 1)", "C(s)/R(s) = \\frac{K}{Ts + 1}") +
            ": the time constant " + math("T", "T") +
            " is the denominator's s coefficient over its constant.");
    if (core::to_text(f.T) != "T") { // no "T = T"
        math_line l;
        l.note("T", "T").eq() << f.T;
        st.math.push_back(l);
    }
    math_line k;
    k.note("K = C(0)/R(0)", "K = G(0)").eq() << f.K;
    st.math.push_back(k);
    if (input == "step") {
        st.text += " The unit-step response reaches 63.2% of its change at " +
                   math("t = T", "t = T") + ", starts with slope " +
                   math("(K - c(0+))/T", "(K - c(0^+))/T") + ", and its transient halves every " +
                   math("T ln 2", "T\\ln 2") + ".";
        if (f.canonical) {
            math_line c;
            c.note("c(t) = K (1 - e^(-t/T)),  c(T) = K (1 - e^-1)",
                   "c(t) = K\\left(1 - e^{-t/T}\\right),\\quad c(T) = K\\left(1 - e^{-1}\\right)")
                    .eq()
                << f.cT;
            st.math.push_back(c);
        } else {
            math_line c;
            c.note("c(0+)", "c(0^+)").eq() << f.c0;
            st.math.push_back(c);
            math_line c2;
            c2.note("c(T) = K - (K - c(0+)) e^-1", "c(T) = K - \\left(K - c(0^+)\\right)e^{-1}")
                    .eq()
                << f.cT;
            st.math.push_back(c2);
        }
        math_line s;
        s.note("dc/dt(0+) = (K - c(0+))/T", "\\dot c(0^+) = \\frac{K - c(0^+)}{T}").eq()
            << f.slope;
        st.math.push_back(s);
        math_line h;
        h.note("half-life = T ln 2", "t_{1/2} = T \\ln 2").eq() << f.half_life;
        st.math.push_back(h);
    } else if (input == "ramp" && f.canonical) {
        st.text += " The unit-ramp response " +
                   math("c(t) = K (t - T + T e^(-t/T))",
                        "c(t) = K\\left(t - T + Te^{-t/T}\\right)") +
                   " follows the ramp " + math("K (t - T)", "K(t - T)") +
                   " once the transient has gone: with " + math("K = 1", "K = 1") +
                   " it lags the input by " + math("T", "T") + ", the steady-state error " +
                   math("e(oo) = T", "e(\\infty) = T") + ".";
        math_line lag;
        lag.note("steady-state lag", "\\text{steady-state lag}").eq() << f.T;
        st.math.push_back(lag);
    } else if (input == "impulse" && f.canonical) {
        st.text += " The unit-impulse response " +
                   math("c(t) = (K/T) e^(-t/T)", "c(t) = \\frac{K}{T}e^{-t/T}") +
                   " jumps to its peak " + math("c(0+) = K/T", "c(0^+) = K/T") +
                   " at once and decays with the time constant " + math("T", "T") + ".";
        math_line c;
        c.note("c(0+) = K/T", "c(0^+) = \\frac{K}{T}").eq() << f.impulse_c0;
        st.math.push_back(c);
    }
}

// A product of substituted values in LaTeX: 2\cdot 1\cdot 2 (never "2 1 2").
std::string cdot(std::initializer_list<std::string> factors) {
    std::string out;
    for (const auto& f : factors) out += (out.empty() ? "" : "\\cdot ") + f;
    return out;
}

void standard_form_step(const second_order& q, const core::context& ctx, core::derivation& d) {
    using core::math;
    core::step& st = d.add(
        "Compare with the standard form",
        "Write the denominator as " +
            math("a0 s^2 + a1 s + a2", "a_0 s^2 + a_1 s + a_2") + ", divide it by " +
            math("a0", "a_0") + " and match it with " +
            math("s^2 + 2 zeta wn s + wn^2", "s^2 + 2\\zeta\\omega_n s + \\omega_n^2") + " (as " +
            math("K/J = wn^2", "K/J = \\omega_n^2") + " and " +
            math("F/J = 2 zeta wn", "F/J = 2\\zeta\\omega_n") + " for " +
            math("K/(J s^2 + F s + K)", "\\frac{K}{Js^2 + Fs + K}") + ").");
    math_line den;
    const ex& s = ctx.s();
    den.note("D(s) = a0 s^2 + a1 s + a2", "D(s) = a_0 s^2 + a_1 s + a_2").eq()
        << q.a0 * GiNaC::pow(s, 2) + q.a1 * s + q.a2;
    st.math.push_back(den);
    ex r0 = GiNaC::normal(q.a2 / q.a0);
    {
        math_line l;
        l.note("wn^2 = a2/a0", "\\omega_n^2 = \\frac{a_2}{a_0}").eq();
        l.frac(q.a2, q.a0);
        if (core::to_text(r0) != core::fraction_text(q.a2, q.a0)) l.eq() << r0;
        st.math.push_back(l);
    }
    if (q.wn.is_zero()) return;
    // no "wn = sqrt(wn^2) = wn" or "wn = sqrt(K/J) = sqrt(K/J)"
    if (!is_a<GiNaC::symbol>(q.wn)) {
        math_line l;
        l.note("wn", "\\omega_n");
        if (core::to_text(q.wn) != "sqrt(" + core::to_text(r0) + ")")
            l.note(" = sqrt(" + core::to_text(r0) + ")", " = \\sqrt{" + core::to_latex(r0) + "}");
        l.eq() << q.wn;
        st.math.push_back(l);
    }
    {
        math_line l;
        l.note("2 zeta wn = a1/a0", "2\\zeta\\omega_n = \\frac{a_1}{a_0}").eq();
        l.frac(q.a1, q.a0);
        st.math.push_back(l);
    }
    {
        math_line l;
        l.note("zeta = a1/(2 a0 wn) = " + sub(q.a1) + "/(2*" + sub(q.a0) + "*" + sub(q.wn) + ")",
               "\\zeta = \\frac{a_1}{2 a_0 \\omega_n} = \\frac{" + core::to_latex(q.a1) + "}{" +
                   cdot({"2", sub_latex(q.a0), sub_latex(q.wn)}) + "}")
                .eq()
            << q.zeta;
        st.math.push_back(l);
    }
}

void poles_step(const second_order& q, core::derivation& d) {
    using core::math;
    std::string wd_words = q.cls == "underdamped" || q.cls == "undamped"
                               ? ""
                               : " (real when the system is underdamped)";
    core::step& p = d.add(
        "The poles",
        "The poles are " + math("s = -sigma ± j wd", "s = -\\sigma \\pm j\\omega_d") + ": " +
            math("sigma = zeta wn", "\\sigma = \\zeta\\omega_n") + " is the decay rate, " +
            math("wd = wn sqrt(1 - zeta^2)", "\\omega_d = \\omega_n\\sqrt{1 - \\zeta^2}") +
            " the damped natural frequency" + wd_words + ".");
    // G written in wn and zeta themselves: the definitions without "= zeta*wn = wn*zeta"
    bool named = is_a<GiNaC::symbol>(q.wn) && is_a<GiNaC::symbol>(q.zeta);
    {
        math_line l;
        if (named)
            l.note("sigma = zeta wn", "\\sigma = \\zeta\\omega_n");
        else
            l.note("sigma = zeta wn = " + sub(q.zeta) + "*" + sub(q.wn),
                   "\\sigma = \\zeta\\omega_n = " + cdot({sub_latex(q.zeta), sub_latex(q.wn)}))
                    .eq()
                << q.sigma;
        p.math.push_back(l);
    }
    if (!q.has_wd) return;
    math_line l;
    if (named)
        l.note("wd = wn sqrt(1 - zeta^2)", "\\omega_d = \\omega_n\\sqrt{1 - \\zeta^2}");
    else
        l.note("wd = wn sqrt(1 - zeta^2) = " + sub(q.wn) + "*sqrt(1 - " + sub(q.zeta) + "^2)",
               "\\omega_d = \\omega_n\\sqrt{1 - \\zeta^2} = " + sub_latex(q.wn) + "\\sqrt{1 - " +
                   sub_latex(q.zeta) + "^2}")
                .eq()
            << q.wd;
    p.math.push_back(l);
    if (!named) {
        // and back: the poles give wn and zeta (|s| and the cosine of the angle to -real axis)
        math_line b;
        b.note("wn = |s| = sqrt(sigma^2 + wd^2) = sqrt(" + sub(q.sigma) + "^2 + " + sub(q.wd) +
                   "^2)",
               "\\omega_n = |s| = \\sqrt{\\sigma^2 + \\omega_d^2} = \\sqrt{" + sub_latex(q.sigma) +
                   "^2 + " + sub_latex(q.wd) + "^2}")
                .eq()
            << q.wn;
        b.note(",  zeta = sigma/wn = cos(theta)",
               ",\\quad \\zeta = \\sigma/\\omega_n = \\cos\\theta")
                .eq()
            << q.zeta;
        p.math.push_back(b);
    }
    math_line r;
    r.note("s = -sigma ± j wd", "s = -\\sigma \\pm j\\omega_d").eq() << -q.sigma;
    r.note(" ± j ", " \\pm j\\,") << q.wd;
    p.math.push_back(r);
}

void damping_step(const second_order& q, core::derivation& d) {
    using core::math;
    core::step& c = d.add(
        "Damping",
        math("zeta = 0", "\\zeta = 0") + ": undamped (poles on the imaginary axis); " +
            math("0 < zeta < 1", "0 < \\zeta < 1") + ": underdamped (complex poles); " +
            math("zeta = 1", "\\zeta = 1") + ": critically damped (equal real poles); " +
            math("zeta > 1", "\\zeta > 1") + ": overdamped (two real poles). The sign of " +
            math("a1^2 - 4 a0 a2", "a_1^2 - 4a_0a_2") + " decides it.");
    math_line l;
    l.note("a1^2 - 4 a0 a2", "a_1^2 - 4a_0a_2").eq() << q.discriminant;
    c.math.push_back(l);
    if (!q.cls.empty()) {
        math_line k;
        k.note("class: " + q.cls, "\\text{" + q.cls + "}");
        c.math.push_back(k);
    } else {
        for (const auto& cc : q.cases) {
            math_line k;
            std::string cond = cc.condition; // "zeta = 0" for reading, not "zeta == 0"
            for (size_t at; (at = cond.find(" == ")) != std::string::npos;) cond.replace(at, 4, " = ");
            k.note(cond + ": " + cc.cls, cc.condition_latex + ":\\ \\text{" + cc.cls + "}");
            c.math.push_back(k);
        }
    }
}

} // namespace

void identification_steps(const identification& id, const core::context& ctx, core::derivation& d,
                          const std::string& input) {
    if (id.has_first) {
        first_order_steps(id.first, input, d);
        return;
    }
    if (!id.has_second) return;
    const second_order& q = id.second;
    standard_form_step(q, ctx, d);
    if (q.wn.is_zero()) return;
    poles_step(q, d);
    damping_step(q, d);
}

} // namespace sdomain::response
