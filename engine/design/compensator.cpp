#include "design/compensator.h"

#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/radicals.h"
#include "core/roots.h"
#include "design/zeta_ray.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

namespace sdomain::design {

using core::math;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

constexpr double pi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------
// Exact arithmetic in Q(√d)(√e): qd = a + b√d (a, b rational), fe = A + B√e (A, B in qd).
// d is a square-free integer > 1 (or absent), e in Q(√d) positive and not a square there (or
// absent). One design sets the tower before it builds its numbers.

struct qd {
    numeric a = 0, b = 0;
};

struct tower {
    bool has_d = false;
    numeric d = 1;
    bool has_e = false;
    qd e;
};
thread_local tower T;

qd operator+(const qd& x, const qd& y) {
    return {x.a + y.a, x.b + y.b};
}
qd operator-(const qd& x, const qd& y) {
    return {x.a - y.a, x.b - y.b};
}
qd operator-(const qd& x) {
    return {-x.a, -x.b};
}
qd operator*(const qd& x, const qd& y) {
    return {x.a * y.a + x.b * y.b * T.d, x.a * y.b + x.b * y.a};
}
bool is_zero(const qd& x) {
    return x.a.is_zero() && x.b.is_zero();
}
qd inverse(const qd& x) {
    numeric n = x.a * x.a - x.b * x.b * T.d;
    return {x.a / n, -x.b / n};
}
int sign_of(const numeric& x) {
    return x.is_zero() ? 0 : (x > 0 ? 1 : -1);
}
int sign(const qd& x) {
    int sa = sign_of(x.a), sb = sign_of(x.b);
    if (sb == 0) return sa;
    if (sa == 0 || sa == sb) return sa == 0 ? sb : sa;
    return sa * sign_of(x.a * x.a - x.b * x.b * T.d);
}
double dbl(const qd& x) {
    return x.a.to_double() + x.b.to_double() * std::sqrt(T.d.to_double());
}
ex to_ex(const qd& x) {
    if (x.b.is_zero()) return x.a;
    return x.a + x.b * GiNaC::sqrt(ex(T.d));
}

struct fe {
    qd A, B;
};
fe from(const numeric& q) {
    return {{q, 0}, {}};
}
fe from(const qd& q) {
    return {q, {}};
}
fe operator+(const fe& x, const fe& y) {
    return {x.A + y.A, x.B + y.B};
}
fe operator-(const fe& x, const fe& y) {
    return {x.A - y.A, x.B - y.B};
}
fe operator-(const fe& x) {
    return {-x.A, -x.B};
}
fe operator*(const fe& x, const fe& y) {
    return {x.A * y.A + x.B * y.B * T.e, x.A * y.B + x.B * y.A};
}
bool is_zero(const fe& x) {
    return is_zero(x.A) && is_zero(x.B);
}
fe inverse(const fe& x) {
    qd n = inverse(x.A * x.A - x.B * x.B * T.e);
    return {x.A * n, -(x.B * n)};
}
fe operator/(const fe& x, const fe& y) {
    return x * inverse(y);
}
int sign(const fe& x) {
    int sa = sign(x.A), sb = sign(x.B);
    if (sb == 0) return sa;
    if (sa == 0 || sa == sb) return sa == 0 ? sb : sa;
    return sa * sign(x.A * x.A - x.B * x.B * T.e);
}
double dbl(const fe& x) {
    return dbl(x.A) + (T.has_e ? dbl(x.B) * std::sqrt(dbl(T.e)) : 0.0);
}
ex to_ex(const fe& x) {
    if (is_zero(x.B)) return to_ex(x.A);
    ex root = T.e.b.is_zero() ? core::sqrt_simplified(T.e.a) : GiNaC::sqrt(to_ex(T.e));
    return GiNaC::expand(to_ex(x.A) + to_ex(x.B) * root);
}

// A rational square root, when there is one.
std::optional<numeric> rational_sqrt(const numeric& q) {
    if (q < 0) return std::nullopt;
    ex r = GiNaC::sqrt(ex(q));
    if (GiNaC::is_a<numeric>(r) && GiNaC::ex_to<numeric>(r).is_rational())
        return GiNaC::ex_to<numeric>(r);
    return std::nullopt;
}

// The positive square root of e > 0 in Q(√d), when e is a square there: x + y√d with
// x² + d y² = e.a, 2xy = e.b.
std::optional<qd> sqrt_in_field(const qd& e) {
    if (e.b.is_zero()) {
        if (auto r = rational_sqrt(e.a)) return qd{*r, 0};
        if (T.has_d)
            if (auto r = rational_sqrt(e.a / T.d)) return qd{0, *r};
        return std::nullopt;
    }
    if (!T.has_d) return std::nullopt;
    auto delta = rational_sqrt(e.a * e.a - T.d * e.b * e.b);
    if (!delta) return std::nullopt;
    for (const numeric& x2 : {(e.a + *delta) / 2, (e.a - *delta) / 2}) {
        auto x = rational_sqrt(x2);
        if (!x || x->is_zero()) continue;
        qd r{*x, e.b / (2 * *x)};
        if (sign(r) < 0) r = -r;
        if (is_zero(r * r - e)) return r;
    }
    return std::nullopt;
}

// An exact real number a + b√d out of an expression (rationals and rational multiples of
// one square root), fixing d on first sight.
std::optional<qd> to_qd(const ex& e_in) {
    ex e = GiNaC::expand(GiNaC::evalm(e_in));
    qd r;
    auto term = [&](const ex& t) -> bool {
        if (GiNaC::is_a<numeric>(t)) {
            if (!GiNaC::ex_to<numeric>(t).is_rational()) return false;
            r.a += GiNaC::ex_to<numeric>(t);
            return true;
        }
        numeric coeff = 1;
        ex rest = t;
        if (GiNaC::is_a<GiNaC::mul>(t)) {
            ex c = t.op(t.nops() - 1);
            if (!GiNaC::is_a<numeric>(c)) return false;
            coeff = GiNaC::ex_to<numeric>(c);
            rest = t / c;
        }
        if (!GiNaC::is_a<GiNaC::power>(rest) || !rest.op(1).is_equal(GiNaC::numeric(1, 2)) ||
            !GiNaC::is_a<numeric>(rest.op(0)))
            return false;
        numeric base = GiNaC::ex_to<numeric>(rest.op(0));
        if (!base.is_rational() || base < 0) return false;
        ex s = core::sqrt_simplified(base); // k * sqrt(m), m square-free
        numeric k = 1, m = 1;
        if (GiNaC::is_a<numeric>(s)) {
            r.a += coeff * GiNaC::ex_to<numeric>(s);
            return true;
        }
        for (size_t i = 0; i < (GiNaC::is_a<GiNaC::mul>(s) ? s.nops() : 1); ++i) {
            ex f = GiNaC::is_a<GiNaC::mul>(s) ? s.op(i) : s;
            if (GiNaC::is_a<numeric>(f))
                k = GiNaC::ex_to<numeric>(f);
            else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(0)))
                m = GiNaC::ex_to<numeric>(f.op(0));
            else
                return false;
        }
        if (T.has_d && m != T.d) return false;
        T.has_d = true;
        T.d = m;
        r.b += coeff * k;
        return true;
    };
    if (GiNaC::is_a<GiNaC::add>(e)) {
        for (size_t i = 0; i < e.nops(); ++i)
            if (!term(e.op(i))) return std::nullopt;
    } else if (!term(e)) {
        return std::nullopt;
    }
    return r;
}

