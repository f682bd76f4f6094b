#include "core/qpoly.h"

#include "core/errors.h"
#include "core/poly.h"
#include "core/radicals.h"

#include <algorithm>
#include <cmath>

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::numeric;

qpoly::qpoly(std::vector<numeric> low_first) : c_(std::move(low_first)) { trim(); }

void qpoly::trim() {
    while (!c_.empty() && c_.back().is_zero()) c_.pop_back();
}

qpoly qpoly::from_poly(const poly& p) {
    std::vector<numeric> c;
    int n = p.degree();
    for (int k = 0; k <= n; ++k) {
        ex a = p.coeff(k);
        if (!GiNaC::is_a<numeric>(a) || !GiNaC::ex_to<numeric>(a).is_rational())
            throw input_error("coefficient is not a rational number");
        c.push_back(GiNaC::ex_to<numeric>(a));
    }
    return qpoly(std::move(c));
}

qpoly qpoly::from_expr(const ex& e, const ex& x) { return from_poly(poly::from_expr(e, x)); }

std::optional<qpoly> qpoly::rational_from_expr(const ex& e, const ex& x) {
    if (!e.is_polynomial(x)) return std::nullopt;
    poly p = poly::from_expr(e, x);
    for (int k = 0; k <= p.degree(); ++k) {
        ex a = p.coeff(k);
        if (!GiNaC::is_a<numeric>(a) || !GiNaC::ex_to<numeric>(a).is_rational()) return std::nullopt;
    }
    return from_poly(p);
}

numeric qpoly::coeff(int i) const {
    if (i < 0 || i > degree()) return 0;
    return c_[i];
}

numeric qpoly::eval(const numeric& x) const {
    numeric r = 0;
    for (auto it = c_.rbegin(); it != c_.rend(); ++it) r = r * x + *it;
    return r;
}

int qpoly::sign_at(const numeric& x) const {
    numeric v = eval(x);
    return v.is_zero() ? 0 : (v.is_positive() ? 1 : -1);
}

double qpoly::eval_double(double x) const {
    double r = 0;
    for (auto it = c_.rbegin(); it != c_.rend(); ++it) r = r * x + it->to_double();
    return r;
}

std::complex<double> qpoly::eval_complex(std::complex<double> z) const {
    std::complex<double> r = 0;
    for (auto it = c_.rbegin(); it != c_.rend(); ++it) r = r * z + it->to_double();
    return r;
}

double qpoly::term_scale(double r) const {
    double s = 0, rk = 1;
    for (const numeric& c : c_) {
        s += std::abs(c.to_double()) * rk;
        rk *= r;
    }
    return s;
}

qpoly qpoly::derivative() const {
    std::vector<numeric> d;
    for (size_t i = 1; i < c_.size(); ++i) d.push_back(c_[i] * numeric(static_cast<long>(i)));
    return qpoly(std::move(d));
}

ex qpoly::to_expr(const ex& x) const {
    ex r = 0;
    for (size_t i = 0; i < c_.size(); ++i) r += c_[i] * GiNaC::pow(x, static_cast<int>(i));
    return r;
}

poly qpoly::to_poly() const {
    std::vector<ex> h(c_.rbegin(), c_.rend());
    return poly(std::move(h));
}

qpoly qpoly::operator+(const qpoly& o) const {
    std::vector<numeric> r(std::max(c_.size(), o.c_.size()), numeric(0));
    for (size_t i = 0; i < c_.size(); ++i) r[i] += c_[i];
    for (size_t i = 0; i < o.c_.size(); ++i) r[i] += o.c_[i];
    return qpoly(std::move(r));
}

qpoly qpoly::operator-(const qpoly& o) const { return *this + o * numeric(-1); }

qpoly qpoly::operator*(const qpoly& o) const {
    if (is_zero() || o.is_zero()) return {};
    std::vector<numeric> r(c_.size() + o.c_.size() - 1, numeric(0));
    for (size_t i = 0; i < c_.size(); ++i)
        for (size_t j = 0; j < o.c_.size(); ++j) r[i + j] += c_[i] * o.c_[j];
    return qpoly(std::move(r));
}

qpoly qpoly::operator*(const numeric& k) const {
    std::vector<numeric> r = c_;
    for (auto& a : r) a *= k;
    return qpoly(std::move(r));
}

qpoly qpoly::mirrored() const {
    std::vector<numeric> r = c_;
    for (size_t i = 1; i < r.size(); i += 2) r[i] = -r[i];
    return qpoly(std::move(r));
}

qpoly qpoly::even_part_in_square() const {
    std::vector<numeric> r;
    for (size_t i = 0; i < c_.size(); i += 2) r.push_back(c_[i]);
    return qpoly(std::move(r));
}

qpoly qpoly::monic() const {
    if (is_zero()) return {};
    return *this * leading().inverse();
}

int qpoly::strip_zero_roots() {
    int k = 0;
    while (k < static_cast<int>(c_.size()) && c_[k].is_zero()) ++k;
    c_.erase(c_.begin(), c_.begin() + k);
    return k;
}

