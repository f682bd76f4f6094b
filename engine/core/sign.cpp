#include "core/sign.h"

#include "core/context.h"
#include "core/deadline.h"
#include "core/digits.h"
#include "core/expr_util.h"
#include "core/qpoly.h"
#include "core/refusals.h"

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

// A sign as the set of values it allows.
enum : unsigned { NEG = 1, ZERO = 2, POS = 4, ALL = 7 };

sign from_mask(unsigned m) {
    switch (m) {
    case NEG: return sign::negative;
    case NEG | ZERO: return sign::nonpositive;
    case ZERO: return sign::zero;
    case ZERO | POS: return sign::nonnegative;
    case POS: return sign::positive;
    case NEG | POS: return sign::nonzero;
    default: return sign::unknown;
    }
}

unsigned mul_masks(unsigned a, unsigned b) {
    unsigned r = 0;
    for (unsigned x : {NEG, ZERO, POS})
        for (unsigned y : {NEG, ZERO, POS}) {
            if (!(a & x) || !(b & y)) continue;
            if (x == ZERO || y == ZERO) r |= ZERO;
            else r |= (x == y) ? POS : NEG;
        }
    return r;
}

unsigned add_masks(unsigned a, unsigned b) {
    unsigned r = 0;
    for (unsigned x : {NEG, ZERO, POS})
        for (unsigned y : {NEG, ZERO, POS}) {
            if (!(a & x) || !(b & y)) continue;
            if (x == ZERO) r |= y;
            else if (y == ZERO) r |= x;
            else if (x == y) r |= x;
            else r |= ALL;
        }
    return r;
}

unsigned numeric_mask(const numeric& n) {
    if (!n.is_real()) return ALL;
    return n.is_zero() ? ZERO : (n.is_positive() ? POS : NEG);
}

bool has_symbol(const ex& e) {
    if (is_a<GiNaC::symbol>(e)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_symbol(e.op(i))) return true;
    return false;
}

unsigned constant_mask(const ex& e) {
    // A real constant such as sqrt(2) - 1 or pi: evaluate with many digits.
    digits_guard digits(60);
    std::optional<numeric> v = numeric_value(e);
    if (!v) return ALL;
    numeric n = *v;
    if (!n.is_real()) {
        if (GiNaC::abs(n.imag()) > numeric(1, 1000000) * std::max(numeric(1), GiNaC::abs(n.real())))
            return ALL;
        n = n.real();
    }
    if (GiNaC::abs(n) > numeric("1e-40")) return n.is_positive() ? POS : NEG;
    if (GiNaC::normal(e).is_zero()) return ZERO;
    return ALL;
}

unsigned symbol_mask(const ex& e, const context& ctx) {
    bounds b = ctx.bounds_of(e);
    unsigned m = ALL;
    if (b.lower) {
        if (b.lower->is_positive() || (b.lower->is_zero() && b.lower_open)) m &= POS;
        else if (b.lower->is_zero()) m &= ZERO | POS;
    }
    if (b.upper) {
        if (b.upper->is_negative() || (b.upper->is_zero() && b.upper_open)) m &= NEG;
        else if (b.upper->is_zero()) m &= NEG | ZERO;
    }
    if (b.nonzero) m &= NEG | POS;
    return m ? m : ALL;
}

unsigned structural(const ex& e, const context& ctx);

// ---- interval arithmetic over the assumption bounds (sound: a range that contains every
// value the expression takes) -----------------------------------------------------------

// An end of an interval: a number or +-infinity, attained (closed) or not.
struct end {
    int inf = 0; // -1, 0, +1
    numeric v = 0;
    bool closed = false;
};

bool less(const end& a, const end& b) {
    if (a.inf != b.inf) return a.inf < b.inf;
    if (a.inf != 0) return false;
    return a.v < b.v;
}

bool same(const end& a, const end& b) { return a.inf == b.inf && (a.inf != 0 || a.v == b.v); }

struct range {
    end lo, hi;
};

end end_add(const end& a, const end& b) {
    end r;
    if (a.inf || b.inf) {
        r.inf = a.inf ? a.inf : b.inf; // +inf + -inf cannot occur for lo+lo or hi+hi
        return r;
    }
    r.v = a.v + b.v;
    r.closed = a.closed && b.closed;
    return r;
}

end end_mul(const end& a, const end& b) {
    end r;
    bool az = !a.inf && a.v.is_zero(), bz = !b.inf && b.v.is_zero();
    if (az || bz) {
        r.v = 0;
        r.closed = (az && a.closed) || (bz && b.closed) || (a.closed && b.closed);
        return r;
    }
    int sa = a.inf ? a.inf : (a.v.is_positive() ? 1 : -1);
    int sb = b.inf ? b.inf : (b.v.is_positive() ? 1 : -1);
    if (a.inf || b.inf) {
        r.inf = sa * sb;
        return r;
    }
    r.v = a.v * b.v;
    r.closed = a.closed && b.closed;
    return r;
}

