#include "response/poles.h"

#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "response/decide.h"
#include "stability/routh.h"

#include <algorithm>
#include <cmath>

namespace sdomain::response {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

std::complex<double> approx_of(const ex& e) {
    ex v = GiNaC::evalf(e);
    if (!is_a<numeric>(v)) return {NAN, NAN};
    return core::to_complex(ex_to<numeric>(v));
}

// f(-s) = +-f(s): the roots come in pairs r, -r (the only way an irreducible factor can have
// a root on the imaginary axis).
bool mirror_symmetric(const ex& f, const ex& s) {
    ex a = GiNaC::expand(f), b = GiNaC::expand(f.subs(s == -s));
    return (a - b).is_zero() || (a + b).is_zero();
}

} // namespace

std::vector<pole_location> locate_poles(const core::root_set& poles, const core::context& ctx) {
    std::vector<pole_location> out;
    for (const auto& r : poles.roots) {
        pole_location p;
        p.value = r.value;
        p.multiplicity = r.multiplicity;
        p.exact = r.exact;
        p.numeric = !core::has_symbol(r.value);
        if (p.numeric) p.approx = r.has_approx ? r.approx : approx_of(r.value);
        if (r.exact) {
            p.region = decided_sign(r.value.real_part(), ctx);
        } else {
            double re = p.approx.real(), tol = 1e-20 * std::max(1.0, std::abs(p.approx));
            bool symmetric = mirror_symmetric(poles.factors[r.factor].expr, ctx.s());
            if (symmetric && std::abs(re) <= tol)
                p.region = 0;
            else
                p.region = re < 0 ? -1 : 1;
        }
        out.push_back(p);
    }
    return out;
}

std::string pole_list_text(const std::vector<ex>& poles) {
    std::string out;
    for (size_t i = 0; i < poles.size(); ++i) {
        if (i) out += i + 1 == poles.size() ? " and " : ", ";
        out += "s = " + core::to_text(poles[i]);
    }
    return out;
}

namespace {

// The verdict of the Routh engine (exact root counts for numbers; for parameters the
// conditions, minimal under the assumptions). False when it could not run.
bool routh_verdict(const core::poly& den, const core::context& ctx, stability_verdict& v,
                   bool steps) {
    stability::routh_result rr;
    try {
        stability::routh_options o;
        o.steps = steps;
        rr = stability::analyze_routh(den.to_expr(ctx.s()), ctx, o);
    } catch (const unsupported_error&) { // beyond the Routh engine (degree, non-rational)
        return false;
    } catch (const input_error&) {
        return false;
    }
    v.stable = rr.stable;
    if (rr.roots) {
        v.rhp_count = rr.roots->rhp;
        v.jw_count = rr.roots->jw;
    }
    if (!rr.stable)
        for (const auto& c : rr.conditions.conditions) {
            v.conditions.push_back(c.text);
            v.conditions_latex.push_back(c.latex);
        }
    v.from_routh = true;
    if (steps) v.routh_steps = rr.steps;
    return true;
}

} // namespace

