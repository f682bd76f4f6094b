#include "core/roots.h"

#include "core/context.h"
#include "core/deadline.h"
#include "core/digits.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/qpoly.h"
#include "core/radicals.h"
#include "core/sign.h"

#include <algorithm>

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

// A parametric biquadratic a*s^4 + b*s^2 + c: s^2 = u from the quadratic in u = s^2, then
// s = +-sqrt(u) (the sign of each square root does not matter in a +- pair).
std::vector<ex> parametric_biquadratic_roots(const ex& a, const ex& b, const ex& c,
                                             const context& ctx) {
    std::vector<ex> out;
    for (const ex& u : quadratic_roots(a, b, c, ctx)) {
        ex r = sqrt_simplified(u, ctx, /*up_to_sign=*/true);
        out.push_back(r);
        out.push_back(GiNaC::expand(-r));
    }
    return out;
}

// The n-th roots rho*e^(j pi m/n) of rho^n (even m) or of -rho^n (odd m), for m = 2k + odd,
// k = 0..n-1, with the angle taken in (-pi, pi]: the real roots first, then conjugate
// pairs by increasing angle (upper one first).
std::vector<ex> nth_roots(const ex& rho, int n, bool odd) {
    std::vector<int> ms;
    for (int k = 0; k < n; ++k) {
        int m = 2 * k + (odd ? 1 : 0);
        ms.push_back(m > n ? m - 2 * n : m);
    }
    auto real = [&](int m) { return m == 0 || m == n; };
    std::stable_sort(ms.begin(), ms.end(), [&](int x, int y) {
        if (real(x) != real(y)) return real(x);
        if (std::abs(x) != std::abs(y)) return std::abs(x) < std::abs(y);
        return x > y;
    });
    std::vector<ex> out;
    for (int m : ms) {
        ex angle = GiNaC::Pi * numeric(m, n);
        // rho e^(j angle) in real and imaginary parts, as the other roots are written
        out.push_back(GiNaC::expand(rho * (GiNaC::cos(angle) + GiNaC::I * GiNaC::sin(angle))));
    }
    return out;
}

// "E > 0" / "E < 0" for the open part E of w (w = mu*E*(factors of known sign)), solved for
// a parameter when E is linear in it with a numeric coefficient ("k > 0", "q < 2").
root_case sign_case(const ex& w, int sign, const context& ctx) {
    sign_decision d = decide_sign(w, ctx);
    ex E = GiNaC::expand(d.reduced);
    int sg = sign * d.mu;
    for (const auto& p : ctx.parameters_in(E)) {
        if (!E.is_polynomial(p) || E.degree(p) != 1 || !is_a<numeric>(E.coeff(p, 1))) continue;
        ex c1 = E.coeff(p, 1), v = GiNaC::normal(-E.coeff(p, 0) / c1);
        int sp = ex_to<numeric>(c1).is_negative() ? -sg : sg;
        const char* rel = sp > 0 ? " > " : " < ";
        return {to_text(p) + rel + to_text(v), to_latex(p) + rel + to_latex(v), {}};
    }
    const char* rel = sg > 0 ? " > " : " < ";
    return {to_text(E) + rel + "0", to_latex(E) + rel + "0", {}};
}

// A binomial factor: every coefficient between the leading and the constant one is zero.
bool is_binomial(const poly& g) {
    for (int k = 1; k < g.degree(); ++k)
        if (!g.coeff(k).is_zero()) return false;
    return !g.coeff(0).is_zero();
}

// Numeric roots of a factor whose coefficients are real constants such as pi: from
// 45-digit rational approximations of the coefficients (false: a coefficient is not real).
bool constant_coefficient_roots(const poly& gp, std::vector<ex>& values) {
    int deg = gp.degree();
    std::vector<numeric> c;
    numeric scale = GiNaC::pow(numeric(10), numeric(45));
    {
        digits_guard digits(60);
        for (int k = 0; k <= deg; ++k) {
            ex v = GiNaC::evalf(gp.coeff(k) * scale);
            if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real()) return false;
            // the float's exact rational value
            c.push_back(numeric(cln::rational(cln::the<cln::cl_R>(ex_to<numeric>(v).to_cl_N()))) /
                        scale);
        }
    }
    numeric_roots nr = solve_numeric(squarefree_part(qpoly(c)), 30);
    for (const auto& z : nr.roots) values.push_back(z);
    return true;
}

