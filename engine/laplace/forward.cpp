#include "laplace/forward.h"

#include "core/abstract_function.h"
#include "core/delta.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/sign.h"
#include "laplace/rule_match.h"

#include <algorithm>
#include <cctype>
#include <memory>
#include <optional>

namespace sdomain::laplace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

bool time_function_hook(const std::string& name, const std::vector<ex>& args,
                        const core::context& ctx, ex& result) {
    if (name == "integral" && args.size() == 1) {
        result = time_integral(args[0]);
        return true;
    }
    // Derivative(E, t[, n]) (SymPy's spelling, as sdomain prints it) is diff(E, t[, n])
    bool sympy_form =
        name == "Derivative" && (args.size() == 2 || args.size() == 3) && args[1].is_equal(ctx.t());
    if ((name == "diff" || sympy_form) && (args.size() == 2 || args.size() == 3)) {
        if (!args[1].is_equal(ctx.t())) throw input_error(name + "(EXPR, t, n): the variable is t");
        ex n = args.size() == 3 ? args[2] : ex(1);
        if (!is_a<numeric>(n) || !ex_to<numeric>(n).is_nonneg_integer() || ex_to<numeric>(n) > 100)
            throw input_error(name + "(EXPR, t, n): n must be an integer 0..100");
        int k = ex_to<numeric>(n).to_int();
        if (core::is_function(args[0], "DiracDelta")) {
            result = core::dirac_delta(args[0].op(0), ex_to<numeric>(args[0].op(1)).to_int() + k);
            return true;
        }
        result = diff_in_time(args[0], ctx.t(), k);
        return true;
    }
    return false;
}

void add_time_function_hooks(core::parse_options& o, const core::context& ctx, bool time_only) {
    auto reader = std::make_shared<core::abstract_function_reader>(time_only);
    auto previous_name = o.on_name;
    o.on_function = [reader, &ctx](const std::string& name, const std::vector<ex>& args, int column,
                                   ex& result) {
        try {
            if (time_function_hook(name, args, ctx, result)) return true;
        } catch (const input_error& e) {
            if (e.column() != 0) throw;
            throw input_error(e.what(), column); // the call's column
        }
        return reader->on_function(name, args, column, ctx, result);
    };
    o.on_name = [reader, previous_name](const std::string& name, int column, ex& result) {
        reader->on_name(name, column);
        return previous_name && previous_name(name, column, result);
    };
}

