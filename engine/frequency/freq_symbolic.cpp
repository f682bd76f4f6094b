#include "frequency/freq_symbolic.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/poly.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/radicals.h"
#include "core/sign.h"
#include "core/transfer_function.h"
#include "frequency/numbers.h"

#include <optional>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// p(jω) = re + j·im for a polynomial with real (parametric) coefficients.
void on_axis_expr(const core::poly& p, const ex& w, ex& re, ex& im) {
    re = 0;
    im = 0;
    for (int k = 0; k <= p.degree(); ++k) {
        ex t = p.coeff(k) * GiNaC::pow(w, k);
        switch (k % 4) {
        case 0:
            re += t;
            break;
        case 1:
            im += t;
            break;
        case 2:
            re -= t;
            break;
        default:
            im -= t;
            break;
        }
    }
}

bool positive(const ex& e, const core::context& ctx) {
    return core::sign_of(e, ctx) == core::sign::positive;
}
bool negative(const ex& e, const core::context& ctx) {
    return core::sign_of(e, ctx) == core::sign::negative;
}

// atan(x), with a negative sign of x taken out (atan is odd): −atan(ω), not atan(−ω).
ex atan_of(const ex& x) {
    ex y = GiNaC::expand(x);
    if (GiNaC::is_a<GiNaC::mul>(y) && GiNaC::is_a<numeric>(y.op(y.nops() - 1)) &&
        GiNaC::ex_to<numeric>(y.op(y.nops() - 1)).is_negative())
        return -GiNaC::atan(-y);
    if (GiNaC::is_a<numeric>(y) && GiNaC::ex_to<numeric>(y).is_negative()) return -GiNaC::atan(-y);
    return GiNaC::atan(y);
}

// The continuous angle of f(jω) for one factor f of degree <= 2 in s, ω > 0; nothing when
// the signs it needs are not decided.
// The continuous angle of f(jω) for one factor f of degree <= 2 in s, ω > 0, and its limit
// at ω → 0+ in units of π (`at0`; a factor s counts as the origin, not in it); nothing when
// the signs it needs are not decided.
struct angle {
    ex value;
    int at0 = 0; ///< the limit at 0+ over π (0 or ±1)
    bool origin = false;
};

std::optional<angle> factor_angle(const ex& f, const core::context& ctx, const ex& w,
                                  std::vector<ex>& assumed) {
    const ex& s = ctx.s();
    core::poly p = core::poly::from_expr(GiNaC::expand(f), s);
    if (p.degree() == 0) { // a gain: taken positive unless known negative (as for K·L0)
        if (negative(p.coeff(0), ctx)) return angle{-GiNaC::Pi, -1};
        if (!positive(p.coeff(0), ctx)) assumed.push_back(p.coeff(0));
        return angle{0, 0};
    }
    if (p.degree() == 1) { // a s + b at jω: b + j a ω
        ex a = p.coeff(1), b = p.coeff(0);
        bool a_pos = positive(a, ctx), a_neg = negative(a, ctx);
        if (!a_pos && !a_neg) return std::nullopt;
        if (b.is_zero()) return angle{a_pos ? GiNaC::Pi / 2 : -GiNaC::Pi / 2, 0, true};
        if (positive(b, ctx)) return angle{atan_of(a * w / b), 0};
        if (negative(b, ctx))
            return angle{(a_pos ? GiNaC::Pi : -GiNaC::Pi) + atan_of(a * w / b), a_pos ? 1 : -1};
        return std::nullopt;
    }
    if (p.degree() == 2) { // a s² + b s + c at jω: (c − aω²) + j bω, continuous through ω² = c/a
        ex a = p.coeff(2), b = p.coeff(1), c = p.coeff(0);
        int base = 0;
        if (negative(a, ctx)) {
            a = -a;
            b = -b;
            c = -c;
            base = -1;
        } else if (!positive(a, ctx)) {
            return std::nullopt;
        }
        if (!positive(c, ctx)) return std::nullopt;
        bool b_pos = positive(b, ctx);
        if (!b_pos && !negative(b, ctx)) return std::nullopt;
        ex turn = GiNaC::Pi / 2 + GiNaC::atan((a * w * w - c) / ((b_pos ? b : -b) * w));
        return angle{base * GiNaC::Pi + (b_pos ? turn : -turn), base};
    }
    return std::nullopt;
}

// The phase of num/den as the sum of its factors' angles (each over Q(parameters)), the
// constant chosen as in the numeric case: the factors other than those at the origin start
// in [−180°, 180°) at ω → 0+.
std::optional<ex> parametric_phase(const core::rational_function& rf, const core::context& ctx,
                                   const ex& w, std::string& why, std::vector<ex>& assumed) {
    ex total = 0;
    int low = 0; // the start at 0+ over π, without the origin
    for (int part = 0; part < 2; ++part) {
        ex f = GiNaC::factor((part == 0 ? rf.num : rf.den).to_expr(ctx.s()));
        ex factors = GiNaC::is_a<GiNaC::mul>(f) ? f : GiNaC::lst{f};
        for (size_t i = 0; i < factors.nops(); ++i) {
            ex fi = factors.op(i), base = fi;
            int m = 1;
            if (GiNaC::is_a<GiNaC::power>(fi) && GiNaC::is_a<numeric>(fi.op(1))) {
                base = fi.op(0);
                m = GiNaC::ex_to<numeric>(fi.op(1)).to_int();
            }
            std::optional<angle> a = factor_angle(base, ctx, w, assumed);
            if (!a) {
                why = "the phase of the factor " + core::math(base) +
                      " needs the signs of its coefficients (give them with --assume)";
                return std::nullopt;
            }
            int sign = part == 0 ? 1 : -1;
            total += sign * m * a->value;
            if (!a->origin) low += sign * m * a->at0;
        }
    }
    // low + 2t in [−1, 1)
    int t = 0;
    while (low + 2 * t >= 1) --t;
    while (low + 2 * t < -1) ++t;
    total += 2 * t * GiNaC::Pi;
    if (!rf.delay.is_zero()) total -= rf.delay * w;
    return total;
}

