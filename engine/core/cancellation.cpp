#include "core/cancellation.h"

#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"

#include <random>

namespace sdomain::core {

using GiNaC::ex;

namespace {

// An operand as the note shows it (inline mathematics): the printed form, shortened past
// 40 characters in text.
std::string short_text(const ex& e) {
    std::string t = to_display(e);
    return math(t.size() <= 40 ? t : t.substr(0, 37) + "...", to_latex(e));
}

// GiNaC's gcd works in Q[symbols]: the other atoms (sqrt(2), exp(-T*s), a function of a
// parameter) stand in as symbols, the same atom as the same symbol. A factor common in
// Q[s, stand-ins] stays common when they are substituted back, so nothing false is found.
class stand_ins {
public:
    ex freeze(const ex& e) {
        if (GiNaC::is_a<GiNaC::numeric>(e)) {
            // a complex number x + y*I: I stands in as a symbol too ((s - I)/(s - I) is a
            // cancellation); a factor common with I free stays common for I^2 = -1
            const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
            if (n.is_real()) return e;
            return n.real() + n.imag() * atom(GiNaC::I);
        }
        if (GiNaC::is_a<GiNaC::symbol>(e)) return e;
        if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e) ||
            (GiNaC::is_a<GiNaC::power>(e) && is_integer_power(e))) {
            struct each : GiNaC::map_function {
                stand_ins& st;
                explicit each(stand_ins& t) : st(t) {}
                ex operator()(const ex& x) override { return st.freeze(x); }
            } f(*this);
            return e.map(f);
        }
        return atom(e);
    }
    ex thaw(const ex& e) const { return back_.empty() ? e : e.subs(back_); }

private:
    // The stand-in symbol of an atom (the same atom, the same symbol).
    ex atom(const ex& e) {
        for (const auto& [a, sym] : atoms_)
            if (a.is_equal(e)) return sym;
        GiNaC::symbol sym;
        atoms_.emplace_back(e, sym);
        back_[sym] = e;
        return sym;
    }
    static bool is_integer_power(const ex& e) {
        return GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer();
    }
    std::vector<std::pair<ex, ex>> atoms_;
    GiNaC::exmap back_;
};

// The irreducible factors of g (a polynomial in s and stand-ins) that contain s, each
// with its multiplicity, the stand-ins substituted back.
void add_factors(const ex& g, const stand_ins& st, const ex& s, const std::string& where,
                 int column, std::vector<cancellation>& out) {
    if (!g.has(s)) return;
    std::vector<std::pair<ex, int>> parts;
    product_parts(factor_or_self(GiNaC::expand(g)), 1, parts);
    for (auto& [f0, k] : parts) {
        if (!f0.has(s) || k <= 0) continue;
        ex f = GiNaC::expand(st.thaw(f0));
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

// True when a and b (expanded polynomials in s and other symbols) surely have no common
// factor containing s: the other symbols at integers where lc_s(a) does not vanish, the
// univariate gcd constant. (A common factor G keeps its degree in s there, as lc_s(G)
// divides lc_s(a), and divides both.) A gcd of big multivariate polynomials costs seconds;
// this costs one univariate gcd, and it is the usual case. Fixed seed: the same on every run.
bool surely_coprime_in_s(const ex& a, const ex& b, const ex& s) {
    GiNaC::exset syms;
    for (const ex* e : {&a, &b})
        for (GiNaC::const_preorder_iterator it = e->preorder_begin(); it != e->preorder_end(); ++it)
            if (GiNaC::is_a<GiNaC::symbol>(*it) && !it->is_equal(s)) syms.insert(*it);
    std::mt19937 rng(1729);
    std::uniform_int_distribution<int> pick(-97, 97);
    for (int attempt = 0; attempt < 4; ++attempt) {
        GiNaC::exmap pt;
        for (const auto& x : syms) pt[x] = pick(rng);
        if (GiNaC::expand(a.lcoeff(s).subs(pt)).is_zero()) continue;
        ex g = gcd_or_one(GiNaC::expand(a.subs(pt)), GiNaC::expand(b.subs(pt)));
        return !g.has(s);
    }
    return false;
}

// gcd of a and b (polynomials) with their atoms frozen by st.
ex gcd_in(const ex& a, const ex& b, const ex& s, stand_ins& st) {
    if (!a.has(s) || !b.has(s)) return 1;
    ex fa = GiNaC::expand(st.freeze(a)), fb = GiNaC::expand(st.freeze(b));
    if (!fa.is_polynomial(s) || !fb.is_polynomial(s) || surely_coprime_in_s(fa, fb, s)) return 1;
    return gcd_or_one(fa, fb);
}

} // namespace

std::vector<cancellation> cancelled_in_product(const ex& a, const ex& b, bool divide, const ex& s,
                                               int column) {
    std::vector<cancellation> out;
    if (!a.has(s) || !b.has(s)) return out;
    ex nda = GiNaC::numer_denom(a), ndb = GiNaC::numer_denom(b);
    const ex &na = nda.op(0), &da = nda.op(1), &nb = ndb.op(0), &db = ndb.op(1);
    std::string where = "between " + short_text(a) + " and " + short_text(b);
    stand_ins st;
    if (divide) {
        add_factors(gcd_in(na, nb, s, st), st, s, where, column, out);
        add_factors(gcd_in(da, db, s, st), st, s, where, column, out);
    } else {
        add_factors(gcd_in(na, db, s, st), st, s, where, column, out);
        add_factors(gcd_in(da, nb, s, st), st, s, where, column, out);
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
    stand_ins st;
    add_factors(gcd_in(forward, chi, s, st), st, s,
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
    stand_ins st;
    if (!all.has(s) ||
        !GiNaC::divide(GiNaC::expand(st.freeze(all)), GiNaC::expand(st.freeze(den)), q))
        return out;
    std::string where = "adding the parts of parallel(";
    for (size_t i = 0; i < terms.size(); ++i) where += (i ? ", " : "") + short_text(terms[i]);
    add_factors(q, st, s, where + ")", column, out);
    return out;
}

ex cancelled_product(const std::vector<cancellation>& cs) {
    ex p = 1;
    for (const auto& c : cs) p *= GiNaC::pow(c.factor, c.multiplicity);
    return p;
}

} // namespace sdomain::core