// The roots of one irreducible factor, by the first method that applies: linear,
// quadratic, biquadratic over Q, binomial (any coefficients), parametric biquadratic;
// numeric for numeric coefficients; otherwise unsolved (pf.solved false).
std::vector<ex> solve_factor(const poly& gp, poly_factor& pf, const context& ctx) {
    int deg = gp.degree();
    bool biquad = deg == 4 && gp.coeff(1).is_zero() && gp.coeff(3).is_zero();
    if (deg == 1) {
        pf.method = "linear";
        return {GiNaC::normal(-gp.coeff(0) / gp.coeff(1))};
    }
    if (deg == 2) {
        pf.method = "quadratic";
        return quadratic_roots(gp.coeff(2), gp.coeff(1), gp.coeff(0), ctx);
    }
    if (biquad && gp.is_rational()) {
        pf.method = "biquadratic";
        qpoly q = qpoly::from_poly(gp);
        return biquadratic_roots(q.coeff(4), q.coeff(2), q.coeff(0), ctx);
    }
    if (is_binomial(gp)) {
        pf.method = "binomial";
        return binomial_roots(gp.coeff(deg), gp.coeff(0), deg, ctx, &pf.cases);
    }
    if (biquad) {
        pf.method = "biquadratic";
        return parametric_biquadratic_roots(gp.coeff(4), gp.coeff(2), gp.coeff(0), ctx);
    }
    std::vector<ex> values;
    pf.method = "numeric";
    pf.exact = false;
    if (gp.is_rational()) {
        numeric_roots nr = solve_numeric(qpoly::from_poly(gp), 30);
        for (const auto& z : nr.roots) values.push_back(z);
        return values;
    }
    bool constants = std::none_of(gp.coeffs().begin(), gp.coeffs().end(),
                                  [](const ex& c) { return has_symbol(c); });
    if (constants && constant_coefficient_roots(gp, values)) return values;
    pf.method = "none";
    pf.exact = true;
    pf.solved = false;
    return {};
}

} // namespace

