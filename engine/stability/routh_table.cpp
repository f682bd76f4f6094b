#include "stability/routh_table.h"

#include "core/deadline.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/radicals.h"


namespace sdomain::stability {

using GiNaC::ex;
using GiNaC::numeric;

const GiNaC::symbol& epsilon_symbol() {
    static const GiNaC::symbol eps("epsilon");
    return eps;
}

ex shown_entry(const ex& e) {
    return e.has(epsilon_symbol()) ? GiNaC::expand(e) : e;
}

void epsilon_limit(const ex& e, ex& coeff, int& order) {
    const ex& eps = epsilon_symbol();
    if (!e.has(eps)) {
        coeff = e;
        order = 0;
        return;
    }
    ex nd = GiNaC::numer_denom(e);
    ex n = GiNaC::expand(nd.op(0)), d = GiNaC::expand(nd.op(1));
    int ln = n.ldegree(eps), ld = d.ldegree(eps);
    coeff = GiNaC::normal(n.coeff(eps, ln) / d.coeff(eps, ld));
    order = ln - ld;
}

long entry_size(const ex& e, long limit) {
    if (GiNaC::is_a<numeric>(e)) {
        const numeric& x = GiNaC::ex_to<numeric>(e);
        if (!x.is_rational()) return 1;
        return 1 + (x.numer().int_length() + x.denom().int_length()) / 64;
    }
    long n = 1;
    for (size_t i = 0; i < e.nops() && n <= limit; ++i) n += entry_size(e.op(i), limit - n);
    return n;
}

namespace {

int strict_sign(core::sign s) {
    if (s == core::sign::positive) return 1;
    if (s == core::sign::negative) return -1;
    return 0;
}

} // namespace

std::string routh_entry_name(int row_index, int j) {
    if (row_index == 0) return "a" + std::to_string(2 * j);
    if (row_index == 1) return "a" + std::to_string(2 * j + 1);
    int letter = row_index - 2;
    if (letter < 24) return std::string(1, static_cast<char>('b' + letter)) + std::to_string(j + 1);
    return "r" + std::to_string(row_index) + "_" + std::to_string(j + 1);
}

namespace {

int row_length(int power) {
    return power / 2 + 1;
}

// Roots of an auxiliary polynomial A(s): even (or s times even), so with u = s^2 it is a
// polynomial B(u); the roots are s = +-sqrt(u) for the roots u of B.
void auxiliary_roots(const core::poly& a, const core::context& ctx, special_case& sc) {
    const ex& s = ctx.s();
    if (a.to_expr(s).has(epsilon_symbol())) return;
    if (a.is_rational()) {
        sc.auxiliary_roots = core::find_roots(a, ctx);
        sc.auxiliary_solved = sc.auxiliary_roots.complete;
        return;
    }
    int n = a.degree();
    int z = a.zero_root_multiplicity();
    std::vector<ex> b; // B(u), highest power first
    for (int k = n; k >= z; k -= 2) b.push_back(a.coeff(k));
    core::poly bu(b);
    if (bu.degree() > 2) return; // no closed form with symbolic coefficients
    core::root_set rs;
    auto add = [&](const ex& v, int mult) {
        core::root r;
        r.value = v;
        r.multiplicity = mult;
        rs.roots.push_back(r);
    };
    if (z > 0) add(0, z);
    std::vector<ex> us;
    if (bu.degree() == 1)
        us.push_back(GiNaC::normal(-bu.coeff(0) / bu.coeff(1)));
    else if (bu.degree() == 2)
        us = core::quadratic_roots(bu.coeff(2), bu.coeff(1), bu.coeff(0), ctx);
    for (const ex& u : us) {
        ex r;
        if (core::known_negative(u, ctx))
            r = GiNaC::I * core::sqrt_simplified(GiNaC::expand(-u), ctx);
        else
            r = core::sqrt_simplified(u, ctx);
        add(r, 1);
        add(-r, 1);
    }
    sc.auxiliary_roots = rs;
    sc.auxiliary_solved = true;
}

// A one-entry row s^1 that is 0 is a whole row of zeros: its auxiliary polynomial from the
// row above (e2 s^2 + e3), solved, and whether it repeats an earlier zero row's roots.
void whole_zero_row(const routh_table& t, size_t r, const core::context& ctx, special_case& sc) {
    const ex& s = ctx.s();
    const routh_row& above = t.rows[r - 1];
    std::vector<ex> a(above.power + 1, ex(0));
    for (size_t j = 0; j < above.entries.size(); ++j) a[2 * j] = above.entries[j];
    core::poly A(a);
    if (A.to_expr(s).has(epsilon_symbol())) return;
    sc.whole_row = true;
    sc.auxiliary = A.to_expr(s);
    sc.auxiliary_derivative = A.derivative().to_expr(s);
    auxiliary_roots(A, ctx, sc);
    for (const auto& before : t.special) {
        if (before.kind != special_kind::zero_row) continue;
        ex q;
        try {
            if (GiNaC::divide(GiNaC::expand(before.auxiliary), GiNaC::expand(sc.auxiliary), q))
                sc.repeats_earlier = true;
        } catch (const std::exception&) {
        }
    }
}

} // namespace

routh_table build_routh_table(const core::poly& p, const core::context& ctx,
                              bool parametric_signs, const routh_table_limits& limits) {
    if (p.is_zero()) throw input_error("the zero polynomial has no Routh array");
    routh_table t;
    t.p = p;
    const ex& s = ctx.s();
    const ex& eps = epsilon_symbol();
    int n = p.degree();

    // The first two rows: the coefficients.
    for (int r = 0; r < 2 && r <= n; ++r) {
        routh_row row;
        row.power = n - r;
        row.kind = row_kind::coefficients;
        for (int j = 0; j < row_length(row.power); ++j) {
            int idx = 2 * j + r; // a_idx
            row.entries.push_back(idx <= n ? p.coeffs()[idx] : ex(0));
            row.names.push_back(routh_entry_name(r, j));
        }
        t.rows.push_back(row);
    }

    // Replace a zero row / a zero first element of row `r` (index into t.rows).
    auto special = [&](size_t r) {
        routh_row& row = t.rows[r];
        bool all_zero = true;
        for (const auto& e : row.entries) all_zero = all_zero && e.is_zero();
        // A computed row of one entry (s^1) that is 0 is a zero first element (the course:
        // s^3 + 2s^2 + s + 2, "0 -> epsilon"); the polynomial's own second row all zero
        // (an even polynomial, p(s) = p(-s), e.g. 2s^2 - 24) is a zero row: p is its own
        // auxiliary polynomial.
        if (all_zero && (row.power != 1 || r == 1)) {
            // The auxiliary polynomial from the row above, A(s), and dA/ds.
            const routh_row& above = t.rows[r - 1];
            int m = above.power;
            std::vector<ex> a(m + 1, ex(0));
            for (size_t j = 0; j < above.entries.size(); ++j) a[2 * j] = above.entries[j];
            core::poly A(a);
            special_case sc;
            sc.power = row.power;
            sc.kind = special_kind::zero_row;
            sc.auxiliary = A.to_expr(s);
            sc.auxiliary_derivative = A.derivative().to_expr(s);
            auxiliary_roots(A, ctx, sc);
            row.computed = row.entries;
            for (size_t j = 0; j < row.entries.size(); ++j) {
                int k = m - 2 * static_cast<int>(j);
                row.entries[j] =
                    j < above.entries.size() ? GiNaC::expand(k * above.entries[j]) : ex(0);
            }
            row.kind = row_kind::derivative;
            t.special.push_back(sc);
        } else if (row.entries[0].is_zero()) {
            special_case sc;
            sc.power = row.power;
            sc.kind = special_kind::zero_first_element;
            if (all_zero) whole_zero_row(t, r, ctx, sc);
            row.computed = row.entries;
            row.entries[0] = eps;
            row.kind = row_kind::epsilon;
            t.uses_epsilon = true;
            t.special.push_back(sc);
        }
    };

    long total = 0; // the size of the entries computed so far (limits.table)
    if (n >= 1) special(1);
    for (int power = n - 2; power >= 0; --power) {
        core::check_deadline(); // one row of symbolic entries can take long
        const routh_row& A = t.rows[t.rows.size() - 2];
        const routh_row& B = t.rows.back();
        routh_row row;
        row.power = power;
        row.kind = row_kind::computed;
        int ri = static_cast<int>(t.rows.size());
        const ex& b0 = B.entries[0];
        const ex& a0 = A.entries[0];
        for (int j = 0; j < row_length(power); ++j) {
            ex aj = static_cast<size_t>(j + 1) < A.entries.size() ? A.entries[j + 1] : ex(0);
            ex bj = static_cast<size_t>(j + 1) < B.entries.size() ? B.entries[j + 1] : ex(0);
            // b_j = (a1 a_{2j} - a0 a_{2j+1}) / a1: one normal() per new entry
            row.entries.push_back(GiNaC::normal((b0 * aj - a0 * bj) / b0));
            row.names.push_back(routh_entry_name(ri, j));
        }
        t.rows.push_back(row);
        special(t.rows.size() - 1);
        bool too_big = false;
        for (const auto& e : t.rows.back().entries) {
            long size = entry_size(e, limits.entry);
            too_big = too_big || size > limits.entry;
            total += size;
        }
        bool too_large = total > limits.table;
        if ((too_big || too_large) && power > 0) {
            t.truncated = true;
            t.truncated_by_total = too_large && !too_big;
            t.truncated_at = power;
            break;
        }
    }

    // The first column, its epsilon limits and signs.
    for (const auto& row : t.rows) {
        first_column_entry f;
        f.power = row.power;
        f.value = row.entries[0];
        epsilon_limit(f.value, f.sign_expr, f.epsilon_order);
        f.limit = f.sign_expr * GiNaC::pow(eps, f.epsilon_order);
        if (f.value.is_equal(eps))
            f.sign = core::sign::positive; // epsilon > 0
        else if (parametric_signs || !core::has_symbol(f.sign_expr))
            f.sign = core::sign_of(f.sign_expr, ctx);
        t.first_column.push_back(f);
    }
    update_signs(t);
    return t;
}

void update_signs(routh_table& t) {
    int n = t.p.degree();
    int computed = static_cast<int>(t.first_column.size()) - 1;
    for (auto& sc : t.special) {
        if (sc.kind != special_kind::zero_first_element) continue;
        int idx = n - sc.power;
        if (idx - 1 >= 0) sc.sign_above = strict_sign(t.first_column[idx - 1].sign);
        if (idx + 1 <= computed) sc.sign_below = strict_sign(t.first_column[idx + 1].sign);
    }
    int changes = 0, last = 0;
    bool known = true;
    for (const auto& f : t.first_column) {
        int sg = strict_sign(f.sign);
        if (sg == 0) {
            known = false;
            break;
        }
        if (last != 0 && sg != last) ++changes;
        last = sg;
    }
    t.sign_changes.reset();
    if (known && !t.truncated) t.sign_changes = changes;
}

} // namespace sdomain::stability
