// The Bode construction (bode.h): Bode form, corners, straight-line magnitude and phase,
// resonance and closed-loop bandwidth.
#include "frequency/bode.h"

#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/qpoly.h"
#include "core/roots.h"
#include "core/sign.h"
#include "core/transfer_function.h"
#include "stability/root_count.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace sdomain::frequency {

using core::math;
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

double to_double(const ex& e) {
    ex v = GiNaC::evalf(e);
    if (is_a<numeric>(v) && ex_to<numeric>(v).is_real()) return ex_to<numeric>(v).to_double();
    return std::numeric_limits<double>::quiet_NaN();
}

/// Exact: no symbol and no float anywhere in it.
bool is_exact_number(const ex& e) {
    if (is_a<numeric>(e)) return ex_to<numeric>(e).is_rational();
    if (is_a<GiNaC::symbol>(e)) return false;
    for (const auto& x : e)
        if (!is_exact_number(x)) return false;
    return true;
}

/// a == b for two corner frequencies: exactly when both are exact, else to 1e-12.
bool same_frequency(const ex& a, double av, const ex& b, double bv) {
    if (is_exact_number(a) && is_exact_number(b)) return GiNaC::normal(a - b).is_zero();
    return std::abs(av - bv) <= 1e-12 * std::max(1.0, std::abs(av));
}

/// log10 of a positive exact number: an integer for a power of 10, else log(x)/log(10).
ex log10_exact(const ex& x0) {
    ex x = GiNaC::normal(x0);
    if (is_a<numeric>(x) && ex_to<numeric>(x).is_rational()) {
        numeric q = ex_to<numeric>(x);
        for (int k = -30; k <= 30; ++k)
            if (q == GiNaC::pow(numeric(10), numeric(k))) return k;
    }
    return GiNaC::log(x) / GiNaC::log(ex(10));
}

/// sqrt(q) of a non-negative rational with the square factors taken out (sqrt(24) = 2 sqrt(6),
/// sqrt(23/25) = sqrt(23)/5); GiNaC leaves sqrt(24) as it is.
ex sqrt_rational(const numeric& q) {
    if (q.is_zero()) return 0;
    // n = outside^2 * (what is left), trying the squares of 2 .. 10^5
    auto split = [](numeric n, numeric& outside) {
        outside = 1;
        for (long p = 2; p <= 100000 && numeric(p * p) <= n; ++p) {
            while (GiNaC::irem(n, numeric(p * p)).is_zero()) {
                n = n / numeric(p * p);
                outside *= p;
            }
        }
        return n;
    };
    numeric a, b;
    numeric na = split(q.numer(), a), nb = split(q.denom(), b);
    // sqrt(na/nb) = sqrt(na nb)/nb
    return a / (b * nb) * GiNaC::sqrt(ex(na * nb));
}

/// sqrt(e): sqrt_rational for a rational e, GiNaC's sqrt otherwise.
ex sqrt_exact(const ex& e0) {
    ex e = GiNaC::normal(e0);
    if (is_a<numeric>(e) && ex_to<numeric>(e).is_rational() && !ex_to<numeric>(e).is_negative())
        return sqrt_rational(ex_to<numeric>(e));
    return GiNaC::sqrt(e);
}

/// Does a frequency need brackets after "s/"?
bool needs_brackets(const ex& w) {
    if (is_a<numeric>(w)) return ex_to<numeric>(w).is_rational() && !ex_to<numeric>(w).is_integer();
    return is_a<GiNaC::add>(w) || is_a<GiNaC::mul>(w);
}

/// A term c*v of a Bode factor as the course writes it ("+ s/10", "- 3*s/4", "+ s^2/100").
void bode_term(const ex& c, const std::string& v, const std::string& v_latex, std::string& plain,
               std::string& latex) {
    if (c.is_zero()) return;
    ex a = c;
    bool neg = is_a<numeric>(c) ? ex_to<numeric>(c).is_negative() : to_double(c) < 0;
    if (neg) a = -c;
    plain += neg ? " - " : " + ";
    latex += neg ? " - " : " + ";
    if (is_a<numeric>(a) && ex_to<numeric>(a).is_rational()) {
        numeric q = ex_to<numeric>(a);
        std::string n = core::to_text(q.numer()), d = core::to_text(q.denom());
        std::string p = q.numer() == 1 ? v : n + "*" + v;
        std::string pl = q.numer() == 1 ? v_latex : n + v_latex;
        plain += q.denom() == 1 ? p : p + "/" + d;
        latex += q.denom() == 1 ? pl : "\\frac{" + pl + "}{" + d + "}";
        return;
    }
    plain += core::to_text(a) + "*" + v;
    latex += core::to_latex(a) + " " + v_latex;
}

/// 1 + s/w, 1 - s/w.
void real_factor_text(bode_corner& c) {
    std::string w = core::to_text(c.omega), wl = core::to_latex(c.omega);
    std::string sg = c.right_half_plane ? " - " : " + ";
    if (c.omega.is_equal(1)) {
        c.factor_text = "1" + sg + "s";
        c.factor_latex = c.factor_text;
        return;
    }
    if (is_a<numeric>(c.omega) && ex_to<numeric>(c.omega).is_rational()) {
        c.factor_text.clear();
        c.factor_latex.clear();
        std::string p = "1", l = "1";
        bode_term(c.right_half_plane ? ex(-1 / c.omega) : ex(1 / c.omega), "s", "s", p, l);
        c.factor_text = p;
        c.factor_latex = l;
        return;
    }
    c.factor_text = "1" + sg + "s/" + (needs_brackets(c.omega) ? "(" + w + ")" : w);
    c.factor_latex = "1" + sg + "\\frac{s}{" + wl + "}";
}

/// 1 + 2 zeta s/wn + s^2/wn^2 with its coefficients worked out.
void quadratic_factor_text(bode_corner& c, const ex& c1, const ex& c2) {
    std::string p = "1", l = "1";
    bode_term(c1, "s", "s", p, l);
    bode_term(c2, "s^2", "s^{2}", p, l);
    c.factor_text = p;
    c.factor_latex = l;
}

// ---- the corners ------------------------------------------------------------------------

