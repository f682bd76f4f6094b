// The driver of the inverse transform: delay groups, normalisation of the factors under
// the assumptions, and the parametric case split.
#include "laplace/inverse.h"

#include "core/digits.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/qpoly.h"
#include "core/sign.h"
#include "laplace/inverse_detail.h"

#include <algorithm>
#include <optional>

namespace sdomain::laplace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace detail {

bool known_zero_reduced(const ex& e, const core::context& ctx) {
    return decide_sign(e, ctx).sign == 0;
}

bool known_nonzero_reduced(const ex& e, const core::context& ctx) {
    if (core::known_nonzero(e, ctx)) return true;
    ex nd = GiNaC::numer_denom(GiNaC::normal(e));
    if (nd.op(0).is_zero()) return false;
    std::vector<std::pair<ex, int>> parts;
    product_parts(factor_or_self(nd.op(0)), 1, parts);
    for (const auto& [g, k] : parts) {
        if (is_a<numeric>(g)) continue;
        if (!core::known_nonzero(g, ctx)) return false;
    }
    return true;
}

} // namespace detail

namespace {

using detail::work_group;

bool has_exp_of(const ex& e, const ex& s) {
    if (core::is_function(e, "exp") && e.has(s)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_exp_of(e.op(i), s)) return true;
    return false;
}

// A rational function of s and the parameters: numbers, symbols, sums, products and integer
// powers (and, with delays_ok, exp(...) of an expression in s: the delays).
bool rational_expr(const ex& e, const ex& s, bool delays_ok) {
    if (is_a<numeric>(e) || is_a<GiNaC::symbol>(e)) return true; // (floats: as before)
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
        for (const auto& x : e)
            if (!rational_expr(x, s, delays_ok)) return false;
        return true;
    }
    if (is_a<GiNaC::power>(e))
        return is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer() &&
               rational_expr(e.op(0), s, delays_ok);
    return delays_ok && core::is_function(e, "exp") && e.has(s);
}

// Rational in s, whatever the parts free of s are.
bool rational_in_s(const ex& e, const ex& s) {
    if (!e.has(s) || is_a<GiNaC::symbol>(e)) return true;
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
        for (const auto& x : e)
            if (!rational_in_s(x, s)) return false;
        return true;
    }
    return is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1)) &&
           ex_to<numeric>(e.op(1)).is_integer() && rational_in_s(e.op(0), s);
}

// A factor of a term that is a constant of the transform: free of s, not rational.
bool constant_factor(const ex& f, const ex& s) {
    return !f.has(s) && !rational_expr(f, s, false);
}

// One term of a sum: its exp(a*s + b) factors give the delay -a, its constant factors the
// constant c; the rest is returned.
ex strip_exps(const ex& term, const ex& s, ex& a, ex& c) {
    ex rest = 1;
    auto take = [&](const ex& f) {
        ex base = f, k = 1;
        if (is_a<GiNaC::power>(f) && core::is_function(f.op(0), "exp") && is_a<numeric>(f.op(1))) {
            base = f.op(0);
            k = f.op(1);
        }
        if (core::is_function(base, "exp") && base.has(s)) {
            ex arg = GiNaC::expand(base.op(0));
            if (!arg.is_polynomial(s) || arg.degree(s) != 1)
                throw unsupported_error("exp(" + core::to_text(base.op(0)) +
                                        ") is not a delay exp(-T*s): only rational functions times "
                                        "delays are supported");
            a += k * arg.coeff(s, 1);
            ex b = arg.coeff(s, 0);
            if (!b.is_zero()) c *= GiNaC::exp(k * b);
            return;
        }
        if (has_exp_of(f, s))
            throw unsupported_error(
                "F(s) is not a sum of delayed rational functions (exp(...s...) inside " +
                core::to_text(f) + "); periodic or other transcendental forms are not supported");
        if (constant_factor(f, s))
            c *= f;
        else
            rest *= f;
    };
    if (is_a<GiNaC::mul>(term))
        for (const auto& f : term) take(f);
    else
        take(term);
    return rest;
}