struct cx {
    fe re, im;
};
cx operator+(const cx& x, const cx& y) {
    return {x.re + y.re, x.im + y.im};
}
cx operator*(const cx& x, const cx& y) {
    return {x.re * y.re - x.im * y.im, x.re * y.im + x.im * y.re};
}
cx conj(const cx& x) {
    return {x.re, -x.im};
}
cx real(const fe& x) {
    return {x, {}};
}
ex to_ex(const cx& x) {
    return GiNaC::expand(to_ex(x.re) + GiNaC::I * to_ex(x.im));
}

cx eval(const core::qpoly& p, const cx& s) {
    cx v;
    for (int k = p.degree(); k >= 0; --k) v = v * s + real(from(p.coeff(k)));
    return v;
}

using fpoly = std::vector<fe>; // low first

fpoly times_linear(const core::qpoly& p, const fe& c) { // p(s)·(s + c)
    fpoly r(p.degree() + 2);
    for (int k = 0; k <= p.degree(); ++k) {
        r[k + 1] = r[k + 1] + from(p.coeff(k));
        r[k] = r[k] + from(p.coeff(k)) * c;
    }
    return r;
}

ex to_expr(const fpoly& p, const ex& s) {
    ex r = 0;
    for (size_t k = 0; k < p.size(); ++k) r += to_ex(p[k]) * GiNaC::pow(s, k);
    return r;
}

// p = (s² + q1 s + q0)·quotient + remainder (r1 s + r0).
void divide_by_pair(const fpoly& p, const fe& q1, const fe& q0, fpoly& quotient, fe& r1, fe& r0) {
    fpoly rest = p;
    int n = static_cast<int>(p.size()) - 1;
    quotient.assign(std::max(n - 1, 1), fe{});
    for (int k = n; k >= 2; --k) {
        fe c = rest[k] / from(numeric(1)); // the pair is monic
        quotient[k - 2] = c;
        rest[k] = fe{};
        rest[k - 1] = rest[k - 1] - c * q1;
        rest[k - 2] = rest[k - 2] - c * q0;
    }
    r1 = n >= 1 ? rest[1] : fe{};
    r0 = rest[0];
}

std::complex<double> complex_of(const ex& e) {
    ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<numeric>(v)) return {std::nan(""), 0};
    const numeric& n = GiNaC::ex_to<numeric>(v);
    return {n.real().to_double(), n.imag().to_double()};
}

bool exactly_zero(const ex& e) {
    return GiNaC::normal(GiNaC::expand(e)).is_zero();
}

// ∠(x + jy) exactly: a multiple of π/12 recognised by an exact tangent test, else the
// arctangent of y/x placed in its quadrant (q = y/x simplified by the caller).
angle_value angle_of(const ex& x, const ex& y, const ex& q, double xd, double yd) {
    angle_value a;
    a.deg = std::atan2(yd, xd) * 180 / pi;
    double k15 = std::round(a.deg / 15);
    if (std::abs(a.deg - 15 * k15) < 1e-7) {
        int k = static_cast<int>(k15);
        const ex r3 = GiNaC::sqrt(ex(3));
        const ex tan15[12] = {0, 2 - r3,  r3 / 3, 1,  r3,      2 + r3,
                              0, -2 - r3, -r3,    -1, -r3 / 3, -2 + r3};
        bool ok = false;
        if (k == 6 || k == -6)
            ok = exactly_zero(x);
        else if (k == 12 || k == -12 || k == 0)
            ok = exactly_zero(y);
        else
            ok = exactly_zero(y - x * tan15[((k % 12) + 12) % 12]);
        if (ok) {
            if (k == -12) k = 12;
            a.exact = numeric(k, 12) * GiNaC::Pi;
            a.deg = 15.0 * k;
            a.has_exact = true;
            return a;
        }
    }
    a.has_exact = true;
    // atan(q) with the sign outside: -atan(3/5), not atan(-3/5)
    ex at = GiNaC::evalf(q).info(GiNaC::info_flags::negative) ? -GiNaC::atan(GiNaC::normal(-q))
                                                              : GiNaC::atan(q);
    if (xd > 0)
        a.exact = at;
    else if (yd >= 0)
        a.exact = GiNaC::Pi + at;
    else
        a.exact = -GiNaC::Pi + at;
    // numbers that are floats already (a numeric dominant pole) give no exact angle
    if (GiNaC::is_a<numeric>(GiNaC::evalf(q)) && GiNaC::is_a<numeric>(q) &&
        !GiNaC::ex_to<numeric>(q).is_rational())
        a.has_exact = false;
    return a;
}

angle_value angle_of(const cx& w) {
    ex q = is_zero(w.re) ? ex(0) : to_ex(w.im / w.re);
    return angle_of(to_ex(w.re), to_ex(w.im), q, dbl(w.re), dbl(w.im));
}

// An angle shifted by a whole number of turns so that its degrees are near `target`.
angle_value shifted_to(angle_value a, double target) {
    double turns = std::round((target - a.deg) / 360);
    a.deg += 360 * turns;
    if (a.has_exact) a.exact = a.exact + numeric(2) * GiNaC::Pi * numeric(static_cast<int>(turns));
    return a;
}

frequency::algebraic_value value_of(const fe& x) {
    frequency::algebraic_value v;
    v.exact = to_ex(x);
    v.has_exact = true;
    v.value = dbl(x);
    std::ostringstream o;
    o.precision(30);
    o << GiNaC::evalf(v.exact);
    v.digits = o.str();
    return v;
}

// A rational approximation (40 digits) of an exact real number, for numeric work.
numeric rational_approx(const ex& e) {
    ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<numeric>(v)) throw std::logic_error("design: a number expected");
    numeric n = GiNaC::ex_to<numeric>(v);
    if (n.is_rational()) return n;
    std::ostringstream o;
    o.precision(40);
    o << n.real();
    return frequency::rational_of_decimal(o.str());
}

numeric number_of(const ex& e, const std::string& what) {
    ex v = GiNaC::evalm(e);
    if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_rational())
        throw input_error(what + ": a rational number expected, not " + core::to_text(e));
    return GiNaC::ex_to<numeric>(v);
}

// ---------------------------------------------------------------------------------------
// Lead.

struct lead_work {
    fe x0, y0; // s0 = x0 + j y0
    cx s0, D0, N0, u;
};

