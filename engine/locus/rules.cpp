#include "locus/rules.h"

#include "core/digits.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/poly.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/roots.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sdomain::locus {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

constexpr int work_digits = 30;

using core::digits_guard;

numeric to_numeric(const ex& e) {
    ex f = GiNaC::evalf(e);
    if (!is_a<numeric>(f)) throw std::logic_error("locus: a value did not evaluate to a number");
    return ex_to<numeric>(f);
}

// p(x) in CLN floats (x complex).
numeric eval_numeric(const core::qpoly& p, const numeric& x) {
    numeric v = 0;
    const auto& c = p.coeffs();
    for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + *it;
    return v;
}

numeric factorial(int k) {
    numeric f = 1;
    for (int i = 2; i <= k; ++i) f *= i;
    return f;
}

// p^(k)(x)/k!: the coefficient of (s - x)^k in p, as a polynomial to evaluate at x.
core::qpoly taylor_poly(const core::qpoly& p, int k) {
    core::qpoly d = p;
    for (int i = 0; i < k; ++i) d = d.derivative();
    return d * (1 / factorial(k));
}

bool divides(const core::qpoly& f, const core::qpoly& p) {
    return core::rem(p, f).is_zero();
}

numeric tiny(int digits) {
    return GiNaC::pow(numeric(10), numeric(-digits));
}

} // namespace

std::vector<algebraic_point> roots_of(const core::qpoly& p, const core::context& ctx) {
    std::vector<algebraic_point> out;
    if (p.degree() < 1) return out;
    digits_guard guard(work_digits);
    const ex& s = ctx.s();
    core::root_set rs = core::find_roots(p.to_poly(), ctx);
    for (size_t idx = 0; idx < rs.factors.size(); ++idx) {
        const core::poly_factor& f = rs.factors[idx];
        core::qpoly fq = core::qpoly::from_expr(f.expr, s).monic();
        auto add = [&](algebraic_point pt) {
            pt.multiplicity = f.multiplicity;
            pt.factor = fq;
            if (pt.has_quad) {
                pt.value = pt.q.to_ex();
                pt.numeric_value = to_numeric(pt.value);
                pt.real = pt.q.is_real();
            } else {
                pt.numeric_value = to_numeric(pt.value);
                pt.real = pt.numeric_value.imag().is_zero();
            }
            pt.approx = core::to_complex(pt.numeric_value);
            out.push_back(std::move(pt));
        };
        if (fq.degree() == 1) {
            algebraic_point pt;
            pt.has_quad = true;
            pt.q = quad(-fq.coeff(0) / fq.coeff(1));
            add(pt);
        } else if (fq.degree() == 2) {
            for (const quad& q : quadratic_roots(fq)) {
                algebraic_point pt;
                pt.has_quad = true;
                pt.q = q;
                add(pt);
            }
        } else {
            for (const auto& r : rs.roots) {
                if (r.factor != static_cast<int>(idx)) continue;
                algebraic_point pt;
                pt.value = r.value;
                pt.exact = r.exact;
                add(pt);
            }
        }
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const algebraic_point& a, const algebraic_point& b) {
                         double ta = 1e-12 * std::max(1.0, std::abs(a.approx));
                         if (std::abs(a.approx.real() - b.approx.real()) > ta)
                             return a.approx.real() > b.approx.real();
                         return a.approx.imag() > b.approx.imag() + ta;
                     });
    return out;
}

std::vector<std::pair<core::qpoly, int>> factors_of(const std::vector<algebraic_point>& roots) {
    std::vector<std::pair<core::qpoly, int>> out;
    for (const auto& r : roots) {
        bool seen = false;
        for (const auto& f : out) seen = seen || f.first == r.factor;
        if (!seen) out.emplace_back(r.factor, r.multiplicity);
    }
    return out;
}

ex factored_expr(const numeric& lc, const std::vector<std::pair<core::qpoly, int>>& factors,
                 const ex& x) {
    numeric content = lc;
    ex prod = 1;
    for (const auto& [f, m] : factors) {
        // f monic rational: times the lcm of the denominators, divided by the gcd of the
        // numerators, is a primitive integer polynomial
        numeric l = 1, g = 0;
        for (const auto& c : f.coeffs()) l = GiNaC::lcm(l, c.denom());
        for (const auto& c : f.coeffs()) g = GiNaC::gcd(g, (c * l).numer());
        numeric scale = l / g;
        prod *= GiNaC::pow((f * scale).to_expr(x), m);
        content /= GiNaC::pow(scale, numeric(m));
    }
    return content * prod;
}

int effective_sign(const core::qpoly& B, int sign) {
    return B.leading().is_negative() ? -sign : sign;
}