namespace {

struct no_rule_error {
    ex part, term;
};
struct branch_error {
    ex shift;
};

// "a = 2, w = 3" with each binding typeset; identity bindings (a = a: the pattern's own
// letter) are left out, they say nothing.
std::string binding_text(const compiled_rule& r, const GiNaC::exmap& b) {
    std::string out;
    for (size_t i = 0; i < r.vars.size(); ++i) {
        auto it = b.find(r.vars[i]);
        if (it == b.end()) continue;
        const std::string& name = r.record->vars[i];
        std::string value = core::to_display(it->second);
        if (value == name) continue;
        if (!out.empty()) out += ", ";
        out += core::math(name + " = " + value,
                          core::latex_name(name) + " = " + core::to_latex(it->second));
    }
    return out;
}

// The binding leaves the rule as written: every variable is its own letter.
bool identity_binding(const compiled_rule& r, const GiNaC::exmap& b) {
    for (size_t i = 0; i < r.vars.size(); ++i) {
        auto it = b.find(r.vars[i]);
        if (it != b.end() && core::to_display(it->second) != r.record->vars[i]) return false;
    }
    return true;
}

std::string without_spaces(std::string t) {
    t.erase(std::remove(t.begin(), t.end(), ' '), t.end());
    return t;
}

// A rule's text as people read it: n! for factorial(n), d^n/ds^n F(s) for diff(F(s), s, n).
std::string readable(std::string t) {
    auto swap = [&](const std::string& from, const std::string& to) {
        for (size_t k = t.find(from); k != std::string::npos; k = t.find(from, k + to.size()))
            t.replace(k, from.size(), to);
    };
    swap("factorial(n)", "n!");
    swap("*diff(F(s), s, n)", " d^n/ds^n F(s)");
    swap("diff(F(s), s, n)", "d^n/ds^n F(s)");
    return t;
}

// A pair's LaTeX "\mathcal{L}\left[x(t)\right] = X(s)" as "x(t) \leftrightarrow X(s)".
std::string pair_latex(const std::string& latex) {
    const std::string open = "\\mathcal{L}\\left[", close = "\\right] = ";
    if (latex.rfind(open, 0) != 0) return latex;
    size_t c = latex.find(close);
    if (c == std::string::npos) return latex;
    return latex.substr(open.size(), c - open.size()) + " \\leftrightarrow " +
           latex.substr(c + close.size());
}

// sin, cos, sinh, cosh of an argument whose t coefficient is a negative number, by parity:
// cos(-t) = cos(t), sin(-t) = -sin(t) (the identities give x - y with either sign).
struct parity_map : GiNaC::map_function {
    ex t;
    explicit parity_map(const ex& tt) : t(tt) {}
    ex operator()(const ex& e) override {
        ex x = e.map(*this);
        if (!is_a<GiNaC::function>(x) || x.nops() != 1) return x;
        bool odd = core::is_function(x, "sin") || core::is_function(x, "sinh");
        bool even = core::is_function(x, "cos") || core::is_function(x, "cosh");
        if (!odd && !even) return x;
        ex a = GiNaC::expand(x.op(0)), k = a.coeff(t, 1);
        if (!is_a<numeric>(k) || !ex_to<numeric>(k).is_negative()) return x;
        ex f = core::is_function(x, "sin")    ? GiNaC::sin(-a)
               : core::is_function(x, "sinh") ? GiNaC::sinh(-a)
               : core::is_function(x, "cos")  ? GiNaC::cos(-a)
                                              : GiNaC::cosh(-a);
        return odd ? ex(-f) : f;
    }
};

struct engine {
    const core::context& ctx;
    compiled_rules rules;
    bool steps;
    core::derivation der;
    std::vector<std::string> used;
    std::vector<std::string> shown; ///< identity instances already in the derivation
    ex last_result;                 ///< the transform the last rule step ended with
    ex t, s;

    engine(const core::context& c, const rule_set& rs, bool st)
        : ctx(c), rules(compile_rules(rs, const_cast<core::context&>(c))), steps(st), t(c.t()),
          s(c.s()) {}

    // The rule's step: its statement, and the instance when it is not the statement itself.
    // Returns the step (nullptr without steps) for the caller's extra lines.
    core::step* note_rule(const compiled_rule& r, const GiNaC::exmap& b, const ex& time,
                          const ex& result, const std::string& extra = {},
                          const std::string& extra_binding = {}) {
        if (std::find(used.begin(), used.end(), r.record->name) == used.end())
            used.push_back(r.record->name);
        last_result = result;
        if (!steps) return nullptr;
        bool pair = r.record->kind == rule_record::pair;
        std::string bound = binding_text(r, b);
        if (!extra_binding.empty()) bound += (bound.empty() ? "" : ", ") + extra_binding;
        std::string statement =
            core::math(readable(r.record->time) + " <-> " + readable(r.record->s),
                       r.record->latex.empty() ? r.record->time : pair_latex(r.record->latex));
        core::step& st = der.add((pair ? "Pair: " : "Property: ") + r.record->name,
                                 std::string(pair ? "The table entry " : "The theorem ") +
                                     statement + (bound.empty() ? "" : ", with " + bound) + extra +
                                     ".");
        core::math_line rule;
        rule.note("L[" + readable(r.record->time) + "] = " + readable(r.record->s),
                  r.record->latex.empty() ? r.record->time : r.record->latex);
        st.math.push_back(rule);
        // L[exp(-a*t)] = 1/(s + a) again, for the rule as written, is left out
        bool same = identity_binding(r, b) &&
                    without_spaces(core::to_display(result)) == without_spaces(readable(r.record->s));
        if (!same) {
            core::math_line l;
            l.note("L[", "\\mathcal{L}\\left[") << time;
            l.note("]", "\\right]").eq() << result;
            st.math.push_back(l);
        }
        return &st;
    }

