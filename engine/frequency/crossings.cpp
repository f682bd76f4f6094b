#include "frequency/crossings.h"

#include "core/descartes.h"
#include "core/errors.h"
#include "core/print.h"
#include "core/radicals.h"
#include "stability/isolation.h"

#include <cln/float.h>
#include <cln/integer.h>
#include <cln/lfloat.h>
#include <cln/rational.h>
#include <cln/real.h>

#include <cmath>
#include <sstream>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

numeric ten_to(int n) {
    return numeric(10).power(numeric(n));
}

numeric floor_of(const numeric& q) {
    return numeric(cln::floor1(cln::the<cln::cl_RA>(q.to_cl_N())));
}

// The value of a rational to 30 significant digits, by integer arithmetic.
std::string digits_of(const numeric& q, int digits = 30) {
    if (q.is_zero()) return "0";
    numeric a = GiNaC::abs(q);
    int e = static_cast<int>(std::floor(std::log10(a.to_double())));
    numeric scaled = a * ten_to(digits - 1 - e);
    numeric n = floor_of(scaled + numeric(1, 2));
    std::ostringstream os;
    os << n;
    std::string s = os.str();
    if (static_cast<int>(s.size()) > digits) { // rounding carried into a new digit
        ++e;
        s.pop_back();
    }
    // place the decimal point
    std::string out;
    if (e >= 0 && e < digits) {
        out = s.substr(0, e + 1);
        std::string frac = s.substr(e + 1);
        while (!frac.empty() && frac.back() == '0') frac.pop_back();
        if (!frac.empty()) out += "." + frac;
    } else if (e < 0 && e > -8) {
        out = "0." + std::string(-e - 1, '0') + s;
        while (out.back() == '0') out.pop_back();
    } else {
        std::string frac = s.substr(1);
        while (!frac.empty() && frac.back() == '0') frac.pop_back();
        out = s.substr(0, 1) + (frac.empty() ? "" : "." + frac) + "e" + std::to_string(e);
    }
    return (q.is_negative() ? "-" : "") + out;
}

// x in Q(√d): a + b√d.
struct quadratic_number {
    numeric a, b;
};

quadratic_number mul(const quadratic_number& x, const quadratic_number& y, const numeric& d) {
    return {x.a * y.a + x.b * y.b * d, x.a * y.b + x.b * y.a};
}

quadratic_number eval_at(const core::qpoly& p, const quadratic_number& u, const numeric& d) {
    quadratic_number v{0, 0};
    for (int k = p.degree(); k >= 0; --k) {
        v = mul(v, u, d);
        v.a += p.coeff(k);
    }
    return v;
}

// The root u of the quadratic u.p as a + b√d.
quadratic_number as_quadratic(const core::real_root& u, numeric& d) {
    numeric a = u.p.coeff(2), b = u.p.coeff(1), c = u.p.coeff(0);
    d = b * b - 4 * a * c;
    numeric centre = -b / (2 * a), half = 1 / (2 * a);
    core::real_root copy = u;
    // the larger root is centre + |half|√d
    bool larger = core::compare(copy, centre) > 0;
    numeric coefficient = GiNaC::abs(half) * (larger ? 1 : -1);
    return {centre, coefficient};
}

ex quadratic_expr(const quadratic_number& x, const numeric& d) {
    return x.a + x.b * core::sqrt_simplified(d);
}

numeric midpoint(const core::real_root& u) {
    return (u.lo + u.hi) / 2;
}