/// G = 0 has no logarithm; complex coefficients have no Bode form (the magnitude is not even in w).
void refuse_unfit(const core::rational_function& rf) {
    if (rf.num.is_zero())
        throw input_error("bode: G = 0 has no Bode plot (its magnitude in dB is minus infinity)");
    for (const core::poly* p : {&rf.num, &rf.den})
        for (const auto& c : p->coeffs())
            if (!GiNaC::normal(GiNaC::imag_part(c)).is_zero())
                throw unsupported_error("bode: G has the complex coefficient " + core::to_text(c) +
                                        "; the Bode form needs real coefficients");
}

/// The parameter check: a parameter may be a gain, never a corner.
void refuse_parametric_factor(const core::poly_factor& f, const core::context& ctx) {
    auto ps = ctx.parameters_in(f.expr);
    if (ps.empty()) return;
    throw unsupported_error(
        "bode: the factor " + core::to_text(f.expr) + " depends on the parameter " +
        core::to_text(ps.front()) +
        ", so a corner frequency would; a parameter may only be a gain (give it a value)");
}

/// A real pole or zero r: the corner |r|, the factor 1 + s/|r| (1 - s/r in the right half-plane).
bode_corner real_corner(const ex& r, bool exact, bool pole, int m, const ex& s) {
    bode_corner c;
    c.pole = pole;
    c.multiplicity = m;
    c.order = m;
    c.exact = exact;
    double rv = to_double(GiNaC::real_part(r));
    c.right_half_plane = rv > 0;
    c.omega = exact ? (c.right_half_plane ? r : ex(GiNaC::normal(-r))) : ex(numeric(std::abs(rv)));
    c.omega_value = std::abs(rv);
    c.factor = c.right_half_plane ? 1 - s / c.omega : 1 + s / c.omega;
    real_factor_text(c);
    int sgn = pole ? -1 : 1;
    c.slope_change = sgn * 20 * m;
    c.phase_change = (c.right_half_plane ? -sgn : sgn) * 90 * m;
    return c;
}

/// A pair from wn^2 and 2 zeta wn (exact or floats).
bode_corner quadratic_corner(const ex& wn2, const ex& two_zeta_wn, bool exact, bool pole, int m,
                             const ex& s) {
    bode_corner c;
    c.pole = pole;
    c.quadratic = true;
    c.multiplicity = m;
    c.order = 2 * m;
    c.exact = exact;
    c.omega = sqrt_exact(wn2);
    // zeta = (2 zeta wn)/(2 wn): through zeta^2 when that is rational (sqrt(24) -> 2 sqrt(6))
    ex z2 = GiNaC::normal(two_zeta_wn * two_zeta_wn / (4 * wn2));
    bool neg_b = to_double(two_zeta_wn) < 0;
    if (exact && is_a<numeric>(z2) && ex_to<numeric>(z2).is_rational())
        c.zeta = neg_b ? ex(-sqrt_exact(z2)) : sqrt_exact(z2);
    else
        c.zeta = GiNaC::normal(two_zeta_wn / (2 * c.omega));
    if (!exact) {
        c.omega = GiNaC::evalf(c.omega);
        c.zeta = GiNaC::evalf(c.zeta);
    }
    c.omega_value = to_double(c.omega);
    c.zeta_value = to_double(c.zeta);
    c.right_half_plane = c.zeta_value < 0;
    ex c1 = GiNaC::normal(two_zeta_wn / wn2), c2 = GiNaC::normal(1 / wn2);
    c.factor = 1 + c1 * s + c2 * s * s;
    quadratic_factor_text(c, c1, c2);
    int sgn = pole ? -1 : 1;
    c.slope_change = sgn * 40 * m;
    c.phase_change = (c.right_half_plane ? -sgn : sgn) * 180 * m;
    return c;
}

/// Only numbers, sums, products and rational powers (no conjugate, abs, atan2 left by a
/// complex radical): a corner printed exactly must be one of these.
bool is_radical(const ex& e) {
    if (is_a<numeric>(e)) return true;
    if (is_a<GiNaC::power>(e)) return is_a<numeric>(e.op(1)) && is_radical(e.op(0));
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
        for (const auto& x : e)
            if (!is_radical(x)) return false;
        return true;
    }
    return false;
}

/// a s^4 + b s^2 + c over Q (irreducible): with D = B^2 - 4C (B = b/a, C = c/a) negative,
/// (s^2 + p s + q)(s^2 - p s + q), q = sqrt(C), p = sqrt(2q - B); else s^2 = u = (-B +- sqrt(D))/2,
/// an undamped pair wn^2 = -u for u < 0, the real roots +-sqrt(u) for u > 0.
void biquadratic_corners(const core::poly& p, bool pole, int m, const ex& s,
                         std::vector<bode_corner>& out) {
    ex B = GiNaC::normal(p.coeff(2) / p.coeff(4)), C = GiNaC::normal(p.coeff(0) / p.coeff(4));
    ex D = GiNaC::normal(B * B - 4 * C);
    if (to_double(D) < 0) {
        ex q = sqrt_exact(C), pp = sqrt_exact(GiNaC::normal(2 * q - B));
        out.push_back(quadratic_corner(q, pp, true, pole, m, s));
        out.push_back(quadratic_corner(q, -pp, true, pole, m, s));
        return;
    }
    for (int sg : {1, -1}) {
        ex u = GiNaC::normal((-B + sg * sqrt_exact(D)) / 2);
        if (to_double(u) < 0) {
            out.push_back(quadratic_corner(GiNaC::normal(-u), 0, true, pole, m, s));
        } else {
            out.push_back(real_corner(sqrt_exact(u), true, pole, m, s));
            out.push_back(real_corner(-sqrt_exact(u), true, pole, m, s));
        }
    }
}

