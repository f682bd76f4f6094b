#include "frequency/phase.h"

#include "frequency/numbers.h"

#include "core/context.h"
#include "core/descartes.h"
#include "core/roots.h"
#include "stability/isolation.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace sdomain::frequency {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// The terms of one polynomial's roots (zeros of the numerator or poles of the denominator).
class term_builder {
public:
    term_builder(const ex& omega, bool zero, std::vector<phase_term>& out)
        : w_(omega), zero_(zero), out_(out) {}

    // The roots of p: those at the origin and the rational ones peeled off first (isolated
    // by Descartes' rule, each confirmed exactly), the rest from core::find_roots, which
    // factors over Q (the costly step, now on what is left).
    void add_polynomial(const core::qpoly& p, const core::context& ctx) {
        if (p.degree() < 1) return;
        core::qpoly q = p;
        int z = q.strip_zero_roots();
        if (z > 0) add_real(exact_root(0, z), z);
        for (const numeric& r : rational_roots(q)) {
            core::qpoly lin({-r, numeric(1)}), quot, rest;
            int m = 0;
            for (;;) {
                core::divmod(q, lin, quot, rest);
                if (!rest.is_zero()) break;
                q = quot;
                ++m;
            }
            if (m > 0) add_real(exact_root(r, m), m);
        }
        if (q.degree() < 1) return;
        core::root_set rs = core::find_roots(q.to_poly(), ctx);
        for (size_t f = 0; f < rs.factors.size(); ++f) add_factor(rs, static_cast<int>(f), ctx);
    }

private:
    ex w_;
    bool zero_;

    static core::root exact_root(const numeric& r, int m) {
        core::root out;
        out.value = r;
        out.multiplicity = m;
        out.exact = true;
        out.has_approx = true;
        out.approx = {r.to_double(), 0};
        return out;
    }

    // The rational roots of q (q(0) != 0): each real root isolated, its continued-fraction
    // convergents tried exactly.
    static std::vector<numeric> rational_roots(const core::qpoly& q) {
        std::vector<numeric> out;
        core::qpoly sq = core::squarefree_fast(q);
        std::vector<numeric> ic = stability::primitive_integer(sq);
        for (int side : {1, -1}) {
            core::qpoly f = side > 0 ? sq : sq.mirrored();
            for (core::real_root u : core::descartes_positive_roots(f)) {
                if (u.is_rational()) {
                    out.push_back(side * u.lo);
                    continue;
                }
                stability::refine_root(u, numeric(1, 1L << 50) * (1 + GiNaC::abs(u.hi)));
                if (u.is_rational()) {
                    out.push_back(side * u.lo);
                    continue;
                }
                if (auto r = convergent_root(f, u)) out.push_back(side * *r);
            }
        }
        return out;
    }

    // A convergent h/k of the root's value that is a root of f inside its interval.
    static std::optional<numeric> convergent_root(const core::qpoly& f, const core::real_root& u) {
        double x = 0.5 * (u.lo.to_double() + u.hi.to_double());
        long h0 = 1, h1 = 0, k0 = 0, k1 = 1;
        double y = x;
        for (int it = 0; it < 30; ++it) {
            double a = std::floor(y);
            if (std::abs(a) > 1e12) break;
            long ai = static_cast<long>(a);
            long h = ai * h0 + h1, k = ai * k0 + k1;
            h1 = h0;
            h0 = h;
            k1 = k0;
            k0 = k;
            if (k > 1000000000L) break;
            numeric c(h, k);
            if (c >= u.lo && c <= u.hi && f.sign_at(c) == 0) return c;
            double frac = y - a;
            if (frac < 1e-15) break;
            y = 1 / frac;
        }
        return std::nullopt;
    }
    std::vector<phase_term>& out_;

    ex sign() const { return zero_ ? ex(1) : ex(-1); }

    void push(phase_term t, const ex& unit_contribution) {
        t.zero = zero_;
        t.contribution = sign() * t.multiplicity * unit_contribution;
        out_.push_back(std::move(t));
    }