range range_mul(const range& x, const range& y) {
    end c[4] = {end_mul(x.lo, y.lo), end_mul(x.lo, y.hi), end_mul(x.hi, y.lo), end_mul(x.hi, y.hi)};
    range r{c[0], c[0]};
    for (const auto& e : c) {
        if (less(e, r.lo)) r.lo = e;
        else if (same(e, r.lo)) r.lo.closed = r.lo.closed || e.closed;
        if (less(r.hi, e)) r.hi = e;
        else if (same(e, r.hi)) r.hi.closed = r.hi.closed || e.closed;
    }
    return r;
}

bool contains_zero(const range& x) {
    bool above = less(x.lo, end{0, 0, true}) || (same(x.lo, end{0, 0, true}) && x.lo.closed);
    bool below = less(end{0, 0, true}, x.hi) || (same(x.hi, end{0, 0, true}) && x.hi.closed);
    return above && below;
}

bool range_of(const ex& e, const context& ctx, range& out) {
    if (is_a<numeric>(e)) {
        const numeric& n = ex_to<numeric>(e);
        if (!n.is_real()) return false;
        out.lo = out.hi = end{0, n, true};
        return true;
    }
    if (is_a<GiNaC::symbol>(e)) {
        if (!ctx.is_parameter(e)) return false;
        bounds b = ctx.bounds_of(e);
        out.lo = b.lower ? end{0, *b.lower, !b.lower_open} : end{-1, 0, false};
        out.hi = b.upper ? end{0, *b.upper, !b.upper_open} : end{1, 0, false};
        return true;
    }
    if (is_a<GiNaC::add>(e)) {
        range acc{{0, 0, true}, {0, 0, true}};
        for (const auto& t : e) {
            range r;
            if (!range_of(t, ctx, r)) return false;
            acc.lo = end_add(acc.lo, r.lo);
            acc.hi = end_add(acc.hi, r.hi);
        }
        out = acc;
        return true;
    }
    if (is_a<GiNaC::mul>(e)) {
        range acc{{0, 1, true}, {0, 1, true}};
        for (const auto& f : e) {
            range r;
            if (!range_of(f, ctx, r)) return false;
            acc = range_mul(acc, r);
        }
        out = acc;
        return true;
    }
    if (is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_pos_integer()) {
        range b;
        if (!range_of(e.op(0), ctx, b)) return false;
        long n = ex_to<numeric>(e.op(1)).to_long();
        if (n > 64) return false;
        if (n % 2 == 0 && contains_zero(b)) {
            // x^n over a range through 0: [0, max(|lo|, |hi|)^n]
            end m = less(end_mul(b.lo, end{0, -1, true}), b.hi) ? b.hi : end_mul(b.lo, end{0, -1, true});
            range r{{0, 0, true}, m};
            range p = r;
            for (long k = 1; k < n; ++k) p = range_mul(p, r);
            p.lo = {0, 0, true};
            out = p;
            return true;
        }
        range p = b;
        for (long k = 1; k < n; ++k) p = range_mul(p, b);
        if (n % 2 == 0 && less(p.hi, p.lo)) std::swap(p.lo, p.hi);
        out = p;
        return true;
    }
    return false;
}

unsigned interval_mask(const ex& e, const context& ctx) {
    range r;
    if (!range_of(e, ctx, r)) return ALL;
    end zero{0, 0, true};
    unsigned m = 0;
    if (less(r.lo, zero)) m |= NEG;
    if (less(zero, r.hi)) m |= POS;
    if (contains_zero(r)) m |= ZERO;
    return m ? m : ALL;
}

// A rational strictly between two distinct real roots (refining them as needed).
numeric point_between(real_root& a, real_root& b) {
    while (a.hi >= b.lo) {
        a.refine((a.hi - a.lo) / 2);
        b.refine((b.hi - b.lo) / 2);
    }
    return (a.hi + b.lo) / 2;
}

