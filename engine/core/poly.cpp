#include "core/poly.h"

#include "core/errors.h"
#include "core/limits.h"

#include <algorithm>

namespace sdomain::core {

using GiNaC::ex;

poly::poly(std::vector<ex> high_first) : c_(std::move(high_first)) {
    auto first = std::find_if(c_.begin(), c_.end(), [](const ex& e) { return !e.is_zero(); });
    c_.erase(c_.begin(), first);
}

poly poly::from_expr(const ex& e, const ex& x) {
    // The degree is known before expanding (GiNaC computes it structurally), so a huge
    // product is refused before it is multiplied out.
    if (e.is_polynomial(x)) {
        check_degree_limit(e.degree(x), GiNaC::ex_to<GiNaC::symbol>(x).get_name());
    }
    ex expanded = GiNaC::expand(e);
    if (!expanded.is_polynomial(x)) throw input_error("not a polynomial in " + GiNaC::ex_to<GiNaC::symbol>(x).get_name());
    int n = expanded.degree(x);
    if (expanded.ldegree(x) < 0) throw input_error("not a polynomial (negative powers)");
    std::vector<ex> c;
    c.reserve(n + 1);
    for (int k = n; k >= 0; --k) c.push_back(expanded.coeff(x, k));
    return poly(std::move(c));
}

ex poly::coeff(int power) const {
    int idx = degree() - power;
    if (power < 0 || idx < 0) return 0;
    return c_[idx];
}

bool poly::is_rational() const {
    return std::all_of(c_.begin(), c_.end(), [](const ex& e) {
        return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
    });
}

namespace {
bool contains_symbol(const ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (contains_symbol(e.op(i))) return true;
    return false;
}
} // namespace

bool poly::has_symbols() const { return std::any_of(c_.begin(), c_.end(), contains_symbol); }

ex poly::to_expr(const ex& x) const {
    ex r = 0;
    int n = degree();
    for (int i = 0; i <= n; ++i) r += c_[i] * GiNaC::pow(x, n - i);
    return r;
}

ex poly::eval(const ex& x) const {
    ex r = 0;
    for (const auto& a : c_) r = GiNaC::expand(r * x + a);
    return r;
}

poly poly::derivative() const {
    std::vector<ex> d;
    int n = degree();
    for (int i = 0; i < n; ++i) d.push_back(c_[i] * (n - i));
    return poly(std::move(d));
}

poly poly::shifted(const ex& a) const {
    // Horner in polynomial arithmetic: ((c0 (x+a) + c1)(x+a) + c2) ...
    poly r;
    poly xa(std::vector<ex>{1, a});
    for (const auto& c : c_) r = r * xa + poly(std::vector<ex>{c});
    std::vector<ex> cs = r.c_;
    for (auto& c : cs) c = GiNaC::expand(c);
    return poly(std::move(cs));
}

int poly::zero_root_multiplicity() const {
    int k = 0;
    for (auto it = c_.rbegin(); it != c_.rend() && it->is_zero(); ++it) ++k;
    return k;
}

poly poly::operator+(const poly& o) const {
    int n = std::max(degree(), o.degree());
    std::vector<ex> r;
    for (int p = n; p >= 0; --p) r.push_back(GiNaC::expand(coeff(p) + o.coeff(p)));
    return poly(std::move(r));
}

poly poly::operator-(const poly& o) const { return *this + o * ex(-1); }

poly poly::operator*(const poly& o) const {
    if (is_zero() || o.is_zero()) return {};
    std::vector<ex> r(c_.size() + o.c_.size() - 1, ex(0));
    for (size_t i = 0; i < c_.size(); ++i)
        for (size_t j = 0; j < o.c_.size(); ++j) r[i + j] += c_[i] * o.c_[j];
    for (auto& e : r) e = GiNaC::expand(e);
    return poly(std::move(r));
}

poly poly::operator*(const ex& k) const {
    std::vector<ex> r = c_;
    for (auto& e : r) e = GiNaC::expand(e * k);
    return poly(std::move(r));
}

} // namespace sdomain::core
