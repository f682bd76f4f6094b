// The per-factor work of the inverse transform: real-form time functions, poles and
// residues, the limit theorems, and the derivation as the course writes it.
#include "core/delta.h"
#include "core/digits.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/qpoly.h"
#include "core/radicals.h"
#include "core/refusals.h"
#include "core/sign.h"
#include "laplace/inverse_detail.h"
#include "laplace/upoly.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <map>

namespace sdomain::laplace::detail {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

using core::digits_guard;

ex norm(const ex& e) {
    return is_a<numeric>(e) ? e : GiNaC::normal(e);
}

// c * f with the exponentials of each product merged: exp(-b)*exp(-a*t) = exp(-a*t - b),
// exp(-2)*exp(2 - t) = exp(-t) (the constant kept aside joins the modes it multiplies).
ex scaled(const ex& c, const ex& f) {
    struct merge : GiNaC::map_function {
        ex operator()(const ex& e) override {
            if (is_a<GiNaC::add>(e)) return e.map(*this);
            if (!is_a<GiNaC::mul>(e)) return e;
            ex arg = 0, rest = 1;
            int exps = 0;
            for (const auto& x : e)
                if (core::is_function(x, "exp")) {
                    arg += x.op(0);
                    ++exps;
                } else {
                    rest *= x;
                }
            return exps > 1 ? rest * GiNaC::exp(GiNaC::expand(arg)) : e;
        }
    } m;
    return m(GiNaC::expand(c * f));
}

ex shifted(const ex& f, const ex& T, const ex& t) {
    if (T.is_zero()) return f;
    return f.subs(t == t - T) * GiNaC::step(t - T);
}

// sum_k t^k (x_k C(t) + y_k S(t))
struct tseries {
    std::vector<ex> x, y;
    void resize(size_t n) {
        x.resize(n, 0);
        y.resize(n, 0);
    }
};

tseries times_t(const tseries& a) {
    tseries r;
    r.x.push_back(0);
    r.y.push_back(0);
    r.x.insert(r.x.end(), a.x.begin(), a.x.end());
    r.y.insert(r.y.end(), a.y.begin(), a.y.end());
    return r;
}

tseries lin(const ex& a, const tseries& p, const ex& b, const tseries& q) {
    tseries r;
    r.resize(std::max(p.x.size(), q.x.size()));
    for (size_t k = 0; k < p.x.size(); ++k) {
        r.x[k] += a * p.x[k];
        r.y[k] += a * p.y[k];
    }
    for (size_t k = 0; k < q.x.size(); ++k) {
        r.x[k] += b * q.x[k];
        r.y[k] += b * q.y[k];
    }
    return r;
}

// I_k = L^-1[1/(u^2+sigma)^k], J_k = L^-1[u/(u^2+sigma)^k] as t-series in C = cos, S = sin
// (sigma = beta^2 > 0) or C = cosh, S = sinh (sigma = -beta^2 < 0), k = 1..m.
void quadratic_series(int m, const ex& sigma, const ex& beta, std::vector<tseries>& I,
                      std::vector<tseries>& J) {
    I.assign(m + 1, {});
    J.assign(m + 1, {});
    I[1].x = {0};
    I[1].y = {1 / beta};
    J[1].x = {1};
    J[1].y = {0};
    for (int k = 1; k < m; ++k) {
        J[k + 1] = lin(ex(1) / (2 * k), times_t(I[k]), 0, tseries{});
        I[k + 1] =
            lin(ex(2 * k - 1) / (2 * k * sigma), I[k], ex(-1) / (2 * k * sigma), times_t(J[k]));
    }
}

struct leaf_builder {
    const core::context& ctx;
    const inverse_options& opt;
    inverse_result r;
    ex s, t;

    leaf_builder(const core::context& c, const inverse_options& o)
        : ctx(c), opt(o), s(c.s()), t(c.t()) {}

