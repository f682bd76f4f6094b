#include "stability/routh.h"

#include "stability/hidden_modes.h"
#include "stability/hurwitz.h"
#include "stability/one_parameter.h"
#include "stability/two_parameter.h"

#include "core/refusals.h"
#include "core/expr_util.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/qpoly.h"
#include "core/sign.h"
#include "core/transfer_function.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <functional>
#include <map>

namespace sdomain::stability {

using core::math_line;
using core::qpoly;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

// Display-only symbols (z after a shift), never mixed with the context's symbols.
const GiNaC::symbol& display_symbol(const std::string& name) {
    static std::map<std::string, GiNaC::symbol> made;
    auto it = made.find(name);
    if (it == made.end()) it = made.emplace(name, GiNaC::symbol(name)).first;
    return it->second;
}

bool has_imaginary(const ex& e) {
    if (GiNaC::is_a<numeric>(e)) return !GiNaC::ex_to<numeric>(e).is_real();
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_imaginary(e.op(i))) return true;
    return false;
}

std::string text(const ex& e) {
    return core::to_text(e);
}

bool wrap_sigma(const ex& e) {
    if (GiNaC::is_a<GiNaC::add>(e)) return true;
    std::string t = core::to_text(e);
    return !t.empty() && t[0] == '-';
}
std::string sigma_text(const ex& e) {
    return wrap_sigma(e) ? "(" + core::to_text(e) + ")" : core::to_text(e);
}
std::string sigma_latex(const ex& e) {
    return wrap_sigma(e) ? "\\left(" + core::to_latex(e) + "\\right)" : core::to_latex(e);
}

bool needs_parens(const ex& e) {
    if (GiNaC::is_a<GiNaC::add>(e)) return true;
    if (GiNaC::is_a<numeric>(e)) {
        const numeric& n = GiNaC::ex_to<numeric>(e);
        return n.is_negative() || !n.is_integer();
    }
    std::string t = core::to_text(e);
    return !t.empty() && (t[0] == '-' || t.find('/') != std::string::npos);
}
std::string par_text(const ex& e) {
    return needs_parens(e) ? "(" + core::to_text(e) + ")" : core::to_text(e);
}
std::string par_latex(const ex& e) {
    return needs_parens(e) ? "\\left(" + core::to_latex(e) + "\\right)" : core::to_latex(e);
}

// a0 -> a_{0}, b1 -> b_{1}, r27_1 -> r_{27,1}
std::string name_latex(const std::string& n) {
    size_t us = n.find('_');
    if (us != std::string::npos)
        return n.substr(0, 1) + "_{" + n.substr(1, us - 1) + "," + n.substr(us + 1) + "}";
    return n.substr(0, 1) + "_{" + n.substr(1) + "}";
}

std::string power_text(const ex& var, int k) {
    return k == 1 ? core::to_text(var) : core::power_text(var, k);
}
std::string power_latex(const ex& var, int k) { return core::power_latex(var, k); }

number_view view_of(const real_number& x, const ex& param) {
    number_view v;
    v.text = root_text(x, param);
    v.latex = root_latex(x, param);
    v.value = x.approx;
    v.algebraic = !x.has_exact;
    if (v.algebraic) {
        v.polynomial = polynomial_in(x.root.p, param);
        v.interval_lo = core::to_text(x.root.lo);
        v.interval_hi = core::to_text(x.root.hi);
    }
    return v;
}

std::string counts_text(const root_counts& c) {
    return std::to_string(c.rhp) + " in the right half-plane, " + std::to_string(c.lhp) +
           " in the left half-plane, " + std::to_string(c.jw) + " on the imaginary axis";
}

const char* sign_word(core::sign s) {
    switch (s) {
    case core::sign::positive:
        return "+";
    case core::sign::negative:
        return "-";
    case core::sign::zero:
        return "0";
    default:
        return "?";
    }
}

// The exact set of signs of e over the allowed values of the one parameter (cells and
// critical values where e is defined); unknown when e is not rational over Q.
core::sign sign_over(const ex& e, one_parameter_analysis& a) {
    qpoly num, den;
    bool over_q = core::rational_or(
        [&] {
            ex nd = GiNaC::numer_denom(GiNaC::normal(e));
            num = qpoly::from_expr(nd.op(0), a.param);
            den = qpoly::from_expr(nd.op(1), a.param);
            return true;
        },
        [] { return false; });
    if (!over_q) return core::sign::unknown;
    unsigned mask = 0; // 1 negative, 2 zero, 4 positive
    auto add = [&](int sn, int sd) {
        if (sd == 0) return;
        int sg = sn * sd;
        mask |= sg < 0 ? 1u : sg == 0 ? 2u : 4u;
    };
    for (const auto& c : a.cells)
        if (c.allowed) add(num.sign_at(c.sample), den.sign_at(c.sample));
    for (auto& c : a.critical)
        if (c.allowed) add(sign_at(num, c.at), sign_at(den, c.at));
    switch (mask) {
    case 1:
        return core::sign::negative;
    case 2:
        return core::sign::zero;
    case 3:
        return core::sign::nonpositive;
    case 4:
        return core::sign::positive;
    case 5:
        return core::sign::nonzero;
    case 6:
        return core::sign::nonnegative;
    default:
        return core::sign::unknown;
    }
}

// The condition "ratio > 0" of a first-column entry, factored, with the factors of known
// sign dropped (for the derivation and `candidate_conditions`).
// The factors of a polynomial in the parameters: by the one-parameter analysis' critical
// factors when there is one (no new factorisation), else by GiNaC's factor().
using factorizer = std::function<std::vector<ex>(const ex&, std::vector<int>&, numeric&)>;

condition first_column_condition(const ex& ratio,
                                   const std::function<core::sign(const ex&)>& sign_of,
                                   const factorizer& factors_of, const std::vector<ex>& params) {
    ex nd = GiNaC::numer_denom(GiNaC::normal(ratio));
    int sg = 1;
    ex kept_num = 1, kept_den = 1;
    int kept = 0;
    for (int part = 0; part < 2; ++part) {
        std::vector<int> mult;
        numeric unit;
        auto fs = factors_of(nd.op(part), mult, unit);
        if (unit.is_negative()) sg = -sg;
        for (size_t i = 0; i < fs.size(); ++i) {
            if (mult[i] % 2 == 0) continue;
            core::sign s = sign_of(fs[i]);
            if (s == core::sign::positive) continue;
            if (s == core::sign::negative) {
                sg = -sg;
                continue;
            }
            (part == 0 ? kept_num : kept_den) *= fs[i];
            ++kept;
        }
    }
    if (kept == 0) {
        condition c;
        c.text = c.latex = sg > 0 ? "True" : "False";
        return c;
    }
    core::relation rel = sg > 0 ? core::relation::gt : core::relation::lt;
    if (kept == 1) return polynomial_condition(kept_num * kept_den, rel, params);
    return expression_condition(kept_den.is_equal(1) ? kept_num : kept_num / kept_den, rel);
}

// --- the derivation --------------------------------------------------------------------

// Row labels and entry names as inline mathematics: s^3, s^1 (never a bare s), a_0, b_1.
std::string row_math(const ex& var, int k) {
    return core::math(core::to_text(var) + "^" + std::to_string(k), core::power_latex(var, k));
}

// The rule of an entry, e.g. b1 = (a1*a2 - a0*a3)/a1, in both spellings.
struct entry_rule {
    std::string plain, latex;
};
entry_rule rule_of(const std::string& name, const std::string& b0, const std::string& aj,
                   const std::string& a0, const std::string& bj) {
    return {name + " = (" + b0 + "*" + aj + " - " + a0 + "*" + bj + ")/" + b0,
            name_latex(name) + " = \\frac{" + name_latex(b0) + " " + name_latex(aj) + " - " +
                name_latex(a0) + " " + name_latex(bj) + "}{" + name_latex(b0) + "}"};
}

// The entry as the 2x2 determinant of the two rows above it, over the row's first element
// with a minus sign: b1 = -(1/a1) |a0 a2; a1 a3|.
entry_rule determinant_of(const std::string& b0, const std::string& aj, const std::string& a0,
                          const std::string& bj) {
    return {"-(1/" + b0 + ")*|" + a0 + " " + aj + "; " + b0 + " " + bj + "|",
            "-\\frac{1}{" + name_latex(b0) + "}\\begin{vmatrix} " + name_latex(a0) + " & " + name_latex(aj) +
                " \\\\ " + name_latex(b0) + " & " + name_latex(bj) + " \\end{vmatrix}"};
}

// The roots of an auxiliary polynomial in the course's form: s = ±j, s = ±1, s = ±5j.
entry_rule pairs_of(const core::root_set& rs, const ex& var) {
    std::vector<std::string> plain, latex;
    for (const auto& rt : rs.roots) {
        ex v = GiNaC::evalf(rt.value);
        double re = 0, im = 0;
        if (GiNaC::is_a<numeric>(v)) {
            re = GiNaC::ex_to<numeric>(v).real().to_double();
            im = GiNaC::ex_to<numeric>(v).imag().to_double();
        }
        bool zero = rt.value.is_zero();
        if (!zero && !(im > 0 || (im == 0 && re > 0))) continue; // its partner -r is shown
        std::string mult = rt.multiplicity > 1 ? " (x" + std::to_string(rt.multiplicity) + ")" : "";
        std::string mult_l =
            rt.multiplicity > 1 ? "\\ (\\times " + std::to_string(rt.multiplicity) + ")" : "";
        plain.push_back((zero ? "0" : "±" + core::to_display(rt.value)) + mult);
        latex.push_back((zero ? "0" : "\\pm " + core::to_latex(rt.value)) + mult_l);
    }
    std::string p = core::to_text(var) + " = ", l = core::to_latex(var) + " = ";
    for (size_t i = 0; i < plain.size(); ++i) {
        p += (i ? ", " : "") + plain[i];
        l += (i ? ",\\ " : "") + latex[i];
    }
    return {p, l};
}
std::string pairs_math(const core::root_set& rs, const ex& var) {
    entry_rule x = pairs_of(rs, var);
    return core::math(x.plain, x.latex);
}

