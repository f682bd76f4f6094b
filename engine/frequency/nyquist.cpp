#include "frequency/nyquist.h"

#include "frequency/numbers.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/print.h"
#include "core/prose.h"
#include "stability/fast_count.h"
#include "stability/isolation.h"
#include "stability/root_count.h"

#include <cln/integer.h>
#include <cln/rational.h>

#include <algorithm>
#include <cmath>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {} // namespace

// The quadrant of the point with real part of sign sr and imaginary part of sign si
// (both non-zero): 0 (+,+), 1 (−,+), 2 (−,−), 3 (+,−).
int quadrant(int sr, int si) {
    if (sr > 0) return si > 0 ? 0 : 3;
    return si > 0 ? 1 : 2;
}

int mod4(int x) {
    return ((x % 4) + 4) % 4;
}

// The signed crossings of the negative real axis by a path at infinity that turns by about
// −m·180° from quadrant a to quadrant b: the net number of quadrant steps Q is the one of
// −2m−1, −2m, −2m+1 congruent to b − a (mod 4); each clockwise step across the boundary at
// 180° counts +1, each counter-clockwise one −1.
int arc_crossings(int a, int b, int m) {
    int Q = -2 * m - 1;
    while (mod4(Q) != mod4(b - a)) ++Q;
    int count = 0;
    if (Q < 0) {
        for (int j = a; j > a + Q; --j) // from quadrant j to j − 1 across the boundary j·90°
            if (mod4(j) == 2) ++count;
    } else {
        for (int j = a + 1; j <= a + Q; ++j)
            if (mod4(j) == 2) --count;
    }
    return count;
}

namespace {

// Exact sign of f(u) at the real algebraic number u.
int sign_at_root(const core::qpoly& f, core::real_root u) {
    if (f.is_zero()) return 0;
    if (u.is_rational()) return f.sign_at(u.lo);
    core::qpoly g = core::gcd(f, u.p);
    if (g.degree() > 0 && core::count_real_roots(core::sturm_sequence(g), u.lo, u.hi) > 0) return 0;
    std::vector<core::qpoly> chain = core::sturm_sequence(core::squarefree_part(f));
    for (int guard = 0; guard < 4000; ++guard) {
        if (core::count_real_roots(chain, u.lo, u.hi) == 0 && f.sign_at(u.hi) != 0)
            return f.sign_at(u.hi);
        u.refine((u.hi - u.lo) / 2);
        if (u.is_rational()) return f.sign_at(u.lo);
    }
    throw std::runtime_error("sign_at_root did not separate the roots");
}

struct pole_on_axis {
    core::real_root u; ///< ω0²
    int multiplicity = 1;
};

// The poles jω0 (ω0 > 0) of L0 on the axis, from the mirror split of D (root_count.h):
// D = s^z g(s) q(s) with g(s) = h(s²); each root u < 0 of h is a pair ±j√(−u), so ω0² is a
// positive root of h(−x), with its multiplicity from the square-free decomposition of h.
std::vector<pole_on_axis> axis_poles(const stability::mirror_split& split) {
    std::vector<pole_on_axis> out;
    if (split.h.degree() < 1) return out;
    std::vector<core::qpoly> parts = core::squarefree_decomposition(split.h.mirrored());
    for (size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].degree() < 1) continue;
        for (core::real_root& u : positive_roots(parts[i]))
            out.push_back({u, static_cast<int>(i + 1)});
    }
    std::sort(out.begin(), out.end(), [](const pole_on_axis& x, const pole_on_axis& y) {
        return x.u.approx() < y.u.approx();
    });
    return out;
}