void set_desired_pole(lead_result& r, lead_work& w) {
    T = tower{};
    const lead_request& q = r.request;
    std::optional<qd> x, y;
    if (q.at) {
        ex s0 = GiNaC::expand(*q.at);
        x = to_qd(s0.real_part());
        y = to_qd(s0.imag_part());
        if (!x || !y)
            throw unsupported_error("design lead: --at needs real and imaginary parts of the "
                                    "form a + b*sqrt(d) (one square root), not " +
                                    core::to_text(*q.at));
        if (sign(*y) < 0) y = -*y;
    } else {
        numeric zeta = number_of(q.zeta, "--zeta"), wn = number_of(q.wn, "--wn");
        if (!(zeta > 0) || !(zeta < 1))
            throw input_error("--zeta: a lead needs a complex pair, 0 < zeta < 1, not " +
                              core::to_text(q.zeta));
        if (!(wn > 0)) throw input_error("--wn: the natural frequency must be > 0");
        x = qd{-zeta * wn, 0};
        y = to_qd(wn * core::sqrt_simplified(1 - zeta * zeta));
        if (!y) throw std::logic_error("design lead: sqrt(1 - zeta^2)");
    }
    if (sign(*y) == 0)
        throw input_error("design lead: the desired pole must be complex (s0 = " +
                          core::to_text(to_ex(*x)) + " is real)");
    if (sign(*x) >= 0)
        throw input_error("design lead: the desired pole must lie in the left half-plane");
    w.x0 = from(*x);
    w.y0 = from(*y);
    w.s0 = {w.x0, w.y0};
    r.s0 = to_ex(w.s0);
}

// The angle terms of G at s0, and their sum (the course's φ1 − θ1 − θ2 …).
void angle_terms(lead_result& r, const lead_work& w, const core::context& ctx) {
    std::complex<double> s0 = complex_of(r.s0);
    double sum = 0;
    ex exact_sum = 0;
    bool all_exact = true;
    auto add = [&](const core::qpoly& p, bool is_zero_term) {
        if (p.degree() < 1) return;
        core::root_set rs = core::find_roots(p.to_poly(), ctx);
        for (const core::root& z : rs.roots) {
            angle_term t;
            t.is_zero = is_zero_term;
            t.root = z.value;
            t.multiplicity = z.multiplicity;
            t.factor = GiNaC::expand(r.s0 - z.value);
            const tower saved = T; // a root's own square root must not stay in the tower
            std::optional<qd> zr = to_qd(z.value.real_part()), zi = to_qd(z.value.imag_part());
            std::complex<double> v = s0 - complex_of(z.value);
            if (zr && zi && sign(*zi) == 0) {
                cx f{w.x0 - from(*zr), w.y0};
                t.angle = angle_of(f);
            } else {
                t.angle.deg = std::arg(v) * 180 / pi;
                if (zr && zi) {
                    cx f{w.x0 - from(*zr), w.y0 - from(*zi)};
                    t.angle = angle_of(f);
                } else {
                    all_exact = false;
                }
            }
            T = saved;
            int sgn = is_zero_term ? 1 : -1;
            sum += sgn * t.multiplicity * t.angle.deg;
            if (t.angle.has_exact) exact_sum += sgn * t.multiplicity * t.angle.exact;
            r.terms.push_back(t);
        }
    };
    add(r.loop.num, true);
    add(r.loop.den, false);
    if (r.loop.num.leading() * r.loop.den.leading() < 0) {
        sum += 180;
        exact_sum += GiNaC::Pi;
        r.notes.push_back("The gain of " + math("G", "G") +
                          " is negative: it adds 180° to the angle.");
    }
    // ∠G(s0) exactly from N(s0)·conj(D(s0)) when a term has no exact angle.
    angle_value whole = angle_of(w.N0 * conj(w.D0));
    whole = shifted_to(whole, sum);
    r.angle_G = whole;
    if (all_exact) {
        r.angle_G.exact = exact_sum;
        r.angle_G.deg = sum;
    }
}

// φ = −180° − ∠G(s0) in (−180°, 180°], exact as a multiple of π when the sum is, else the
// arctangent of the exact u = −D(s0)·conj(N(s0)).
void angle_deficiency(lead_result& r, const lead_work& w) {
    angle_value phi = angle_of(w.u);
    double from_sum = -180 - r.angle_G.deg;
    from_sum -= 360 * std::round(from_sum / 360);
    if (from_sum <= -180) from_sum += 360;
    ex simplified = GiNaC::normal(-GiNaC::Pi - r.angle_G.exact);
    ex ratio = GiNaC::normal(simplified / GiNaC::Pi);
    if (GiNaC::is_a<numeric>(ratio) && GiNaC::ex_to<numeric>(ratio).is_rational()) {
        angle_value a;
        a.has_exact = true;
        a.exact = simplified;
        a.deg = GiNaC::ex_to<numeric>(ratio).to_double() * 180;
        phi = shifted_to(a, from_sum);
    }
    if (phi.deg <= -180 + 1e-12) phi = shifted_to(phi, 180);
    r.deficiency = phi;
}

// Bisector: the zero line makes (θ + φ)/2 with the real axis, the pole line (θ − φ)/2, so
// z = y0 cot((θ + φ)/2) − x0 with cot(α/2) = (|w| + Re w)/Im w, w = s0·u (angle θ + φ).
fe bisector_zero(lead_result& r, const lead_work& w) {
    cx prod = w.s0 * w.u;
    qd m2 = (prod.re * prod.re + prod.im * prod.im).A;
    fe m;
    if (auto root = sqrt_in_field(m2)) {
        m = from(*root);
    } else {
        T.has_e = true;
        T.e = m2;
        m = fe{{}, {numeric(1), 0}};
    }
    cx minus = w.s0 * conj(w.u); // angle θ − φ
    if (sign(minus.im) <= 0)
        throw unsupported_error(
            "design lead: the bisector construction needs the deficiency (" +
            core::format_significant(r.deficiency.deg, 6) + "°) below the angle of s0 (" +
            core::format_significant(r.theta.deg, 6) + "°): give --zero z, or use two lead stages");
    fe cot = is_zero(prod.im) ? fe{} : (m + prod.re) / prod.im;
    return w.y0 * cot - w.x0;
}

// The pole for the zero −z from the angle condition ∠(s0 + z) − ∠(s0 + p) = φ: s0 + p has the
// direction of (s0 + z)·conj(u).
fe pole_for_zero(lead_result& r, const lead_work& w, const fe& z) {
    cx v = (w.s0 + real(z)) * conj(w.u);
    if (sign(v.im) <= 0)
        throw input_error("design lead: the zero at s = " + core::to_display(-to_ex(z)) +
                          " adds only " + core::format_significant(r.zero_angle.deg, 6) +
                          "° at s0, not more than the deficiency " +
                          core::format_significant(r.deficiency.deg, 6) +
                          "°: move the zero to the right");
    fe p = w.y0 * v.re / v.im - w.x0;
    if (sign(p) <= 0)
        throw input_error("design lead: the pole would be at s = " + core::to_display(-to_ex(p)) +
                          ", not in the left half-plane: move the zero to the right");
    return p;
}