    void real_pole(const pf_factor_term& term, const ex& T, int fi) {
        factor_term& ft = r.factors[fi];
        ft.kind = factor_term::real_pole;
        int m = term.factor.multiplicity;
        ex p = norm(-term.factor.coeffs[0]);
        pole_term pt;
        pt.pole = p;
        pt.multiplicity = m;
        pt.factor = fi;
        pt.delay = T;
        ex tf = 0;
        for (int j = 1; j <= m; ++j) {
            ex c = term.numerators[j - 1].empty() ? ex(0) : term.numerators[j - 1][0];
            pt.coefficients.push_back(c);
            if (opt.time_domain && !c.is_zero())
                tf += c / GiNaC::factorial(j - 1) * GiNaC::pow(t, j - 1) * GiNaC::exp(p * t);
        }
        pt.time_function = tf;
        ft.time_function = tf;
        r.terms.push_back(pt);
    }

    void quadratic(const pf_factor_term& term, const ex& T, int fi, int disc_sign) {
        factor_term& ft = r.factors[fi];
        int m = term.factor.multiplicity;
        const ex &b = term.factor.coeffs[1], &c = term.factor.coeffs[0];
        ex alpha = norm(b / 2);
        ex sigma = norm(c - b * b / 4);
        ft.alpha = alpha;
        if (disc_sign == 2) {
            // parfrac of an undecided quadratic: no poles listed
            ft.kind = factor_term::complex_pair;
            return;
        }
        bool complex = disc_sign < 0;
        ft.kind = complex ? factor_term::complex_pair : factor_term::real_pair;
        // Any square root serves: the real form (cos, sin/beta; cosh, sinh/beta) and the
        // pair of poles -alpha +- j beta (-alpha +- beta) are even in beta, so sqrt(b^2)
        // is b whatever the sign of b.
        ex beta = core::sqrt_simplified(complex ? sigma : ex(norm(-sigma)), ctx, true);
        ft.beta = beta;
        std::vector<tseries> I, J;
        quadratic_series(m, sigma, beta, I, J);
        tseries tot;
        tot.resize(m);
        for (int j = 1; j <= m; ++j) {
            const auto& R = term.numerators[j - 1];
            ex A = R.size() > 1 ? R[1] : ex(0), B = R.empty() ? ex(0) : R[0];
            tot = lin(1, tot, A, J[j]);
            tot = lin(1, tot, norm(B - A * alpha), I[j]);
        }
        tot.resize(m);
        for (int k = 0; k < m; ++k) {
            tot.x[k] = norm(tot.x[k]);
            tot.y[k] = norm(tot.y[k]);
        }
        if (complex) {
            pole_term pt;
            pt.pole = -alpha + GiNaC::I * beta;
            pt.multiplicity = m;
            pt.conjugate = true;
            pt.factor = fi;
            pt.delay = T;
            for (int k = 0; k < m; ++k) {
                ex f = GiNaC::factorial(k) / 2;
                pt.coefficients.push_back(f * tot.x[k] - GiNaC::I * f * tot.y[k]);
            }
            if (opt.time_domain) {
                // e^(-alpha t) (P(t) cos(beta t) + Q(t) sin(beta t)), distributed term by term
                ex e = GiNaC::exp(-alpha * t), c = GiNaC::cos(beta * t), sn = GiNaC::sin(beta * t);
                ex tf = 0;
                for (int k = 0; k < m; ++k) {
                    ex tk = GiNaC::pow(t, k);
                    if (!tot.x[k].is_zero()) tf += tot.x[k] * tk * e * c;
                    if (!tot.y[k].is_zero()) tf += tot.y[k] * tk * e * sn;
                }
                pt.time_function = tf;
            }
            ft.time_function = pt.time_function;
            r.terms.push_back(pt);
        } else {
            ex tf = 0;
            for (int sg : {1, -1}) {
                pole_term pt;
                pt.pole = norm(-alpha + sg * beta);
                pt.multiplicity = m;
                pt.factor = fi;
                pt.delay = T;
                ex ptf = 0;
                for (int k = 0; k < m; ++k) {
                    ex ck = norm((tot.x[k] + sg * tot.y[k]) / 2);
                    pt.coefficients.push_back(norm(GiNaC::factorial(k) * ck));
                    if (!ck.is_zero()) ptf += ck * GiNaC::pow(t, k) * GiNaC::exp(pt.pole * t);
                }
                pt.time_function = ptf;
                tf += ptf;
                r.terms.push_back(pt);
            }
            ft.time_function = tf;
        }
    }