// F as a sum of groups c * exp(-T*s) * R(s), one per delay T and constant c.
std::vector<work_group> split_groups(const ex& F, const core::context& ctx) {
    const ex& s = ctx.s();
    std::vector<work_group> groups;
    if (rational_expr(F, s, false)) {
        groups.push_back({0, F, {}});
    } else {
        // the groups of several delays in the order the sum prints, not GiNaC's hash order
        for (const auto& term : core::terms_in_print_order(GiNaC::expand(F))) {
            ex a = 0, c = 1;
            ex rest = strip_exps(term, s, a, c);
            ex T = GiNaC::normal(-a);
            bool found = false;
            for (auto& g : groups)
                if (GiNaC::normal(g.T - T).is_zero() && GiNaC::normal(g.c - c).is_zero()) {
                    g.R += rest;
                    found = true;
                    break;
                }
            if (!found) groups.push_back({T, rest, {}, c});
        }
        std::stable_sort(groups.begin(), groups.end(),
                         [](const work_group& x, const work_group& y) {
                             return x.T.is_zero() && !y.T.is_zero();
                         });
    }
    // what is left must be rational in s and in the parameters
    for (const auto& g : groups) {
        if (!rational_in_s(g.R, s))
            throw unsupported_error("F(s) is not a sum of rational functions of s times delays "
                                    "exp(-T*s) and constants");
        if (auto bad = core::irrational_parameter_part(g.R, ctx))
            throw unsupported_error(core::to_text(*bad) +
                                    " enters F(s) other than as a constant factor; parameters "
                                    "must enter rationally (name it as a new parameter)");
    }
    return groups;
}

} // namespace

bool constant_factors_split(const ex& F, const core::context& ctx) {
    try {
        split_groups(F, ctx);
    } catch (const unsupported_error&) {
        return false;
    }
    return !F.has(ctx.t());
}