// The root refined so that its interval is narrower than 10^-digits (relative): Newton's
// method in long floats from the double approximation, the result made rigorous by the
// exact signs at its two ends (bisection when they do not bracket the root).
core::real_root refined(core::real_root u, int digits = 40) {
    if (u.is_rational()) return u;
    double a = u.lo.to_double(), b = u.hi.to_double();
    // relative to max(1, |hi|), exactly (a huge root's magnitude is no long: 2.1e34 was)
    numeric magnitude = GiNaC::abs(u.hi);
    numeric width = (magnitude < 1 ? numeric(1) : magnitude) / ten_to(digits);
    if (u.hi - u.lo <= width) return u; // refined already
    // a double start: bisection on the isolating interval in double arithmetic
    auto pd = [&](double x) { return u.p.eval_double(x); };
    double fa = pd(a);
    for (int it = 0; it < 80 && b - a > 1e-17 * std::max(1.0, std::abs(a)); ++it) {
        double mid = 0.5 * (a + b), fm = pd(mid);
        if ((fm > 0) == (fa > 0)) {
            a = mid;
            fa = fm;
        } else {
            b = mid;
        }
    }
    double start = 0.5 * (a + b);
    cln::float_format_t fmt = cln::float_format(digits + 10);
    std::vector<cln::cl_F> c;
    for (const numeric& a : u.p.coeffs())
        c.push_back(cln::cl_float(cln::the<cln::cl_RA>(a.to_cl_N()), fmt));
    cln::cl_F x = cln::cl_float(start, fmt);
    for (int it = 0; it < 8; ++it) {
        cln::cl_F v = cln::cl_float(0, fmt), d = cln::cl_float(0, fmt);
        for (size_t k = c.size(); k-- > 0;) {
            d = d * x + v;
            v = v * x + c[k];
        }
        if (cln::zerop(d)) break;
        x = x - v / d;
    }
    numeric mid(cln::rational(x));
    numeric lo = mid - width / 4, hi = mid + width / 4;
    if (lo > u.lo && hi < u.hi) {
        std::vector<numeric> ic = stability::primitive_integer(u.p);
        int slo = stability::integer_sign_at(ic, lo), shi = stability::integer_sign_at(ic, hi);
        if (slo != 0 && shi != 0 && slo != shi) {
            u.lo = lo;
            u.hi = hi;
            return u;
        }
    }
    u.refine(width);
    return u;
}

} // namespace

numeric rational_of_decimal(const std::string& digits) {
    // "d.ddd" or "d.ddde-12" → rational
    std::string s = digits;
    int exp10 = 0;
    if (auto e = s.find('e'); e != std::string::npos) {
        exp10 = std::stoi(s.substr(e + 1));
        s = s.substr(0, e);
    }
    bool neg = !s.empty() && s[0] == '-';
    if (neg) s = s.substr(1);
    std::string intpart = s, frac;
    if (auto dot = s.find('.'); dot != std::string::npos) {
        intpart = s.substr(0, dot);
        frac = s.substr(dot + 1);
    }
    numeric n(0);
    for (char c : intpart + frac) n = n * 10 + (c - '0');
    numeric scale = numeric(10).power(numeric(static_cast<int>(frac.size()) - exp10));
    n = n / scale;
    return neg ? -n : n;
}

ex shown_number(const ex& e) {
    if (!GiNaC::is_a<numeric>(e) || GiNaC::ex_to<numeric>(e).is_rational()) return e;
    const numeric& z = GiNaC::ex_to<numeric>(e);
    auto rounded = [](const numeric& x) -> ex {
        if (x.is_rational()) return x;
        return numeric(core::format_significant(x.to_double(), 10).c_str());
    };
    if (z.is_real()) return rounded(z);
    return rounded(z.real()) + GiNaC::I * rounded(z.imag());
}

ex algebraic_value::shown() const {
    return has_exact ? exact : shown_number(numeric(value));
}

ex algebraic_value::best() const {
    if (has_exact) return exact;
    return numeric(core::format_significant(value, 15).c_str());
}

algebraic_value frequency_from_square(core::real_root u) {
    algebraic_value w;
    if (!u.is_rational() && u.p.degree() == 1) u.lo = u.hi = -u.p.coeff(0) / u.p.coeff(1);
    bool ok = false;
    ex ue = u.exact(&ok);
    if (ok) {
        w.has_exact = true;
        bool rational = GiNaC::is_a<numeric>(ue) && GiNaC::ex_to<numeric>(ue).is_rational();
        w.exact = rational ? core::sqrt_simplified(GiNaC::ex_to<numeric>(ue)) : GiNaC::sqrt(ue);
    }
    core::real_root r = refined(u, 45);
    numeric m = midpoint(r);
    // √m to 30 digits: √m = √(m·10^80)/10^40 with the integer square root
    numeric big = floor_of(m * ten_to(80));
    cln::cl_I root = cln::isqrt(cln::the<cln::cl_I>(big.to_cl_N()));
    numeric sq = numeric(cln::cl_I(root)) / ten_to(40);
    w.digits = digits_of(sq);
    w.value = sq.to_double();
    // ω is a root of p(ω²)
    std::vector<numeric> c(2 * u.p.degree() + 1, 0);
    for (int k = 0; k <= u.p.degree(); ++k) c[2 * k] = u.p.coeff(k);
    w.polynomial = core::qpoly(std::move(c));
    w.variable = "omega";
    return w;
}