/// Corners of one irreducible factor (not s itself).
void factor_corners(const core::root_set& rs, int idx, bool pole, const ex& s,
                    std::vector<bode_corner>& out) {
    const core::poly_factor& f = rs.factors[idx];
    int m = f.multiplicity;
    core::poly p = core::poly::from_expr(f.expr, s);
    if (f.degree == 2 && f.exact) {
        // a s^2 + b s + c irreducible over Q: a pair unless the discriminant is positive
        ex a = p.coeff(2), b = p.coeff(1), c = p.coeff(0);
        double disc = to_double(b * b - 4 * a * c);
        if (disc <= 0) {
            out.push_back(
                quadratic_corner(GiNaC::normal(c / a), GiNaC::normal(b / a), true, pole, m, s));
            return;
        }
    }
    if (f.degree == 4 && f.exact && p.is_rational() && p.coeff(1).is_zero() &&
        p.coeff(3).is_zero()) {
        biquadratic_corners(p, pole, m, s, out);
        return;
    }
    for (const core::root& r : rs.roots) {
        if (r.factor != idx) continue;
        std::complex<double> z = r.approx;
        bool exact = r.exact;
        bool real = exact ? GiNaC::normal(GiNaC::imag_part(r.value)).is_zero()
                          : std::abs(z.imag()) <= 1e-25 * std::max(1.0, std::abs(z));
        if (real) {
            exact = exact && is_radical(r.value);
            out.push_back(real_corner(exact ? r.value : ex(numeric(z.real())), exact, pole, m, s));
        } else if (z.imag() > 0) {
            ex wn2 = exact ? GiNaC::normal(GiNaC::expand(r.value * r.value.conjugate())) : ex(0);
            ex b = exact ? GiNaC::normal(-2 * GiNaC::real_part(r.value)) : ex(0);
            if (!exact || !is_radical(wn2) || !is_radical(b)) {
                exact = false; // the radicals did not simplify: the pair from its value
                wn2 = numeric(std::norm(z));
                b = numeric(-2 * z.real());
            }
            out.push_back(quadratic_corner(wn2, b, exact, pole, m, s));
        }
    }
}

/// Corners of num (zeros) or den (poles); returns the multiplicity of s = 0.
int collect_corners(const core::poly& p, bool pole, const core::context& ctx,
                    std::vector<bode_corner>& out, bool& exact) {
    int origin = p.zero_root_multiplicity();
    if (p.degree() == origin) return origin;
    core::root_set rs = core::find_roots(p, ctx);
    const ex& s = ctx.s();
    for (int i = 0; i < static_cast<int>(rs.factors.size()); ++i) {
        const core::poly_factor& f = rs.factors[i];
        if (f.degree == 1 && GiNaC::expand(f.expr).is_equal(s)) continue; // the origin
        refuse_parametric_factor(f, ctx);
        if (!f.solved)
            throw unsupported_error("bode: the factor " + core::to_text(f.expr) +
                                    " was not solved");
        if (!f.exact) exact = false;
        factor_corners(rs, i, pole, s, out);
    }
    return origin;
}

// ---- the straight lines -----------------------------------------------------------------

/// The distinct corner frequencies, sorted, with the slope change at each.
struct corner_group {
    ex omega;
    double value;
    int slope_change = 0;
};

std::vector<corner_group> group_corners(const std::vector<bode_corner>& cs) {
    std::vector<corner_group> g;
    for (const auto& c : cs) {
        if (!g.empty() && same_frequency(g.back().omega, g.back().value, c.omega, c.omega_value))
            g.back().slope_change += c.slope_change;
        else
            g.push_back({c.omega, c.omega_value, c.slope_change});
    }
    return g;
}

double db_of(const ex& magnitude, bool& known) {
    double v = to_double(magnitude);
    known = std::isfinite(v) && v > 0;
    return known ? 20 * std::log10(v) : 0;
}

/// |K_B|: the gain itself when positive or of open sign (taken positive, noted), its
/// negative when negative.
ex abs_gain(const ex& K, int sign) {
    return sign < 0 ? ex(GiNaC::normal(-K)) : K;
}

void magnitude_segments(bode_result& r, const std::vector<corner_group>& groups) {
    ex absK = abs_gain(r.bode_gain, r.bode_gain_sign);
    // the asymptote at w: |K_B| w^(-N) prod_{w_c < w} (w/w_c)^(slope_c/20)
    auto level = [&](size_t upto, const ex& w) {
        ex m = absK * GiNaC::pow(w, -r.type);
        for (size_t i = 0; i < upto; ++i)
            m *= GiNaC::pow(w / groups[i].omega, groups[i].slope_change / 20);
        return ex(GiNaC::normal(m));
    };
    int slope = -20 * r.type;
    ex from = 0;
    for (size_t i = 0; i <= groups.size(); ++i) {
        magnitude_segment seg;
        seg.from = from;
        seg.slope = slope;
        if (i > 0) {
            seg.from_magnitude = level(i, from);
            seg.from_db = db_of(seg.from_magnitude, seg.from_db_known);
        }
        if (i < groups.size()) {
            seg.to = groups[i].omega;
            seg.to_magnitude = level(i, seg.to);
            seg.to_db = db_of(seg.to_magnitude, seg.to_db_known);
            slope += groups[i].slope_change;
            from = groups[i].omega;
        } else {
            seg.to_infinite = true;
        }
        r.magnitude.push_back(seg);
    }
    r.high_slope = slope;
    r.low_magnitude_at_1 = absK;
    GiNaC::realsymbol omega("omega");
    r.low_line_db = 20 * log10_exact(absK) - 20 * r.type * log10_exact(omega);
    r.low_db_at_1 = db_of(absK, r.low_db_known);
}

/// One factor's straight-line phase: 0 below `a`, `delta` above `b`, linear in log10 w between
/// (a == b: a jump).
struct phase_piece {
    ex a, b;
    double av, bv;
    int delta;
};

ex piece_phase(const phase_piece& p, const ex& w, double wv, bool after_jump) {
    if (p.av == p.bv) return (wv > p.av || (after_jump && wv == p.av)) ? ex(p.delta) : ex(0);
    if (wv <= p.av) return 0;
    if (wv >= p.bv) return p.delta;
    return ex(p.delta) / 2 * log10_exact(w / p.a);
}