stability_verdict decide_stability(const core::poly& den, const std::vector<pole_location>& poles,
                                   const core::context& ctx, bool steps) {
    stability_verdict v;
    stability_verdict rv;
    // the Routh engine's answer unless it leaves the question open without conditions (then
    // the poles themselves, or the coefficient signs of orders 1 and 2, may still decide it)
    if (den.degree() >= 1 && routh_verdict(den, ctx, rv, steps) &&
        (rv.stable || !rv.conditions.empty())) {
        v = rv;
        for (const auto& p : poles) {
            if (p.region == 1) v.rhp.push_back(p.value);
            if (p.region == 0) v.jw.push_back(p.value);
        }
        if (v.stable && !*v.stable) {
            if (!v.rhp.empty())
                v.reason = "poles in the right half-plane at " + pole_list_text(v.rhp);
            if (!v.jw.empty())
                v.reason += (v.reason.empty() ? "" : "; ") +
                            std::string("poles on the imaginary axis at ") + pole_list_text(v.jw) +
                            " (marginally stable)";
            if (v.reason.empty()) {
                if (v.rhp_count > 0 || v.jw_count > 0)
                    v.reason = std::to_string(v.rhp_count) +
                               " pole(s) in the right half-plane and " +
                               std::to_string(v.jw_count) + " on the imaginary axis (Routh)";
                else
                    v.reason = "the Routh array shows poles on or right of the jw axis for every "
                               "parameter value the assumptions allow";
            }
        } else if (!v.stable) {
            v.reason = v.conditions.empty() ? "the assumptions do not decide where the poles lie"
                                            : "stable exactly when the Routh conditions hold";
        }
        return v;
    }
    bool open = false;
    int listed = 0;
    for (const auto& p : poles) listed += p.multiplicity;
    if (listed < den.degree()) open = true; // a factor whose roots have no closed form
    for (const auto& p : poles) {
        if (p.region == 1) v.rhp.push_back(p.value);
        if (p.region == 0) v.jw.push_back(p.value);
        if (p.region == 2) open = true;
    }
    if (!v.rhp.empty() || !v.jw.empty()) {
        v.stable = false;
        if (!v.rhp.empty()) v.reason = "poles in the right half-plane at " + pole_list_text(v.rhp);
        if (!v.jw.empty())
            v.reason += (v.reason.empty() ? "" : "; ") +
                        std::string("poles on the imaginary axis at ") + pole_list_text(v.jw) +
                        " (marginally stable)";
        return v;
    }
    if (!open) {
        v.stable = true;
        return v;
    }
    int n = den.degree();
    if (n == 1 || n == 2) {
        // orders 1 and 2: stable iff all coefficients have the sign of the leading one
        ex lc = den.leading();
        bool all = true, fail = false;
        for (int k = n - 1; k >= 0; --k) {
            ex r = GiNaC::normal(den.coeff(k) / lc);
            int sg = decided_sign(r, ctx);
            if (sg == 1) continue;
            all = false;
            if (sg == 0 || sg == -1) {
                fail = true;
                v.reason = "the coefficient of s^" + std::to_string(k) +
                           " over the leading one is " + core::to_text(r) +
                           ", not positive, so a pole lies on or right of the jw axis";
                continue;
            }
            condition_text c = sign_condition(r, 1, ctx);
            v.conditions.push_back(c.text);
            v.conditions_latex.push_back(c.latex);
        }
        if (fail) {
            v.stable = false;
            v.conditions.clear();
            v.conditions_latex.clear();
        } else if (all) {
            v.stable = true;
        } else {
            v.reason = "stable only when every coefficient of D(s) has the sign of the leading one";
        }
        return v;
    }
    v.reason = "the assumptions do not decide where the poles lie";
    return v;
}