algebraic_value value_at_square(const core::qpoly& p, const core::qpoly& q, core::real_root u) {
    algebraic_value v;
    if (!u.is_rational() && u.p.degree() == 1) u.lo = u.hi = -u.p.coeff(0) / u.p.coeff(1);
    if (!u.is_rational() && u.p.degree() == 2) {
        // a reducible quadratic (a square discriminant) has rational roots: in Q(√d) with d
        // a square the norm of a non-zero number can vanish
        numeric d;
        quadratic_number uq = as_quadratic(u, d);
        ex root = core::sqrt_simplified(d);
        if (GiNaC::is_a<numeric>(root) && GiNaC::ex_to<numeric>(root).is_rational())
            u.lo = u.hi = uq.a + uq.b * GiNaC::ex_to<numeric>(root);
    }
    if (u.is_rational()) {
        numeric x = p.eval(u.lo) / q.eval(u.lo);
        v.has_exact = true;
        v.exact = x;
        v.value = x.to_double();
        v.digits = digits_of(x);
        return v;
    }
    if (u.p.degree() == 2) {
        numeric d;
        quadratic_number uq = as_quadratic(u, d);
        quadratic_number P = eval_at(p, uq, d), Q = eval_at(q, uq, d);
        // P/Q = P·Q̄/(Q·Q̄) with Q̄ = a − b√d
        numeric norm = Q.a * Q.a - Q.b * Q.b * d;
        quadratic_number x = mul(P, {Q.a, -Q.b}, d);
        x.a = x.a / norm;
        x.b = x.b / norm;
        v.has_exact = true;
        v.exact = quadratic_expr(x, d);
    }
    // p/q at the midpoint in 60-digit floats (an exact rational evaluation at a 45-digit
    // point costs ten times as much and gives no more of the 30 digits shown)
    core::real_root r = refined(u, 45);
    cln::float_format_t fmt = cln::float_format(60);
    cln::cl_F m = cln::cl_float(cln::the<cln::cl_RA>(midpoint(r).to_cl_N()), fmt);
    auto eval = [&](const core::qpoly& f) {
        cln::cl_F v = cln::cl_float(0, fmt);
        for (int k = f.degree(); k >= 0; --k)
            v = v * m + cln::cl_float(cln::the<cln::cl_RA>(f.coeff(k).to_cl_N()), fmt);
        return v;
    };
    numeric x(cln::rational(eval(p) / eval(q)));
    v.value = x.to_double();
    v.digits = digits_of(x);
    v.variable = "x";
    return v;
}

