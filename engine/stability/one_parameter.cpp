#include "stability/one_parameter.h"

#include "stability/conditions.h"
#include "stability/hurwitz.h"
#include "stability/isolation.h"

#include "core/print.h"
#include "core/refusals.h"
#include "core/context.h"
#include "core/numeric_roots.h"
#include "core/radicals.h"

#include <cmath>

namespace sdomain::stability {

using core::qpoly;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

qpoly one() {
    return qpoly({numeric(1)});
}

qpoly lcm(const qpoly& a, const qpoly& b) {
    return core::quo(a * b, core::gcd(a, b)).monic();
}

// The simplest rational (smallest denominator, then smallest size) in the open interval
// (lo, hi), hi = +infinity when `inf` is set. Samples people can read in the steps.
numeric simplest_between(const numeric& lo, const numeric& hi, bool inf = false) {
    if (!inf && lo < 0 && hi > 0) return 0;
    if (!inf && hi <= 0) return -simplest_between(-hi, -lo);
    // now 0 <= lo
    numeric n = GiNaC::iquo(lo.numer(), lo.denom()); // floor, as lo >= 0
    numeric cand = n + 1;
    if (inf || cand < hi) return cand;
    // lo and hi lie in [n, n + 1]: n + 1/x with x in (1/(hi - n), 1/(lo - n))
    numeric a = (hi - n).inverse();
    if (lo == n) return n + simplest_between(a, 0, true).inverse();
    return n + simplest_between(a, (lo - n).inverse()).inverse();
}

// The assumption expr REL 0 on K alone, as num/den.
struct k_assumption {
    qpoly num, den;
    core::relation rel;
};


qpoly at_rational(const std::vector<qpoly>& coeffs, const numeric& k) {
    // highest power first -> qpoly lowest first
    std::vector<numeric> c;
    for (auto it = coeffs.rbegin(); it != coeffs.rend(); ++it) c.push_back(it->eval(k));
    return qpoly(c);
}

// sqrt(v) for a rational or a + b*sqrt(d), denested when a^2 - b^2 d is a square.
ex sqrt_of(const ex& v0) {
    ex v = GiNaC::expand(v0);
    if (GiNaC::is_a<numeric>(v)) return core::sqrt_simplified(GiNaC::ex_to<numeric>(v));
    GiNaC::exmap found;
    ex root;
    for (GiNaC::const_preorder_iterator it = v.preorder_begin(); it != v.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::power>(*it) && it->op(1).is_equal(GiNaC::numeric(1, 2)) &&
            GiNaC::is_a<numeric>(it->op(0))) {
            root = *it;
            break;
        }
    if (root.is_zero()) return GiNaC::sqrt(v);
    ex a = v.coeff(root, 0), b = v.coeff(root, 1);
    if (!GiNaC::is_a<numeric>(a) || !GiNaC::is_a<numeric>(b)) return GiNaC::sqrt(v);
    numeric an = GiNaC::ex_to<numeric>(a), bn = GiNaC::ex_to<numeric>(b);
    numeric d = GiNaC::ex_to<numeric>(root.op(0));
    numeric c2 = an * an - bn * bn * d;
    if (!c2.is_negative() && an.is_positive()) {
        ex c = core::sqrt_simplified(c2);
        if (GiNaC::is_a<numeric>(c)) {
            numeric cn = GiNaC::ex_to<numeric>(c);
            numeric x = (an + cn) / 2, y = (an - cn) / 2;
            if (!y.is_negative())
                return core::sqrt_simplified(x) +
                       (bn.is_negative() ? -1 : 1) * core::sqrt_simplified(y);
        }
    }
    return GiNaC::sqrt(v);
}

// Value of a field element (polynomial in alpha) at x: exact for rational and quadratic
// alpha, else 0 with exact = false and the double in `approx`.
ex field_value(const qpoly& e, const real_number& x, bool& exact, double& approx) {
    exact = true;
    if (x.is_rational()) {
        numeric v = e.eval(x.root.lo);
        approx = v.to_double();
        return v;
    }
    if (x.has_exact) {
        ex v = 0;
        for (int i = 0; i <= e.degree(); ++i) v += e.coeff(i) * GiNaC::pow(x.exact, i);
        v = GiNaC::expand(v);
        auto value = core::numeric_value(v); // a constant: x.exact is a radical
        if (!value) throw std::logic_error("field_value: no numeric value of " + core::to_text(v));
        approx = value->to_double();
        return v;
    }
    exact = false;
    numeric a =
        rational_near(x, numeric(1, 1000000000) * numeric(1, 1000000000) * numeric(1, 1000000000));
    approx = e.eval(a).to_double();
    return 0;
}

} // namespace

