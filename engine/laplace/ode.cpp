#include "laplace/ode.h"

#include "core/abstract_function.h"
#include "core/digits.h"
#include "core/delta.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/prose.h"
#include "laplace/forward.h"
#include "laplace/rule_match.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace sdomain::laplace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

bool ident_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool ident_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

size_t skip_spaces(const std::string& text, size_t k) {
    while (k < text.size() && text[k] == ' ') ++k;
    return k;
}

// f(name, next) for each identifier of text, next the index of the first non-space after it.
template <class F> void for_each_name(const std::string& text, F f) {
    for (size_t i = 0; i < text.size();) {
        if (!ident_start(text[i]) || (i > 0 && ident_char(text[i - 1]))) {
            ++i;
            continue;
        }
        size_t j = i;
        while (j < text.size() && ident_char(text[j])) ++j;
        f(text.substr(i, j - i), skip_spaces(text, j));
        i = j;
    }
}

// n appended to the names found so far, once, unless reserved or diff/integral.
void add_function_name(std::vector<std::string>& out, const std::string& n) {
    if (core::context::is_reserved(n) || n == "diff" || n == "integral") return;
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
}

// Names written as functions of time: x', x(t), diff(x(t), ...); in order of appearance.
std::vector<std::string> function_names(const std::string& text) {
    std::vector<std::string> out;
    for_each_name(text, [&](const std::string& name, size_t k) {
        if (k < text.size() && text[k] == '\'') add_function_name(out, name);
        if (k < text.size() && text[k] == '(') {
            size_t m = skip_spaces(text, k + 1);
            if (m < text.size() && text[m] == 't') {
                size_t q = skip_spaces(text, m + 1);
                if (q < text.size() && text[q] == ')') add_function_name(out, name);
            }
        }
    });
    return out;
}

// Names written differentiated: x', x''(t), diff(x(t), t, n); in order of appearance.
std::vector<std::string> differentiated_names(const std::string& text) {
    std::vector<std::string> out;
    for_each_name(text, [&](const std::string& name, size_t k) {
        if (k < text.size() && text[k] == '\'') add_function_name(out, name);
        if (name == "diff" && k < text.size() && text[k] == '(') {
            size_t a = skip_spaces(text, k + 1), b = a;
            while (b < text.size() && ident_char(text[b])) ++b;
            size_t after = skip_spaces(text, b);
            if (b > a && ident_start(text[a]) && after < text.size() && text[after] == '(')
                add_function_name(out, text.substr(a, b - a));
        }
    });
    return out;
}

// The unknown of an ODE: the function written differentiated (the one on the left when
// several are); the other functions of t must be abstract (a single small letter: g(t)).
std::string choose_unknown(const std::string& equation, const std::vector<std::string>& names) {
    std::vector<std::string> diffed = differentiated_names(equation);
    size_t eq = equation.find('=');
    std::vector<std::string> left =
        differentiated_names(eq == std::string::npos ? equation : equation.substr(0, eq));
    std::string u;
    if (diffed.empty())
        u = names[0];
    else if (diffed.size() == 1)
        u = diffed[0];
    else if (left.size() == 1)
        u = left[0];
    for (const auto& n : names) {
        if (n == u) continue;
        // a small letter is an abstract input g(t), g' (or refused as one when reading it)
        if (!u.empty() && n.size() == 1 && std::islower(static_cast<unsigned char>(n[0]))) continue;
        std::string a = u.empty() ? diffed[0] : u, b = u.empty() ? diffed[1] : n;
        throw unsupported_error("the equation has " + std::to_string(names.size()) +
                                " unknown functions (" + a + ", " + b +
                                "): only one is supported (systems are not); a single small "
                                "letter on the right, g(t), is an abstract input");
    }
    if (u.empty())
        throw unsupported_error("the equation has " + std::to_string(names.size()) +
                                " unknown functions: only one is supported (systems are not)");
    return u;
}