    void numeric_factor(const pf_factor_term& term, const ex& T, int fi) {
        factor_term& ft = r.factors[fi];
        ft.kind = factor_term::numeric_roots;
        r.exact = false;
        int m = term.factor.multiplicity;
        std::vector<numeric> fq;
        for (const auto& c : term.factor.coeffs) fq.push_back(ex_to<numeric>(c));
        core::numeric_roots nr = core::solve_numeric(core::qpoly(fq), 30);
        if (nr.status != core::solver_status::ok)
            throw unsupported_error("the numeric roots of " + core::to_text(ft.factor) +
                                    " did not converge");
        struct numeric_pole {
            std::complex<double> rho;
            std::vector<std::complex<double>> coef; // over (s - rho)^i, i = 1..m
        };
        std::vector<numeric_pole> poles;
        {
            digits_guard dg(32);
            using P = upoly<numeric>;
            P f(fq.begin(), fq.end());
            for (const auto& rho : nr.roots) {
                if (rho.imag().is_negative()) continue; // the conjugate of an upper one
                // g = f / (s - rho), by synthetic division
                P g(f.size() - 1, numeric(0));
                numeric acc = 0;
                for (size_t i = f.size(); i-- > 1;) {
                    acc = acc * rho + f[i];
                    g[i - 1] = acc;
                }
                std::vector<numeric> gt = taylor(g, rho, m);
                std::vector<numeric> coef(m + 1, numeric(0));
                for (int j = 1; j <= m; ++j) {
                    const auto& R = term.numerators[j - 1];
                    if (R.empty()) continue;
                    P rp;
                    for (const auto& x : R) rp.push_back(ex_to<numeric>(x));
                    std::vector<numeric> rt = taylor(rp, rho, j);
                    std::vector<numeric> gj(j, numeric(0));
                    gj[0] = 1;
                    for (int k = 0; k < j; ++k) gj = series_mul(gj, gt, j);
                    std::vector<numeric> q = series_div(rt, gj, j);
                    for (int i = 1; i <= j; ++i) coef[i] += q[j - i];
                }
                numeric_pole np;
                np.rho = core::to_complex(rho);
                for (int i = 1; i <= m; ++i) np.coef.push_back(core::to_complex(coef[i]));
                poles.push_back(np);
            }
        }
        // the expressions are built at the default precision (doubles)
        ex tf = 0;
        for (const auto& np : poles) {
            bool cplx = np.rho.imag() != 0;
            pole_term pt;
            numeric re = np.rho.real(), im = np.rho.imag();
            pt.pole = cplx ? ex(re + im * GiNaC::I) : ex(re);
            pt.multiplicity = m;
            pt.exact = false;
            pt.conjugate = cplx;
            pt.factor = fi;
            pt.delay = T;
            ex ptf = 0;
            ex e = GiNaC::exp(re * t);
            for (int i = 1; i <= m; ++i) {
                numeric cr = np.coef[i - 1].real(),
                        ci = cplx ? numeric(np.coef[i - 1].imag()) : numeric(0);
                pt.coefficients.push_back(cplx ? ex(cr + ci * GiNaC::I) : ex(cr));
                if (!opt.time_domain) continue;
                ex tk = GiNaC::pow(t, i - 1) / GiNaC::factorial(i - 1);
                if (cplx) {
                    ptf += 2 * cr * tk * e * GiNaC::cos(im * t);
                    ptf += -2 * ci * tk * e * GiNaC::sin(im * t);
                } else {
                    ptf += cr * tk * e;
                }
            }
            pt.time_function = ptf;
            tf += ptf;
            r.terms.push_back(pt);
        }
        ft.time_function = tf;
    }

