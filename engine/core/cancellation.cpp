#include "core/cancellation.h"

#include "core/expr_util.h"
#include "core/print.h"

namespace sdomain::core {

using GiNaC::ex;

namespace {

// An operand as the note shows it: the printed form, shortened past 40 characters.
std::string short_text(const ex& e) {
    std::string t = to_text(e);
    return t.size() <= 40 ? t : t.substr(0, 37) + "...";
}

// The irreducible factors of g (a polynomial) that contain s, each with its multiplicity.
void add_factors(const ex& g, const ex& s, const std::string& where, int column,
                 std::vector<cancellation>& out) {
    if (!g.has(s)) return;
    std::vector<std::pair<ex, int>> parts;
    product_parts(factor_or_self(GiNaC::expand(g)), 1, parts);
    for (auto& [f0, k] : parts) {
        if (!f0.has(s) || k <= 0) continue;
        ex f = GiNaC::expand(f0);
        ex lc = f.lcoeff(s);
        if (GiNaC::is_a<GiNaC::numeric>(lc)) f = GiNaC::expand(f / lc); // monic: s - 1
        cancellation c;
        c.factor = f;
        c.multiplicity = k;
        c.where = where;
        c.column = column;
        out.push_back(c);
    }
}

ex gcd_in(const ex& a, const ex& b, const ex& s) {
    if (!a.has(s) || !b.has(s)) return 1;
    return gcd_or_one(GiNaC::expand(a), GiNaC::expand(b));
}

} // namespace

std::vector<cancellation> cancelled_in_product(const ex& a, const ex& b, bool divide, const ex& s,
                                               int column) {
    std::vector<cancellation> out;
    if (!a.has(s) || !b.has(s)) return out;
    ex nda = GiNaC::numer_denom(a), ndb = GiNaC::numer_denom(b);
    const ex &na = nda.op(0), &da = nda.op(1), &nb = ndb.op(0), &db = ndb.op(1);
    std::string where = "between " + short_text(a) + " and " + short_text(b);
    if (divide) {
        add_factors(gcd_in(na, nb, s), s, where, column, out);
        add_factors(gcd_in(da, db, s), s, where, column, out);
    } else {
        add_factors(gcd_in(na, db, s), s, where, column, out);
        add_factors(gcd_in(da, nb, s), s, where, column, out);
    }
    return out;
}

std::vector<cancellation> cancelled_in_feedback(const ex& g, const ex& h, int sign, const ex& s,
                                                int column) {
    std::vector<cancellation> out;
    ex ndg = GiNaC::numer_denom(g), ndh = GiNaC::numer_denom(h);
    const ex &ng = ndg.op(0), &dg = ndg.op(1), &nh = ndh.op(0), &dh = ndh.op(1);
    ex chi = GiNaC::expand(dg * dh - sign * ng * nh);
    ex forward = GiNaC::expand(ng * dh);
    add_factors(gcd_in(forward, chi, s), s,
                "closing feedback(" + short_text(g) + ", " + short_text(h) + ")", column, out);
    return out;
}

std::vector<cancellation> cancelled_in_sum(const std::vector<ex>& terms, const ex& s, int column) {
    std::vector<cancellation> out;
    ex all = 1, sum = 0;
    for (const auto& t : terms) {
        all *= GiNaC::numer_denom(t).op(1);
        sum += t;
    }
    ex den = GiNaC::numer_denom(sum).op(1);
    ex q;
    if (!all.has(s) || !GiNaC::divide(GiNaC::expand(all), GiNaC::expand(den), q)) return out;
    std::string where = "adding the parts of parallel(";
    for (size_t i = 0; i < terms.size(); ++i) where += (i ? ", " : "") + short_text(terms[i]);
    add_factors(q, s, where + ")", column, out);
    return out;
}

ex cancelled_product(const std::vector<cancellation>& cs) {
    ex p = 1;
    for (const auto& c : cs) p *= GiNaC::pow(c.factor, c.multiplicity);
    return p;
}

} // namespace sdomain::core