namespace {

// --- normalising the factors under the assumptions -------------------------------------

ex linear_pole(const den_factor& f) {
    return GiNaC::normal(-f.coeffs[0]);
}

ex quad_disc(const den_factor& f) {
    return GiNaC::normal(f.coeffs[1] * f.coeffs[1] - 4 * f.coeffs[0]);
}

den_factor linear_factor(const ex& pole, int m) {
    den_factor d;
    d.coeffs = {GiNaC::normal(-pole), 1};
    d.multiplicity = m;
    return d;
}

// Merge factors that the assumptions make equal, split quadratics that become squares or
// share a root with a linear factor. Only for parametric factors.
void normalise(factored_rational& fr, const core::context& ctx) {
    if (fr.rational) return;
    bool changed = true;
    int guard = 0;
    while (changed && guard++ < 100) {
        changed = false;
        auto& den = fr.den;
        for (size_t i = 0; i < den.size() && !changed; ++i) {
            if (den[i].degree() != 2) continue;
            if (detail::decide_sign(quad_disc(den[i]), ctx).sign == 0) {
                ex p = GiNaC::normal(-den[i].coeffs[1] / 2);
                den[i] = linear_factor(p, 2 * den[i].multiplicity);
                changed = true;
                break;
            }
            for (size_t j = 0; j < den.size(); ++j) {
                if (den[j].degree() != 1) continue;
                ex p = linear_pole(den[j]);
                ex v = GiNaC::normal(p * p + den[i].coeffs[1] * p + den[i].coeffs[0]);
                if (detail::known_zero_reduced(v, ctx)) {
                    ex other = GiNaC::normal(-den[i].coeffs[1] - p);
                    int m = den[i].multiplicity;
                    den[i] = linear_factor(p, m);
                    den.push_back(linear_factor(other, m));
                    changed = true;
                    break;
                }
            }
        }
        for (size_t i = 0; i < den.size() && !changed; ++i)
            for (size_t j = i + 1; j < den.size() && !changed; ++j) {
                if (den[i].degree() != den[j].degree()) continue;
                bool same = true;
                for (int k = 0; k < den[i].degree() && same; ++k)
                    same = detail::known_zero_reduced(den[i].coeffs[k] - den[j].coeffs[k], ctx) ||
                           GiNaC::normal(den[i].coeffs[k] - den[j].coeffs[k]).is_zero();
                if (same) {
                    den[i].multiplicity += den[j].multiplicity;
                    den.erase(den.begin() + static_cast<long>(j));
                    changed = true;
                }
            }
    }
}

// --- branch points -------------------------------------------------------------------------

struct branch_option {
    std::string cond, cond_latex;
    std::vector<core::assumption> assume;
    GiNaC::exmap subs;
};

std::string rel_text(core::relation r) {
    switch (r) {
    case core::relation::lt:
        return " < ";
    case core::relation::le:
        return " <= ";
    case core::relation::gt:
        return " > ";
    case core::relation::ge:
        return " >= ";
    case core::relation::eq:
        return " == ";
    default:
        return " != ";
    }
}

std::string rel_latex(core::relation r) {
    switch (r) {
    case core::relation::lt:
        return " < ";
    case core::relation::le:
        return " \\leq ";
    case core::relation::gt:
        return " > ";
    case core::relation::ge:
        return " \\geq ";
    case core::relation::eq:
        return " = ";
    default:
        return " \\neq ";
    }
}

branch_option make_option(const ex& lhs, core::relation r, const ex& rhs) {
    branch_option o;
    o.cond = core::to_text(lhs) + rel_text(r) + core::to_text(rhs);
    o.cond_latex = core::to_latex(lhs) + rel_latex(r) + core::to_latex(rhs);
    o.assume.push_back({GiNaC::expand(lhs - rhs), r, o.cond});
    return o;
}

// A parameter in which g is linear with a coefficient that does not vanish: g = 0 <=> p = sol.
bool solve_linear(const ex& g, const core::context& ctx, ex& p, ex& sol) {
    for (const auto& q : ctx.parameters_in(g)) {
        ex e = GiNaC::expand(g);
        if (e.degree(q) != 1) continue;
        ex c1 = e.coeff(q, 1), c0 = e.coeff(q, 0);
        if (!core::known_nonzero(c1, ctx)) continue;
        p = q;
        sol = GiNaC::normal(-c0 / c1);
        return true;
    }
    return false;
}

// True when every group is unchanged by p -> -p: the answer depends on p only through p^2.
bool even_in(const std::vector<work_group>& groups, const ex& p) {
    for (const auto& g : groups) {
        GiNaC::exmap m{{p, -p}};
        if (!GiNaC::normal(g.R.subs(m) - g.R).is_zero()) return false;
        if (!GiNaC::normal(g.T.subs(m) - g.T).is_zero()) return false;
        if (!GiNaC::normal(g.c.subs(m) - g.c).is_zero()) return false;
    }
    return true;
}

// Options for "g == 0 or not" (factor g of a difference of poles, a resultant, or of a
// discriminant that vanishes when the roots coincide). When F depends on the solved
// parameter p only through p^2 and g(-p) is another factor (a - b and a + b of a^2 - b^2),
// the two coincidences are one: the condition is p^2 == sol^2, and p = sol represents it.
std::vector<branch_option> coincidence_options(const ex& g, const core::context& ctx,
                                               const std::vector<work_group>& groups) {
    ex p, sol;
    std::vector<branch_option> out;
    if (solve_linear(g, ctx, p, sol)) {
        ex mirror = GiNaC::expand(g.subs(GiNaC::exmap{{p, -p}}));
        bool paired = !sol.is_zero() && !GiNaC::normal(mirror - GiNaC::expand(g)).is_zero() &&
                      !GiNaC::normal(mirror + GiNaC::expand(g)).is_zero() && even_in(groups, p) &&
                      !core::known_nonzero(mirror, ctx);
        branch_option ne, eq;
        if (paired) {
            ex p2 = GiNaC::pow(p, 2), sol2 = GiNaC::normal(GiNaC::pow(sol, 2));
            ne = make_option(p2, core::relation::ne, sol2);
            ne.assume = {{GiNaC::expand(g), core::relation::ne, ne.cond},
                         {mirror, core::relation::ne, ne.cond}};
            eq.cond = core::to_text(p2) + " == " + core::to_text(sol2);
            eq.cond_latex = core::to_latex(p2) + " = " + core::to_latex(sol2);
        } else {
            ne = make_option(p, core::relation::ne, sol);
            ne.assume = {{GiNaC::expand(g), core::relation::ne, ne.cond}};
            eq.cond = core::to_text(p) + " == " + core::to_text(sol);
            eq.cond_latex = core::to_latex(p) + " = " + core::to_latex(sol);
        }
        eq.subs[p] = sol;
        out.push_back(ne);
        out.push_back(eq);
    } else {
        out.push_back(make_option(g, core::relation::ne, 0));
        out.push_back(make_option(g, core::relation::eq, 0));
    }
    return out;
}

// Options for the sign of E (a discriminant's deciding factor).
std::vector<branch_option> sign_options(const ex& E, const core::context& ctx) {
    std::vector<branch_option> out;
    auto params = ctx.parameters_in(E);
    if (params.size() == 1) {
        const ex& p = params[0];
        // coefficients beyond Q (pi, radicals): no sign cases from root isolation
        if (auto rational = core::qpoly::rational_from_expr(GiNaC::expand(E), p)) {
            const core::qpoly& q = *rational;
            core::bounds b = ctx.bounds_of(p);
            const numeric* lo = b.lower ? &*b.lower : nullptr;
            const numeric* hi = b.upper ? &*b.upper : nullptr;
            auto roots = core::isolate_real_roots_in(q, lo, hi);
            bool closed_lo = lo && !b.lower_open && q.eval(*lo).is_zero();
            bool closed_hi = hi && !b.upper_open && q.eval(*hi).is_zero();
            std::vector<ex> vals;
            bool ok = roots.size() <= 3 && !closed_lo && !closed_hi;
            for (auto& r : roots) {
                bool exact = false;
                ex v = r.exact(&exact);
                if (!exact) ok = false;
                vals.push_back(v);
            }
            if (ok && !roots.empty()) {
                // intervals between the roots, and the roots themselves
                for (size_t i = 0; i <= roots.size(); ++i) {
                    numeric sample;
                    if (i == 0) {
                        roots[0].refine(numeric(1, 1000));
                        sample = lo ? (*lo + roots[0].lo) / 2 : roots[0].lo - 1;
                        if (lo && roots[0].lo <= *lo) sample = (*lo + roots[0].hi) / 2;
                    } else if (i == roots.size()) {
                        roots[i - 1].refine(numeric(1, 1000));
                        sample = hi ? (*hi + roots[i - 1].hi) / 2 : roots[i - 1].hi + 1;
                    } else {
                        roots[i - 1].refine(numeric(1, 1000));
                        roots[i].refine(numeric(1, 1000));
                        sample = (roots[i - 1].hi + roots[i].lo) / 2;
                    }
                    int sg = q.sign_at(sample);
                    branch_option o;
                    std::string t, l;
                    if (i == 0) {
                        t = core::to_text(p) + " < " + core::to_text(vals[0]);
                        l = core::to_latex(p) + " < " + core::to_latex(vals[0]);
                    } else if (i == roots.size()) {
                        t = core::to_text(p) + " > " + core::to_text(vals[i - 1]);
                        l = core::to_latex(p) + " > " + core::to_latex(vals[i - 1]);
                    } else {
                        t = core::to_text(vals[i - 1]) + " < " + core::to_text(p) + " < " +
                            core::to_text(vals[i]);
                        l = core::to_latex(vals[i - 1]) + " < " + core::to_latex(p) + " < " +
                            core::to_latex(vals[i]);
                    }
                    o.cond = t;
                    o.cond_latex = l;
                    o.assume.push_back(
                        {GiNaC::expand(E), sg > 0 ? core::relation::gt : core::relation::lt, t});
                    if (i > 0) o.assume.push_back({p - vals[i - 1], core::relation::gt, t});
                    if (i < roots.size()) o.assume.push_back({p - vals[i], core::relation::lt, t});
                    out.push_back(o);
                    if (i < roots.size()) {
                        branch_option z;
                        z.cond = core::to_text(p) + " == " + core::to_text(vals[i]);
                        z.cond_latex = core::to_latex(p) + " = " + core::to_latex(vals[i]);
                        z.subs[p] = vals[i];
                        out.push_back(z);
                    }
                }
                // order: as the parameter increases
                return out;
            }
        }
    }
    out.push_back(make_option(E, core::relation::lt, 0));
    ex p, sol;
    if (solve_linear(E, ctx, p, sol)) {
        branch_option z;
        z.cond = core::to_text(p) + " == " + core::to_text(sol);
        z.cond_latex = core::to_latex(p) + " = " + core::to_latex(sol);
        z.subs[p] = sol;
        out.push_back(z);
    } else {
        out.push_back(make_option(E, core::relation::eq, 0));
    }
    out.push_back(make_option(E, core::relation::gt, 0));
    return out;
}

// The first question the assumptions leave open, if any.
std::optional<std::vector<branch_option>> find_branch(const std::vector<work_group>& groups,
                                                      const core::context& ctx,
                                                      const inverse_options& opt) {
    for (const auto& g : groups) {
        const auto& den = g.fr.den;
        if (g.fr.rational) continue;
        for (const auto& f : den)
            if (f.degree() >= 3)
                throw unsupported_error(
                    "the factor " + core::to_text(f.expr(ctx.s())) + " of degree " +
                    std::to_string(f.degree()) +
                    " has symbolic coefficients: partial fractions need its roots, and the "
                    "inverse transform takes factors of degree 1 and 2 only when the "
                    "coefficients are symbolic (give the parameters values, or factor it)");
        // The questions are asked in an order fixed by the printed factors, not by GiNaC's
        // term order (which follows the history of symbol creation), so that the cases read
        // the same in every run: a before b.
        auto least = [](const std::vector<ex>& xs) -> std::optional<ex> {
            std::optional<ex> best;
            std::string bt;
            for (const auto& x : xs) {
                std::string t = core::to_text(x);
                if (!best || t < bt) {
                    best = x;
                    bt = t;
                }
            }
            return best;
        };
        std::vector<size_t> order(den.size());
        std::vector<std::string> texts(den.size());
        for (size_t i = 0; i < den.size(); ++i) {
            order[i] = i;
            texts[i] = core::to_text(den[i].expr(ctx.s()));
        }
        std::stable_sort(order.begin(), order.end(),
                         [&](size_t x, size_t y) { return texts[x] < texts[y]; });
        std::vector<int> dsign(den.size(), 2);
        for (size_t i : order) {
            if (den[i].degree() != 2) continue;
            detail::sign_decision d = detail::decide_sign(quad_disc(den[i]), ctx);
            dsign[i] = d.sign;
            // A sign decided only by taking an even factor as non-zero (-4 b^2 < 0 for
            // b != 0): where that factor vanishes the two roots coincide (s^2 + b^2 -> s^2,
            // a pole pair hitting the origin), so that value is a case of its own.
            std::vector<ex> open;
            for (const auto& z : d.nonzero)
                if (!core::known_nonzero(z, ctx)) open.push_back(z);
            if (auto z = least(open)) return coincidence_options(*z, ctx, groups);
            if (d.sign == 2 && opt.time_domain) return sign_options(d.reduced, ctx);
        }
        auto first_open_factor = [&](const ex& v) -> std::optional<ex> {
            if (detail::known_nonzero_reduced(v, ctx)) return std::nullopt;
            ex nd = GiNaC::numer_denom(GiNaC::normal(v));
            std::vector<std::pair<ex, int>> parts;
            detail::product_parts(detail::factor_or_self(nd.op(0)), 1, parts);
            std::vector<ex> open;
            for (const auto& [h, k] : parts)
                if (!is_a<numeric>(h) && !core::known_nonzero(h, ctx)) open.push_back(h);
            if (auto h = least(open)) return h;
            return GiNaC::normal(v);
        };
        for (size_t oi = 0; oi < order.size(); ++oi)
            for (size_t oj = oi + 1; oj < order.size(); ++oj) {
                size_t i = order[oi], j = order[oj];
                const den_factor &a = den[i], &b = den[j];
                std::optional<ex> open;
                if (a.degree() == 1 && b.degree() == 1) {
                    open = first_open_factor(linear_pole(a) - linear_pole(b));
                } else if (a.degree() + b.degree() == 3) {
                    const den_factor& q = a.degree() == 2 ? a : b;
                    const den_factor& l = a.degree() == 1 ? a : b;
                    int qs = dsign[a.degree() == 2 ? i : j];
                    if (qs == -1) continue; // complex roots never meet a real pole
                    ex p = linear_pole(l);
                    open = first_open_factor(p * p + q.coeffs[1] * p + q.coeffs[0]);
                } else {
                    ex res;
                    try {
                        res = GiNaC::resultant(a.expr(ctx.s()), b.expr(ctx.s()), ctx.s());
                    } catch (const input_error&) {
                        throw;
                    } catch (const std::invalid_argument&) {
                        throw unsupported_error("cannot decide whether " +
                                                core::to_text(a.expr(ctx.s())) + " and " +
                                                core::to_text(b.expr(ctx.s())) + " share a root");
                    }
                    open = first_open_factor(res);
                }
                if (open) return coincidence_options(*open, ctx, groups);
            }
    }
    return std::nullopt;
}

struct solver {
    const inverse_options& opt;
    int leaves = 0;

