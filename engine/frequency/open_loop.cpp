#include "frequency/open_loop.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/poly.h"
#include "core/print.h"
#include "core/transfer_function.h"

#include <cmath>
#include <optional>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// The one multiplicative gain K of L, if L has a parameter: L/K must be free of K and of
// every other parameter.
ex split_gain(const ex& L, const core::context& ctx, const loop_options& opt) {
    std::vector<ex> params = ctx.parameters_in(L);
    if (params.empty()) return 1;
    std::string names;
    for (const ex& p : params) names += (names.empty() ? "" : ", ") + core::to_text(p);
    if (!opt.allow_gain || params.size() > 1)
        throw unsupported_error(opt.command + " needs numeric coefficients" +
                                (opt.allow_gain ? " apart from one gain K" : "") +
                                ": give values with --subs (parameters: " + names + ")");
    ex K = params[0];
    ex L0 = GiNaC::normal(L / K);
    if (L0.has(K))
        throw unsupported_error(opt.command + ": the parameter " + names +
                                " is not a gain (L(s) = K*L0(s)): give its value with --subs");
    return K;
}

core::qpoly rational_poly(const core::poly& p, const std::string& command) {
    try {
        return core::qpoly::from_poly(p);
    } catch (const input_error&) {
        throw unsupported_error(command +
                                " needs rational coefficients (an irrational coefficient such "
                                "as sqrt(2) or pi is not supported)");
    }
}

// L as num/den over Q by a walk of the expression (sums, products, integer powers of
// polynomials with rational coefficients in s): no symbolic normalisation. Nothing when
// anything else occurs (a parameter, a delay, a function): then the general path.
struct fraction {
    core::qpoly num, den;
};

std::optional<fraction> rational_parts(const ex& e, const ex& s) {
    if (GiNaC::is_a<numeric>(e)) {
        const numeric& c = GiNaC::ex_to<numeric>(e);
        if (!c.is_rational()) return std::nullopt;
        return fraction{core::qpoly({c}), core::qpoly({numeric(1)})};
    }
    if (e.is_equal(s))
        return fraction{core::qpoly({numeric(0), numeric(1)}), core::qpoly({numeric(1)})};
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        bool sum = GiNaC::is_a<GiNaC::add>(e);
        fraction acc{core::qpoly({numeric(sum ? 0 : 1)}), core::qpoly({numeric(1)})};
        for (size_t i = 0; i < e.nops(); ++i) {
            std::optional<fraction> f = rational_parts(e.op(i), s);
            if (!f) return std::nullopt;
            if (sum && acc.den == f->den) {
                acc.num = acc.num + f->num;
            } else if (sum) {
                acc.num = acc.num * f->den + f->num * acc.den;
                acc.den = acc.den * f->den;
            } else {
                acc.num = acc.num * f->num;
                acc.den = acc.den * f->den;
            }
        }
        return acc;
    }
    if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) &&
        GiNaC::ex_to<numeric>(e.op(1)).is_integer()) {
        long n = GiNaC::ex_to<numeric>(e.op(1)).to_long();
        if (std::abs(n) > 64) return std::nullopt;
        std::optional<fraction> b = rational_parts(e.op(0), s);
        if (!b) return std::nullopt;
        fraction r{core::qpoly({numeric(1)}), core::qpoly({numeric(1)})};
        for (long k = 0; k < std::abs(n); ++k) {
            r.num = r.num * b->num;
            r.den = r.den * b->den;
        }
        if (n < 0) std::swap(r.num, r.den);
        return r;
    }
    return std::nullopt;
}

// The fast path for a numeric rational L: cancelled by the gcd over Q, the denominator monic
// (the control convention, as core::make_rational_function does).
bool numeric_loop(open_loop& loop, const ex& L, const core::context& ctx) {
    std::optional<fraction> f = rational_parts(L, ctx.s());
    if (!f || f->den.is_zero() || f->num.is_zero()) return false;
    core::qpoly g = core::gcd(f->num, f->den);
    if (g.degree() > 0) {
        f->num = core::quo(f->num, g);
        f->den = core::quo(f->den, g);
    }
    numeric lc = f->den.leading();
    loop.num = f->num * (1 / lc);
    loop.den = f->den * (1 / lc);
    loop.L = loop.num.to_expr(ctx.s()) / loop.den.to_expr(ctx.s());
    loop.L0 = loop.L;
    loop.gain = 1;
    return true;
}