// "p(s) = 2*s^2 + 2" as inline mathematics.
std::string auxiliary_math(const ex& aux, const ex& var, const std::string& tail = "") {
    std::string v = core::to_text(var);
    return core::math("p(" + v + ") = " + polynomial_text(aux, var) + tail,
                      "p(" + core::to_latex(var) + ") = " + polynomial_latex(aux, var) + tail);
}

void steps_necessary(routh_result& r) {
    const core::poly& p = r.polynomial;
    int n = p.degree();
    core::step& st = r.steps.add(
        "Necessary condition",
        "A stable polynomial has every power present and all coefficients of one sign.");
    math_line l;
    for (int i = 0; i <= n; ++i) {
        if (i) l.note(",  ", ",\\quad ");
        l.note("a" + std::to_string(i) + " = ", "a_{" + std::to_string(i) + "} = ")
            << p.coeffs()[i];
    }
    st.math.push_back(l);
    std::string verdict;
    if (!r.missing_powers.empty()) {
        verdict = r.missing_powers.size() == 1 ? "Missing power:" : "Missing powers:";
        for (size_t i = 0; i < r.missing_powers.size(); ++i)
            verdict += (i ? ", " : " ") + row_math(r.variable, r.missing_powers[i]);
        verdict += ".";
    }
    if (r.coefficient_sign_change && *r.coefficient_sign_change)
        verdict += std::string(verdict.empty() ? "" : " ") + "The coefficients change sign.";
    const std::string a0 = core::math("a0", "a_0");
    if (r.necessary) {
        if (*r.necessary)
            verdict = "All coefficients are present and of one sign: the condition holds; the "
                      "Routh array decides.";
        else if (r.parameters.empty())
            verdict += " The necessary condition fails: the polynomial is not stable (the array "
                       "below counts the roots).";
        else
            verdict += " The necessary condition fails for every value of the parameters that "
                       "keeps the degree (where " +
                       core::math("a0 = 0", "a_0 = 0") +
                       " the polynomial of lower degree is decided below).";
    } else {
        verdict += std::string(verdict.empty() ? "" : " ") +
                   "The signs depend on the parameters: all coefficients must have the sign of " +
                   a0 + ".";
    }
    st.text += " " + verdict;
}

// A row of the array as one formula line: "s^3:  1   24   -25".
math_line row_line(const ex& var, int power, const std::vector<ex>& entries) {
    math_line l;
    l.note(core::to_text(var) + "^" + std::to_string(power) + ":  ",
           core::power_latex(var, power) + ":\\quad ");
    for (size_t j = 0; j < entries.size(); ++j) {
        if (j) l.note("   ", "\\quad ");
        l << shown_entry(entries[j]);
    }
    return l;
}

void step_first_rows(routh_result& r) {
    const routh_table& t = r.table;
    const ex& var = r.variable;
    std::string text = "Row " + row_math(var, t.rows[0].power) + " holds " +
                       core::math("a0, a2, a4, ...", "a_0, a_2, a_4, \\ldots");
    if (t.rows.size() > 1)
        text += "; row " + row_math(var, t.rows[1].power) + " holds " +
                core::math("a1, a3, a5, ...", "a_1, a_3, a_5, \\ldots");
    std::string title = t.rows.size() > 1 ? "Rows " + row_math(var, t.rows[0].power) + " and " +
                                                row_math(var, t.rows[1].power)
                                          : "Row " + row_math(var, t.rows[0].power);
    core::step& st = r.steps.add(title, text);
    for (size_t r0 = 0; r0 < std::min<size_t>(2, t.rows.size()); ++r0)
        st.math.push_back(row_line(var, t.rows[r0].power,
                                   t.rows[r0].computed.empty() ? t.rows[r0].entries
                                                               : t.rows[r0].computed));
}

void step_computed_row(routh_result& r, size_t ri) {
    const routh_table& t = r.table;
    const routh_row& row = t.rows[ri];
    const routh_row& A = t.rows[ri - 2];
    const routh_row& B = t.rows[ri - 1];
    int ia = static_cast<int>(ri) - 2, ib = static_cast<int>(ri) - 1;
    entry_rule rule = rule_of(row.names[0], B.names[0], routh_entry_name(ia, 1), A.names[0],
                              routh_entry_name(ib, 1));
    // inline, the rule is written on one line: b_1 = (a_1 a_2 - a_0 a_3)/a_1
    const std::string inline_latex =
        name_latex(row.names[0]) + " = (" + name_latex(B.names[0]) + " " +
        name_latex(routh_entry_name(ia, 1)) + " - " + name_latex(A.names[0]) + " " +
        name_latex(routh_entry_name(ib, 1)) + ")/" + name_latex(B.names[0]);
    core::step& st = r.steps.add("Row " + row_math(r.variable, row.power),
                                 "Each entry from the two rows above, as " +
                                     core::math(rule.plain, inline_latex) + ".");
    const std::vector<ex>& vals = row.computed.empty() ? row.entries : row.computed;
    for (size_t j = 0; j < vals.size(); ++j) {
        ex aj = j + 1 < A.entries.size() ? A.entries[j + 1] : ex(0);
        ex bj = j + 1 < B.entries.size() ? B.entries[j + 1] : ex(0);
        if (aj.is_zero() && bj.is_zero() && j > 0) continue;
        std::string an = routh_entry_name(ia, static_cast<int>(j) + 1);
        std::string bn = routh_entry_name(ib, static_cast<int>(j) + 1);
        entry_rule e = rule_of(row.names[j], B.names[0], an, A.names[0], bn);
        entry_rule det = determinant_of(B.names[0], an, A.names[0], bn);
        const ex b0 = shown_entry(B.entries[0]), a0 = shown_entry(A.entries[0]);
        // b1 = -(1/a1)|a0 a2; a1 a3| = (a1*a2 - a0*a3)/a1 = ...: the 2x2 determinant of the
        // two rows above, then the course's fraction
        auto after_name = [](const std::string& rule, const std::string& with) {
            size_t eq = rule.find(" = ");
            return eq == std::string::npos ? rule : rule.substr(0, eq + 3) + with + " = " + rule.substr(eq + 3);
        };
        e = {after_name(e.plain, det.plain), after_name(e.latex, det.latex)};
        math_line l;
        l.note(e.plain + " = (" + par_text(b0) + "*" + par_text(shown_entry(aj)) + " - " +
                   par_text(a0) + "*" + par_text(shown_entry(bj)) + ")/" + par_text(b0) + " = ",
               e.latex + " = \\frac{" + par_latex(b0) + " \\cdot " + par_latex(shown_entry(aj)) +
                   " - " + par_latex(a0) + " \\cdot " + par_latex(shown_entry(bj)) + "}{" +
                   core::to_latex(b0) + "} = ")
            << shown_entry(vals[j]);
        st.math.push_back(l);
    }
}

// An earlier zero row (before power `power`) of the array.
bool zero_row_before(const routh_table& t, int power) {
    for (const auto& sc : t.special)
        if (sc.kind == special_kind::zero_row && sc.power > power) return true;
    return false;
}

void step_zero_first_element(routh_result& r, const routh_row& row, const special_case& sc) {
    const ex& var = r.variable;
    std::string text;
    if (row.entries.size() > 1)
        text = "The first element is 0 and the rest of the row is not: replace 0 by " +
               core::math("epsilon", "\\varepsilon") + " (a small positive number) and continue.";
    else if (sc.whole_row && zero_row_before(r.table, sc.power))
        text = "The only element is 0: a second row of zeros, with the auxiliary polynomial " +
               auxiliary_math(sc.auxiliary, var) + " from row " + row_math(var, sc.power + 1) +
               ". As for a one-element row, replace 0 by " + core::math("epsilon", "\\varepsilon") +
               " (a small positive number) and continue.";
    else
        text = "The only element is 0: replace it by " + core::math("epsilon", "\\varepsilon") +
               " (a small positive number) and continue.";
    core::step& st = r.steps.add("Row " + row_math(var, row.power) + ": a zero first element", text);
    st.math.push_back(row_line(var, row.power, row.entries));
}

void step_zero_row(routh_result& r, const routh_row& row, const special_case& sc) {
    const ex& var = r.variable;
    std::string v = core::to_text(var), vl = core::to_latex(var);
    core::step& st = r.steps.add(
        "Row " + row_math(var, row.power) + ": a row of zeros",
        "The auxiliary polynomial " + core::math("p(" + v + ")", "p(" + vl + ")") +
            " comes from the row above; the zero row is replaced by the coefficients of " +
            core::math("dp/d" + v, "\\frac{dp}{d" + vl + "}") + ". The roots of " +
            core::math("p(" + v + ")", "p(" + vl + ")") + " are roots of " +
            core::math("A(" + v + ")", "A(" + vl + ")") + ", symmetric about the origin.");
    math_line a, d;
    a.note("p(" + v + ") = " + polynomial_text(sc.auxiliary, var),
           "p(" + vl + ") = " + polynomial_latex(sc.auxiliary, var));
    d.note("dp/d" + v + " = " + polynomial_text(sc.auxiliary_derivative, var),
           "\\frac{dp}{d" + vl + "} = " + polynomial_latex(sc.auxiliary_derivative, var));
    st.math.push_back(a);
    st.math.push_back(d);
    st.math.push_back(row_line(var, row.power, row.entries));
    if (sc.auxiliary_solved) {
        math_line rl;
        rl.note("p(" + v + ") = 0:  ", "p(" + vl + ") = 0:\\quad ");
        entry_rule pm = pairs_of(sc.auxiliary_roots, var);
        rl.note(pm.plain, pm.latex);
        st.math.push_back(rl);
    }
}