    inverse_result solve(std::vector<work_group> groups, const core::context& ctx, int depth) {
        for (auto& g : groups) {
            g.fr = factor_rational(g.R, ctx);
            normalise(g.fr, ctx);
        }
        auto branch = find_branch(groups, ctx, opt);
        if (!branch) {
            if (++leaves > opt.max_cases)
                throw unsupported_error(
                    "the answer splits into more than " + std::to_string(opt.max_cases) +
                    " parameter cases; add assumptions (--assume) to narrow it");
            return detail::leaf_result(groups, ctx, opt);
        }
        if (depth > 12)
            throw unsupported_error("too many nested parameter cases; add assumptions (--assume)");
        inverse_result r;
        r.has_result = false;
        for (const auto& o : *branch) {
            core::context sub = ctx;
            try {
                for (const auto& a : o.assume) sub.add_assumption(a);
                // a substituted parameter carries its assumptions over to what replaces it
                // (b < 0 with b = -a^2 says -a^2 < 0); a false one rules the case out
                bool possible = true;
                for (const auto& a : ctx.assumptions()) {
                    if (o.subs.empty()) break;
                    ex e = GiNaC::expand(a.expr.subs(o.subs));
                    if (e.is_equal(GiNaC::expand(a.expr))) continue;
                    if (is_a<numeric>(e)) {
                        const numeric& v = ex_to<numeric>(e);
                        bool holds = a.rel == core::relation::lt   ? v.is_negative()
                                     : a.rel == core::relation::le ? !v.is_positive()
                                     : a.rel == core::relation::gt ? v.is_positive()
                                     : a.rel == core::relation::ge ? !v.is_negative()
                                     : a.rel == core::relation::eq ? v.is_zero()
                                                                   : !v.is_zero();
                        if (!holds) possible = false;
                        continue;
                    }
                    sub.add_assumption({e, a.rel, a.text});
                }
                if (!possible) continue;
            } catch (const input_error&) {
                continue; // contradicts the assumptions: the case cannot occur
            }
            std::vector<work_group> gs = groups;
            if (!o.subs.empty())
                for (auto& g : gs) {
                    g.R = g.R.subs(o.subs);
                    g.T = g.T.subs(o.subs);
                    g.c = g.c.subs(o.subs);
                }
            inverse_result c = solve(gs, sub, depth + 1);
            bool restricted =
                std::any_of(o.assume.begin(), o.assume.end(),
                            [](const core::assumption& a) { return a.rel == core::relation::eq; });
            if (c.has_result) {
                inverse_case ic;
                ic.condition = o.cond;
                ic.condition_latex = o.cond_latex;
                ic.result = std::move(c);
                ic.restricted = restricted;
                r.cases.push_back(std::move(ic));
            } else {
                for (auto& cc : c.cases) {
                    cc.condition = o.cond + " & " + cc.condition;
                    cc.condition_latex = o.cond_latex + ",\\ " + cc.condition_latex;
                    cc.restricted = cc.restricted || restricted;
                    r.cases.push_back(std::move(cc));
                }
            }
        }
        r.exact = true;
        for (const auto& c : r.cases) r.exact = r.exact && c.result.exact;
        return r;
    }
};

} // namespace

