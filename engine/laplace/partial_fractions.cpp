#include "laplace/partial_fractions.h"

#include "laplace/upoly.h"

namespace sdomain::laplace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::numeric;

namespace {

template <class K> K from_ex(const ex& e);
template <> numeric from_ex<numeric>(const ex& e) {
    return ex_to<numeric>(e);
}
template <> ex from_ex<ex>(const ex& e) {
    return e;
}

template <class K> detail::upoly<K> to_upoly(const std::vector<ex>& c) {
    detail::upoly<K> p;
    for (const auto& x : c) p.push_back(from_ex<K>(x));
    detail::trim(p);
    return p;
}

template <class K> std::vector<ex> to_exvec(const detail::upoly<K>& p) {
    std::vector<ex> out;
    for (const auto& x : p) out.push_back(detail::field<K>::to_ex(x));
    return out;
}

template <class K> pf_result run(const factored_rational& F) {
    using namespace detail;
    using P = upoly<K>;
    pf_result out;
    P num = to_upoly<K>(F.num);
    std::vector<P> fs;
    std::vector<int> ms;
    for (const auto& f : F.den) {
        fs.push_back(to_upoly<K>(f.coeffs));
        ms.push_back(f.multiplicity);
    }
    // polynomial part
    if (degree(num) >= F.den_degree()) {
        P D{field<K>::one()};
        for (size_t i = 0; i < fs.size(); ++i) D = mul(D, power(fs[i], ms[i]));
        P q, r;
        divmod(num, D, q, r);
        out.polynomial = to_exvec<K>(q);
        num = r;
    }
    for (size_t i = 0; i < fs.size(); ++i) {
        pf_factor_term term;
        term.factor = F.den[i];
        const P& f = fs[i];
        int m = ms[i];
        term.numerators.assign(m, {});
        if (num.empty()) {
            out.terms.push_back(term);
            continue;
        }
        if (degree(f) == 1) {
            // s = r + h: N(r+h) / C(r+h) to order h^(m-1)
            K r = field<K>::sub(field<K>::zero(), f[0]);
            std::vector<K> nt = taylor(num, r, m);
            std::vector<K> ct(m, field<K>::zero());
            ct[0] = field<K>::one();
            for (size_t j = 0; j < fs.size(); ++j) {
                if (j == i) continue;
                std::vector<K> fj = taylor(fs[j], r, m);
                for (int k = 0; k < ms[j]; ++k) ct = series_mul(ct, fj, m);
            }
            if (field<K>::is_zero(ct[0])) throw std::domain_error("factors are not coprime");
            std::vector<K> e = series_div(nt, ct, m);
            for (int j = 1; j <= m; ++j) {
                const K& c = e[m - j];
                if (!field<K>::is_zero(c)) term.numerators[j - 1] = {field<K>::to_ex(c)};
            }
        } else {
            P g = power(f, m);
            P c{field<K>::one()};
            for (size_t j = 0; j < fs.size(); ++j) {
                if (j == i) continue;
                c = mul_mod(c, pow_mod(fs[j], ms[j], g), g);
            }
            P u = inverse_mod(c, g);
            P p = mul_mod(rem(num, g), u, g);
            // f-adic digits: p = sum_k R_k f^k; R_k sits over f^(m-k)
            for (int k = 0; k < m; ++k) {
                P q, r;
                divmod(p, f, q, r);
                term.numerators[m - k - 1] = to_exvec<K>(r);
                p = q;
            }
        }
        out.terms.push_back(term);
    }
    return out;
}

} // namespace

pf_result partial_fractions(const factored_rational& F) {
    if (F.rational) return run<numeric>(F);
    return run<ex>(F);
}

ex numerator_expr(const std::vector<ex>& c, const ex& s) {
    ex r = 0;
    for (size_t i = 0; i < c.size(); ++i) r += c[i] * GiNaC::pow(s, static_cast<int>(i));
    return r;
}

ex pf_expr(const pf_result& pf, const ex& s) {
    ex r = numerator_expr(pf.polynomial, s);
    for (const auto& t : pf.terms) {
        ex f = t.factor.expr(s);
        for (size_t j = 0; j < t.numerators.size(); ++j) {
            if (t.numerators[j].empty()) continue;
            r += numerator_expr(t.numerators[j], s) * GiNaC::pow(f, -static_cast<int>(j + 1));
        }
    }
    return r;
}

} // namespace sdomain::laplace