// The open-loop poles: s^z times the rest; a regular integer Routh array of the rest gives
// P with no pole on the axis at once (no pairs ±jω0: h = 1), else the mirror split.
stability::mirror_split open_loop_split(const open_loop& loop) {
    core::qpoly rest = loop.den;
    int z = rest.strip_zero_roots();
    std::vector<numeric> c = stability::primitive_integer(rest);
    std::vector<std::int64_t> high;
    bool small = true;
    for (auto it = c.rbegin(); it != c.rend() && small; ++it) {
        small = it->is_integer() && GiNaC::abs(*it) <= numeric(1L << 40);
        if (small) high.push_back(it->to_long());
    }
    if (small && rest.degree() >= 1) {
        stability::fast_counts f = stability::count_roots_fast(high);
        if (f.regular) {
            stability::mirror_split m;
            m.origin = z;
            m.p1 = rest;
            m.g = m.h = core::qpoly({numeric(1)});
            m.q = rest;
            m.rhp_q = f.counts.rhp;
            m.counts = f.counts;
            m.counts.origin = z;
            m.counts.jw += z;
            return m;
        }
    }
    return stability::split_and_count(loop.den);
}

// The crossings of the negative real axis by the images of the indentations, for the gain
// sign `ks`: the quadrant just below and just above the pole from the exact signs of R, I.
int indentation_count(const sign_near& R, const sign_near& I, const core::real_root& u, int m,
                      bool origin, int ks) {
    int sr_above = ks * R.beside(u, +1), si_above = ks * I.beside(u, +1);
    int sr_below, si_below;
    if (origin) { // ω < 0: R even, I odd
        sr_below = sr_above;
        si_below = -si_above;
    } else {
        sr_below = ks * R.beside(u, -1);
        si_below = ks * I.beside(u, -1);
    }
    int n = arc_crossings(quadrant(sr_below, si_below), quadrant(sr_above, si_above), m);
    return origin ? n : 2 * n; // the mirror arc at −jω0 crosses alike
}

struct counting_data {
    axis_split split;
    core::qpoly Rt, Mt;
    std::vector<axis_crossing> crossings;
    std::vector<std::pair<core::real_root, int>> poles; ///< (ω0², m), origin first if any
    bool origin_pole = false;
    bool biproper = false;
    numeric value_at_infinity = 0;
    int im_sign_at_infinity = 0;            ///< sign of I(ω) as ω → +∞
    std::vector<numeric> values;            ///< each crossing's value to 30 digits
    std::vector<int> arcs_plus, arcs_minus; ///< each pole's arc count for k > 0, k < 0
};

// N for the gain factor k (a non-zero rational): crossings of (−∞, −1) by k·L0.
// Returns nullopt when k·L0 passes through −1.
std::optional<int> count_for_gain(const counting_data& d, const numeric& k) {
    int ks = k > 0 ? 1 : -1;
    int N = 0;
    for (size_t i = 0; i < d.crossings.size(); ++i) {
        const axis_crossing& c = d.crossings[i];
        // k·v < −1 ⇔ k R̃ + M̃ < 0: decided by the 30-digit value unless k·v is within
        // 1e-20 of −1, then exactly
        numeric t = k * d.values[i] + 1;
        int s = t > 0 ? 1 : -1;
        if (GiNaC::abs(t) < numeric(1, 10).power(20) * (1 + GiNaC::abs(k * d.values[i])))
            s = sign_at_root(d.Rt * k + d.Mt, c.u);
        if (s == 0) return std::nullopt;
        if (s < 0) N += (c.u.is_rational() && c.u.lo.is_zero() ? 1 : 2) * c.direction * ks;
    }
    for (size_t i = 0; i < d.poles.size(); ++i) N += ks > 0 ? d.arcs_plus[i] : d.arcs_minus[i];
    if (d.biproper) {
        numeric v = k * d.value_at_infinity;
        if (v == -1) return std::nullopt;
        if (v < -1) N += -ks * d.im_sign_at_infinity;
    }
    return N;
}