void phase_segments(bode_result& r) {
    std::vector<phase_piece> pieces;
    for (const auto& c : r.corners) {
        if (c.quadratic && c.zeta_value == 0)
            pieces.push_back({c.omega, c.omega, c.omega_value, c.omega_value, c.phase_change});
        else
            pieces.push_back({c.omega / 10, c.omega * 10, c.omega_value / 10, c.omega_value * 10,
                              c.phase_change});
    }
    // the break points, sorted and distinct
    std::vector<std::pair<ex, double>> br;
    for (const auto& p : pieces) {
        br.emplace_back(GiNaC::normal(p.a), p.av);
        br.emplace_back(GiNaC::normal(p.b), p.bv);
    }
    std::stable_sort(br.begin(), br.end(),
                     [](const auto& x, const auto& y) { return x.second < y.second; });
    std::vector<std::pair<ex, double>> pts;
    for (const auto& b : br)
        if (pts.empty() || !same_frequency(pts.back().first, pts.back().second, b.first, b.second))
            pts.push_back(b);
    auto phase_at = [&](const ex& w, double wv, bool after) {
        ex ph = r.low_phase;
        for (const auto& p : pieces) ph += piece_phase(p, w, wv, after);
        return r.exact ? GiNaC::expand(ph) : GiNaC::evalf(ph);
    };
    auto slope_on = [&](double lo, double hi) {
        ex sl = 0;
        for (const auto& p : pieces)
            if (p.av != p.bv && p.av <= lo * (1 + 1e-12) && p.bv >= hi * (1 - 1e-12))
                sl += ex(p.delta) / 2;
        return sl;
    };
    ex from = 0;
    double fromv = 0;
    for (size_t i = 0; i <= pts.size(); ++i) {
        phase_segment seg;
        seg.from = from;
        seg.from_phase = i == 0 ? r.low_phase : phase_at(from, fromv, true);
        if (i < pts.size()) {
            seg.to = pts[i].first;
            seg.to_phase = phase_at(seg.to, pts[i].second, false);
            seg.slope = i == 0 ? ex(0) : slope_on(fromv, pts[i].second);
        } else {
            seg.to_infinite = true;
            seg.to_phase = r.high_phase;
            seg.slope = 0;
        }
        seg.from_phase_value = to_double(seg.from_phase);
        seg.to_phase_value = to_double(seg.to_phase);
        seg.slope_value = to_double(seg.slope);
        r.phase.push_back(seg);
        if (i < pts.size()) {
            // an undamped pair's jump at this point: a segment of its own
            ex after = phase_at(pts[i].first, pts[i].second, true);
            if (!GiNaC::expand(after - seg.to_phase).is_zero()) {
                phase_segment j;
                j.from = j.to = pts[i].first;
                j.from_phase = seg.to_phase;
                j.to_phase = after;
                j.from_phase_value = to_double(j.from_phase);
                j.to_phase_value = to_double(j.to_phase);
                j.slope = 0;
                j.jump = true;
                r.phase.push_back(j);
            }
            from = pts[i].first;
            fromv = pts[i].second;
        }
    }
}

// ---- resonance and bandwidth ------------------------------------------------------------

void resonances(bode_result& r) {
    for (const auto& c : r.corners) {
        if (!c.quadratic || !c.pole || c.zeta_value <= 0) continue;
        ex z2 = GiNaC::normal(c.zeta * c.zeta);
        bool under = is_a<numeric>(z2) && ex_to<numeric>(z2).is_rational()
                         ? ex_to<numeric>(z2) < numeric(1, 2)
                         : c.zeta_value * c.zeta_value < 0.5;
        if (!under) continue;
        bode_resonance res;
        res.omega_n = c.omega;
        res.zeta = c.zeta;
        res.exact = c.exact;
        // through the squares: w_r^2 = wn^2 (1 - 2 zeta^2), M_r^2 = 1/(4 zeta^2 (1 - zeta^2))
        res.omega_r = sqrt_exact(GiNaC::normal(c.omega * c.omega * (1 - 2 * z2)));
        res.M_r = sqrt_exact(GiNaC::normal(1 / (4 * z2 * (1 - z2))));
        // a repeated pair peaks at the same frequency, its height to the power m
        if (c.multiplicity > 1) res.M_r = GiNaC::pow(res.M_r, c.multiplicity);
        if (!c.exact) {
            res.omega_r = GiNaC::evalf(res.omega_r);
            res.M_r = GiNaC::evalf(res.M_r);
        }
        res.omega_r_value = to_double(res.omega_r);
        res.M_r_value = to_double(res.M_r);
        res.M_r_db = 20 * std::log10(res.M_r_value);
        r.resonances.push_back(res);
    }
}

/// |p(jw)|^2 as a polynomial in x = w^2 (p with rational coefficients).
core::qpoly abs_square_in_x(const core::poly& p) {
    GiNaC::realsymbol w("w");
    ex pj = p.eval(GiNaC::I * w), pm = p.eval(-GiNaC::I * w);
    return core::qpoly::from_expr(GiNaC::expand(pj * pm), w).even_part_in_square();
}

bandwidth_root bandwidth_crossing(core::real_root x, bool small_factor) {
    bandwidth_root b;
    bool ok = false;
    ex xe = small_factor ? x.exact(&ok) : ex(0);
    if (ok) {
        b.omega = GiNaC::sqrt(xe);
        b.omega_value = to_double(b.omega);
        return b;
    }
    x.refine(numeric(1, 10) / ex_to<numeric>(GiNaC::pow(numeric(10), 40)));
    numeric mid = (x.lo + x.hi) / 2;
    long old = GiNaC::Digits;
    GiNaC::Digits = 30;
    b.omega = GiNaC::evalf(GiNaC::sqrt(ex(mid)));
    GiNaC::Digits = old;
    b.omega_value = to_double(b.omega);
    b.exact = false;
    return b;
}

