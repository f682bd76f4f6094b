#include "response/identify.h"

#include "core/expr_util.h"
#include "core/print.h"
#include "core/radicals.h"
#include "response/decide.h"

namespace sdomain::response {

using core::math_line;
using GiNaC::ex;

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

} // namespace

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
        f.stable = decided_sign(f.T, ctx) == 1;
        return id;
    }
    if (id.order != 2) return id;
    second_order& q = id.second;
    id.has_second = true;
    q.a2 = den.coeff(2);
    q.a1 = den.coeff(1);
    q.a0 = den.coeff(0);
    q.canonical = num.degree() == 0;
    if (!q.a0.is_zero()) q.K = tidy(num.coeff(0) / q.a0);
    if (num.degree() == 1) q.zeros.push_back(tidy(-num.coeff(0) / num.coeff(1)));
    ex r1 = tidy(q.a1 / q.a2), r0 = tidy(q.a0 / q.a2);
    q.discriminant = tidy(q.a1 * q.a1 - 4 * q.a0 * q.a2);
    int s0 = decided_sign(r0, ctx), s1 = decided_sign(r1, ctx);
    if (s0 == 0 || s0 == -1) {
        q.cls = "unstable";
        id.notes.push_back(s0 == 0 ? "a pole at s = 0: no natural frequency"
                                   : "a0/a2 < 0: a real pole in the right half-plane (no "
                                     "natural frequency)");
        return id;
    }
    q.wn = core::sqrt_simplified(r0, ctx);
    if (core::has_symbol(r0)) q.wn = shorter(q.wn, GiNaC::sqrt(r0)); // sqrt(K/J)
    q.zeta = shorter(tidy(r1 / (2 * core::sqrt_simplified(r0, ctx))),
                     tidy(q.a1 / (2 * core::sqrt_simplified(tidy(q.a0 * q.a2), ctx))));
    q.sigma = tidy(r1 / 2);
    if (s0 == 2)
        id.notes.push_back("wn = sqrt(a0/a2) needs a0/a2 > 0: " + core::to_text(r0) +
                           " > 0 is taken");
    ex dn = tidy(r1 * r1 - 4 * r0); // the discriminant over a2^2
    int sd = decided_sign(dn, ctx);
    if (s1 == -1) {
        q.cls = "unstable";
        id.notes.push_back("negative damping (zeta < 0): the response grows");
    } else if (s1 == 0) {
        q.cls = "undamped";
    } else if (sd != 2) {
        q.cls = class_of_discriminant(sd);
    } else {
        for (int sg : {-1, 0, 1}) {
            condition_text c = sign_condition(dn, sg, ctx);
            q.cases.push_back({c.text, c.latex, class_of_discriminant(sg)});
        }
        if (s1 == 2)
            id.notes.push_back("the class assumes positive damping " + core::to_text(r1) + " > 0");
    }
    if (q.cls == "underdamped" || q.cls == "undamped" || q.cls.empty()) {
        ex w1 = q.wn * core::sqrt_simplified(tidy(1 - q.zeta * q.zeta), ctx);
        ex w2 = core::sqrt_simplified(tidy(r0 - r1 * r1 / 4), ctx);
        q.wd = shorter(w1, w2);
        q.has_wd = true;
    }
    return id;
}

