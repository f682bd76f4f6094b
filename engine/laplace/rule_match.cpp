#include "laplace/rule_match.h"

#include "core/abstract_function.h"
#include "core/delta.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/sign.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>

namespace sdomain::laplace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

DECLARE_FUNCTION_1P(sdomain_time_integral)
REGISTER_FUNCTION(sdomain_time_integral, set_name("integral", "\\int_0^t"))

ex time_integral(const ex& f) {
    return sdomain_time_integral(f).hold();
}
bool is_time_integral(const ex& e) {
    return core::is_function(e, "integral");
}

ex diff_in_time(const ex& e, const ex& t, int k) {
    if (k == 0) return e;
    // the outermost integrals in e, each replaced by a placeholder P_i(t) whose derivative is
    // known (an integral inside one is met again when its integrand is differentiated)
    std::vector<ex> found;
    std::function<void(const ex&)> collect = [&](const ex& x) {
        if (is_time_integral(x)) {
            if (std::none_of(found.begin(), found.end(),
                             [&](const ex& y) { return y.is_equal(x); }))
                found.push_back(x);
            return;
        }
        for (size_t i = 0; i < x.nops(); ++i) collect(x.op(i));
    };
    collect(e);
    const GiNaC::symbol& ts = ex_to<GiNaC::symbol>(t);
    if (found.empty()) return GiNaC::diff(e, ts, k);
    if (found.size() > 30) throw unsupported_error("too many integrals to differentiate");
    GiNaC::exmap to, back;
    for (size_t i = 0; i < found.size(); ++i)
        to[found[i]] = core::abstract_function(static_cast<char>(1 + i), 0, t);
    ex d = GiNaC::diff(e.subs(to), ts, k);
    // P_i^(n)(t) = d^(n-1)/dt^(n-1) of the integrand (n >= 1), P_i(t) = the integral
    struct restore : GiNaC::map_function {
        const std::vector<ex>& found;
        const ex& t;
        restore(const std::vector<ex>& f, const ex& tt) : found(f), t(tt) {}
        ex operator()(const ex& x) override {
            char code = 0;
            int n = 0;
            if (!core::is_abstract_function(x, &code, &n) || code < 1 ||
                code > static_cast<char>(found.size()))
                return x.map(*this);
            const ex& I = found[static_cast<size_t>(code - 1)];
            return n == 0 ? I : diff_in_time(I.op(0), t, n - 1);
        }
    } r(found, t);
    return r(d);
}

ex factor_expr(const tfactor& f, const ex& t) {
    switch (f.kind) {
    case tfactor::power_of_t:
        return GiNaC::pow(t, f.power);
    case tfactor::exponential:
        return GiNaC::exp(f.k * t);
    case tfactor::function: {
        ex a = f.k * t + f.c, v;
        if (f.head == "sin")
            v = GiNaC::sin(a);
        else if (f.head == "cos")
            v = GiNaC::cos(a);
        else if (f.head == "sinh")
            v = GiNaC::sinh(a);
        else
            v = GiNaC::cosh(a);
        return GiNaC::pow(v, f.power);
    }
    case tfactor::heaviside:
        return GiNaC::step(t + f.c);
    case tfactor::impulse:
        return GiNaC::DiracDelta(t + f.c, f.order);
    case tfactor::integral:
        return time_integral(f.inner);
    case tfactor::abstract:
        return core::abstract_function(f.head[0], ex_to<numeric>(f.order).to_int(), f.k * t + f.c);
    case tfactor::placeholder:
        return 1;
    }
    return 1;
}

ex tterm::expr(const ex& t) const {
    ex r = coeff;
    for (const auto& f : factors) r *= factor_expr(f, t);
    return r;
}