void closed_loop(lead_result& r, const lead_work& w, const fe& z, const fe& p, const fe& K,
                 core::context& ctx) {
    const ex s = ctx.s();
    fpoly chr = times_linear(r.loop.den, p), kn = times_linear(r.loop.num, z);
    if (kn.size() > chr.size()) kn.resize(chr.size());
    for (size_t k = 0; k < kn.size(); ++k) chr[k] = chr[k] + K * kn[k];
    while (chr.size() > 1 && is_zero(chr.back())) chr.pop_back();
    r.characteristic = to_expr(chr, s);
    fe q1 = from(numeric(-2)) * w.x0, q0 = w.x0 * w.x0 + w.y0 * w.y0;
    r.pair_factor = GiNaC::pow(s, 2) + to_ex(q1) * s + to_ex(q0);
    fpoly quo;
    fe r1, r0;
    divide_by_pair(chr, q1, q0, quo, r1, r0);
    r.s0_is_pole = is_zero(r1) && is_zero(r0);
    if (!r.s0_is_pole) throw std::logic_error("design lead: s0 is not a closed-loop pole");
    r.quotient = to_expr(quo, s);
    r.closed_loop_poles = {r.s0, GiNaC::expand(GiNaC::conjugate(r.s0))};
    int n = static_cast<int>(chr.size()) - 3;
    if (n == 1) {
        r.other_poles.push_back(to_ex(-(quo[0] / quo[1])));
    } else if (n == 2) {
        fe a = quo[2], b = quo[1], c = quo[0];
        fe disc = b * b - from(numeric(4)) * a * c;
        ex den = 2 * to_ex(a), mb = -to_ex(b);
        if (sign(disc) >= 0) {
            ex root = GiNaC::sqrt(to_ex(disc));
            r.other_poles = {GiNaC::expand((mb + root) / den), GiNaC::expand((mb - root) / den)};
        } else {
            ex root = GiNaC::sqrt(to_ex(-disc));
            r.other_poles = {GiNaC::expand((mb + GiNaC::I * root) / den),
                             GiNaC::expand((mb - GiNaC::I * root) / den)};
        }
    } else if (n >= 3) {
        std::vector<numeric> c;
        for (const fe& x : quo) c.push_back(rational_approx(to_ex(x)));
        core::numeric_roots nr = core::solve_numeric(core::qpoly(c), 30);
        for (const numeric& z0 : nr.roots) r.other_poles.push_back(z0);
        r.poles_exact = false;
    }
    for (const ex& z0 : r.other_poles) r.closed_loop_poles.push_back(z0);
    // Dominance: every other pole left of s0, except a real one nearly cancelled by the
    // compensator zero (within 10 % of z), whose residue is small.
    double re0 = dbl(w.x0), nearest = 1e300;
    bool cancelled_right = false;
    for (const ex& z0 : r.other_poles) {
        std::complex<double> v = complex_of(z0);
        bool near_zero = std::abs(v.imag()) < 1e-12 && std::abs(v.real() + dbl(z)) < 0.1 * dbl(z);
        if (near_zero) {
            bool exact_cancel = std::abs(v.real() + dbl(z)) < 1e-12 * std::max(1.0, dbl(z));
            r.notes.push_back("The closed-loop pole " +
                              math(frequency::shown_number(GiNaC::evalf(z0))) +
                              (exact_cancel ? " is cancelled by the compensator zero "
                                            : " lies near the compensator zero ") +
                              math(frequency::shown_number(GiNaC::evalf(-to_ex(z)))) +
                              (exact_cancel ? ": it does not appear in the response."
                                            : ": their effects on the response nearly cancel."));
            cancelled_right = cancelled_right || v.real() >= re0;
            continue;
        }
        nearest = std::min(nearest, -v.real());
    }
    r.dominant = nearest == 1e300 || nearest > -re0 * (1 + 1e-12);
    r.dominance = nearest == 1e300 ? 0 : nearest / -re0;
    if (r.dominant && cancelled_right)
        r.notes.push_back("The pair at " + math("s0", "s_0") +
                          " dominates the poles that are not nearly cancelled.");
    // T(s) = K N(s)(s + z) / characteristic: numeric coefficients unless all are rational.
    bool rational = !T.has_d && !T.has_e;
    ex num = 0, den = 0;
    for (size_t k = 0; k < kn.size(); ++k)
        num += (rational ? to_ex(K * kn[k]) : ex(rational_approx(to_ex(K * kn[k])))) *
               GiNaC::pow(s, k);
    for (size_t k = 0; k < chr.size(); ++k)
        den += (rational ? to_ex(chr[k]) : ex(rational_approx(to_ex(chr[k])))) * GiNaC::pow(s, k);
    r.closed_loop = num / den;
}

void closed_loop_specs(lead_result& r, core::context& ctx) {
    try {
        response::specs_options o;
        o.steps = false;
        r.specs = response::analyze_specs(r.closed_loop, ctx, o);
    } catch (const std::exception& e) {
        r.specs_note = e.what();
    }
}

std::string deg_text(const angle_value& a) {
    core::math_line m;
    m << a.degrees_shown();
    m.note("°", "^\\circ");
    return math(m);
}

// "s0 + 2", "s0", "s0 - (-1 + j)": the vector from a root to s0 as the course writes it.
std::string vector_text(const ex& root, bool latex) {
    auto show = [&](const ex& e) { return latex ? core::to_latex(e) : core::to_display(e); };
    std::string s0 = latex ? "s_0" : "s0";
    if (root.is_zero()) return s0;
    ex v = GiNaC::evalf(root);
    bool real = GiNaC::is_a<numeric>(v) && GiNaC::ex_to<numeric>(v).is_real();
    if (!real) return s0 + " - (" + show(root) + ")";
    if (GiNaC::ex_to<numeric>(v) < 0) return s0 + " + " + show(-root);
    return s0 + " - " + show(root);
}

core::math_line theta_line(const angle_value& theta) {
    core::math_line m;
    m.note("theta = angle s0 = ", "\\theta = \\angle s_0 = ") << theta.degrees_shown();
    m.note("°", "^\\circ");
    return m;
}

// 1. s0 from ζ and ωn (or given).
void step_desired_pole(lead_result& r) {
    using core::math_line;
    const lead_request& q = r.request;
    auto& s1 = r.steps.add(
        "The desired closed-loop pole",
        q.at ? "The dominant closed-loop pole is given:"
             : "With " + math(math_line().note("zeta = ", "\\zeta = ") << q.zeta) + " and " +
                   math(math_line().note("omega_n = ", "\\omega_n = ") << q.wn) + ", " +
                   math("s0 = -zeta*omega_n + j*omega_n*sqrt(1 - zeta^2)",
                        "s_0 = -\\zeta\\omega_n + j\\omega_n\\sqrt{1-\\zeta^2}") +
                   ":");
    s1.math.push_back(math_line().note("s0 = ", "s_0 = ") << r.s0);
}