// x'(t) -> x'    (same length, so columns stay right)
std::string drop_primed_arguments(std::string text) {
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\'') continue;
        size_t k = i + 1;
        if (k < text.size() && text[k] == '\'') continue;
        while (k < text.size() && text[k] == ' ') ++k;
        if (k + 2 < text.size() && text[k] == '(') {
            size_t m = k + 1;
            while (m < text.size() && text[m] == ' ') ++m;
            if (m < text.size() && text[m] == 't') {
                size_t q = m + 1;
                while (q < text.size() && text[q] == ' ') ++q;
                if (q < text.size() && text[q] == ')')
                    for (size_t z = k; z <= q; ++z) text[z] = ' ';
            }
        }
    }
    return text;
}

std::string derivative_name(const std::string& n, int k) {
    if (k <= 3) return n + std::string(k, '\'');
    return n + "^(" + std::to_string(k) + ")";
}

// The equation as  sum over unknowns u, orders k: coeff[u][k] * u^(k)  -  rest(t) = 0.
struct parsed_ode {
    std::map<std::string, std::map<int, ex>> coeff;
    ex rest = 0; // lhs - rhs without the unknowns
    std::map<std::string, std::vector<ex>> symbols;
    ex lhs, rhs;
};

parsed_ode parse_equation(const std::string& text0, const std::vector<std::string>& unknowns,
                          core::context& ctx) {
    std::string text = drop_primed_arguments(text0);
    size_t eq = std::string::npos;
    int count = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '=') continue;
        bool part = (i > 0 && (text[i - 1] == '<' || text[i - 1] == '>' || text[i - 1] == '!' ||
                               text[i - 1] == '=')) ||
                    (i + 1 < text.size() && text[i + 1] == '=');
        if (part)
            throw parse_error("an ODE is one equation LEFT = RIGHT (no comparisons)",
                              static_cast<int>(i) + 1);
        if (count++ == 0)
            eq = i;
        else
            throw parse_error("more than one '=' in the equation", static_cast<int>(i) + 1);
    }
    if (eq == std::string::npos)
        throw parse_error("an ODE needs '=' (e.g. x'' + 3*x' + 2*x = 0)", 1);
    parsed_ode p;
    auto sym = [&](const std::string& name, int k) -> ex {
        auto& v = p.symbols[name];
        while (static_cast<int>(v.size()) <= k)
            v.push_back(GiNaC::symbol(derivative_name(name, static_cast<int>(v.size()))));
        return v[k];
    };
    auto is_unknown = [&](const std::string& n) {
        for (const auto& u : unknowns)
            if (u == n) return true;
        return false;
    };
    core::parse_options po;
    po.where = core::domain::t_domain;
    po.allow_tf_ops = false;
    core::abstract_function_reader abstract(true);
    po.on_primes = [&](const std::string& name, int primes, int column) -> ex {
        if (primes > 100) throw unsupported_error("derivative order over 100", column);
        ex g;
        if (!is_unknown(name) && abstract.on_function(name, {ctx.t()}, column, ctx, g))
            return GiNaC::diff(g, ex_to<GiNaC::symbol>(ctx.t()), primes); // g', an input
        if (!is_unknown(name))
            throw parse_error("'" + name + "' has a derivative but is not the unknown function",
                              column);
        return sym(name, primes);
    };
    po.on_name = [&](const std::string& name, int column, ex& result) {
        if (!is_unknown(name)) {
            abstract.on_name(name, column);
            return false;
        }
        result = sym(name, 0);
        return true;
    };
    po.on_function = [&](const std::string& name, const std::vector<ex>& args, int column,
                         ex& result) {
        if (is_unknown(name)) {
            if (args.size() != 1 || !args[0].is_equal(ctx.t()))
                throw input_error(name + "(...) is written " + name + "(t)", column);
            result = sym(name, 0);
            return true;
        }
        if (name == "diff" && (args.size() == 2 || args.size() == 3)) {
            for (const auto& [u, v] : p.symbols)
                for (size_t k = 0; k < v.size(); ++k)
                    if (args[0].is_equal(v[k])) {
                        if (!args[1].is_equal(ctx.t()))
                            throw input_error("diff(" + u + "(t), t, n): the variable is t",
                                              column);
                        ex n = args.size() == 3 ? args[2] : ex(1);
                        if (!is_a<numeric>(n) || !ex_to<numeric>(n).is_pos_integer() ||
                            ex_to<numeric>(n) > 100)
                            throw input_error(
                                "diff(" + u + "(t), t, n): n must be an integer 1..100", column);
                        result = sym(u, static_cast<int>(k) + ex_to<numeric>(n).to_int());
                        return true;
                    }
        }
        try {
            if (time_function_hook(name, args, ctx, result)) return true;
        } catch (const input_error& e) {
            if (e.column() != 0) throw;
            throw input_error(e.what(), column); // the call's column
        }
        return abstract.on_function(name, args, column, ctx, result);
    };
    po.column_offset = 0;
    p.lhs = core::parse(text.substr(0, eq), ctx, po).value;
    po.column_offset = static_cast<int>(eq) + 1;
    p.rhs = core::parse(text.substr(eq + 1), ctx, po).value;
    ex E = GiNaC::expand(p.lhs - p.rhs);
    std::vector<ex> terms;
    if (is_a<GiNaC::add>(E))
        terms.assign(E.begin(), E.end());
    else if (!E.is_zero())
        terms.push_back(E);
    for (const auto& term : terms) {
        std::string found;
        int order = -1;
        ex which;
        for (const auto& [u, v] : p.symbols)
            for (size_t k = 0; k < v.size(); ++k)
                if (term.has(v[k])) {
                    if (order >= 0)
                        throw unsupported_error("the equation is not linear: " +
                                                core::to_text(term) + " multiplies unknowns");
                    found = u;
                    order = static_cast<int>(k);
                    which = v[k];
                }
        if (order < 0) {
            p.rest += term;
            continue;
        }
        ex c = GiNaC::normal(term / which);
        if (c.has(which) || !GiNaC::expand(term).is_polynomial(which) ||
            GiNaC::expand(term).degree(which) != 1)
            throw unsupported_error("the equation is not linear in " + found + ": " +
                                    core::to_text(term));
        if (c.has(ctx.t()))
            throw unsupported_error("the coefficient " + core::to_text(c) + " of " +
                                    derivative_name(found, order) +
                                    " depends on t: only constant coefficients are supported");
        p.coeff[found][order] += c;
    }
    return p;
}