    // --- theorems -------------------------------------------------------------------------

    void theorems(const std::vector<work_group>& groups) {
        using core::math;
        const std::string F = opt.transform_label(), f = opt.time_label();
        auto at = [](const ex& p) {
            return math("s = " + core::to_display(p), "s = " + core::to_latex(p));
        };
        const std::string fvt = "the final value theorem does not apply";
        const std::string grows = " (" + math(f, f) + " grows without bound)";
        // initial value
        theorem_value iv;
        iv.applies = true;
        iv.value = 0;
        for (const auto& g : groups) {
            if (!g.T.is_zero()) continue;
            int dn = static_cast<int>(g.fr.num.size()) - 1, dd = g.fr.den_degree();
            if (dn >= dd) {
                iv.applies = false;
                iv.note = math(F, F) + " is not strictly proper: " + math(f, f) +
                          " has an impulse at " + math("t = 0", "t = 0") + " and " +
                          math("s*" + F, "s\\," + F) + " has no finite limit as " +
                          math("s -> oo", "s \\to \\infty");
                break;
            }
            if (dn >= 0 && dn == dd - 1) iv.value += g.c * g.fr.num.back();
        }
        if (!iv.applies) iv.value = ex();
        r.initial_value = iv;
        // final value
        theorem_value fv;
        fv.applies = true;
        fv.value = 0;
        auto offend = [&](const std::string& why) {
            if (fv.applies) {
                fv.applies = false;
                fv.note = why;
            }
        };
        for (const auto& pt : r.terms) {
            const factor_term& ft = r.factors[pt.factor];
            if (ft.kind == factor_term::numeric_roots) {
                auto value = core::numeric_value(pt.pole); // a numeric root: a number
                if (!value) throw std::logic_error("final value: pole " + core::to_text(pt.pole));
                std::complex<double> z = core::to_complex(*value);
                double tol = 1e-20 * std::max(1.0, std::abs(z));
                std::string where = at(pt.pole) + (pt.conjugate ? " (and its conjugate)" : "");
                if (z.real() > tol)
                    offend("pole at " + where + " in the right half-plane: " + fvt + grows);
                else if (z.real() >= -tol)
                    offend("pole at " + where + " on the imaginary axis: " + fvt + " (" +
                           math(f, f) + " does not settle)");
                continue;
            }
            if (ft.kind == factor_term::complex_pair) {
                int sa = decide_sign(ft.alpha, ctx).sign;
                std::string where = conjugate_pair_math(-ft.alpha, ft.beta, true);
                if (sa == 0)
                    offend("pole at " + where + ": " + fvt + " (" + math(f, f) +
                           " keeps oscillating)");
                else if (sa == -1)
                    offend("pole at " + where + " in the right half-plane: " + fvt + grows);
                else if (sa == 2)
                    offend("the sign of the real part " + math(-ft.alpha) + " of the poles " +
                           where +
                           " is not decided by the assumptions: the final value theorem needs it "
                           "negative");
                continue;
            }
            if (ft.kind == factor_term::real_pair) {
                // both roots of s^2 + b s + c negative <=> b > 0 and c > 0
                if (&pt != &r.terms[0] && r.terms[&pt - &r.terms[0] - 1].factor == pt.factor)
                    continue; // once per factor
                ex c = GiNaC::normal(ft.factor.coeff(s, 0));
                int sc = decide_sign(c, ctx).sign, sa = decide_sign(ft.alpha, ctx).sign;
                std::string where = at(pt.pole);
                if (sc == 1 && sa == 1) continue;
                if (sc == -1 || (sc == 1 && sa == -1))
                    offend("pole at " + where + " in the right half-plane: " + fvt + grows);
                else if (sc == 0)
                    offend("pole at " + at(0) + ": " + fvt);
                else
                    offend("the signs of the poles " + where +
                           " and its pair are not decided by the assumptions: "
                           "the final value theorem needs both negative");
                continue;
            }
            int sp = decide_sign(pt.pole, ctx).sign;
            std::string where = at(pt.pole);
            if (sp == -1) continue;
            if (sp == 0) {
                if (pt.multiplicity == 1) {
                    fv.value += pt.coefficients[0];
                    continue;
                }
                offend((pt.multiplicity == 2 ? std::string("double") : "multiple") + " pole at " +
                       at(0) + ": " + fvt + grows);
            } else if (sp == 1) {
                offend("pole at " + where + " in the right half-plane: " + fvt + grows);
            } else {
                offend("the sign of the pole " + where +
                       " is not decided by the assumptions: the final value theorem needs it "
                       "negative");
            }
        }
        if (fv.applies)
            fv.value = norm(fv.value);
        else
            fv.value = ex();
        r.final_value = fv;
    }
};

// Slowest poles first: by the mean real part of the roots of each factor (factors with
// symbolic coefficients keep their order, after the others); ties by degree, then by the
// printed form (GiNaC's factor order follows its hashes, which vary from run to run). The
// keys are computed once per factor, not in every comparison.
void sort_slowest_first(std::vector<pf_factor_term>& terms, const ex& s) {
    struct keyed {
        double rate;
        int degree;
        std::string text;
        pf_factor_term term;
    };
    std::vector<keyed> v;
    v.reserve(terms.size());
    for (auto& x : terms) {
        int d = x.factor.degree();
        const ex& c = x.factor.coeffs[d - 1];
        double rate = !is_a<numeric>(c) || !ex_to<numeric>(c).is_real()
                          ? -1e300
                          : -ex_to<numeric>(c).to_double() / d;
        v.push_back({rate, d, std::string(), std::move(x)});
    }
    // the printed form only where it decides (equal rate and degree)
    for (size_t k = 0; k < v.size(); ++k)
        for (size_t m = 0; m < v.size(); ++m)
            if (k != m && v[k].rate == v[m].rate && v[k].degree == v[m].degree &&
                v[k].text.empty()) {
                v[k].text = core::to_text(v[k].term.factor.expr(s));
                break;
            }
    std::stable_sort(v.begin(), v.end(), [](const keyed& x, const keyed& y) {
        if (x.rate != y.rate) return x.rate > y.rate;
        if (x.degree != y.degree) return x.degree < y.degree;
        return core::natural_less(x.text, y.text);
    });
    for (size_t k = 0; k < v.size(); ++k) terms[k] = std::move(v[k].term);
}

} // namespace