counting_data prepare(const open_loop& loop, const stability::mirror_split& den_split) {
    counting_data d;
    d.split = split_on_axis(loop.num, loop.den);
    d.Rt = in_square(d.split.R);
    d.Mt = in_square(d.split.M);
    d.crossings = real_axis_crossings(d.split);
    if (loop.origin_poles > 0) {
        d.origin_pole = true;
        d.poles.push_back(
            {core::real_root{core::qpoly({numeric(0), numeric(1)}), 0, 0}, loop.origin_poles});
    }
    for (const pole_on_axis& p : axis_poles(den_split)) d.poles.push_back({p.u, p.multiplicity});
    sign_near near_R(d.split.R), near_I(d.split.I);
    for (size_t i = 0; i < d.poles.size(); ++i) {
        bool origin = d.origin_pole && i == 0;
        const auto& [u, m] = d.poles[i];
        d.arcs_plus.push_back(indentation_count(near_R, near_I, u, m, origin, 1));
        d.arcs_minus.push_back(indentation_count(near_R, near_I, u, m, origin, -1));
    }
    for (const axis_crossing& c : d.crossings)
        d.values.push_back(rational_of_decimal(c.value.digits));
    d.biproper = loop.num.degree() == loop.den.degree();
    if (d.biproper) d.value_at_infinity = loop.num.leading() / loop.den.leading();
    d.im_sign_at_infinity = d.split.I.is_zero() ? 0 : (d.split.I.leading() > 0 ? 1 : -1);
    return d;
}

// The critical gain factors −1/v of the crossings (and of L(∞)), with their decimal values,
// sorted; equal values (to 25 digits) merged.
struct critical_gain {
    ex exact;
    bool has_exact = false;
    numeric approx; ///< a rational within 1e-30 of the value
    double value = 0;
};

std::vector<critical_gain> critical_gains(const counting_data& d) {
    std::vector<critical_gain> out;
    for (const axis_crossing& c : d.crossings) {
        critical_gain g;
        numeric v = rational_of_decimal(c.value.digits);
        g.approx = -1 / v;
        g.value = g.approx.to_double();
        if (c.value.has_exact) {
            g.exact = GiNaC::normal(-1 / c.value.exact);
            g.has_exact = true;
        }
        out.push_back(g);
    }
    if (d.biproper) {
        critical_gain g;
        g.approx = -1 / d.value_at_infinity;
        g.exact = g.approx;
        g.has_exact = true;
        g.value = g.approx.to_double();
        out.push_back(g);
    }
    std::sort(out.begin(), out.end(),
              [](const critical_gain& x, const critical_gain& y) { return x.approx < y.approx; });
    std::vector<critical_gain> merged;
    for (const critical_gain& g : out) {
        if (!merged.empty() && GiNaC::abs(g.approx - merged.back().approx) <=
                                   numeric(1, 10).power(25) * (1 + GiNaC::abs(g.approx)))
            continue;
        merged.push_back(g);
    }
    return merged;
}

// A rational strictly between a and b (a < b), short.
numeric between(const numeric& a, const numeric& b) {
    numeric mid = (a + b) / 2;
    // try a simpler rational close to mid first
    for (int den = 1; den <= 1 << 20; den *= 2) {
        numeric q = numeric(cln::round1(cln::the<cln::cl_RA>((mid * den).to_cl_N()))) / den;
        if (q > a && q < b) return q;
    }
    return mid;
}

// The Routh count of D + kN: the 64-bit integer Routh array when the coefficients fit (a
// regular array decides at once), the exact counter otherwise.
stability::root_counts closed_loop_counts(const open_loop& loop, const numeric& k) {
    core::qpoly chr = loop.den + loop.num * k;
    std::vector<numeric> c = stability::primitive_integer(chr);
    std::vector<std::int64_t> high;
    for (auto it = c.rbegin(); it != c.rend(); ++it) {
        if (!it->is_integer() || GiNaC::abs(*it) > numeric(1L << 40))
            return stability::count_roots(chr);
        high.push_back(it->to_long());
    }
    return stability::count_roots_fast(high).counts;
}

int routh_rhp(const open_loop& loop, const numeric& k, int* jw) {
    stability::root_counts c = closed_loop_counts(loop, k);
    if (jw) *jw = c.jw;
    return c.rhp;
}