void divmod(const qpoly& a, const qpoly& b, qpoly& q, qpoly& r) {
    if (b.is_zero()) throw std::domain_error("qpoly division by zero");
    std::vector<numeric> rem = a.coeffs();
    int db = b.degree();
    numeric inv = b.leading().inverse();
    std::vector<numeric> quot(std::max(0, a.degree() - db + 1), numeric(0));
    for (int k = a.degree() - db; k >= 0; --k) {
        numeric f = rem[k + db] * inv;
        quot[k] = f;
        if (f.is_zero()) continue;
        for (int i = 0; i <= db; ++i) rem[k + i] -= f * b.coeffs()[i];
    }
    rem.resize(std::max(0, db));
    q = qpoly(std::move(quot));
    r = qpoly(std::move(rem));
}

qpoly rem(const qpoly& a, const qpoly& b) {
    qpoly q, r;
    divmod(a, b, q, r);
    return r;
}

qpoly quo(const qpoly& a, const qpoly& b) {
    qpoly q, r;
    divmod(a, b, q, r);
    return q;
}

qpoly gcd(qpoly a, qpoly b) {
    while (!b.is_zero()) {
        qpoly r = rem(a, b);
        a = std::move(b);
        b = r.monic(); // keeps the rationals small
    }
    return a.monic();
}

qpoly squarefree_part(const qpoly& p) {
    if (p.degree() < 1) return p.monic();
    return quo(p, gcd(p, p.derivative())).monic();
}

std::vector<qpoly> squarefree_decomposition(const qpoly& p) {
    // Yun's algorithm.
    std::vector<qpoly> out;
    if (p.degree() < 1) return out;
    qpoly d = p.derivative();
    qpoly a = gcd(p, d);
    qpoly b = quo(p, a), c = quo(d, a);
    qpoly e = c - b.derivative();
    while (b.degree() > 0) {
        qpoly g = gcd(b, e);
        out.push_back(g);
        b = quo(b, g);
        c = quo(e, g);
        e = c - b.derivative();
    }
    return out;
}

std::vector<qpoly> sturm_sequence(const qpoly& p) {
    std::vector<qpoly> seq;
    if (p.is_zero()) return seq;
    seq.push_back(p);
    qpoly d = p.derivative();
    if (d.is_zero()) return seq;
    seq.push_back(d);
    while (true) {
        qpoly r = rem(seq[seq.size() - 2], seq.back());
        if (r.is_zero()) break;
        // -r, scaled by a positive factor to keep numbers small
        numeric lc = r.leading();
        seq.push_back(r * (numeric(-1) / GiNaC::abs(lc)));
    }
    return seq;
}

namespace {
int sign_changes(const std::vector<int>& signs) {
    int n = 0, last = 0;
    for (int s : signs) {
        if (s == 0) continue;
        if (last != 0 && s != last) ++n;
        last = s;
    }
    return n;
}

int changes_at(const std::vector<qpoly>& seq, const numeric& x) {
    std::vector<int> s;
    for (const auto& q : seq) s.push_back(q.sign_at(x));
    return sign_changes(s);
}

int changes_at_infinity(const std::vector<qpoly>& seq, bool positive) {
    std::vector<int> s;
    for (const auto& q : seq) {
        int sg = q.leading().is_positive() ? 1 : -1;
        if (!positive && q.degree() % 2 == 1) sg = -sg;
        s.push_back(sg);
    }
    return sign_changes(s);
}
} // namespace

int count_real_roots(const std::vector<qpoly>& sturm, const numeric& a, const numeric& b) {
    if (sturm.empty()) return 0;
    return changes_at(sturm, a) - changes_at(sturm, b);
}

int count_real_roots(const std::vector<qpoly>& sturm) {
    if (sturm.empty()) return 0;
    return changes_at_infinity(sturm, false) - changes_at_infinity(sturm, true);
}

int count_negative_roots(const qpoly& p) {
    auto seq = sturm_sequence(p);
    if (seq.empty()) return 0;
    int zero = p.sign_at(0) == 0 ? 1 : 0;
    // roots in (-inf, 0] minus a root at 0
    return changes_at_infinity(seq, false) - changes_at(seq, 0) - zero;
}

int count_positive_roots(const qpoly& p) {
    auto seq = sturm_sequence(p);
    if (seq.empty()) return 0;
    return changes_at(seq, 0) - changes_at_infinity(seq, true);
}

numeric root_bound(const qpoly& p) {
    // Cauchy: 1 + max |a_i / a_n|, rounded up to a power of two.
    numeric m = 0, lc = GiNaC::abs(p.leading());
    for (int i = 0; i < p.degree(); ++i) m = std::max(m, GiNaC::abs(p.coeff(i)) / lc);
    numeric b = 1;
    while (b < m + 1) b *= 2;
    return b;
}