void bandwidth(bode_result& r, const core::rational_function& rf, const core::context& ctx) {
    bode_bandwidth& bw = r.bandwidth;
    const ex& s = ctx.s();
    core::poly P = rf.num + rf.den;
    bw.T = GiNaC::normal(rf.num.to_expr(s) / P.to_expr(s));
    if (!rf.delay.is_zero()) {
        bw.reason = "with the delay the closed loop is not rational: no bandwidth polynomial";
        return;
    }
    if (!rf.num.is_rational() || !rf.den.is_rational()) {
        bw.reason =
            "the bandwidth polynomial needs rational coefficients (give the parameters values)";
        return;
    }
    if (P.is_zero() || P.degree() < 1) {
        bw.reason = "the closed loop " + math("T = G/(1 + G)", "T = G/(1 + G)") + " = " +
                    math(bw.T) + " has no poles: its magnitude does not roll off";
        return;
    }
    stability::root_counts rc = stability::count_roots(core::qpoly::from_poly(P));
    if (!rc.stable()) {
        bw.reason = "the closed loop " + math("T = G/(1 + G)", "T = G/(1 + G)") +
                    " is not stable (" + std::to_string(rc.rhp) + " right-half-plane and " +
                    std::to_string(rc.jw) + " imaginary-axis poles): no bandwidth";
        return;
    }
    bw.closed_loop_degree = P.degree();
    numeric n0 = ex_to<numeric>(rf.num.eval(0)), p0 = ex_to<numeric>(P.eval(0));
    bw.T0 = n0 / p0;
    if (n0.is_zero()) {
        bw.reason = math("T(0) = 0", "T(0) = 0") +
                    " (a zero at the origin): no low-frequency level to fall from";
        return;
    }
    // |T(jw)|^2 = |T(0)|^2/2  <=>  2 P(0)^2 |N(jw)|^2 - N(0)^2 |P(jw)|^2 = 0
    core::qpoly E = abs_square_in_x(rf.num) * (2 * p0 * p0) - abs_square_in_x(P) * (n0 * n0);
    // written with integer coefficients, the leading one positive
    E = E.monic();
    numeric l = 1;
    for (const auto& c : E.coeffs()) l = GiNaC::lcm(l, c.denom());
    E = E * l;
    GiNaC::symbol x("x");
    bw.equation = E.to_expr(x);
    ex f = GiNaC::factor(E.to_expr(x));
    std::vector<ex> parts;
    if (is_a<GiNaC::mul>(f))
        for (const auto& q : f) parts.push_back(q);
    else
        parts.push_back(f);
    for (ex q : parts) {
        if (is_a<GiNaC::power>(q)) q = q.op(0);
        if (q.degree(x) < 1) continue;
        core::qpoly fq = core::qpoly::from_expr(q, x);
        numeric zero = 0;
        for (auto& root : core::isolate_real_roots_in(fq, &zero, nullptr)) {
            bandwidth_root b = bandwidth_crossing(root, fq.degree() <= 2);
            b.factor = q;
            b.x_lo = root.lo;
            b.x_hi = root.hi;
            bw.crossings.push_back(b);
        }
    }
    std::sort(bw.crossings.begin(), bw.crossings.end(),
              [](const auto& a, const auto& b) { return a.omega_value < b.omega_value; });
    bw.computed = !bw.crossings.empty();
    if (bw.crossings.size() > 1) {
        std::string plain = "w = ", latex = "\\omega = ";
        for (size_t i = 0; i < bw.crossings.size(); ++i) {
            plain += (i ? ", " : "") + core::to_display(bw.crossings[i].omega);
            latex += (i ? ",\\ " : "") + core::to_latex(bw.crossings[i].omega);
        }
        r.notes.push_back(math("|T(jw)|", "|T(j\\omega)|") + " crosses " +
                          math("|T(0)|/sqrt(2)", "|T(0)|/\\sqrt{2}") + " " +
                          std::to_string(bw.crossings.size()) +
                          " times (a resonant rise between), at " + math(plain, latex) +
                          ": the bandwidth is the first, where the response first falls by " +
                          math("3 dB", "3\\ \\text{dB}"));
    }
    if (!bw.computed)
        bw.reason = math("|T(jw)|", "|T(j\\omega)|") + " never falls to " +
                    math("|T(0)|/sqrt(2)", "|T(0)|/\\sqrt{2}");
}

// ---- the Bode form and the course's steps -------------------------------------------------

/// The Bode form as written: K_B (1 + s)/(s (1 + s/10)^2), in plain text (parseable) and LaTeX.
void bode_form_text(bode_result& r) {
    std::vector<std::string> np, nl, dp, dl;
    auto power = [](const std::string& base, int m, bool latex) {
        if (m == 1) return base;
        return base + (latex ? "^{" + std::to_string(m) + "}" : "^" + std::to_string(m));
    };
    if (r.type > 0) dp.push_back(power("s", r.type, false)), dl.push_back(power("s", r.type, true));
    if (r.type < 0)
        np.push_back(power("s", -r.type, false)), nl.push_back(power("s", -r.type, true));
    for (const auto& c : r.corners) {
        std::string p = power("(" + c.factor_text + ")", c.multiplicity, false);
        // a lone zero factor as the numerator needs no brackets in a fraction
        bool lone = !c.pole && c.multiplicity == 1 && r.bode_gain.is_equal(1) && r.type >= 0 &&
                    std::count_if(r.corners.begin(), r.corners.end(),
                                  [](const bode_corner& x) { return !x.pole; }) == 1;
        std::string l = lone ? c.factor_latex
                             : power("\\left(" + c.factor_latex + "\\right)", c.multiplicity, true);
        (c.pole ? dp : np).push_back(p);
        (c.pole ? dl : nl).push_back(l);
    }
    ex K = r.bode_gain;
    bool k_one = K.is_equal(1), k_minus = K.is_equal(-1);
    std::string kp = is_a<GiNaC::add>(K) ? "(" + core::to_text(K) + ")" : core::to_text(K);
    std::string kl =
        is_a<GiNaC::add>(K) ? "\\left(" + core::to_latex(K) + "\\right)" : core::to_latex(K);
    auto join = [](const std::vector<std::string>& v, const std::string& sep) {
        std::string o;
        for (size_t i = 0; i < v.size(); ++i) o += (i ? sep : "") + v[i];
        return o;
    };
    // the numerator: K_B times the zero factors (K_B = 1 and -1 not written before a factor)
    int n_parts = static_cast<int>(np.size()) + (np.empty() || !(k_one || k_minus) ? 1 : 0);
    std::string num = np.empty() ? kp : (k_one ? "" : k_minus ? "-" : kp + "*") + join(np, "*");
    std::string numl = nl.empty() ? kl : (k_one ? "" : k_minus ? "-" : kl + " ") + join(nl, " ");
    if (dp.empty()) {
        r.bode_form_text = num;
        r.bode_form_latex = numl;
        return;
    }
    std::string den = join(dp, "*");
    bool wrap = n_parts > 1 || num.find('/') != std::string::npos;
    r.bode_form_text =
        (wrap ? "(" + num + ")" : num) + "/" + (dp.size() > 1 ? "(" + den + ")" : den);
    r.bode_form_latex = "\\frac{" + numl + "}{" + join(dl, " ") + "}";
}