ex transform_of_derivative(const compiled_rule& rule, const ex& X, const std::vector<ex>& init,
                           int k) {
    // L[f^(k)] by the derivative rule applied k times: s*F(s) - f(0)
    ex L = X;
    for (int j = 0; j < k; ++j) {
        GiNaC::exmap m;
        m[rule.F_sym] = L;
        m[rule.f0_sym] = init[j];
        L = rule.s_form.subs(m);
    }
    return L;
}

// A right side with an abstract input g(t): X(s) is known in terms of G(s), x(t) is not
// (it is the convolution of g with the impulse response, plus the free response).
ode_result abstract_input(ode_result r, const core::context& ctx, bool steps) {
    r.has_result = false;
    std::string letters = core::abstract_letters(r.forcing);
    std::string x = r.unknown + "(t)";
    inverse_options opt;
    opt.steps = false;
    std::string h, hl;
    try {
        inverse_result ir = inverse_laplace(1 / r.characteristic, ctx, opt);
        if (ir.has_result) {
            h = " = " + core::to_display(ir.result);
            hl = " = " + core::to_latex(ir.result);
        }
    } catch (const unsupported_error&) {
        // no closed-form impulse response: the note names it only
    }
    std::string Xs = r.transform_name + "(s)";
    std::string impulse =
        core::math("h(t) = L^-1[1/(" + core::to_display(r.characteristic) + ")]" + h,
                   "h(t) = \\mathcal{L}^{-1}\\left[\\frac{1}{" + core::to_latex(r.characteristic) +
                       "}\\right]" + hl);
    std::string input_names;
    for (char c : letters) {
        std::string g = std::string(1, c) + "(t)";
        input_names += (input_names.empty() ? "" : ", ") + core::math(g, g);
    }
    r.result_note = "the answer is the transform " + core::math(Xs, Xs) + "; " + core::math(x, x) +
                    " needs " + input_names + ": it is the convolution of the right side " +
                    core::math(r.forcing) + " with the impulse response " + impulse +
                    (r.initial_terms.is_zero() ? "" : ", plus the response to the initial values");
    if (steps)
        r.steps.add("The time function", core::math(Xs, Xs) + " holds the transform of " +
                                             input_names + ", so " + core::math(x, x) +
                                             " has no closed form: " + r.result_note + ".");
    return r;
}