// 2. The angle of G at s0 as the course writes it: φ_i of the zeros, θ_i of the poles.
void step_angle_sum(lead_result& r) {
    using core::math_line;
    auto& s2 = r.steps.add("The angle of " + math("G", "G") + " at " + math("s0", "s_0"),
                           "Each zero adds the angle " + math("phi_i", "\\phi_i") +
                               " of the vector from it to " + math("s0", "s_0") +
                               ", each pole subtracts its " + math("theta_i", "\\theta_i") + ":");
    int iz = 0, ip = 0;
    math_line sum, values;
    sum.note("angle G(s0) = ", "\\angle G(s_0) = ");
    bool first = true;
    for (const angle_term& t : r.terms) {
        std::string name =
            t.is_zero ? "phi" + std::to_string(++iz) : "theta" + std::to_string(++ip);
        std::string lname = t.is_zero ? "\\phi_{" + std::to_string(iz) + "}"
                                      : "\\theta_{" + std::to_string(ip) + "}";
        math_line l;
        l.note(name + " = angle(" + vector_text(t.root, false) + ") = angle(",
               lname + " = \\angle\\left(" + vector_text(t.root, true) +
                   "\\right) = \\angle\\left(")
            << t.factor;
        l.note(")", "\\right)");
        if (t.angle.has_exact) l.eq() << t.angle.exact;
        l.eq() << t.angle.degrees_shown();
        l.note("°", "^\\circ");
        if (t.multiplicity > 1)
            l.note("  (" + std::to_string(t.multiplicity) + " times)",
                   "\\quad (\\times " + std::to_string(t.multiplicity) + ")");
        s2.math.push_back(l);
        std::string mult = t.multiplicity > 1 ? std::to_string(t.multiplicity) : "";
        std::string sign = t.is_zero ? (first ? "" : " + ") : (first ? "-" : " - ");
        sum.note(sign + mult + name, sign + mult + lname);
        values.note(sign + mult, sign + mult) << t.angle.degrees_shown();
        values.note("°", "^\\circ");
        first = false;
    }
    if (r.terms.size() > 1) {
        sum.eq();
        sum.pieces.insert(sum.pieces.end(), values.pieces.begin(), values.pieces.end());
    }
    sum.eq() << r.angle_G.degrees_shown();
    sum.note("°", "^\\circ");
    s2.math.push_back(sum);
}

// 3. The deficiency (and, when it is 0, the gain alone).
void step_deficiency(lead_result& r) {
    using core::math_line;
    auto& s3 = r.steps.add(
        "The angle deficiency",
        "By the angle criterion the compensator must add " + math("phi", "\\phi") + " so that " +
            math("angle Gc(s0) G(s0) = -180°", "\\angle G_c(s_0)G(s_0) = -180^\\circ") + ":");
    math_line d;
    d.note("phi = -180° - angle G(s0) = ", "\\phi = -180^\\circ - \\angle G(s_0) = ");
    if (r.deficiency.has_exact &&
        !GiNaC::is_a<numeric>(GiNaC::normal(r.deficiency.exact / GiNaC::Pi))) {
        d << r.deficiency.exact;
        d.eq();
    }
    d << r.deficiency.degrees_shown();
    d.note("°", "^\\circ");
    s3.math.push_back(d);
    if (r.method == "gain") {
        auto& g = r.steps.add("The magnitude criterion",
                              math("s0", "s_0") + " is on the root locus of " + math("G", "G") +
                                  "; " + math("|K G(s0)| = 1", "|K\\,G(s_0)| = 1") + " gives:");
        math_line k;
        k.note("|G(s0)| = ", "|G(s_0)| = ") << r.magnitude_G;
        k.note(",  K = 1/|G(s0)| = ", ",\\quad K = 1/|G(s_0)| = ") << r.K.exact;
        g.math.push_back(k);
    }
}

// 4. The zero and the pole: the bisector construction or the zero given.
void step_placement(lead_result& r) {
    using core::math_line;
    if (r.method == "bisector") {
        r.steps.add(
            "The bisector construction",
            "Draw the horizontal line " + math("PA", "PA") + " through " +
                math("P = s0", "P = s_0") + " and the line " + math("PO", "PO") +
                " to the origin; bisect the angle " + math("APO", "APO") +
                " and draw two lines at " + math("±phi/2", "\\pm\\phi/2") +
                " from the bisector: they meet the negative real axis at the zero and the pole. "
                "With " +
                math(theta_line(r.theta)) + " the zero line makes " +
                math("(theta + phi)/2", "(\\theta + \\phi)/2") + " and the pole line " +
                math("(theta - phi)/2", "(\\theta - \\phi)/2") + " with the real axis:");
    } else {
        r.steps.add("The zero given", "The zero is placed at " +
                                          math(math_line().note("s = ", "s = ") << -r.zero.exact) +
                                          "; the pole follows from the angle condition " +
                                          math("angle(s0 + z) - angle(s0 + p) = phi",
                                               "\\angle(s_0 + z) - \\angle(s_0 + p) = \\phi") +
                                          ":");
    }
    auto& s5 = r.steps.steps.back();
    math_line za, pa, zf, pf;
    bool bis = r.method == "bisector";
    za.note(bis ? "angle(s0 + z) = (theta + phi)/2 = " : "angle(s0 + z) = ",
            bis ? "\\angle(s_0 + z) = (\\theta + \\phi)/2 = " : "\\angle(s_0 + z) = ")
        << r.zero_angle.degrees_shown();
    za.note("°", "^\\circ");
    pa.note(bis ? "angle(s0 + p) = (theta - phi)/2 = " : "angle(s0 + p) = angle(s0 + z) - phi = ",
            bis ? "\\angle(s_0 + p) = (\\theta - \\phi)/2 = "
                : "\\angle(s_0 + p) = \\angle(s_0 + z) - \\phi = ")
        << r.pole_angle.degrees_shown();
    pa.note("°", "^\\circ");
    if (bis) {
        zf.note("z = -Re(s0) + Im(s0)*cot(angle(s0 + z)) = ",
                "z = -\\mathrm{Re}\\,s_0 + \\mathrm{Im}\\,s_0 \\cot\\angle(s_0 + z) = ")
            << r.zero.exact;
        if (!GiNaC::is_a<numeric>(r.zero.exact))
            zf.note(" = ", " = ") << frequency::shown_number(numeric(r.zero.value));
    }
    pf.note("p = -Re(s0) + Im(s0)*cot(angle(s0 + p)) = ",
            "p = -\\mathrm{Re}\\,s_0 + \\mathrm{Im}\\,s_0 \\cot\\angle(s_0 + p) = ")
        << r.pole.exact;
    if (!GiNaC::is_a<numeric>(r.pole.exact))
        pf.note(" = ", " = ") << frequency::shown_number(numeric(r.pole.value));
    if (bis)
        s5.math = {za, pa, zf, pf};
    else
        s5.math = {za, pa, pf};
}

// 5. K by the magnitude criterion.
void step_magnitude(lead_result& r) {
    using core::math_line;
    auto& s6 = r.steps.add(
        "The magnitude criterion",
        math("|Gc(s0) G(s0)| = 1", "|G_c(s_0)G(s_0)| = 1") + " gives " +
            math("K = |s0 + p| / (|s0 + z| |G(s0)|)", "K = |s_0 + p| / (|s_0 + z|\\,|G(s_0)|)") +
            ":");
    math_line km;
    km.note("|G(s0)| = ", "|G(s_0)| = ") << r.magnitude_G;
    km.note(",  K = ", ",\\quad K = ") << r.K.exact;
    km.note(" = ", " = ") << frequency::shown_number(numeric(r.K.value));
    s6.math.push_back(km);
}

