#include "core/transfer_function.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/sign.h"

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;

ex rational_function::rational_part(const ex& s) const { return num.to_expr(s) / den.to_expr(s); }

ex rational_function::to_expr(const ex& s) const {
    ex r = rational_part(s);
    if (!delay.is_zero()) r *= GiNaC::exp(-delay * s);
    return r;
}

namespace {

// Split the exp(c*s) factors off a product; returns the sum of the c's.
ex strip_exponentials(const ex& e, const ex& s, ex& rest) {
    if (is_function(e, "exp") && e.has(s)) {
        rest = 1;
        return e.op(0).coeff(s, 1);
    }
    if (is_a<GiNaC::power>(e) && is_function(e.op(0), "exp") && e.op(0).has(s)) {
        rest = 1;
        return e.op(0).op(0).coeff(s, 1) * e.op(1);
    }
    if (is_a<GiNaC::mul>(e)) {
        ex c = 0, r = 1;
        for (const auto& f : e) {
            ex fr;
            c += strip_exponentials(f, s, fr);
            r *= fr;
        }
        rest = r;
        return c;
    }
    rest = e;
    return 0;
}

bool has_exp_of(const ex& e, const ex& s) {
    if (is_function(e, "exp") && e.has(s)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_exp_of(e.op(i), s)) return true;
    return false;
}

// Numerator and denominator as written (no cancellation), for reporting what cancels.
void raw_num_den(const ex& e, ex& num, ex& den) {
    num = 1;
    den = 1;
    auto take = [&](const ex& f) {
        if (is_a<GiNaC::power>(f) && is_a<GiNaC::numeric>(f.op(1)) &&
            ex_to<GiNaC::numeric>(f.op(1)).is_negative())
            den *= GiNaC::pow(f.op(0), -f.op(1));
        else
            num *= f;
    };
    if (is_a<GiNaC::mul>(e))
        for (const auto& f : e) take(f);
    else
        take(e);
}

} // namespace

rational_function make_rational_function(const ex& e, const context& ctx, bool cancel) {
    const ex& s = ctx.s();
    ex n, d;
    if (cancel) {
        ex nd = GiNaC::numer_denom(GiNaC::normal(e));
        n = nd.op(0);
        d = nd.op(1);
    } else {
        raw_num_den(e, n, d);
        n = GiNaC::expand(n);
        d = GiNaC::expand(d);
    }
    ex nrest, drest;
    ex c = strip_exponentials(n, s, nrest) - strip_exponentials(d, s, drest);
    if (has_exp_of(nrest, s) || has_exp_of(drest, s))
        throw unsupported_error("a sum of terms with different delays is not a single transfer "
                                "function; write it as one delay times a rational function");
    if (!nrest.is_polynomial(s) || !drest.is_polynomial(s))
        throw input_error("not a rational function of s: " + to_text(e));
    rational_function rf;
    rf.reduced = cancel;
    rf.num = poly::from_expr(nrest, s);
    rf.den = poly::from_expr(drest, s);
    if (rf.den.is_zero()) throw input_error("division by zero");
    rf.delay = GiNaC::normal(-c);
    if (!rf.delay.is_zero() && sign_of(rf.delay, ctx) == sign::negative)
        throw unsupported_error("exp(" + to_text(-rf.delay * s) +
                                ") is a time advance (non-causal); only delays exp(-T*s) with "
                                "T > 0 are supported");
    if (rf.den.is_rational()) {
        // numeric denominator: monic, the control convention (s^2 + 2*s + 4)
        ex lc = rf.den.leading();
        if (!lc.is_equal(1)) {
            rf.num = rf.num * (1 / lc);
            rf.den = rf.den * (1 / lc);
        }
    } else if (sign_of(rf.den.leading(), ctx) == sign::negative) {
        rf.num = rf.num * ex(-1);
        rf.den = rf.den * ex(-1);
    }
    // What cancelled: gcd of the numerator and denominator as written.
    ex rn, rd;
    raw_num_den(e, rn, rd);
    if (rd.has(s) && rn.has(s) && rn.is_polynomial(s) && rd.is_polynomial(s)) {
        ex g = gcd_or_one(GiNaC::expand(rn), GiNaC::expand(rd));
        if (g.has(s)) rf.cancelled = factor_or_self(g);
    }
    return rf;
}