// Signs a univariate polynomial takes on the allowed range of its variable.
unsigned poly_mask_on(const qpoly& q, const bounds& b) {
    const numeric* lo = b.lower ? &*b.lower : nullptr;
    const numeric* hi = b.upper ? &*b.upper : nullptr;
    auto roots = isolate_real_roots_in(q, lo, hi);
    unsigned m = 0;
    if (!roots.empty()) m |= ZERO;
    if ((lo && !b.lower_open && q.eval(*lo).is_zero()) || (hi && !b.upper_open && q.eval(*hi).is_zero()))
        m |= ZERO;
    std::vector<numeric> samples;
    if (roots.empty()) {
        samples.push_back(lo && hi ? (*lo + *hi) / 2 : lo ? *lo + 1 : hi ? *hi - 1 : numeric(0));
    } else {
        real_root& first = roots.front();
        if (lo) {
            while (first.lo <= *lo) first.refine((first.hi - first.lo) / 2);
            samples.push_back((*lo + first.lo) / 2);
        } else {
            samples.push_back(first.lo - 1);
        }
        for (size_t i = 0; i + 1 < roots.size(); ++i)
            samples.push_back(point_between(roots[i], roots[i + 1]));
        real_root& last = roots.back();
        if (hi) {
            while (last.hi >= *hi) last.refine((last.hi - last.lo) / 2);
            samples.push_back((last.hi + *hi) / 2);
        } else {
            samples.push_back(last.hi + 1);
        }
    }
    if (lo && hi && *lo == *hi) samples = {*lo};
    for (const auto& x : samples) {
        int sg = q.sign_at(x);
        m |= sg > 0 ? POS : (sg < 0 ? NEG : ZERO);
    }
    return m ? m : ALL;
}

// A rational function of one parameter with rational coefficients: decide exactly.
unsigned univariate_mask(const ex& e, const context& ctx) {
    auto params = ctx.parameters_in(e);
    if (params.size() != 1) return ALL;
    const ex& p = params[0];
    ex nd = GiNaC::numer_denom(GiNaC::normal(e));
    bounds b = ctx.bounds_of(p);
    unsigned result = POS;
    for (int part = 0; part < 2; ++part) {
        // a polynomial in p alone with rational coefficients (not pi*K + 1, not J*s)
        const ex& x = nd.op(part);
        if (!is_rational_polynomial(x)) return ALL;
        for (auto it = x.preorder_begin(); it != x.preorder_end(); ++it)
            if (is_a<GiNaC::symbol>(*it) && !it->is_equal(p)) return ALL;
        qpoly q = qpoly::from_expr(x, p);
        unsigned m = poly_mask_on(q, b);
        if (part == 1 && (m & ZERO)) return ALL; // a pole in the range
        result = mul_masks(result, m);
    }
    return result;
}

bool real_valued(const ex& e, const context& ctx) {
    if (is_a<GiNaC::symbol>(e)) return ctx.is_parameter(e) || e.is_equal(ctx.t());
    if (is_a<numeric>(e)) return ex_to<numeric>(e).is_real();
    if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e) ||
        (is_a<GiNaC::power>(e) && is_a<numeric>(e.op(1)) && ex_to<numeric>(e.op(1)).is_integer())) {
        for (size_t i = 0; i < e.nops(); ++i)
            if (!real_valued(e.op(i), ctx)) return false;
        return true;
    }
    return false;
}

unsigned structural(const ex& e, const context& ctx) {
    if (is_a<numeric>(e)) return numeric_mask(ex_to<numeric>(e));
    if (!has_symbol(e)) return constant_mask(e);
    if (is_a<GiNaC::symbol>(e)) return ctx.is_parameter(e) ? symbol_mask(e, ctx) : ALL;
    if (is_a<GiNaC::mul>(e)) {
        unsigned m = POS;
        for (const auto& f : e) m = mul_masks(m, structural(f, ctx));
        return m;
    }
    if (is_a<GiNaC::add>(e)) {
        unsigned m = ZERO;
        for (const auto& t : e) {
            m = add_masks(m, structural(t, ctx));
            if (m == ALL) break;
        }
        if (m != NEG && m != POS && m != ZERO) m &= interval_mask(e, ctx);
        return m ? m : ALL;
    }
    if (is_a<GiNaC::power>(e)) {
        const ex &b = e.op(0), &x = e.op(1);
        if (is_a<numeric>(x)) {
            numeric n = ex_to<numeric>(x);
            unsigned bm = structural(b, ctx);
            if (n.is_integer()) {
                if (n.is_even()) {
                    unsigned r = 0;
                    if (bm & (NEG | POS)) r |= POS;
                    if (bm & ZERO) r |= ZERO;
                    return r;
                }
                unsigned r = bm;
                return r;
            }
            // fractional powers of non-negative bases
            if ((bm & NEG) == 0) return bm;
            return ALL;
        }
        return ALL;
    }
    if (is_function(e, "exp")) return real_valued(e.op(0), ctx) ? POS : ALL;
    if (is_function(e, "abs")) {
        unsigned a = structural(e.op(0), ctx);
        return (a & ZERO) ? (a == ZERO ? ZERO : ZERO | POS) : POS;
    }
    return ALL;
}