    void add_factor(const core::root_set& rs, int f, const core::context& ctx) {
        const core::poly_factor& pf = rs.factors[f];
        std::vector<const core::root*> roots;
        for (const core::root& r : rs.roots)
            if (r.factor == f) roots.push_back(&r);
        core::qpoly q = core::qpoly::from_expr(pf.expr, ctx.s());
        if (pf.degree == 2 && !roots.empty() && is_pair(*roots[0]))
            return add_rational_pair(q, pf.multiplicity, *roots[0]);
        int axis = even(q) ? core::count_negative_roots(in_square(q)) : 0;
        // an even factor's roots on the axis are its roots with the smallest |Re s|: the
        // exact count of negative roots u = s² decides how many there are
        std::vector<const core::root*> upper;
        for (const core::root* r : roots)
            if (is_pair(*r) && value_of(*r).imag() > 0) upper.push_back(r);
        std::sort(upper.begin(), upper.end(), [](const core::root* x, const core::root* y) {
            return std::abs(value_of(*x).real()) < std::abs(value_of(*y).real());
        });
        for (const core::root* r : roots) {
            if (!is_pair(*r)) {
                add_real(*r, pf.multiplicity);
                continue;
            }
            if (value_of(*r).imag() < 0) continue; // the pair is added once, from its upper root
            bool on_axis =
                std::find(upper.begin(), upper.begin() + std::min<size_t>(axis, upper.size()), r) !=
                upper.begin() + std::min<size_t>(axis, upper.size());
            add_pair(*r, pf.multiplicity, on_axis);
        }
    }

    static bool even(const core::qpoly& q) {
        for (int k = 1; k <= q.degree(); k += 2)
            if (!q.coeff(k).is_zero()) return false;
        return true;
    }

    static std::complex<double> value_of(const core::root& r) {
        if (r.has_approx) return r.approx;
        ex v = GiNaC::evalf(r.value);
        if (!GiNaC::is_a<numeric>(v)) return {std::nan(""), 0};
        numeric n = GiNaC::ex_to<numeric>(v);
        return {n.real().to_double(), n.imag().to_double()};
    }

    static bool is_pair(const core::root& r) {
        std::complex<double> z = value_of(r);
        return std::abs(z.imag()) > 1e-12 * std::max(1.0, std::abs(z));
    }

    // An irreducible quadratic over Q with complex roots: s² + a s + b from its coefficients.
    void add_rational_pair(const core::qpoly& q, int multiplicity, const core::root& r) {
        std::complex<double> z = value_of(r);
        phase_term t;
        t.multiplicity = multiplicity;
        t.approx = z.imag() > 0 ? z : std::conj(z);
        t.root = z.imag() > 0 ? r.value : r.value.conjugate();
        t.a = q.coeff(1) / q.coeff(2);
        t.b = q.coeff(0) / q.coeff(2);
        finish_pair(t, t.a.is_zero());
    }

    // A pair of a higher factor: exact coefficients when the root is exact, else numeric.
    void add_pair(const core::root& r, int multiplicity, bool on_axis) {
        std::complex<double> z = value_of(r);
        phase_term t;
        t.multiplicity = r.multiplicity > 0 ? r.multiplicity : multiplicity;
        t.exact = r.exact;
        t.approx = on_axis ? std::complex<double>(0, z.imag()) : z;
        t.root = r.value;
        t.a = on_axis ? ex(0) : ex(numeric(-2 * z.real()));
        t.b = numeric(std::norm(t.approx));
        if (r.exact) {
            ex a = GiNaC::expand(-(r.value + r.value.conjugate()));
            ex b = GiNaC::expand(r.value * r.value.conjugate());
            if (!a.has(GiNaC::conjugate_function(GiNaC::wild())) &&
                GiNaC::is_a<numeric>(GiNaC::evalf(a)) &&
                !b.has(GiNaC::conjugate_function(GiNaC::wild()))) {
                t.a = on_axis ? ex(0) : a;
                t.b = b;
            } else {
                t.exact = false;
            }
        }
        finish_pair(t, on_axis);
    }

    void finish_pair(phase_term& t, bool on_axis) {
        double a = real_double(t.a);
        if (on_axis) {
            t.kind = phase_term::axis_pair;
            push(t, GiNaC::Pi * GiNaC::step(w_ - GiNaC::sqrt(t.b)));
            return;
        }
        t.kind = phase_term::complex_pair;
        ex turn = GiNaC::Pi / 2 + GiNaC::atan((w_ * w_ - t.b) / (GiNaC::abs(t.a) * w_));
        push(t, a > 0 ? turn : -turn);
    }

