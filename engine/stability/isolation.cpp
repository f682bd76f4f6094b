#include "stability/isolation.h"

#include <cln/integer.h>
#include <cln/rational.h>

#include <cmath>

namespace sdomain::stability {

using core::qpoly;
using GiNaC::numeric;

std::vector<numeric> primitive_integer(const qpoly& p) {
    std::vector<numeric> c = p.coeffs();
    numeric l = 1;
    for (const auto& x : c) l = GiNaC::lcm(l, x.denom());
    numeric g = 0;
    for (auto& x : c) {
        x = x * l;
        g = g.is_zero() ? GiNaC::abs(x) : GiNaC::gcd(g, x);
    }
    if (!g.is_zero() && g != 1)
        for (auto& x : c) x = x / g;
    return c;
}

int integer_sign_at(const std::vector<numeric>& c, const numeric& x) {
    if (c.empty()) return 0;
    // x = a/b, b > 0: sign of sum c_i a^i b^(n-i) (Horner: r = r*a + c_i b^(n-i)).
    const cln::cl_I a = cln::numerator(cln::the<cln::cl_RA>(x.to_cl_N()));
    const cln::cl_I b = cln::denominator(cln::the<cln::cl_RA>(x.to_cl_N()));
    size_t n = c.size() - 1;
    cln::cl_I r = cln::the<cln::cl_I>(c[n].to_cl_N());
    cln::cl_I bp = 1;
    for (size_t k = n; k-- > 0;) {
        bp = bp * b;
        r = r * a + cln::the<cln::cl_I>(c[k].to_cl_N()) * bp;
    }
    return cln::zerop(r) ? 0 : (cln::minusp(r) ? -1 : 1);
}

sturm_chain::sturm_chain(const qpoly& p) {
    sqf_ = core::squarefree_part(p);
    if (sqf_.degree() < 0) return;
    chain_.push_back(primitive_integer(sqf_));
    if (sqf_.degree() < 1) return;
    qpoly a = sqf_, b = sqf_.derivative();
    chain_.push_back(primitive_integer(b));
    while (true) {
        qpoly r = core::rem(a, b);
        if (r.is_zero()) break;
        r = r * numeric(-1);
        chain_.push_back(primitive_integer(r));
        a = b;
        b = r;
    }
}

int sturm_chain::changes(const numeric& x) const {
    int n = 0, last = 0;
    for (const auto& c : chain_) {
        int s = integer_sign_at(c, x);
        if (s == 0) continue;
        if (last != 0 && s != last) ++n;
        last = s;
    }
    return n;
}

int sturm_chain::count(const numeric& a, const numeric& b) const {
    if (chain_.empty()) return 0;
    return changes(a) - changes(b);
}

int sturm_chain::sign_at(const numeric& x) const {
    return chain_.empty() ? 0 : integer_sign_at(chain_[0], x);
}

namespace {

// 2^k >= 2 max_k |a_(n-k)/a_n|^(1/k): every root has |r| < the result (Fujiwara).
numeric fujiwara_bound(const qpoly& p) {
    int n = p.degree();
    numeric lc = GiNaC::abs(p.leading());
    long best = 0;
    for (int k = 1; k <= n; ++k) {
        numeric c = GiNaC::abs(p.coeff(n - k)) / lc;
        if (c.is_zero()) continue;
        // an upper bound of log2 c from the bit lengths, then ceil(log2(c)/k)
        const cln::cl_RA q = cln::the<cln::cl_RA>(c.to_cl_N());
        long l2 = static_cast<long>(cln::integer_length(cln::numerator(q))) -
                  static_cast<long>(cln::integer_length(cln::denominator(q))) + 1;
        if (k == n) l2 -= 1; // the constant term counts half
        long e = l2 >= 0 ? (l2 + k - 1) / k : -((-l2) / k);
        best = std::max(best, e);
    }
    // 2 * max(...) < 2^(best + 2)
    numeric b = 1;
    for (long i = 0; i < best + 2; ++i) b = b * 2;
    return b;
}

void isolate(const sturm_chain& s, const numeric& a, const numeric& b, int n,
             std::vector<core::real_root>& out) {
    if (n == 0) return;
    if (n == 1) {
        if (s.sign_at(b) == 0)
            out.push_back({s.square_free(), b, b});
        else
            out.push_back({s.square_free(), a, b});
        return;
    }
    numeric mid = (a + b) / 2;
    int left = s.count(a, mid);
    isolate(s, a, mid, left, out);
    isolate(s, mid, b, n - left, out);
}

} // namespace

std::vector<core::real_root> isolate_roots(const qpoly& p) {
    std::vector<core::real_root> out;
    if (p.degree() < 1) return out;
    sturm_chain s(p);
    numeric B = fujiwara_bound(s.square_free());
    int total = s.count(-B, B);
    // every real root lies in (-B, B): the bound is strict, so none is at -B
    isolate(s, -B, B, total, out);
    // make every open interval's ends non-roots (a root exactly at a left end lies outside)
    for (auto& r : out) {
        while (r.lo != r.hi && s.sign_at(r.lo) == 0) {
            numeric mid = (r.lo + r.hi) / 2;
            int sm = s.sign_at(mid);
            if (sm == 0 && s.count(r.lo, mid) == 1)
                r.lo = r.hi = mid;
            else if (s.count(r.lo, mid) == 0)
                r.lo = mid;
            else
                r.hi = mid;
        }
    }
    return out;
}

void bisect(core::real_root& r) {
    if (r.lo == r.hi) return;
    std::vector<numeric> c = primitive_integer(r.p);
    int slo = integer_sign_at(c, r.lo);
    numeric mid = (r.lo + r.hi) / 2;
    int sm = integer_sign_at(c, mid);
    if (sm == 0)
        r.lo = r.hi = mid;
    else if (sm == slo)
        r.lo = mid;
    else
        r.hi = mid;
}

void refine_root(core::real_root& r, const numeric& width) {
    if (r.lo == r.hi) return;
    std::vector<numeric> c = primitive_integer(r.p);
    int slo = integer_sign_at(c, r.lo);
    while (r.hi - r.lo > width) {
        numeric mid = (r.lo + r.hi) / 2;
        int sm = integer_sign_at(c, mid);
        if (sm == 0) {
            r.lo = r.hi = mid;
            return;
        }
        if (sm == slo)
            r.lo = mid;
        else
            r.hi = mid;
    }
}

double approximate(const core::real_root& r0) {
    if (r0.lo == r0.hi) return r0.lo.to_double();
    core::real_root r = r0;
    numeric scale = std::max(GiNaC::abs(r.lo), GiNaC::abs(r.hi));
    if (scale < 1) scale = 1;
    refine_root(r, scale * numeric(1, 1LL << 56));
    if (r.lo == r.hi) return r.lo.to_double();
    return ((r.lo + r.hi) / 2).to_double();
}

} // namespace sdomain::stability