inverse_result inverse_laplace(const ex& F, const core::context& ctx, const inverse_options& opt) {
    const ex& s = ctx.s();
    if (F.has(ctx.t())) throw input_error("F(s) cannot contain t");
    std::vector<work_group> groups = split_groups(F, ctx);
    std::vector<std::string> conditions;
    std::vector<std::string> notes;
    for (auto& g : groups) {
        if (g.T.is_zero()) continue;
        core::sign sg = core::sign_of(g.T, ctx);
        if (sg == core::sign::negative)
            throw unsupported_error("exp(" + core::to_text(GiNaC::expand(-g.T * s)) +
                                    ") is a time advance: F(s) has no causal inverse (only delays "
                                    "exp(-T*s) with T >= 0)");
        if (sg != core::sign::positive && sg != core::sign::nonnegative && sg != core::sign::zero) {
            conditions.push_back(core::to_text(g.T) + " >= 0");
            ex advance = GiNaC::exp(GiNaC::expand(-g.T * s));
            notes.push_back("the delay " + core::math(g.T) + " is taken as " +
                            core::math(core::to_display(g.T) + " >= 0",
                                       core::to_latex(g.T) + " \\ge 0") +
                            " (for " +
                            core::math(core::to_display(g.T) + " < 0", core::to_latex(g.T) + " < 0") +
                            ", " + core::math(advance) +
                            " would be a time advance with no causal inverse)");
        }
    }
    solver sv{opt};
    inverse_result r = sv.solve(groups, ctx, 0);
    r.input = F;
    auto add_context = [&](inverse_result& x) {
        x.conditions.insert(x.conditions.begin(), conditions.begin(), conditions.end());
        x.notes.insert(x.notes.begin(), notes.begin(), notes.end());
    };
    add_context(r);
    for (auto& c : r.cases) add_context(c.result);
    if (!r.has_result)
        r.notes.push_back(
            "the answer depends on the parameters: " + std::to_string(r.cases.size()) +
            " cases (every branch is listed; add " + core::code("--assume") +
            " to select one)");
    return r;
}

