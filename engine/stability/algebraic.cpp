#include "stability/algebraic.h"

#include "stability/isolation.h"

#include "core/print.h"

#include <stdexcept>

namespace sdomain::stability {

using core::qpoly;
using GiNaC::ex;
using GiNaC::numeric;

namespace {
// The variable of the univariate factorisations below (never mixed with user symbols).
const GiNaC::symbol& x_sym() {
    static const GiNaC::symbol x("x");
    return x;
}

void fill_value(real_number& r) {
    bool ok = false;
    if (r.root.p.degree() <= 2) {
        r.exact = r.root.exact(&ok);
        r.has_exact = ok;
    }
    r.approx = approximate(r.root);
}
} // namespace

real_number rational_number(const numeric& q) {
    real_number r;
    r.root.p = qpoly({-q, numeric(1)});
    r.root.lo = r.root.hi = q;
    r.index = 0;
    r.exact = q;
    r.has_exact = true;
    r.approx = q.to_double();
    return r;
}

std::vector<qpoly> irreducible_factors(const qpoly& p) {
    std::vector<qpoly> out;
    if (p.degree() < 1) return out;
    if (p.degree() == 1) return {p.monic()};
    const ex& x = x_sym();
    ex f = GiNaC::factor(p.to_expr(x));
    auto take = [&](const ex& g) {
        ex b = g;
        if (GiNaC::is_a<GiNaC::power>(g)) b = g.op(0);
        if (!b.has(x)) return;
        qpoly q = qpoly::from_expr(b, x).monic();
        for (const auto& o : out)
            if (o == q) return;
        out.push_back(q);
    };
    if (GiNaC::is_a<GiNaC::mul>(f))
        for (const auto& g : f) take(g);
    else
        take(f);
    return out;
}

std::vector<real_number> real_roots_of_irreducible(const qpoly& p) {
    std::vector<real_number> out;
    qpoly m = p.monic();
    auto roots = isolate_roots(m);
    for (size_t i = 0; i < roots.size(); ++i) {
        real_number r;
        r.root = roots[i];
        r.root.p = m;
        if (m.degree() == 1) r.root.lo = r.root.hi = -m.coeff(0);
        r.index = static_cast<int>(i);
        fill_value(r);
        out.push_back(r);
    }
    return out;
}

int sign_at(const qpoly& f, real_number& x) {
    if (f.is_zero()) return 0;
    if (x.root.lo == x.root.hi) return f.sign_at(x.root.lo);
    // f(alpha) = 0 iff the irreducible p divides f.
    if (core::rem(f, x.root.p).is_zero()) return 0;
    // f(alpha) != 0. Cheap proof of its sign: with m the midpoint and r the half-width,
    // f(m + t) = sum d_k t^k keeps the sign of d_0 on |t| <= r when |d_0| > sum |d_k| r^k.
    for (int attempt = 0; attempt < 60; ++attempt) {
        numeric m = (x.root.lo + x.root.hi) / 2, r = (x.root.hi - x.root.lo) / 2;
        std::vector<numeric> d = f.coeffs(); // Taylor shift to m (repeated Horner)
        int n = static_cast<int>(d.size()) - 1;
        for (int i = 0; i < n; ++i)
            for (int k = n - 1; k >= i; --k) d[k] += m * d[k + 1];
        numeric tail = 0, rk = 1;
        for (int k = 1; k <= n; ++k) {
            rk *= r;
            tail += GiNaC::abs(d[k]) * rk;
        }
        if (GiNaC::abs(d[0]) > tail) return d[0].is_positive() ? 1 : -1;
        bisect(x.root);
        if (x.root.lo == x.root.hi) return f.sign_at(x.root.lo);
    }
    sturm_chain seq(f);
    while (seq.count(x.root.lo, x.root.hi) > 0) bisect(x.root);
    return f.sign_at((x.root.lo + x.root.hi) / 2);
}

int compare(real_number& a, real_number& b) {
    if (a.root.p == b.root.p) return a.index < b.index ? -1 : (a.index > b.index ? 1 : 0);
    // distinct irreducibles have no common root: separate the intervals
    while (true) {
        if (a.root.hi <= b.root.lo) return -1;
        if (b.root.hi <= a.root.lo) return 1;
        if (a.root.lo == a.root.hi && b.root.lo == b.root.hi) return a.root.lo < b.root.lo ? -1 : 1;
        bisect(a.root);
        bisect(b.root);
    }
}

numeric rational_between(real_number& a, real_number& b) {
    while (a.root.hi >= b.root.lo) {
        bisect(a.root);
        bisect(b.root);
        if (a.root.lo == a.root.hi && b.root.lo == b.root.hi && a.root.hi >= b.root.lo)
            throw std::logic_error("rational_between: not increasing");
    }
    return (a.root.hi + b.root.lo) / 2;
}

numeric rational_near(real_number x, const numeric& width) {
    refine_root(x.root, width);
    return (x.root.lo + x.root.hi) / 2;
}

namespace {
// An integer polynomial in `var`, descending powers.
std::string integer_poly(const qpoly& p, const ex& var, bool latex) {
    qpoly prim = p;
    numeric l = 1;
    for (const auto& c : prim.coeffs()) l = GiNaC::lcm(l, c.denom());
    prim = prim * l;
    std::string v = latex ? core::to_latex(var) : core::to_text(var), out;
    for (int k = prim.degree(); k >= 0; --k) {
        numeric c = prim.coeff(k);
        if (c.is_zero()) continue;
        bool neg = c.is_negative();
        numeric a = GiNaC::abs(c);
        std::string pw = k == 0   ? ""
                         : k == 1 ? v
                         : latex  ? core::power_latex(var, k)
                                  : core::power_text(var, k);
        std::string term = k == 0   ? core::to_text(a)
                           : a == 1 ? pw
                                    : core::to_text(a) + (latex ? " " : "*") + pw;
        if (out.empty())
            out = neg ? "-" + term : term;
        else
            out += (neg ? " - " : " + ") + term;
    }
    return out;
}
} // namespace

std::string root_text(const real_number& x, const ex& var) {
    if (x.has_exact) return core::to_text(x.exact);
    return "CRootOf(" + integer_poly(x.root.p, var, false) + ", " + std::to_string(x.index) + ")";
}

std::string root_latex(const real_number& x, const ex& var) {
    if (x.has_exact) return core::to_latex(x.exact);
    return "\\operatorname{CRootOf}\\left(" + integer_poly(x.root.p, var, true) + ", " +
           std::to_string(x.index) + "\\right)";
}

std::string polynomial_in(const qpoly& p, const ex& var) {
    return integer_poly(p, var, false);
}

qpoly number_field::reduce(const qpoly& a) const {
    if (a.degree() < f_.degree()) return a;
    return core::rem(a, f_);
}

qpoly number_field::mul(const qpoly& a, const qpoly& b) const {
    return reduce(a * b);
}

qpoly number_field::inverse(const qpoly& a) const {
    // Extended Euclid: s*a + t*f = gcd = const.
    qpoly r0 = f_, r1 = reduce(a);
    qpoly s0, s1({numeric(1)});
    if (r1.is_zero()) throw std::domain_error("number_field: inverse of zero");
    while (r1.degree() > 0) {
        qpoly q, r;
        core::divmod(r0, r1, q, r);
        qpoly s2 = s0 - q * s1;
        r0 = r1;
        r1 = r;
        s0 = s1;
        s1 = s2;
        if (r1.is_zero()) throw std::domain_error("number_field: modulus not irreducible");
    }
    return reduce(s1 * r1.coeff(0).inverse());
}

namespace {
void trim(field_poly& a) {
    while (!a.empty() && a.back().is_zero()) a.pop_back();
}

// a mod b over the field (b != 0, trimmed).
field_poly field_rem(const number_field& k, field_poly a, const field_poly& b) {
    trim(a);
    int db = static_cast<int>(b.size()) - 1;
    qpoly inv = k.inverse(b.back());
    while (static_cast<int>(a.size()) - 1 >= db && !a.empty()) {
        int shift = static_cast<int>(a.size()) - 1 - db;
        qpoly f = k.mul(a.back(), inv);
        for (int i = 0; i <= db; ++i) a[shift + i] = k.reduce(a[shift + i] - k.mul(f, b[i]));
        trim(a);
    }
    return a;
}
} // namespace

field_poly field_gcd(const number_field& k, field_poly a, field_poly b) {
    trim(a);
    trim(b);
    while (!b.empty()) {
        field_poly r = field_rem(k, a, b);
        a = std::move(b);
        b = std::move(r);
    }
    if (a.empty()) return a;
    qpoly inv = k.inverse(a.back());
    for (auto& c : a) c = k.mul(c, inv);
    return a;
}

} // namespace sdomain::stability