/// G(s) in Bode form as num/den products of the factors (kept as written).
void bode_form_parts(const bode_result& r, const ex& s, ex& num, ex& den) {
    num = r.bode_gain;
    den = 1;
    if (r.type > 0) den = GiNaC::pow(s, r.type);
    if (r.type < 0) num *= GiNaC::pow(s, -r.type);
    for (const auto& c : r.corners) {
        ex f = GiNaC::pow(c.factor, c.multiplicity);
        if (c.pole)
            den *= f;
        else
            num *= f;
    }
}

std::string db_text(double v) {
    return core::format_significant(v, 6) + " dB";
}

std::string slope_text(int slope) {
    return std::to_string(slope) + " dB/decade";
}

void step_bode_form(bode_result& r, const ex& s, const core::rational_function& rf) {
    core::step& st = r.steps.add(
        "Bode form",
        "Factor the numerator and the denominator; divide each factor by its value at " +
            math("s = 0", "s = 0") + " (a factor at the origin stays " + math("s", "s") +
            "), so that each is " + math("1 + s/w_c", "1 + s/\\omega_c") + ", " +
            math("1 - s/w_c", "1 - s/\\omega_c") + " (right half-plane) or " +
            math("1 + 2 zeta s/wn + s^2/wn^2", "1 + 2\\zeta s/\\omega_n + s^2/\\omega_n^2") +
            ". The constant left over is the Bode gain.");
    core::math_line l;
    l.note("G(s)", "G(s)")
        .eq()
        .frac(rf.num.to_expr(s), rf.den.to_expr(s))
        .eq()
        .note(r.bode_form_text, r.bode_form_latex);
    st.math.push_back(l);
    core::math_line k;
    if (r.type != 0)
        k.note("K_B = lim s^N G(s)", "K_B = \\lim_{s\\to 0} s^{N} G(s)").eq() << r.bode_gain;
    else
        k.note("K_B = G(0)", "K_B = G(0)").eq() << r.bode_gain;
    st.math.push_back(k);
    if (r.type != 0) {
        core::math_line n;
        n.note("N = " + std::to_string(r.type), "N = " + std::to_string(r.type));
        st.math.push_back(n);
    }
}

void step_corners(bode_result& r) {
    if (r.corners.empty()) return;
    core::step& st = r.steps.add(
        "Corner frequencies",
        "Each factor is flat below its corner and adds its slope above it: 20 dB/decade per order "
        "of a "
        "real zero, 40 dB/decade per quadratic pair of zeros, and as much downwards for poles.");
    for (const auto& c : r.corners) {
        core::math_line l;
        l.note(c.quadratic ? "wn = " : "w = ", c.quadratic ? "\\omega_n = " : "\\omega = ")
            << c.omega;
        if (c.quadratic) l.note(", zeta = ", ",\\ \\zeta = ") << c.zeta;
        std::string what =
            std::string(c.pole ? "pole" : "zero") + (c.quadratic ? " pair" : "") +
            (c.multiplicity > 1 ? " (multiplicity " + std::to_string(c.multiplicity) + ")" : "") +
            (c.right_half_plane ? ", right half-plane" : "");
        l.note(": " + what + ", ", "\\quad\\text{" + what + "}\\quad ");
        l.note(c.factor_text, c.factor_latex);
        std::string sl =
            (c.slope_change > 0 ? "+" : "") + std::to_string(c.slope_change) + " dB/decade";
        l.note(", " + sl, "\\quad {" + std::string(c.slope_change > 0 ? "+" : "") +
                              std::to_string(c.slope_change) + "}\\ \\text{dB/decade}");
        st.math.push_back(l);
    }
}

void step_low_frequency(bode_result& r) {
    std::string N = std::to_string(r.type);
    std::string text = "Below the first corner only " + math("K_B", "K_B") +
                       (r.type == 0 ? std::string() : " and " + math("s^(-N)", "s^{-N}")) +
                       " count: ";
    if (r.type == 0)
        text += "a flat line at " + math("20 log10|K_B|", "20\\log_{10}|K_B|") + ".";
    else
        text += "a line of slope " +
                math("-20 N = " + slope_text(r.low_slope),
                     "-20N = " + std::to_string(r.low_slope) + "\\ \\text{dB/decade}") +
                " through " + math("20 log10|K_B|", "20\\log_{10}|K_B|") + " at " +
                math("w = 1", "\\omega = 1") + ".";
    core::step& st = r.steps.add("Low-frequency asymptote", text);
    core::math_line l;
    l.note("20 log10|K_B|", "20\\log_{10}|K_B|").eq().note("20 log10 ", "20\\log_{10} ")
        << r.low_magnitude_at_1;
    if (r.low_db_known)
        l.eq().note(db_text(r.low_db_at_1),
                    core::format_significant(r.low_db_at_1, 6) + "\\ \\text{dB}");
    st.math.push_back(l);
}

void step_slopes(bode_result& r) {
    if (r.magnitude.size() < 2) return;
    core::step& st =
        r.steps.add("Magnitude asymptotes",
                    "Add the slope changes corner by corner, from the low-frequency slope:");
    int prev = 0;
    for (size_t i = 0; i < r.magnitude.size(); ++i) {
        const auto& seg = r.magnitude[i];
        core::math_line l;
        if (i == 0)
            l.note("0 < w < ", "0 < \\omega < ") << seg.to;
        else if (seg.to_infinite)
            l.note("w > ", "\\omega > ") << seg.from;
        else
            l << seg.from, l.note(" < w < ", " < \\omega < ") << seg.to;
        l.note(": ", ":\\quad ");
        if (i > 0) {
            int d = seg.slope - prev;
            std::string sum = std::to_string(prev) + (d >= 0 ? " + " : " - ") +
                              std::to_string(std::abs(d)) + " = ";
            l.note(sum, sum);
        }
        l.note(slope_text(seg.slope), std::to_string(seg.slope) + "\\ \\text{dB/decade}");
        if (i > 0 && seg.from_db_known)
            l.note(", level " + db_text(seg.from_db) + " at the corner",
                   ",\\ \\text{level } " + core::format_significant(seg.from_db, 6) +
                       "\\ \\text{dB at the corner}");
        st.math.push_back(l);
        prev = seg.slope;
    }
}

