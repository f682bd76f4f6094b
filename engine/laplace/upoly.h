// Private to engine/laplace: dense univariate polynomials over a field K, lowest power
// first, for the exact partial-fraction arithmetic (remainders, inverses modulo f^m,
// Taylor coefficients at a point). K is GiNaC::numeric (Q, the fast path) or GiNaC::ex
// (Q(parameters): every result coefficient is brought to normal form, so zero tests are
// exact).
#pragma once

#include <ginac/ginac.h>

#include <stdexcept>
#include <vector>

namespace sdomain::laplace::detail {

template <class K> struct field;

template <> struct field<GiNaC::numeric> {
    using K = GiNaC::numeric;
    static K zero() { return 0; }
    static K one() { return 1; }
    static K add(const K& a, const K& b) { return a + b; }
    static K sub(const K& a, const K& b) { return a - b; }
    static K mul(const K& a, const K& b) { return a * b; }
    static K div(const K& a, const K& b) { return a / b; }
    static bool is_zero(const K& a) { return a.is_zero(); }
    static GiNaC::ex to_ex(const K& a) { return a; }
};

template <> struct field<GiNaC::ex> {
    using K = GiNaC::ex;
    static K norm(const K& a) { return GiNaC::is_a<GiNaC::numeric>(a) ? a : GiNaC::normal(a); }
    static K zero() { return 0; }
    static K one() { return 1; }
    static K add(const K& a, const K& b) { return norm(a + b); }
    static K sub(const K& a, const K& b) { return norm(a - b); }
    static K mul(const K& a, const K& b) { return norm(a * b); }
    static K div(const K& a, const K& b) { return norm(a / b); }
    static bool is_zero(const K& a) { return a.is_zero(); }
    static GiNaC::ex to_ex(const K& a) { return a; }
};

template <class K>
using upoly = std::vector<K>; // c[i] is the coefficient of x^i; no trailing zeros

template <class K> void trim(upoly<K>& p) {
    while (!p.empty() && field<K>::is_zero(p.back())) p.pop_back();
}

template <class K> int degree(const upoly<K>& p) {
    return static_cast<int>(p.size()) - 1;
}

template <class K> upoly<K> add(const upoly<K>& a, const upoly<K>& b) {
    upoly<K> r(std::max(a.size(), b.size()), field<K>::zero());
    for (size_t i = 0; i < a.size(); ++i) r[i] = a[i];
    for (size_t i = 0; i < b.size(); ++i) r[i] = field<K>::add(r[i], b[i]);
    trim(r);
    return r;
}

template <class K> upoly<K> sub(const upoly<K>& a, const upoly<K>& b) {
    upoly<K> r(std::max(a.size(), b.size()), field<K>::zero());
    for (size_t i = 0; i < a.size(); ++i) r[i] = a[i];
    for (size_t i = 0; i < b.size(); ++i) r[i] = field<K>::sub(r[i], b[i]);
    trim(r);
    return r;
}

template <class K> upoly<K> scale(const upoly<K>& a, const K& k) {
    if (field<K>::is_zero(k)) return {};
    upoly<K> r(a.size());
    for (size_t i = 0; i < a.size(); ++i) r[i] = field<K>::mul(a[i], k);
    trim(r);
    return r;
}

template <class K> upoly<K> mul(const upoly<K>& a, const upoly<K>& b) {
    if (a.empty() || b.empty()) return {};
    upoly<K> r(a.size() + b.size() - 1, field<K>::zero());
    for (size_t i = 0; i < a.size(); ++i) {
        if (field<K>::is_zero(a[i])) continue;
        for (size_t j = 0; j < b.size(); ++j)
            r[i + j] = field<K>::add(r[i + j], field<K>::mul(a[i], b[j]));
    }
    trim(r);
    return r;
}

/// a = q*b + r with deg r < deg b (b non-zero).
template <class K> void divmod(const upoly<K>& a, const upoly<K>& b, upoly<K>& q, upoly<K>& r) {
    if (b.empty()) throw std::domain_error("polynomial division by zero");
    r = a;
    int db = degree(b);
    int da = degree(a);
    q.assign(da >= db ? da - db + 1 : 0, field<K>::zero());
    const K& lead = b.back();
    bool monic = field<K>::is_zero(field<K>::sub(lead, field<K>::one()));
    for (int k = da - db; k >= 0; --k) {
        K f = monic ? r[k + db] : field<K>::div(r[k + db], lead);
        q[k] = f;
        if (field<K>::is_zero(f)) continue;
        for (int i = 0; i < db; ++i) r[k + i] = field<K>::sub(r[k + i], field<K>::mul(f, b[i]));
        r[k + db] = field<K>::zero();
    }
    r.resize(std::min<size_t>(r.size(), static_cast<size_t>(std::max(db, 0))));
    trim(r);
    trim(q);
}

template <class K> upoly<K> rem(const upoly<K>& a, const upoly<K>& b) {
    if (degree(a) < degree(b)) return a;
    upoly<K> q, r;
    divmod(a, b, q, r);
    return r;
}

template <class K> upoly<K> mul_mod(const upoly<K>& a, const upoly<K>& b, const upoly<K>& m) {
    return rem(mul(a, b), m);
}

template <class K> upoly<K> pow_mod(upoly<K> a, int n, const upoly<K>& m) {
    upoly<K> r{field<K>::one()};
    r = rem(r, m);
    a = rem(a, m);
    while (n > 0) {
        if (n & 1) r = mul_mod(r, a, m);
        n >>= 1;
        if (n) a = mul_mod(a, a, m);
    }
    return r;
}

template <class K> upoly<K> power(upoly<K> a, int n) {
    upoly<K> r{field<K>::one()};
    while (n > 0) {
        if (n & 1) r = mul(r, a);
        n >>= 1;
        if (n) a = mul(a, a);
    }
    return r;
}

/// The inverse of a modulo m (extended Euclid); throws std::domain_error when
/// gcd(a, m) != 1.
template <class K> upoly<K> inverse_mod(const upoly<K>& a, const upoly<K>& m) {
    upoly<K> r0 = m, r1 = rem(a, m);
    upoly<K> t0, t1{field<K>::one()};
    while (!r1.empty() && degree(r1) > 0) {
        upoly<K> q, r;
        divmod(r0, r1, q, r);
        upoly<K> t = sub(t0, mul(q, t1));
        r0 = std::move(r1);
        r1 = std::move(r);
        t0 = std::move(t1);
        t1 = std::move(t);
    }
    if (r1.empty()) throw std::domain_error("not invertible modulo the factor");
    // r1 is a non-zero constant: a * t1 = r1 (mod m)
    return rem(scale(t1, field<K>::div(field<K>::one(), r1[0])), m);
}

template <class K> K eval(const upoly<K>& p, const K& x) {
    K r = field<K>::zero();
    for (auto it = p.rbegin(); it != p.rend(); ++it) r = field<K>::add(field<K>::mul(r, x), *it);
    return r;
}

/// The first `n` Taylor coefficients of p at x: p(x + h) = sum_k c_k h^k + O(h^n)
/// (repeated synthetic division by (s - x)).
template <class K> std::vector<K> taylor(upoly<K> p, const K& x, int n) {
    std::vector<K> out;
    for (int k = 0; k < n; ++k) {
        if (p.empty()) {
            out.push_back(field<K>::zero());
            continue;
        }
        // p = (s - x) q + p(x)
        upoly<K> q(p.size() > 1 ? p.size() - 1 : 0, field<K>::zero());
        K acc = field<K>::zero();
        for (size_t i = p.size(); i-- > 0;) {
            acc = field<K>::add(field<K>::mul(acc, x), p[i]);
            if (i > 0) q[i - 1] = acc;
        }
        out.push_back(acc);
        trim(q);
        p = std::move(q);
    }
    return out;
}

/// Truncated power series a/b to n terms (b[0] != 0).
template <class K>
std::vector<K> series_div(const std::vector<K>& a, const std::vector<K>& b, int n) {
    std::vector<K> q(n, field<K>::zero());
    for (int k = 0; k < n; ++k) {
        K v = k < static_cast<int>(a.size()) ? a[k] : field<K>::zero();
        for (int i = 1; i <= k && i < static_cast<int>(b.size()); ++i)
            v = field<K>::sub(v, field<K>::mul(b[i], q[k - i]));
        q[k] = field<K>::div(v, b[0]);
    }
    return q;
}

/// Truncated product of power series to n terms.
template <class K>
std::vector<K> series_mul(const std::vector<K>& a, const std::vector<K>& b, int n) {
    std::vector<K> r(n, field<K>::zero());
    for (int i = 0; i < n && i < static_cast<int>(a.size()); ++i) {
        if (field<K>::is_zero(a[i])) continue;
        for (int j = 0; i + j < n && j < static_cast<int>(b.size()); ++j)
            r[i + j] = field<K>::add(r[i + j], field<K>::mul(a[i], b[j]));
    }
    return r;
}

template <class K> GiNaC::ex to_expr(const upoly<K>& p, const GiNaC::ex& x) {
    GiNaC::ex r = 0;
    for (size_t i = 0; i < p.size(); ++i)
        r += field<K>::to_ex(p[i]) * GiNaC::pow(x, static_cast<int>(i));
    return r;
}

} // namespace sdomain::laplace::detail