namespace {

numeric sample_value(const core::bounds& b, int k) {
    numeric step(k + 3, 7);
    if (b.lower && b.upper) return *b.lower + (*b.upper - *b.lower) * numeric(k + 2, 2 * k + 5);
    if (b.lower) return *b.lower + step;
    if (b.upper) return *b.upper - step;
    return numeric(11, 10) + step;
}

void verify_one(const inverse_result& r, const core::context& ctx, core::verification& v) {
    const ex& s = ctx.s();
    ex both = r.input + r.expansion;
    GiNaC::exmap vals;
    int k = 0;
    for (const auto& p : ctx.parameters_in(both)) vals[p] = sample_value(ctx.bounds_of(p), k++);
    core::digits_guard digits(40);
    for (int i = 0; i < 4; ++i) {
        ex z = numeric(7 + 3 * i, 10) + GiNaC::I * numeric(4 + 2 * i, 10);
        GiNaC::exmap m = vals;
        m[s] = z;
        ex a = GiNaC::evalf(r.input.subs(m)), b = GiNaC::evalf(r.expansion.subs(m));
        if (!is_a<numeric>(a) || !is_a<numeric>(b)) {
            v.passed = false;
            continue;
        }
        double da = std::abs(core::to_complex(ex_to<numeric>(a))),
               err = std::abs(core::to_complex(ex_to<numeric>(a - b)));
        double rel = err / std::max(1.0, da);
        v.max_error = std::max(v.max_error, rel);
        if (!(rel <= 1e-25)) v.passed = false;
    }
}

} // namespace

core::verification verify_expansion(const inverse_result& r, const core::context& ctx) {
    core::verification v;
    v.done = true;
    v.what = "partial fractions recombined against F(s) at 4 complex points (40 digits)";
    if (r.has_result) {
        verify_one(r, ctx, v);
    } else {
        int checked = 0;
        for (const auto& c : r.cases) {
            if (c.restricted) continue;
            verify_one(c.result, ctx, v);
            ++checked;
        }
        if (checked < static_cast<int>(r.cases.size()))
            v.what += "; cases holding only on an equation not sampled";
    }
    return v;
}

} // namespace sdomain::laplace