GiNaC::ex normalize_degrees(const ex& angle, double value, double* normalized) {
    if (is_a<numeric>(angle) && ex_to<numeric>(angle).is_rational()) {
        numeric a = ex_to<numeric>(angle);
        while (a > 180) a -= 360;
        while (a <= -180) a += 360;
        if (normalized) *normalized = a.to_double();
        return a;
    }
    double n = std::ceil((value - 180.0) / 360.0);
    if (normalized) *normalized = value - 360.0 * n;
    return angle - 360 * numeric(static_cast<long>(n));
}

double degrees_of(std::complex<double> z) {
    double a = std::atan2(z.imag(), z.real()) * 180.0 / M_PI;
    return a <= -180.0 ? a + 360.0 : a;
}

std::vector<axis_segment> real_axis_segments(const std::vector<algebraic_point>& poles,
                                             const std::vector<algebraic_point>& zeros,
                                             int eff_sign) {
    struct pt {
        ex value;
        numeric x;
        int count;
    };
    std::vector<pt> pts;
    for (const auto* list : {&poles, &zeros})
        for (const auto& p : *list)
            if (p.real)
                pts.push_back(
                    {p.has_quad ? p.q.to_ex() : p.value, p.numeric_value.real(), p.multiplicity});
    std::sort(pts.begin(), pts.end(), [](const pt& a, const pt& b) { return a.x > b.x; });
    for (size_t i = 1; i < pts.size(); ++i) {
        numeric scale = std::max(numeric(1), GiNaC::abs(pts[i].x));
        if (GiNaC::abs(pts[i - 1].x - pts[i].x) < scale * tiny(25))
            throw unsupported_error(
                "two real poles/zeros agree to 25 digits; their order on the real axis "
                "cannot be decided numerically");
    }
    auto on = [&](int count) { return eff_sign > 0 ? count % 2 == 1 : count % 2 == 0; };
    std::vector<axis_segment> segs;
    bool open = false;
    axis_segment cur;
    int count = 0;
    size_t k = pts.size();
    for (size_t i = 0; i <= k; ++i) {
        // interval i: (pts[i], pts[i-1]) with `count` poles/zeros to its right
        bool upper_inf = i == 0, lower_inf = i == k;
        if (on(count)) {
            if (!open) {
                cur = axis_segment();
                cur.upper_infinite = upper_inf;
                if (!upper_inf) {
                    cur.upper = pts[i - 1].value;
                    cur.upper_value = pts[i - 1].x.to_double();
                }
                open = true;
            }
            cur.lower_infinite = lower_inf;
            if (!lower_inf) {
                cur.lower = pts[i].value;
                cur.lower_value = pts[i].x.to_double();
            }
        } else if (open) {
            segs.push_back(cur);
            open = false;
        }
        if (i < k) count += pts[i].count;
    }
    if (open) segs.push_back(cur);
    std::reverse(segs.begin(), segs.end()); // left to right
    return segs;
}

asymptote_rule asymptotes(const core::qpoly& A, const core::qpoly& B, int eff_sign) {
    asymptote_rule r;
    int n = A.degree(), m = B.degree();
    r.count = n - m;
    r.pole_sum = -A.coeff(n - 1) / A.coeff(n);
    r.zero_sum = m > 0 ? ex(-B.coeff(m - 1) / B.coeff(m)) : ex(0);
    if (r.count <= 0) return r;
    for (int k = 0; k < r.count; ++k) {
        numeric a = eff_sign > 0 ? numeric(180 * (2 * k + 1), r.count) : numeric(360 * k, r.count);
        double v;
        r.angles.push_back(normalize_degrees(a, a.to_double(), &v));
        r.angle_values.push_back(v);
    }
    r.centroid = (r.pole_sum - r.zero_sum) / r.count;
    r.centroid_value = ex_to<numeric>(r.centroid).to_double();
    return r;
}

const char* to_string(point_kind k) {
    switch (k) {
    case point_kind::locus:
        return "locus";
    case point_kind::complementary:
        return "complementary";
    case point_kind::pole:
        return "pole";
    case point_kind::off:
        break;
    }
    return "off";
}