namespace {

bool linear_in(const ex& a, const ex& t, ex& k, ex& c) {
    ex e = GiNaC::expand(a);
    if (!e.is_polynomial(t) || e.degree(t) > 1) return false;
    k = e.coeff(t, 1);
    c = e.coeff(t, 0);
    return true;
}

bool is_trig(const ex& e) {
    return core::is_function(e, "sin") || core::is_function(e, "cos") ||
           core::is_function(e, "sinh") || core::is_function(e, "cosh");
}

std::string head_of(const ex& e) {
    return ex_to<GiNaC::function>(e).get_name();
}

// -1, 0, 1 when decided (nonnegative counts as 1 for "keep the shift"), 2 otherwise
int shift_sign(const ex& a, const core::context* ctx) {
    if (is_a<numeric>(a)) {
        const numeric& n = ex_to<numeric>(a);
        if (!n.is_real()) return 2;
        return n.is_zero() ? 0 : (n.is_positive() ? 1 : -1);
    }
    if (!ctx) return 1;
    switch (core::sign_of(a, *ctx)) {
    case core::sign::negative:
        return -1;
    case core::sign::zero:
        return 0;
    case core::sign::positive:
    case core::sign::nonnegative:
        return 1;
    default:
        return 2;
    }
}

struct canoniser {
    const core::context* ctx; // null: a pattern (no sign decisions)
    ex t;
    const ex* fsym;

