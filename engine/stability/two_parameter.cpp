#include "stability/two_parameter.h"

#include "stability/conditions.h"
#include "stability/hurwitz.h"
#include "stability/isolation.h"

#include "core/deadline.h"
#include "core/expr_util.h"
#include "core/context.h"

#include <algorithm>

namespace sdomain::stability {

using core::qpoly;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool rational_poly_walk(const ex& e, const std::vector<ex>& params) {
    if (GiNaC::is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e).is_rational();
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
        for (const auto& p : params)
            if (e.is_equal(p)) return true;
        return false;
    }
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        for (size_t i = 0; i < e.nops(); ++i)
            if (!rational_poly_walk(e.op(i), params)) return false;
        return true;
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const ex& x = e.op(1);
        return GiNaC::is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_pos_integer() &&
               rational_poly_walk(e.op(0), params);
    }
    return false;
}

ex leading_coefficient(const ex& f, const std::vector<ex>& params) {
    ex lc = GiNaC::expand(f);
    for (const auto& x : params)
        if (lc.has(x) && lc.is_polynomial(x)) lc = lc.lcoeff(x); // not for a^b or sqrt(a)
    return lc;
}

// f / (content * sign): integer coefficients, no content, positive leading coefficient.
ex normalised(const ex& b, const std::vector<ex>& params, numeric& scale) {
    ex f = GiNaC::expand(b);
    numeric den = 1, num = 0;
    auto visit = [&](const ex& term) {
        numeric c = 1;
        if (GiNaC::is_a<numeric>(term))
            c = GiNaC::ex_to<numeric>(term);
        else if (GiNaC::is_a<GiNaC::mul>(term))
            for (const auto& x : term)
                if (GiNaC::is_a<numeric>(x)) c = c * GiNaC::ex_to<numeric>(x);
        den = GiNaC::lcm(den, c.denom());
        num = num.is_zero() ? GiNaC::abs(c.numer()) : GiNaC::gcd(num, c.numer());
    };
    if (GiNaC::is_a<GiNaC::add>(f))
        for (const auto& t : f) visit(t);
    else
        visit(f);
    numeric k = den / num; // f * k has integer coefficients without content
    ex lc = leading_coefficient(f, params);
    if (GiNaC::is_a<numeric>(lc) && GiNaC::ex_to<numeric>(lc).is_negative()) k = -k;
    scale = k.inverse();
    return GiNaC::expand(f * k);
}

// Univariate in x over Q (after substitution) as a qpoly.
qpoly as_qpoly(const ex& e, const ex& x) {
    return qpoly::from_expr(GiNaC::expand(e), x);
}

int sign_of_numeric(const ex& e) {
    numeric v = GiNaC::ex_to<numeric>(e);
    return v.is_zero() ? 0 : (v.is_positive() ? 1 : -1);
}

} // namespace

bool is_rational_polynomial(const ex& e, const std::vector<ex>& params) {
    return rational_poly_walk(GiNaC::expand(e), params);
}

std::vector<ex> parameter_factors(const ex& e, const std::vector<ex>& params,
                                  std::vector<int>* mult, numeric* unit) {
    std::vector<ex> out;
    if (mult) mult->clear();
    numeric u = 1;
    ex f = core::factor_or_self(GiNaC::expand(e));
    auto take = [&](const ex& g) {
        ex b = g;
        int m = 1;
        if (GiNaC::is_a<GiNaC::power>(g) && GiNaC::is_a<numeric>(g.op(1)) &&
            GiNaC::ex_to<numeric>(g.op(1)).is_pos_integer()) { // sqrt(a) is a factor of its own
            b = g.op(0);
            m = GiNaC::ex_to<numeric>(g.op(1)).to_int();
        }
        if (GiNaC::is_a<numeric>(b)) {
            u = u * GiNaC::ex_to<numeric>(b).power(m);
            return;
        }
        numeric scale;
        ex n = normalised(b, params, scale);
        u = u * scale.power(m);
        for (size_t i = 0; i < out.size(); ++i)
            if (out[i].is_equal(n)) {
                if (mult) (*mult)[i] += m;
                return;
            }
        out.push_back(n);
        if (mult) mult->push_back(m);
    };
    if (GiNaC::is_a<GiNaC::mul>(f))
        for (const auto& g : f) take(g);
    else
        take(f);
    if (unit) *unit = u;
    return out;
}