std::vector<ex> binomial_roots(const ex& a, const ex& c, int n, const context& ctx,
                               std::vector<root_case>* cases) {
    ex w = GiNaC::normal(-c / a);
    sign sg = sign_of(w, ctx);
    ex inv = numeric(1, n);
    if (sg == sign::positive || sg == sign::nonnegative || sg == sign::zero)
        return nth_roots(GiNaC::pow(w, inv), n, false);
    if (sg == sign::negative || sg == sign::nonpositive)
        return nth_roots(GiNaC::pow(GiNaC::normal(-w), inv), n, true);
    // open sign (or a complex w): the principal n-th root times the n-th roots of unity
    // holds for every w; the real forms by sign only make sense for a real w
    bool real = GiNaC::normal(w.imag_part()).is_zero();
    if (cases && real) {
        root_case pos = sign_case(w, 1, ctx), neg = sign_case(w, -1, ctx);
        pos.values = nth_roots(GiNaC::pow(w, inv), n, false);
        neg.values = nth_roots(GiNaC::pow(GiNaC::normal(-w), inv), n, true);
        cases->push_back(pos);
        cases->push_back(neg);
    }
    return nth_roots(GiNaC::pow(w, inv), n, false);
}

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
        std::vector<ex> values = solve_factor(poly::from_expr(g, s), pf, ctx);
        if (!pf.exact) rs.exact = false;
        if (!pf.solved) rs.complete = false;
        rs.factors.push_back(pf);
        for (const auto& v : values) {
            root r;
            r.value = v;
            r.multiplicity = m;
            r.exact = pf.exact;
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

namespace {

std::string method_prose(const poly_factor& f) {
    if (f.method == "linear") return "Linear factor.";
    if (f.method == "quadratic") return "Quadratic formula.";
    if (f.method == "biquadratic")
        return "Biquadratic: a quadratic in " + math("u = s^2", "u = s^{2}") + ", then " +
               math("s = ±sqrt(u)", "s = \\pm\\sqrt{u}") + ".";
    if (f.method == "binomial")
        return f.cases.empty()
                   ? "Binomial " + math("a s^n + c", "a s^{n} + c") + ": " +
                         math("s^n = -c/a", "s^{n} = -c/a") + ", so " +
                         math("s = (-c/a)^(1/n) e^(j 2 pi m/n)",
                              "s = (-c/a)^{1/n} e^{j 2\\pi m/n}") +
                         " (or " +
                         math("(c/a)^(1/n) e^(j pi (2m + 1)/n)", "(c/a)^{1/n} e^{j\\pi (2m + 1)/n}") +
                         " when " + math("-c/a < 0", "-c/a < 0") + "), " +
                         math("m = 0..n-1", "m = 0, \\dots, n-1") + "."
                   : "Binomial " + math("a s^n + c", "a s^{n} + c") + ": " +
                         math("s = (-c/a)^(1/n) e^(j 2 pi m/n)",
                              "s = (-c/a)^{1/n} e^{j 2\\pi m/n}") +
                         ", " + math("m = 0..n-1", "m = 0, \\dots, n-1") +
                         ", with the principal n-th root (right for either sign of " +
                         math("-c/a", "-c/a") + "); the real forms depend on the sign of " +
                         math("-c/a", "-c/a") + ".";
    if (f.method == "numeric")
        return "Companion-matrix eigenvalues, polished by Newton's method to 30 digits.";
    return "No closed form for this factor with symbolic coefficients: its roots are kept as "
           "the roots of the factor.";
}

math_line root_line(const ex& v, int multiplicity) {
    math_line lr;
    lr.note("s", "s").eq() << v;
    if (multiplicity > 1)
        lr.note("  (multiplicity " + std::to_string(multiplicity) + ")",
                "\\quad(\\text{multiplicity } " + std::to_string(multiplicity) + ")");
    return lr;
}

// The derivation step of factor i: its method, roots and sign cases.
void factor_step(roots_result& r, int i) {
    const poly_factor& f = r.roots.factors[static_cast<size_t>(i)];
    step& fs = r.steps.add("Roots of " + math(f.expr), method_prose(f));
    for (const auto& rt : r.roots.roots)
        if (rt.factor == i) fs.math.push_back(root_line(rt.value, rt.multiplicity));
    for (const auto& c : f.cases) {
        math_line h;
        h.note("if " + c.condition + ":", "\\text{if } " + c.condition_latex + ":");
        fs.math.push_back(h);
        for (const auto& v : c.values) fs.math.push_back(root_line(v, f.multiplicity));
    }
}

} // namespace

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
                           "Linear and quadratic factors, binomials " +
                               math("a s^n + c", "a s^{n} + c") + " and biquadratics " +
                               math("a s^4 + b s^2 + c", "a s^{4} + b s^{2} + c") +
                               " give exact roots; higher irreducible factors are solved "
                               "numerically.");
    math_line l;
    l << r.p.to_expr(s);
    l.eq() << factor_or_self(r.p.to_expr(s));
    st.math.push_back(l);
    for (size_t i = 0; i < r.roots.factors.size(); ++i) factor_step(r, static_cast<int>(i));
    if (!r.roots.exact) r.notes.push_back("some roots are numeric (exact: false); their factor is kept exactly");
    for (const auto& f : r.roots.factors)
        if (!f.solved)
            r.notes.push_back("no closed form: the roots of " + to_text(f.expr) + " (degree " +
                              std::to_string(f.degree) +
                              ", symbolic coefficients) are kept as that factor");
    return r;
}

} // namespace sdomain::core