    canon_outcome run(const ex& term) {
        canon_outcome out;
        std::vector<ex> fs;
        if (is_a<GiNaC::mul>(term))
            fs.assign(term.begin(), term.end());
        else
            fs.push_back(term);
        tterm& tt = out.term;
        ex tpow = 0, ek = 0;
        std::vector<tfactor> other;
        auto no_rule = [&](const ex& f) {
            out.status = canon_outcome::no_rule;
            out.offending = f;
            return out;
        };
        for (size_t i = 0; i < fs.size(); ++i) {
            ex f = fs[i];
            if (fsym && f.is_equal(*fsym)) {
                tfactor p;
                p.kind = tfactor::placeholder;
                other.push_back(p);
                continue;
            }
            if (!f.has(t)) {
                tt.coeff *= f;
                continue;
            }
            if (f.is_equal(t)) {
                tpow += 1;
                continue;
            }
            ex base = f, e = 1;
            if (is_a<GiNaC::power>(f)) {
                base = f.op(0);
                e = f.op(1);
                if (e.has(t)) return no_rule(f);
            }
            if (base.is_equal(t)) {
                tpow += e;
                continue;
            }
            if (core::is_function(base, "exp")) {
                ex k, c;
                if (!linear_in(base.op(0) * e, t, k, c)) return no_rule(f);
                ek += k;
                if (!c.is_zero()) tt.coeff *= GiNaC::exp(c);
                continue;
            }
            bool pos_int = is_a<numeric>(e) && ex_to<numeric>(e).is_pos_integer();
            char letter = 0;
            int order = 0;
            if (core::is_abstract_function(base, &letter, &order)) {
                // f^(n)(k*t + c) of an abstract f (a transform F(s) has no place in f(t))
                ex k, c;
                if (!e.is_equal(1) || !std::islower(static_cast<unsigned char>(letter)) ||
                    !linear_in(base.op(2), t, k, c) || k.is_zero())
                    return no_rule(f);
                tfactor p;
                p.kind = tfactor::abstract;
                p.head = std::string(1, letter);
                p.order = order;
                p.k = k;
                p.c = c;
                other.push_back(p);
                continue;
            }
            if (is_trig(base)) {
                ex k, c;
                // a pattern may leave the power open (sin(w*t + p)^n in an identity)
                bool power_ok = pos_int || (!ctx && !is_a<numeric>(e));
                if (!power_ok || !linear_in(base.op(0), t, k, c)) return no_rule(f);
                bool merged = false;
                for (auto& o : other)
                    if (o.kind == tfactor::function && o.head == head_of(base) &&
                        GiNaC::normal(o.k - k).is_zero() && GiNaC::normal(o.c - c).is_zero()) {
                        o.power += e;
                        merged = true;
                    }
                if (!merged) {
                    tfactor p;
                    p.kind = tfactor::function;
                    p.head = head_of(base);
                    p.k = k;
                    p.c = c;
                    p.power = e;
                    other.push_back(p);
                }
                continue;
            }
            if (core::is_heaviside(base)) {
                ex k, c;
                if (!pos_int || !linear_in(base.op(0), t, k, c) || k.is_zero()) return no_rule(f);
                if (!ctx) {
                    if (!k.is_equal(1)) return no_rule(f);
                    if (c.is_zero()) continue;
                    tfactor p;
                    p.kind = tfactor::heaviside;
                    p.c = c;
                    other.push_back(p);
                    continue;
                }
                int sk = shift_sign(k, ctx);
                if (sk == -1) {
                    // u(c - |k| t) = 1 - u(|k| t - c) (except at one point)
                    out.status = canon_outcome::rewrite;
                    out.rewritten = GiNaC::expand(term / f * (1 - GiNaC::step(-base.op(0))));
                    return out;
                }
                if (sk != 1) return no_rule(f);
                ex a = GiNaC::normal(-c / k);
                int sa = shift_sign(a, ctx);
                if (sa == 2) {
                    out.status = canon_outcome::branch;
                    out.shift = a;
                    return out;
                }
                if (sa <= 0) continue; // 1 for t > 0
                tfactor p;
                p.kind = tfactor::heaviside;
                p.c = -a;
                other.push_back(p);
                continue;
            }
            if (core::is_function(base, "DiracDelta")) {
                if (!e.is_equal(1)) return no_rule(f);
                ex k, c;
                if (!linear_in(base.op(0), t, k, c) || k.is_zero()) return no_rule(f);
                ex a = GiNaC::normal(-c / k);
                ex n = base.op(1);
                if (!ctx) {
                    if (!k.is_equal(1)) return no_rule(f);
                    tfactor p;
                    p.kind = tfactor::impulse;
                    p.c = c;
                    p.order = n;
                    other.push_back(p);
                    continue;
                }
                int sk = shift_sign(k, ctx);
                if (sk == 2 || sk == 0 || !is_a<numeric>(n)) return no_rule(f);
                // delta^(n)(k (t - a)) = delta^(n)(t - a) / (k^n |k|)
                tt.coeff *= GiNaC::pow(k, -n) / (sk > 0 ? k : ex(-k));
                int sa = shift_sign(a, ctx);
                if (sa == 2) {
                    out.status = canon_outcome::branch;
                    out.shift = a;
                    return out;
                }
                if (sa == -1) {
                    out.status = canon_outcome::rewrite;
                    out.rewritten = 0;
                    return out;
                }
                tfactor p;
                p.kind = tfactor::impulse;
                p.c = -a;
                p.order = n;
                other.push_back(p);
                continue;
            }
            if (is_time_integral(base) && e.is_equal(1)) {
                tfactor p;
                p.kind = tfactor::integral;
                p.inner = base.op(0);
                other.push_back(p);
                continue;
            }
            return no_rule(f);
        }
        if (!tpow.is_zero()) {
            tfactor p;
            p.kind = tfactor::power_of_t;
            p.power = tpow;
            tt.factors.push_back(p);
        }
        ek = GiNaC::normal(ek);
        if (!ek.is_zero()) {
            tfactor p;
            p.kind = tfactor::exponential;
            p.k = ek;
            tt.factors.push_back(p);
        }
        tt.factors.insert(tt.factors.end(), other.begin(), other.end());
        // sifting: g(t) delta^(n)(t - a) = sum_j (-1)^j C(n,j) g^(j)(a) delta^(n-j)(t - a)
        if (ctx) {
            int impulses = 0;
            for (const auto& p : tt.factors) impulses += p.kind == tfactor::impulse;
            if (impulses > 1) return no_rule(term);
            if (impulses == 1 && tt.factors.size() > 1) {
                ex g = 1;
                tfactor d;
                for (const auto& p : tt.factors) {
                    if (p.kind == tfactor::impulse)
                        d = p;
                    else if (p.kind == tfactor::heaviside || p.kind == tfactor::integral)
                        return no_rule(term);
                    else
                        g *= factor_expr(p, t);
                }
                int n = ex_to<numeric>(d.order).to_int();
                ex a = -d.c, sum = 0;
                for (int j = 0; j <= n; ++j)
                    sum += GiNaC::pow(-1, j) * GiNaC::binomial(n, j) *
                           GiNaC::diff(g, ex_to<GiNaC::symbol>(t), j).subs(t == a) *
                           GiNaC::DiracDelta(t - a, n - j);
                out.status = canon_outcome::rewrite;
                out.rewritten = GiNaC::expand(tt.coeff * sum);
                return out;
            }
        }
        return out;
    }
};

bool mentions(const ex& e, const std::vector<ex>& vars) {
    for (const auto& v : vars)
        if (e.has(v)) return true;
    return false;
}

struct equations {
    const std::vector<ex>& vars;
    GiNaC::lst eqs;
    bool ok = true;
    void add(const ex& pat, const ex& sub) {
        if (!ok) return;
        if (!mentions(pat, vars)) {
            ok = GiNaC::normal(pat - sub).is_zero();
            return;
        }
        eqs.append(pat == sub);
    }
};

bool same_kind(const tfactor& p, const tfactor& s) {
    if (p.kind != s.kind) return false;
    if (p.kind == tfactor::function) return p.head == s.head;
    return true;
}

void factor_equations(const tfactor& p, const tfactor& s, equations& eq) {
    switch (p.kind) {
    case tfactor::power_of_t:
        eq.add(p.power, s.power);
        break;
    case tfactor::exponential:
        eq.add(p.k, s.k);
        break;
    case tfactor::function:
        eq.add(p.power, s.power);
        eq.add(p.k, s.k);
        eq.add(p.c, s.c);
        break;
    case tfactor::heaviside:
        eq.add(p.c, s.c);
        break;
    case tfactor::impulse:
        eq.add(p.c, s.c);
        eq.add(p.order, s.order);
        break;
    default:
        eq.ok = false;
    }
}

bool solve(const std::vector<ex>& vars, const equations& eq, const tterm& pattern,
           GiNaC::exmap& binding) {
    if (!eq.ok) return false;
    binding.clear();
    if (eq.eqs.nops() > 0) {
        GiNaC::lst unknowns;
        for (const auto& v : vars) unknowns.append(v);
        // lsolve refuses a non-linear system with std::invalid_argument
        ex sol = core::over_rationals_or([&] { return GiNaC::lsolve(eq.eqs, unknowns); },
                                         [] { return ex(GiNaC::lst{}); });
        if (!is_a<GiNaC::lst>(sol) || sol.nops() == 0) return false;
        for (const auto& r : sol) {
            ex v = r.rhs();
            if (mentions(v, vars)) {
                if (!r.lhs().is_equal(v)) {
                    // expressed through a free variable: only fine if that variable is unused
                    ex pe = pattern.expr(0);
                    (void)pe;
                    return false;
                }
                continue; // undetermined and unused
            }
            binding[r.lhs()] = v;
        }
    }
    // every variable that occurs in the pattern must be bound
    for (const auto& v : vars) {
        if (binding.count(v)) continue;
        bool used = mentions(pattern.coeff, {v});
        for (const auto& f : pattern.factors)
            used = used || f.k.has(v) || f.c.has(v) || f.power.has(v) || f.order.has(v);
        if (used) return false;
    }
    return true;
}

} // namespace