    void note_identity(const compiled_rule& r, const GiNaC::exmap& b, const ex& before,
                       const ex& after) {
        if (std::find(used.begin(), used.end(), r.record->name) == used.end())
            used.push_back(r.record->name);
        if (!steps) return;
        // the same rewriting met again (from another term) is shown once
        std::string instance = r.record->name + ": " + core::to_text(before);
        if (std::find(shown.begin(), shown.end(), instance) != shown.end()) return;
        shown.push_back(instance);
        std::string bound = binding_text(r, b);
        core::step& st = der.add(
            "Identity: " + r.record->name,
            "The identity " +
                core::math(r.record->time + " = " + r.record->equals,
                           r.record->latex.empty() ? r.record->time : r.record->latex) +
                (bound.empty() ? "" : ", with " + bound) +
                ", turns the product into a sum the pairs cover.");
        core::math_line rule;
        rule.note(r.record->time + " = " + r.record->equals,
                  r.record->latex.empty() ? r.record->time : r.record->latex);
        st.math.push_back(rule);
        core::math_line l;
        l << before;
        l.eq() << after;
        st.math.push_back(l);
    }

    // The first identity of the rules (power reduction, product to sum, ...) whose pattern
    // is part of the bare term: the term rewritten (the other factors kept), or false.
    bool identity_rewrite(const tterm& bare, ex& out, std::vector<std::string>* names) {
        for (const auto& r : rules.identities) {
            GiNaC::exmap b;
            std::vector<tfactor> rest;
            if (!match_term(r, r.pattern[0], bare, ctx, b, &rest)) continue;
            if (!conditions_hold(r, b, ctx)) continue;
            tterm other;
            other.factors = rest;
            ex before = bare.expr(t);
            parity_map parity(t);
            out = GiNaC::expand(parity(r.equals.subs(b)) * other.expr(t));
            note_identity(r, b, before, out);
            if (names && std::find(names->begin(), names->end(), r.record->name) == names->end())
                names->push_back(r.record->name);
            return true;
        }
        return false;
    }

    // Apply the identities until none applies, collecting like terms after every round, so
    // that sin(t)^n becomes O(n) terms rather than 2^n. Each identity lowers the total power
    // of the sin, cos, sinh, cosh factors, so the rounds end.
    ex reduce_by_identities(const ex& e, std::vector<std::string>* names) {
        ex cur = GiNaC::expand(e);
        for (int round = 0;; ++round) {
            std::vector<ex> terms = terms_of(cur);
            if (round > 256 || terms.size() > 4096)
                throw unsupported_error(
                    "the identities of rules/laplace.txt (power reduction, product to sum) "
                    "give too many terms here (more than 4096 or 256 rounds)");
            ex next = 0;
            bool changed = false;
            for (const auto& term : terms) {
                canon_outcome co = canonicalise(term, ctx);
                ex rw;
                tterm bare = co.term;
                bare.coeff = 1;
                if (co.status == canon_outcome::ok && identity_rewrite(bare, rw, names)) {
                    next += co.term.coeff * rw;
                    changed = true;
                } else {
                    next += term;
                }
            }
            cur = GiNaC::expand(next);
            if (!changed) return cur;
        }
    }

    std::vector<ex> terms_of(const ex& e) {
        ex x = GiNaC::expand(e);
        if (x.is_zero()) return {};
        return core::terms_in_print_order(x); // the order the input's sum prints in
    }

    tterm canonical(const ex& term, ex& rewritten, bool& rewrite) {
        canon_outcome co = canonicalise(term, ctx);
        rewrite = false;
        switch (co.status) {
        case canon_outcome::ok:
            return co.term;
        case canon_outcome::rewrite:
            rewrite = true;
            rewritten = co.rewritten;
            return {};
        case canon_outcome::no_rule:
            throw no_rule_error{co.offending, term};
        case canon_outcome::branch:
            throw branch_error{co.shift};
        }
        return {};
    }