std::optional<two_parameter_analysis> analyze_two_parameters(const core::poly& p, const ex& k1,
                                                             const ex& k2, const core::context& ctx,
                                                             const std::vector<ex>& candidates,
                                                             const two_parameter_limits& limits) {
    two_parameter_analysis a;
    a.k1 = k1;
    a.k2 = k2;
    const std::vector<ex> params{k1, k2};
    int n = p.degree();
    if (n < 1 || n > limits.max_degree) return std::nullopt;

    std::vector<ex> nums, dens;
    for (const auto& c : p.coeffs()) {
        ex nd = GiNaC::numer_denom(GiNaC::normal(c));
        if (!is_rational_polynomial(nd.op(0), params) || !is_rational_polynomial(nd.op(1), params))
            return std::nullopt;
        nums.push_back(GiNaC::expand(nd.op(0)));
        for (const auto& k : params)
            if (nums.back().degree(k) > limits.max_parameter_degree ||
                GiNaC::expand(nd.op(1)).degree(k) > limits.max_parameter_degree)
                return std::nullopt;
        dens.push_back(GiNaC::expand(nd.op(1)));
    }
    a.denominator = 1;
    for (const auto& d : dens) a.denominator = GiNaC::lcm(a.denominator, d);
    a.denominator = GiNaC::expand(a.denominator);
    for (int i = 0; i <= n; ++i) {
        ex q;
        if (!GiNaC::divide(a.denominator, dens[i], q)) return std::nullopt;
        a.coeffs.push_back(GiNaC::expand(nums[i] * q));
    }
    a.minors = hurwitz_minors(a.coeffs);
    if (n >= 2) {
        if (static_cast<int>(a.minors.size()) >= n - 1 && !a.minors[n - 2].is_zero())
            a.hurwitz = a.minors[n - 2];
        else
            a.hurwitz = hurwitz_determinant(a.coeffs, n - 1);
    }

    // The boundary set.
    auto add = [&](const ex& e) {
        if (e.is_zero() || GiNaC::is_a<numeric>(e)) return true;
        if (!is_rational_polynomial(e, params)) return true; // not a polynomial: skip
        for (const auto& f : parameter_factors(e, params)) {
            bool seen = false;
            for (const auto& g : a.factors) seen = seen || g.is_equal(f);
            if (!seen) a.factors.push_back(f);
        }
        return static_cast<int>(a.factors.size()) <= limits.max_factors;
    };
    bool ok = add(a.coeffs.front()) && add(a.coeffs.back()) && add(a.hurwitz) && add(a.denominator);
    for (const auto& c : a.coeffs) ok = ok && add(c);
    for (const auto& m : a.minors) ok = ok && add(m);
    for (const auto& c : candidates) {
        ex nd = GiNaC::numer_denom(GiNaC::normal(c));
        ok = ok && add(nd.op(0)) && add(nd.op(1));
    }
    // assumptions in K1, K2 only
    struct assumed {
        ex expr;
        core::relation rel;
    };
    std::vector<assumed> assume;
    for (const auto& as : ctx.assumptions()) {
        bool mine = true;
        for (const auto& q : ctx.parameters_in(as.expr))
            mine = mine && (q.is_equal(k1) || q.is_equal(k2));
        if (!mine || as.expr.has(ctx.s()) || as.expr.has(ctx.t())) continue;
        ex nd = GiNaC::numer_denom(GiNaC::normal(as.expr));
        if (!is_rational_polynomial(nd.op(0), params) || !is_rational_polynomial(nd.op(1), params))
            continue;
        assume.push_back({as.expr, as.rel});
        ok = ok && add(nd.op(0)) && add(nd.op(1));
    }
    if (!ok) return std::nullopt;

    // Projection onto K1.
    std::vector<qpoly> k1_factors;
    auto add_k1 = [&](const ex& e) {
        ex x = GiNaC::expand(e);
        if (x.is_zero() || GiNaC::is_a<numeric>(x)) return true;
        if (x.has(k2)) return true; // cannot happen for lc/disc/res
        qpoly q = as_qpoly(x, k1);
        if (q.degree() > limits.max_projection_degree) return false;
        for (const auto& f : irreducible_factors(q)) {
            bool seen = false;
            for (const auto& g : k1_factors) seen = seen || g == f;
            if (!seen) k1_factors.push_back(f);
        }
        return true;
    };
    std::vector<int> d2;
    for (const auto& f : a.factors) d2.push_back(f.degree(k2));
    for (size_t i = 0; i < a.factors.size() && ok; ++i) {
        const ex& f = a.factors[i];
        if (d2[i] == 0) {
            ok = add_k1(f);
            continue;
        }
        ok = add_k1(f.lcoeff(k2));
        if (ok && d2[i] >= 2)
            ok = add_k1(GiNaC::resultant(f, f.diff(GiNaC::ex_to<GiNaC::symbol>(k2)), k2));
        for (size_t j = i + 1; j < a.factors.size() && ok; ++j)
            if (d2[j] >= 1) ok = add_k1(GiNaC::resultant(f, a.factors[j], k2));
    }
    if (!ok) return std::nullopt;
    for (const auto& f : k1_factors)
        for (auto& r : real_roots_of_irreducible(f)) {
            size_t pos = a.k1_critical.size();
            while (pos > 0 && compare(a.k1_critical[pos - 1], r) > 0) --pos;
            a.k1_critical.insert(a.k1_critical.begin() + static_cast<long>(pos), r);
        }

    // A sample in each K1 interval (simplest rationals are not needed: any will do).
    size_t m1 = a.k1_critical.size();
    for (size_t i = 0; i <= m1; ++i) {
        numeric s;
        if (m1 == 0)
            s = 0;
        else if (i == 0)
            s = GiNaC::iquo(a.k1_critical[0].root.lo.numer(), a.k1_critical[0].root.lo.denom()) - 1;
        else if (i == m1)
            s = GiNaC::iquo(a.k1_critical[m1 - 1].root.hi.numer(),
                            a.k1_critical[m1 - 1].root.hi.denom()) +
                1;
        else
            s = rational_between(a.k1_critical[i - 1], a.k1_critical[i]);
        a.k1_samples.push_back(s);
    }

    for (size_t i = 0; i <= m1; ++i) {
        core::check_deadline();
        const numeric& x = a.k1_samples[i];
        GiNaC::exmap at{{k1, x}};
        // Fibres over K1 = x: the factors and the polynomial's coefficients in K2.
        std::vector<qpoly> fib;
        for (const auto& f : a.factors) fib.push_back(as_qpoly(f.subs(at), k2));
        std::vector<qpoly> cfib;
        for (const auto& c : a.coeffs) cfib.push_back(as_qpoly(c.subs(at), k2));
        // The K2 roots of every factor, sorted.
        struct k2_root {
            real_number r;
            int factor, index;
        };
        std::vector<k2_root> roots;
        for (size_t f = 0; f < fib.size(); ++f) {
            if (fib[f].degree() < 1) continue;
            auto rr = isolate_roots(fib[f]);
            for (size_t k = 0; k < rr.size(); ++k) {
                k2_root kr;
                kr.r.root = rr[k];
                kr.r.index = static_cast<int>(k);
                kr.factor = static_cast<int>(f);
                kr.index = static_cast<int>(k);
                size_t pos = roots.size();
                while (pos > 0 && compare(roots[pos - 1].r, kr.r) > 0) --pos;
                roots.insert(roots.begin() + static_cast<long>(pos), kr);
            }
        }
        if (static_cast<long>(a.cells.size() + roots.size() + 1) > limits.max_cells)
            return std::nullopt;
        for (size_t j = 0; j <= roots.size(); ++j) {
            two_parameter_cell c;
            c.k1_cell = static_cast<int>(i);
            c.k1 = x;
            if (roots.empty())
                c.k2 = 0;
            else if (j == 0)
                c.k2 = GiNaC::iquo(roots[0].r.root.lo.numer(), roots[0].r.root.lo.denom()) - 1;
            else if (j == roots.size())
                c.k2 =
                    GiNaC::iquo(roots.back().r.root.hi.numer(), roots.back().r.root.hi.denom()) + 1;
            else
                c.k2 = rational_between(roots[j - 1].r, roots[j].r);
            if (j > 0) {
                c.below_factor = roots[j - 1].factor;
                c.below_index = roots[j - 1].index;
            }
            if (j < roots.size()) {
                c.above_factor = roots[j].factor;
                c.above_index = roots[j].index;
            }
            for (const auto& f : fib) {
                int sg = f.sign_at(c.k2);
                c.signs.push_back(static_cast<signed char>(sg));
            }
            GiNaC::exmap pt{{k1, x}, {k2, c.k2}};
            for (const auto& as : assume) {
                ex v = GiNaC::normal(as.expr.subs(pt));
                if (!GiNaC::is_a<numeric>(v) || !holds(sign_of_numeric(v), as.rel))
                    c.allowed = false;
            }
            std::vector<numeric> pc;
            for (auto it = cfib.rbegin(); it != cfib.rend(); ++it) pc.push_back(it->eval(c.k2));
            qpoly pk(pc);
            if (pk.is_zero())
                c.allowed = false;
            else {
                c.counts = count_roots(pk);
                c.stable = c.counts.stable() && static_cast<int>(pc.size()) - 1 == pk.degree();
            }
            a.cells.push_back(c);
        }
    }
    bool any_allowed = false, all = true, none = true;
    for (const auto& c : a.cells) {
        if (!c.allowed) continue;
        any_allowed = true;
        all = all && c.stable;
        none = none && !c.stable;
    }
    a.always = any_allowed && all;
    a.never = none;
    return a;
}

} // namespace sdomain::stability