void steps_table(routh_result& r) {
    const routh_table& t = r.table;
    if (t.rows.empty()) return;
    step_first_rows(r);
    for (size_t ri = 1; ri < t.rows.size(); ++ri) {
        const routh_row& row = t.rows[ri];
        if (ri >= 2) step_computed_row(r, ri);
        for (const auto& sc : t.special) {
            if (sc.power != row.power) continue;
            if (sc.kind == special_kind::zero_first_element)
                step_zero_first_element(r, row, sc);
            else
                step_zero_row(r, row, sc);
        }
    }
}

// What the signs around an epsilon say, with the pair of roots from the row above when the
// epsilon stands for a whole row of zeros (the course: "a pair of roots s = ±j").
std::string epsilon_verdict(const routh_result& r, const special_case& sc) {
    const ex& var = r.variable;
    std::string where = " (row " + row_math(var, sc.power) + ")";
    std::string eps = core::math("epsilon", "\\varepsilon");
    if (sc.sign_above == 0 || sc.sign_below == 0)
        return "The signs around " + eps + where + " depend on the parameters.";
    if (sc.sign_above != sc.sign_below)
        return "The signs above and below " + eps + where + " differ: roots with positive real parts.";
    std::string w = "The signs above and below " + eps + where + " agree: a pair of imaginary roots";
    if (!sc.whole_row || !sc.auxiliary_solved) return w + ".";
    w += ", from the row above: " + auxiliary_math(sc.auxiliary, var, " = 0") + ", " +
         pairs_math(sc.auxiliary_roots, var) + ".";
    if (sc.repeats_earlier)
        w += " They are roots of the first auxiliary polynomial as well: repeated roots on the "
             "imaginary axis, so the response grows without bound (not marginally stable).";
    return w;
}

// The signs of the first column as a formula: "+ ? ? ? ?".
math_line signs_line(const routh_table& t) {
    math_line sg;
    sg.note("signs: ", "\\text{signs: }");
    for (size_t i = 0; i < t.first_column.size(); ++i)
        sg.note(std::string(i ? " " : "") + sign_word(t.first_column[i].sign),
                std::string(i ? "\\ " : "") + sign_word(t.first_column[i].sign));
    return sg;
}

bool has_open_sign(const routh_table& t) {
    for (const auto& f : t.first_column)
        if (std::string(sign_word(f.sign)) == "?") return true;
    return false;
}

std::string names_math(const std::vector<ex>& params) {
    std::string out;
    for (size_t i = 0; i < params.size(); ++i)
        out += (i == 0 ? "" : i + 1 == params.size() ? " and " : ", ") + core::math(params[i]);
    return out;
}

void steps_first_column(routh_result& r) {
    const routh_table& t = r.table;
    core::step& st = r.steps.add(
        "First column",
        t.uses_epsilon
            ? "Each entry with " + core::math("epsilon", "\\varepsilon") +
                  " is judged by its leading term as " +
                  core::math("epsilon -> 0+", "\\varepsilon \\to 0^+") + "."
            : "The number of sign changes in the first column is the number of roots in the "
              "right half-plane.");
    math_line l;
    for (size_t i = 0; i < t.first_column.size(); ++i) {
        if (i) l.note(",  ", ",\\quad ");
        l << shown_entry(t.first_column[i].value);
    }
    st.math.push_back(l);
    for (const auto& f : t.first_column) {
        if (!f.value.has(epsilon_symbol()) || f.value.is_equal(epsilon_symbol())) continue;
        math_line m;
        m << shown_entry(f.value);
        m.note("  ->  ", " \\;\\to\\; ") << f.limit;
        m.note("  (" + std::string(sign_word(f.sign)) + ")",
               "\\quad(" + std::string(sign_word(f.sign)) + ")");
        st.math.push_back(m);
    }
    st.math.push_back(signs_line(t));
    if (has_open_sign(t))
        st.text += " A ? is a sign that depends on " + names_math(r.parameters) + ".";
    for (const auto& sc : t.special)
        if (sc.kind == special_kind::zero_first_element) st.text += " " + epsilon_verdict(r, sc);
    if (t.sign_changes)
        st.text += " " + std::to_string(*t.sign_changes) + " sign change" +
                   (*t.sign_changes == 1 ? "" : "s") + " in the first column.";
}

// The engine's own count (a proof step): gcd(A(s), A(-s)) and a Sturm chain.
void steps_counts(routh_result& r) {
    if (!r.split) return;
    const mirror_split& m = *r.split;
    const ex& v = r.variable;
    std::string vt = text(v), vl = core::to_latex(v);
    core::step& st = r.steps.add_proof(
        "Exact root count",
        "Counted apart from the array: the roots at the origin split off; " +
            core::math("g = gcd(A(" + vt + "), A(-" + vt + "))",
                       "g = \\gcd(A(" + vl + "), A(-" + vl + "))") +
            " holds the roots symmetric about the origin, " +
            core::math("g = h(" + vt + "^2)", "g = h(" + vl + "^2)") + " and each negative root " +
            core::math("u", "u") + " of " + core::math("h", "h") + " is a pair " +
            core::math("±j*sqrt(-u)", "\\pm j\\sqrt{-u}") + "; the rest " +
            core::math("q = A/g", "q = A/g") +
            " has no roots on the axis, and its right-half-plane roots are counted by the Cauchy "
            "index (a Sturm chain).");
    if (m.origin) {
        math_line l;
        l.note("roots at " + vt + " = 0: " + std::to_string(m.origin),
               "\\text{roots at } " + vl + " = 0:\\ " + std::to_string(m.origin));
        st.math.push_back(l);
    }
    math_line g;
    g.note("g = " + polynomial_text(m.g.to_expr(v), v),
           "g = " + polynomial_latex(m.g.to_expr(v), v));
    st.math.push_back(g);
    if (m.g.degree() > 0) {
        math_line h;
        const ex& u = display_symbol("u");
        h.note("h(u) = " + polynomial_text(m.h.to_expr(u), u),
               "h(u) = " + polynomial_latex(m.h.to_expr(u), u));
        h.note(",  negative roots (with multiplicity): " + std::to_string(m.h_negative),
               ",\\quad \\text{negative roots: } " + std::to_string(m.h_negative));
        st.math.push_back(h);
        math_line q;
        q.note("q = A/g = " + polynomial_text(m.q.to_expr(v), v),
               "q = A/g = " + polynomial_latex(m.q.to_expr(v), v));
        st.math.push_back(q);
    }
    math_line c;
    c.note("right half-plane roots of q: " + std::to_string(m.rhp_q),
           "\\text{right half-plane roots of } q: " + std::to_string(m.rhp_q));
    st.math.push_back(c);
    st.text += " Result: " + counts_text(m.counts) + ".";
}

// --- parameters ------------------------------------------------------------------------

// "roots s = ±j*sqrt(2) (oscillation at omega = sqrt(2))" for a boundary on the axis.
std::string axis_roots_words(const routh_result& r, const boundary_view& v,
                             const std::string& axis) {
    std::string pairs, pairs_l, freqs, freqs_l;
    std::string base = r.shifted ? core::to_text(-r.sigma) + " " : "";
    std::string base_l = r.shifted ? core::to_latex(-r.sigma) + " " : "";
    for (size_t i = 0; i < v.omega.size(); ++i) {
        if (v.omega_value[i] == 0) continue;
        std::string wt = v.omega[i];
        int depth = 0;
        bool top_sum = false;
        for (size_t q = 1; q < wt.size(); ++q) {
            depth += wt[q] == '(' ? 1 : wt[q] == ')' ? -1 : 0;
            top_sum = top_sum || (depth == 0 && (wt[q] == '+' || wt[q] == '-'));
        }
        if (top_sum) wt = "(" + wt + ")";
        bool one = v.omega[i] == "1";
        const std::string pm = base.empty() ? "±" : "± "; // -1/4 ± j*sqrt(11)/4
        pairs += (pairs.empty() ? "" : ", ") + base + pm + (one ? "j" : "j*" + wt);
        pairs_l += (pairs_l.empty() ? "" : ",\\ ") + base_l + "\\pm j" +
                   (one ? "" : (top_sum ? " \\left(" + v.omega_latex[i] + "\\right)"
                                        : " " + v.omega_latex[i]));
        freqs += (freqs.empty() ? "" : ", ") + v.omega[i];
        freqs_l += (freqs_l.empty() ? "" : ", ") + v.omega_latex[i];
    }
    return "roots " + core::math("s = " + pairs, "s = " + pairs_l) + " on " + axis +
           " (oscillation at " +
           core::math("omega = " + freqs, "\\omega = " + freqs_l) +
           (v.exact ? "" : ", numeric") + ")";
}