ode_result finish(ode_result r, const ex& G, const core::context& ctx, bool steps) {
    const ex& s = ctx.s();
    const std::string Xs = r.transform_name + "(s)";
    r.forcing_transform = G;
    ex X = (r.initial_terms + G) / r.characteristic;
    r.transform = GiNaC::normal(X);
    if (steps) {
        core::step& st = r.steps.add("Solve for " + core::math(Xs, Xs),
                                     "Collect " + core::math(Xs, Xs) + " on the left: " +
                                         core::math("A(s) " + Xs + " = P(s) + G(s)",
                                                    "A(s)\\," + Xs + " = P(s) + G(s)") +
                                         ".");
        core::math_line l;
        l.note("(", "\\left(") << r.characteristic;
        l.note(")*" + Xs + " = ", "\\right) " + Xs + " = ");
        ex P = GiNaC::collect(GiNaC::expand(r.initial_terms), s);
        if (!P.is_zero() || G.is_zero()) l << P;
        if (!G.is_zero()) {
            if (!P.is_zero()) l.note(" + ", " + ");
            l << G;
        }
        st.math.push_back(l);
        core::math_line l2;
        l2.note(Xs, Xs).eq() << r.transform;
        st.math.push_back(l2);
    }
    if (core::has_abstract_function(G)) return abstract_input(r, ctx, steps);
    inverse_options opt;
    opt.steps = steps;
    opt.name = r.transform_name;
    opt.time_name = r.unknown;
    r.inverse = inverse_laplace(r.transform, ctx, opt);
    auto take = [&](ode_result& x, const inverse_result& inv) {
        x.result = inv.result;
        for (const auto& st : inv.steps.steps) x.steps.steps.push_back(st);
        x.notes.insert(x.notes.end(), inv.notes.begin(), inv.notes.end());
    };
    if (r.inverse.has_result) {
        take(r, r.inverse);
        return r;
    }
    r.has_result = false;
    for (const auto& c : r.inverse.cases) {
        ode_case oc;
        oc.condition = c.condition;
        oc.condition_latex = c.condition_latex;
        oc.result = r;
        oc.result.has_result = true;
        oc.result.inverse = c.result;
        oc.result.transform = c.result.input;
        take(oc.result, c.result);
        r.cases.push_back(std::move(oc));
    }
    r.notes.insert(r.notes.end(), r.inverse.notes.begin(), r.inverse.notes.end());
    return r;
}

} // namespace

