#include "stability/stable_set.h"

#include "core/prose.h"

#include "stability/hurwitz.h"

#include "core/refusals.h"
#include "core/assumptions.h"
#include "core/errors.h"
#include "core/print.h"
#include "core/sign.h"

#include <algorithm>

namespace sdomain::stability {

using core::qpoly;
using core::relation;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

const relation bound_rels[] = {relation::gt, relation::ge, relation::lt,
                               relation::le, relation::ne, relation::eq};
const relation factor_rels[] = {relation::gt, relation::lt, relation::ge, relation::le};

std::string range_text(const one_parameter_analysis& a, const stable_range& r) {
    std::vector<std::string> parts;
    std::string k = core::to_text(a.param);
    if (r.lower && r.upper && *r.lower == *r.upper)
        return "Eq(" + k + ", " + root_text(a.critical[*r.lower].at, a.param) + ")";
    if (r.lower)
        parts.push_back(k + (r.lower_open ? " > " : " >= ") +
                        root_text(a.critical[*r.lower].at, a.param));
    if (r.upper)
        parts.push_back(k + (r.upper_open ? " < " : " <= ") +
                        root_text(a.critical[*r.upper].at, a.param));
    if (parts.empty()) return "True";
    if (parts.size() == 1) return parts[0];
    return "And(" + parts[0] + ", " + parts[1] + ")";
}

} // namespace