// The course's way at a critical gain: put k = value into the array; the first row that
// vanishes there is a row of zeros, and the row above gives the auxiliary polynomial
// (K/(s(s+1)(s+2)) at K = 6: row s^1 vanishes, 3s^2 + 6 = 0 from row s^2, s = ±j*sqrt(2)).
void auxiliary_at(const routh_result& r, const ex& k, const numeric& value,
                  const core::context& ctx, boundary_view& v) {
    const routh_table& t = r.table;
    std::vector<std::vector<ex>> rows;
    for (const auto& row : t.rows) {
        std::vector<ex> at;
        for (const auto& e : row.entries) {
            if (e.has(epsilon_symbol())) return;
            ex nd = GiNaC::numer_denom(GiNaC::normal(e));
            ex den = GiNaC::normal(nd.op(1).subs(k == value));
            if (den.is_zero()) return; // the array itself is undefined here
            at.push_back(GiNaC::normal(nd.op(0).subs(k == value) / den));
        }
        rows.push_back(at);
    }
    for (size_t ri = 2; ri < rows.size(); ++ri) {
        bool zero = true;
        for (const auto& e : rows[ri]) zero = zero && e.is_zero();
        if (!zero) continue;
        const routh_row& above = t.rows[ri - 1];
        if (above.power < 2) return;
        std::vector<ex> c(above.power + 1, ex(0));
        for (size_t j = 0; j < rows[ri - 1].size(); ++j) c[2 * j] = rows[ri - 1][j];
        core::poly A(c);
        if (A.is_zero() || !A.is_rational()) return;
        core::root_set rs = core::find_roots(A, ctx);
        if (!rs.complete) return;
        v.auxiliary = A.to_expr(ctx.s()).subs(ctx.s() == r.variable);
        v.auxiliary_power = above.power;
        v.zero_power = t.rows[ri].power;
        v.auxiliary_roots = rs;
        v.auxiliary_solved = true;
        return;
    }
}

void fill_one_parameter(routh_result& r, one_parameter_analysis& a, const core::context& ctx) {
    r.one_parameter = true;
    const ex& k = a.param;
    std::vector<number_view> views; // each critical value printed once
    for (const auto& cv : a.critical) views.push_back(view_of(cv.at, k));
    for (const auto& rg : a.ranges) {
        range_view v;
        if (rg.lower) v.lower = views[*rg.lower];
        if (rg.upper) v.upper = views[*rg.upper];
        v.lower_open = rg.lower_open;
        v.upper_open = rg.upper_open;
        r.ranges.push_back(v);
    }
    for (const auto& b : a.boundary) {
        boundary_view v;
        v.gain = views[b.critical];
        v.kinds = b.kinds;
        v.exact = b.exact;
        auto in_root = [&](std::string t, bool latex) {
            if (!b.in_root) return t;
            const std::string ph = latex ? "\\alpha" : "alpha";
            const std::string rt = latex ? views[b.critical].latex : views[b.critical].text;
            for (size_t pos = t.find(ph); pos != std::string::npos;
                 pos = t.find(ph, pos + rt.size()))
                t.replace(pos, ph.size(), rt);
            return t;
        };
        for (size_t i = 0; i < b.omega.size(); ++i) {
            v.omega.push_back(in_root(core::to_text(b.omega[i]), false));
            v.omega_latex.push_back(in_root(core::to_latex(b.omega[i]), true));
            v.omega_value.push_back(b.omega_value[i]);
            ex base = r.shifted ? ex(-r.sigma) : ex(0); // on s = -sigma after a shift
            if (b.omega[i].is_zero())
                v.roots.push_back(core::to_text(base));
            else {
                v.roots.push_back(in_root(core::to_text(base + GiNaC::I * b.omega[i]), false));
                v.roots.push_back(in_root(core::to_text(base - GiNaC::I * b.omega[i]), false));
            }
        }
        // in words (prose: core/prose.h)
        std::string axis = r.shifted ? "the line " + core::math("s = " + core::to_text(-r.sigma),
                                                                "s = " + core::to_latex(-r.sigma))
                                     : std::string("the imaginary axis");
        for (const auto& kd : v.kinds) {
            std::string w;
            if (kd == "origin")
                w = "a root at " + (r.shifted ? core::math("s = " + core::to_text(-r.sigma),
                                                           "s = " + core::to_latex(-r.sigma))
                                              : core::math("s = 0", "s = 0"));
            else if (kd == "imaginary_axis")
                w = axis_roots_words(r, v, axis);
            else if (kd == "infinity")
                w = "the degree drops: a root goes to infinity";
            else if (kd == "undefined")
                w = "a coefficient is undefined";
            else if (kd == "vanishes")
                w = "the polynomial vanishes identically";
            else
                w = "an end of the range allowed by the assumptions";
            v.description += (v.description.empty() ? "" : "; ") + w;
        }
        if (static_cast<size_t>(b.critical) < a.critical.size() && a.critical[b.critical].at.is_rational())
            auxiliary_at(r, a.param, a.critical[b.critical].at.root.lo, ctx, v);
        r.boundary.push_back(v);
    }
    size_t m = a.critical.size();
    for (size_t e = 0; e < 2 * m + 1; ++e) {
        cell_view c;
        if (e % 2 == 0) {
            size_t i = e / 2;
            if (i > 0) c.lower = views[i - 1];
            if (i < m) c.upper = views[i];
            c.sample = core::to_text(a.cells[i].sample);
            c.allowed = a.cells[i].allowed;
            c.stable = a.cells[i].stable;
            c.counts = a.cells[i].counts;
            if (c.allowed) r.samples.push_back({{a.cells[i].sample}, a.cells[i].counts});
        } else {
            const critical_value& cv = a.critical[e / 2];
            c.point = true;
            c.lower = c.upper = views[e / 2];
            c.allowed = cv.allowed;
            c.stable = cv.stable;
            c.counts = cv.counts;
            if (c.allowed && cv.counts && cv.at.is_rational())
                r.samples.push_back({{cv.at.root.lo}, *cv.counts});
        }
        r.cells.push_back(c);
    }
    if (a.always)
        r.stable = true;
    else if (a.never)
        r.stable = false;
    r.roots = a.constant_counts;
}

// The course's line at a critical gain: "K = 6: p(s) = 3*s^2 + 6 = 0, s = ±j*sqrt(2)".
math_line auxiliary_line(const routh_result& r, const ex& k, const boundary_view& b) {
    std::string v = core::to_text(r.variable), vl = core::to_latex(r.variable);
    entry_rule pm = pairs_of(b.auxiliary_roots, r.variable);
    math_line l;
    l.note(core::to_text(k) + " = " + b.gain.text + ":  p(" + v + ") = " +
               polynomial_text(b.auxiliary, r.variable) + " = 0,  " + pm.plain,
           core::to_latex(k) + " = " + b.gain.latex + ":\\quad p(" + vl + ") = " +
               polynomial_latex(b.auxiliary, r.variable) + " = 0,\\quad " + pm.latex);
    return l;
}

// "K = 6" as inline mathematics.
std::string at_math(const ex& k, const number_view& g) {
    return core::math(core::to_text(k) + " = " + g.text, core::to_latex(k) + " = " + g.latex);
}

// The ends of the stable range as the course finds them: at a gain where a first-column
// entry vanishes the array has a row of zeros, and its auxiliary polynomial gives the roots
// on the imaginary axis. The engine's own check (gcd(A(s), A(-s))) is a proof step.
void steps_range_ends(routh_result& r, const ex& k) {
    if (r.boundary.empty()) return;
    std::string text;
    std::vector<math_line> lines;
    for (const auto& b : r.boundary) {
        std::string at = at_math(k, b.gain);
        if (b.auxiliary_solved) {
            text += (text.empty() ? "" : " ") + std::string("At ") + at + " row " +
                    row_math(r.variable, b.zero_power) +
                    " is a row of zeros: the auxiliary polynomial from row " +
                    row_math(r.variable, b.auxiliary_power) + " at " + at + " gives the " +
                    b.description + ".";
            lines.push_back(auxiliary_line(r, k, b));
        } else {
            text += (text.empty() ? "" : " ") + std::string("At ") + at + ": " + b.description + ".";
        }
    }
    core::step& st = r.steps.add("At the ends of the range", text);
    st.math = lines;
    std::string check;
    for (const auto& b : r.boundary)
        check += (check.empty() ? "" : "; ") + at_math(k, b.gain) + ": " + b.description;
    r.steps.add_proof("The ends of the range, checked",
                      core::math("gcd(A(s), A(-s))", "\\gcd(A(s), A(-s))") +
                          " at each critical value gives its roots on the imaginary axis: " +
                          check + ".");
}

void steps_one_parameter(routh_result& r, const one_parameter_analysis& a) {
    const ex& k = a.param;
    std::string K = core::to_text(k), Kl = core::to_latex(k);
    std::string Km = core::math(k);
    core::step& st = r.steps.add_proof(
        "Critical values of " + Km,
        "Stability can change only where a root crosses the imaginary axis or goes to "
        "infinity: at the real roots of " +
            core::math("a0(" + K + ")", "a_0(" + Kl + ")") + ", " +
            core::math("an(" + K + ")", "a_n(" + Kl + ")") + " and the Hurwitz determinant " +
            core::math("D_(n-1)(" + K + ")", "\\Delta_{n-1}(" + Kl + ")") +
            " (zero exactly when two roots sum to 0), and where a coefficient is undefined. "
            "They are isolated exactly (Sturm); the factors of the first-column conditions are "
            "added so each keeps one sign per interval.");
    math_line a0, an, dh;
    a0.note("a0 = ", "a_0 = ") << a.leading.to_expr(k);
    an.note("an = ", "a_n = ") << a.constant.to_expr(k);
    dh.note("D_(n-1) = ", "\\Delta_{n-1} = ") << core::factor_or_self(a.hurwitz.to_expr(k));
    st.math.push_back(a0);
    st.math.push_back(an);
    st.math.push_back(dh);
    if (!a.denominator.is_zero() && a.denominator.degree() > 0) {
        math_line d;
        d.note("denominators: ", "\\text{denominators: }") << a.denominator.to_expr(k);
        st.math.push_back(d);
    }
    math_line cv;
    cv.note(K + " = ", Kl + " = ");
    for (size_t i = 0; i < a.critical.size(); ++i) {
        if (i) cv.note(",  ", ",\\ ");
        cv.note(root_text(a.critical[i].at, k), root_latex(a.critical[i].at, k));
        if (!a.critical[i].at.has_exact)
            cv.note(" (~" + core::format_double(a.critical[i].at.approx) + ")",
                    "\\ (\\approx " + core::format_double(a.critical[i].at.approx) + ")");
    }
    if (a.critical.empty()) cv.note("none", "\\text{none}");
    st.math.push_back(cv);

    core::step& cs = r.steps.add_proof(
        "Each interval and each critical value decided exactly",
        "Root counts (right half-plane / left / imaginary axis) at a rational sample of "
        "each interval, and at each critical value.");
    for (const auto& c : r.cells) {
        math_line l;
        std::string where, where_l;
        if (c.point) {
            where = K + " = " + c.lower->text;
            where_l = Kl + " = " + c.lower->latex;
        } else {
            where = (c.lower ? c.lower->text + " < " : std::string()) + K +
                    (c.upper ? " < " + c.upper->text : std::string());
            where_l = (c.lower ? c.lower->latex + " < " : std::string()) + Kl +
                      (c.upper ? " < " + c.upper->latex : std::string());
            if (!c.lower && !c.upper) {
                where = "all " + K;
                where_l = "\\text{all } " + Kl;
            }
            where += " (at " + K + " = " + c.sample + ")";
            where_l += "\\ (" + Kl + " = " + c.sample + ")";
        }
        std::string what;
        if (!c.allowed)
            what = "excluded by the assumptions";
        else if (c.counts)
            what = std::to_string(c.counts->rhp) + "/" + std::to_string(c.counts->lhp) + "/" +
                   std::to_string(c.counts->jw) + ": " + (c.stable ? "stable" : "not stable");
        else
            what = c.stable ? "stable" : "not stable";
        l.note(where + ":  " + what, where_l + ":\\quad \\text{" + what + "}");
        cs.math.push_back(l);
    }
}