unsigned from_assumptions(const ex& e, const context& ctx) {
    for (const auto& a : ctx.assumptions()) {
        ex q = GiNaC::normal(e / a.expr);
        if (!is_a<numeric>(q) || !ex_to<numeric>(q).is_real() || ex_to<numeric>(q).is_zero())
            continue;
        bool flip = ex_to<numeric>(q).is_negative();
        unsigned m = ALL;
        switch (a.rel) {
        case relation::gt: m = POS; break;
        case relation::ge: m = POS | ZERO; break;
        case relation::lt: m = NEG; break;
        case relation::le: m = NEG | ZERO; break;
        case relation::eq: m = ZERO; break;
        case relation::ne: m = NEG | POS; break;
        }
        if (flip) m = ((m & NEG) ? unsigned(POS) : 0u) | (m & ZERO) | ((m & POS) ? unsigned(NEG) : 0u);
        return m;
    }
    return ALL;
}

} // namespace

sign sign_of(const ex& e, const context& ctx) {
    unsigned m = structural(e, ctx);
    if (m == NEG || m == ZERO || m == POS) return from_mask(m);
    m &= from_assumptions(e, ctx);
    if (m == NEG || m == ZERO || m == POS) return from_mask(m);
    // Factor and try again: (zeta-1)*(zeta+1) is decided where zeta^2-1 is not.
    ex nd = GiNaC::numer_denom(GiNaC::normal(e));
    // (factor_or_self: only where factoring is cheap, and over Q only -- coefficients such
    // as pi stay unfactored; the decision below does not need the factors)
    ex f = factor_or_self(nd.op(0)) / factor_or_self(nd.op(1));
    if (f.is_equal(nd.op(0) / nd.op(1))) f = e;
    if (!f.is_equal(e)) m &= structural(f, ctx);
    if (m == NEG || m == ZERO || m == POS) return from_mask(m);
    m &= univariate_mask(e, ctx);
    return from_mask(m ? m : ALL);
}

bool known_positive(const ex& e, const context& ctx) { return sign_of(e, ctx) == sign::positive; }
bool known_negative(const ex& e, const context& ctx) { return sign_of(e, ctx) == sign::negative; }
bool known_nonzero(const ex& e, const context& ctx) {
    sign s = sign_of(e, ctx);
    return s == sign::positive || s == sign::negative || s == sign::nonzero;
}
bool known_zero(const ex& e, const context& ctx) { return sign_of(e, ctx) == sign::zero; }

const char* to_string(sign s) {
    switch (s) {
    case sign::negative: return "negative";
    case sign::nonpositive: return "nonpositive";
    case sign::zero: return "zero";
    case sign::nonnegative: return "nonnegative";
    case sign::positive: return "positive";
    case sign::nonzero: return "nonzero";
    default: return "unknown";
    }
}

int sign_code(sign s) {
    switch (s) {
    case sign::negative: return -1;
    case sign::zero: return 0;
    case sign::positive: return 1;
    default: return 2;
    }
}

sign_decision decide_sign(const ex& e, const context& ctx) {
    using GiNaC::ex_to;
    using GiNaC::is_a;
    using GiNaC::numeric;
    check_deadline();
    sign_decision d;
    ex n = GiNaC::normal(e);
    int direct = sign_code(sign_of(n, ctx));
    if (direct != 2) {
        d.sign = direct;
        d.reduced = n;
        return d;
    }
    ex nd = GiNaC::numer_denom(n);
    std::vector<std::pair<ex, int>> parts;
    product_parts(factor_or_self(nd.op(0)), 1, parts);
    product_parts(factor_or_self(nd.op(1)), 1, parts); // the sign of 1/g is the sign of g
    ex E = 1;
    for (const auto& [g, k0] : parts) {
        int k = std::abs(k0);
        if (is_a<numeric>(g)) {
            const numeric& v = ex_to<numeric>(g);
            if (v.is_real() && v.is_negative() && k % 2) d.mu = -d.mu;
            continue;
        }
        int sg = sign_code(sign_of(g, ctx));
        if (sg == 0) {
            d.sign = 0;
            d.reduced = g;
            return d;
        }
        if (sg == 1) continue;
        if (sg == -1) {
            if (k % 2) d.mu = -d.mu;
            continue;
        }
        if (k % 2 == 0) {
            if (!known_nonzero(g, ctx)) d.nonzero.push_back(g);
            continue;
        }
        E *= g;
    }
    d.reduced = E;
    if (E.is_equal(1)) {
        d.sign = d.mu;
        return d;
    }
    int se = sign_code(sign_of(E, ctx));
    if (se != 2) d.sign = se == 0 ? 0 : d.mu * se;
    return d;
}

} // namespace sdomain::core