condition_result conditions_one_parameter(one_parameter_analysis& a,
                                          const std::vector<ex>& first_column) {
    condition_result out;
    size_t m = a.critical.size(), ne = 2 * m + 1;
    std::vector<char> care(ne), stable(ne);
    for (size_t e = 0; e < ne; ++e) {
        if (e % 2 == 0) {
            care[e] = a.cells[e / 2].allowed;
            stable[e] = a.cells[e / 2].stable;
        } else {
            care[e] = a.critical[e / 2].allowed;
            stable[e] = a.critical[e / 2].stable;
        }
    }
    if (a.never) {
        out.conditions.push_back(false_condition());
        out.reasoning.push_back("No allowed value of " + core::to_text(a.param) + " is stable.");
        return out;
    }
    if (a.always) {
        out.reasoning.push_back("Every allowed value of " + core::to_text(a.param) + " is stable.");
        return out;
    }
    struct atom {
        bool bound;
        int index; // critical value or factor (-1: a product of factors)
        relation rel;
        std::vector<int> factors, mult; // a product
        int unit;
    };
    std::vector<atom> atoms;
    std::vector<std::vector<char>> truth;
    std::vector<int> cost;
    std::vector<char> algebraic; // the atom is a bound at a CRootOf value
    for (size_t j = 0; j < m; ++j) {
        bool alg = !a.critical[j].at.has_exact;
        for (relation r : bound_rels) {
            std::vector<char> t(ne);
            long pos = 2 * static_cast<long>(j) + 1;
            for (size_t e = 0; e < ne; ++e) {
                long el = static_cast<long>(e);
                int sg = el > pos ? 1 : (el < pos ? -1 : 0);
                t[e] = holds(sg, r);
            }
            atoms.push_back({true, static_cast<int>(j), r, {}, {}, 1});
            truth.push_back(t);
            algebraic.push_back(alg);
            cost.push_back((alg                              ? 30
                            : a.critical[j].at.is_rational() ? 10
                                                             : 14) +
                           (r == relation::ne   ? 2
                            : r == relation::eq ? 1
                                                : 0));
        }
    }
    std::vector<std::vector<int>> sgn(a.factors.size(), std::vector<int>(ne));
    for (size_t i = 0; i < a.factors.size(); ++i) {
        std::vector<int>& sg = sgn[i];
        for (size_t e = 0; e < ne; ++e)
            sg[e] = e % 2 == 0 ? sign_on_cell(a.factors[i], a.cells[e / 2])
                               : sign_on_critical(a.factors[i], a.critical[e / 2]);
        for (relation r : factor_rels) {
            std::vector<char> t(ne);
            for (size_t e = 0; e < ne; ++e) t[e] = holds(sg[e], r);
            atoms.push_back({false, static_cast<int>(i), r, {}, {}, 1});
            truth.push_back(t);
            algebraic.push_back(0);
            cost.push_back(20 + 4 * a.factors[i].degree());
        }
    }
    // Products: the first-column conditions, and the product of the factors whose roots
    // end the ranges (a union of intervals is often one product inequality).
    std::vector<char> is_product(atoms.size(), 0);
    auto product_atom = [&](std::vector<int> fs, std::vector<int> mult, int unit) {
        // drop the factors of one sign on every allowed element (flipping for negative)
        for (size_t i = 0; i < fs.size();) {
            unsigned seen = 0;
            for (size_t e = 0; e < ne; ++e)
                if (care[e]) seen |= sgn[fs[i]][e] > 0 ? 4u : sgn[fs[i]][e] < 0 ? 1u : 2u;
            if (seen == 4u || (seen == 1u)) {
                if (seen == 1u && mult[i] % 2) unit = -unit;
                fs.erase(fs.begin() + static_cast<long>(i));
                mult.erase(mult.begin() + static_cast<long>(i));
            } else {
                ++i;
            }
        }
        if (fs.size() < 2) return; // a single factor is an atom already
        int deg = 0;
        for (int f : fs) deg += a.factors[f].degree();
        for (relation r : factor_rels) {
            std::vector<char> t(ne);
            for (size_t e = 0; e < ne; ++e) {
                int sg = unit;
                for (size_t i = 0; i < fs.size(); ++i) {
                    int x = sgn[fs[i]][e];
                    sg *= mult[i] % 2 ? x : (x == 0 ? 0 : 1);
                }
                t[e] = holds(sg, r);
            }
            bool dup = false;
            for (const auto& u : truth) dup = dup || u == t;
            if (dup) continue;
            atoms.push_back({false, -1, r, fs, mult, unit});
            truth.push_back(t);
            algebraic.push_back(0);
            is_product.push_back(1);
            cost.push_back(40 + 4 * deg);
        }
    };
    auto index_of = [&](const qpoly& f) {
        for (size_t i = 0; i < a.factors.size(); ++i)
            if (a.factors[i] == f) return static_cast<int>(i);
        return -1;
    };
    {
        std::vector<int> fs, mult;
        for (const auto& rg : a.ranges)
            for (const auto& end : {rg.lower, rg.upper}) {
                if (!end) continue;
                int idx = index_of(a.critical[*end].at.root.p);
                if (idx >= 0 && std::find(fs.begin(), fs.end(), idx) == fs.end()) {
                    fs.push_back(idx);
                    mult.push_back(1);
                }
            }
        if (fs.size() >= 2) product_atom(fs, mult, 1);
    }
    for (size_t k = 1; k < first_column.size(); ++k) {
        ex e = GiNaC::numer_denom(GiNaC::normal(first_column[k] / first_column[0]));
        std::vector<int> fs, mult;
        int unit = 1;
        bool ok = true;
        for (int part = 0; part < 2 && ok; ++part) {
            std::vector<int> ix, m;
            int u = 1;
            ok = core::rational_or(
                [&] { return factor_over(a, qpoly::from_expr(e.op(part), a.param), ix, m, u); },
                [] { return false; });
            unit *= u;
            fs.insert(fs.end(), ix.begin(), ix.end());
            mult.insert(mult.end(), m.begin(), m.end());
        }
        if (ok) product_atom(fs, mult, unit);
    }
    auto render = [&](const cover& c) {
        std::vector<atom> chosen;
        for (int k : c.chosen) chosen.push_back(atoms[k]);
        std::sort(chosen.begin(), chosen.end(), [](const atom& x, const atom& y) {
            if (x.bound != y.bound) return x.bound;
            return x.index < y.index;
        });
        std::vector<condition> list;
        for (const auto& at : chosen) {
            if (at.bound) {
                const real_number& v = a.critical[at.index].at;
                list.push_back(bound_condition(a.param, at.rel, v.exact, v.has_exact, v.approx,
                                               root_text(v, a.param), root_latex(v, a.param)));
            } else if (at.index >= 0) {
                list.push_back(
                    polynomial_condition(a.factors[at.index].to_expr(a.param), at.rel, {a.param}));
            } else {
                ex prod = 1;
                std::vector<ex> shown;
                for (size_t i = 0; i < at.factors.size(); ++i)
                    if (at.mult[i] % 2) {
                        shown.push_back(a.factors[at.factors[i]].to_expr(a.param));
                        prod *= shown.back();
                    }
                relation r = at.unit < 0 ? flipped(at.rel) : at.rel;
                condition cd;
                cd.lhs = prod;
                cd.rhs = 0;
                cd.rel = r;
                cd.text = product_text(shown, a.param) + " " + relation_text(r) + " 0";
                cd.latex = product_text(shown, a.param, true) + " " + relation_text(r) + " 0";
                list.push_back(cd);
            }
        }
        return list;
    };
    is_product.resize(atoms.size(), 0);
    // Plain atoms first (bounds and single factors read best); products only when needed.
    std::vector<std::vector<char>> plain = truth;
    for (size_t k = 0; k < plain.size(); ++k)
        if (is_product[k]) std::fill(plain[k].begin(), plain[k].end(), 0);
    cover c = minimal_cover(plain, stable, care, cost);
    if (!c.found) c = minimal_cover(truth, stable, care, cost);
    if (!c.found) {
        std::string text;
        for (const auto& r : a.ranges) text += (text.empty() ? "" : ", ") + range_text(a, r);
        condition d;
        d.text = a.ranges.size() == 1 ? text : "Or(" + text + ")";
        d.latex = d.text;
        out.conditions.push_back(d);
        out.form = "disjunction";
        out.reasoning.push_back(
            "The stable set is not a conjunction of inequalities in the critical values "
            "and factors; it is the union of the ranges.");
        return out;
    }
    out.minimal = c.minimal;
    out.conditions = render(c);
    bool uses_algebraic = false;
    for (int k : c.chosen) uses_algebraic = uses_algebraic || algebraic[k];
    if (uses_algebraic) {
        // The same without CRootOf bounds: polynomial inequalities only.
        std::vector<char> care2 = care;
        std::vector<std::vector<char>> truth2 = truth;
        for (size_t k = 0; k < truth2.size(); ++k)
            if (algebraic[k]) std::fill(truth2[k].begin(), truth2[k].end(), 0); // never qualifies
        cover c2 = minimal_cover(truth2, stable, care2, cost);
        if (c2.found) out.polynomial_form = render(c2);
    }
    out.reasoning.push_back(
        "Candidates: a bound at each exact critical value and a sign of each critical "
        "factor; kept: the fewest that hold on every stable cell and fail on every "
        "unstable one (" +
        std::to_string(ne) + " cells and critical values checked).");
    return out;
}