void fill_two_parameters(routh_result& r, const two_parameter_analysis& a) {
    r.two_parameters = true;
    for (const auto& c : a.cells)
        if (c.allowed && r.samples.size() < 400) r.samples.push_back({{c.k1, c.k2}, c.counts});
    for (const auto& c : a.cells) {
        if (!c.allowed || !c.stable) continue;
        region_view v;
        size_t i = static_cast<size_t>(c.k1_cell);
        if (i > 0) v.k1_lower = view_of(a.k1_critical[i - 1], a.k1);
        if (i < a.k1_critical.size()) v.k1_upper = view_of(a.k1_critical[i], a.k1);
        if (c.below_factor >= 0) {
            v.k2_lower_curve = core::to_text(a.factors[c.below_factor]);
            v.k2_lower_index = c.below_index;
        }
        if (c.above_factor >= 0) {
            v.k2_upper_curve = core::to_text(a.factors[c.above_factor]);
            v.k2_upper_index = c.above_index;
        }
        v.sample_k1 = core::to_text(c.k1);
        v.sample_k2 = core::to_text(c.k2);
        r.regions.push_back(v);
    }
    if (a.never)
        r.stable = false;
    else if (a.always && a.k1_critical.empty()) {
        bool curves = false;
        for (const auto& c : a.cells) curves = curves || c.below_factor >= 0 || c.above_factor >= 0;
        if (!curves) r.stable = true;
    }
    // counts that are the same on every allowed cell (and no curve crosses the region)
    std::optional<root_counts> same;
    bool constant = true;
    for (const auto& c : a.cells) {
        if (!c.allowed) continue;
        if (same && *same != c.counts) constant = false;
        same = c.counts;
    }
    if (constant && same && r.stable && *r.stable) r.roots = same;
}

bool is_never(const condition_result& c) {
    return c.conditions.size() == 1 && c.conditions[0].text == "False";
}

std::string parameter_list(const std::vector<ex>& params) {
    std::string out;
    for (size_t i = 0; i < params.size(); ++i) out += (i ? ", " : "") + core::to_text(params[i]);
    return out;
}

// Two parameters: the cells decide the open two-dimensional regions, not the curves
// between them. The Lienard-Chipart conditions decided under the assumptions cover every
// point: all implied -> stable; one failing, or a contradiction -> never. When every open
// cell is stable but the curves are open, those conditions are the exact answer.
// Why no value is stable, when the analysis that found it gave no reason of its own.
std::string never_reason(const routh_result& r) {
    if (r.necessary && !*r.necessary && r.origin == 0)
        return std::string(r.missing_powers.empty() ? "the coefficients change sign"
                                                    : "a power of s is missing") +
               " (the necessary condition fails)";
    if (r.origin > 0) return core::math("A(0) = 0", "A(0) = 0") + ": a root at " + core::math("s = 0", "s = 0");
    if (r.one_parameter)
        return "each interval between the critical values of " + names_math(r.parameters) +
               ", and each critical value, is decided exactly: none is stable";
    if (r.two_parameters)
        return "each cell of the (" + parameter_list(r.parameters) +
               ") plane is decided exactly at a sample: none is stable";
    return "no cell or condition allows a stable polynomial";
}

// The "Never stable" step's words.
std::string never_text(const routh_result& r) {
    bool one = r.parameters.size() == 1;
    return std::string(one ? "No value of " : "No values of ") + names_math(r.parameters) +
           (r.assumed ? " allowed by the assumptions" : "") +
           (one ? " makes" : " make") + " the polynomial stable: " + r.conditions.empty_reason +
           ".";
}

// Called when every allowed cell is stable and the verdict is still open.
void decide_every_point(routh_result& r, const core::poly& p, const core::context& ctx) {
    condition_result lc = conditions_generic(p, r.parameters, ctx);
    if (is_never(lc)) {
        r.stable = false;
        r.conditions = lc;
    } else if (lc.conditions.empty()) {
        r.stable = true;
        r.conditions = lc;
    } else {
        r.conditions = lc;
    }
}

// The assumptions allow `q = value` (no assumption on q is decided false there).
bool allowed_at(const ex& q, const ex& value, const core::context& ctx) {
    for (const auto& as : ctx.assumptions()) {
        if (!as.expr.has(q)) continue;
        ex v = GiNaC::normal(as.expr.subs(q == value));
        int sg = core::sign_code(core::sign_of(v, ctx));
        if (sg != 2 && !holds(sg, as.rel)) return false;
    }
    return true;
}

// No polynomial of full degree is stable. Where a0 vanishes the degree drops and the lower-
// degree polynomial may be stable (as the one-parameter analysis decides its critical
// values): when a0 = 0 solves for a parameter, analyse p there; the stable set is then
// "a0 = 0 and the conditions of the reduced polynomial".
void degree_drop(routh_result& r, const core::poly& p, const core::context& ctx) {
    core::sign s0 = core::sign_of(p.leading(), ctx);
    if (s0 == core::sign::positive || s0 == core::sign::negative || s0 == core::sign::nonzero)
        return;
    ex a0 = GiNaC::numer_denom(GiNaC::normal(p.leading())).op(0);
    condition drop = polynomial_condition(a0, core::relation::eq, r.parameters);
    std::string why_full = r.conditions.empty_reason;
    if (!GiNaC::is_a<GiNaC::symbol>(drop.lhs) || drop.rhs.has(drop.lhs) ||
        !allowed_at(drop.lhs, drop.rhs, ctx)) {
        if (!GiNaC::is_a<GiNaC::symbol>(drop.lhs)) {
            r.stable = std::nullopt;
            r.conditions.exact = false;
            r.conditions.empty_reason.clear();
            r.conditions.conditions = {drop};
            r.notes.push_back("of full degree never stable: " + why_full + "; where " + drop.text +
                              " the degree drops, and that case is not analysed here");
        }
        return;
    }
    const ex& q = drop.lhs;
    ex reduced = GiNaC::normal(p.to_expr(ctx.s()).subs(q == drop.rhs));
    if (reduced.is_zero()) {
        r.conditions.empty_reason += "; where " + core::to_text(drop.lhs) + " = " +
                                     core::to_text(drop.rhs) + " p vanishes identically";
        return;
    }
    routh_result sub;
    if (reduced.has(ctx.s())) {
        sub = analyze_routh(reduced, ctx, routh_options{false});
    } else {
        // no root left: stable (as a one-parameter degree drop to a constant is) where p != 0
        sub.polynomial = core::poly::from_expr(reduced, ctx.s());
        sub.parameters = ctx.parameters_in(reduced);
        if (sub.parameters.empty())
            sub.stable = true;
        else
            sub.conditions.conditions.push_back(polynomial_condition(
                GiNaC::numer_denom(reduced).op(0), core::relation::ne, sub.parameters));
    }
    std::string at = core::math(core::to_text(drop.lhs) + " = " + core::to_text(drop.rhs),
                                core::to_latex(drop.lhs) + " = " + core::to_latex(drop.rhs));
    std::string where = "where " + at + " the degree drops to " +
                        std::to_string(sub.polynomial.degree()) + ": " +
                        core::math("A(s) = " + polynomial_text(reduced, ctx.s()),
                                   "A(s) = " + polynomial_latex(reduced, ctx.s()));
    if (sub.stable && !*sub.stable) {
        std::string why_sub = sub.parameters.empty() || sub.conditions.empty_reason.empty()
                                  ? "not stable"
                                  : "never stable (" + sub.conditions.empty_reason + ")";
        r.conditions.empty_reason = why_full + "; " + where + ", " + why_sub;
        return;
    }
    condition_result out;
    out.minimal = false;
    out.exact = sub.parameters.empty() || sub.conditions.exact;
    out.conditions.push_back(drop);
    if (sub.stable == std::nullopt)
        out.conditions.insert(out.conditions.end(), sub.conditions.conditions.begin(),
                              sub.conditions.conditions.end());
    out.reasoning.push_back("Of full degree never stable: " + why_full + ". Stable only " +
                            where + ".");
    r.conditions = out;
    r.stable = std::nullopt;
    r.notes.push_back("of full degree never stable (" + why_full + "); stable only " + where +
                      (sub.stable ? ", which is stable" : ", under the conditions given"));
}

} // namespace

