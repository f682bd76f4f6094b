#include "stability/hurwitz.h"

#include <stdexcept>

namespace sdomain::stability {

using core::qpoly;
using GiNaC::ex;

namespace {

// Ring operations for the two coefficient kinds.
struct qpoly_ring {
    using T = qpoly;
    static T zero() { return {}; }
    static T one() { return qpoly({GiNaC::numeric(1)}); }
    static bool is_zero(const T& x) { return x.is_zero(); }
    static T mul(const T& a, const T& b) { return a * b; }
    static T sub(const T& a, const T& b) { return a - b; }
    static T neg(const T& a) { return a * GiNaC::numeric(-1); }
    static T exact_div(const T& a, const T& b) {
        qpoly q, r;
        core::divmod(a, b, q, r);
        if (!r.is_zero()) throw std::logic_error("Bareiss: inexact division");
        return q;
    }
};

struct ex_ring {
    using T = ex;
    static T zero() { return 0; }
    static T one() { return 1; }
    static bool is_zero(const T& x) { return x.is_zero(); }
    static T mul(const T& a, const T& b) { return GiNaC::expand(a * b); }
    static T sub(const T& a, const T& b) { return GiNaC::expand(a - b); }
    static T neg(const T& a) { return GiNaC::expand(-a); }
    static T exact_div(const T& a, const T& b) {
        if (a.is_zero()) return 0;
        if (b.is_equal(1)) return a;
        ex q;
        try {
            if (!GiNaC::divide(a, b, q)) throw std::logic_error("Bareiss: inexact division");
        } catch (const std::invalid_argument&) {
            // coefficients with radicals (sqrt(2)): GiNaC's divide wants Q; the division is
            // exact all the same, and normal() treats the radicals as symbols
            q = GiNaC::normal(a / b);
        }
        return GiNaC::expand(q);
    }
};

template <class R>
std::vector<std::vector<typename R::T>> hurwitz_matrix(const std::vector<typename R::T>& a, int k) {
    int n = static_cast<int>(a.size()) - 1;
    std::vector<std::vector<typename R::T>> m(k, std::vector<typename R::T>(k, R::zero()));
    for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
            int idx = 2 * j - i + 1;
            if (idx >= 0 && idx <= n) m[i][j] = a[idx];
        }
    return m;
}

template <class R> std::vector<typename R::T> minors(const std::vector<typename R::T>& a) {
    using T = typename R::T;
    int n = static_cast<int>(a.size()) - 1;
    std::vector<T> out;
    if (n < 1) return out;
    auto m = hurwitz_matrix<R>(a, n);
    T prev = R::one();
    for (int k = 0; k < n; ++k) {
        const T pivot = m[k][k]; // = D_(k+1) after k elimination steps
        out.push_back(pivot);
        if (R::is_zero(pivot)) break;
        for (int i = k + 1; i < n; ++i) {
            for (int j = k + 1; j < n; ++j)
                m[i][j] =
                    R::exact_div(R::sub(R::mul(pivot, m[i][j]), R::mul(m[i][k], m[k][j])), prev);
            m[i][k] = R::zero();
        }
        prev = pivot;
    }
    return out;
}

template <class R> typename R::T determinant(const std::vector<typename R::T>& a, int k) {
    using T = typename R::T;
    if (k <= 0) return R::one();
    auto m = hurwitz_matrix<R>(a, k);
    T prev = R::one();
    bool negate = false;
    for (int c = 0; c < k; ++c) {
        if (R::is_zero(m[c][c])) {
            int r = c + 1;
            while (r < k && R::is_zero(m[r][c])) ++r;
            if (r == k) return R::zero();
            std::swap(m[c], m[r]);
            negate = !negate;
        }
        const T pivot = m[c][c];
        for (int i = c + 1; i < k; ++i) {
            for (int j = c + 1; j < k; ++j)
                m[i][j] =
                    R::exact_div(R::sub(R::mul(pivot, m[i][j]), R::mul(m[i][c], m[c][j])), prev);
            m[i][c] = R::zero();
        }
        prev = pivot;
    }
    return negate ? R::neg(m[k - 1][k - 1]) : m[k - 1][k - 1];
}

} // namespace

std::vector<qpoly> hurwitz_minors(const std::vector<qpoly>& coeffs) {
    return minors<qpoly_ring>(coeffs);
}
std::vector<ex> hurwitz_minors(const std::vector<ex>& coeffs) {
    return minors<ex_ring>(coeffs);
}
qpoly hurwitz_determinant(const std::vector<qpoly>& coeffs, int k) {
    return determinant<qpoly_ring>(coeffs, k);
}
ex hurwitz_determinant(const std::vector<ex>& coeffs, int k) {
    return determinant<ex_ring>(coeffs, k);
}

} // namespace sdomain::stability
