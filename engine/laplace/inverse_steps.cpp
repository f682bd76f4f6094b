// The derivation of the inverse transform the way the course writes it: long division with
// its quotient and remainder, the decomposition with unknown coefficients a_1, a_2, ...,
// cover-up residues with the cancelled fraction, the derivative formula at a repeated pole
// with (s - p)^m F(s) written out and differentiated, comparing coefficients for a quadratic
// factor and completing its square. How the engine really computes the coefficients
// (truncated power series, the extended Euclidean algorithm) is a --steps=proof step.
#include "core/print.h"
#include "core/prose.h"
#include "laplace/inverse_detail.h"

#include <algorithm>
#include <cctype>
#include <map>

namespace sdomain::laplace {

std::string inverse_options::time_label() const {
    std::string n = time_name;
    if (n.empty()) {
        n = name;
        if (!n.empty()) n[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(n[0])));
    }
    return n + "(t)";
}

namespace detail {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;
using core::math;

namespace {

ex norm(const ex& e) { return is_a<numeric>(e) ? e : GiNaC::normal(e); }

GiNaC::symbol& label_symbol(int k) {
    static std::map<int, GiNaC::symbol> syms;
    auto it = syms.find(k);
    if (it == syms.end()) it = syms.emplace(k, GiNaC::symbol("a" + std::to_string(k))).first;
    return it->second;
}

// The numerator over a factor of degree d in the unknowns: a_k (d = 1), a_k s + a_(k+1).
ex label_numerator(int first, int d, const ex& s) {
    ex numer = 0;
    for (int k = d - 1; k >= 0; --k) numer += label_symbol(first + (d - 1 - k)) * GiNaC::pow(s, k);
    return numer;
}

// An expression as a factor of a product: a sum in parentheses.
std::string factor_text(const ex& e) {
    std::string t = core::to_display(e);
    return is_a<GiNaC::add>(e) ? "(" + t + ")" : t;
}
std::string factor_latex(const ex& e) {
    std::string t = core::to_latex(e);
    return is_a<GiNaC::add>(e) ? "\\left(" + t + "\\right)" : t;
}

// A product's factor or a sum's term printed with a leading minus: -2, -a*b, -s - 2.
bool negative_form(const ex& e) {
    // Judged on the printed form, which gathers signs canonically: GiNaC may hold the same
    // coefficient as 1/(b - a) or -1/(a - b) from run to run.
    return core::to_text(e).rfind('-', 0) == 0;
}

void coefficient(core::math_line& m, const ex& c);

// num/den with a rational content of num taken out in front: (3/5)*(s + 2)/(s^2 + 2*s + 5)
// rather than a fraction inside the numerator.
void content_fraction(core::math_line& m, const ex& num, const ex& den) {
    ex n = GiNaC::expand(num);
    ex c = n.is_polynomial(GiNaC::lst{}) ? ex(n.integer_content()) : ex(1);
    if (!is_a<numeric>(n) && is_a<numeric>(c) && !c.is_equal(1) && !c.is_zero() &&
        !ex_to<numeric>(c).is_integer()) {
        coefficient(m, c);
        m.frac(GiNaC::collect(GiNaC::expand(n / c), GiNaC::lst{}), den);
        return;
    }
    m.frac(num, den);
}

// num/den as written; a power as the denominator without a second pair of parentheses
// (a2/(s + 1)^2, not a2/((s + 1)^2)).
void over(core::math_line& m, const ex& num, const ex& den) {
    if (is_a<GiNaC::power>(den) && (is_a<GiNaC::symbol>(num) || is_a<numeric>(num)))
        m.note(core::to_display(num) + "/" + core::to_display(den),
               "\\frac{" + core::to_latex(num) + "}{" + core::to_latex(den) + "}");
    else if (is_a<GiNaC::power>(den))
        m.note(factor_text(num) + "/" + core::to_display(den),
               "\\frac{" + core::to_latex(num) + "}{" + core::to_latex(den) + "}");
    else
        m.frac(num, den);
}

// "[(s + 1)^3*F(s)]" in both spellings.
core::math_line& bracket(core::math_line& m, const ex& fpow, const std::string& what) {
    bool bare = is_a<GiNaC::symbol>(fpow) || is_a<GiNaC::power>(fpow);
    std::string f = core::to_display(fpow), fl = core::to_latex(fpow);
    m.note("[" + (bare ? f : "(" + f + ")") + "*" + what + "]",
           "\\left[" + (bare ? fl : "\\left(" + fl + "\\right)") + " " + what + "\\right]");
    return m;
}

core::math_line& at_point(core::math_line& m, const ex& p) {
    m.note(" at s = " + core::to_display(p), "_{s = " + core::to_latex(p) + "}");
    return m;
}

// [e] at s = p, e written out.
core::math_line& bracket_value(core::math_line& m, const ex& num, const ex& den, const ex& p) {
    m.note("[", "\\left[").frac(num, den).note("]", "\\right]");
    return at_point(m, p);
}

// d^k/ds^k in both spellings, with its 1/k! (k >= 1).
core::math_line& derivative_op(core::math_line& m, int k, bool with_factorial) {
    std::string kk = std::to_string(k);
    if (with_factorial && k > 1) m.note("(1/" + kk + "!) ", "\\frac{1}{" + kk + "!}");
    if (k == 1)
        m.note("d/ds ", "\\frac{d}{ds}");
    else
        m.note("d^" + kk + "/ds^" + kk + " ", "\\frac{d^{" + kk + "}}{ds^{" + kk + "}}");
    return m;
}

// c times a fraction written as text: "(3/5)*", "3*", "zeta*", "-" signs handled by the
// caller; LaTeX \frac{3}{5}\cdot.
void coefficient(core::math_line& m, const ex& c) {
    if (c.is_equal(1)) return;
    bool num = is_a<numeric>(c);
    bool integer = num && ex_to<numeric>(c).is_integer();
    bool bare = integer || is_a<GiNaC::symbol>(c) || is_a<GiNaC::function>(c);
    std::string t = core::to_display(c);
    m.note((bare ? t : "(" + t + ")") + "*", factor_latex(c) + (num ? "\\cdot " : " "));
}

// "s = p" inline.
std::string point(const ex& p) {
    return core::math("s = " + core::to_display(p), "s = " + core::to_latex(p));
}


// Small enough to write out by hand (the course's size).
bool small_fraction(const ex& num, const ex& den, const ex& s) {
    ex n = GiNaC::expand(num), d = GiNaC::expand(den);
    return n.degree(s) <= 5 && d.degree(s) <= 5 && core::to_display(n).size() < 80 &&
           core::to_display(d).size() < 80;
}

} // namespace

std::string conjugate_pair_math(const ex& re, const ex& im, bool with_s) {
    std::string i = core::to_display(im * GiNaC::I), il = core::to_latex(im * GiNaC::I);
    std::string plain = re.is_zero() ? "±" + i : core::to_display(re) + " ± " + i;
    std::string latex = re.is_zero() ? "\\pm " + il : core::to_latex(re) + " \\pm " + il;
    return with_s ? math("s = " + plain, "s = " + latex) : math(plain, latex);
}

core::math_line course_expansion(const pf_result& pf, const ex& s) {
    core::math_line l;
    bool first = true;
    auto put = [&](const ex& e) {
        bool neg = negative_form(e);
        if (neg)
            l.note(first ? "-" : " - ", first ? "-" : " - ");
        else if (!first)
            l.note(" + ", " + ");
        first = false;
        l << (neg ? ex(-e) : e);
    };
    ex Q = numerator_expr(pf.polynomial, s);
    if (!Q.is_zero()) put(Q);
    for (const auto& term : pf.terms) {
        ex f = term.factor.expr(s);
        for (int j = 1; j <= term.factor.multiplicity; ++j) {
            ex n = GiNaC::collect(numerator_expr(term.numerators[j - 1], s), s);
            if (n.is_zero()) continue;
            bool neg = negative_form(n);
            ex a = neg ? ex(-n) : n;
            if (neg)
                l.note(first ? "-" : " - ", first ? "-" : " - ");
            else if (!first)
                l.note(" + ", " + ");
            first = false;
            if (is_a<numeric>(a))
                l << a * GiNaC::pow(f, -j); // 3/(5*s), 2/(s + 1)
            else
                content_fraction(l, a, GiNaC::pow(f, j));
        }
    }
    if (first) l << ex(0);
    return l;
}

// --- the group: division and decomposition ---------------------------------------------

void step_writer::group(const work_group& g, const pf_result& pf) {
    bool constant = !g.c.is_equal(1);
    std::string F = opt.transform_label();
    ex N = g.fr.num_expr(s), D = g.fr.den_expanded(s);
    proper_num = N;
    if (!pf.polynomial.empty())
        proper_num = GiNaC::collect(norm(GiNaC::expand(N - numerator_expr(pf.polynomial, s) * D)), s);
    if (!pf.polynomial.empty()) division(g, pf);

    std::string title = "Partial fractions";
    if (!g.T.is_zero()) title += " of the part delayed by " + math(g.T);
    if (constant) title += " of the part with the constant factor " + math(g.c);
    std::string fname = g.T.is_zero() && !constant ? F : "R(s)";
    group_name = fname;
    std::string prose = "Factor the denominator; " + math(fname, fname) +
                        " is a sum of fractions over the factors, " + math("a_k", "a_k") +
                        " the coefficients to find.";
    if (constant)
        prose += " The factor " + math(g.c) + " is free of s: a constant, kept aside (" +
                 math("L^-1[c R(s)] = c L^-1[R(s)]",
                      "\\mathcal{L}^{-1}[c\\,R(s)] = c\\,\\mathcal{L}^{-1}[R(s)]") +
                 ").";
    core::step& st = steps.add(title, prose);
    core::math_line ml;
    ml.note(fname, fname).eq();
    // F as given first when the monic form differs (1/(s*(T*s + 1)) = (1/T)*1/(s*(s + 1/T)))
    core::math_line monic;
    ex den = g.fr.den_expr(s);
    bool scaled = !N.has(s) && !(is_a<numeric>(N) && ex_to<numeric>(N).is_integer());
    if (scaled) {
        coefficient(monic, N);
        over(monic, 1, den);
    } else {
        over(monic, N, den);
    }
    if (!(g.R - N / den).is_zero()) {
        ml << g.R;
        ml.eq();
    }
    ml.pieces.insert(ml.pieces.end(), monic.pieces.begin(), monic.pieces.end());
    ml.eq();
    bool first = true;
    if (!pf.polynomial.empty()) {
        ml << numerator_expr(pf.polynomial, s);
        first = false;
    }
    // the unknowns, their values and their cofactors (for comparing coefficients)
    label_values.clear();
    label_terms.clear();
    compared = false;
    group_degree = g.fr.den_degree();
    int lbl = next_label;
    for (size_t i = 0; i < pf.terms.size(); ++i) {
        const auto& term = pf.terms[i];
        ex f = term.factor.expr(s);
        int d = term.factor.degree(), m = term.factor.multiplicity;
        ex others = 1;
        for (size_t j = 0; j < pf.terms.size(); ++j)
            if (j != i) others *= GiNaC::pow(pf.terms[j].factor.expr(s), pf.terms[j].factor.multiplicity);
        for (int j = 1; j <= m; ++j) {
            ex numer = label_numerator(lbl, d, s);
            const auto& values = term.numerators[j - 1];
            for (int k = d - 1; k >= 0; --k)
                label_values[label_symbol(lbl + (d - 1 - k))] =
                    static_cast<size_t>(k) < values.size() ? values[k] : ex(0);
            label_terms.push_back({numer, others * GiNaC::pow(f, m - j)});
            lbl += d;
            if (!first) ml.note(" + ", " + ");
            first = false;
            over(ml, numer, GiNaC::pow(f, j));
        }
    }
    st.math.push_back(ml);
}

void step_writer::division(const work_group& g, const pf_result& pf) {
    std::string F = opt.transform_label();
    ex N = g.fr.num_expr(s), D = g.fr.den_expanded(s);
    ex Q = numerator_expr(pf.polynomial, s);
    core::step& st = steps.add(
        "Long division",
        math(F, F) + " is not proper (the numerator's degree is not below the denominator's): "
                     "divide. The quotient " +
            math(Q) + " is the polynomial part, whose inverse is a sum of impulses (" +
            math("L^-1[s^k] = delta^(k)(t)", "\\mathcal{L}^{-1}[s^k] = \\delta^{(k)}(t)") +
            "); the remainder " + math(proper_num) +
            " over the denominator is the proper part.");
    core::math_line l;
    l << N;
    l.note(" = " + factor_text(Q) + "*" + factor_text(D), " = " + factor_latex(Q) + factor_latex(D));
    if (!proper_num.is_zero()) {
        bool neg = negative_form(proper_num);
        l.note(neg ? " - " : " + ", neg ? " - " : " + ") << (neg ? ex(-proper_num) : proper_num);
    }
    st.math.push_back(l);
    core::math_line l2;
    std::string fname = g.T.is_zero() && g.c.is_equal(1) ? F : "R(s)";
    l2.note(fname, fname).eq() << Q;
    if (!proper_num.is_zero()) l2.note(" + ", " + ").frac(proper_num, g.fr.den_expr(s));
    st.math.push_back(l2);
}

// --- the coefficients over one factor ----------------------------------------------------

void step_writer::factor(const work_group&, const pf_factor_term& term, const factor_term& ft,
                         const ex& C) {
    if (ft.kind == factor_term::real_pole) {
        if (term.factor.multiplicity == 1)
            simple_pole(term, C);
        else
            repeated_pole(term, C);
        return;
    }
    if (ft.kind == factor_term::numeric_roots) {
        numeric_factor(term, ft);
        return;
    }
    quadratic(term, ft);
}

void step_writer::simple_pole(const pf_factor_term& term, const ex& C) {
    ex f = term.factor.expr(s);
    ex p = norm(-term.factor.coeffs[0]);
    const std::string& F = group_name;
    core::step& st = steps.add("Residue at " + point(p),
                               "Cover-up: multiply " + math(F, F) + " by " + math(f) +
                                   ", cancel, and put " + point(p) + ".");
    core::math_line l;
    l << label_symbol(next_label);
    l.eq();
    bracket(l, f, F);
    at_point(l, p).eq();
    if (small_fraction(proper_num, C, s))
        bracket_value(l, proper_num, C, p).eq();
    else
    {
        l.note("[N(s)/C(s)]", "\\left[\\frac{N(s)}{C(s)}\\right]");
        at_point(l, p).eq();
    }
    l << (term.numerators[0].empty() ? ex(0) : term.numerators[0][0]);
    st.math.push_back(l);
    ++next_label;
}

void step_writer::repeated_pole(const pf_factor_term& term, const ex& C) {
    int m = term.factor.multiplicity;
    ex f = term.factor.expr(s), fm = GiNaC::pow(f, m);
    ex p = norm(-term.factor.coeffs[0]);
    const std::string& F = group_name;
    std::string mm = std::to_string(m);
    core::step& st = steps.add(
        "Repeated pole " + point(p) + " (multiplicity " + mm + ")",
        "The derivative formula, with " +
            math(core::to_display(fm) + " " + F, core::to_latex(fm) + " " + F) +
            " written out and differentiated:");
    core::math_line formula;
    formula.note("a_(m-k) = (1/k!) d^k/ds^k [(s - p)^m " + F + "] at s = p",
                 "a_{m-k} = \\frac{1}{k!}\\frac{d^{k}}{ds^{k}}\\left[(s-p)^{m} " + F +
                     "\\right]_{s=p}");
    st.math.push_back(formula);
    // G = (s - p)^m F(s) cancelled, and its derivatives
    ex G = norm(proper_num / C);
    bool written = m <= 4 && small_fraction(proper_num, C, s);
    std::vector<ex> dG;
    if (written) {
        core::math_line l;
        bracket(l, fm, F).eq();
        if (C.is_equal(1))
            l << proper_num;
        else
            l.frac(proper_num, C);
        st.math.push_back(l);
        dG.push_back(G);
        for (int k = 1; k < m; ++k) {
            dG.push_back(norm(GiNaC::diff(dG.back(), ex_to<GiNaC::symbol>(s))));
            core::math_line lk;
            derivative_op(lk, k, false);
            bracket(lk, fm, F).eq() << dG.back();
            st.math.push_back(lk);
        }
    }
    for (int k = 0; k < m; ++k) {
        int j = m - k; // over f^j
        core::math_line l;
        l << label_symbol(next_label + j - 1);
        l.eq();
        if (k > 0) derivative_op(l, k, true);
        bracket(l, fm, F);
        at_point(l, p).eq();
        if (written) {
            if (k > 1) l.note("(1/" + std::to_string(k) + "!)", "\\frac{1}{" + std::to_string(k) + "!}");
            bracket_value(l, dG[k], 1, p).eq();
        }
        l << (term.numerators[j - 1].empty() ? ex(0) : term.numerators[j - 1][0]);
        st.math.push_back(l);
    }
    next_label += m;
    steps.add_proof("Repeated pole " + point(p) + ": the derivatives by series",
                    "The engine does not differentiate: the derivatives are the Taylor "
                    "coefficients of " +
                        math("(s - p)^m " + F + " = N(s)/C(s)", "(s-p)^{m} " + F + " = N(s)/C(s)") +
                        " at p, found by putting " + math("s = p + h", "s = p + h") +
                        " and dividing the truncated series.");
}

void step_writer::quadratic(const pf_factor_term& term, const factor_term& ft) {
    int m = term.factor.multiplicity, d = term.factor.degree();
    ex f = term.factor.expr(s);
    std::string F = opt.transform_label();
    bool complex = ft.kind == factor_term::complex_pair;
    bool show = !compared && group_degree <= 6;
    bool alone = label_terms.size() == 1; // F = (a1 s + a2)/f: the numerator is read off
    core::step& st = steps.add(
        std::string(complex ? "Complex pair" : "Real pair") + " from " + math(f),
        alone  ? std::string("The numerator over ") + math(f) + " is the numerator of " +
                    math(group_name, group_name) + "."
        : show ? "Compare coefficients: put the fractions over the common denominator and equate "
                 "the numerators, power by power of " +
                     math("s", "s") + " (the coefficients found by cover-up included)."
             : compared ? std::string("The numerators over ") + math(f) +
                              " come from the same coefficient equations."
                        : "Compare coefficients: put the fractions over the common denominator "
                          "and equate the numerators, power by power of " +
                              math("s", "s") + " (" + std::to_string(group_degree) +
                              " linear equations, solved exactly; too long to write out here).");
    if (show && !alone) {
        compared = true;
        // N(s) = sum numerator * cofactor
        core::math_line id;
        id << proper_num;
        id.eq();
        std::string t, tl;
        ex rhs = 0;
        for (size_t i = 0; i < label_terms.size(); ++i) {
            const auto& [numer, cof] = label_terms[i];
            rhs += numer * cof;
            if (i) {
                t += " + ";
                tl += " + ";
            }
            if (cof.is_equal(1)) {
                t += core::to_display(numer);
                tl += core::to_latex(numer);
            } else {
                t += factor_text(numer) + "*" + factor_text(cof);
                tl += factor_latex(numer) + " " + factor_latex(cof);
            }
        }
        id.note(t, tl);
        st.math.push_back(id);
        ex r = GiNaC::expand(rhs), n = GiNaC::expand(proper_num);
        for (int k = group_degree - 1; k >= 0; --k) {
            core::math_line e;
            std::string kk = std::to_string(k);
            e.note("s^" + kk + ": ", "s^{" + kk + "}:\\quad ");
            e << GiNaC::collect(r.coeff(s, k), GiNaC::lst{});
            e.eq() << norm(n.coeff(s, k));
            st.math.push_back(e);
        }
    }
    // the solved unknowns of this factor
    core::math_line sol;
    bool first = true;
    for (int j = 1; j <= m; ++j)
        for (int k = 0; k < d; ++k) {
            ex a = label_symbol(next_label + (j - 1) * d + k);
            if (!first) sol.note(",  ", ",\\quad ");
            first = false;
            sol << a;
            sol.eq() << label_values[a];
        }
    st.math.push_back(sol);
    next_label += d * m;
    if (!ft.beta.is_zero() || !ft.alpha.is_zero()) complete_square(ft, st);
    // after the course step is complete: adding a step moves the vector (st would dangle)
    steps.add_proof("The numerators over " + math(f) + " by the extended Euclidean algorithm",
                    m == 1 ? "The engine reduces " + math("N(s) * C(s)^-1", "N(s)\\,C(s)^{-1}") +
                                 " modulo the factor (extended Euclid): the numerator's value "
                                 "at the roots, without solving the equations."
                           : "The engine writes " + math("N(s) * C(s)^-1", "N(s)\\,C(s)^{-1}") +
                                 " modulo the factor's power in powers of the factor (extended "
                                 "Euclid; no differentiation).");
}

// s^2 + b s + c = (s + alpha)^2 +- beta^2, and (A s + B)/q split into the table's forms
// A (s + alpha)/q + (B - A alpha)/q, the second written k * beta/q for a numeric beta.
void step_writer::complete_square(const factor_term& ft, core::step& st) {
    bool complex = ft.kind == factor_term::complex_pair;
    ex u = s + ft.alpha;
    std::string square = core::power_text(u, 2) + (complex ? " + " : " - ") + core::power_text(ft.beta, 2);
    std::string square_latex =
        core::power_latex(u, 2) + (complex ? " + " : " - ") + core::power_latex(ft.beta, 2);
    // power_text is the canonical form; people read j and the display spacing
    // s^2 + 1 = s^2 + 1^2 says nothing
    if (!(ft.alpha.is_zero() && ft.beta.is_equal(1))) {
        core::math_line l;
        l << ft.factor;
        l.note(" = " + square, " = " + square_latex);
        st.math.push_back(l);
    }
    st.text += " Complete the square: ";
    if (complex)
        st.text += "the roots are " + conjugate_pair_math(-ft.alpha, ft.beta, false) +
                   "; the table gives " +
                   math("L[e^(-at) cos(bt)] = (s+a)/((s+a)^2+b^2)",
                        "\\mathcal{L}[e^{-at}\\cos bt] = \\frac{s+a}{(s+a)^2+b^2}") +
                   " and " +
                   math("L[e^(-at) sin(bt)] = b/((s+a)^2+b^2)",
                        "\\mathcal{L}[e^{-at}\\sin bt] = \\frac{b}{(s+a)^2+b^2}") +
                   ".";
    else
        st.text += "the real roots are " +
                   math(core::to_display(-ft.alpha) + " ± " + core::to_display(ft.beta),
                        core::to_latex(-ft.alpha) + " \\pm " + core::to_latex(ft.beta)) +
                   "; the table gives " +
                   math("L[e^(-at) cosh(bt)] = (s+a)/((s+a)^2-b^2)",
                        "\\mathcal{L}[e^{-at}\\cosh bt] = \\frac{s+a}{(s+a)^2-b^2}") +
                   " and " +
                   math("L[e^(-at) sinh(bt)] = b/((s+a)^2-b^2)",
                        "\\mathcal{L}[e^{-at}\\sinh bt] = \\frac{b}{(s+a)^2-b^2}") +
                   ".";
    if (ft.multiplicity != 1) return;
    const ex& R = ft.numerators[0];
    ex A = norm(R.coeff(s, 1)), B = norm(R.coeff(s, 0));
    ex rest = norm(B - A * ft.alpha); // over q, beside A (s + alpha)/q
    bool numeric_beta = is_a<numeric>(ft.beta);
    std::string q = "(" + square + ")";
    core::math_line l2;
    if (negative_form(R))
        content_fraction(l2.note("-", "-"), norm(-R), ft.factor);
    else
        content_fraction(l2, R, ft.factor);
    l2.eq();
    bool any = false;
    // the sign before the next term: "-" first, " - " or " + " after a term
    auto sign = [&](bool neg) {
        if (neg)
            l2.note(any ? " - " : "-", any ? " - " : "-");
        else if (any)
            l2.note(" + ", " + ");
        any = true;
    };
    auto put = [&](const ex& c, const std::string& frac_text, const std::string& frac_latex) {
        bool neg = negative_form(c);
        ex a = neg ? ex(-c) : c;
        sign(neg);
        any = true;
        coefficient(l2, a);
        l2.note(frac_text, frac_latex);
    };
    if (!A.is_zero())
        put(A, factor_text(u) + "/" + q,
            "\\frac{" + core::to_latex(u) + "}{" + square_latex + "}");
    if (!rest.is_zero()) {
        if (numeric_beta) {
            put(norm(rest / ft.beta), core::to_display(ft.beta) + "/" + q,
                "\\frac{" + core::to_latex(ft.beta) + "}{" + square_latex + "}");
        } else {
            // symbolic beta: the numerator as it stands (the course's zeta*wn/(...))
            bool neg = negative_form(rest);
            ex a = neg ? ex(-rest) : rest;
            sign(neg);
            l2.note(factor_text(a) + "/" + q, "\\frac{" + core::to_latex(a) + "}{" + square_latex + "}");
        }
    }
    st.math.push_back(l2);
}

void step_writer::numeric_factor(const pf_factor_term& term, const factor_term& ft) {
    int m = term.factor.multiplicity, d = term.factor.degree();
    core::step& st = steps.add(
        "Irreducible factor " + math(ft.factor),
        "No linear or quadratic factors over " + math("Q", "\\mathbb{Q}") +
            ": the numerators over it are exact (the coefficient equations); its roots are "
            "computed numerically (30 digits), and the residues there.");
    for (int j = 1; j <= m; ++j) {
        core::math_line l;
        l << label_numerator(next_label + (j - 1) * d, d, s);
        l.eq() << ft.numerators[j - 1];
        st.math.push_back(l);
    }
    next_label += m * d;
    steps.add_proof("The numerators over " + math(ft.factor) + " by the extended Euclidean algorithm",
                    "The engine computes them as " + math("N(s) * C(s)^-1", "N(s)\\,C(s)^{-1}") +
                        " modulo the factor (extended Euclid).");
}

void step_writer::inverse(const inverse_result& r, bool delays) {
    bool pairs = std::any_of(r.factors.begin(), r.factors.end(), [](const factor_term& f) {
        return f.kind == factor_term::complex_pair;
    });
    bool impulses = !r.impulses.empty();
    const ex& result = r.result;
    std::string text =
        "The table, term by term: " +
        math("L^-1[1/(s-p)^n] = t^(n-1)/(n-1)! e^(pt)",
             "\\mathcal{L}^{-1}\\left[\\frac{1}{(s-p)^{n}}\\right] = \\frac{t^{n-1}}{(n-1)!}e^{pt}");
    if (pairs) text += "; complex pairs in real form (the completed squares above)";
    if (impulses)
        text += "; " + math("L^-1[s^k] = delta^(k)(t)", "\\mathcal{L}^{-1}[s^k] = \\delta^{(k)}(t)");
    if (delays)
        text += "; a delay " + math("exp(-T*s)", "e^{-Ts}") + " shifts its part to " +
                math("t - T", "t - T") + " and switches it on with " + math("u(t - T)", "u(t - T)");
    text += ".";
    core::step& st = steps.add("Invert term by term", text);
    core::math_line l;
    std::string lhs = opt.time_label();
    l.note(lhs, lhs).eq() << result;
    st.math.push_back(l);
}

} // namespace detail
} // namespace sdomain::laplace
