#include "response/decide.h"

#include "core/assumptions.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/sign.h"

#include <vector>

namespace sdomain::response {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

int decided_sign(const ex& e, const core::context& ctx) { return core::decide_sign(e, ctx).sign; }

ex open_factor(const ex& e, const core::context& ctx, bool& flip) {
    core::sign_decision d = core::decide_sign(e, ctx);
    flip = d.sign == 2 ? d.mu < 0 : d.sign < 0;
    if (d.sign == 0) return 0;
    if (d.sign != 2) return 1;
    return d.reduced;
}

condition_text sign_condition(const ex& e, int sign, const core::context& ctx) {
    bool flip = false;
    ex E = open_factor(e, ctx, flip);
    if (flip) sign = -sign;
    const char* rel = sign < 0 ? " < " : sign > 0 ? " > " : " == ";
    const char* rel_latex = sign < 0 ? " < " : sign > 0 ? " > " : " = ";
    ex Ex = GiNaC::expand(E);
    auto params = ctx.parameters_in(Ex);
    for (const auto& p : params) {
        if (!Ex.is_polynomial(p) || Ex.degree(p) != 1) continue;
        ex c1 = Ex.coeff(p, 1), c0 = Ex.coeff(p, 0);
        if (!is_a<numeric>(c1)) continue;
        ex v = GiNaC::normal(-c0 / c1);
        int s = sign;
        if (ex_to<numeric>(c1).is_negative()) s = -s;
        const char* r = s < 0 ? " < " : s > 0 ? " > " : " == ";
        const char* rl = s < 0 ? " < " : s > 0 ? " > " : " = ";
        return {core::to_text(p) + r + core::to_text(v),
                core::to_latex(p) + rl + core::to_latex(v)};
    }
    return {core::to_text(Ex) + rel + "0", core::to_latex(Ex) + rel_latex + "0"};
}

bool linear_root(const ex& e, const core::context& ctx, ex& p, ex& v) {
    bool flip = false;
    ex Ex = GiNaC::expand(open_factor(e, ctx, flip));
    for (const auto& q : ctx.parameters_in(Ex)) {
        if (!Ex.is_polynomial(q) || Ex.degree(q) != 1) continue;
        ex c1 = Ex.coeff(q, 1), c0 = Ex.coeff(q, 0);
        if (!is_a<numeric>(c1) || core::has_symbol(c0)) continue;
        p = q;
        v = GiNaC::normal(-c0 / c1);
        return true;
    }
    return false;
}

void as_written(const ex& e, ex& num, ex& den) {
    num = 1;
    den = 1;
    auto take = [&](const ex& f) {
        if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_negative())
            den *= GiNaC::pow(f.op(0), -f.op(1));
        else
            num *= f;
    };
    if (is_a<GiNaC::mul>(e))
        for (size_t i = 0; i < e.nops(); ++i) take(e.op(i));
    else
        take(e);
}

pole_zero_form monic_form(const ex& e, const ex& s) {
    pole_zero_form out;
    auto take = [&](const ex& f) {
        ex base = f, k = 1;
        if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) && ex_to<numeric>(f.op(1)).is_integer()) {
            base = f.op(0);
            k = f.op(1);
        }
        if (!base.has(s)) {
            out.gain *= f;
            return;
        }
        ex monic = base;
        if (base.is_polynomial(s) && base.degree(s) >= 1) {
            ex lc = GiNaC::expand(base).lcoeff(s);
            if (is_a<numeric>(lc) && !lc.is_equal(1)) {
                monic = GiNaC::expand(base / lc);
                out.gain *= GiNaC::pow(lc, k);
                out.rescaled = true;
            }
        }
        const int power = ex_to<numeric>(k).to_int();
        if (power < 0) out.den.push_back(power == -1 ? monic : GiNaC::pow(monic, -power));
        else out.num.push_back(power == 1 ? monic : GiNaC::pow(monic, power));
    };
    if (is_a<GiNaC::mul>(e))
        for (size_t i = 0; i < e.nops(); ++i) take(e.op(i));
    else
        take(e);
    return out;
}

namespace {
bool atomic(const ex& e) {
    if (is_a<GiNaC::symbol>(e)) return true;
    return is_a<numeric>(e) && ex_to<numeric>(e).is_nonneg_integer();
}
} // namespace

std::string substituted(const ex& e) {
    return atomic(e) ? core::to_text(e) : "(" + core::to_text(e) + ")";
}

std::string substituted_latex(const ex& e) {
    return atomic(e) ? core::to_latex(e) : "\\left(" + core::to_latex(e) + "\\right)";
}

GiNaC::exmap sample_point(const ex& e, const core::context& ctx, int seed) {
    static const int two_sided[][2] = {{2, 5}, {1, 7}, {3, 4}, {1, 2}, {9, 10}, {1, 20}, {5, 8}};
    static const int one_sided[][2] = {{3, 7}, {1, 10}, {2, 1}, {5, 1}, {1, 3}, {9, 1}, {7, 5}};
    static const int free_values[][2] = {{53, 35}, {1, 2},  {2, 1}, {-1, 2},
                                         {5, 1},   {-3, 1}, {3, 10}};
    GiNaC::exmap m;
    int k = seed;
    for (const auto& p : ctx.parameters_in(e)) {
        core::bounds b = ctx.bounds_of(p);
        int i = k % 7;
        numeric v;
        if (b.lower && b.upper)
            v = *b.lower + (*b.upper - *b.lower) * numeric(two_sided[i][0], two_sided[i][1]);
        else if (b.lower)
            v = *b.lower + numeric(one_sided[i][0], one_sided[i][1]);
        else if (b.upper)
            v = *b.upper - numeric(one_sided[i][0], one_sided[i][1]);
        else
            v = numeric(free_values[i][0], free_values[i][1]);
        m[p] = v;
        k = k / 7 + k % 7 + 1; // the next parameter takes another slot
    }
    return m;
}

bool sample_satisfying(const ex& e, const core::context& ctx, GiNaC::exmap& out) {
    ex all = e;
    for (const auto& a : ctx.assumptions()) all += a.expr;
    for (int seed = 0; seed < 60; ++seed) {
        GiNaC::exmap m = sample_point(all, ctx, seed);
        bool ok = true;
        for (const auto& a : ctx.assumptions()) {
            ex v = GiNaC::evalf(a.expr.subs(m));
            if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) {
                ok = false;
                break;
            }
            double x = ex_to<numeric>(v).to_double();
            bool holds = a.rel == core::relation::lt   ? x < 0
                         : a.rel == core::relation::le ? x <= 0
                         : a.rel == core::relation::gt ? x > 0
                         : a.rel == core::relation::ge ? x >= 0
                         : a.rel == core::relation::eq ? x == 0
                                                       : x != 0;
            if (!holds) {
                ok = false;
                break;
            }
        }
        if (ok) {
            out = m;
            return true;
        }
    }
    return false;
}

bool with_condition(const core::context& ctx, const std::string& condition, core::context& out) {
    out = ctx;
    size_t at = 0;
    try {
        while (at <= condition.size()) {
            size_t amp = condition.find(" & ", at);
            std::string part = condition.substr(at, amp == std::string::npos ? amp : amp - at);
            core::add_assumption(out, part);
            if (amp == std::string::npos) break;
            at = amp + 3;
        }
    } catch (const input_error&) { // the condition cannot be assumed (e.g. contradictory)
        return false;
    }
    return true;
}

} // namespace sdomain::response