// 6. The characteristic polynomial divided by the pair's factor.
void step_closed_loop(lead_result& r) {
    using core::math_line;
    auto& s7 = r.steps.add(
        "The closed loop",
        "The characteristic polynomial " +
            math("D(s)(s + p) + K N(s)(s + z)", "D(s)(s + p) + K\\,N(s)(s + z)") +
            " divided by the pair's factor " +
            math("(s - s0)(s - conj(s0))", "(s - s_0)(s - \\bar{s}_0)") + " leaves no remainder:");
    math_line c1, c2;
    c1.note("D(s)(s + p) + K N(s)(s + z) = ", "D(s)(s + p) + K\\,N(s)(s + z) = ")
        << r.characteristic;
    c2.eq().note("(", "\\left(") << r.pair_factor;
    c2.note(")(", "\\right)\\left(") << r.quotient;
    c2.note(")", "\\right)");
    s7.math = {c1, c2};
}

void lead_steps(lead_result& r) {
    step_desired_pole(r);
    step_angle_sum(r);
    step_deficiency(r);
    if (!r.designed) return;
    step_placement(r);
    step_magnitude(r);
    step_closed_loop(r);
}

} // namespace

GiNaC::ex angle_value::degrees_shown() const {
    if (has_exact) {
        ex ratio = GiNaC::normal(exact / GiNaC::Pi);
        if (GiNaC::is_a<numeric>(ratio) && GiNaC::ex_to<numeric>(ratio).is_rational())
            return ratio * 180;
    }
    return numeric(core::format_significant(deg, 10).c_str());
}

namespace {

// φ = 0: s0 is on the locus and the gain alone places it; φ < 0: a lead cannot help.
void no_lead(lead_result& r, const lead_work& w) {
    if (sign(w.u.im) == 0) {
        r.method = "gain";
        fe K = w.u.re / (w.N0.re * w.N0.re + w.N0.im * w.N0.im); // −D(s0)/N(s0), real
        r.K = value_of(K);
        r.compensator = r.K.exact;
        r.notes.push_back("The angle deficiency is 0: " + math("s0", "s_0") +
                          " lies on the root locus of " + math("G", "G") +
                          ", no lead is needed; the gain alone places the pole there.");
        return;
    }
    r.method = "none";
    r.notes.push_back("The angle deficiency is negative: the loop already has more than "
                      "enough angle at " +
                      math("s0", "s_0") +
                      ". A lead adds a positive angle and cannot help; a lag (or moving " +
                      math("s0", "s_0") + ") is needed.");
}

// The zero (given or by the bisector), the pole from the angle condition, and K by the
// magnitude criterion K = −D(s0)(s0 + p) / (N(s0)(s0 + z)), real and > 0.
void place_lead(lead_result& r, const lead_work& w, fe& z, fe& p, fe& K, const ex& s) {
    if (r.request.zero) {
        std::optional<qd> zq = to_qd(*r.request.zero);
        if (!zq)
            throw input_error("--zero: a number expected, not " + core::to_text(*r.request.zero));
        if (sign(*zq) <= 0)
            throw input_error("--zero: the zero must lie in the left half-plane (z > 0)");
        z = from(*zq);
        r.method = "zero";
    } else {
        z = bisector_zero(r, w);
        r.method = "bisector";
    }
    r.zero_angle = angle_of(w.s0 + real(z));
    p = pole_for_zero(r, w, z);
    r.pole_angle = angle_of(w.s0 + real(p));
    cx c1 = cx{-w.D0.re, -w.D0.im} * (w.s0 + real(p)), c2 = w.N0 * (w.s0 + real(z));
    cx k = c1 * conj(c2);
    if (!is_zero(k.im)) throw std::logic_error("design lead: K is not real");
    K = k.re / (c2.re * c2.re + c2.im * c2.im);
    r.zero = value_of(z);
    r.pole = value_of(p);
    r.K = value_of(K);
    r.compensator = r.K.exact * (s + r.zero.exact) / (s + r.pole.exact);
    r.designed = true;
    if (r.deficiency.deg > 60)
        r.notes.push_back("The deficiency " + deg_text(r.deficiency) +
                          " is large for one lead stage (more than " + math("60°", "60^\\circ") +
                          "): the pole moves far "
                          "out and the gain grows; two stages of " +
                          math("phi/2", "\\phi/2") + " each are usual.");
}

} // namespace

lead_result design_lead(const ex& G, const lead_request& req, core::context& ctx, bool steps) {
    lead_result r;
    r.request = req;
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design lead", true, true});
    lead_work w;
    set_desired_pole(r, w);
    if (r.loop.symbolic_gain)
        r.notes.push_back(
            "The gain " + math(r.loop.gain) + " of " + math("G", "G") +
            " is the compensator's gain: the loop is " +
            math(core::math_line().note("K*(s + z)/(s + p)*", "K\\,\\frac{s + z}{s + p}\\,")
                 << GiNaC::factor(GiNaC::normal(r.loop.L0))) +
            ".");
    w.D0 = eval(r.loop.den, w.s0);
    w.N0 = eval(r.loop.num, w.s0);
    if (is_zero(w.N0.re) && is_zero(w.N0.im))
        throw input_error("design lead: the loop has a zero at s0");
    // a pole of G at s0: |G(s0)| is infinite, so no finite lead puts a closed-loop pole there
    if (is_zero(w.D0.re) && is_zero(w.D0.im))
        throw unsupported_error("design lead: s0 is a pole of the loop: no lead compensator puts "
                                "a closed-loop pole there");
    w.u = cx{-w.D0.re, -w.D0.im} * conj(w.N0);
    r.theta = angle_of(w.s0);
    angle_terms(r, w, ctx);
    angle_deficiency(r, w);
    fe num2 = w.N0.re * w.N0.re + w.N0.im * w.N0.im, den2 = w.D0.re * w.D0.re + w.D0.im * w.D0.im;
    r.magnitude_G = core::sqrt_simplified(GiNaC::expand(to_ex(num2 / den2)), ctx, false);
    if (sign(w.u.im) == 0 && sign(w.u.re) < 0)
        throw unsupported_error("design lead: the angle deficiency is 180°: one lead stage "
                                "cannot add it (use two stages)");
    r.lead_needed = sign(w.u.im) > 0;
    if (!r.lead_needed) {
        no_lead(r, w);
    } else {
        fe z, p, K;
        place_lead(r, w, z, p, K, ctx.s());
        closed_loop(r, w, z, p, K, ctx);
        if (!r.dominant)
            r.notes.push_back("The pair at " + math("s0", "s_0") +
                              " is not dominant: another closed-loop pole lies to its right.");
        closed_loop_specs(r, ctx);
    }
    if (steps) lead_steps(r);
    return r;
}

core::verification verify_lead(const lead_result& r) {
    core::verification v;
    v.done = true;
    v.what = "s0 a root of the characteristic polynomial and the angle of Gc(s0) G(s0) = -180°, "
             "in doubles";
    if (!r.designed) {
        v.what = "no compensator to check";
        return v;
    }
    std::complex<double> s = complex_of(r.s0), dv = r.loop.den.eval_complex(s),
                         nv = r.loop.num.eval_complex(s);
    std::complex<double> gc = r.K.value * (s + r.zero.value) / (s + r.pole.value);
    std::complex<double> l = gc * nv / dv;
    double e1 = std::abs(l + 1.0);
    double e2 = std::abs(std::abs(std::arg(l)) - pi) / pi;
    v.max_error = std::max(e1, e2);
    v.passed = v.max_error <= 1e-9;
    return v;
}

