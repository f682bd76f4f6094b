#include "stability/conditions.h"

#include "core/print.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace sdomain::stability {

using GiNaC::ex;
using GiNaC::numeric;

namespace {
// Descending powers of the last variable; the coefficients likewise in the others.
std::string poly_print(const ex& p0, std::vector<ex> vars, bool latex) {
    ex p = GiNaC::expand(p0);
    while (!vars.empty() && !p.has(vars.back())) vars.pop_back();
    if (vars.empty()) return latex ? core::to_latex(p) : core::to_text(p);
    ex var = vars.back();
    vars.pop_back();
    if (!p.is_polynomial(var)) return latex ? core::to_latex(p) : core::to_text(p);
    int n = p.degree(var);
    std::string out;
    for (int k = n; k >= 0; --k) {
        ex c = GiNaC::collect_common_factors(p.coeff(var, k));
        if (c.is_zero()) continue;
        std::string pw = k == 0   ? ""
                         : k == 1 ? (latex ? core::to_latex(var) : core::to_text(var))
                         : latex  ? core::power_latex(var, k)
                                  : core::power_text(var, k);
        std::string term;
        bool negative = false;
        ex body = c;
        bool sum = GiNaC::is_a<GiNaC::add>(GiNaC::expand(c));
        if (GiNaC::is_a<numeric>(c) && GiNaC::ex_to<numeric>(c).is_negative()) {
            negative = true;
            body = -c;
        } else if (!sum) {
            std::string t = core::to_text(c);
            if (!t.empty() && t[0] == '-') {
                negative = true;
                body = -c;
            }
        }
        std::string bt = sum     ? poly_print(body, vars, latex)
                         : latex ? core::to_latex(body)
                                 : core::to_text(body);
        if (k > 0 && sum) bt = latex ? "\\left(" + bt + "\\right)" : "(" + bt + ")";
        if (k == 0 && sum && !bt.empty() && bt[0] == '-') {
            negative = true;
            bt = bt.substr(1);
        }
        if (k == 0)
            term = bt;
        else if (body.is_equal(1))
            term = pw;
        else
            term = bt + (latex ? " " : "*") + pw;
        if (out.empty())
            out = negative ? "-" + term : term;
        else
            out += (negative ? " - " : " + ") + term;
    }
    return out.empty() ? "0" : out;
}
} // namespace

std::string polynomial_text(const ex& p, const ex& var) {
    return poly_print(p, {var}, false);
}
std::string polynomial_latex(const ex& p, const ex& var) {
    return poly_print(p, {var}, true);
}

std::string product_text(const std::vector<ex>& factors, const ex& var, bool latex) {
    std::string out;
    for (const auto& f : factors) {
        std::string t = latex ? polynomial_latex(f, var) : polynomial_text(f, var);
        bool wrap = GiNaC::is_a<GiNaC::add>(GiNaC::expand(f));
        if (wrap) t = latex ? "\\left(" + t + "\\right)" : "(" + t + ")";
        out += out.empty() ? t : (latex ? " " : "*") + t;
    }
    return out.empty() ? "1" : out;
}

const char* relation_text(core::relation r) {
    switch (r) {
    case core::relation::gt:
        return ">";
    case core::relation::ge:
        return ">=";
    case core::relation::lt:
        return "<";
    case core::relation::le:
        return "<=";
    case core::relation::eq:
        return "==";
    case core::relation::ne:
        return "!=";
    }
    return "?";
}

