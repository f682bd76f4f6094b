#include "locus/quadratic.h"

#include "core/qpoly.h"
#include "core/radicals.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sdomain::locus {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

// n = c^2 * d with d free of square factors below the trial bound.
void split_square(const numeric& n, numeric& c, numeric& d) {
    c = 1;
    d = n;
    for (long p = 2; p <= 100000; p += (p == 2 ? 1 : 2)) {
        numeric pp = numeric(p) * numeric(p);
        if (pp > d) break;
        while (GiNaC::mod(d, pp).is_zero()) {
            d = d / pp;
            c = c * numeric(p);
        }
    }
    numeric r = GiNaC::isqrt(d);
    if (r * r == d) {
        c = c * r;
        d = 1;
    }
}

numeric field_of(const quad& x, const quad& y) {
    if (x.b.is_zero()) return y.d;
    if (y.b.is_zero()) return x.d;
    if (x.d != y.d) throw std::logic_error("quad: values of two different quadratic fields mixed");
    return x.d;
}

bool is_square(const numeric& q, numeric& root) {
    if (q.is_negative()) return false;
    numeric n = q.numer(), d = q.denom();
    numeric rn = GiNaC::isqrt(n), rd = GiNaC::isqrt(d);
    if (rn * rn != n || rd * rd != d) return false;
    root = rn / rd;
    return true;
}

} // namespace

quad::quad(numeric a_, numeric b_, numeric d_)
    : a(std::move(a_)), b(std::move(b_)), d(std::move(d_)) {
    if (b.is_zero() || d == 1) {
        if (d == 1) a += b;
        b = 0;
        d = 1;
    }
    if (d.is_zero()) {
        b = 0;
        d = 1;
    }
}

quad quad::sqrt_of(const numeric& r) {
    if (!r.is_rational()) throw std::logic_error("quad::sqrt_of needs a rational");
    if (r.is_zero()) return quad();
    numeric v = GiNaC::abs(r);
    numeric n = v.numer() * v.denom(), den = v.denom();
    numeric c, d;
    split_square(n, c, d);
    if (r.is_negative()) d = -d;
    if (d == 1) return quad(c / den);
    return quad(0, c / den, d);
}

quad quad::conjugate() const {
    return quad(a, -b, d);
}

int quad::sign() const {
    if (!is_real()) throw std::logic_error("quad::sign of a complex number");
    int sa = a.is_zero() ? 0 : (a.is_positive() ? 1 : -1);
    int sb = b.is_zero() ? 0 : (b.is_positive() ? 1 : -1);
    if (sb == 0) return sa;
    if (sa == 0 || sa == sb) return sb;
    // opposite signs: compare a^2 with b^2*d (never equal: d is not a square)
    return a * a > b * b * d ? sa : sb;
}

ex quad::real_part() const {
    if (b.is_zero()) return a;
    if (d.is_positive()) return to_ex();
    return a;
}

ex quad::imag_part() const {
    if (b.is_zero() || d.is_positive()) return 0;
    return d == -1 ? ex(b) : b * GiNaC::sqrt(ex(-d));
}

ex quad::to_ex() const {
    if (b.is_zero()) return a;
    if (d.is_positive()) return a + b * GiNaC::sqrt(ex(d));
    if (d == -1) return a + b * GiNaC::I;
    return a + b * GiNaC::I * GiNaC::sqrt(ex(-d));
}

std::complex<double> quad::approx() const {
    double ad = a.to_double(), bd = b.to_double(), dd = d.to_double();
    if (b.is_zero()) return ad;
    if (dd > 0) return ad + bd * std::sqrt(dd);
    return {ad, bd * std::sqrt(-dd)};
}

quad operator+(const quad& x, const quad& y) {
    return quad(x.a + y.a, x.b + y.b, field_of(x, y));
}
quad operator-(const quad& x, const quad& y) {
    return quad(x.a - y.a, x.b - y.b, field_of(x, y));
}
quad operator-(const quad& x) {
    return quad(-x.a, -x.b, x.d);
}

quad operator*(const quad& x, const quad& y) {
    numeric d = field_of(x, y);
    return quad(x.a * y.a + x.b * y.b * d, x.a * y.b + x.b * y.a, d);
}

quad operator/(const quad& x, const quad& y) {
    if (y.is_zero()) throw std::domain_error("quad: division by zero");
    numeric n = y.norm();
    quad t = x * y.conjugate();
    return quad(t.a / n, t.b / n, t.d);
}

bool operator==(const quad& x, const quad& y) {
    return x.a == y.a && x.b == y.b && (x.b.is_zero() || x.d == y.d);
}

quad eval(const core::qpoly& p, const quad& x) {
    quad v;
    const auto& c = p.coeffs();
    for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + quad(*it);
    return v;
}

std::array<quad, 2> quadratic_roots(const core::qpoly& f) {
    if (f.degree() != 2) throw std::logic_error("quadratic_roots: degree is not 2");
    numeric c2 = f.coeff(2), c1 = f.coeff(1), c0 = f.coeff(0);
    quad sq = quad::sqrt_of(c1 * c1 - 4 * c2 * c0);
    quad mid(-c1 / (2 * c2)), half = sq * quad(1 / (2 * c2));
    return {mid + half, mid - half};
}