// --- the stable set in words ------------------------------------------------------------

namespace {

// A condition as a reader writes it: the JSON's SymPy form Eq(b3, 0) reads b3 = 0.
std::string reading_text(const std::string& text) {
    if (text.rfind("Eq(", 0) != 0 || text.back() != ')') return text;
    int depth = 0;
    for (size_t i = 3; i + 1 < text.size(); ++i) {
        char c = text[i];
        if (c == '(') ++depth;
        else if (c == ')') {
            if (--depth < 0) return text; // Eq(a, b)*(...) is not one equation
        } else if (c == ',' && depth == 0)
            return text.substr(3, i - 3) + " = " + text.substr(i + 2, text.size() - i - 3);
    }
    return text;
}

// One range of one parameter as a chain: 0 < K < 6, K > 0, K = 2.
std::string range_math(const range_view& v, const ex& k) {
    std::string K = core::to_text(k), Kl = core::to_latex(k);
    if (v.lower && v.upper && v.lower->text == v.upper->text && !v.lower_open)
        return core::math(K + " = " + v.lower->text, Kl + " = " + v.lower->latex);
    if (!v.lower && !v.upper) return "every " + core::math(k);
    if (!v.lower)
        return core::math(K + (v.upper_open ? " < " : " <= ") + v.upper->text,
                          Kl + (v.upper_open ? " < " : " \\le ") + v.upper->latex);
    if (!v.upper)
        return core::math(K + (v.lower_open ? " > " : " >= ") + v.lower->text,
                          Kl + (v.lower_open ? " > " : " \\ge ") + v.lower->latex);
    return core::math(v.lower->text + (v.lower_open ? " < " : " <= ") + K +
                          (v.upper_open ? " < " : " <= ") + v.upper->text,
                      v.lower->latex + (v.lower_open ? " < " : " \\le ") + Kl +
                          (v.upper_open ? " < " : " \\le ") + v.upper->latex);
}

} // namespace

std::string epsilon_meaning(const routh_result& r, const special_case& sc) {
    return epsilon_verdict(r, sc);
}

std::string auxiliary_roots_prose(const core::root_set& rs, const ex& var) {
    return pairs_math(rs, var);
}

void shift_forms(const routh_result& r, std::string& plain, std::string& latex) {
    const std::string v = core::to_text(r.variable), vl = core::to_latex(r.variable);
    ex sg = r.sigma;
    bool minus = true;
    if (GiNaC::is_a<numeric>(sg) && GiNaC::ex_to<numeric>(sg).is_negative()) {
        sg = -sg;
        minus = false;
    }
    plain = v + (minus ? " - " : " + ") + (minus ? sigma_text(sg) : core::to_text(sg));
    latex = vl + (minus ? " - " : " + ") + (minus ? sigma_latex(sg) : core::to_latex(sg));
}

std::string stable_set_prose(const routh_result& r) {
    if (r.parameters.empty()) return "";
    if (is_never(r.conditions)) return "";
    bool algebraic = false;
    for (const auto& v : r.ranges)
        algebraic = algebraic || (v.lower && v.lower->algebraic) || (v.upper && v.upper->algebraic);
    if (r.one_parameter && r.ranges.size() == 1 && !algebraic &&
        r.conditions.form == "conjunction")
        return range_math(r.ranges[0], r.parameters[0]);
    std::string out;
    const auto& cs = r.conditions.conditions;
    for (size_t i = 0; i < cs.size(); ++i)
        out += (i == 0 ? "" : i + 1 == cs.size() ? " and " : ", ") +
               core::math(reading_text(cs[i].text), cs[i].latex);
    return out;
}

// --- the analyses ----------------------------------------------------------------------

int max_parametric_degree(int parameters) {
    switch (parameters) {
    case 0:
        return max_degree;
    case 1:
        return 40;
    case 2:
        return 30;
    case 3:
        return 20;
    case 4:
        return 14;
    default:
        return 8;
    }
}