std::vector<gain_interval> gain_ranges(const open_loop& loop, const counting_data& d, int P,
                                       bool routh, bool axis_free) {
    std::vector<critical_gain> crit = critical_gains(d);
    // the split points: the critical gains and 0
    std::vector<critical_gain> points;
    bool zero_added = false;
    for (const critical_gain& g : crit) {
        if (!zero_added && g.approx > 0) {
            points.push_back({ex(0), true, numeric(0), 0.0});
            zero_added = true;
        }
        if (g.approx.is_zero()) continue;
        points.push_back(g);
    }
    if (!zero_added) points.push_back({ex(0), true, numeric(0), 0.0});
    std::vector<gain_interval> out;
    for (size_t i = 0; i <= points.size(); ++i) {
        gain_interval gi;
        gi.lower_infinite = i == 0;
        gi.upper_infinite = i == points.size();
        numeric lo, hi;
        if (!gi.lower_infinite) {
            const critical_gain& p = points[i - 1];
            gi.lower = p.has_exact ? p.exact : ex(numeric(p.value));
            gi.lower_value = p.value;
            lo = p.approx;
        }
        if (!gi.upper_infinite) {
            const critical_gain& p = points[i];
            gi.upper = p.has_exact ? p.exact : ex(numeric(p.value));
            gi.upper_value = p.value;
            hi = p.approx;
        }
        numeric k = gi.lower_infinite   ? (gi.upper_infinite ? numeric(1) : hi - 1 - GiNaC::abs(hi))
                    : gi.upper_infinite ? lo + 1 + GiNaC::abs(lo)
                                        : between(lo, hi);
        std::optional<int> N = count_for_gain(d, k);
        if (!N) continue; // cannot happen strictly inside an interval
        gi.N = *N;
        gi.Z = *N + P;
        gi.sample = k.to_double();
        // inside a range no closed-loop pole is on the axis (they cross it at the ends)
        gi.routh_rhp = routh ? routh_rhp(loop, k, nullptr) : gi.Z;
        gi.stable = gi.Z == 0;
        // k = 0 is no critical gain when no pole lies on the axis: k·L shrinks to the origin
        // from both sides, so N = 0 on both
        bool split_at_zero =
            !out.empty() && !out.back().upper_infinite && out.back().upper.is_zero();
        if (split_at_zero && axis_free && out.back().N == gi.N &&
            out.back().routh_rhp == gi.routh_rhp) {
            out.back().upper_infinite = gi.upper_infinite;
            out.back().upper = gi.upper;
            out.back().upper_value = gi.upper_value;
            continue;
        }
        out.push_back(gi);
    }
    return out;
}

std::vector<indentation> describe_indentations(const open_loop& loop, const counting_data& d) {
    std::vector<indentation> out;
    evaluator L(loop);
    for (size_t i = 0; i < d.poles.size(); ++i) {
        indentation ind;
        bool origin = d.origin_pole && i == 0;
        const core::real_root& u = d.poles[i].first;
        ind.multiplicity = d.poles[i].second;
        ind.omega = origin ? algebraic_value{0, true, {}, "", 0, "0"} : frequency_from_square(u);
        double w0 = ind.omega.value, eps = 1e-6 * std::max(1.0, w0);
        std::complex<double> before = origin ? std::conj(L(eps)) : L(w0 - eps);
        ind.start_deg = std::arg(before) * 180 / pi;
        ind.end_deg = ind.start_deg - 180.0 * ind.multiplicity;
        ind.encirclements = d.arcs_plus[i];
        out.push_back(ind);
    }
    return out;
}

