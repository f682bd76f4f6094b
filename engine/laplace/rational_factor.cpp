#include "laplace/rational_factor.h"

#include "core/limits.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/poly.h"
#include "core/print.h"
#include "core/refusals.h"
#include "core/sign.h"

#include <algorithm>

namespace sdomain::laplace {

using core::qpoly;
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

ex den_factor::expr(const ex& s) const {
    ex r = 0;
    for (size_t i = 0; i < coeffs.size(); ++i) r += coeffs[i] * GiNaC::pow(s, static_cast<int>(i));
    return r;
}

int factored_rational::den_degree() const {
    int d = 0;
    for (const auto& f : den) d += f.degree() * f.multiplicity;
    return d;
}

ex factored_rational::num_expr(const ex& s) const {
    ex r = 0;
    for (size_t i = 0; i < num.size(); ++i) r += num[i] * GiNaC::pow(s, static_cast<int>(i));
    return r;
}

ex factored_rational::den_expr(const ex& s) const {
    ex r = 1;
    for (const auto& f : den) r *= GiNaC::pow(f.expr(s), f.multiplicity);
    return r;
}

ex factored_rational::den_expanded(const ex& s) const {
    return GiNaC::expand(den_expr(s));
}

namespace {

bool rational_square_root(const numeric& q, numeric& root) {
    if (q.is_negative()) return false;
    numeric a = q.numer(), b = q.denom();
    numeric ra = GiNaC::isqrt(a), rb = GiNaC::isqrt(b);
    if (ra * ra != a || rb * rb != b) return false;
    root = ra / rb;
    return true;
}

void add_factor(std::vector<std::pair<qpoly, int>>& out, const qpoly& f, int m) {
    for (auto& [g, k] : out)
        if (g == f) {
            k += m;
            return;
        }
    out.emplace_back(f, m);
}

// The bases and exponents of a product of powers.
void product_parts(const ex& e, int k, std::vector<std::pair<ex, int>>& out) {
    if (is_a<GiNaC::mul>(e)) {
        for (const auto& f : e) product_parts(f, k, out);
    } else if (is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1)) &&
               ex_to<numeric>(e.op(1)).is_pos_integer()) {
        product_parts(e.op(0), k * ex_to<numeric>(e.op(1)).to_int(), out);
    } else {
        out.emplace_back(e, k);
    }
}

} // namespace

std::vector<std::pair<qpoly, int>> factor_over_q(const qpoly& p0, numeric& content) {
    std::vector<std::pair<qpoly, int>> out;
    if (p0.is_zero()) throw std::domain_error("factor_over_q: zero polynomial");
    content = p0.leading();
    qpoly p = p0.monic();
    int z = p.strip_zero_roots();
    if (z) out.emplace_back(qpoly({0, 1}), z);
    int d = p.degree();
    if (d <= 0) return out;
    if (d == 1) {
        out.emplace_back(p, 1);
        return out;
    }
    if (d == 2) {
        numeric b = p.coeff(1), c = p.coeff(0);
        numeric disc = b * b - 4 * c, r;
        if (disc.is_zero()) {
            out.emplace_back(qpoly({b / 2, 1}), 2);
        } else if (rational_square_root(disc, r)) {
            numeric r1 = (-b + r) / 2, r2 = (-b - r) / 2;
            out.emplace_back(qpoly({-r1, 1}), 1);
            out.emplace_back(qpoly({-r2, 1}), 1);
        } else {
            out.emplace_back(p, 1);
        }
        return out;
    }
    GiNaC::symbol x("x");
    ex f = GiNaC::factor(p.to_expr(x));
    std::vector<std::pair<ex, int>> parts;
    product_parts(f, 1, parts);
    for (const auto& [g, k] : parts) {
        if (!g.has(x)) continue; // constants multiply to 1: p is monic
        qpoly q = qpoly::from_expr(GiNaC::expand(g), x).monic();
        if (q.degree() == 2) {
            // GiNaC's factors are irreducible; split anyway if a rational root shows up
            numeric c2;
            for (auto& [h, j] : factor_over_q(q, c2)) add_factor(out, h, j * k);
        } else {
            add_factor(out, q, k);
        }
    }
    return out;
}