break_rule break_points(const core::qpoly& A, const core::qpoly& B, int sign,
                        const core::context& ctx) {
    break_rule r;
    r.derivative_numerator = B * A.derivative() - B.derivative() * A;
    digits_guard guard(work_digits);
    std::vector<algebraic_point> roots = roots_of(r.derivative_numerator, ctx);
    r.factors = factors_of(roots);
    for (auto& pt : roots) {
        break_point bp;
        bp.branches = pt.multiplicity + 1;
        if (divides(pt.factor, A)) {
            bp.K = 0;
            bp.K_value = 0;
            bp.kind = point_kind::pole;
            bp.on_locus = true;
            bp.s = std::move(pt);
            r.points.push_back(std::move(bp));
            continue;
        }
        if (divides(pt.factor, B)) {
            r.notes.push_back(core::math("s = " + core::to_display(pt.value),
                                         "s = " + core::to_latex(pt.value)) +
                              " is a multiple zero of the loop (" +
                              core::math("K -> oo", "K \\to \\infty") +
                              " there): not a break point at a finite gain");
            continue;
        }
        bool real_K;
        int sgn = 0;
        if (pt.has_quad) {
            quad Kq = -eval(A, pt.q) / eval(B, pt.q);
            bp.K = Kq.to_ex();
            bp.K_value = Kq.approx();
            real_K = Kq.is_real();
            if (real_K) sgn = Kq.sign();
        } else {
            numeric Kn = -eval_numeric(A, pt.numeric_value) / eval_numeric(B, pt.numeric_value);
            bp.K_exact = false;
            numeric tol = GiNaC::abs(Kn) * tiny(20);
            real_K = pt.real || GiNaC::abs(Kn.imag()) <= tol;
            if (real_K) Kn = Kn.real();
            bp.K = Kn;
            bp.K_value = core::to_complex(Kn);
            if (real_K) sgn = Kn.is_positive() ? 1 : Kn.is_negative() ? -1 : 0;
        }
        if (real_K && sgn > 0)
            bp.kind = point_kind::locus;
        else if (real_K && sgn < 0)
            bp.kind = point_kind::complementary;
        else
            bp.kind = point_kind::off;
        bp.on_locus = (bp.kind == point_kind::locus && sign > 0) ||
                      (bp.kind == point_kind::complementary && sign < 0);
        bp.s = std::move(pt);
        r.points.push_back(std::move(bp));
    }
    return r;
}

jw_rule jw_crossings(const core::qpoly& A, const core::qpoly& B, int sign,
                     const core::context& ctx) {
    jw_rule r;
    auto split = [](const core::qpoly& p, core::qpoly& re, core::qpoly& im) {
        std::vector<numeric> cr, ci;
        for (int k = 0; k <= p.degree(); ++k) {
            numeric c = p.coeff(k);
            int quarter = k % 4; // j^k = 1, j, -1, -j
            numeric sg = (quarter == 0 || quarter == 1) ? 1 : -1;
            auto& dst = k % 2 == 0 ? cr : ci;
            size_t at = static_cast<size_t>(k / 2);
            if (dst.size() <= at) dst.resize(at + 1, 0);
            dst[at] += sg * c;
        }
        re = core::qpoly(cr);
        im = core::qpoly(ci);
    };
    split(A, r.RA, r.IA);
    split(B, r.RB, r.IB);
    r.eliminant = r.IA * r.RB - r.RA * r.IB;
    digits_guard guard(work_digits);

    auto classify = [&](jw_crossing& c, int sgn) { c.on_locus = sgn != 0 && sgn == sign; };

    // w = 0: a real root through the origin at K = -A(0)/B(0).
    numeric A0 = A.coeff(0), B0 = B.coeff(0);
    if (!A0.is_zero() && !B0.is_zero()) { // (A(0) = 0: a pole at the origin, K = 0 there)
        jw_crossing c;
        c.omega = 0;
        numeric K = -A0 / B0;
        c.K = K;
        c.K_value = K.to_double();
        classify(c, K.is_positive() ? 1 : -1);
        r.crossings.push_back(c);
    }
    if (r.eliminant.is_zero()) {
        r.whole_axis = true;
        r.notes.push_back(core::math("A(jw)*B(-jw)", "A(j\\omega) B(-j\\omega)") +
                          " is real for every " + core::math("w", "\\omega") +
                          ": the locus runs along the " + core::math("jw", "j\\omega") + " axis");
        return r;
    }
    std::vector<algebraic_point> us = roots_of(r.eliminant, ctx);
    r.eliminant_factors = factors_of(us);
    for (auto& u : us) {
        if (u.factor.degree() == 1 && u.factor.coeff(0).is_zero()) continue; // u = 0: done above
        bool positive;
        if (u.has_quad)
            positive = u.q.is_real() && u.q.sign() > 0;
        else
            positive = u.real && u.numeric_value.real().is_positive();
        if (!positive) continue;
        if (divides(u.factor, r.RA) && divides(u.factor, r.IA)) {
            r.notes.push_back(
                "an open-loop pole lies on the " + core::math("jw", "j\\omega") +
                " axis: a branch starts there at " + core::math("K = 0", "K = 0"));
            continue;
        }
        if (divides(u.factor, r.RB) && divides(u.factor, r.IB)) {
            r.notes.push_back(
                "an open-loop zero lies on the " + core::math("jw", "j\\omega") +
                " axis: a branch ends there (" + core::math("K -> oo", "K \\to \\infty") + ")");
            continue;
        }
        bool use_real = !divides(u.factor, r.RB);
        const core::qpoly &num = use_real ? r.RA : r.IA, &den = use_real ? r.RB : r.IB;
        jw_crossing c;
        int sgn;
        if (u.has_quad) {
            quad Kq = -eval(num, u.q) / eval(den, u.q);
            c.omega = sqrt_ex(u.q);
            c.omega_value = std::sqrt(u.q.approx().real());
            c.K = Kq.to_ex();
            c.K_value = Kq.approx().real();
            sgn = Kq.sign();
        } else {
            numeric un = u.numeric_value.real();
            numeric Kn = (-eval_numeric(num, un) / eval_numeric(den, un)).real();
            c.exact = false;
            c.omega = GiNaC::sqrt(un);
            c.omega = to_numeric(c.omega);
            c.omega_value = ex_to<numeric>(c.omega).to_double();
            c.K = Kn;
            c.K_value = Kn.to_double();
            sgn = Kn.is_positive() ? 1 : Kn.is_negative() ? -1 : 0;
        }
        classify(c, sgn);
        r.crossings.push_back(c);
    }
    std::stable_sort(
        r.crossings.begin(), r.crossings.end(),
        [](const jw_crossing& a, const jw_crossing& b) { return a.omega_value < b.omega_value; });
    return r;
}

