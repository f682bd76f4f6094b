#include "core/roots.h"

#include "core/context.h"
#include "core/deadline.h"
#include "core/digits.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/qpoly.h"
#include "core/radicals.h"
#include "core/sign.h"

#include <algorithm>
#include <optional>

#include <cln/rational.h>
#include <cln/real.h>

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

std::vector<ex> root_set::values_with_multiplicity() const {
    std::vector<ex> out;
    for (const auto& r : roots)
        for (int k = 0; k < r.multiplicity; ++k) out.push_back(r.value);
    return out;
}

int root_set::count() const {
    int n = 0;
    for (const auto& r : roots) n += r.multiplicity;
    return n;
}

std::vector<ex> quadratic_roots(const ex& a, const ex& b, const ex& c, const context& ctx) {
    ex disc = GiNaC::expand(b * b - 4 * a * c);
    ex sq = sqrt_simplified(disc, ctx, /*up_to_sign=*/true);
    ex r1 = GiNaC::expand((-b + sq) / (2 * a)), r2 = GiNaC::expand((-b - sq) / (2 * a));
    if (sq.is_zero()) return {GiNaC::normal(-b / (2 * a)), GiNaC::normal(-b / (2 * a))};
    return {r1, r2};
}

namespace {

bool approx_of(const ex& v, std::complex<double>& z) {
    ex f = GiNaC::evalf(v);
    if (!is_a<numeric>(f)) return false;
    z = to_complex(ex_to<numeric>(f));
    return true;
}

// Roots of an irreducible biquadratic a*s^4 + b*s^2 + c with rational coefficients.
std::vector<ex> biquadratic_roots(const numeric& a, const numeric& b, const numeric& c,
                                  const context& ctx) {
    numeric d = b * b - 4 * a * c;
    std::vector<ex> out;
    if (!d.is_negative()) {
        ex sd = sqrt_simplified(d);
        for (int sg : {1, -1}) {
            ex u = GiNaC::expand((-b + sg * sd) / (2 * a));
            if (known_negative(u, ctx)) {
                ex r = sqrt_simplified(-u, ctx);
                out.push_back(GiNaC::I * r);
                out.push_back(-GiNaC::I * r);
            } else {
                ex r = sqrt_simplified(u, ctx);
                out.push_back(r);
                out.push_back(-r);
            }
        }
        return out;
    }
    // u = x +- i*y, |u| = sqrt(c/a); sqrt(u) = p + i*q with p, q below.
    numeric x = -b / (2 * a);
    ex m = sqrt_simplified(c / a);
    ex p = GiNaC::sqrt(GiNaC::expand((m + x) / 2)), q = GiNaC::sqrt(GiNaC::expand((m - x) / 2));
    for (int s1 : {1, -1})
        for (int s2 : {1, -1}) out.push_back(s1 * p + s2 * GiNaC::I * q);
    return out;
}

// e = content * (the returned primitive part): the content is the gcd of e's coefficients
// in s, a constant in s (factored when that is cheap).
ex split_s_content(const ex& e, const ex& s, ex& content) {
    ex x = GiNaC::expand(e);
    if (!x.has(s)) {
        content *= factor_or_self(x);
        return 1;
    }
    if (!is_rational_polynomial(x)) return x; // GiNaC's content needs rational coefficients
    ex c = x.content(s);
    if (c.is_equal(1) || is_a<numeric>(c)) return x;
    content *= factor_or_self(c);
    return GiNaC::normal(x / c);
}

} // namespace