canon_outcome canonicalise(const ex& term, const core::context& ctx) {
    canoniser c{&ctx, ctx.t(), nullptr};
    return c.run(term);
}

bool match_term(const compiled_rule& rule, const tterm& pattern, const tterm& subject,
                const core::context& ctx, GiNaC::exmap& binding, std::vector<tfactor>* rest) {
    (void)ctx;
    std::vector<const tfactor*> pf;
    for (const auto& f : pattern.factors)
        if (f.kind != tfactor::placeholder) pf.push_back(&f);
    if (!rest && pf.size() != subject.factors.size()) return false;
    if (pf.size() > subject.factors.size()) return false;
    std::vector<int> assign(pf.size(), -1);
    std::vector<bool> used(subject.factors.size(), false);
    std::function<bool(size_t)> search = [&](size_t i) -> bool {
        if (i == pf.size()) {
            equations eq{rule.vars, {}, true};
            for (size_t k = 0; k < pf.size(); ++k)
                factor_equations(*pf[k], subject.factors[assign[k]], eq);
            if (!solve(rule.vars, eq, pattern, binding)) return false;
            // a condition the binding already decides, and that fails, rejects this pairing
            // of the factors (another one may hold: cos(t)*cos(4*t)^2 against cos(w*t)^n
            // with n >= 2)
            if (!decidable_conditions_hold(rule, binding, ctx)) return false;
            if (rest) {
                rest->clear();
                for (size_t j = 0; j < subject.factors.size(); ++j)
                    if (!used[j]) rest->push_back(subject.factors[j]);
            }
            return true;
        }
        for (size_t j = 0; j < subject.factors.size(); ++j) {
            if (used[j] || !same_kind(*pf[i], subject.factors[j])) continue;
            used[j] = true;
            assign[i] = static_cast<int>(j);
            if (search(i + 1)) return true;
            used[j] = false;
        }
        return false;
    };
    return search(0);
}