namespace {

// --- the fast path: a rational function over Q evaluated directly from the expression
// tree, keeping every denominator factored as it was typed ---------------------------

struct qfrac {
    qpoly num;                              // zero: the function 0
    std::vector<std::pair<qpoly, int>> den; // monic irreducible, distinct
};

qpoly expand_factors(const std::vector<std::pair<qpoly, int>>& fs) {
    qpoly r({1});
    for (const auto& [f, m] : fs)
        for (int k = 0; k < m; ++k) r = r * f;
    return r;
}

int mult_of(const std::vector<std::pair<qpoly, int>>& fs, const qpoly& f) {
    for (const auto& [g, k] : fs)
        if (g == f) return k;
    return 0;
}

qfrac add_frac(const qfrac& a, const qfrac& b) {
    if (a.num.is_zero()) return b;
    if (b.num.is_zero()) return a;
    qfrac r;
    r.den = a.den;
    for (const auto& [f, m] : b.den) {
        bool found = false;
        for (auto& [g, k] : r.den)
            if (g == f) {
                k = std::max(k, m);
                found = true;
            }
        if (!found) r.den.emplace_back(f, m);
    }
    long dd = 0;
    for (const auto& [f, m] : r.den) dd += static_cast<long>(f.degree()) * m;
    core::check_degree_limit(dd);
    qpoly na = a.num, nb = b.num;
    for (const auto& [f, m] : r.den) {
        for (int k = mult_of(a.den, f); k < m; ++k) na = na * f;
        for (int k = mult_of(b.den, f); k < m; ++k) nb = nb * f;
    }
    r.num = na + nb;
    if (r.num.is_zero()) r.den.clear();
    return r;
}

qfrac mul_frac(const qfrac& a, const qfrac& b) {
    qfrac r;
    core::check_degree_limit(static_cast<long>(a.num.degree()) + b.num.degree());
    r.num = a.num * b.num;
    if (r.num.is_zero()) return r;
    r.den = a.den;
    for (const auto& [f, m] : b.den) add_factor(r.den, f, m);
    long dd = 0;
    for (const auto& [f, m] : r.den) dd += static_cast<long>(f.degree()) * m;
    core::check_degree_limit(dd);
    return r;
}

qfrac invert(const qfrac& a) {
    if (a.num.is_zero()) throw input_error("division by zero");
    core::check_degree_limit(a.num.degree());
    qfrac r;
    numeric content;
    r.den = factor_over_q(a.num, content);
    r.num = expand_factors(a.den) * content.inverse();
    return r;
}

qfrac pow_frac(qfrac a, long n) {
    if (n < 0) {
        a = invert(a);
        n = -n;
    }
    qfrac r;
    r.num = qpoly({1});
    if (n == 0) return r;
    core::check_degree_limit(static_cast<long>(std::max(a.num.degree(), 0)) * n);
    qpoly p({1});
    qpoly base = a.num;
    long k = n;
    while (k > 0) {
        if (k & 1) p = p * base;
        k >>= 1;
        if (k) base = base * base;
    }
    r.num = p;
    for (const auto& [f, m] : a.den) r.den.emplace_back(f, m * static_cast<int>(n));
    return r;
}

bool eval_q(const ex& e, const ex& s, qfrac& out) {
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        if (!n.is_rational()) return false;
        out = qfrac{};
        if (!n.is_zero()) out.num = qpoly({n});
        return true;
    }
    if (is_a<GiNaC::symbol>(e)) {
        if (!e.is_equal(s)) return false;
        out = qfrac{};
        out.num = qpoly({0, 1});
        return true;
    }
    if (is_a<GiNaC::add>(e)) {
        qfrac acc;
        for (const auto& t : e) {
            qfrac x;
            if (!eval_q(t, s, x)) return false;
            acc = add_frac(acc, x);
        }
        out = acc;
        return true;
    }
    if (is_a<GiNaC::mul>(e)) {
        qfrac acc;
        acc.num = qpoly({1});
        for (const auto& f : e) {
            qfrac x;
            if (!eval_q(f, s, x)) return false;
            acc = mul_frac(acc, x);
        }
        out = acc;
        return true;
    }
    if (is_a<GiNaC::power>(e)) {
        const ex& x = e.op(1);
        if (!is_a<numeric>(x) || !ex_to<numeric>(x).is_integer()) return false;
        qfrac b;
        if (!eval_q(e.op(0), s, b)) return false;
        out = pow_frac(b, ex_to<numeric>(x).to_long());
        return true;
    }
    return false;
}