routh_result analyze_routh(const ex& e, const core::context& ctx, const routh_options& opt) {
    routh_result r;
    const ex& s = ctx.s();
    r.input = e;
    if (ctx.find("epsilon"))
        throw input_error(
            "'epsilon' is reserved for the epsilon of the Routh array; rename the parameter");
    ex nd = GiNaC::numer_denom(GiNaC::normal(e));
    if (nd.op(1).has(s))
        throw input_error("not a polynomial in s: " + core::to_text(e) + " has s in a denominator");
    if (!GiNaC::expand(nd.op(0)).is_polynomial(s))
        throw input_error("not a polynomial in s: " + core::to_text(e));
    core::poly p0 = core::poly::from_expr(nd.op(0), s);
    if (!nd.op(1).is_equal(1)) {
        std::vector<ex> c;
        for (const auto& x : p0.coeffs()) c.push_back(GiNaC::normal(x / nd.op(1)));
        p0 = core::poly(c);
    }
    if (p0.is_zero()) throw input_error("the zero polynomial has no Routh array");
    for (const auto& c : p0.coeffs()) {
        if (has_imaginary(c))
            throw unsupported_error("complex coefficient " + core::to_text(c) +
                                    ": the Routh array needs real coefficients");
        if (auto bad = core::irrational_parameter_part(c, ctx))
            throw unsupported_error("the parameters enter " + core::to_text(*bad) +
                                    " non-rationally; the Routh analysis takes degrees and gcds in "
                                    "them (name it as a new parameter)");
    }
    if (p0.degree() > max_degree)
        throw unsupported_error("degree " + std::to_string(p0.degree()) + " is over the limit of " +
                                std::to_string(max_degree) + " for the Routh array");

    // s = z - sigma
    core::poly p = p0;
    r.variable = s;
    if (opt.has_shift) {
        if (opt.shift.has(s)) throw input_error("--shift: SIGMA must not contain s");
        r.shifted = true;
        r.sigma = opt.shift;
        std::vector<ex> c;
        const core::poly moved = p0.shifted(-opt.shift);
        for (const auto& x : moved.coeffs()) c.push_back(GiNaC::normal(x));
        p = core::poly(c);
        std::string z = !ctx.find("z") ? "z" : !ctx.find("w") ? "w" : "z_";
        r.variable = display_symbol(z);
    }
    r.polynomial = p;
    r.shown = p.to_expr(s).subs(s == r.variable);
    int n = p.degree();
    r.parameters = ctx.parameters_in(p.to_expr(s));
    for (const auto& as : ctx.assumptions())
        for (const auto& q : r.parameters) r.assumed = r.assumed || as.expr.has(q);
    int np = static_cast<int>(r.parameters.size());
    if (np > 0 && n == 0)
        // no roots to count; "stable" would hide that p vanishes for some parameter values
        throw unsupported_error("p(s) = " + core::to_text(p.to_expr(s)) +
                                " does not depend on s: there are no roots to count, and for "
                                "parameters where it is 0 the equation holds for every s");
    if (np > 0 && n > max_parametric_degree(np))
        throw unsupported_error(
            "degree " + std::to_string(n) + " with " + std::to_string(np) + " parameter" +
            (np > 1 ? "s" : "") + " is over the limit of " +
            std::to_string(max_parametric_degree(np)) +
            " for the symbolic Routh array (40 with one parameter, 30 with two, 20 "
            "with three, 14 with four, 8 with more)");
    if (r.shifted) {
        std::string sub, sub_l;
        shift_forms(r, sub, sub_l);
        ex at = GiNaC::normal(-r.sigma);
        core::step& st = r.steps.add(
            "Shift", "Substitute " + core::math("s = " + sub, "s = " + sub_l) +
                         ": the roots of the new polynomial right of the imaginary axis are the "
                         "roots right of " +
                         core::math("s = " + core::to_text(at), "s = " + core::to_latex(at)) + ".");
        math_line l;
        l.note("A(" + sub + ") = " + polynomial_text(r.shown, r.variable),
               "A(" + sub_l + ") = " + polynomial_latex(r.shown, r.variable));
        st.math.push_back(l);
    }

    // Necessary condition.
    {
        int sa = 0;
        core::sign s0 = core::sign_of(p.leading(), ctx);
        sa = s0 == core::sign::positive ? 1 : s0 == core::sign::negative ? -1 : 0;
        bool change = false, unknown = false;
        for (int i = 0; i <= n; ++i) {
            const ex& c = p.coeffs()[i];
            if (c.is_zero()) {
                r.missing_powers.push_back(n - i);
                continue;
            }
            core::sign si = core::sign_of(c, ctx);
            int sg = si == core::sign::positive ? 1 : si == core::sign::negative ? -1 : 0;
            if (sg == 0 || sa == 0) {
                // compare with a0 directly: c/a0 may still be decided
                core::sign q = core::sign_of(GiNaC::normal(c / p.leading()), ctx);
                if (q == core::sign::negative)
                    change = true;
                else if (q != core::sign::positive)
                    unknown = true;
            } else if (sg != sa) {
                change = true;
            }
        }
        if (change)
            r.coefficient_sign_change = true;
        else if (!unknown)
            r.coefficient_sign_change = false;
        if (!r.missing_powers.empty() || change)
            r.necessary = false;
        else if (!unknown)
            r.necessary = true;
    }
    steps_necessary(r);

    // The array, for p / s^origin (a root at the origin for every parameter value).
    r.origin = p.zero_root_multiplicity();
    core::poly p1 = p;
    if (r.origin) {
        std::vector<ex> c(p.coeffs().begin(), p.coeffs().end() - r.origin);
        p1 = core::poly(c);
        std::string v = core::to_text(r.variable), vl = core::to_latex(r.variable);
        r.notes.push_back(std::to_string(r.origin) + " root" + (r.origin > 1 ? "s" : "") + " at " +
                          core::math(v + " = 0", vl + " = 0") +
                          " (the constant term vanishes); the array is built for " +
                          core::math("A(" + v + ")/" + power_text(r.variable, r.origin),
                                     "A(" + vl + ")/" + power_latex(r.variable, r.origin)));
    }
    // With one parameter the first column's signs are decided later, exactly, on its cells.
    r.table = build_routh_table(p1, ctx, r.parameters.size() != 1);
    for (auto& sc : r.table.special) {
        sc.auxiliary = sc.auxiliary.subs(s == r.variable);
        sc.auxiliary_derivative = sc.auxiliary_derivative.subs(s == r.variable);
    }
    if (opt.steps) {
        steps_table(r);
        steps_first_column(r);
    }
    if (r.table.truncated)
        r.notes.push_back("the array stops at row " + row_math(r.variable, r.table.truncated_at) +
                          (r.table.truncated_by_total
                               ? ": its entries together grew over " +
                                     std::to_string(max_table_size) + " nodes"
                               : ": an entry grew over " + std::to_string(max_entry_size) +
                                     " nodes") +
                          " (the " + core::math("epsilon", "\\varepsilon") + " entries explode here); the root counts are exact all the "
                          "same (counted apart from the array)");

    std::vector<ex> fc;
    for (const auto& f : r.table.first_column) fc.push_back(f.sign_expr);

    if (r.parameters.empty()) {
        if (p.is_rational()) {
            r.split = split_and_count(qpoly::from_poly(p));
            r.roots = r.split->counts;
            r.stable = r.roots->stable();
            if (r.table.sign_changes && *r.table.sign_changes != r.roots->rhp) {
                std::string caveat =
                    "the first column has " + std::to_string(*r.table.sign_changes) +
                    " sign change(s) but " + std::to_string(r.roots->rhp) +
                    " root(s) lie in the right half-plane: the " + core::math("epsilon", "\\varepsilon") +
                    " method alone miscounts here (roots on the imaginary axis); the counts given "
                    "are the verified ones";
                r.notes.push_back(caveat);
                for (auto& st : r.steps.steps) // the count in the derivation carries it too
                    if (st.title == "First column")
                        st.text += " The " + core::math("epsilon", "\\varepsilon") +
                                   " method miscounts here (roots on the imaginary axis): " +
                                   std::to_string(r.roots->rhp) +
                                   " root(s) lie in the right half-plane (counted apart from "
                                   "the array).";
            }
            if (opt.steps) steps_counts(r);
        } else if (r.table.special.empty() && r.table.sign_changes) {
            root_counts c;
            c.rhp = *r.table.sign_changes;
            c.origin = r.origin;
            c.jw = r.origin;
            c.lhp = n - c.rhp - c.jw;
            r.roots = c;
            r.stable = c.stable();
            r.notes.push_back(
                "irrational coefficients: the counts come from the array (regular, so exact); "
                "signs of the irrational entries were decided numerically at 60 digits");
        } else {
            r.notes.push_back(
                "irrational coefficients with a special case: the root counts are left open");
        }
        return r;
    }

    // Parameters.
    r.stable = std::nullopt;
    bool decided = false;
    std::function<core::sign(const ex&)> oracle = [&](const ex& e) {
        return core::sign_of(e, ctx);
    };
    std::optional<one_parameter_analysis> one;
    if (r.parameters.size() == 1) {
        one = analyze_one_parameter(p, r.parameters[0], ctx, fc);
        if (one) oracle = [&](const ex& e) { return sign_over(e, *one); };
        // the first column's signs: exact over the allowed values (or under the assumptions)
        for (auto& f : r.table.first_column)
            if (f.sign == core::sign::unknown && !f.value.is_equal(epsilon_symbol()))
                f.sign = oracle(f.sign_expr);
        update_signs(r.table);
    }
    factorizer factors_of = [&](const ex& e, std::vector<int>& mult, numeric& unit) {
        if (one) {
            std::vector<int> ix;
            int u = 1;
            bool factored = core::rational_or(
                [&] { return factor_over(*one, qpoly::from_expr(e, one->param), ix, mult, u); },
                [] { return false; });
            if (factored) {
                unit = u;
                std::vector<ex> out;
                for (int i : ix) out.push_back(one->factors[i].to_expr(one->param));
                return out;
            }
        }
        return parameter_factors(e, r.parameters, &mult, &unit);
    };
    for (size_t k = 1; k < fc.size(); ++k) {
        condition c =
            first_column_condition(GiNaC::normal(fc[k] / fc[0]), oracle, factors_of, r.parameters);
        bool seen = false;
        for (const auto& x : r.candidate_conditions) seen = seen || x == c.text;
        if (!seen && c.text != "True") {
            r.candidate_conditions.push_back(c.text);
            r.candidate_conditions_latex.push_back(c.latex);
        }
    }
    if (!r.candidate_conditions.empty()) {
        core::step& st = r.steps.add(
            "Conditions from the first column",
            "Stability needs every first-column entry to have the sign of the first (each "
            "factored, with the factors of known sign dropped):");
        for (size_t i = 0; i < r.candidate_conditions.size(); ++i) {
            math_line l;
            if (r.candidate_conditions[i] == "False")
                l.note("never (an entry has the wrong sign for every value)",
                       "\text{never (an entry has the wrong sign for every value)}");
            else
                l.note(r.candidate_conditions[i], r.candidate_conditions_latex[i]);
            st.math.push_back(l);
        }
    }
    if (r.parameters.size() == 1) {
        if (one) {
            if (n >= 2 && one->hurwitz.is_zero())
                r.notes.push_back(core::math("D_(n-1)", "\\Delta_{n-1}") +
                                  " vanishes for every value: two roots " +
                                  core::math("r, -r", "r, -r") + " for every " +
                                  core::math(one->param) +
                                  ", so never stable; the counts per interval hold at its sample");
            r.conditions = conditions_one_parameter(*one, fc);
            fill_one_parameter(r, *one, ctx);
            if (opt.steps) steps_one_parameter(r, *one);
            decided = true;
        }
    } else if (r.parameters.size() == 2) {
        auto a = analyze_two_parameters(p, r.parameters[0], r.parameters[1], ctx, fc);
        if (a) {
            r.conditions = conditions_two_parameters(*a, fc);
            if (r.conditions.exact) {
                fill_two_parameters(r, *a);
                decided = true;
                const std::string k1 = core::math(a->k1), k2 = core::math(a->k2);
                r.steps.add_proof(
                    "Cells of the (" + k1 + ", " + k2 + ") plane",
                    "Boundary curves: the factors of " + core::math("a0", "a_0") + ", " +
                        core::math("an", "a_n") +
                        ", the Hurwitz determinants, the coefficients and the first column. "
                        "Critical values of " +
                        k1 +
                        ": the real roots of their leading coefficients, discriminants and "
                        "resultants in " +
                        k2 +
                        ". One rational sample per open cell decides stability exactly: " +
                        std::to_string(a->factors.size()) + " boundary factors, " +
                        std::to_string(a->k1_critical.size()) + " critical values of " + k1 +
                        ", " + std::to_string(a->cells.size()) + " cells, " +
                        std::to_string(r.regions.size()) + " of them stable.");
            }
        }
    }
    if (!decided) {
        r.conditions = conditions_generic(p, r.parameters, ctx);
        if (is_never(r.conditions))
            r.stable = false;
        else if (r.conditions.conditions.empty())
            r.stable = true;
        if (r.parameters.size() <= 2)
            r.notes.push_back(
                "the exact decomposition was not possible here (non-rational coefficients or size "
                "limits): the conditions are necessary and sufficient, but may not be the fewest");
    } else if (r.two_parameters && !r.stable && r.conditions.conditions.empty()) {
        decide_every_point(r, p, ctx);
    }
    // The two-parameter cells and Lienard-Chipart describe the polynomials of full degree.
    if (r.parameters.size() >= 2 && r.stable && !*r.stable) degree_drop(r, p, ctx);
    if (r.stable && !*r.stable && r.conditions.empty_reason.empty())
        r.conditions.empty_reason = never_reason(r);
    {
        core::step& st = r.steps.add("Stability conditions", "");
        if (is_never(r.conditions)) {
            st.title = "Never stable";
            st.text = never_text(r);
        } else if (r.conditions.conditions.empty()) {
            st.text = "Stable for every allowed value of " + names_math(r.parameters) + ".";
        } else {
            st.text = "Stable for " + stable_set_prose(r) + ".";
        }
        // The first-column conditions that were not kept are implied: each is necessary
        // for stability, and the kept set describes the stable set exactly.
        std::string list;
        for (size_t i = 0; i < r.candidate_conditions.size(); ++i) {
            const std::string& c = r.candidate_conditions[i];
            bool kept = false;
            for (const auto& k : r.conditions.conditions) kept = kept || k.text == c;
            if (!kept && c != "False")
                list += (list.empty() ? "" : ", ") +
                        core::math(c, r.candidate_conditions_latex[i]);
        }
        if (!list.empty() && r.conditions.exact && r.conditions.form == "conjunction" &&
            !(r.stable && !*r.stable))
            st.text += " The other conditions from the first column, " + list +
                       ", hold wherever these do.";
        if (!is_never(r.conditions) && !r.conditions.reasoning.empty()) {
            std::string why;
            for (const auto& w : r.conditions.reasoning) why += (why.empty() ? "" : " ") + w;
            r.steps.add_proof("How the conditions were chosen", why);
        }
    }
    if (r.one_parameter && !is_never(r.conditions)) steps_range_ends(r, r.parameters[0]);
    if (!opt.steps) r.steps.steps.clear();
    return r;
}