inverse_result leaf_result(std::vector<work_group>& groups, const core::context& ctx,
                           const inverse_options& opt) {
    leaf_builder b(ctx, opt);
    inverse_result& r = b.r;
    const ex &s = ctx.s(), &t = ctx.t();
    r.transform_label = opt.transform_label();
    r.time_label = opt.time_label();
    step_writer writer(r.steps, opt, s);
    bool plain = groups.size() == 1 && groups[0].T.is_zero() && groups[0].c.is_equal(1);
    r.input = 0;
    r.result = 0;
    r.expansion = 0;
    for (auto& g : groups) {
        r.input += g.c * (g.T.is_zero() ? ex(1) : GiNaC::exp(-g.T * s)) * g.R;
        for (const auto& z : g.fr.nonzero) {
            std::string c = core::to_text(z) + " != 0";
            if (std::find(r.conditions.begin(), r.conditions.end(), c) == r.conditions.end())
                r.conditions.push_back(c);
        }
    }
    for (auto& g : groups) {
        pf_result pf;
        try {
            pf = partial_fractions(g.fr);
        } catch (const std::domain_error&) {
            throw unsupported_error(
                "two factors of the denominator share a root for these parameter values; "
                "this case is not supported");
        }
        sort_slowest_first(pf.terms, s);
        size_t first_factor = r.factors.size(), first_term = r.terms.size(),
               first_impulse = r.impulses.size();
        if (opt.steps) writer.group(g, pf);
        if (plain && opt.course_form) r.expansion_line = course_expansion(pf, s);
        ex part_t = 0, impulses_t = 0;
        for (size_t k = 0; k < pf.polynomial.size(); ++k) {
            if (pf.polynomial[k].is_zero()) continue;
            r.impulses.push_back({static_cast<int>(k), pf.polynomial[k], g.T});
            impulses_t += pf.polynomial[k] * core::dirac_delta(t - g.T, static_cast<int>(k));
        }
        ex part_s = numerator_expr(pf.polynomial, s);
        for (size_t i = 0; i < pf.terms.size(); ++i) {
            const auto& term = pf.terms[i];
            factor_term ft;
            ft.factor = term.factor.expr(s);
            ft.degree = term.factor.degree();
            ft.multiplicity = term.factor.multiplicity;
            ft.delay = g.T;
            for (const auto& n : term.numerators) ft.numerators.push_back(numerator_expr(n, s));
            for (size_t j = 0; j < ft.numerators.size(); ++j)
                if (!ft.numerators[j].is_zero())
                    part_s += ft.numerators[j] * GiNaC::pow(ft.factor, -static_cast<int>(j + 1));
            int fi = static_cast<int>(r.factors.size());
            r.factors.push_back(ft);
            if (ft.degree == 1) {
                b.real_pole(term, g.T, fi);
            } else if (ft.degree == 2) {
                int ds = 2;
                ex disc = GiNaC::normal(term.factor.coeffs[1] * term.factor.coeffs[1] -
                                        4 * term.factor.coeffs[0]);
                if (g.fr.rational)
                    ds = ex_to<numeric>(disc).is_negative() ? -1 : 1;
                else {
                    sign_decision dd = decide_sign(disc, ctx);
                    ds = dd.sign;
                    if (opt.time_domain)
                        for (const auto& z : dd.nonzero) {
                            std::string c = core::to_text(z) + " != 0";
                            if (std::find(r.conditions.begin(), r.conditions.end(), c) ==
                                r.conditions.end())
                                r.conditions.push_back(c);
                        }
                }
                if (ds == 2 && opt.time_domain)
                    throw std::logic_error("undecided discriminant reached the leaf");
                b.quadratic(term, g.T, fi, ds);
            } else {
                if (!g.fr.rational)
                    throw unsupported_error("the factor " + core::to_text(ft.factor) +
                                            " has symbolic coefficients and degree >= 3");
                b.numeric_factor(term, g.T, fi);
            }
            part_t += r.factors[fi].time_function;
            if (opt.steps) {
                ex C = 1;
                for (size_t j = 0; j < pf.terms.size(); ++j)
                    if (j != i)
                        C *=
                            GiNaC::pow(pf.terms[j].factor.expr(s), pf.terms[j].factor.multiplicity);
                writer.factor(g, term, r.factors[fi], C);
            }
        }
        if (!g.c.is_equal(1)) {
            // the constant kept aside multiplies everything this group gave
            for (size_t k = first_term; k < r.terms.size(); ++k) {
                for (auto& x : r.terms[k].coefficients) x = g.c * x;
                r.terms[k].time_function = scaled(g.c, r.terms[k].time_function);
            }
            for (size_t k = first_factor; k < r.factors.size(); ++k) {
                for (auto& x : r.factors[k].numerators) x = g.c * x;
                r.factors[k].time_function = scaled(g.c, r.factors[k].time_function);
            }
            for (size_t k = first_impulse; k < r.impulses.size(); ++k)
                r.impulses[k].coefficient = g.c * r.impulses[k].coefficient;
            impulses_t = g.c * impulses_t;
            part_t = scaled(g.c, part_t);
            part_s = g.c * part_s;
        }
        r.result += impulses_t + shifted(part_t, g.T, t);
        r.expansion += (g.T.is_zero() ? ex(1) : GiNaC::exp(-g.T * s)) * part_s;
    }
    if (opt.time_domain) {
        b.theorems(groups);
        bool delays = std::any_of(groups.begin(), groups.end(),
                                  [](const work_group& g) { return !g.T.is_zero(); });
        if (opt.steps) writer.inverse(r, delays);
    }
    return r;
}

} // namespace sdomain::laplace::detail