namespace {

// Rule 7 at a complex root `at` of `own` (multiplicity k): near it own(s) ~ c*(s - at)^k and
// own + K*other = 0 (departure: own = A, other = B; arrival with the roles of K and 1/K
// swapped) gives (s - at)^k = -other(at)/(K*c), so the branches leave at the angles
// (arg(-sign*other(at)/c) + 360*j)/k.
std::vector<angle_rule> angles_at(const core::qpoly& own, const core::qpoly& other,
                                  const std::vector<algebraic_point>& own_roots,
                                  const std::vector<algebraic_point>& other_roots, int sign,
                                  bool own_are_poles) {
    std::vector<angle_rule> out;
    digits_guard guard(work_digits);
    for (size_t i = 0; i < own_roots.size(); ++i) {
        const algebraic_point& p = own_roots[i];
        if (p.real) continue;
        int k = p.multiplicity;
        core::qpoly lead = taylor_poly(own, k);
        ex base;
        double base_value;
        bool exact = p.has_quad;
        if (p.has_quad) {
            quad w = quad(-sign) * eval(other, p.q) / eval(lead, p.q);
            base = arg_degrees(w, &base_value);
        } else {
            numeric w = numeric(-sign) * eval_numeric(other, p.numeric_value) /
                        eval_numeric(lead, p.numeric_value);
            base_value = degrees_of(core::to_complex(w));
            base = base_value;
        }
        std::vector<angle_term> terms;
        double net = 0;
        for (int pass = 0; pass < 2; ++pass) {
            const auto& list = pass == 0 ? other_roots : own_roots;
            for (size_t j = 0; j < list.size(); ++j) {
                if (pass == 1 && j == i) continue;
                angle_term t;
                t.from = list[j].value;
                t.is_zero = (pass == 0) == own_are_poles;
                t.multiplicity = list[j].multiplicity;
                t.vector = p.approx - list[j].approx;
                t.angle = degrees_of(t.vector);
                net += (pass == 0 ? 1 : -1) * t.multiplicity * t.angle;
                terms.push_back(t);
            }
        }
        for (int j = 0; j < k; ++j) {
            angle_rule a;
            a.at = p;
            a.branch = j;
            a.exact = exact;
            ex raw = exact ? (base + 360 * j) / k : ex(numeric((base_value + 360.0 * j) / k));
            a.angle = normalize_degrees(raw, (base_value + 360.0 * j) / k, &a.angle_value);
            if (!exact) a.angle = numeric(a.angle_value);
            a.terms = terms;
            a.net = net;
            out.push_back(std::move(a));
        }
    }
    return out;
}

} // namespace

std::vector<angle_rule> departure_angles(const core::qpoly& A, const core::qpoly& B,
                                         const std::vector<algebraic_point>& poles,
                                         const std::vector<algebraic_point>& zeros, int sign) {
    return angles_at(A, B, poles, zeros, sign, true);
}

std::vector<angle_rule> arrival_angles(const core::qpoly& A, const core::qpoly& B,
                                       const std::vector<algebraic_point>& poles,
                                       const std::vector<algebraic_point>& zeros, int sign) {
    return angles_at(B, A, zeros, poles, sign, false);
}

} // namespace sdomain::locus