namespace {
const char* relation_latex(core::relation r) {
    switch (r) {
    case core::relation::gt:
        return ">";
    case core::relation::ge:
        return "\\geq";
    case core::relation::lt:
        return "<";
    case core::relation::le:
        return "\\leq";
    case core::relation::eq:
        return "=";
    case core::relation::ne:
        return "\\neq";
    }
    return "?";
}

// Printed in descending powers of the last parameter it contains.
std::string side(const ex& e, const std::vector<ex>& params, bool latex) {
    if (GiNaC::is_a<GiNaC::add>(GiNaC::expand(e))) return poly_print(e, params, latex);
    return latex ? core::to_latex(e) : core::to_text(e);
}

void finish(condition& c, const std::vector<ex>& params) {
    // SymPy reads "x == 0" as a Python comparison (False): equations are Eq(x, 0).
    if (c.rel == core::relation::eq)
        c.text = "Eq(" + side(c.lhs, params, false) + ", " + side(c.rhs, params, false) + ")";
    else
        c.text = side(c.lhs, params, false) + " " + relation_text(c.rel) + " " +
                 side(c.rhs, params, false);
    c.latex =
        side(c.lhs, params, true) + " " + relation_latex(c.rel) + " " + side(c.rhs, params, true);
}

// Integer coefficients without content: f * scale with scale > 0.
ex primitive(const ex& f0) {
    ex f = GiNaC::expand(f0);
    numeric den = 1, num = 0;
    auto visit = [&](const ex& term) {
        numeric c = 1;
        if (GiNaC::is_a<numeric>(term))
            c = GiNaC::ex_to<numeric>(term);
        else if (GiNaC::is_a<GiNaC::mul>(term)) {
            for (const auto& x : term)
                if (GiNaC::is_a<numeric>(x)) c = c * GiNaC::ex_to<numeric>(x);
        }
        if (!c.is_rational()) return;
        den = GiNaC::lcm(den, c.denom());
        num = num.is_zero() ? GiNaC::abs(c.numer()) : GiNaC::gcd(num, c.numer());
    };
    if (GiNaC::is_a<GiNaC::add>(f))
        for (const auto& t : f) visit(t);
    else
        visit(f);
    if (num.is_zero()) return f;
    return GiNaC::expand(f * den / num);
}
} // namespace

core::relation flipped(core::relation r) {
    switch (r) {
    case core::relation::gt:
        return core::relation::lt;
    case core::relation::ge:
        return core::relation::le;
    case core::relation::lt:
        return core::relation::gt;
    case core::relation::le:
        return core::relation::ge;
    default:
        return r;
    }
}

bool holds(int sign, core::relation r) {
    switch (r) {
    case core::relation::gt:
        return sign > 0;
    case core::relation::ge:
        return sign >= 0;
    case core::relation::lt:
        return sign < 0;
    case core::relation::le:
        return sign <= 0;
    case core::relation::eq:
        return sign == 0;
    case core::relation::ne:
        return sign != 0;
    }
    return false;
}

condition polynomial_condition(const ex& f0, core::relation rel, const std::vector<ex>& params) {
    condition c;
    ex f = primitive(f0);
    // Solve for the last parameter that occurs linearly with a numeric coefficient.
    for (auto it = params.rbegin(); it != params.rend(); ++it) {
        const ex& x = *it;
        if (!f.has(x) || f.degree(x) != 1) continue;
        ex a = f.coeff(x, 1);
        if (!GiNaC::is_a<numeric>(a)) continue;
        numeric an = GiNaC::ex_to<numeric>(a);
        ex rest = f.coeff(x, 0);
        c.lhs = x;
        c.rhs = GiNaC::expand(-rest / an);
        c.rel = an.is_negative() ? flipped(rel) : rel;
        finish(c, params);
        return c;
    }
    // Otherwise a positive leading coefficient (in the parameters' order).
    ex lc = f;
    for (const auto& x : params)
        if (lc.has(x)) lc = lc.lcoeff(x);
    bool neg = GiNaC::is_a<numeric>(lc) && GiNaC::ex_to<numeric>(lc).is_negative();
    c.lhs = neg ? GiNaC::expand(-f) : f;
    c.rhs = 0;
    c.rel = neg ? flipped(rel) : rel;
    finish(c, params);
    return c;
}

condition bound_condition(const ex& param, core::relation rel, const ex& value, bool exact,
                          double approx, const std::string& value_text,
                          const std::string& value_latex) {
    condition c;
    c.lhs = param;
    c.rhs = exact ? value : ex(0);
    c.rhs_exact = exact;
    c.rhs_value = approx;
    c.rel = rel;
    c.text = rel == core::relation::eq
                 ? "Eq(" + core::to_text(param) + ", " + value_text + ")"
                 : core::to_text(param) + " " + relation_text(rel) + " " + value_text;
    c.latex = core::to_latex(param) + " " + relation_latex(rel) + " " + value_latex;
    return c;
}

bool holds_at(const condition& c, const GiNaC::exmap& point) {
    if (c.text == "False") return false;
    auto value = [&](const ex& e) {
        ex v = GiNaC::evalf(e.subs(point));
        return GiNaC::is_a<numeric>(v) ? GiNaC::ex_to<numeric>(v).to_double() : std::nan("");
    };
    double l = value(c.lhs), r = c.rhs_exact ? value(c.rhs) : c.rhs_value;
    double d = l - r;
    int sg = d > 0 ? 1 : (d < 0 ? -1 : 0);
    return holds(sg, c.rel);
}