// ---------------------------------------------------------------------------------------
// Lag.

namespace {

const char* constant_name(int order) {
    return order == 0 ? "Kp" : order == 1 ? "Kv" : "Ka";
}
const char* constant_latex(int order) {
    return order == 0 ? "K_p" : order == 1 ? "K_v" : "K_a";
}

// The dominant pole of the loop as given: the closed-loop pole farthest right (upper one).
ex dominant_pole(const core::qpoly& chr, const core::context& ctx) {
    core::root_set rs = core::find_roots(chr.to_poly(), ctx);
    std::vector<ex> v = rs.values_with_multiplicity();
    ex best;
    double bre = -1e300;
    for (const ex& z : v) {
        std::complex<double> c = complex_of(z);
        if (c.imag() < -1e-12) continue;
        if (c.real() > bre + 1e-12) {
            bre = c.real();
            best = z;
        }
    }
    return best;
}

std::vector<ex> numeric_or_exact_roots(const std::vector<ex>& coeffs, const core::context& ctx,
                                       bool& exact) {
    std::vector<numeric> c;
    exact = true;
    for (const ex& x : coeffs) {
        ex v = GiNaC::evalm(x);
        if (GiNaC::is_a<numeric>(v) && GiNaC::ex_to<numeric>(v).is_rational())
            c.push_back(GiNaC::ex_to<numeric>(v));
        else {
            exact = false;
            c.push_back(rational_approx(x));
        }
    }
    core::qpoly p(c);
    if (exact) {
        core::root_set rs = core::find_roots(p.to_poly(), ctx);
        exact = rs.exact;
        return rs.values_with_multiplicity();
    }
    std::vector<ex> out;
    for (const numeric& z : core::solve_numeric(core::squarefree_part(p), 30).roots)
        out.push_back(z);
    return out;
}

void lag_steps(lag_result& r) {
    using core::math_line;
    std::string kn = constant_name(r.request.order), kl = constant_latex(r.request.order);
    auto& s1 = r.steps.add(
        "The error constant needed",
        "The loop is of type " + std::to_string(r.type) + "; " + math("e_ss", "e_{ss}") +
            " of the " +
            (r.request.order == 0 ? std::string("unit step is ") + math("1/(1 + Kp)", "1/(1 + K_p)")
             : r.request.order == 1 ? "unit ramp is " + math("1/Kv", "1/K_v")
                                    : "unit parabola is " + math("1/Ka", "1/K_a")) +
            ":");
    math_line l1;
    if (r.request.order == 0)
        l1.note(kn + " needed = 1/e_ss - 1 = ", kl + "^{\\text{needed}} = 1/e_{ss} - 1 = ");
    else
        l1.note(kn + " needed = 1/e_ss = ", kl + "^{\\text{needed}} = 1/e_{ss} = ");
    l1 << r.constant_needed;
    const std::string lim = r.request.order == 0   ? "lim_{s->0} G(s)"
                            : r.request.order == 1 ? "lim_{s->0} s*G(s)"
                                                   : "lim_{s->0} s^2*G(s)";
    const std::string llim = r.request.order == 0   ? "\\lim_{s\\to 0} G(s)"
                             : r.request.order == 1 ? "\\lim_{s\\to 0} s\\,G(s)"
                                                    : "\\lim_{s\\to 0} s^2 G(s)";
    l1.note(",  " + kn + " now = " + lim + " = ",
            ",\\quad " + kl + "^{\\text{now}} = " + llim + " = ");
    if (r.constant_infinite)
        l1.note("oo", "\\infty");
    else
        l1 << r.constant_now;
    s1.math.push_back(l1);
    if (!r.lag_needed) return;
    auto& s2 =
        r.steps.add("The lag pair",
                    "The lag " + math("Gc(s) = (s + z)/(s + p)", "G_c(s) = \\frac{s + z}{s + p}") +
                        " multiplies " + math(kn, kl) + " by " +
                        math("beta = z/p", "\\beta = z/p") + "; " + r.zero_rule + ":");
    math_line l2;
    l2.note("beta = ", "\\beta = ") << r.beta;
    l2.note(",  z = ", ",\\quad z = ") << frequency::shown_number(r.zero);
    l2.note(",  p = z/beta = ", ",\\quad p = z/\\beta = ") << frequency::shown_number(r.pole);
    s2.math.push_back(l2);
    auto& s3 = r.steps.add("The angle it costs at " + math("s0", "s_0"),
                           "The pair near the origin adds a small negative angle at the "
                           "dominant pole, and changes its magnitude little:");
    math_line l3, l4;
    l3.note("angle(s0 + z) - angle(s0 + p) = ", "\\angle(s_0 + z) - \\angle(s_0 + p) = ");
    if (r.angle.has_exact) {
        l3 << r.angle.exact;
        l3.eq();
    }
    l3 << r.angle.degrees_shown();
    l3.note("°", "^\\circ");
    l4.note("|s0 + z|/|s0 + p| = ", "|s_0 + z|/|s_0 + p| = ")
        << frequency::shown_number(numeric(r.magnitude));
    s3.math = {l3, l4};
    auto& s4 = r.steps.add(
        "The closed loop with the lag",
        "At the same gain the roots of " +
            math("D(s)(s + p) + K N(s)(s + z) = 0", "D(s)(s + p) + K\\,N(s)(s + z) = 0") +
            (r.poles_exact ? std::string(":") : std::string(" (numeric):")));
    math_line l5, l6;
    ex shown_chr = 0;
    for (size_t k = 0; k < r.characteristic_coeffs.size(); ++k)
        shown_chr += frequency::shown_number(r.characteristic_coeffs[k]) *
                     GiNaC::pow(r.s_symbol, static_cast<int>(k));
    l5 << shown_chr;
    l5.eq() << ex(0);
    l6.note("s = ", "s = ");
    bool first = true;
    for (const ex& z : r.closed_loop_poles) {
        if (!first) l6.note(",  ", ",\\quad ");
        l6 << frequency::shown_number(z);
        first = false;
    }
    s4.math = {l5, l6};
}

} // namespace