    // Sum patterns (the rectangular pulse) against a subset of the terms.
    bool sum_pattern(std::vector<ex>& terms, ex& result, std::vector<forward_term>* out) {
        for (const auto& r : rules.pairs) {
            if (r.pattern.size() < 2 || terms.size() < r.pattern.size() || terms.size() > 12)
                continue;
            std::vector<tterm> canon;
            bool all = true;
            for (const auto& x : terms) {
                canon_outcome co = canonicalise(x, ctx);
                if (co.status != canon_outcome::ok) {
                    all = false;
                    break;
                }
                canon.push_back(co.term);
            }
            if (!all) return false;
            size_t k = r.pattern.size();
            std::vector<int> pick(k, -1);
            std::vector<bool> used_t(terms.size(), false);
            GiNaC::exmap bind;
            ex ratio;
            std::function<bool(size_t)> search = [&](size_t i) -> bool {
                if (i == k) return conditions_hold(r, bind, ctx);
                for (size_t j = 0; j < terms.size(); ++j) {
                    if (used_t[j]) continue;
                    tterm pat = r.pattern[i];
                    pat.coeff = pat.coeff.subs(bind);
                    for (auto& f : pat.factors) {
                        f.k = f.k.subs(bind);
                        f.c = f.c.subs(bind);
                        f.power = f.power.subs(bind);
                        f.order = f.order.subs(bind);
                    }
                    GiNaC::exmap b;
                    if (!match_term(r, pat, canon[j], ctx, b)) continue;
                    GiNaC::exmap merged = bind;
                    for (auto& kv : b) merged[kv.first] = kv.second;
                    ex rt = GiNaC::normal(canon[j].coeff / pat.coeff.subs(merged));
                    if (i > 0 && !GiNaC::normal(rt - ratio).is_zero()) continue;
                    GiNaC::exmap saved = bind;
                    ex saved_ratio = ratio;
                    bind = merged;
                    ratio = rt;
                    used_t[j] = true;
                    pick[i] = static_cast<int>(j);
                    if (search(i + 1)) return true;
                    used_t[j] = false;
                    bind = saved;
                    ratio = saved_ratio;
                }
                return false;
            };
            if (!search(0)) continue;
            ex time = 0;
            for (size_t i = 0; i < k; ++i) time += terms[pick[i]];
            ex F = ratio * r.s_form.subs(bind);
            note_rule(r, bind, time, F);
            result += F;
            if (out) out->push_back({time, F, {r.record->name}});
            std::vector<ex> rest;
            for (size_t j = 0; j < terms.size(); ++j)
                if (!used_t[j]) rest.push_back(terms[j]);
            terms = rest;
            return true;
        }
        return false;
    }

    ex transform_sum(const ex& e, int depth, std::vector<forward_term>* out) {
        std::vector<ex> terms = terms_of(e);
        ex result = 0;
        while (sum_pattern(terms, result, out)) {
        }
        for (const auto& term : terms) {
            std::vector<std::string> names;
            size_t before = used.size();
            (void)before;
            std::vector<std::string> chain;
            ex F = transform_term(term, depth, &chain);
            result += F;
            if (out) out->push_back({term, F, chain});
        }
        return result;
    }