bool factor_over(const one_parameter_analysis& a, const qpoly& q0, std::vector<int>& index,
                 std::vector<int>& mult, int& unit) {
    index.clear();
    mult.clear();
    if (q0.is_zero()) return false;
    qpoly q = q0;
    for (size_t i = 0; i < a.factors.size() && q.degree() > 0; ++i) {
        int m = 0;
        while (q.degree() >= a.factors[i].degree()) {
            qpoly qq, rr;
            core::divmod(q, a.factors[i], qq, rr);
            if (!rr.is_zero()) break;
            q = qq;
            ++m;
        }
        if (m) {
            index.push_back(static_cast<int>(i));
            mult.push_back(m);
        }
    }
    if (q.degree() > 0) return false;
    unit = q.leading().is_negative() ? -1 : 1;
    return true;
}

const GiNaC::symbol& root_placeholder() {
    static const GiNaC::symbol alpha("alpha");
    return alpha;
}

int sign_on_cell(const qpoly& f, const open_cell& c) {
    return f.sign_at(c.sample);
}
int sign_on_critical(const qpoly& f, critical_value& c) {
    return sign_at(f, c.at);
}

namespace {

// Beyond this size (degree of the critical value times the degree in s) the gcd over
// Q(alpha) costs seconds; the frequency is then found numerically (and said so).
constexpr int max_exact_field_work = 80;

void jw_crossing(const one_parameter_analysis& a, critical_value& c, boundary_point& b) {
    if (c.at.degree() > 2 &&
        c.at.degree() * (static_cast<int>(a.coeffs.size()) - 1) > max_exact_field_work) {
        numeric alpha = rational_near(c.at, numeric(1, 1000000000) * numeric(1, 1000000000) *
                                                numeric(1, 1000000000) * numeric(1, 1000000000));
        std::vector<numeric> pc;
        for (auto it = a.coeffs.rbegin(); it != a.coeffs.rend(); ++it)
            pc.push_back(it->eval(alpha));
        qpoly pk(pc);
        pk.strip_zero_roots();
        if (pk.degree() < 2) return;
        auto nr = core::solve_numeric(core::squarefree_part(pk), 30);
        // the pair closest to the axis (alpha is within 1e-36 of the crossing)
        double best = 1e300, w = 0;
        for (const auto& z : nr.roots) {
            std::complex<double> v = core::to_complex(z);
            if (v.imag() > 0 && std::abs(v.real()) < best) {
                best = std::abs(v.real());
                w = v.imag();
            }
        }
        if (w > 0 && best < 1e-9 * std::max(1.0, w)) {
            b.exact = false;
            b.omega.push_back(GiNaC::numeric(w));
            b.omega_value.push_back(w);
        }
        return;
    }
    number_field k(c.at.root.p);
    int n = static_cast<int>(a.coeffs.size()) - 1;
    field_poly p(n + 1);
    for (int i = 0; i <= n; ++i) p[n - i] = k.reduce(a.coeffs[i]);
    while (!p.empty() && p.back().is_zero()) p.pop_back();
    size_t z = 0;
    while (z < p.size() && p[z].is_zero()) ++z;
    p.erase(p.begin(), p.begin() + static_cast<long>(z));
    if (p.size() <= 1) return;
    // gcd(p(s), p(-s)) = h(s^2) with h = gcd(E, O) for p(s) = E(s^2) + s O(s^2), p(0) != 0:
    // half the degree of working with p(s) and p(-s).
    field_poly e, o;
    for (size_t i = 0; i < p.size(); ++i) (i % 2 == 0 ? e : o).push_back(p[i]);
    field_poly h = field_gcd(k, e, o);
    if (h.size() < 2) return;
    if (h.size() == 2) {
        qpoly u = h[0] * numeric(-1);      // monic: u* = -h0
        if (sign_at(u, c.at) >= 0) return; // not a pair on the axis
        bool exact = true;
        double approx = 0;
        ex uv = field_value(u, c.at, exact, approx);
        if (exact) {
            b.omega.push_back(sqrt_of(-uv));
        } else {
            // exact as a polynomial in the critical value alpha (a CRootOf)
            ex v = 0;
            for (int i = 0; i <= u.degree(); ++i)
                v += u.coeff(i) * GiNaC::pow(root_placeholder(), i);
            b.omega.push_back(GiNaC::sqrt(-v));
            b.in_root = true;
        }
        b.omega_value.push_back(std::sqrt(-approx));
        return;
    }
    // Several pairs at once.
    if (c.at.is_rational()) {
        std::vector<numeric> hq;
        for (const auto& e : h) hq.push_back(e.coeff(0));
        for (const auto& f : irreducible_factors(qpoly(hq))) {
            if (f.degree() <= 2) {
                for (auto& u : real_roots_of_irreducible(f)) {
                    if (u.approx >= 0) continue;
                    b.omega.push_back(sqrt_of(-u.exact));
                    b.omega_value.push_back(std::sqrt(-u.approx));
                }
            } else {
                for (auto& u : real_roots_of_irreducible(f)) {
                    if (u.approx >= 0) continue;
                    b.exact = false;
                    b.omega.push_back(GiNaC::numeric(std::sqrt(-u.approx)));
                    b.omega_value.push_back(std::sqrt(-u.approx));
                }
            }
        }
        return;
    }
    numeric alpha = rational_near(c.at, numeric(1, 1000000000) * numeric(1, 1000000000) *
                                            numeric(1, 1000000000));
    std::vector<numeric> hq;
    for (const auto& e : h) hq.push_back(e.eval(alpha));
    for (auto& u : isolate_roots(qpoly(hq))) {
        double v = approximate(u);
        if (v >= 0) continue;
        b.exact = false;
        b.omega.push_back(GiNaC::numeric(std::sqrt(-v)));
        b.omega_value.push_back(std::sqrt(-v));
    }
}

} // namespace