condition expression_condition(const ex& lhs, core::relation rel) {
    condition c;
    c.lhs = lhs;
    c.rhs = 0;
    c.rel = rel;
    c.text = core::to_text(lhs) + " " + relation_text(rel) + " 0";
    c.latex = core::to_latex(lhs) + " " + relation_text(rel) + " 0";
    return c;
}

condition false_condition() {
    condition c;
    c.lhs = 0;
    c.rhs = 0;
    c.rel = core::relation::ne;
    c.text = "False";
    c.latex = "\\text{False}";
    return c;
}

cover minimal_cover(const std::vector<std::vector<char>>& truth, const std::vector<char>& stable,
                    const std::vector<char>& care, const std::vector<int>& cost, long node_budget) {
    cover out;
    size_t na = truth.size(), ne = stable.size();
    // Qualifying atoms: true on every stable element.
    std::vector<int> atoms;
    for (size_t a = 0; a < na; ++a) {
        bool ok = true;
        for (size_t e = 0; e < ne && ok; ++e)
            if (care[e] && stable[e] && !truth[a][e]) ok = false;
        if (ok) atoms.push_back(static_cast<int>(a));
    }
    std::vector<int> targets; // unstable elements to exclude
    for (size_t e = 0; e < ne; ++e)
        if (care[e] && !stable[e]) targets.push_back(static_cast<int>(e));
    // killers[t]: qualifying atoms false on target t
    std::vector<std::vector<int>> killers(targets.size());
    for (size_t t = 0; t < targets.size(); ++t) {
        for (int a : atoms)
            if (!truth[a][targets[t]]) killers[t].push_back(a);
        if (killers[t].empty()) return out; // not expressible as a conjunction
        std::sort(killers[t].begin(), killers[t].end(),
                  [&](int x, int y) { return cost[x] < cost[y]; });
    }
    out.found = true;
    if (targets.empty()) return out;

    // Greedy start (an upper bound), then branch and bound on (size, cost).
    std::vector<char> killed(targets.size(), 0);
    std::vector<int> best;
    {
        std::vector<char> k = killed;
        size_t left = targets.size();
        while (left > 0) {
            int pick = -1;
            double best_score = -1;
            for (int a : atoms) {
                int n = 0;
                for (size_t t = 0; t < targets.size(); ++t)
                    if (!k[t] && !truth[a][targets[t]]) ++n;
                double score = n / (1.0 + cost[a] * 1e-3);
                if (n > 0 && score > best_score) {
                    best_score = score;
                    pick = a;
                }
            }
            best.push_back(pick);
            for (size_t t = 0; t < targets.size(); ++t)
                if (!k[t] && !truth[pick][targets[t]]) {
                    k[t] = 1;
                    --left;
                }
        }
    }
    auto total = [&](const std::vector<int>& v) {
        long c = 0;
        for (int a : v) c += cost[a];
        return c;
    };
    long best_cost = total(best);
    std::vector<int> current;
    long nodes = 0;
    bool exhausted = false;
    std::function<void(long)> search = [&](long cur_cost) {
        if (++nodes > node_budget) {
            exhausted = true;
            return;
        }
        // the uncovered target with the fewest killers
        int pick = -1;
        size_t fewest = std::numeric_limits<size_t>::max();
        for (size_t t = 0; t < targets.size(); ++t) {
            if (killed[t]) continue;
            if (killers[t].size() < fewest) {
                fewest = killers[t].size();
                pick = static_cast<int>(t);
            }
        }
        if (pick < 0) {
            if (current.size() < best.size() ||
                (current.size() == best.size() && cur_cost < best_cost)) {
                best = current;
                best_cost = cur_cost;
            }
            return;
        }
        if (current.size() + 1 > best.size()) return;
        for (int a : killers[pick]) {
            if (current.size() + 1 == best.size() && cur_cost + cost[a] >= best_cost) continue;
            std::vector<size_t> newly;
            for (size_t t = 0; t < targets.size(); ++t)
                if (!killed[t] && !truth[a][targets[t]]) {
                    killed[t] = 1;
                    newly.push_back(t);
                }
            current.push_back(a);
            search(cur_cost + cost[a]);
            current.pop_back();
            for (size_t t : newly) killed[t] = 0;
            if (exhausted) return;
        }
    };
    search(0);
    out.chosen = best;
    out.minimal = !exhausted;
    return out;
}

} // namespace sdomain::stability