    ex transform_term(const ex& term, int depth, std::vector<std::string>* chain) {
        if (depth > 16) throw no_rule_error{term, term};
        ex rewritten;
        bool rewrite;
        tterm tt = canonical(term, rewritten, rewrite);
        if (rewrite) return transform_sum(rewritten, depth + 1, nullptr);
        ex c = tt.coeff;
        tterm bare = tt;
        bare.coeff = 1;
        ex bare_expr = bare.expr(t);
        // pairs
        for (const auto& r : rules.pairs) {
            if (r.pattern.size() != 1) continue;
            GiNaC::exmap b;
            if (!match_term(r, r.pattern[0], bare, ctx, b)) continue;
            if (!conditions_hold(r, b, ctx)) continue;
            ex F = r.s_form.subs(b) / r.pattern[0].coeff.subs(b);
            note_rule(r, b, bare_expr, F);
            if (chain) chain->push_back(r.record->name);
            return c * F;
        }
        // identities: a product of sin, cos, sinh, cosh (and powers) as a sum of single ones
        {
            ex rw;
            if (identity_rewrite(bare, rw, chain)) {
                ex sum = reduce_by_identities(rw, chain);
                std::vector<std::string> sub;
                ex F = transform_sum_named(sum, depth + 1, &sub);
                if (chain) chain->insert(chain->end(), sub.begin(), sub.end());
                return c * F;
            }
        }
        // an abstract function f^(n)(t): F(s), and the derivative theorem n times
        if (bare.factors.size() == 1 && bare.factors[0].kind == tfactor::abstract &&
            bare.factors[0].k.is_equal(1) && bare.factors[0].c.is_zero())
            return c * abstract_transform(bare.factors[0], bare_expr, chain);
        // integral(g): G(s)/s
        if (bare.factors.size() == 1 && bare.factors[0].kind == tfactor::integral) {
            const compiled_rule* r = rules.property("integral");
            if (r) {
                ex G = transform_sum(bare.factors[0].inner, depth + 1, nullptr);
                ex F = r->s_form.subs(GiNaC::exmap{{r->F_sym, G.subs(s == r->F_arg)}});
                note_rule(*r, {}, bare_expr, F);
                if (chain) chain->push_back(r->record->name);
                return c * F;
            }
        }
        // properties that peel a factor off
        no_rule_error deepest{bare_expr, term};
        bool have_deepest = false;
        for (const auto& r : rules.properties) {
            if (r.record->property_kind != "factor" || r.pattern.empty()) continue;
            GiNaC::exmap b;
            std::vector<tfactor> rest;
            if (!match_term(r, r.pattern[0], bare, ctx, b, &rest)) continue;
            // f's argument k*t + c: bind what the factors left open from the image
            ex fk, fc;
            {
                ex a = GiNaC::expand(r.f_arg.subs(b));
                fk = a.coeff(t, 1);
                fc = a.coeff(t, 0);
            }
            tterm image;
            image.factors = rest;
            for (const auto& v : r.vars) {
                if (b.count(v) || !(fk.has(v) || fc.has(v))) continue;
                // time scaling: the scale of the first function argument
                ex scale;
                for (const auto& f : rest)
                    if (f.kind == tfactor::function || f.kind == tfactor::exponential ||
                        f.kind == tfactor::abstract) {
                        scale = f.k;
                        break;
                    }
                if (scale.is_zero() || !fk.has(v)) break;
                GiNaC::lst eq{fk == scale}, un{v};
                // lsolve refuses a non-linear equation with std::invalid_argument
                ex sol = core::over_rationals_or([&] { return GiNaC::lsolve(eq, un); },
                                                 [] { return ex(GiNaC::lst{}); });
                if (sol.nops() == 1) b[v] = sol.op(0).rhs();
            }
            fk = GiNaC::normal(fk.subs(b));
            fc = GiNaC::normal(fc.subs(b));
            bool bound = true;
            for (const auto& v : r.vars)
                if (fk.has(v) || fc.has(v)) bound = false;
            if (!bound || fk.is_zero()) continue;
            if (!conditions_hold(r, b, ctx)) continue;
            if (rest.empty() && fk.is_equal(1) && fc.is_zero()) continue; // nothing peeled off
            if (r.pattern[0].factors.size() == 1 && fk.is_equal(1) && fc.is_zero()) continue;
            // f(t) = image((t - c)/k)
            ex img = image.expr(t);
            ex f = GiNaC::expand(img.subs(t == (t - fc) / fk));
            ex G;
            std::vector<std::string> sub;
            try {
                G = transform_sum_chain(f, depth + 1, &sub);
            } catch (const no_rule_error& e) {
                if (!have_deepest) {
                    deepest = e;
                    have_deepest = true;
                }
                continue;
            }
            GiNaC::exmap m;
            m[r.F_sym] = G.subs(s == r.F_arg.subs(b));
            if (!r.dF_order.is_zero() || r.s_form.has(r.dF_sym)) {
                ex n = r.dF_order.subs(b);
                if (!is_a<numeric>(n) || !ex_to<numeric>(n).is_pos_integer()) continue;
                m[r.dF_sym] = GiNaC::diff(G, ex_to<GiNaC::symbol>(s), ex_to<numeric>(n).to_int());
            }
            ex F = r.s_form.subs(b).subs(m);
            // f(t) = f(t) (an abstract f shifted) says nothing
            std::string fb = core::to_display(f) == "f(t)"
                                 ? std::string()
                                 : core::math("f(t) = " + core::to_display(f),
                                              "f(t) = " + core::to_latex(f));
            core::step* st = note_rule(r, b, bare_expr, F, {}, fb);
            if (st && m.count(r.dF_sym)) derivative_line(*st, r, b, bare_expr, G, F);
            if (chain) {
                chain->push_back(r.record->name);
                chain->insert(chain->end(), sub.begin(), sub.end());
            }
            return c * F;
        }
        if (have_deepest) throw deepest;
        throw no_rule_error{bare_expr, term};
    }