void add_steps(nyquist_result& r, const counting_data& d) {
    using core::math;
    core::derivation& st = r.steps;
    ex w = GiNaC::symbol("omega");
    auto& s1 = st.add("Open-loop poles in the right half-plane",
                      "P counts the poles of " + math("L(s) = G(s)H(s)", "L(s) = G(s)H(s)") +
                          " with positive real part: " +
                          math("P = " + std::to_string(r.P), "P = " + std::to_string(r.P)) + ".");
    s1.math.push_back(core::math_line().note("L(s) = ", "L(s) = ")
                      << (r.loop.H.is_equal(1) ? r.loop.G : r.loop.G * r.loop.H));
    auto& s2 =
        st.add("The real and imaginary parts on " + math("s = j*omega", "s = j\\omega"),
               "With " + math("s = j*omega", "s = j\\omega") + ", " +
                   math("L(j*omega) = (R + j*I)/M",
                        "L(j\\omega) = \\frac{R(\\omega) + jI(\\omega)}{M(\\omega)}") +
                   " where " + math("M = |D(j*omega)|^2", "M(\\omega) = |D(j\\omega)|^2") + ".");
    core::math_line lr;
    lr.note("R(omega) = ", "R(\\omega) = ") << d.split.R.to_expr(w);
    core::math_line li;
    li.note("I(omega) = ", "I(\\omega) = ") << d.split.I.to_expr(w);
    core::math_line lm;
    lm.note("M(omega) = ", "M(\\omega) = ") << d.split.M.to_expr(w);
    s2.math = {lr, li, lm};
    auto& s3 = st.add("Real-axis crossings",
                      "The curve meets the real axis where " +
                          math("I(omega) = 0", "I(\\omega) = 0") + "; there " +
                          math("L(j*omega) = R/M", "L(j\\omega) = R(\\omega)/M(\\omega)") + ".");
    for (const axis_crossing& c : d.crossings) {
        core::math_line m;
        m.note("omega = ", "\\omega = ") << c.omega.shown();
        m.note(":  L(j*omega) = ", ":\\quad L(j\\omega) = ") << c.value.shown();
        s3.math.push_back(m);
    }
    if (!r.indentations.empty()) {
        std::string t =
            "Around each pole on the imaginary axis the contour goes to the right on a small "
            "semicircle; its image is an arc at infinity turning clockwise by " +
            math("180°", "180^\\circ") +
            " for each "
            "order of the pole.";
        auto& s4 = st.add("Indentations", t);
        for (const indentation& ind : r.indentations) {
            core::math_line m;
            m.note("omega = ", "\\omega = ") << ind.omega.shown();
            m.note(",  order " + std::to_string(ind.multiplicity) +
                       ",  crossings of the negative axis: " + std::to_string(ind.encirclements),
                   ",\\quad \\text{order } " + std::to_string(ind.multiplicity) +
                       ",\\quad \\text{crossings of the negative axis: } " +
                       std::to_string(ind.encirclements));
            s4.math.push_back(m);
        }
    }
    if (r.N) {
        st.add(
            "Encirclements of " + math(ex(-1)),
            "Each crossing left of " + math(ex(-1)) + " counts " + math(ex(1)) +
                " when the curve goes up through the axis (clockwise about " + math(ex(-1)) +
                ") and " + math(ex(-1)) + " when it goes down, twice for " +
                math("omega > 0", "\\omega > 0") +
                " (the mirror image for negative frequencies), and each arc at infinity counts "
                "its crossings of the negative axis: " +
                math("N = " + std::to_string(*r.N), "N = " + std::to_string(*r.N)) + ", so " +
                math("Z = N + P = " + std::to_string(*r.Z), "Z = N + P = " + std::to_string(*r.Z)) +
                " closed-loop poles in the right half-plane.");
    }
}