// The general path: core's normalisation (delays, a symbolic gain).
void general_loop(open_loop& loop, const ex& L, const core::context& ctx, const loop_options& opt) {
    core::rational_function rf = core::make_rational_function(L, ctx);
    loop.L = rf.to_expr(ctx.s());
    loop.delay = rf.delay;
    if (!rf.delay.is_zero()) {
        if (!GiNaC::is_a<numeric>(rf.delay) || !GiNaC::ex_to<numeric>(rf.delay).is_real())
            throw unsupported_error(opt.command + ": the delay must be a number (give --subs)");
        loop.delay_value = GiNaC::ex_to<numeric>(rf.delay).to_double();
    }
    ex rational = rf.rational_part(ctx.s());
    loop.gain = split_gain(rational, ctx, opt);
    loop.symbolic_gain = !loop.gain.is_equal(1);
    loop.L0 = loop.symbolic_gain ? GiNaC::normal(rational / loop.gain) : rational;
    if (loop.symbolic_gain) {
        core::rational_function r0 = core::make_rational_function(loop.L0, ctx);
        loop.num = rational_poly(r0.num, opt.command);
        loop.den = rational_poly(r0.den, opt.command);
    } else { // already reduced
        loop.num = rational_poly(rf.num, opt.command);
        loop.den = rational_poly(rf.den, opt.command);
    }
    if (loop.den.leading() < 0) {
        loop.num = loop.num * numeric(-1);
        loop.den = loop.den * numeric(-1);
    }
}

} // namespace

open_loop make_open_loop(const ex& G, const ex& H, const core::context& ctx,
                         const loop_options& opt) {
    open_loop loop;
    loop.G = G;
    loop.H = H;
    if (!numeric_loop(loop, G * H, ctx)) general_loop(loop, G * H, ctx, opt);
    if (loop.num.is_zero()) throw unsupported_error(opt.command + ": the loop is identically zero");
    loop.proper = loop.num.degree() <= loop.den.degree();
    loop.strictly_proper = loop.num.degree() < loop.den.degree();
    if (opt.require_proper && !loop.proper)
        throw unsupported_error(opt.command + " needs a proper loop (degree of the numerator " +
                                std::to_string(loop.num.degree()) +
                                " > degree of the denominator " +
                                std::to_string(loop.den.degree()) + ")");
    core::qpoly n = loop.num, d = loop.den;
    loop.origin_poles = d.strip_zero_roots() - n.strip_zero_roots();
    return loop;
}

void on_axis(const core::qpoly& p, core::qpoly& re, core::qpoly& im) {
    // (jω)^k = j^k ω^k: k = 0, 1, 2, 3 mod 4 give 1, j, −1, −j.
    std::vector<numeric> r(p.coeffs().size(), 0), i(p.coeffs().size(), 0);
    for (int k = 0; k <= p.degree(); ++k) {
        const numeric& c = p.coeffs()[k];
        switch (k % 4) {
        case 0:
            r[k] = c;
            break;
        case 1:
            i[k] = c;
            break;
        case 2:
            r[k] = -c;
            break;
        default:
            i[k] = -c;
            break;
        }
    }
    re = core::qpoly(std::move(r));
    im = core::qpoly(std::move(i));
}

axis_split split_on_axis(const core::qpoly& num, const core::qpoly& den) {
    core::qpoly a, b, c, d;
    on_axis(num, a, b); // N(jω) = a + jb
    on_axis(den, c, d); // D(jω) = c + jd
    axis_split s;
    s.R = a * c + b * d; // (a + jb)(c − jd)
    s.I = b * c - a * d;
    s.M = c * c + d * d;
    s.A = a * a + b * b;
    return s;
}

core::qpoly in_square(const core::qpoly& even) {
    std::vector<numeric> c;
    for (int k = 0; k <= even.degree(); k += 2) c.push_back(even.coeff(k));
    return core::qpoly(std::move(c));
}

evaluator::evaluator(const open_loop& loop) : delay_(loop.delay_value) {
    for (int k = loop.num.degree(); k >= 0; --k) num_.push_back(loop.num.coeff(k).to_double());
    for (int k = loop.den.degree(); k >= 0; --k) den_.push_back(loop.den.coeff(k).to_double());
}

namespace {
std::complex<double> horner(const std::vector<double>& c, std::complex<double> z) {
    std::complex<double> v = 0;
    for (double a : c) v = v * z + a;
    return v;
}
} // namespace

std::complex<double> evaluator::operator()(double omega) const {
    std::complex<double> z(0, omega);
    std::complex<double> v = horner(num_, z) / horner(den_, z);
    if (delay_ != 0) v *= std::polar(1.0, -omega * delay_);
    return v;
}

void evaluator::evaluate(const double* omega, std::size_t n, std::complex<double>* out) const {
    // Horner on real and imaginary parts by hand: the complex operators of libstdc++ check
    // for infinities on every multiply, which is most of the time at 10^6 points.
    for (std::size_t i = 0; i < n; ++i) {
        double w = omega[i];
        double nr = 0, ni = 0, dr = 0, di = 0;
        for (double a : num_) {
            double t = -ni * w + a;
            ni = nr * w;
            nr = t;
        }
        for (double a : den_) {
            double t = -di * w + a;
            di = dr * w;
            dr = t;
        }
        double m = dr * dr + di * di;
        std::complex<double> v((nr * dr + ni * di) / m, (ni * dr - nr * di) / m);
        if (delay_ != 0) v *= std::polar(1.0, -w * delay_);
        out[i] = v;
    }
}

ex omega_symbol(core::context& ctx) {
    if (ctx.find("omega"))
        throw input_error("omega is the frequency variable here: name the parameter otherwise");
    return ctx.parameter("omega");
}

} // namespace sdomain::frequency