    // L[t^n g(t)] = (-1)^n d^n/ds^n [G(s)] = F(s): the derivative written before it is taken.
    void derivative_line(core::step& st, const compiled_rule& r, const GiNaC::exmap& b,
                         const ex& time, const ex& G, const ex& F) {
        ex n = r.dF_order.subs(b);
        if (!is_a<numeric>(n) || !ex_to<numeric>(n).is_pos_integer()) return;
        int k = ex_to<numeric>(n).to_int();
        std::string kk = std::to_string(k), sign = k % 2 ? "-" : "";
        core::math_line l;
        l.note("L[", "\\mathcal{L}\\left[") << time;
        l.note("]", "\\right]").eq();
        if (k == 1)
            l.note(sign + "d/ds [", sign + "\\frac{d}{ds}\\left[");
        else
            l.note(sign + "d^" + kk + "/ds^" + kk + " [",
                   sign + "\\frac{d^{" + kk + "}}{ds^{" + kk + "}}\\left[");
        l << G;
        l.note("]", "\\right]").eq() << F;
        if (!st.math.empty() && st.math.size() > 1) st.math.back() = l;
        else st.math.push_back(l);
    }

    // A sum transformed term by term; `chain` collects the rules of every term, once each.
    ex transform_sum_named(const ex& e, int depth, std::vector<std::string>* chain) {
        std::vector<forward_term> parts;
        ex F = transform_sum(e, depth, &parts);
        if (chain)
            for (const auto& p : parts)
                for (const auto& n : p.rules)
                    if (std::find(chain->begin(), chain->end(), n) == chain->end())
                        chain->push_back(n);
        return F;
    }

    // L[f^(n)(t)] of an abstract f: F(s) by definition, then s F - f(0) n times (the
    // derivative property of the rules), as the ODE solver does it.
    ex abstract_transform(const tfactor& f, const ex& time, std::vector<std::string>* chain) {
        const compiled_rule* def = rules.property("definition");
        const compiled_rule* der_rule = rules.property("derivative");
        int n = ex_to<numeric>(f.order).to_int();
        if (!def || (n > 0 && !der_rule)) throw no_rule_error{time, time};
        char lower = f.head[0];
        char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(lower)));
        ex F = core::abstract_function(upper, 0, s);
        note_rule(*def, {}, core::abstract_function(lower, 0, t), F);
        if (chain) chain->push_back(def->record->name);
        if (n == 0) return F;
        ex L = F;
        for (int j = 0; j < n; ++j)
            L = der_rule->s_form.subs(GiNaC::exmap{
                {der_rule->F_sym, L}, {der_rule->f0_sym, core::abstract_function(lower, j, 0)}});
        L = GiNaC::expand(L);
        note_rule(*der_rule, {}, time, L,
                  n > 1 ? ", applied " + std::to_string(n) + " times" : std::string());
        if (chain) chain->push_back(der_rule->record->name);
        return L;
    }

    ex transform_sum_chain(const ex& e, int depth, std::vector<std::string>* chain) {
        std::vector<ex> terms = terms_of(e);
        if (terms.size() == 1) return transform_term(terms[0], depth, chain);
        return transform_sum(e, depth, nullptr);
    }
};

