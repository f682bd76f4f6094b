#include "core/descartes.h"

#include <cln/integer.h>
#include <cln/rational.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>

namespace sdomain::core {

using GiNaC::numeric;

namespace {

using ivec = std::vector<cln::cl_I>; // integer coefficients, lowest power first

ivec integer_coefficients(const qpoly& p) {
    for (const numeric& c : p.coeffs())
        if (!c.is_rational())
            throw std::invalid_argument("descartes: a coefficient is not rational");
    cln::cl_I l = 1;
    for (const numeric& c : p.coeffs())
        l = cln::lcm(l, cln::denominator(cln::the<cln::cl_RA>(c.to_cl_N())));
    ivec out;
    for (const numeric& c : p.coeffs())
        out.push_back(cln::the<cln::cl_I>(cln::the<cln::cl_RA>(c.to_cl_N()) * l));
    return out;
}

// q(x + 1), in place (Horner's scheme, n² additions).
void taylor_shift_one(ivec& c) {
    size_t n = c.size();
    for (size_t k = 0; k + 1 < n; ++k)
        for (size_t j = n - 1; j-- > k;) c[j] = c[j] + c[j + 1];
}

int sign_variations(const ivec& c) {
    int v = 0, last = 0;
    for (const cln::cl_I& a : c) {
        int s = cln::minusp(a) ? -1 : cln::zerop(a) ? 0 : 1;
        if (s == 0) continue;
        if (last != 0 && s != last) ++v;
        last = s;
    }
    return v;
}

// Descartes' bound on the roots in (0, 1): the sign variations of (x+1)^n q(1/(x+1)).
int roots_in_unit_interval(const ivec& q) {
    ivec r(q.rbegin(), q.rend());
    taylor_shift_one(r);
    return sign_variations(r);
}

// A bound 2^e above every positive root (Fujiwara 1916: 2 max |a_(n-k)/a_n|^(1/k)), from the
// bit lengths, so that it is rigorous.
long bound_exponent(const ivec& c) {
    size_t n = c.size() - 1;
    long ln = static_cast<long>(cln::integer_length(cln::abs(c[n])));
    long e = 0;
    for (size_t k = 1; k <= n; ++k) {
        if (cln::zerop(c[n - k])) continue;
        long lk = static_cast<long>(cln::integer_length(cln::abs(c[n - k])));
        long ek = (lk - ln + 1 + static_cast<long>(k) - 1) / static_cast<long>(k); // ceil
        e = std::max(e, ek + 1);
    }
    return e + 1;
}

struct node {
    ivec q; ///< the polynomial in x with u = a + w x
    cln::cl_RA a, w;
};

} // namespace

std::vector<real_root> descartes_positive_roots(const qpoly& p) {
    std::vector<real_root> out;
    if (p.degree() < 1) return out;
    if (p.coeff(0).is_zero()) throw std::invalid_argument("descartes_positive_roots: p(0) = 0");
    ivec c = integer_coefficients(p);
    size_t n = c.size() - 1;
    long e = bound_exponent(c);
    // q(x) = p(2^e x): the roots in (0, 2^e) go to (0, 1)
    ivec q0(c.size());
    for (size_t i = 0; i <= n; ++i) q0[i] = c[i] << static_cast<long>(e * static_cast<long>(i));
    std::vector<node> stack{{q0, 0, cln::cl_RA(cln::cl_I(1) << e)}};
    int guard = 0;
    while (!stack.empty()) {
        if (++guard > 200000) throw std::runtime_error("descartes_positive_roots: no separation");
        node nd = std::move(stack.back());
        stack.pop_back();
        int v = roots_in_unit_interval(nd.q);
        if (v == 0) continue;
        if (v == 1) {
            // one root inside; the ends must not be roots themselves (an exact root found at
            // a midpoint before): then split on
            cln::cl_I at_one = 0;
            for (const cln::cl_I& x : nd.q) at_one = at_one + x;
            if (!cln::zerop(nd.q[0]) && !cln::zerop(at_one)) {
                out.push_back({p, numeric(nd.a), numeric(nd.a + nd.w)});
                continue;
            }
        }
        // halves: qL(x) = 2^n q(x/2) on (0, 1/2), qR(x) = qL(x + 1) on (1/2, 1)
        ivec left(nd.q.size());
        for (size_t i = 0; i <= n; ++i) left[i] = nd.q[i] << static_cast<long>(n - i);
        ivec right = left;
        taylor_shift_one(right);
        cln::cl_RA half = nd.w / 2;
        if (cln::zerop(right[0])) { // the midpoint is a root: exact, and out of the halves
            out.push_back({p, numeric(nd.a + half), numeric(nd.a + half)});
            right[0] = 0;
        }
        // right pushed first: the left half is taken next, so the roots come out increasing
        stack.push_back({std::move(right), nd.a + half, half});
        stack.push_back({std::move(left), nd.a, half});
    }
    std::sort(out.begin(), out.end(),
              [](const real_root& x, const real_root& y) { return x.lo < y.lo; });
    return out;
}

namespace {

using u64 = std::uint64_t;
constexpr u64 prime = 2305843009213693951ULL; // 2^61 - 1

u64 mulmod(u64 a, u64 b) {
    return static_cast<u64>((static_cast<unsigned __int128>(a) * b) % prime);
}

u64 powmod(u64 a, u64 k) {
    u64 r = 1;
    while (k) {
        if (k & 1) r = mulmod(r, a);
        a = mulmod(a, a);
        k >>= 1;
    }
    return r;
}

std::vector<u64> reduce(const ivec& c) {
    std::vector<u64> r;
    cln::cl_I P = cln::cl_I(static_cast<long long>(prime));
    for (const cln::cl_I& a : c) r.push_back(static_cast<u64>(cln::cl_I_to_UQ(cln::mod(a, P))));
    while (!r.empty() && r.back() == 0) r.pop_back();
    return r;
}

// The degree of gcd(a, b) over F_p (Euclid; a, b non-zero).
int gcd_degree_mod(std::vector<u64> a, std::vector<u64> b) {
    while (!b.empty()) {
        // a mod b
        u64 inv = powmod(b.back(), prime - 2);
        while (a.size() >= b.size()) {
            u64 f = mulmod(a.back(), inv);
            size_t shift = a.size() - b.size();
            for (size_t i = 0; i < b.size(); ++i) {
                u64 t = mulmod(f, b[i]);
                a[i + shift] = a[i + shift] >= t ? a[i + shift] - t : a[i + shift] + prime - t;
            }
            while (!a.empty() && a.back() == 0) a.pop_back();
            if (a.empty()) break;
        }
        std::swap(a, b);
    }
    return static_cast<int>(a.size()) - 1;
}

} // namespace

bool coprime_fast(const qpoly& a, const qpoly& b) {
    if (a.degree() < 1 || b.degree() < 1) return !a.is_zero() && !b.is_zero();
    ivec ca = integer_coefficients(a), cb = integer_coefficients(b);
    std::vector<u64> am = reduce(ca), bm = reduce(cb);
    return am.size() == ca.size() && bm.size() == cb.size() && gcd_degree_mod(am, bm) == 0;
}

qpoly squarefree_fast(const qpoly& p) {
    if (p.degree() < 2) return p;
    ivec c = integer_coefficients(p);
    ivec d;
    for (size_t i = 1; i < c.size(); ++i) d.push_back(c[i] * static_cast<long>(i));
    std::vector<u64> cm = reduce(c), dm = reduce(d);
    // the leading coefficients must survive the reduction for the degrees to be right
    if (cm.size() == c.size() && dm.size() == d.size() && gcd_degree_mod(cm, dm) == 0) return p;
    return squarefree_part(p);
}

} // namespace sdomain::core