std::string hidden_mode_note(const hidden_mode& m, const std::string& consequence) {
    std::string roots;
    for (const auto& rt : m.roots.roots)
        roots += (roots.empty() ? "" : ", ") + math(rt.value) +
                 (rt.multiplicity > 1 ? " (x" + std::to_string(rt.multiplicity) + ")" : "");
    std::string what = "the factor " + math(GiNaC::pow(m.c.factor, m.c.multiplicity)) + ", cancelled " + m.c.where;
    std::string at = roots.empty() ? "" : " " + math("s", "s") + " = " + roots;
    if (m.stable && !*m.stable)
        return "hidden unstable mode" + at + " (" + what + "): " +
               (consequence.empty() ? "it stays in every loop built from these parts, which is "
                                      "therefore never internally stable"
                                    : consequence);
    if (m.stable)
        return "hidden mode" + at + " (" + what +
               "): stable, so it does not change stability, but it is a mode of the system";
    std::string cond;
    for (const auto& c : m.stable_if) cond += (cond.empty() ? "" : " and ") + c;
    return "hidden mode" + at + " (" + what + "): stable only if " +
           (cond.empty() ? "the parameters make it so" : cond);
}

tf_result analyze_tf(const ex& g, const context& ctx, bool cancel, std::vector<hidden_mode> hidden) {
    tf_result r;
    r.input = g;
    r.hidden_modes = std::move(hidden);
    for (const auto& m : r.hidden_modes) r.notes.push_back(hidden_mode_note(m));
    const ex& s = ctx.s();
    r.g = make_rational_function(g, ctx, cancel);
    const poly &num = r.g.num, &den = r.g.den;
    r.numerator = num.to_expr(s);
    r.denominator = den.to_expr(s);
    r.expr = r.g.to_expr(s);
    if (!r.g.delay.is_zero()) r.delay_factor = GiNaC::exp(-r.g.delay * s);
    r.order = den.degree();
    r.type = den.zero_root_multiplicity();
    r.poles = find_roots(den, ctx);
    if (num.is_zero()) {
        r.notes.push_back("G(s) = 0: no zeros, every gain is 0");
        r.relative_degree = 0;
        r.dc_gain = 0;
    } else {
        r.zeros = find_roots(num, ctx);
        r.relative_degree = den.degree() - num.degree();
        if (r.type > 0) {
            r.dc_gain_infinite = true;
        } else {
            r.dc_gain = GiNaC::normal(num.trailing() / den.trailing());
        }
    }
    r.proper = r.relative_degree >= 0;
    r.strictly_proper = r.relative_degree > 0 || num.is_zero();

    step& st = r.steps.add("Normalise", "Bring " + math("G(s)", "G(s)") + " to one fraction " +
                                             math("N(s)/D(s)", "N(s)/D(s)") +
                                             " with common factors cancelled.");
    math_line l;
    l.note("G(s)", "G(s)").eq().frac(r.numerator, r.denominator);
    if (!r.g.delay.is_zero()) l.note("*", " ") << r.delay_factor;
    st.math.push_back(l);
    if (!r.g.cancelled.is_equal(1) && !r.g.reduced) {
        r.notes.push_back("numerator and denominator share the factor " + to_text(r.g.cancelled) +
                          " (kept: a pole-zero cancellation hides that mode from the input-output "
                          "behaviour; the minimal form is " +
                          to_text(GiNaC::normal(r.numerator / r.denominator)) + ")");
    } else if (!r.g.cancelled.is_equal(1) && r.hidden_modes.empty()) {
        step& c = r.steps.add("Cancel", "Numerator and denominator share a factor; it cancels.");
        math_line lc;
        lc.note("common factor", "\\text{common factor}").eq() << r.g.cancelled;
        c.math.push_back(lc);
        r.notes.push_back("cancelled the common factor " + to_text(r.g.cancelled));
    }
    step& p = r.steps.add("Poles", "The roots of the denominator " + math("D(s)", "D(s)") + ".");
    math_line lp;
    lp.note("D(s)", "D(s)").eq() << factor_or_self(den.to_expr(s));
    p.math.push_back(lp);
    if (!num.is_zero() && num.degree() > 0) {
        step& z = r.steps.add("Zeros", "The roots of the numerator " + math("N(s)", "N(s)") + ".");
        math_line lz;
        lz.note("N(s)", "N(s)").eq() << factor_or_self(num.to_expr(s));
        z.math.push_back(lz);
    }
    step& k = r.steps.add("DC gain and type",
                          "The type is the number of poles at " + math("s = 0", "s = 0") +
                              "; the DC gain is " + math("G(0)", "G(0)") + ".");
    math_line lk;
    if (r.dc_gain_infinite) lk.note("G(0) = oo (type " + std::to_string(r.type) + ")",
                                    "G(0) = \\infty \\quad (\\text{type } " + std::to_string(r.type) + ")");
    else lk.note("G(0)", "G(0)").eq() << r.dc_gain;
    k.math.push_back(lk);
    return r;
}

} // namespace sdomain::core