std::vector<axis_crossing> real_axis_crossings(const axis_split& split) {
    if (split.I.is_zero())
        throw unsupported_error("L(jw) is real for every w (no isolated real-axis crossings)");
    core::qpoly odd = split.I;
    odd.strip_zero_roots(); // I = ω^k · J(ω), k odd: J even
    core::qpoly J = in_square(odd);
    core::qpoly Rt = in_square(split.R), Mt = in_square(split.M), At = in_square(split.A);
    std::vector<axis_crossing> out;
    sign_near near_I(split.I);
    // ω = 0: L0(0) finite and non-zero
    if (!Mt.coeff(0).is_zero() && !Rt.coeff(0).is_zero()) {
        axis_crossing c;
        c.u = {core::qpoly({numeric(0), numeric(1)}), 0, 0};
        c.omega.has_exact = true;
        c.omega.exact = 0;
        c.omega.digits = "0";
        c.value = value_at_square(Rt, Mt, c.u);
        c.direction = (near_I.beside(c.u, +1) - near_I.beside(c.u, -1)) / 2;
        out.push_back(c);
    }
    // ω > 0: roots of J that are not poles (M = 0) or zeros (A = 0) on the axis
    core::qpoly Js = core::squarefree_fast(J);
    core::qpoly roots_of = Js;
    if (!core::coprime_fast(Js, Mt * At)) {
        core::qpoly g = core::gcd(Js, Mt * At);
        if (g.degree() > 0) roots_of = core::quo(Js, g);
    }
    // J square-free and no root of J left out: an isolating interval of a root u holds no
    // other root of J, so I changes sign across √u as J does from lo to hi
    bool simple = J == Js && roots_of == Js;
    std::vector<numeric> Jint = stability::primitive_integer(J);
    for (core::real_root& u : positive_roots(roots_of)) {
        axis_crossing c;
        c.u = refined(u, 45); // once, for ω and the value
        c.omega = frequency_from_square(c.u);
        c.value = value_at_square(Rt, Mt, c.u);
        if (simple && !c.u.is_rational())
            c.direction = (stability::integer_sign_at(Jint, c.u.hi) -
                           stability::integer_sign_at(Jint, c.u.lo)) /
                          2;
        else
            c.direction = (near_I.beside(c.u, +1) - near_I.beside(c.u, -1)) / 2;
        out.push_back(c);
    }
    return out;
}

sign_near::sign_near(const core::qpoly& p) {
    // p(ω) for ω > 0 has the sign of p̃(u) with p = ω^k p̃(ω²)
    if (p.is_zero()) return;
    core::qpoly q = p;
    int k = q.strip_zero_roots();
    odd_ = k % 2 == 1;
    pt_ = in_square(q);
}

int sign_near::beside(const core::real_root& u0, int side) const {
    if (pt_.is_zero()) return 0;
    if (!ready_) {
        sqf_ = core::squarefree_part(pt_);
        chain_ = core::sturm_sequence(sqf_);
        ready_ = true;
    }
    bool at_origin = u0.is_rational() && u0.lo.is_zero();
    if (side < 0 && at_origin) { // ω just below 0: p(−ω) = ±p(ω)
        int above = beside(u0, +1);
        return odd_ ? -above : above;
    }
    bool root_at = false;
    if (u0.is_rational()) {
        root_at = pt_.sign_at(u0.lo) == 0;
    } else {
        core::qpoly g = core::gcd(sqf_, u0.p);
        root_at =
            g.degree() > 0 && core::count_real_roots(core::sturm_sequence(g), u0.lo, u0.hi) > 0;
    }
    // a punctured neighbourhood (a, b] of u0 free of p̃'s roots but u0 itself: u0 ± δ for
    // a rational u0, else its isolating interval, shrunk until it is
    core::real_root r = u0;
    numeric delta = 1;
    for (int guard = 0; guard < 4000; ++guard) {
        numeric a = r.is_rational() ? r.lo - delta : r.lo,
                b = r.is_rational() ? r.hi + delta : r.hi;
        if (at_origin) a = 0; // only ω > 0 matters there
        int n = core::count_real_roots(chain_, a, b) - (root_at && !at_origin ? 1 : 0);
        if (n == 0 && pt_.sign_at(b) != 0 && (at_origin || pt_.sign_at(a) != 0))
            return pt_.sign_at(side > 0 || at_origin ? b : a);
        if (r.is_rational())
            delta = delta / 2;
        else
            r.refine((r.hi - r.lo) / 2);
    }
    throw std::runtime_error("sign_near: no neighbourhood found");
}

std::vector<core::real_root> positive_roots(const core::qpoly& p) {
    if (p.degree() < 1) return {};
    core::qpoly q = p;
    q.strip_zero_roots();
    return core::descartes_positive_roots(core::squarefree_fast(q));
}

int sign_beside(const core::qpoly& p, const core::real_root& u, int side) {
    return sign_near(p).beside(u, side);
}

} // namespace sdomain::frequency