dominant_result dominant_poles(const core::tf_result& tf, const std::vector<pole_location>& poles,
                               const core::context& ctx) {
    dominant_result d;
    const ex& s = ctx.s();
    if (poles.empty()) {
        d.note = "no poles";
        return d;
    }
    bool all_numeric = tf.poles.complete;
    for (const auto& p : poles) all_numeric = all_numeric && p.numeric;
    if (!all_numeric) {
        // symbolic: only when every pole is dominant (one real pole, or one pair)
        bool pair = poles.size() == 2 && tf.order == 2 && tf.poles.factors.size() == 1;
        if (poles.size() == 1 || pair) {
            d.available = true;
            for (const auto& p : poles)
                for (int m = 0; m < p.multiplicity; ++m) d.poles.push_back(p.value);
            d.note = "the only poles";
        } else {
            d.note = "the order of the poles along the real axis depends on the parameters";
        }
        return d;
    }
    for (const auto& p : poles)
        if (p.region != -1) {
            d.note = "not every pole is in the left half-plane: the poles at or right of the jw "
                     "axis dominate (the response does not settle)";
            return d;
        }
    std::vector<const pole_location*> order;
    for (const auto& p : poles) order.push_back(&p);
    std::stable_sort(order.begin(), order.end(),
                     [](const pole_location* a, const pole_location* b) {
                         if (a->approx.real() != b->approx.real())
                             return a->approx.real() > b->approx.real();
                         return a->approx.imag() > b->approx.imag();
                     });
    auto same_group = [](double a, double b) {
        return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a));
    };
    double re0 = order[0]->approx.real();
    size_t i = 0;
    std::vector<const pole_location*> dom, next;
    while (i < order.size() && same_group(order[i]->approx.real(), re0)) dom.push_back(order[i++]);
    if (i < order.size()) {
        double re1 = order[i]->approx.real();
        while (i < order.size() && same_group(order[i]->approx.real(), re1))
            next.push_back(order[i++]);
    }
    d.available = true;
    bool exact = true;
    for (const auto* p : dom) {
        exact = exact && p->exact;
        for (int m = 0; m < p->multiplicity; ++m) d.poles.push_back(p->value);
    }
    for (const auto* p : next) {
        exact = exact && p->exact;
        for (int m = 0; m < p->multiplicity; ++m) d.next.push_back(p->value);
    }
    if (next.empty()) {
        d.note = "all poles are equally far from the jw axis";
        return d;
    }
    d.ratio = next[0]->approx.real() / re0;
    bool far = *d.ratio >= 5;
    if (exact) {
        d.ratio_exact = GiNaC::normal(next[0]->value.real_part() / dom[0]->value.real_part());
        d.has_ratio_exact = true;
        far = decided_sign(d.ratio_exact - 5, ctx) >= 0;
    }
    if (!far) {
        d.note = "the next poles are less than 5 times as far from the jw axis: no reduced model";
        return d;
    }
    if (tf.dc_gain_infinite || tf.dc_gain.is_zero()) {
        d.note = "G(0) is not finite and non-zero: no reduced model with the same DC gain";
        return d;
    }
    // P(s) = prod (s - p)^m over the dominant group; model = G(0) P(0) / P(s)
    ex P = 1;
    if (exact) {
        for (const auto* p : dom) P *= GiNaC::pow(s - p->value, p->multiplicity);
        P = GiNaC::expand(P);
        ex real = 0;
        for (int k = 0; k <= P.degree(s); ++k)
            real += GiNaC::normal(P.coeff(s, k).real_part()) * GiNaC::pow(s, k);
        P = real;
    } else {
        std::vector<std::complex<double>> c{1.0}; // lowest power first
        for (const auto* p : dom)
            for (int m = 0; m < p->multiplicity; ++m) {
                std::vector<std::complex<double>> n(c.size() + 1, 0.0);
                for (size_t k = 0; k < c.size(); ++k) {
                    n[k + 1] += c[k];
                    n[k] -= p->approx * c[k];
                }
                c = n;
            }
        P = 0;
        for (size_t k = 0; k < c.size(); ++k)
            P += numeric(c[k].real()) * GiNaC::pow(s, static_cast<int>(k));
        d.reduced_exact = false;
    }
    ex P0 = P.subs(s == 0);
    ex k = GiNaC::normal(tf.dc_gain * P0);
    d.reduced = true;
    d.reduced_model = k / P;
    d.reduced_num = k;
    d.reduced_den = P;
    for (const auto& z : tf.zeros.roots) {
        if (core::has_symbol(z.value)) continue;
        std::complex<double> zv = z.has_approx ? z.approx : approx_of(z.value);
        if (std::abs(zv.real()) < 5 * std::abs(re0)) {
            d.note = "the zero at s = " + core::to_text(z.value) +
                     " is near the dominant poles: the reduced model, which drops it, is rough";
            break;
        }
    }
    return d;
}

} // namespace sdomain::response