// L(jω) real at every ω (an even L, such as 1/s^2 or 1/(s^2 + 1)): the curve runs along
// the real axis. When it passes through −1 (k·R̃ + M̃ has a root u > 0 that is no pole) the
// closed loop has poles on the axis; otherwise the crossings are not isolated and the count
// needs more than the crossings.
nyquist_result real_on_axis(nyquist_result& r) {
    r.split = split_on_axis(r.loop.num, r.loop.den);
    stability::root_counts open = stability::count_roots(r.loop.den);
    r.P = open.rhp;
    r.axis_poles = open.jw;
    if (r.loop.symbolic_gain)
        throw unsupported_error(
            "L(jw) is real at every w, so its crossings of the real axis are not isolated: give "
            "the gain with --subs");
    core::qpoly Rt = in_square(r.split.R), Mt = in_square(r.split.M);
    core::qpoly f = core::squarefree_part(Rt + Mt);
    core::qpoly g = core::gcd(f, Mt);
    if (g.degree() > 0) f = core::quo(f, g);
    numeric zero = 0;
    std::vector<core::real_root> at = core::isolate_real_roots_in(f, &zero, nullptr);
    bool through = !at.empty() || (r.loop.origin_poles == 0 && (Rt + Mt).coeff(0).is_zero());
    r.routh_rhp = routh_rhp(r.loop, numeric(1), &r.routh_jw);
    if (!through && r.axis_poles == 0) {
        // a bounded curve on the real axis that misses −1 winds around it no times
        r.N = 0;
        r.Z = r.P;
        r.routh_agrees = *r.Z == r.routh_rhp && r.routh_jw == 0;
        r.notes.push_back(
            core::math("L(j*omega)", "L(j\\omega)") +
            " is real at every frequency and finite: the curve runs along the real axis, "
            "misses " +
            core::math(ex(-1)) + " and encircles nothing.");
        return r;
    }
    if (!through)
        throw unsupported_error("L(jw) is real at every w, with poles on the imaginary axis, and "
                                "the curve does not pass "
                                "through -1: the count is not decided by isolated crossings");
    r.through_minus_one = true;
    r.through_omega = at.empty() ? 0.0 : frequency_from_square(at[0]).value;
    r.routh_agrees = r.routh_jw > 0;
    r.notes.push_back(core::math("L(j*omega)", "L(j\\omega)") +
                      " is real at every frequency: the curve runs along the real axis and passes "
                      "through " +
                      core::math(ex(-1)) + " at " + core::math("omega", "\\omega") + " = " +
                      core::format_significant(r.through_omega, 10) + ".");
    return r;
}

} // namespace

nyquist_result count_encirclements(const open_loop& loop, bool steps, bool routh_every_range) {
    if (loop.delay_value != 0)
        throw unsupported_error(
            "nyquist: a loop with a delay is not supported (the count needs a rational L; margins "
            "gives the crossovers of a delayed loop)");
    nyquist_result r;
    r.loop = loop;
    if (split_on_axis(loop.num, loop.den).I.is_zero()) return real_on_axis(r);
    stability::mirror_split den_split = open_loop_split(loop);
    counting_data d = prepare(loop, den_split);
    r.split = d.split;
    const stability::root_counts& open = den_split.counts;
    r.P = open.rhp;
    r.axis_poles = open.jw;
    r.crossings = d.crossings;
    r.crosses_at_infinity = d.biproper;
    r.value_at_infinity = d.value_at_infinity.to_double();
    r.indentations = describe_indentations(loop, d);
    r.ranges =
        gain_ranges(loop, d, r.P, routh_every_range || loop.symbolic_gain, r.axis_poles == 0);
    if (!loop.symbolic_gain) {
        if (d.biproper && d.value_at_infinity == -1)
            throw unsupported_error(
                "L(s) tends to -1 as s grows: 1 + L(s) loses its degree (an improper "
                "closed loop), which the Nyquist criterion does not cover");
        std::optional<int> N = count_for_gain(d, numeric(1));
        r.routh_rhp = routh_rhp(loop, numeric(1), &r.routh_jw);
        if (N) {
            r.N = N;
            r.Z = *N + r.P;
            r.routh_agrees = *r.Z == r.routh_rhp && r.routh_jw == 0;
        } else {
            r.through_minus_one = true;
            r.routh_agrees = r.routh_jw > 0;
            for (const axis_crossing& c : d.crossings)
                if (sign_at_root(d.Rt + d.Mt, c.u) == 0) r.through_omega = c.omega.value;
        }
    } else {
        r.routh_agrees = true;
        for (const gain_interval& g : r.ranges)
            if (g.Z != g.routh_rhp) r.routh_agrees = false;
    }
    if (steps) add_steps(r, d);
    return r;
}

nyquist_result analyze_nyquist(const ex& G, const ex& H, core::context& ctx,
                               const nyquist_options& opt) {
    open_loop loop = make_open_loop(G, H, ctx, {"nyquist", true, true});
    return count_encirclements(loop, opt.steps);
}

} // namespace sdomain::frequency
