#include "stability/root_count.h"

#include <stdexcept>

namespace sdomain::stability {

using core::qpoly;
using GiNaC::numeric;

namespace {

int sign_of(const numeric& x) {
    return x.is_zero() ? 0 : (x.is_positive() ? 1 : -1);
}

// Sign changes of a Sturm chain at +infinity (positive) or -infinity.
int changes_at_infinity(const std::vector<qpoly>& chain, bool positive) {
    int n = 0, last = 0;
    for (const auto& f : chain) {
        int sg = sign_of(f.leading());
        if (!positive && f.degree() % 2 == 1) sg = -sg;
        if (sg == 0) continue;
        if (last != 0 && sg != last) ++n;
        last = sg;
    }
    return n;
}

// Cauchy index of g/f over the real line: V(-oo) - V(+oo) of the chain f, g, -rem, ...
// Each remainder is scaled by a positive number (1/|lc|) to keep the rationals small.
int cauchy_index(const qpoly& f, const qpoly& g) {
    std::vector<qpoly> chain{f};
    if (!g.is_zero()) chain.push_back(g);
    while (chain.size() >= 2) {
        qpoly r = core::rem(chain[chain.size() - 2], chain.back());
        if (r.is_zero()) break;
        chain.push_back(r * (numeric(-1) / GiNaC::abs(r.leading())));
    }
    return changes_at_infinity(chain, false) - changes_at_infinity(chain, true);
}

} // namespace

int rhp_without_axis_roots(const qpoly& p) {
    int n = p.degree();
    if (n <= 0) return 0;
    // p(jw) = R(w) + j I(w): R = sum over even i of c_i (-1)^(i/2) w^i,
    // I = sum over odd i of c_i (-1)^((i-1)/2) w^i.
    std::vector<numeric> re(n + 1, numeric(0)), im(n + 1, numeric(0));
    for (int i = 0; i <= n; ++i) {
        const numeric& c = p.coeff(i);
        if (i % 2 == 0)
            re[i] = (i / 2) % 2 ? -c : c;
        else
            im[i] = ((i - 1) / 2) % 2 ? -c : c;
    }
    qpoly R(re), I(im);
    // The argument of p(jw) grows by pi*(n - 2k) for k roots with Re > 0. With the curve
    // horizontal at both ends (n even) that is -pi * Ind(I/R); vertical (n odd) pi * Ind(R/I).
    int turns = n % 2 == 0 ? -cauchy_index(R, I) : cauchy_index(I, R);
    return (n - turns) / 2;
}

mirror_split split_and_count(const qpoly& p) {
    if (p.is_zero()) throw std::invalid_argument("root count of the zero polynomial");
    mirror_split m;
    m.p1 = p;
    m.origin = m.p1.strip_zero_roots();
    int n1 = m.p1.degree();
    m.g = core::gcd(m.p1, m.p1.mirrored());
    if (m.g.degree() <= 0) {
        m.g = qpoly({numeric(1)});
        m.h = m.g;
        m.q = m.p1;
    } else {
        m.h = m.g.even_part_in_square();
        m.q = core::quo(m.p1, m.g);
        const auto parts = core::squarefree_decomposition(m.h);
        for (size_t i = 0; i < parts.size(); ++i)
            if (parts[i].degree() > 0)
                m.h_negative += static_cast<int>(i + 1) * core::count_negative_roots(parts[i]);
    }
    m.rhp_q = rhp_without_axis_roots(m.q);
    int dh = m.h.degree();
    m.counts.origin = m.origin;
    m.counts.jw = 2 * m.h_negative + m.origin;
    m.counts.rhp = m.rhp_q + (dh - m.h_negative);
    m.counts.lhp = n1 + m.origin - m.counts.rhp - m.counts.jw;
    return m;
}

root_counts count_roots(const qpoly& p) {
    return split_and_count(p).counts;
}

} // namespace sdomain::stability