ode_result solve_ode(const std::string& equation, const std::vector<std::string>& ics,
                     core::context& ctx, bool steps,
                     const std::function<void(core::context&)>& after_parse) {
    const ex& s = ctx.s();
    std::vector<std::string> names = function_names(equation);
    if (names.empty())
        throw input_error(
            "no unknown function: write its derivatives with primes (x'') or as diff(x(t), t, n)");
    const std::string u = choose_unknown(equation, names);
    parsed_ode p = parse_equation(equation, {u}, ctx);
    ode_result r;
    r.unknown = u;
    r.transform_name =
        core::is_time_function_letter(u)
            ? std::string(1, static_cast<char>(std::toupper(static_cast<unsigned char>(u[0]))))
            : "X";
    int n = 0;
    for (const auto& [k, c] : p.coeff[u])
        if (!GiNaC::normal(c).is_zero()) n = std::max(n, k);
    if (n == 0)
        throw input_error("no derivative of " + u +
                          " in the equation: it is not a differential equation");
    r.order = n;
    for (int k = 0; k <= n; ++k) {
        auto it = p.coeff[u].find(k);
        r.coefficients.push_back(it == p.coeff[u].end() ? ex(0) : GiNaC::normal(it->second));
    }
    r.forcing = GiNaC::expand(-p.rest);
    // initial values
    std::vector<bool> given(n, false);
    r.initial.assign(n, 0);
    for (const auto& ic : ics) {
        size_t i = 0;
        while (i < ic.size() && ic[i] == ' ') ++i;
        size_t j = i;
        while (j < ic.size() && ident_char(ic[j])) ++j;
        std::string name = ic.substr(i, j - i);
        int k = 0;
        size_t q = j;
        while (q < ic.size() && (ic[q] == '\'' || ic[q] == ' ')) k += ic[q++] == '\'';
        bool form = q + 2 < ic.size() && ic[q] == '(';
        size_t close = ic.find(')', q);
        size_t eqp = ic.find('=', q);
        std::string inside =
            form && close != std::string::npos ? ic.substr(q + 1, close - q - 1) : "";
        inside.erase(std::remove(inside.begin(), inside.end(), ' '), inside.end());
        if (name.empty() || !form || inside != "0" || eqp == std::string::npos || eqp < close)
            throw parse_error("--ic " + ic +
                                  ": an initial value is written x(0)=VALUE or x'(0)=VALUE",
                              static_cast<int>(i) + 1);
        if (name != u)
            throw input_error("--ic " + ic + ": '" + name + "' is not the unknown function " + u,
                              static_cast<int>(i) + 1);
        if (k >= n)
            throw input_error("--ic " + ic + ": a differential equation of order " +
                                  std::to_string(n) + " takes initial values up to " +
                                  derivative_name(u, n - 1) + "(0)",
                              static_cast<int>(i) + 1);
        if (given[k])
            throw input_error("--ic " + ic + ": " + derivative_name(u, k) + "(0) given twice");
        core::parse_options po;
        po.where = core::domain::constants;
        po.allow_tf_ops = false;
        po.column_offset = static_cast<int>(eqp) + 1;
        ex v;
        try {
            v = core::parse(ic.substr(eqp + 1), ctx, po).value;
        } catch (const parse_error& e) {
            throw parse_error("--ic " + ic + ": " + e.what(), e.column());
        } catch (const input_error& e) {
            throw input_error("--ic " + ic + ": " + e.what(), e.column());
        }
        r.initial[k] = v;
        given[k] = true;
    }
    if (after_parse) after_parse(ctx);
    for (int k = 0; k < n; ++k)
        if (!given[k]) r.notes.push_back(derivative_name(u, k) + "(0) not given: taken as 0");
    // transform both sides with the derivative rule
    compiled_rules rules = compile_rules(builtin_rules(), ctx);
    const compiled_rule* drule = rules.property("derivative");
    if (!drule) throw std::logic_error("rules/laplace.txt has no derivative property");
    GiNaC::symbol X(r.transform_name + "(s)");
    ex lhs_s = 0;
    std::vector<ex> Lk;
    for (int k = 0; k <= n; ++k) {
        Lk.push_back(transform_of_derivative(*drule, X, r.initial, k));
        lhs_s += r.coefficients[k] * Lk.back();
    }
    lhs_s = GiNaC::expand(lhs_s);
    r.characteristic = GiNaC::collect(lhs_s.coeff(X, 1), s);
    r.initial_terms = GiNaC::collect(GiNaC::expand(-lhs_s.coeff(X, 0)), s);
    {
        // as written: highest derivative first
        core::math_line l;
        bool first = true;
        for (int k = n; k >= 0; --k) {
            ex c = r.coefficients[k];
            if (c.is_zero()) continue;
            bool neg = is_a<numeric>(c) && ex_to<numeric>(c).is_negative();
            if (!first)
                l.note(neg ? " - " : " + ", neg ? " - " : " + ");
            else if (neg)
                l.note("-", "-");
            ex a = neg ? ex(-c) : c;
            if (a.is_equal(1))
                l << p.symbols[u][k];
            else
                l << a * p.symbols[u][k];
            first = false;
        }
        l.eq() << r.forcing;
        r.equation_line = l;
    }
    if (steps) {
        core::step& st = r.steps.add("The equation", "Linear with constant coefficients, order " +
                                                         std::to_string(n) + ".");
        st.math.push_back(r.equation_line);
        for (int k = 0; k < n; ++k) {
            core::math_line ic;
            ic.note(derivative_name(u, k) + "(0)", derivative_name(u, k) + "(0)").eq()
                << r.initial[k];
            st.math.push_back(ic);
        }
        core::step& tr =
            r.steps.add("Transform both sides",
                        core::math(r.transform_name + "(s) = L[" + u + "(t)]",
                                   r.transform_name + "(s) = \\mathcal{L}[" + u + "(t)]") +
                            "; the derivative rule " +
                            core::math("L[f'] = " + drule->record->s,
                                       "\\mathcal{L}[f'] = sF(s) - f(0)") +
                            " applied k times gives " +
                            core::math("L[" + u + "^(k)]", "\\mathcal{L}[" + u + "^{(k)}]") + ".");
        core::math_line rule;
        rule.note("L[f'] = " + drule->record->s, drule->record->latex);
        tr.math.push_back(rule);
        for (int k = 1; k <= n; ++k) {
            core::math_line l2;
            l2.note("L[" + derivative_name(u, k) + "]",
                    "\\mathcal{L}\\left[" + derivative_name(u, k) + "\\right]")
                .eq();
            l2 << GiNaC::pow(s, k);
            l2.note("*" + r.transform_name + "(s)", " " + r.transform_name + "(s)");
            ex rest = GiNaC::collect(GiNaC::expand(GiNaC::pow(s, k) * X - Lk[k]), s);
            if (is_a<GiNaC::add>(rest)) {
                l2.note(" - (", " - \\left(") << rest;
                l2.note(")", "\\right)");
            } else if (!rest.is_zero()) {
                l2.note(" - ", " - ") << rest;
            }
            tr.math.push_back(l2);
        }
    }
    // the right side by the rules
    forward_result fw = laplace_transform(r.forcing, ctx, builtin_rules(), steps);
    if (steps && !r.forcing.is_zero()) {
        core::step& st = r.steps.add(
            "Transform the right side", "By the transform rules: " + [&] {
                std::string names;
                for (const auto& x : fw.rules_used) names += (names.empty() ? "" : ", ") + x;
                return names;
            }() + ".");
        core::math_line l;
        l.note("G(s)", "G(s)").eq() << (fw.has_result ? fw.result : ex(0));
        if (fw.has_result) st.math.push_back(l);
    }
    if (fw.has_result) return finish(r, fw.result, ctx, steps);
    // a shift of unknown sign on the right: one solution per case
    ode_result out = r;
    out.has_result = false;
    for (const auto& c : fw.cases) {
        ode_result sub = finish(r, c.result.result, ctx, steps);
        if (sub.has_result) {
            out.cases.push_back({c.condition, c.condition_latex, sub});
        } else {
            for (auto& cc : sub.cases) {
                cc.condition = c.condition + " & " + cc.condition;
                cc.condition_latex = c.condition_latex + ",\\ " + cc.condition_latex;
                out.cases.push_back(cc);
            }
        }
    }
    out.notes.insert(out.notes.end(), fw.notes.begin(), fw.notes.end());
    return out;
}