double real_root::approx() const {
    if (is_rational()) return lo.to_double();
    real_root r = *this;
    numeric scale = std::max(GiNaC::abs(r.lo), GiNaC::abs(r.hi));
    if (scale < 1) scale = 1;
    r.refine(scale * numeric(1, 1LL << 56));
    if (r.is_rational()) return r.lo.to_double();
    return ((r.lo + r.hi) / 2).to_double();
}

void real_root::refine(const numeric& width) {
    if (is_rational()) return;
    int slo = p.sign_at(lo);
    while (hi - lo > width) {
        numeric mid = (lo + hi) / 2;
        int sm = p.sign_at(mid);
        if (sm == 0) {
            lo = hi = mid;
            return;
        }
        if (sm == slo) lo = mid;
        else hi = mid;
    }
}

ex real_root::exact(bool* ok) const {
    if (ok) *ok = true;
    if (is_rational()) return lo;
    if (p.degree() == 1) return -p.coeff(0) / p.coeff(1);
    if (p.degree() == 2) {
        numeric a = p.coeff(2), b = p.coeff(1), c = p.coeff(0);
        numeric disc = b * b - 4 * a * c;
        ex sq = sqrt_simplified(disc);
        ex r1 = (-b - sq) / (2 * a), r2 = (-b + sq) / (2 * a);
        if (a.is_negative()) std::swap(r1, r2); // now r1 < r2
        // r1 < -b/(2a) < r2: which side of the vertex is the root on?
        real_root copy = *this;
        return compare(copy, -b / (2 * a)) < 0 ? r1 : r2;
    }
    if (ok) *ok = false;
    return 0;
}

namespace {
void isolate(const qpoly& p, const std::vector<qpoly>& seq, numeric a, numeric b, int n,
             std::vector<real_root>& out) {
    // n roots in (a, b]
    if (n == 0) return;
    if (n == 1) {
        if (p.sign_at(b) == 0) {
            out.push_back({p, b, b});
            return;
        }
        out.push_back({p, a, b});
        return;
    }
    numeric mid = (a + b) / 2;
    int left = count_real_roots(seq, a, mid);
    isolate(p, seq, a, mid, left, out);
    isolate(p, seq, mid, b, n - left, out);
}
} // namespace

std::vector<real_root> isolate_real_roots_in(const qpoly& p0, const numeric* a, const numeric* b) {
    std::vector<real_root> out;
    if (p0.degree() < 1) return out;
    qpoly p = squarefree_part(p0);
    auto seq = sturm_sequence(p);
    numeric B = root_bound(p);
    numeric lo = a ? *a : -B, hi = b ? *b : B;
    if (lo >= hi) return out;
    int n = count_real_roots(seq, lo, hi);
    if (n > 0) isolate(p, seq, lo, hi, n, out);
    // (lo, hi] was counted; drop a root exactly at hi when hi is an open end.
    if (b && !out.empty() && out.back().is_rational() && out.back().lo == *b) out.pop_back();
    // A root of p exactly at an open left end lies outside; move such ends inward so
    // that every interval end is a non-root (refine() relies on it).
    for (auto& r : out) {
        while (!r.is_rational() && r.p.sign_at(r.lo) == 0) {
            numeric mid = (r.lo + r.hi) / 2;
            if (r.p.sign_at(mid) == 0 && count_real_roots(seq, r.lo, mid) == 1) {
                r.lo = r.hi = mid;
            } else if (count_real_roots(seq, r.lo, mid) == 0) {
                r.lo = mid;
            } else {
                r.hi = mid;
            }
        }
    }
    return out;
}

std::vector<real_root> isolate_real_roots(const qpoly& p) {
    return isolate_real_roots_in(p, nullptr, nullptr);
}

int compare(real_root& x, const numeric& q) {
    if (x.is_rational()) return x.lo < q ? -1 : (x.lo > q ? 1 : 0);
    if (q <= x.lo) return 1;
    if (q >= x.hi) return -1;
    int s = x.p.sign_at(q);
    if (s == 0) return 0;
    int slo = x.p.sign_at(x.lo);
    // root in (lo, q) iff sign changes there
    return s != slo ? -1 : 1;
}

int compare(real_root& x, real_root& y) {
    if (y.is_rational()) return compare(x, y.lo);
    if (x.is_rational()) return -compare(y, x.lo);
    // Equal iff gcd(x.p, y.p) has a root in the overlap of the two intervals (that root
    // is then the only root of each polynomial in its own interval).
    numeric lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
    if (lo < hi) {
        qpoly g = gcd(x.p, y.p);
        if (g.degree() >= 1 && count_real_roots(sturm_sequence(g), lo, hi) > 0) return 0;
    }
    while (true) {
        if (x.hi <= y.lo) return -1;
        if (y.hi <= x.lo) return 1;
        x.refine((x.hi - x.lo) / 2);
        y.refine((y.hi - y.lo) / 2);
        if (x.is_rational() || y.is_rational()) return compare(x, y);
    }
}

} // namespace sdomain::core