namespace {

// One condition under a binding: 1 holds, 0 fails, -1 not decidable yet (a variable unbound).
int condition_state(const compiled_rule& rule, const compiled_condition& c,
                    const GiNaC::exmap& binding, const core::context& ctx) {
    ex e = c.e.subs(binding);
    if (mentions(e, rule.vars)) return -1;
    if (c.integer) return is_a<numeric>(e) && ex_to<numeric>(e).is_integer() ? 1 : 0;
    core::sign sg = core::sign_of(e, ctx);
    bool ok = false;
    switch (c.rel) {
    case core::relation::lt:
        ok = sg == core::sign::negative;
        break;
    case core::relation::le:
        ok = sg == core::sign::negative || sg == core::sign::nonpositive || sg == core::sign::zero;
        break;
    case core::relation::gt:
        ok = sg == core::sign::positive;
        break;
    case core::relation::ge:
        ok = sg == core::sign::positive || sg == core::sign::nonnegative || sg == core::sign::zero;
        break;
    case core::relation::eq:
        ok = sg == core::sign::zero;
        break;
    case core::relation::ne:
        ok = sg == core::sign::positive || sg == core::sign::negative || sg == core::sign::nonzero;
        break;
    }
    return ok ? 1 : 0;
}

} // namespace

bool decidable_conditions_hold(const compiled_rule& rule, const GiNaC::exmap& binding,
                               const core::context& ctx) {
    for (const auto& c : rule.conditions)
        if (condition_state(rule, c, binding, ctx) == 0) return false;
    return true;
}

bool conditions_hold(const compiled_rule& rule, const GiNaC::exmap& binding,
                     const core::context& ctx) {
    for (const auto& c : rule.conditions)
        if (condition_state(rule, c, binding, ctx) != 1) return false;
    return true;
}

const compiled_rule* compiled_rules::property(const std::string& kind) const {
    for (const auto& p : properties)
        if (p.record->property_kind == kind) return &p;
    return nullptr;
}