condition_result conditions_two_parameters(const two_parameter_analysis& a,
                                           const std::vector<ex>& first_column) {
    condition_result out;
    const std::vector<ex> params{a.k1, a.k2};
    size_t ne = a.cells.size();
    std::vector<char> care(ne), stable(ne);
    for (size_t e = 0; e < ne; ++e) {
        care[e] = a.cells[e].allowed;
        stable[e] = a.cells[e].stable;
    }
    if (a.never) {
        out.conditions.push_back(false_condition());
        out.reasoning.push_back("No cell of the decomposition is stable.");
        return out;
    }
    struct atom {
        std::vector<int> factors, mult;
        int unit = 1;
        relation rel;
        std::string origin;
    };
    std::vector<atom> atoms;
    std::vector<std::vector<char>> truth;
    std::vector<int> cost;
    auto total_degree = [&](const ex& f) {
        ex x = GiNaC::expand(f);
        int d = 0;
        if (GiNaC::is_a<GiNaC::add>(x)) {
            for (const auto& t : x) d = std::max(d, t.degree(a.k1) + t.degree(a.k2));
        } else {
            d = x.degree(a.k1) + x.degree(a.k2);
        }
        return d;
    };
    auto push = [&](atom at, int c) {
        std::vector<char> t(ne);
        for (size_t e = 0; e < ne; ++e) {
            int sg = at.unit;
            for (size_t i = 0; i < at.factors.size(); ++i)
                if (at.mult[i] % 2)
                    sg *= a.cells[e].signs[at.factors[i]];
                else if (a.cells[e].signs[at.factors[i]] == 0)
                    sg = 0;
            t[e] = holds(sg, at.rel);
        }
        // skip duplicates
        for (const auto& u : truth)
            if (u == t) return;
        atoms.push_back(at);
        truth.push_back(t);
        cost.push_back(c);
    };
    for (size_t i = 0; i < a.factors.size(); ++i)
        for (relation r : {relation::gt, relation::lt})
            push({{static_cast<int>(i)}, {1}, 1, r, "factor"}, 10 + 4 * total_degree(a.factors[i]));
    auto composite = [&](const ex& e, const std::string& origin) {
        if (e.is_zero()) return;
        std::vector<int> mult;
        numeric unit;
        auto fs = parameter_factors(e, params, &mult, &unit);
        atom at;
        at.rel = relation::gt;
        at.unit = unit.is_negative() ? -1 : 1;
        at.origin = origin;
        int c = 30;
        for (size_t i = 0; i < fs.size(); ++i) {
            int idx = -1;
            for (size_t j = 0; j < a.factors.size(); ++j)
                if (a.factors[j].is_equal(fs[i])) idx = static_cast<int>(j);
            if (idx < 0) return;
            at.factors.push_back(idx);
            at.mult.push_back(mult[i]);
            c += 4 * total_degree(fs[i]);
        }
        if (at.factors.empty()) return;
        push(at, c);
    };
    const ex& a0 = a.coeffs.front();
    for (size_t i = 1; i < a.coeffs.size(); ++i) composite(a.coeffs[i] * a0, "coefficient");
    for (size_t k = 0; k < a.minors.size(); ++k)
        composite((k % 2 == 0 ? a0 : ex(1)) * a.minors[k], "Hurwitz");
    if (!first_column.empty())
        for (size_t k = 1; k < first_column.size(); ++k) {
            ex nd = GiNaC::numer_denom(GiNaC::normal(first_column[k] * first_column[0]));
            composite(GiNaC::expand(nd.op(0) * nd.op(1)), "first column");
        }
    cover c = minimal_cover(truth, stable, care, cost);
    if (!c.found) {
        out.exact = false;
        out.reasoning.push_back(
            "No conjunction of the candidate inequalities describes the stable cells.");
        return out;
    }
    out.minimal = c.minimal;
    for (int k : c.chosen) {
        const atom& at = atoms[k];
        if (at.factors.size() == 1 && at.mult[0] == 1) {
            relation r = at.unit < 0 ? flipped(at.rel) : at.rel;
            out.conditions.push_back(polynomial_condition(a.factors[at.factors[0]], r, params));
            continue;
        }
        ex prod = 1;
        for (size_t i = 0; i < at.factors.size(); ++i)
            if (at.mult[i] % 2) prod *= a.factors[at.factors[i]];
        relation r = at.unit < 0 ? flipped(at.rel) : at.rel;
        if (!GiNaC::is_a<GiNaC::mul>(prod)) {
            out.conditions.push_back(polynomial_condition(prod, r, params));
            continue;
        }
        out.conditions.push_back(expression_condition(prod, r));
    }
    std::sort(out.conditions.begin(), out.conditions.end(),
              [](const condition& x, const condition& y) { return x.text.size() < y.text.size(); });
    out.reasoning.push_back(
        "Candidates: each boundary factor's sign, the coefficients' signs, the Hurwitz "
        "determinants and "
        "the first column, decided on " +
        std::to_string(ne) +
        " cells; kept: the fewest that hold on every stable cell and exclude every unstable one.");
    return out;
}