void step_phase(bode_result& r) {
    std::string text =
        "The phase starts at " + math("-90 N deg", "-90^\\circ N") +
        (r.bode_gain_sign < 0 ? " and " + math("-180 deg", "-180^\\circ") + " for the negative gain"
                              : "") +
        "; each real factor turns by " + math("+-90 deg", "\\pm 90^\\circ") +
        " per order from a decade below its corner to a decade above it, each quadratic pair "
        "by " +
        math("+-180 deg", "\\pm 180^\\circ") +
        " (a right-half-plane factor the other way; an undamped pair jumps at " +
        math("wn", "\\omega_n") + ").";
    core::step& st = r.steps.add("Phase asymptotes", text);
    core::math_line lo, hi;
    lo.note("phi(0)", "\\varphi(0)")
        .eq()
        .note(core::to_display(r.low_phase) + " deg", core::to_latex(r.low_phase) + "^\\circ");
    hi.note("phi(oo)", "\\varphi(\\infty)")
        .eq()
        .note(core::to_display(r.high_phase) + " deg", core::to_latex(r.high_phase) + "^\\circ");
    st.math.push_back(lo);
    for (const auto& seg : r.phase) {
        if (seg.from.is_zero() || seg.to_infinite) continue; // the flat ends: phi(0), phi(oo)
        core::math_line l;
        if (seg.jump) {
            l.note("w = ", "\\omega = ") << seg.from;
            l.note(": a jump", ":\\quad\\text{a jump}");
        } else {
            l << seg.from;
            l.note(" < w < ", " < \\omega < ") << seg.to;
            l.note(": ", ":\\quad ");
        }
        std::string a = core::format_significant(seg.from_phase_value, 6),
                    b = core::format_significant(seg.to_phase_value, 6),
                    k = core::format_significant(seg.slope_value, 6);
        l.note(a + " deg to " + b + " deg", a + "^\\circ \\to " + b + "^\\circ");
        if (!seg.jump) l.note(" (" + k + " deg/decade)", "\\ (" + k + "^\\circ\\text{/decade})");
        st.math.push_back(l);
    }
    st.math.push_back(hi);
}

/// --steps=proof: how the closed loop's stability and the crossings were decided.
void bandwidth_proof(bode_result& r) {
    const auto& bw = r.bandwidth;
    r.steps.add_proof("Closed-loop stability, exactly",
                      "The characteristic polynomial " + math("N + D", "N + D") + " of degree " +
                          std::to_string(bw.closed_loop_degree) +
                          " has every root in the open left half-plane: counted by the "
                          "Cauchy index of its Sturm chain after removing the mirrored roots "
                          "(gcd of " +
                          math("p(s)", "p(s)") + " and " + math("p(-s)", "p(-s)") + ").");
    core::step& st = r.steps.add_proof(
        "The crossings, isolated",
        "Each irreducible factor of the equation in " + math("x", "x") +
            " over the rationals; its positive roots isolated by Sturm sequences (exact "
            "rational intervals), refined by bisection:");
    for (const auto& c : bw.crossings) {
        core::math_line l;
        l << c.factor;
        l.note(" = 0, x in [", " = 0,\\quad x \\in \\left[") << c.x_lo;
        l.note(", ", ", ") << c.x_hi;
        l.note("]", "\\right]");
        st.math.push_back(l);
    }
}

void step_resonance_bandwidth(bode_result& r) {
    for (const auto& res : r.resonances) {
        core::step& st = r.steps.add("Resonance", "The pole pair with " +
                                                      math("zeta = " + core::to_display(res.zeta),
                                                           "\\zeta = " + core::to_latex(res.zeta)) +
                                                      " below " + math("1/sqrt(2)", "1/\\sqrt{2}") +
                                                      " peaks above its asymptote:");
        core::math_line a, b;
        a.note("w_r = wn sqrt(1 - 2 zeta^2)", "\\omega_r = \\omega_n\\sqrt{1 - 2\\zeta^2}").eq()
            << res.omega_r;
        b.note("M_r = 1/(2 zeta sqrt(1 - zeta^2))", "M_r = \\frac{1}{2\\zeta\\sqrt{1 - \\zeta^2}}")
                .eq()
            << res.M_r;
        b.note(" = " + db_text(res.M_r_db),
               " = " + core::format_significant(res.M_r_db, 6) + "\\ \\text{dB}");
        st.math.push_back(a);
        st.math.push_back(b);
    }
    if (r.bandwidth.computed) {
        const auto& bw = r.bandwidth;
        core::step& st =
            r.steps.add("Closed-loop bandwidth",
                        "For the unity loop " + math("T = G/(1 + G)", "T = \\frac{G}{1 + G}") +
                            ", " + math("|T(jw)|^2 = |T(0)|^2/2", "|T(j\\omega)|^2 = |T(0)|^2/2") +
                            " is a polynomial equation in " + math("x = w^2", "x = \\omega^2") +
                            "; its smallest positive root gives the bandwidth.");
        core::math_line t, e, w;
        t.note("T(s)", "T(s)").eq() << bw.T;
        e << bw.equation;
        e.eq() << 0;
        if (bw.crossings.front().exact) {
            core::math_line xr;
            xr.note("x", "x").eq() << GiNaC::normal(GiNaC::pow(bw.crossings.front().omega, 2));
            e.note(", ", ",\\quad ");
            e.pieces.insert(e.pieces.end(), xr.pieces.begin(), xr.pieces.end());
        }
        w.note("w_BW = sqrt(x)", "\\omega_{BW} = \\sqrt{x}").eq() << bw.crossings.front().omega;
        if (bw.crossings.front().exact)
            w.note(" = " + core::format_significant(bw.crossings.front().omega_value, 12),
                   " = " + core::format_significant(bw.crossings.front().omega_value, 12));
        st.math.push_back(t);
        st.math.push_back(e);
        st.math.push_back(w);
    }
    if (r.bandwidth.computed) bandwidth_proof(r);
}