namespace {

// The loop's gain (for --zeta, the first dominant crossing of the ζ-ray; else as given) and
// the dominant pole at that gain.
void lag_gain(lag_result& r, const ex& G, core::context& ctx) {
    if (r.request.zeta) {
        zeta_result zr = gain_for_zeta(G, *r.request.zeta, ctx, false);
        if (zr.gains.empty())
            throw input_error("design lag: the root locus does not meet the zeta-ray");
        const ray_gain* g = &zr.gains.front();
        for (const ray_gain& x : zr.gains)
            if (x.dominant) {
                g = &x;
                break;
            }
        r.K = g->K.best();
        r.K_exact = g->K.has_exact;
        r.s0 = g->pole;
        r.K_source = "zeta";
        return;
    }
    if (r.loop.symbolic_gain)
        throw input_error("design lag: give --zeta Z (the gain for a damping ratio) or a "
                          "value for the gain with --subs");
    r.K = 1;
    r.s0 = dominant_pole(r.loop.den + r.loop.num, ctx);
    r.K_source = "given";
}

// The error constant needed and the one now; false when no lag is needed (with a note).
bool lag_constants(lag_result& r, const numeric& E) {
    int m = r.request.order;
    r.type = r.loop.origin_poles;
    r.constant = constant_name(m);
    if (r.type < m)
        throw unsupported_error(std::string("design lag: the loop is of type ") +
                                std::to_string(r.type) + ", so " + constant_name(m) +
                                " = 0 for every gain: a lag cannot help (an integrator is "
                                "needed)");
    r.constant_needed = m == 0 ? ex(1 / E - 1) : ex(1 / E);
    if (r.type > m) {
        r.constant_infinite = true;
        r.notes.push_back("The loop is of type " + std::to_string(r.type) + ": " +
                          math("e_ss", "e_{ss}") + " is already 0, no lag is needed.");
        return false;
    }
    r.constant_now = GiNaC::normal(r.K * r.loop.num.coeff(0) / r.loop.den.coeff(m));
    r.beta = GiNaC::normal(r.constant_needed / r.constant_now);
    if (!GiNaC::evalf(r.beta - 1).info(GiNaC::info_flags::positive)) {
        r.notes.push_back(
            "The gain already meets the error: " + math(constant_name(m), constant_latex(m)) +
            " = " + math(core::math_line() << r.constant_now) + " is at least " +
            math(core::math_line() << r.constant_needed) + ", no lag is needed.");
        return false;
    }
    return true;
}

// The pair: the zero (given, or |Re s0|/10), the pole z/β, and what it costs at s0.
void lag_pair(lag_result& r, const ex& s) {
    if (r.request.zero) {
        r.zero = *r.request.zero;
        r.zero_rule = "the zero as given";
        if (!GiNaC::evalf(r.zero).info(GiNaC::info_flags::positive))
            throw input_error("--zero: the zero must lie in the left half-plane (z > 0)");
    } else {
        r.zero = GiNaC::normal(-GiNaC::expand(r.s0).real_part() / 10);
        r.zero_rule = "the zero a tenth of the dominant pole's distance from the imaginary "
                      "axis, " +
                      math("z = |Re s0|/10", "z = |\\mathrm{Re}\\,s_0|/10");
    }
    r.pole = GiNaC::normal(r.zero / r.beta);
    r.compensator = (s + r.zero) / (s + r.pole);
    // the angle at s0: the angle of (s0 + z)·conj(s0 + p)
    ex w = GiNaC::expand((r.s0 + r.zero) * GiNaC::conjugate(GiNaC::expand(r.s0 + r.pole)));
    ex x = GiNaC::normal(w.real_part()), y = GiNaC::normal(w.imag_part());
    std::complex<double> wd = complex_of(w);
    r.angle = angle_of(x, y, GiNaC::normal(y / x), wd.real(), wd.imag());
    std::complex<double> s0d = complex_of(r.s0);
    r.magnitude = std::abs(s0d + complex_of(r.zero)) / std::abs(s0d + complex_of(r.pole));
}

bool all_rational(const std::vector<ex>& v) {
    for (const ex& x : v)
        if (!GiNaC::is_a<numeric>(x) || !GiNaC::ex_to<numeric>(x).is_rational()) return false;
    return true;
}

// The closed loop with the lag at the same K: its poles, the pair nearest s0, the specs.
void lag_closed_loop(lag_result& r, core::context& ctx) {
    const ex s = ctx.s();
    ex chr = GiNaC::expand(r.loop.den.to_expr(s) * (s + r.pole) +
                           r.K * r.loop.num.to_expr(s) * (s + r.zero));
    ex num = GiNaC::expand(r.K * r.loop.num.to_expr(s) * (s + r.zero));
    r.characteristic = chr;
    r.s_symbol = s;
    for (int k = 0; k <= chr.degree(s); ++k) r.characteristic_coeffs.push_back(chr.coeff(s, k));
    r.closed_loop_poles = numeric_or_exact_roots(r.characteristic_coeffs, ctx, r.poles_exact);
    std::complex<double> s0d = complex_of(r.s0);
    double best = 1e300;
    for (const ex& z : r.closed_loop_poles) {
        std::complex<double> c = complex_of(z);
        if (c.imag() < -1e-12) continue;
        if (std::abs(c - s0d) < best) {
            best = std::abs(c - s0d);
            r.new_pole = z;
        }
    }
    std::complex<double> np = complex_of(r.new_pole);
    r.shift = best;
    r.new_zeta = -np.real() / std::abs(np);
    std::vector<ex> nc;
    for (int k = 0; k <= num.degree(s); ++k) nc.push_back(num.coeff(s, k));
    bool rational = all_rational(nc) && all_rational(r.characteristic_coeffs);
    ex num_r = 0, den_r = 0;
    for (size_t k = 0; k < nc.size(); ++k)
        num_r += (rational ? nc[k] : ex(rational_approx(nc[k]))) * GiNaC::pow(s, k);
    for (size_t k = 0; k < r.characteristic_coeffs.size(); ++k) {
        const ex& c = r.characteristic_coeffs[k];
        den_r += (rational ? c : ex(rational_approx(c))) * GiNaC::pow(s, k);
    }
    r.closed_loop = num_r / den_r;
    try {
        response::specs_options o;
        o.steps = false;
        r.specs = response::analyze_specs(r.closed_loop, ctx, o);
    } catch (const std::exception& e) {
        r.specs_note = e.what();
    }
}

} // namespace

lag_result design_lag(const ex& G, const lag_request& req, core::context& ctx, bool steps) {
    lag_result r;
    r.request = req;
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design lag", true, true});
    numeric E = number_of(req.ess, "the steady-state error");
    if (!(E > 0)) throw input_error("design lag: the steady-state error must be > 0");
    if (req.order == 0 && !(E < 1))
        throw input_error("design lag: a unit-step error must be below 1");
    lag_gain(r, G, ctx);
    r.lag_needed = lag_constants(r, E);
    if (r.lag_needed) {
        lag_pair(r, ctx.s());
        lag_closed_loop(r, ctx);
    }
    if (steps) lag_steps(r);
    return r;
}

core::verification verify_lag(const lag_result& r) {
    core::verification v;
    v.done = true;
    v.what = "the closed-loop poles roots of D(s)(s + p) + K N(s)(s + z), and the error constant "
             "with the lag beta times the one without, in doubles";
    if (!r.lag_needed) {
        v.what = "no compensator to check";
        return v;
    }
    double K = complex_of(r.K).real(), z = complex_of(r.zero).real(), p = complex_of(r.pole).real();
    for (const ex& pole : r.closed_loop_poles) {
        std::complex<double> s = complex_of(pole), dv = r.loop.den.eval_complex(s),
                             nv = r.loop.num.eval_complex(s);
        double scale = r.loop.den.term_scale(std::abs(s));
        double e =
            std::abs(dv * (s + p) + K * nv * (s + z)) / std::max(1.0, scale * (std::abs(s) + p));
        v.max_error = std::max(v.max_error, e);
    }
    double before = complex_of(r.constant_now).real(),
           needed = complex_of(r.constant_needed).real();
    double after = before * z / p;
    v.max_error = std::max(v.max_error, std::abs(after - needed) / needed);
    v.passed = v.max_error <= 1e-9;
    return v;
}

} // namespace sdomain::design