root_set find_roots(const poly& p, const context& ctx) {
    if (p.is_zero()) throw input_error("the zero polynomial has no isolated roots");
    root_set rs;
    const ex& s = ctx.s();
    // Only the part that depends on s has roots: split off the content free of s first, so
    // that a large parametric constant ((a+b+...+h)^6) is never factored.
    ex f = factor_or_self(split_s_content(p.to_expr(s), s, rs.content));

    std::vector<std::pair<ex, int>> parts;
    auto add_part = [&](const ex& x) {
        if (is_a<GiNaC::power>(x) && is_a<numeric>(x.op(1)) && ex_to<numeric>(x.op(1)).is_pos_integer())
            parts.emplace_back(x.op(0), ex_to<numeric>(x.op(1)).to_int());
        else
            parts.emplace_back(x, 1);
    };
    if (is_a<GiNaC::mul>(f))
        for (const auto& x : f) add_part(x);
    else
        add_part(f);
    // GiNaC orders factors by hash, which differs between runs: sort by degree and text so
    // the output is the same every time.
    std::stable_sort(parts.begin(), parts.end(), [&](const auto& a, const auto& b) {
        int da = a.first.degree(s), db = b.first.degree(s);
        if (da != db) return da < db;
        return to_text(a.first) < to_text(b.first);
    });

    for (auto& [g0, m] : parts) {
        check_deadline();
        ex g = GiNaC::expand(g0);
        int deg = g.degree(s);
        if (deg == 0) {
            rs.content *= GiNaC::pow(g, m);
            continue;
        }
        ex lc = g.lcoeff(s);
        if (sign_of(lc, ctx) == sign::negative) {
            g = -g;
            if (m % 2) rs.content = -rs.content;
        }
        poly_factor pf;
        pf.expr = g;
        pf.multiplicity = m;
        pf.degree = deg;
        int idx = static_cast<int>(rs.factors.size());
        std::vector<ex> values;
        bool exact = true, solved = true;
        poly gp = poly::from_expr(g, s);
        if (deg == 1) {
            values.push_back(GiNaC::normal(-gp.coeff(0) / gp.coeff(1)));
        } else if (deg == 2) {
            values = quadratic_roots(gp.coeff(2), gp.coeff(1), gp.coeff(0), ctx);
        } else if (gp.is_rational()) {
            qpoly q = qpoly::from_poly(gp);
            bool biquad = deg == 4 && q.coeff(1).is_zero() && q.coeff(3).is_zero();
            if (biquad) {
                values = biquadratic_roots(q.coeff(4), q.coeff(2), q.coeff(0), ctx);
            } else {
                numeric_roots nr = solve_numeric(q, 30);
                for (const auto& z : nr.roots) values.push_back(z);
                exact = false;
                rs.exact = false;
            }
        } else if (!std::any_of(gp.coeffs().begin(), gp.coeffs().end(), [](const ex& c) { return has_symbol(c); })) {
            // Real constants such as pi: numeric roots from 45-digit rational approximations.
            std::vector<numeric> c;
            numeric scale = GiNaC::pow(numeric(10), numeric(45));
            std::optional<digits_guard> digits(std::in_place, 60);
            for (int k = 0; k <= deg; ++k) {
                ex v = GiNaC::evalf(gp.coeff(k) * scale);
                if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) {
                    solved = false;
                    break;
                }
                // the float's exact rational value
                c.push_back(numeric(cln::rational(cln::the<cln::cl_R>(ex_to<numeric>(v).to_cl_N()))) / scale);
            }
            digits.reset();
            if (solved) {
                numeric_roots nr = solve_numeric(squarefree_part(qpoly(c)), 30);
                for (const auto& z : nr.roots) values.push_back(z);
                exact = false;
                rs.exact = false;
            } else {
                rs.complete = false;
            }
        } else {
            solved = false;
            rs.complete = false;
        }
        pf.solved = solved;
        pf.exact = exact;
        rs.factors.push_back(pf);
        for (const auto& v : values) {
            root r;
            r.value = v;
            r.multiplicity = m;
            r.exact = exact;
            r.factor = idx;
            r.has_approx = approx_of(v, r.approx);
            rs.roots.push_back(r);
        }
    }
    // Sort numerically when every root has a value: real part descending, then the
    // imaginary part descending (conjugate pairs + first).
    bool all_numeric = std::all_of(rs.roots.begin(), rs.roots.end(), [](const root& r) { return r.has_approx; });
    if (all_numeric) {
        std::stable_sort(rs.roots.begin(), rs.roots.end(), [](const root& a, const root& b) {
            double ta = 1e-12 * std::max(1.0, std::abs(a.approx));
            if (std::abs(a.approx.real() - b.approx.real()) > ta) return a.approx.real() > b.approx.real();
            return a.approx.imag() > b.approx.imag() + ta;
        });
    }
    return rs;
}

roots_result analyze_roots(const ex& e, const context& ctx) {
    roots_result r;
    const ex& s = ctx.s();
    ex n = GiNaC::normal(e);
    ex nd = GiNaC::numer_denom(n);
    if (nd.op(1).has(s)) throw input_error("not a polynomial in s: " + to_text(e) + " has s in a denominator");
    if (!GiNaC::expand(n).is_polynomial(s)) throw input_error("not a polynomial in s: " + to_text(e));
    r.p = poly::from_expr(n, s);
    r.expr = r.p.to_expr(s);
    if (r.p.is_zero()) throw input_error("the zero polynomial has no isolated roots");
    if (r.p.degree() == 0) r.notes.push_back("a non-zero constant has no roots");
    r.roots = find_roots(r.p, ctx);
    step& st = r.steps.add("Factor over the rationals",
                           "Linear and quadratic factors give exact roots; higher irreducible "
                           "factors are solved numerically.");
    math_line l;
    l << r.p.to_expr(s);
    l.eq() << factor_or_self(r.p.to_expr(s));
    st.math.push_back(l);
    for (const auto& f : r.roots.factors) {
        step& fs = r.steps.add("Roots of " + to_text(f.expr),
                               !f.solved ? "No closed form for this factor with symbolic coefficients."
                               : f.exact ? (f.degree == 2 ? "Quadratic formula." : f.degree == 1 ? "Linear factor." : "Biquadratic: a quadratic in s^2.")
                                         : "Companion-matrix eigenvalues, polished by Newton's method to 30 digits.");
        for (const auto& rt : r.roots.roots) {
            if (&r.roots.factors[rt.factor] != &f) continue;
            math_line lr;
            lr.note("s", "s").eq() << rt.value;
            if (rt.multiplicity > 1) lr.note("  (multiplicity " + std::to_string(rt.multiplicity) + ")",
                                             "\\quad(\\text{multiplicity } " + std::to_string(rt.multiplicity) + ")");
            fs.math.push_back(lr);
        }
    }
    if (!r.roots.exact) r.notes.push_back("some roots are numeric (exact: false); their factor is kept exactly");
    if (!r.roots.complete) r.notes.push_back("some factors of degree >= 3 with symbolic coefficients have no closed-form roots");
    return r;
}

} // namespace sdomain::core