std::optional<one_parameter_analysis> analyze_one_parameter(const core::poly& p, const ex& kx,
                                                            const core::context& ctx,
                                                            const std::vector<ex>& candidates) {
    one_parameter_analysis a;
    a.param = kx;
    int n = p.degree();
    if (n < 0) return std::nullopt;

    // D(K) * p(s, K) with polynomial coefficients.
    std::vector<qpoly> nums, dens;
    auto to_fraction = [&](const ex& e, qpoly& num, qpoly& den) {
        ex nd = GiNaC::numer_denom(GiNaC::normal(e));
        num = qpoly::from_expr(nd.op(0), kx);
        den = qpoly::from_expr(nd.op(1), kx);
    };
    bool over_q = core::rational_or(
        [&] {
            for (const auto& c : p.coeffs()) {
                qpoly num, den;
                to_fraction(c, num, den);
                nums.push_back(num);
                dens.push_back(den);
            }
            return true;
        },
        [] { return false; });
    if (!over_q) return std::nullopt;
    a.denominator = one();
    for (const auto& d : dens) a.denominator = lcm(a.denominator, d);
    for (int i = 0; i <= n; ++i) a.coeffs.push_back(nums[i] * core::quo(a.denominator, dens[i]));
    a.leading = a.coeffs.front();
    a.constant = a.coeffs.back();
    if (n >= 2)
        a.hurwitz = hurwitz_determinant(a.coeffs, n - 1);
    else
        a.hurwitz = one();
    auto minors = hurwitz_minors(a.coeffs);
    for (const auto& m : minors) a.hurwitz_vanishes = a.hurwitz_vanishes || m.is_zero();

    // Assumptions on K alone.
    std::vector<k_assumption> assume;
    for (const auto& as : ctx.assumptions()) {
        auto ps = ctx.parameters_in(as.expr);
        if (ps.size() != 1 || !ps[0].is_equal(kx)) continue;
        if (as.expr.has(ctx.s()) || as.expr.has(ctx.t())) continue;
        k_assumption ka;
        if (!core::rational_or([&] { return to_fraction(as.expr, ka.num, ka.den), true; },
                               [] { return false; }))
            continue;
        ka.rel = as.rel;
        assume.push_back(ka);
    }

    // The critical set: irreducible factors with their sources.
    auto add_factors = [&](const qpoly& q0, unsigned src) {
        if (q0.is_zero()) return;
        // divide out the factors known already (cheap); factor only what is left
        qpoly q = q0;
        for (size_t i = 0; i < a.factors.size() && q.degree() > 0; ++i) {
            bool divides = false;
            while (q.degree() >= a.factors[i].degree()) {
                qpoly qq, rr;
                core::divmod(q, a.factors[i], qq, rr);
                if (!rr.is_zero()) break;
                q = qq;
                divides = true;
            }
            if (divides) a.factor_sources[i] |= src;
        }
        if (q.degree() < 1) return;
        for (const auto& f : irreducible_factors(q)) {
            bool found = false;
            for (size_t i = 0; i < a.factors.size(); ++i)
                if (a.factors[i] == f) {
                    a.factor_sources[i] |= src;
                    found = true;
                }
            if (!found) {
                a.factors.push_back(f);
                a.factor_sources.push_back(src);
            }
        }
    };
    add_factors(a.leading, src_leading);
    add_factors(a.constant, src_constant);
    if (n >= 2) add_factors(a.hurwitz, src_hurwitz);
    add_factors(a.denominator, src_denominator);
    for (const auto& ka : assume) {
        add_factors(ka.num, src_assumption);
        add_factors(ka.den, src_assumption);
    }
    for (const auto& c : candidates) {
        qpoly num, den;
        if (!core::rational_or([&] { return to_fraction(c, num, den), true; }, [] { return false; }))
            continue;
        add_factors(num, src_candidate);
        add_factors(den, src_candidate);
    }
    for (const auto& c : a.coeffs) add_factors(c, src_candidate);

    for (size_t i = 0; i < a.factors.size(); ++i)
        for (auto& r : real_roots_of_irreducible(a.factors[i])) {
            critical_value cv;
            cv.at = r;
            cv.sources = a.factor_sources[i];
            // insertion in increasing order
            size_t pos = a.critical.size();
            while (pos > 0 && compare(a.critical[pos - 1].at, cv.at) > 0) --pos;
            a.critical.insert(a.critical.begin() + static_cast<long>(pos), cv);
        }

    // Cells and their samples.
    size_t m = a.critical.size();
    a.cells.resize(m + 1);
    for (size_t i = 0; i <= m; ++i) {
        open_cell& c = a.cells[i];
        if (m == 0)
            c.sample = 0;
        else if (i == 0) {
            real_number& r = a.critical[0].at;
            c.sample = simplest_between(r.root.lo - 2, r.root.lo);
        } else if (i == m) {
            real_number& r = a.critical[m - 1].at;
            c.sample = simplest_between(r.root.hi, r.root.hi + 2);
        } else {
            real_number &lo = a.critical[i - 1].at, &hi = a.critical[i].at;
            rational_between(lo, hi); // separates the isolating intervals
            c.sample = simplest_between(lo.root.hi, hi.root.lo);
        }
    }
    // The sample of a cell must avoid the ends exactly: simplest_between is strict, and
    // the isolating intervals' ends are not roots, so the samples lie strictly inside.

    auto allowed_sign = [&](auto&& sign_of_poly) {
        for (const auto& ka : assume) {
            int sd = sign_of_poly(ka.den);
            if (sd == 0) return false;
            if (!holds(sign_of_poly(ka.num) * sd, ka.rel)) return false;
        }
        return true;
    };

    for (auto& c : a.cells) {
        c.allowed = allowed_sign([&](const qpoly& f) { return f.sign_at(c.sample); });
        qpoly pk = at_rational(a.coeffs, c.sample);
        c.counts = count_roots(pk);
        c.stable = c.counts.stable();
    }
    for (size_t i = 0; i < m; ++i) {
        critical_value& cv = a.critical[i];
        cv.allowed = allowed_sign([&](const qpoly& f) { return sign_at(f, cv.at); });
        if (sign_at(a.denominator, cv.at) == 0) {
            cv.undefined = true;
            cv.stable = false;
            continue;
        }
        if (cv.at.is_rational()) {
            qpoly pk = at_rational(a.coeffs, cv.at.root.lo);
            if (pk.is_zero()) {
                cv.undefined = cv.vanishes = true;
                continue;
            }
            cv.degree = pk.degree();
            cv.counts = count_roots(pk);
            cv.stable = cv.counts->stable();
            continue;
        }
        if (sign_at(a.leading, cv.at) != 0) {
            cv.degree = n;
            if (cv.sources & (src_constant | src_hurwitz)) {
                cv.stable = false; // a root at 0, or a pair r, -r: never stable
            } else {
                cv.stable = a.cells[i].stable; // nothing crosses here
                cv.counts = a.cells[i].counts;
            }
            continue;
        }
        // The degree drops at an irrational value: Hurwitz on the reduced polynomial.
        size_t j = 0;
        while (j < a.coeffs.size() && sign_at(a.coeffs[j], cv.at) == 0) ++j;
        if (j == a.coeffs.size()) {
            cv.undefined = cv.vanishes = true;
            continue;
        }
        std::vector<qpoly> red(a.coeffs.begin() + static_cast<long>(j), a.coeffs.end());
        cv.degree = static_cast<int>(red.size()) - 1;
        int lead = sign_at(red.front(), cv.at);
        bool ok = true;
        auto rm = hurwitz_minors(red);
        if (static_cast<int>(rm.size()) < cv.degree) ok = false;
        for (size_t k = 0; ok && k < rm.size(); ++k) {
            int sg = sign_at(rm[k], cv.at);
            if ((k + 1) % 2 == 1) sg *= lead;
            if (sg <= 0) ok = false;
        }
        cv.stable = ok;
    }

    // Maximal runs of stable allowed elements. Element 2i is cell i, 2i+1 critical i.
    size_t elements = 2 * m + 1;
    auto stable_el = [&](size_t e) {
        if (e % 2 == 0) return a.cells[e / 2].allowed && a.cells[e / 2].stable;
        const critical_value& cv = a.critical[e / 2];
        return cv.allowed && cv.stable;
    };
    bool any_allowed = false, all_stable = true, any_stable = false;
    for (size_t e = 0; e < elements; ++e) {
        bool al = e % 2 == 0 ? a.cells[e / 2].allowed : a.critical[e / 2].allowed;
        if (!al) continue;
        any_allowed = true;
        bool st = stable_el(e);
        all_stable = all_stable && st;
        any_stable = any_stable || st;
    }
    a.always = any_allowed && all_stable;
    a.never = !any_stable;
    for (size_t e = 0; e < elements;) {
        if (!stable_el(e)) {
            ++e;
            continue;
        }
        size_t f = e;
        while (f + 1 < elements && stable_el(f + 1)) ++f;
        stable_range r;
        if (e % 2 == 1) {
            r.lower = static_cast<int>(e / 2);
            r.lower_open = false;
        } else if (e > 0) {
            r.lower = static_cast<int>(e / 2) - 1;
        }
        if (f % 2 == 1) {
            r.upper = static_cast<int>(f / 2);
            r.upper_open = false;
        } else if (f + 1 < elements) {
            r.upper = static_cast<int>(f / 2);
        }
        a.ranges.push_back(r);
        e = f + 1;
    }

    // Counts that hold everywhere.
    std::optional<root_counts> same;
    bool constant = true;
    for (size_t e = 0; e < elements && constant; ++e) {
        std::optional<root_counts> c;
        bool al;
        if (e % 2 == 0) {
            al = a.cells[e / 2].allowed;
            c = a.cells[e / 2].counts;
        } else {
            al = a.critical[e / 2].allowed;
            c = a.critical[e / 2].counts;
        }
        if (!al) continue;
        if (!c || (same && *same != *c))
            constant = false;
        else
            same = c;
    }
    if (constant && same && !a.hurwitz.is_zero()) a.constant_counts = same;

    // What happens at the finite ends.
    std::vector<int> ends;
    for (const auto& r : a.ranges) {
        if (r.lower) ends.push_back(*r.lower);
        if (r.upper) ends.push_back(*r.upper);
    }
    for (int idx : ends) {
        bool seen = false;
        for (const auto& b : a.boundary) seen = seen || b.critical == idx;
        if (seen) continue;
        critical_value& cv = a.critical[idx];
        boundary_point b;
        b.critical = idx;
        if (cv.vanishes)
            b.kinds.push_back("vanishes");
        else if (cv.undefined)
            b.kinds.push_back("undefined");
        else {
            if (sign_at(a.leading, cv.at) == 0) b.kinds.push_back("infinity");
            if (sign_at(a.constant, cv.at) == 0) {
                b.kinds.push_back("origin");
                b.omega.push_back(0);
                b.omega_value.push_back(0);
            }
            if (n >= 2 && sign_at(a.hurwitz, cv.at) == 0) {
                size_t before = b.omega.size();
                jw_crossing(a, cv, b);
                if (b.omega.size() > before) b.kinds.push_back("imaginary_axis");
            }
        }
        if (b.kinds.empty()) b.kinds.push_back("assumption");
        a.boundary.push_back(b);
    }
    return a;
}

} // namespace sdomain::stability