    void add_real(const core::root& r, int multiplicity) {
        std::complex<double> z = value_of(r);
        phase_term t;
        t.multiplicity = r.multiplicity > 0 ? r.multiplicity : multiplicity;
        t.exact = r.exact;
        t.approx = {z.real(), 0};
        t.root = r.exact ? r.value : ex(numeric(z.real()));
        if (r.value.is_zero()) {
            t.kind = phase_term::origin;
            push(t, GiNaC::Pi / 2);
            return;
        }
        t.kind = phase_term::real_root;
        if (z.real() < 0)
            push(t, GiNaC::atan(w_ / (-t.root)));
        else
            push(t, GiNaC::Pi - GiNaC::atan(w_ / t.root));
    }
};

} // namespace

double phase_term::at(double w) const {
    double sign = zero ? 1.0 : -1.0;
    double m = multiplicity;
    switch (kind) {
    case gain_sign:
        return real_double(contribution);
    case origin:
        return sign * m * pi / 2;
    case delay:
        return -w * approx.real();
    case real_root: {
        double r = approx.real();
        return sign * m * (r < 0 ? std::atan(w / -r) : pi - std::atan(w / r));
    }
    case complex_pair: {
        double a = std::abs(-2 * approx.real()), b = std::norm(approx);
        // the two-argument angle of b − ω² + j a ω (continuous: its imaginary part keeps
        // its sign for ω > 0)
        double turn = std::atan2(a * w, b - w * w);
        return sign * m * (approx.real() < 0 ? turn : -turn);
    }
    case axis_pair: {
        double w0 = std::abs(approx.imag());
        return sign * m * (w > w0 ? pi : w == w0 ? pi / 2 : 0.0);
    }
    }
    return 0;
}

double phase_function::at(double w) const {
    double v = 0;
    for (const phase_term& t : terms) v += t.at(w);
    return v;
}

double phase_function::degrees(double w) const {
    return at(w) * 180 / pi;
}

phase_function continuous_phase(const open_loop& loop, const ex& omega, const core::context& ctx) {
    phase_function ph;
    term_builder(omega, true, ph.terms).add_polynomial(loop.num, ctx);
    term_builder(omega, false, ph.terms).add_polynomial(loop.den, ctx);
    // the gain's sign: k = lc(N)/lc(D); the phase of the factors at ω → 0+ other than those
    // at the origin, plus arg k, reduced to (−π, π]
    double low_other = 0;
    int origin = 0;
    for (const phase_term& t : ph.terms) {
        if (t.kind == phase_term::origin)
            origin += (t.zero ? 1 : -1) * t.multiplicity;
        else
            low_other += t.at(0);
        ph.exact = ph.exact && t.exact;
    }
    bool negative = loop.num.leading() * loop.den.leading() < 0;
    double total = low_other + (negative ? pi : 0);
    // bring total into [−π, π) by a multiple of 2π: a negative gain is −180° (the
    // textbook's −180° + atan(ωT) for 1/(Ts − 1))
    double q = (pi - total) / (2 * pi);
    long n = std::lround(q);
    long turns = std::abs(q - n) < 1e-9 ? n - 1 : static_cast<long>(std::ceil(q)) - 1;
    ex offset = (negative ? ex(GiNaC::Pi) : ex(0)) + 2 * GiNaC::Pi * numeric(turns);
    if (!offset.is_zero()) {
        phase_term g;
        g.kind = phase_term::gain_sign;
        g.contribution = offset;
        ph.terms.insert(ph.terms.begin(), g);
    }
    if (loop.delay_value != 0) {
        phase_term d;
        d.kind = phase_term::delay;
        d.approx = loop.delay_value;
        d.contribution = -loop.delay * omega;
        ph.terms.push_back(d);
    }
    ph.expr = 0;
    for (const phase_term& t : ph.terms) ph.expr += t.contribution;
    ph.low = total + 2 * pi * turns + origin * pi / 2;
    return ph;
}

} // namespace sdomain::frequency