/// The notes: an open gain sign, right-half-plane factors, the delay, numeric corners, the
/// phase approximation used.
void add_notes(bode_result& r, const core::rational_function& rf, const ex& s) {
    if (r.bode_gain_sign == 0)
        r.notes.push_back("the sign of " + math("K_B", "K_B") + " = " + math(r.bode_gain) +
                          " is open: the levels and the phase are given for " +
                          math("K_B > 0", "K_B > 0") + " (a negative gain adds " +
                          math("-180 deg", "-180^\\circ") + ")");
    for (const auto& c : r.corners)
        if (c.right_half_plane) {
            r.notes.push_back("right half-plane " + std::string(c.pole ? "pole" : "zero") +
                              (c.quadratic ? " pair" : "") + " at " + math(c.omega) +
                              ": the same corner and slope as its mirror, the phase of "
                              "the opposite sign");
        }
    if (!rf.delay.is_zero())
        r.notes.push_back("the delay " + math(GiNaC::exp(-rf.delay * s)) +
                          " leaves the magnitude unchanged and adds " +
                          math("-" + core::to_display(rf.delay) + " w",
                               "-" + core::to_latex(rf.delay) + "\\,\\omega") +
                          " rad to the phase (not in the straight lines)");
    if (!r.exact) r.notes.push_back("some corners are roots found numerically (exact: false)");
    r.notes.push_back("phase asymptotes: Nise's straight lines (a real factor from a decade below "
                      "its corner to a "
                      "decade above, a quadratic pair likewise around " +
                      math("wn", "\\omega_n") + ")");
}

} // namespace

bode_result analyze_bode(const GiNaC::ex& G, const core::context& ctx, bool steps) {
    const ex& s = ctx.s();
    core::rational_function rf = core::make_rational_function(G, ctx);
    refuse_unfit(rf);
    bode_result r;
    r.G = rf.to_expr(s);
    r.delay = rf.delay;
    // the corners, zeros and poles
    std::vector<bode_corner> cs;
    int zeros0 = collect_corners(rf.num, false, ctx, cs, r.exact);
    int poles0 = collect_corners(rf.den, true, ctx, cs, r.exact);
    std::stable_sort(cs.begin(), cs.end(), [](const bode_corner& a, const bode_corner& b) {
        if (a.omega_value != b.omega_value) return a.omega_value < b.omega_value;
        if (a.pole != b.pole) return !a.pole;
        return core::to_text(a.factor) < core::to_text(b.factor);
    });
    r.corners = cs;
    for (const auto& c : r.corners)
        if (!c.exact) r.exact = false;
    r.type = poles0 - zeros0;
    r.bode_gain = GiNaC::normal(rf.num.coeff(zeros0) / rf.den.coeff(poles0));
    r.bode_gain_numeric = ctx.parameters_in(r.bode_gain).empty();
    r.bode_gain_value = r.bode_gain_numeric ? to_double(r.bode_gain) : 0;
    int sg = core::sign_code(core::sign_of(r.bode_gain, ctx));
    r.bode_gain_sign = sg == 2 ? 0 : sg;
    // the straight lines
    r.low_slope = -20 * r.type;
    r.low_phase = -90 * r.type + (r.bode_gain_sign < 0 ? -180 : 0);
    ex high = r.low_phase;
    for (const auto& c : r.corners) high += c.phase_change;
    r.high_phase = high;
    magnitude_segments(r, group_corners(r.corners));
    phase_segments(r);
    resonances(r);
    bandwidth(r, rf, ctx);
    add_notes(r, rf, s);
    ex num, den;
    bode_form_parts(r, s, num, den);
    r.bode_form = num / den;
    bode_form_text(r);
    if (steps) {
        step_bode_form(r, s, rf);
        step_corners(r);
        step_low_frequency(r);
        step_slopes(r);
        step_phase(r);
        step_resonance_bandwidth(r);
    }
    return r;
}

namespace {

std::complex<double> value_at(const ex& e, const ex& s, double w) {
    ex v = GiNaC::evalf(e.subs(s == GiNaC::I * numeric(w)));
    if (!is_a<numeric>(v)) return {NAN, NAN};
    const numeric& n = ex_to<numeric>(v);
    return {n.real().to_double(), n.imag().to_double()};
}

/// The straight-line magnitude in dB at w (beyond every corner or below all of them).
double asymptote_db(const bode_result& r, double w) {
    double db = r.low_db_at_1 - 20.0 * r.type * std::log10(w);
    for (const auto& c : r.corners)
        if (w > c.omega_value) db += c.slope_change * std::log10(w / c.omega_value);
    return db;
}

} // namespace

core::verification verify_bode(const bode_result& r, const core::context& ctx) {
    core::verification v;
    if (!ctx.parameters_in(r.G).empty()) return v;
    v.done = true;
    v.what = "the Bode form against G, the end asymptotes against |G(jw)|, the bandwidth";
    const ex& s = ctx.s();
    ex G = r.G.subs(GiNaC::exp(GiNaC::wild()) == 1); // the delay does not change |G|
    ex form = r.bode_form;
    auto worse = [&](double e) {
        if (!(e <= v.max_error)) v.max_error = std::isfinite(e) ? e : 1e300;
    };
    if (r.exact) {
        if (!GiNaC::normal(form - G).is_zero()) worse(1);
    } else {
        for (double w : {0.3, 1.7, 5.1}) {
            std::complex<double> a = value_at(form, s, w), b = value_at(G, s, w);
            worse(std::abs(a - b) / std::max(1e-300, std::abs(b)));
        }
    }
    // six decades beyond the corners the straight lines are exact to ~1e-11 dB
    double lo = r.corners.empty() ? 1 : r.corners.front().omega_value / 1e6;
    double hi = r.corners.empty() ? 1 : r.corners.back().omega_value * 1e6;
    for (double w : {lo, hi}) {
        double db = 20 * std::log10(std::abs(value_at(G, s, w)));
        worse(std::abs(db - asymptote_db(r, w)) / std::max(1.0, std::abs(db)));
    }
    if (r.bandwidth.computed) {
        ex T = r.bandwidth.T;
        double T0 = std::abs(to_double(r.bandwidth.T0));
        for (const auto& c : r.bandwidth.crossings)
            worse(std::abs(std::abs(value_at(T, s, c.omega_value)) * std::sqrt(2.0) / T0 - 1));
    }
    v.passed = v.max_error < 1e-6;
    return v;
}

} // namespace sdomain::frequency