compiled_rules compile_rules(const rule_set& rules, core::context& ctx) {
    compiled_rules out;
    for (const auto& rec : rules.records) {
        compiled_rule cr;
        cr.record = &rec;
        std::map<std::string, ex> vars;
        for (const auto& v : rec.vars) {
            GiNaC::symbol sym(v);
            vars[v] = sym;
            cr.vars.push_back(sym);
        }
        cr.f_sym = GiNaC::symbol("f_placeholder");
        cr.F_sym = GiNaC::symbol("F_placeholder");
        cr.dF_sym = GiNaC::symbol("dF_placeholder");
        cr.f0_sym = GiNaC::symbol("f0_placeholder");
        ex g_sym = GiNaC::symbol("g_placeholder"), G_sym = GiNaC::symbol("G_placeholder");
        ex deriv_sym = GiNaC::symbol("df_placeholder");
        auto where = [&](const std::string& what) {
            return rules.source + ": line " + std::to_string(rec.line) + " ('" + rec.name + "', " +
                   what + "): ";
        };
        core::parse_options po;
        po.where = core::domain::any;
        po.allow_tf_ops = false;
        std::string current;
        po.on_name = [&](const std::string& name, int column, ex& result) {
            auto it = vars.find(name);
            if (it == vars.end())
                throw parse_error(
                    where(current) + "'" + name + "' is not a declared variable (vars:)", column);
            result = it->second;
            return true;
        };
        po.on_function = [&](const std::string& name, const std::vector<ex>& args, int column,
                             ex& result) {
            if ((name == "f" || name == "g") && args.size() == 1) {
                if (!args[0].has(ctx.t())) {
                    result = cr.f0_sym;
                    return true;
                }
                if (name == "f") {
                    cr.has_f = true;
                    cr.f_arg = args[0];
                    result = cr.f_sym;
                } else {
                    result = g_sym;
                }
                return true;
            }
            if ((name == "F" || name == "G") && args.size() == 1) {
                if (name == "F") {
                    cr.F_arg = args[0];
                    result = cr.F_sym;
                } else {
                    result = G_sym;
                }
                return true;
            }
            if (name == "factorial" && args.size() == 1) {
                result = GiNaC::factorial(args[0]);
                return true;
            }
            if (name == "integral" && args.size() == 1) {
                result = time_integral(args[0]);
                return true;
            }
            if (name == "diff" && (args.size() == 2 || args.size() == 3)) {
                ex n = args.size() == 3 ? args[2] : ex(1);
                if (core::is_function(args[0], "DiracDelta")) {
                    result = GiNaC::DiracDelta(args[0].op(0), args[0].op(1) + n);
                    return true;
                }
                if (args[0].is_equal(cr.f_sym)) {
                    result = deriv_sym;
                    return true;
                }
                if (args[0].is_equal(cr.F_sym)) {
                    cr.dF_order = n;
                    result = cr.dF_sym;
                    return true;
                }
            }
            throw parse_error(where(current) + "unknown function '" + name + "'", column);
        };
        current = "time";
        cr.time = core::parse(rec.time, ctx, po).value;
        if (rec.kind == rule_record::identity) {
            current = "equals";
            cr.equals = core::parse(rec.equals, ctx, po).value;
        } else {
            current = "s";
            cr.s_form = core::parse(rec.s, ctx, po).value;
        }
        for (const auto& ctext : rec.conditions) {
            current = "condition '" + ctext + "'";
            compiled_condition cc;
            cc.text = ctext;
            if (ctext.compare(0, 8, "integer(") == 0 && ctext.back() == ')') {
                cc.integer = true;
                cc.e = core::parse(ctext.substr(8, ctext.size() - 9), ctx, po).value;
            } else {
                static const std::pair<const char*, core::relation> ops[] = {
                    {"<=", core::relation::le}, {">=", core::relation::ge},
                    {"!=", core::relation::ne}, {"==", core::relation::eq},
                    {"<", core::relation::lt},  {">", core::relation::gt}};
                bool found = false;
                for (const auto& [op, rel] : ops) {
                    size_t at = ctext.find(op);
                    if (at == std::string::npos) continue;
                    ex l = core::parse(ctext.substr(0, at), ctx, po).value;
                    ex r = core::parse(ctext.substr(at + std::string(op).size()), ctx, po).value;
                    cc.e = l - r;
                    cc.rel = rel;
                    found = true;
                    break;
                }
                if (!found)
                    throw input_error(where(current) +
                                      "a condition is EXPR OP EXPR or integer(EXPR)");
            }
            cr.conditions.push_back(cc);
        }
        canoniser canon{nullptr, ctx.t(), &cr.f_sym};
        if (rec.kind == rule_record::identity) {
            canon_outcome co = canon.run(cr.time);
            if (co.status != canon_outcome::ok || cr.has_f || !co.term.coeff.is_equal(1) ||
                co.term.factors.empty())
                throw input_error(where("time") +
                                  "an identity's pattern is one product of sin, cos, sinh, cosh, "
                                  "exp and t^n factors");
            if (cr.equals.has(cr.f_sym) || cr.equals.has(cr.F_sym))
                throw input_error(where("equals") + "an identity is an equality of time functions");
            cr.pattern.push_back(co.term);
            out.identities.push_back(cr);
        } else if (rec.kind == rule_record::pair) {
            for (const auto& term : core::terms_in_print_order(GiNaC::expand(cr.time))) {
                canon_outcome co = canon.run(term);
                if (co.status != canon_outcome::ok)
                    throw input_error(
                        where("time") +
                        "the pattern is not a product of t^n, exp, sin, cos, sinh, cosh, "
                        "Heaviside and DiracDelta factors");
                cr.pattern.push_back(co.term);
            }
            out.pairs.push_back(cr);
        } else {
            if (rec.property_kind == "factor") {
                canon_outcome co = canon.run(cr.time);
                if (co.status != canon_outcome::ok || !cr.has_f)
                    throw input_error(where("time") +
                                      "a factor property is a product of factors and f(k*t + c)");
                ex k, c;
                if (!linear_in(cr.f_arg, ctx.t(), k, c))
                    throw input_error(where("time") + "the argument of f must be linear in t");
                cr.pattern.push_back(co.term);
            }
            out.properties.push_back(cr);
        }
    }
    return out;
}

} // namespace sdomain::laplace