namespace {

// D * p with polynomial coefficients (D the lcm of the coefficients' denominators).
std::vector<ex> cleared_coefficients(const core::poly& p) {
    std::vector<ex> nums, dens;
    ex d = 1;
    for (const auto& c : p.coeffs()) {
        ex nd = GiNaC::numer_denom(GiNaC::normal(c));
        nums.push_back(GiNaC::expand(nd.op(0)));
        dens.push_back(GiNaC::expand(nd.op(1)));
        d = GiNaC::lcm(d, dens.back());
    }
    std::vector<ex> c;
    for (size_t i = 0; i < nums.size(); ++i) {
        ex q;
        if (!GiNaC::divide(d, dens[i], q)) q = GiNaC::normal(d / dens[i]);
        c.push_back(GiNaC::expand(nums[i] * q));
    }
    return c;
}

// A condition prod(factors) REL 0 (REL > or <) with the factors of known sign dropped.
struct lc_candidate {
    std::vector<ex> factors; // odd multiplicity, unknown sign
    relation rel = relation::gt;
    bool never = false; // no factor left and the sign is wrong: fails everywhere
    std::string text;   // as printed
};

std::string candidate_text(const lc_candidate& cd, const std::vector<ex>& params) {
    ex prod = 1;
    for (const auto& f : cd.factors) prod *= f;
    if (cd.factors.size() == 1) return polynomial_condition(prod, cd.rel, params).text;
    return core::to_text(prod) + " " + relation_text(cd.rel) + " 0";
}

// The conditions raw[i] > 0, factored; factors of known sign under the assumptions
// dropped (flipping the relation for a negative one), even powers of unknown sign kept as
// "!= 0" in `nonzero`. False when some raw[i] vanishes identically.
bool factored_candidates(const std::vector<ex>& raw, const std::vector<ex>& params,
                         const core::context& ctx, std::vector<lc_candidate>& cands,
                         std::vector<ex>& nonzero) {
    for (const auto& e : raw) {
        if (e.is_zero()) return false;
        std::vector<int> mult;
        numeric unit;
        auto fs = parameter_factors(e, params, &mult, &unit);
        lc_candidate cd;
        int sg = unit.is_negative() ? -1 : 1;
        for (size_t i = 0; i < fs.size(); ++i) {
            core::sign s = core::sign_of(fs[i], ctx);
            if (mult[i] % 2 == 0) {
                if (s != core::sign::positive && s != core::sign::negative &&
                    s != core::sign::nonzero) {
                    bool seen = false;
                    for (const auto& z : nonzero) seen = seen || z.is_equal(fs[i]);
                    if (!seen) nonzero.push_back(fs[i]);
                }
                continue;
            }
            if (s == core::sign::positive) continue;
            if (s == core::sign::negative) {
                sg = -sg;
                continue;
            }
            cd.factors.push_back(fs[i]);
        }
        cd.rel = sg > 0 ? relation::gt : relation::lt;
        if (cd.factors.empty()) {
            if (sg > 0) continue; // always true
            cd.never = true;
            cd.text = core::to_text(e) + " > 0";
        } else {
            cd.text = candidate_text(cd, params);
        }
        cands.push_back(cd);
    }
    return true;
}

// Conditions that cannot hold together by the signs alone: each strict condition
// prod f_i REL 0 fixes the parity of the number of negative factors among its f_i, a
// linear equation over GF(2) in "f_i < 0". Gaussian elimination finds an inconsistent
// combination; multiplied, those conditions say that a product of squares is negative.
// Returns the indices of such a combination (empty: consistent).
std::vector<size_t> sign_contradiction(const std::vector<lc_candidate>& cands) {
    std::vector<ex> vars;
    auto var_of = [&](const ex& f) {
        for (size_t i = 0; i < vars.size(); ++i)
            if (vars[i].is_equal(f)) return i;
        vars.push_back(f);
        return vars.size() - 1;
    };
    struct equation {
        std::vector<char> coeff; // over vars
        char rhs = 0;
        std::vector<char> used; // which candidates were added up
    };
    std::vector<equation> rows;
    for (size_t k = 0; k < cands.size(); ++k)
        for (const auto& f : cands[k].factors) var_of(f);
    for (size_t k = 0; k < cands.size(); ++k) {
        equation e;
        e.coeff.assign(vars.size(), 0);
        for (const auto& f : cands[k].factors) e.coeff[var_of(f)] ^= 1;
        e.rhs = cands[k].rel == relation::lt ? 1 : 0;
        e.used.assign(cands.size(), 0);
        e.used[k] = 1;
        rows.push_back(e);
    }
    size_t rank = 0;
    for (size_t v = 0; v < vars.size() && rank < rows.size(); ++v) {
        size_t piv = rank;
        while (piv < rows.size() && !rows[piv].coeff[v]) ++piv;
        if (piv == rows.size()) continue;
        std::swap(rows[rank], rows[piv]);
        for (size_t r = 0; r < rows.size(); ++r) {
            if (r == rank || !rows[r].coeff[v]) continue;
            for (size_t j = 0; j < vars.size(); ++j) rows[r].coeff[j] ^= rows[rank].coeff[j];
            rows[r].rhs ^= rows[rank].rhs;
            for (size_t j = 0; j < cands.size(); ++j) rows[r].used[j] ^= rows[rank].used[j];
        }
        ++rank;
    }
    for (size_t r = rank; r < rows.size(); ++r)
        if (rows[r].rhs) {
            std::vector<size_t> out;
            for (size_t j = 0; j < cands.size(); ++j)
                if (rows[r].used[j]) out.push_back(j);
            return out;
        }
    return {};
}

std::string list_text(const std::vector<std::string>& items) {
    std::string out;
    for (size_t i = 0; i < items.size(); ++i)
        out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
    return out;
}

condition_result never(const std::string& why) {
    condition_result out;
    out.minimal = true;
    out.conditions = {false_condition()};
    out.empty_reason = why;
    out.reasoning.push_back(why);
    return out;
}

// A Hurwitz determinant D_k (k <= n) that vanishes identically: for a0 != 0 the
// polynomial is never stable (Hurwitz: every D_k > 0). The why, or "".
std::string vanishing_minor(const std::vector<ex>& c, const std::vector<ex>& minors) {
    if (minors.empty() || !minors.back().is_zero()) return "";
    int k = static_cast<int>(minors.size());
    // prose (core/prose.h): the determinant as inline mathematics
    std::string plain = "D_" + std::to_string(k), latex = "\\Delta_{" + std::to_string(k) + "}";
    if (k == 2 && c.size() >= 4) {
        plain += " = a1*a2 - a0*a3 = (" + core::to_text(c[1]) + ")*(" + core::to_text(c[2]) +
                 ") - (" + core::to_text(c[0]) + ")*(" + core::to_text(c[3]) + ")";
        latex += " = a_1 a_2 - a_0 a_3 = \\left(" + core::to_latex(c[1]) + "\\right)\\left(" +
                 core::to_latex(c[2]) + "\\right) - \\left(" + core::to_latex(c[0]) +
                 "\\right)\\left(" + core::to_latex(c[3]) + "\\right)";
    }
    return "the Hurwitz determinant " + core::math(plain, latex) +
           " vanishes identically, and a stable polynomial has every Hurwitz determinant positive";
}

} // namespace