ode_tf ode_transfer_function(const std::string& equation, core::context& ctx) {
    const ex& s = ctx.s();
    std::vector<std::string> names = function_names(equation);
    size_t eq = equation.find('=');
    std::string left = eq == std::string::npos ? equation : equation.substr(0, eq);
    std::vector<std::string> lnames = function_names(left);
    ode_tf out;
    if (names.size() == 1 && eq != std::string::npos) {
        // a bare input on the right: u, r
        std::string right = equation.substr(eq + 1);
        for (const char* cand : {"u", "r", "x", "f", "e", "v"}) {
            if (cand == names[0]) continue;
            for (size_t i = 0; i < right.size(); ++i)
                if (right.compare(i, 1, cand) == 0 && (i == 0 || !ident_char(right[i - 1])) &&
                    (i + 1 >= right.size() || !ident_char(right[i + 1]))) {
                    names.push_back(cand);
                    break;
                }
            if (names.size() == 2) break;
        }
    }
    if (names.size() != 2)
        throw input_error(
            "tf --ode needs an output and an input function, e.g. y'' + 3*y' + 2*y = u' + u");
    out.output = !lnames.empty() ? lnames[0] : names[0];
    out.input = names[0] == out.output ? names[1] : names[0];
    parsed_ode p = parse_equation(equation, {out.output, out.input}, ctx);
    if (!GiNaC::normal(p.rest).is_zero())
        throw input_error("tf --ode: the term " + core::to_text(p.rest) + " is neither " +
                          out.output + " nor " + out.input +
                          " (a transfer function relates the two alone)");
    ex A = 0, B = 0;
    for (const auto& [k, c] : p.coeff[out.output]) A += c * GiNaC::pow(s, k);
    for (const auto& [k, c] : p.coeff[out.input]) B -= c * GiNaC::pow(s, k);
    A = GiNaC::normal(A);
    if (A.is_zero()) throw input_error("tf --ode: the output " + out.output + " does not occur");
    out.tf = B / A;
    return out;
}