ex simplify(const ex& e) {
    return GiNaC::normal(e);
}

// p / s^k for the roots of p at the origin.
core::poly strip_origin(const core::poly& p) {
    int k = p.zero_root_multiplicity();
    if (k == 0) return p;
    std::vector<ex> c(p.coeffs().begin(), p.coeffs().end() - k); // highest power first
    return core::poly(c);
}

// (R + jI)·(−j)^z.
void rotate(ex& R, ex& I, int z) {
    int q = ((z % 4) + 4) % 4;
    ex r = R, i = I;
    if (q == 1) {
        R = i;
        I = -r;
    }
    if (q == 2) {
        R = -r;
        I = -i;
    }
    if (q == 3) {
        R = -i;
        I = r;
    }
}

} // namespace

bool has_parameters(const ex& G, const core::context& ctx) {
    std::vector<ex> params = ctx.parameters_in(G);
    if (params.empty()) return false;
    if (params.size() > 1) return true;
    ex rest = GiNaC::normal(G / params[0]);
    return rest.has(params[0]);
}

freq_result analyze_freq_symbolic(const ex& G, const std::vector<ex>& omegas, core::context& ctx,
                                  const ex& omega) {
    freq_result r;
    r.omega = omega;
    const ex& w = omega;
    core::rational_function rf = core::make_rational_function(G, ctx);
    r.loop.G = G;
    r.loop.H = 1;
    r.loop.L = rf.to_expr(ctx.s());
    r.loop.gain = 1;
    r.G_jw = r.loop.L.subs(ctx.s() == GiNaC::I * w);
    substituted_parts(r, ctx);
    // G = s^(−z) N1/D1: G(jω) = (−j)^z ω^(−z) N1(jω)D1(−jω)/|D1(jω)|², so that a pole at
    // the origin does not stand as a factor ω² of both parts
    core::poly n1 = rf.num, d1 = rf.den;
    int z = d1.zero_root_multiplicity() - n1.zero_root_multiplicity();
    n1 = strip_origin(n1);
    d1 = strip_origin(d1);
    ex a, b, c, d;
    on_axis_expr(n1, w, a, b);
    on_axis_expr(d1, w, c, d);
    ex R = a * c + b * d, I = b * c - a * d, M = c * c + d * d;
    rotate(R, I, z);
    ex wz = GiNaC::pow(w, z);
    if (!rf.delay.is_zero()) {
        ex cs = GiNaC::cos(rf.delay * w), sn = GiNaC::sin(rf.delay * w);
        ex R2 = R * cs + I * sn, I2 = I * cs - R * sn;
        R = R2;
        I = I2;
    }
    // over |D(jω)|² written as the course does, (Re D)² + (Im D)²: ωn⁴/((ωn² − ω²)² + (2ζωnω)²)
    ex shown_M = GiNaC::pow(c, 2) + GiNaC::pow(d, 2);
    if (c.is_zero() || d.is_zero()) shown_M = GiNaC::expand(M);
    r.real = GiNaC::normal(GiNaC::expand(R) / wz) / shown_M;
    r.imag = GiNaC::normal(GiNaC::expand(I) / wz) / shown_M;
    r.magnitude_squared = GiNaC::normal(GiNaC::expand(a * a + b * b) / (wz * wz)) / shown_M;
    std::string why;
    std::vector<ex> assumed;
    std::optional<ex> ph = parametric_phase(rf, ctx, w, why, assumed);
    r.phase.exact = true;
    r.phase.low = std::nan("");
    r.phase_known = ph.has_value();
    if (ph)
        r.phase.expr = *ph;
    else
        r.phase_note = why;
    for (const ex& w0 : omegas) {
        freq_point p;
        p.omega = w0;
        p.omega_value = real_double(w0);
        ex Mw = simplify(M.subs(w == w0));
        if (Mw.is_zero() || (z > 0 && simplify(w0).is_zero())) {
            p.at_pole = true;
            r.at.push_back(p);
            continue;
        }
        p.value = simplify((R + GiNaC::I * I).subs(w == w0) / (GiNaC::pow(w0, z) * Mw));
        p.magnitude = core::sqrt_simplified(simplify(r.magnitude_squared.subs(w == w0)), ctx);
        if (ph) {
            p.phase = ph->subs(w == w0);
            p.phase_deg = GiNaC::expand(p.phase * 180 / GiNaC::Pi);
        }
        p.magnitude_value = p.magnitude_db = p.phase_deg_value = std::nan("");
        p.exact = true;
        r.at.push_back(p);
    }
    for (const ex& g : assumed)
        r.notes.push_back("The phase is that of " + core::math(g > 0) + ".");
    r.notes.push_back(
        "With parameters the values are expressions; the phase takes the signs of the "
        "parameters from the assumptions.");
    return r;
}

} // namespace sdomain::frequency
