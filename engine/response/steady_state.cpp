#include "response/steady_state.h"

#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/roots.h"
#include "core/transfer_function.h"
#include "response/decide.h"
#include "response/poles.h"

namespace sdomain::response {

using core::math;
using core::math_line;
using GiNaC::ex;

namespace {

limit_value finite(const ex& e) {
    return {false, GiNaC::normal(e)};
}
limit_value infinite() {
    return {true, 0};
}

// 1/x with 1/oo = 0 and 1/0 = oo
limit_value reciprocal(const limit_value& x, const core::context& ctx) {
    if (x.infinite) return finite(0);
    if (decided_sign(x.value, ctx) == 0) return infinite();
    return finite(1 / x.value);
}

math_line limit_line(const std::string& lhs, const std::string& lhs_latex, const limit_value& v) {
    math_line l;
    l.note(lhs, lhs_latex).eq();
    if (v.infinite)
        l.note("oo", "\\infty");
    else
        l << v.value;
    return l;
}

} // namespace

error_constants error_constants_of(const core::poly& num, const core::poly& den, const ex& s,
                                   const core::context& ctx) {
    error_constants c;
    ex d = core::factor_or_self(den.to_expr(s));
    c.open_loop = num.to_expr(s) / d;
    c.open_loop_num = core::factor_or_self(num.to_expr(s));
    c.open_loop_den = d;
    if (num.is_zero()) {
        c.gain = 0;
        c.Kp = finite(0);
        c.Kv = finite(0);
        c.Ka = finite(0);
    } else {
        int p = den.zero_root_multiplicity(), z = num.zero_root_multiplicity();
        c.type = p;
        c.zeros_at_origin = z;
        // s^N L(s) at 0: the lowest non-zero coefficients
        c.gain = z > 0 ? ex(0) : GiNaC::normal(num.coeff(z) / den.coeff(p));
        auto at = [&](int k) -> limit_value { // lim s^k L(s)
            if (z > 0) return finite(0);
            if (k < p) return infinite();
            if (k == p) return finite(c.gain);
            return finite(0);
        };
        c.Kp = at(0);
        c.Kv = at(1);
        c.Ka = at(2);
    }
    limit_value one_plus = c.Kp.infinite ? c.Kp : finite(1 + c.Kp.value);
    c.step = reciprocal(one_plus, ctx);
    c.ramp = reciprocal(c.Kv, ctx);
    c.parabola = reciprocal(c.Ka, ctx);
    return c;
}

sserror_result analyze_sserror(const ex& G, const ex& H, const core::context& ctx, bool steps) {
    sserror_result r;
    const ex& s = ctx.s();
    r.G = G;
    r.H = H;
    core::rational_function g = core::make_rational_function(G, ctx);
    core::rational_function h = core::make_rational_function(H, ctx);
    r.unity = GiNaC::normal(H - 1).is_zero();
    r.delay = GiNaC::normal(g.delay + h.delay);
    ex L = GiNaC::normal(g.rational_part(s) * h.rational_part(s));
    core::rational_function l = core::make_rational_function(L, ctx);
    r.loop = error_constants_of(l.num, l.den, s, ctx);
    if (!r.delay.is_zero())
        r.notes.push_back("the dead time " +
                          math("e^(-" + core::to_text(r.delay) + " s)",
                               "e^{-" + core::to_latex(r.delay) + " s}") +
                          " tends to 1 as " + math("s -> 0", "s \\to 0") +
                          ": it does not change the constants");
    // the equivalent unity loop: G_eq = N_G D_H / (D_G D_H + N_G N_H - N_G D_H)
    core::poly NG = g.num, DG = g.den, NH = h.num, DH = h.den;
    if (r.unity) {
        r.equivalent = r.loop;
    } else {
        core::poly num = NG * DH, den = DG * DH + NG * NH - NG * DH;
        ex Geq = GiNaC::normal(num.to_expr(s) / den.to_expr(s));
        core::rational_function e = core::make_rational_function(Geq, ctx);
        r.equivalent = error_constants_of(e.num, e.den, s, ctx);
    }
    core::poly chi = DG * DH + NG * NH;
    core::derivation routh;
    r.characteristic = GiNaC::expand(chi.to_expr(s));
    if (!r.delay.is_zero()) {
        r.stability_reason = "with a dead time the characteristic equation is not a polynomial: "
                             "closed-loop stability is not checked";
    } else {
        core::poly cp = core::poly::from_expr(r.characteristic, s);
        core::root_set roots = core::find_roots(cp, ctx);
        std::vector<pole_location> poles = locate_poles(roots, ctx);
        stability_verdict v = decide_stability(cp, poles, ctx, steps);
        routh = v.routh_steps;
        r.stable = v.stable;
        r.rhp = v.rhp;
        r.jw = v.jw;
        r.conditions = v.conditions;
        r.conditions_latex = v.conditions_latex;
        r.stability_reason = v.reason;
    }
    if (r.stable && !*r.stable)
        r.notes.push_back("the closed loop is unstable (" + r.stability_reason +
                          "): the error grows and the table does not apply");
    else if (!r.stable && !r.conditions.empty()) {
        std::string c;
        for (size_t i = 0; i < r.conditions.size(); ++i)
            c += (c.empty() ? "" : " and ") +
                 math(r.conditions[i],
                      i < r.conditions_latex.size() ? r.conditions_latex[i] : r.conditions[i]);
        r.notes.push_back("the table holds when the closed loop is stable: " + c);
    }
    if (!steps) return r;
    core::derivation& d = r.steps;
    {
        core::step& st =
            d.add("Open loop and type", "The type " + math("N", "N") + " is the number of poles of " +
                                            math("G(s)H(s)", "G(s)H(s)") + " at " +
                                            math("s = 0", "s = 0") + ".");
        math_line l;
        l.note("G(s)H(s)", "G(s)H(s)").eq().frac(r.loop.open_loop_num, r.loop.open_loop_den);
        st.math.push_back(l);
        math_line n;
        n.note("N = " + std::to_string(r.loop.type), "N = " + std::to_string(r.loop.type));
        st.math.push_back(n);
    }
    {
        core::step& st = d.add(
            "Static error constants",
            "The limits of the open loop at " + math("s = 0", "s = 0") + ": " +
                math("Kp = lim_{s->0} G(s)H(s)", "K_p = \\lim_{s\\to 0} G(s)H(s)") + ", " +
                math("Kv = lim_{s->0} s G(s)H(s)", "K_v = \\lim_{s\\to 0} sG(s)H(s)") + ", " +
                math("Ka = lim_{s->0} s^2 G(s)H(s)", "K_a = \\lim_{s\\to 0} s^2G(s)H(s)") + ".");
        st.math.push_back(
            limit_line("Kp = lim G(s)H(s)", "K_p = \\lim_{s\\to 0} G(s)H(s)", r.loop.Kp));
        st.math.push_back(
            limit_line("Kv = lim s G(s)H(s)", "K_v = \\lim_{s\\to 0} sG(s)H(s)", r.loop.Kv));
        st.math.push_back(
            limit_line("Ka = lim s^2 G(s)H(s)", "K_a = \\lim_{s\\to 0} s^2G(s)H(s)", r.loop.Ka));
    }
    {
        core::step& st = d.add(
            "Steady-state error table",
            "The actuating error " +
                math("E(s) = R(s) - H(s)C(s) = R(s)/(1 + G(s)H(s))",
                     "E(s) = R(s) - H(s)C(s) = \\frac{R(s)}{1 + G(s)H(s)}") +
                " has " + math("e_ss = lim_{s->0} s E(s)", "e_{ss} = \\lim_{s\\to 0} sE(s)") +
                " for the unit step " + math("r = 1", "r = 1") + ", ramp " + math("r = t", "r = t") +
                " and parabola " + math("r = t^2/2", "r = t^2/2") + " (" +
                math("R = 1/s, 1/s^2, 1/s^3", "R = 1/s,\\ 1/s^2,\\ 1/s^3") +
                "). Columns: step, ramp, parabola.");
        auto row = [&](int n, const char* a, const char* al, const char* b, const char* bl,
                       const char* c, const char* cl) {
            math_line m;
            bool here = n == std::min(r.loop.type, 3);
            std::string name = n == 3 ? "Type 3+" : "Type " + std::to_string(n);
            m.note(name + ":  " + a + "  |  " + b + "  |  " + c + (here ? "  <- this system" : ""),
                   "\\text{" + name + "}:\\quad " + al + " \\quad " + bl + " \\quad " + cl +
                       (here ? "\\quad\\leftarrow" : ""));
            st.math.push_back(m);
        };
        row(0, "1/(1 + Kp)", "\\frac{1}{1+K_p}", "oo", "\\infty", "oo", "\\infty");
        row(1, "0", "0", "1/Kv", "\\frac{1}{K_v}", "oo", "\\infty");
        row(2, "0", "0", "0", "0", "1/Ka", "\\frac{1}{K_a}");
        if (r.loop.type >= 3) row(3, "0", "0", "0", "0", "0", "0");
        const error_constants& e = r.loop;
        st.math.push_back(
            limit_line("e_ss(step) = 1/(1 + Kp)", "e_{ss}^{step} = \\frac{1}{1+K_p}", e.step));
        st.math.push_back(
            limit_line("e_ss(ramp) = 1/Kv", "e_{ss}^{ramp} = \\frac{1}{K_v}", e.ramp));
        st.math.push_back(
            limit_line("e_ss(parabola) = 1/Ka", "e_{ss}^{parabola} = \\frac{1}{K_a}", e.parabola));
    }
    if (!r.unity) {
        core::step& st = d.add(
            "Non-unity feedback",
            "The table above is for the actuating error " + math("E = R - HC", "E = R - HC") +
                " (" + math("H != 1", "H \\ne 1") + ": not " + math("r - c", "r - c") +
                "). The output error " + math("r - c", "r - c") +
                " is the actuating error of the equivalent unity loop " +
                math("G_eq = G/(1 + G(H - 1))", "G_{eq} = \\frac{G}{1 + G(H - 1)}") + ", since " +
                math("G_eq/(1 + G_eq) = G/(1 + GH)",
                     "\\frac{G_{eq}}{1 + G_{eq}} = \\frac{G}{1 + GH}") +
                "; its type and constants are those of " + math("G_eq", "G_{eq}") + ".");
        math_line l;
        l.note("G_eq(s)", "G_{eq}(s)")
            .eq()
            .frac(r.equivalent.open_loop_num, r.equivalent.open_loop_den);
        st.math.push_back(l);
        math_line n;
        n.note("N = " + std::to_string(r.equivalent.type) + " (type of G_eq)",
               "N = " + std::to_string(r.equivalent.type) + "\\ (\\text{type of } G_{eq})");
        st.math.push_back(n);
        const error_constants& e = r.equivalent;
        st.math.push_back(limit_line("Kp = lim G_eq(s)", "K_p = \\lim_{s\\to 0} G_{eq}(s)", e.Kp));
        st.math.push_back(
            limit_line("Kv = lim s G_eq(s)", "K_v = \\lim_{s\\to 0} sG_{eq}(s)", e.Kv));
        st.math.push_back(
            limit_line("Ka = lim s^2 G_eq(s)", "K_a = \\lim_{s\\to 0} s^2G_{eq}(s)", e.Ka));
        st.math.push_back(limit_line("e_ss(step) of r - c = 1/(1 + Kp)",
                                     "e_{ss}^{step}(r - c) = \\frac{1}{1+K_p}", e.step));
        st.math.push_back(limit_line("e_ss(ramp) of r - c = 1/Kv",
                                     "e_{ss}^{ramp}(r - c) = \\frac{1}{K_v}", e.ramp));
        st.math.push_back(limit_line("e_ss(parabola) of r - c = 1/Ka",
                                     "e_{ss}^{parabola}(r - c) = \\frac{1}{K_a}", e.parabola));
    }
    {
        core::step& st = d.add("Closed-loop stability",
                               "The errors above are limits of a stable closed loop only: the "
                               "roots of " + math("1 + G(s)H(s) = 0", "1 + G(s)H(s) = 0") +
                                   " must lie in the left half-plane (the Routh analysis below).");
        math_line l;
        l.note("D_G D_H + N_G N_H", "D_GD_H + N_GN_H").eq() << r.characteristic;
        st.math.push_back(l);
        math_line v;
        std::string verdict = r.stable ? (*r.stable ? "stable" : "unstable: " + r.stability_reason)
                                       : "open: " + r.stability_reason;
        v.note(verdict, "\\text{" + verdict + "}");
        st.math.push_back(v);
        for (size_t i = 0; i < r.conditions.size(); ++i) {
            math_line c;
            c.note(r.conditions[i], r.conditions_latex[i]);
            st.math.push_back(c);
        }
    }
    // the Routh analysis of the characteristic polynomial: its steps under one prefix (not
    // "Routh: Routh array"), none that is a heading with nothing under it
    for (const auto& x : routh.steps) {
        core::step c = x;
        bool empty_heading = c.math.empty() && !c.text.empty() && c.text.back() == ':';
        if (empty_heading || (c.math.empty() && c.text.empty())) continue;
        if (c.title.rfind("Routh", 0) != 0) c.title = "Routh: " + c.title;
        d.steps.push_back(std::move(c));
    }
    return r;
}

} // namespace sdomain::response