namespace {

// The exact roots of hidden modes kept beside the array, added to its counts; false (the
// counts then unknown) where the sign of a real part is not decided exactly.
bool add_known_roots(root_counts& c, const std::vector<core::hidden_mode>& modes,
                     const core::context& ctx) {
    for (const auto& m : modes)
        for (const auto& rt : m.roots.roots) {
            int k = rt.multiplicity * m.c.multiplicity;
            core::sign re = core::sign_of(GiNaC::real_part(rt.value), ctx);
            if (re == core::sign::negative) c.lhp += k;
            else if (re == core::sign::positive) c.rhp += k;
            else if (re == core::sign::zero) {
                c.jw += k;
                if (rt.value.is_zero()) c.origin += k;
            } else
                return false;
        }
    return true;
}

// A hidden mode unstable for every parameter value decides the verdict: never stable.
void hidden_verdict(routh_result& r) {
    for (const auto& m : r.hidden_modes) {
        if (!m.stable || *m.stable) continue;
        r.stable = false;
        std::string roots, roots_l;
        for (const auto& rt : m.roots.roots) {
            roots += (roots.empty() ? "" : ", ") + core::to_display(rt.value);
            roots_l += (roots_l.empty() ? "" : ",\\ ") + core::to_latex(rt.value);
        }
        std::string why = "the hidden mode " +
                          (roots.empty() ? "" : core::math("s = " + roots, "s = " + roots_l) + " ") +
                          "(the cancelled factor " + core::math(m.c.factor) +
                          ") is a closed-loop pole in the closed right half-plane";
        if (r.parameters.empty()) return;
        condition_result never;
        never.conditions = {false_condition()};
        never.empty_reason = why;
        never.reasoning.push_back(never.empty_reason + ".");
        r.conditions = never;
        r.ranges.clear();
        r.regions.clear();
        r.boundary.clear();
        // the derivation ends with this verdict (not with the array's own ranges)
        std::vector<core::step> kept;
        for (auto& st : r.steps.steps) {
            if (st.title == "Stability conditions" || st.title == "Never stable") {
                st.title = "Never stable";
                st.text = never_text(r);
                st.math.clear();
            } else if (st.title == "At the ends of the range" ||
                       st.title == "The ends of the range, checked" ||
                       st.title == "How the conditions were chosen")
                continue;
            kept.push_back(st);
        }
        r.steps.steps = kept;
        return;
    }
}

} // namespace

routh_result analyze_stability(const ex& g, const ex& h, bool positive, const core::context& ctx,
                               const routh_options& opt,
                               const std::vector<core::cancellation>& cancelled) {
    const ex& s = ctx.s();
    core::rational_function G = core::make_rational_function(g, ctx);
    core::rational_function H = core::make_rational_function(h, ctx);
    if (!G.delay.is_zero() || !H.delay.is_zero())
        throw unsupported_error(
            "a dead time exp(-T*s) makes the characteristic equation transcendental; "
            "the Routh test needs a polynomial (approximate the delay, e.g. by Pade)");
    core::poly num = G.num * H.num, den = G.den * H.den;
    core::poly chi = positive ? den - num : den + num;
    if (chi.is_zero())
        throw input_error("1 " + std::string(positive ? "-" : "+") + " G*H is identically zero");
    // The hidden modes not known to be stable are closed-loop poles: they stay in p(s).
    std::vector<core::hidden_mode> modes = classify_hidden_modes(cancelled, ctx);
    // With --shift the question is "left of s = -sigma": every hidden mode takes part; so it
    // does when the reduced loop has no pole at all (G = K*(s+1)/(s+1): p(s) = 1 + K).
    // A mode with a complex factor (s - I) is decided from its exact root and counted
    // beside the array, which needs real coefficients (hidden_verdict then says never).
    std::vector<core::hidden_mode> in_array, beside;
    for (const auto& m : modes)
        (!opt.has_shift && m.stable && has_complex_coefficients(m, s) ? beside : in_array).push_back(m);
    ex hidden = opt.has_shift || chi.degree() == 0 ? core::cancelled_product(cancelled)
                                                   : unstable_part(in_array);
    ex reduced_e = chi.to_expr(s);
    ex chi_e = hidden.is_equal(1) ? reduced_e : GiNaC::expand(reduced_e * hidden);
    routh_result r = analyze_routh(chi_e, ctx, opt);
    if (r.roots && !add_known_roots(*r.roots, beside, ctx)) r.roots.reset();
    r.command = "stability";
    r.open_loop = GiNaC::normal(g * h);
    r.characteristic = chi_e;
    r.positive_feedback = positive;
    r.hidden_modes = modes;
    if (!hidden.is_equal(1)) {
        r.reduced_characteristic = reduced_e;
        r.hidden_factor = hidden;
    }
    // What the step list shows first.
    core::derivation d;
    core::step& st =
        d.add("Characteristic equation",
              "The closed loop's poles are the roots of " +
                  core::math(std::string("1 ") + (positive ? "-" : "+") + " G(s)H(s) = 0",
                             std::string("1 ") + (positive ? "-" : "+") + " G(s)H(s) = 0") +
                  ", i.e. of " +
                  core::math(std::string("A(s) = D_G D_H ") + (positive ? "-" : "+") + " N_G N_H",
                             std::string("A(s) = D_G D_H ") + (positive ? "-" : "+") +
                                 " N_G N_H") +
                  ", the polynomial the Routh array tests.");
    math_line l1, l2;
    l1.note("G(s)H(s) = ", "G(s)H(s) = ") << r.open_loop;
    if (!hidden.is_equal(1)) {
        st.text += " A factor cancelled while G and H were built is a mode of the loop all the "
                   "same: it stays in the characteristic polynomial.";
        l2.note("A(s) = (", "A(s) = \\left(") << reduced_e;
        l2.note(")*(", "\\right)\\left(") << hidden;
        l2.note(") = ", "\\right) = ") << chi_e;
    } else {
        l2.note("A(s) = ", "A(s) = ") << chi_e;
    }
    st.math.push_back(l1);
    st.math.push_back(l2);
    for (auto& x : r.steps.steps) d.steps.push_back(x);
    if (opt.steps) r.steps = d;
    std::vector<std::string> notes;
    for (const auto& m : modes)
        notes.push_back(core::hidden_mode_note(
            m, "a closed-loop pole for every gain, so the loop is never internally stable"));
    for (const auto& m : beside)
        if (!*m.stable)
            notes.push_back("the cancelled factor " + core::to_text(m.c.factor) +
                            " has a complex coefficient, which no Routh array holds: its modes "
                            "are counted from their exact roots beside the array");
    if (!hidden.is_equal(1))
        notes.push_back("the characteristic polynomial keeps the cancelled factor: " +
                        core::math("A(s) = (" + core::to_display(reduced_e) + ")*(" +
                                       core::to_display(hidden) + ")",
                                   "A(s) = \\left(" + core::to_latex(reduced_e) + "\\right)\\left(" +
                                       core::to_latex(hidden) + "\\right)"));
    ex common = core::gcd_or_one(num.to_expr(s), den.to_expr(s));
    if (common.has(s))
        notes.push_back(
            "G*H cancels " + core::to_text(core::factor_or_self(common)) +
            "; the factor stays in the characteristic polynomial (a closed-loop mode)");
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (!opt.has_shift) hidden_verdict(r);
    return r;
}

core::verification verify_routh(const routh_result& r, const core::context&) {
    core::verification v;
    v.done = true;
    v.what = "root counts against numeric roots (companion matrix + Newton, 30 digits)";
    auto numeric_counts = [&](const qpoly& p, root_counts& out) {
        // numeric roots of each square-free factor; jw decided where |Re| is tiny
        out = root_counts{};
        qpoly q = p;
        out.origin = q.strip_zero_roots();
        out.jw = out.origin;
        auto parts = core::squarefree_decomposition(q);
        for (size_t i = 0; i < parts.size(); ++i) {
            if (parts[i].degree() < 1) continue;
            auto nr = core::solve_numeric(parts[i], 30);
            if (nr.status != core::solver_status::ok) return false;
            for (const auto& z : nr.roots) {
                std::complex<double> c = core::to_complex(z);
                double tol = 1e-20 * std::max(1.0, std::abs(c));
                int m = static_cast<int>(i + 1);
                if (std::abs(c.real()) <= tol)
                    out.jw += m;
                else if (c.real() > 0)
                    out.rhp += m;
                else
                    out.lhp += m;
            }
        }
        return true;
    };
    if (r.parameters.empty()) {
        if (!r.roots || !r.polynomial.is_rational()) {
            v.done = false;
            return v;
        }
        root_counts c;
        if (!numeric_counts(qpoly::from_poly(r.polynomial), c)) {
            v.passed = false;
            return v;
        }
        v.passed = c == *r.roots;
        return v;
    }
    v.what = "the root counts at every cell sample against numeric roots (30 digits)";
    int checked = 0;
    for (const auto& sc : r.samples) {
        GiNaC::exmap at;
        for (size_t i = 0; i < r.parameters.size(); ++i) at[r.parameters[i]] = sc.values[i];
        std::vector<numeric> c;
        bool ok = true;
        int n = r.polynomial.degree();
        for (int k = 0; k <= n; ++k) { // lowest power first
            ex x = GiNaC::normal(r.polynomial.coeff(k).subs(at));
            if (!GiNaC::is_a<numeric>(x) || !GiNaC::ex_to<numeric>(x).is_rational())
                ok = false;
            else
                c.push_back(GiNaC::ex_to<numeric>(x));
        }
        if (!ok) continue;
        root_counts got;
        qpoly q(c);
        if (q.is_zero() || !numeric_counts(q, got)) continue;
        ++checked;
        if (got != sc.counts) {
            v.passed = false;
            v.max_error = 1;
        }
    }
    if (checked == 0) v.done = false;
    return v;
}

} // namespace sdomain::stability