condition_result conditions_generic(const core::poly& p, const std::vector<ex>& params,
                                    const core::context& ctx) {
    condition_result out;
    out.minimal = false;
    int n = p.degree();
    const std::vector<ex> c = cleared_coefficients(p);
    const ex& a0 = c.front();

    // The Hurwitz determinants D_1 ... D_n in one fraction-free pass; the list stops at
    // one that vanishes identically.
    std::vector<ex> minors = hurwitz_minors(c);
    std::string why = vanishing_minor(c, minors);
    if (!why.empty()) return never(why);

    // Lienard-Chipart (a0 > 0 after normalising by a0's sign): D_(n-1), D_(n-3), ... > 0
    // together with either a_n, a_(n-2), ... > 0 or a_n, a_(n-1), a_(n-3), ... > 0.
    std::vector<ex> dets;
    for (int k = n - 1; k >= 1; k -= 2) {
        const ex& dk = minors[k - 1];
        dets.push_back(k % 2 ? dk * a0 : dk);
    }
    std::vector<ex> coeffs_a, coeffs_b;
    for (int i = n; i >= 1; i -= 2) coeffs_a.push_back(c[i] * a0);
    coeffs_b.push_back(c[n] * a0);
    for (int i = n - 1; i >= 1; i -= 2) coeffs_b.push_back(c[i] * a0);
    std::vector<lc_candidate> cands, cands_b;
    std::vector<ex> nonzero, nonzero_b;
    std::vector<ex> raw = dets, raw_b = dets;
    raw.insert(raw.end(), coeffs_a.begin(), coeffs_a.end());
    raw_b.insert(raw_b.end(), coeffs_b.begin(), coeffs_b.end());
    bool ok_a = factored_candidates(raw, params, ctx, cands, nonzero);
    bool ok_b = factored_candidates(raw_b, params, ctx, cands_b, nonzero_b);
    if (!ok_a || !ok_b)
        return never("a coefficient vanishes identically: a root at s = 0");
    auto weight = [](const std::vector<lc_candidate>& v) {
        size_t w = 0;
        for (const auto& x : v) w += 100 + x.factors.size();
        return w;
    };
    if (weight(cands_b) < weight(cands)) {
        cands = cands_b;
        nonzero = nonzero_b;
    }

    // Conditions that fail everywhere, or cannot hold together.
    for (const auto& cd : cands)
        if (cd.never)
            return never("the necessary condition " + cd.text +
                         " fails");
    std::vector<size_t> clash = sign_contradiction(cands);
    if (!clash.empty()) {
        std::vector<std::string> shown;
        for (size_t k : clash) shown.push_back(cands[k].text);
        return never(
            "the Lienard-Chipart conditions " + list_text(shown) +
            " cannot hold together: multiplied, they say that a product of squares is " +
            "negative");
    }
    if (cands.empty() && nonzero.empty())
        out.reasoning.push_back("The assumptions imply every Lienard-Chipart condition.");

    // Single-factor conditions first; then a product is dropped when each of its factors
    // has a known sign under the kept single-factor conditions (as assumptions).
    std::sort(cands.begin(), cands.end(), [](const lc_candidate& x, const lc_candidate& y) {
        return x.factors.size() < y.factors.size();
    });
    std::vector<lc_candidate> kept;
    core::context scratch = ctx;
    for (const auto& cd : cands) {
        // known sign of each factor in the scratch context
        int sg = cd.rel == relation::gt ? 1 : -1;
        bool decided = true;
        for (const auto& f : cd.factors) {
            core::sign s = core::sign_of(f, scratch);
            if (s == core::sign::positive) continue;
            if (s == core::sign::negative) {
                sg = -sg;
                continue;
            }
            // the same factor already required with a sign
            bool found = false;
            for (const auto& k : kept)
                if (k.factors.size() == 1 && k.factors[0].is_equal(f)) {
                    found = true;
                    if (k.rel == relation::lt) sg = -sg;
                }
            if (!found) decided = false;
        }
        if (decided && sg > 0) continue; // implied
        if (decided)
            return never("the condition " + cd.text + " contradicts the others: " +
                         "its factors' signs are fixed by them");
        bool dup = false;
        for (const auto& k : kept)
            dup = dup || (k.factors.size() == cd.factors.size() && k.rel == cd.rel &&
                          std::equal(k.factors.begin(), k.factors.end(), cd.factors.begin(),
                                     [](const ex& x, const ex& y) { return x.is_equal(y); }));
        if (dup) continue;
        kept.push_back(cd);
        if (cd.factors.size() == 1) {
            try {
                scratch.add_assumption({cd.factors[0], cd.rel, "derived"});
            } catch (const input_error&) {
                return never("the condition " + cd.text + " contradicts the assumptions");
            }
        }
    }
    for (const auto& k : kept) {
        ex prod = 1;
        for (const auto& f : k.factors) prod *= f;
        if (k.factors.size() == 1) {
            out.conditions.push_back(polynomial_condition(prod, k.rel, params));
        } else {
            condition cd;
            cd.lhs = prod;
            cd.rhs = 0;
            cd.rel = k.rel;
            cd.text = core::to_text(prod) + " " + relation_text(k.rel) + " 0";
            cd.latex = core::to_latex(prod) + " " + relation_text(k.rel) + " 0";
            out.conditions.push_back(cd);
        }
    }
    for (const auto& z : nonzero)
        out.conditions.push_back(polynomial_condition(z, relation::ne, params));
    out.reasoning.push_back(
        "Lienard-Chipart conditions (coefficients of one sign, every other Hurwitz "
        "determinant positive), factored; factors of known sign and conditions implied "
        "by the single-factor ones dropped. Exact; not proven minimal.");
    return out;
}

} // namespace sdomain::stability