void identification_steps(const identification& id, const core::context& ctx, core::derivation& d) {
    if (id.has_first) {
        const first_order& f = id.first;
        core::step& st = d.add(
            "First-order system",
            "Compare with C(s)/R(s) = K/(T s + 1): the time constant T is the denominator's s "
            "coefficient over its constant. The unit-step response reaches 63.2% of its change "
            "at t = T, starts with slope (K - c(0+))/T, and its transient halves every T ln 2.");
        math_line l;
        l.note("T", "T").eq() << f.T;
        st.math.push_back(l);
        math_line k;
        k.note("K = C(0)/R(0)", "K = G(0)").eq() << f.K;
        st.math.push_back(k);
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
        s.note("dc/dt(0+) = (K - c(0+))/T", "\\dot c(0^+) = \\frac{K - c(0^+)}{T}").eq() << f.slope;
        st.math.push_back(s);
        math_line h;
        h.note("half-life = T ln 2", "t_{1/2} = T \\ln 2").eq() << f.half_life;
        st.math.push_back(h);
        return;
    }
    if (!id.has_second) return;
    const second_order& q = id.second;
    core::step& st =
        d.add("Compare with the standard form",
              "Divide the denominator by its s^2 coefficient and match it with s^2 + 2 zeta wn s "
              "+ wn^2 (as K/J = wn^2 and F/J = 2 zeta wn for K/(J s^2 + F s + K)).");
    math_line den;
    const ex& s = ctx.s();
    den.note("D(s)", "D(s)").eq() << q.a2 * GiNaC::pow(s, 2) + q.a1 * s + q.a0;
    st.math.push_back(den);
    {
        math_line l;
        l.note("wn^2 = a0/a2", "\\omega_n^2 = \\frac{a_0}{a_2}").eq();
        l.frac(q.a0, q.a2);
        ex r0 = GiNaC::normal(q.a0 / q.a2);
        if (core::to_text(r0) != core::fraction_text(q.a0, q.a2)) l.eq() << r0;
        st.math.push_back(l);
    }
    if (q.wn.is_zero()) return;
    ex r0 = GiNaC::normal(q.a0 / q.a2);
    {
        math_line l;
        l.note("wn = sqrt(" + core::to_text(r0) + ")",
               "\\omega_n = \\sqrt{" + core::to_latex(r0) + "}")
                .eq()
            << q.wn;
        st.math.push_back(l);
    }
    {
        math_line l;
        l.note("2 zeta wn = a1/a2", "2\\zeta\\omega_n = \\frac{a_1}{a_2}").eq();
        l.frac(q.a1, q.a2);
        st.math.push_back(l);
    }
    {
        math_line l;
        l.note("zeta = a1/(2 a2 wn) = " + sub(q.a1) + "/(2*" + sub(q.a2) + "*" + sub(q.wn) + ")",
               "\\zeta = \\frac{a_1}{2 a_2 \\omega_n} = \\frac{" + core::to_latex(q.a1) + "}{2 " +
                   sub_latex(q.a2) + " " + sub_latex(q.wn) + "}")
                .eq()
            << q.zeta;
        st.math.push_back(l);
    }
    core::step& p =
        d.add("The poles", "The poles are s = -sigma ± j wd: sigma = zeta wn is the decay rate, "
                           "wd = wn sqrt(1 - zeta^2) the damped natural frequency.");
    {
        math_line l;
        l.note("sigma = zeta wn = " + sub(q.zeta) + "*" + sub(q.wn),
               "\\sigma = \\zeta\\omega_n = " + sub_latex(q.zeta) + " " + sub_latex(q.wn))
                .eq()
            << q.sigma;
        p.math.push_back(l);
    }
    if (q.has_wd) {
        math_line l;
        l.note("wd = wn sqrt(1 - zeta^2) = " + sub(q.wn) + "*sqrt(1 - " + sub(q.zeta) + "^2)",
               "\\omega_d = \\omega_n\\sqrt{1 - \\zeta^2} = " + sub_latex(q.wn) + "\\sqrt{1 - " +
                   sub_latex(q.zeta) + "^2}")
                .eq()
            << q.wd;
        p.math.push_back(l);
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
        math_line r;
        r.note("s = -sigma ± j wd", "s = -\\sigma \\pm j\\omega_d").eq() << -q.sigma;
        r.note(" ± I*", " \\pm j\\,") << q.wd;
        p.math.push_back(r);
    }
    core::step& c =
        d.add("Damping", "0 < zeta < 1: underdamped (complex poles); zeta = 1: critically "
                         "damped (equal real poles); zeta > 1: overdamped (two real poles); "
                         "zeta = 0: undamped. The sign of a1^2 - 4 a0 a2 decides it.");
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
            k.note(cc.condition + ": " + cc.cls, cc.condition_latex + ":\\ \\text{" + cc.cls + "}");
            c.math.push_back(k);
        }
    }
}

} // namespace sdomain::response