factored_rational from_qfrac(qfrac q) {
    // Cancel common factors (the numerator is not factored: test divisibility).
    for (auto& [f, m] : q.den) {
        while (m > 0 && !q.num.is_zero()) {
            qpoly quo, r;
            core::divmod(q.num, f, quo, r);
            if (!r.is_zero()) break;
            q.num = quo;
            --m;
        }
    }
    factored_rational fr;
    fr.rational = true;
    if (q.num.is_zero()) return fr;
    for (const auto& c : q.num.coeffs()) fr.num.push_back(c);
    for (const auto& [f, m] : q.den) {
        if (m == 0) continue;
        den_factor d;
        for (const auto& c : f.coeffs()) d.coeffs.push_back(c);
        d.multiplicity = m;
        fr.den.push_back(d);
    }
    return fr;
}

// --- the general path: coefficients in Q(parameters) --------------------------------

factored_rational general(const ex& F, const core::context& ctx) {
    const ex& s = ctx.s();
    ex nd = GiNaC::numer_denom(GiNaC::normal(F));
    ex N = GiNaC::expand(nd.op(0)), D = nd.op(1);
    if (!N.is_polynomial(s) || !GiNaC::expand(D).is_polynomial(s))
        throw input_error("not a rational function of s: " + core::to_text(F));
    factored_rational fr;
    std::vector<std::pair<ex, int>> typed, parts;
    product_parts(D, 1, typed);
    for (const auto& [g, k] : typed) {
        if (!g.has(s)) {
            parts.emplace_back(g, k);
            continue;
        }
        // coefficients beyond Q(parameters), e.g. pi: kept as typed
        const ex& typed_factor = g; // a structured binding cannot be captured (C++17)
        ex fg = core::over_rationals_or([&] { return GiNaC::factor(GiNaC::expand(typed_factor)); },
                                        [&] { return typed_factor; });
        product_parts(fg, k, parts);
    }
    ex content = 1;
    for (const auto& [h, m] : parts) {
        if (!h.has(s)) {
            content *= GiNaC::pow(h, m);
            continue;
        }
        core::poly ph = core::poly::from_expr(GiNaC::expand(h), s);
        ex lc = ph.leading();
        den_factor d;
        for (int i = 0; i <= ph.degree(); ++i) d.coeffs.push_back(GiNaC::normal(ph.coeff(i) / lc));
        d.multiplicity = m;
        content *= GiNaC::pow(lc, m);
        if (!is_a<numeric>(lc) && !core::known_nonzero(lc, ctx)) {
            bool seen = false;
            for (const auto& z : fr.nonzero) seen = seen || GiNaC::normal(z - lc).is_zero();
            if (!seen) fr.nonzero.push_back(lc);
        }
        bool merged = false;
        for (auto& g : fr.den) {
            if (g.coeffs.size() != d.coeffs.size()) continue;
            bool same = true;
            for (size_t i = 0; i < g.coeffs.size() && same; ++i)
                same = GiNaC::normal(g.coeffs[i] - d.coeffs[i]).is_zero();
            if (same) {
                g.multiplicity += m;
                merged = true;
                break;
            }
        }
        if (!merged) fr.den.push_back(d);
    }
    if (!N.is_zero()) {
        core::poly pn = core::poly::from_expr(N, s);
        for (int i = 0; i <= pn.degree(); ++i)
            fr.num.push_back(GiNaC::normal(pn.coeff(i) / content));
    }
    auto rational_ex = [](const ex& c) {
        return is_a<numeric>(c) && ex_to<numeric>(c).is_rational();
    };
    fr.rational = std::all_of(fr.num.begin(), fr.num.end(), rational_ex);
    for (const auto& f : fr.den)
        fr.rational = fr.rational && std::all_of(f.coeffs.begin(), f.coeffs.end(), rational_ex);
    if (fr.rational) {
        // a parameter that cancelled: refactor over Q so every factor is irreducible over Q
        qfrac q;
        if (eval_q(fr.num_expr(s) / fr.den_expr(s), s, q)) return from_qfrac(q);
    }
    return fr;
}

} // namespace

factored_rational factor_rational(const ex& F, const core::context& ctx) {
    qfrac q;
    if (eval_q(F, ctx.s(), q)) return from_qfrac(q);
    return general(F, ctx);
}

} // namespace sdomain::laplace