// Rewrite u(c - k t) (k > 0) as 1 - u(k t - c) before expanding, so every step rises.
forward_result run(const ex& f, const core::context& ctx, const rule_set& rules, bool steps,
                   int depth) {
    forward_result r;
    r.input = f;
    engine eng(ctx, rules, steps);
    try {
        // one term needs no linearity
        if (steps && eng.terms_of(f).size() > 1) {
            core::step& st = eng.der.add(
                "Linearity", "Expand " + core::math("f(t)", "f(t)") + " and transform term by term: " +
                                 core::math("L[a f + b g] = a F + b G",
                                            "\\mathcal{L}[a f + b g] = a F + b G") +
                                 ".");
            core::math_line l;
            // beside an abstract f(t) the input is not called f(t)
            if (core::has_abstract_function(f))
                l.note("the input", "\\text{the input}").eq() << GiNaC::expand(f);
            else
                l.note("f(t)", "f(t)").eq() << GiNaC::expand(f);
            st.math.push_back(l);
        }
        r.result = eng.transform_sum(f, 0, &r.terms);
    } catch (const no_rule_error& e) {
        std::string part = core::to_text(e.part);
        std::string whole = core::to_text(e.term);
        throw unsupported_error("no transform rule covers " + part +
                                (part != whole ? " (in the term " + whole + ")" : "") +
                                "; rules/laplace.txt lists the pairs and properties");
    } catch (const branch_error& b) {
        if (depth > 6) throw unsupported_error("too many shift cases; add assumptions (--assume)");
        r.has_result = false;
        std::vector<std::string> left_out;
        std::optional<unsupported_error> first_error;
        for (int k = 0; k < 2; ++k) {
            core::context sub = ctx;
            core::assumption a{b.shift, k == 0 ? core::relation::ge : core::relation::lt,
                               core::to_text(b.shift) + (k == 0 ? " >= 0" : " < 0")};
            sub.add_assumption(a);
            std::string cond = a.text,
                        latex = core::to_latex(b.shift) + (k == 0 ? " \\geq 0" : " < 0");
            forward_result c;
            try {
                c = run(f, sub, rules, steps, depth + 1);
            } catch (const unsupported_error& e) {
                // f(t - T) u(t - T) of an abstract f with T < 0 is f advanced in time: no rule
                // gives it in terms of F(s). The other case stands, with its condition.
                if (!first_error) first_error = e;
                // (the error's text names the rules file: the note says what it means)
                bool advance = k == 1 && core::has_abstract_function(f);
                left_out.push_back(
                    "the case " + core::math(cond, latex) + " is left out: no transform rule covers it" +
                    (advance ? " (a function advanced in time has no transform in terms of " +
                                   core::math("F(s)", "F(s)") + ")"
                             : std::string()));
                continue;
            }
            c.assumed.insert(c.assumed.begin(), a);
            for (auto& cc : c.cases) cc.result.assumed.insert(cc.result.assumed.begin(), a);
            if (c.has_result) {
                r.cases.push_back({cond, latex, std::move(c)});
            } else {
                for (auto& cc : c.cases) {
                    cc.condition = cond + " & " + cc.condition;
                    cc.condition_latex = latex + ",\\ " + cc.condition_latex;
                    r.cases.push_back(std::move(cc));
                }
            }
        }
        if (r.cases.empty()) throw *first_error;
        if (left_out.empty()) {
            r.notes.push_back("the answer depends on the sign of " + core::math(b.shift) +
                              ": both cases are listed");
            return r;
        }
        r.notes.insert(r.notes.end(), left_out.begin(), left_out.end());
        if (r.cases.size() > 1) return r;
        forward_result one = std::move(r.cases[0].result);
        one.conditions.insert(one.conditions.begin(), r.cases[0].condition);
        one.notes.insert(one.notes.end(), r.notes.begin(), r.notes.end());
        return one;
    }
    r.combined = GiNaC::normal(r.result);
    r.rules_used = eng.used;
    r.steps = std::move(eng.der);
    // a single term whose last step already ends in the answer needs no "Result"
    bool single = eng.terms_of(f).size() == 1;
    bool shown = false;
    if (single && !r.steps.steps.empty())
        shown = eng.last_result.is_equal(r.result) && r.combined.is_equal(r.result);
    if (steps && !shown) {
        core::step& st = r.steps.add("Result", single ? "" : "Add the transforms of the terms.");
        // beside an abstract F(s), the answer is named L[f(t)]
        std::string lt = "F(s)", ll = "F(s)";
        if (core::has_abstract_function(f)) {
            lt = "L[" + core::to_text(f) + "]";
            ll = "\\mathcal{L}\\left[" + core::to_latex(f) + "\\right]";
        }
        core::math_line l;
        l.note(lt, ll).eq() << r.result;
        st.math.push_back(l);
        if (!r.combined.is_equal(r.result)) {
            core::math_line l2;
            l2.note(lt, ll).eq() << r.combined;
            st.math.push_back(l2);
        }
    }
    return r;
}

} // namespace

forward_result laplace_transform(const ex& f, const core::context& ctx, const rule_set& rules,
                                 bool steps) {
    if (f.has(ctx.s())) throw input_error("f(t) cannot contain s");
    return run(f, ctx, rules, steps, 0);
}

} // namespace sdomain::laplace