ex sqrt_ex(const quad& u) {
    if (u.is_rational()) return core::sqrt_simplified(u.a);
    numeric n = u.norm(), c;
    if (u.d.is_positive() && is_square(n, c)) {
        numeric x = (u.a + c) / 2, y = (u.a - c) / 2;
        if (!x.is_negative() && !y.is_negative()) {
            ex sx = core::sqrt_simplified(x), sy = core::sqrt_simplified(y);
            return u.b.is_positive() ? sx + sy : sx - sy;
        }
    }
    return GiNaC::sqrt(u.to_ex());
}

ex arg_degrees(const quad& w, double* value) {
    if (w.is_zero()) throw std::domain_error("arg_degrees of 0");
    if (w.is_real()) {
        int s = w.sign();
        if (value) *value = s > 0 ? 0.0 : 180.0;
        return s > 0 ? 0 : 180;
    }
    // w = x + I*y with x = a, y = b*sqrt(-d)
    int sy = w.b.is_positive() ? 1 : -1;
    if (w.a.is_zero()) {
        if (value) *value = 90.0 * sy;
        return 90 * sy;
    }
    numeric ratio = w.b / w.a; // t = y/x = ratio*sqrt(-d)
    numeric t2 = ratio * ratio * (-w.d);
    int st = ratio.is_positive() ? 1 : -1;
    ex base;
    double base_value;
    if (t2 == 1)
        base = 45 * st;
    else if (t2 == 3)
        base = 60 * st;
    else if (t2 == numeric(1, 3))
        base = 30 * st;
    if (!base.is_zero()) {
        base_value = ex_to<numeric>(base).to_double();
    } else {
        ex t = GiNaC::abs(ratio) * GiNaC::sqrt(ex(-w.d)); // atan is odd: keep its argument positive
        base = st * 180 * GiNaC::atan(t) / GiNaC::Pi;
        base_value = std::atan(ratio.to_double() * std::sqrt(-w.d.to_double())) * 180.0 / M_PI;
    }
    ex shift = 0;
    if (w.a.is_negative()) shift = sy > 0 ? 180 : -180;
    if (value) *value = base_value + ex_to<numeric>(shift).to_double();
    return base + shift;
}

namespace {

// One term c*sqrt(r)^(+-1) of an expanded constant: c complex rational, r rational > 0.
bool radical_term(const ex& t, numeric& coeff, numeric& radicand) {
    auto half_power = [&](const ex& p, numeric& r) {
        if (!is_a<GiNaC::power>(p) || !is_a<numeric>(p.op(0)) || !is_a<numeric>(p.op(1)))
            return false;
        numeric base = ex_to<numeric>(p.op(0)), e = ex_to<numeric>(p.op(1));
        if (!base.is_rational() || !base.is_positive()) return false;
        if (e == numeric(1, 2))
            r = base;
        else if (e == numeric(-1, 2))
            r = 1 / base;
        else
            return false;
        return true;
    };
    if (half_power(t, radicand)) {
        coeff = 1;
        return true;
    }
    if (!is_a<GiNaC::mul>(t) || t.nops() != 2) return false;
    for (int k = 0; k < 2; ++k) {
        const ex &c = t.op(k), &p = t.op(1 - k);
        if (is_a<numeric>(c) && half_power(p, radicand)) {
            coeff = ex_to<numeric>(c);
            return coeff.real().is_rational() && coeff.imag().is_rational();
        }
    }
    return false;
}

} // namespace

bool to_quad(const ex& e0, quad& out) {
    ex e = GiNaC::expand(e0);
    std::vector<ex> terms;
    if (is_a<GiNaC::add>(e))
        for (const auto& t : e) terms.push_back(t);
    else
        terms.push_back(e);
    numeric re = 0, im = 0, b = 0, d = 1;
    bool have_field = false;
    auto join = [&](const numeric& coef, const numeric& field) {
        if (have_field && field != d) return false;
        have_field = true;
        d = field;
        b += coef;
        return true;
    };
    for (const auto& t : terms) {
        if (is_a<numeric>(t)) {
            numeric n = ex_to<numeric>(t);
            if (!n.real().is_rational() || !n.imag().is_rational()) return false;
            re += n.real();
            im += n.imag();
            continue;
        }
        numeric c, r;
        if (!radical_term(t, c, r)) return false;
        quad s = quad::sqrt_of(r); // s.b * sqrt(s.d), or rational
        if (s.is_rational()) {
            re += (c * s.a).real();
            im += (c * s.a).imag();
            continue;
        }
        if (!c.imag().is_zero() && !c.real().is_zero()) return false;
        if (c.imag().is_zero()) {
            if (!join(c.real() * s.b, s.d)) return false;
        } else if (!join(c.imag() * s.b, -s.d)) {
            return false;
        }
    }
    if (!im.is_zero()) {
        if (!join(im, -1)) return false;
    }
    out = quad(re, b, d);
    return true;
}

} // namespace sdomain::locus