namespace {

// step(...) and DiracDelta(...) replaced by their values near t0 (piecewise constant / 0)
ex freeze_switches(const ex& e, const ex& t, const numeric& t0) {
    if (core::is_heaviside(e)) {
        ex v = GiNaC::evalf(e.op(0).subs(t == t0));
        return is_a<numeric>(v) && ex_to<numeric>(v).is_positive() ? ex(1) : ex(0);
    }
    if (core::is_function(e, "DiracDelta")) return 0;
    if (e.nops() == 0 || is_a<numeric>(e)) return e;
    struct mapper : GiNaC::map_function {
        const ex& t;
        const numeric& t0;
        mapper(const ex& tt, const numeric& tz) : t(tt), t0(tz) {}
        ex operator()(const ex& x) override { return freeze_switches(x, t, t0); }
    } m(t, t0);
    return e.map(m);
}

} // namespace

core::verification verify_ode(const ode_result& r, const core::context& ctx) {
    core::verification v;
    v.done = true;
    v.what = "the solution substituted into the equation at t = 0.37, 1.13, 2.71 (40 digits)";
    const ex& t = ctx.t();
    auto check = [&](const ode_result& x) {
        if (!x.has_result) return;
        GiNaC::exmap vals;
        int idx = 0;
        for (const auto& p : ctx.parameters_in(x.result + x.forcing)) {
            core::bounds b = ctx.bounds_of(p);
            numeric val = b.lower && b.upper ? (*b.lower + *b.upper) / 2
                          : b.lower          ? *b.lower + numeric(idx + 4, 7)
                          : b.upper          ? *b.upper - numeric(idx + 4, 7)
                                             : numeric(idx + 11, 10);
            vals[p] = val;
            ++idx;
        }
        core::digits_guard digits(40);
        for (numeric t0 : {numeric(37, 100), numeric(113, 100), numeric(271, 100)}) {
            ex xf = freeze_switches(x.result.subs(vals), t, t0);
            ex g = freeze_switches(x.forcing.subs(vals), t, t0);
            ex res = -g;
            ex scale = GiNaC::abs(g);
            for (int k = 0; k <= x.order; ++k) {
                ex d = GiNaC::diff(xf, ex_to<GiNaC::symbol>(t), k);
                res += x.coefficients[k].subs(vals) * d;
                scale += GiNaC::abs(x.coefficients[k].subs(vals) * d);
            }
            ex rv = GiNaC::evalf(res.subs(t == t0)), sv = GiNaC::evalf(scale.subs(t == t0));
            if (!is_a<numeric>(rv) || !is_a<numeric>(sv)) {
                v.passed = false;
                continue;
            }
            double err = std::abs(core::to_complex(ex_to<numeric>(rv))) /
                         std::max(1.0, std::abs(core::to_complex(ex_to<numeric>(sv))));
            v.max_error = std::max(v.max_error, err);
            if (!(err <= 1e-12)) v.passed = false;
        }
    };
    if (r.has_result) check(r);
    for (const auto& c : r.cases) check(c.result);
    if (!r.has_result && r.cases.empty()) {
        // an abstract input: put a test function in for it (its transform exact), invert the
        // transform that gives and check that solution in the equation
        ode_result x = r;
        x.forcing = with_test_functions(r.forcing, ctx);
        inverse_options opt;
        opt.steps = false;
        inverse_result ir = inverse_laplace(with_test_functions(r.transform, ctx), ctx, opt);
        if (!ir.has_result) {
            v.done = false;
            v.what = "nothing checked (the transform with a test input splits into cases)";
            return v;
        }
        x.result = ir.result;
        x.has_result = true;
        check(x);
        v.what += " with the abstract input taken as " +
                  test_functions_text(core::abstract_letters(r.forcing), ctx) +
                  " (and its transform exact)";
    }
    return v;
}

} // namespace sdomain::laplace
