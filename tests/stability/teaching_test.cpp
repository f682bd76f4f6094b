// The Routh and stability derivations as the course writes them (issue 15; the teaching
// review's defects 2, 3, 5, 11, 12, 16 and 22): golden lines in plain text and in LaTeX.
#include "stability/routh.h"

#include "core/context.h"
#include "core/parser.h"
#include "core/prose.h"
#include "support/expr.h"

#include <doctest/doctest.h>

#include <string>

using namespace sdomain;
using GiNaC::ex;

namespace {

ex parse_s(const std::string& text, core::context& ctx) { return test_support::s_expr(text, ctx); }
ex parse_c(const std::string& text, core::context& ctx) { return test_support::constants_expr(text, ctx); }

const core::step* find_step(const stability::routh_result& r, const std::string& title) {
    for (const auto& st : r.steps.steps)
        if (core::prose_text(st.title) == title) return &st;
    return nullptr;
}

// Every plain (text) form of a step's formula lines, joined.
std::string math_text(const core::step& st) {
    std::string out;
    for (const auto& m : st.math) {
        for (const auto& pc : m.pieces) out += pc.is_expr ? "<expr>" : pc.plain;
        out += "\n";
    }
    return out;
}
std::string math_latex(const core::step& st) {
    std::string out;
    for (const auto& m : st.math) {
        for (const auto& pc : m.pieces) out += pc.is_expr ? "<expr>" : pc.latex;
        out += "\n";
    }
    return out;
}

bool contains(const std::string& hay, const std::string& needle) {
    return hay.find(needle) != std::string::npos;
}

} // namespace

TEST_CASE("defect 16: the epsilon case names its pair of roots from the row above") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^3+2*s^2+s+2", ctx), ctx);
    REQUIRE(r.table.special.size() == 1);
    const auto& sc = r.table.special[0];
    CHECK(sc.kind == stability::special_kind::zero_first_element);
    CHECK(sc.whole_row);
    CHECK(!sc.repeats_earlier);
    std::string m = stability::epsilon_meaning(r, sc);
    CHECK(core::prose_text(m) == "The signs above and below epsilon (row s^1) agree: a pair of "
                                 "imaginary roots, from the row above: p(s) = 2*s^2 + 2 = 0, "
                                 "s = ±j.");
    CHECK(contains(core::prose_latex(m), "$\\varepsilon$ (row $s^{1}$) agree"));
    CHECK(contains(core::prose_latex(m), "$p(s) = 2 s^{2} + 2 = 0$, $s = \\pm j$."));
    const core::step* fc = find_step(r, "First column");
    REQUIRE(fc);
    CHECK(contains(core::prose_text(fc->text),
                   "judged by its leading term as epsilon -> 0+. The signs above and below"));
    CHECK(contains(core::prose_latex(fc->text), "$\\varepsilon \\to 0^+$"));
}

TEST_CASE("defect 16: a second row of zeros (one entry) has repeated roots on the axis") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^5+s^4+2*s^3+2*s^2+s+1", ctx), ctx);
    REQUIRE(r.table.special.size() == 2);
    const auto& second = r.table.special[1];
    CHECK(second.power == 1);
    CHECK(second.whole_row);
    CHECK(second.repeats_earlier);
    std::string m = core::prose_text(stability::epsilon_meaning(r, second));
    CHECK(contains(m, "p(s) = s^2 + 1 = 0, s = ±j."));
    CHECK(contains(m, "repeated roots on the imaginary axis, so the response grows without bound"));
    const core::step* st = find_step(r, "Row s^1: a zero first element");
    REQUIRE(st);
    CHECK(contains(core::prose_text(st->text),
                   "a second row of zeros, with the auxiliary polynomial p(s) = s^2 + 1 from row s^2"));
}

TEST_CASE("defect 5: the zero row names A(s) the tested and p(s) the auxiliary polynomial") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^5+2*s^4+24*s^3+48*s^2-25*s-50", ctx), ctx);
    const core::step* st = find_step(r, "Row s^3: a row of zeros");
    REQUIRE(st);
    CHECK(core::prose_text(st->text) ==
          "The auxiliary polynomial p(s) comes from the row above; the zero row is replaced by "
          "the coefficients of dp/ds. The roots of p(s) are roots of A(s), symmetric about the "
          "origin.");
    std::string t = math_text(*st), l = math_latex(*st);
    CHECK(contains(t, "p(s) = 2*s^4 + 48*s^2 - 50\n"));
    CHECK(contains(t, "dp/ds = 8*s^3 + 96*s\n"));
    CHECK(contains(t, "p(s) = 0:  s = ±1, ±5j\n"));
    CHECK(contains(l, "p(s) = 2 s^{4} + 48 s^{2} - 50\n"));
    CHECK(contains(l, "\\frac{dp}{ds} = 8 s^{3} + 96 s\n"));
    CHECK(contains(l, "s = \\pm 1,\\ \\pm 5j"));
}

TEST_CASE("defect 2: the prose of the array typesets its mathematics") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^3-3*s+2", ctx), ctx);
    const core::step* first = find_step(r, "Rows s^3 and s^2");
    REQUIRE(first);
    CHECK(core::prose_latex(first->text) ==
          "Row $s^{3}$ holds $a_0, a_2, a_4, \\ldots$; row $s^{2}$ holds $a_1, a_3, a_5, \\ldots$");
    const core::step* row = find_step(r, "Row s^1");
    REQUIRE(row);
    CHECK(core::prose_text(row->text) == "Each entry from the two rows above, as b1 = (a1*a2 - a0*a3)/a1.");
    CHECK(contains(core::prose_latex(row->text), "$b_{1} = (a_{1} a_{2} - a_{0} a_{3})/a_{1}$"));
    CHECK(core::prose_latex(row->title) == "Row $s^{1}$");
    const core::step* nec = find_step(r, "Necessary condition");
    REQUIRE(nec);
    CHECK(contains(core::prose_latex(nec->text), "Missing power: $s^{2}$."));
}

TEST_CASE("defect 3: two gains -- conditions with subscripts, the cells a proof step") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)", ctx), ctx);
    const core::step* cond = find_step(r, "Conditions from the first column");
    REQUIRE(cond);
    std::string l = math_latex(*cond);
    CHECK(contains(l, "K_{2} > 0\n"));
    CHECK(contains(l, "\\frac{K_{2}}{"));
    CHECK(contains(l, "K_{1} > 0\n"));
    REQUIRE(r.candidate_conditions.size() == r.candidate_conditions_latex.size());
    const core::step* cells = find_step(r, "Cells of the (K1, K2) plane");
    REQUIRE(cells);
    CHECK(cells->proof);
    CHECK(cells->math.empty()); // the counts are words in its text, not maths run together
    CHECK(contains(core::prose_text(cells->text), "4 boundary factors, 3 critical values of K1, 8 cells, 1 of them stable."));
    const core::step* fc = find_step(r, "First column");
    REQUIRE(fc);
    CHECK(contains(core::prose_text(fc->text), "A ? is a sign that depends on K1 and K2."));
    CHECK(contains(core::prose_latex(fc->text), "depends on $K_{1}$ and $K_{2}$."));
    CHECK(core::prose_text(stability::stable_set_prose(r)) == "K1 > 0 and K2 > 0");
    CHECK(core::prose_latex(stability::stable_set_prose(r)) == "$K_{1} > 0$ and $K_{2} > 0$");
}

TEST_CASE("defect 16: K/(s(s+1)(s+2)) -- 0 < K < 6 and the auxiliary polynomial at K = 6") {
    core::context ctx;
    ex g = parse_s("K/(s*(s+1)*(s+2))", ctx);
    auto r = stability::analyze_stability(g, ex(1), false, ctx);
    CHECK(core::prose_text(stability::stable_set_prose(r)) == "0 < K < 6");
    CHECK(core::prose_latex(stability::stable_set_prose(r)) == "$0 < K < 6$");
    const stability::boundary_view* at6 = nullptr;
    for (const auto& b : r.boundary)
        if (b.gain.text == "6") at6 = &b;
    REQUIRE(at6);
    REQUIRE(at6->auxiliary_solved);
    CHECK(at6->auxiliary_power == 2);
    CHECK(at6->zero_power == 1);
    CHECK(stability::polynomial_text(at6->auxiliary, ctx.s()) == "3*s^2 + 6");
    const core::step* ends = find_step(r, "At the ends of the range");
    REQUIRE(ends);
    CHECK(!ends->proof);
    CHECK(math_text(*ends) == "K = 6:  p(s) = 3*s^2 + 6 = 0,  s = ±j*sqrt(2)\n");
    CHECK(math_latex(*ends) == "K = 6:\\quad p(s) = 3 s^{2} + 6 = 0,\\quad s = \\pm j \\sqrt{2}\n");
    CHECK(contains(core::prose_text(ends->text),
                   "At K = 6 row s^1 is a row of zeros: the auxiliary polynomial from row s^2 at "
                   "K = 6 gives the roots s = ±j*sqrt(2) on the imaginary axis"));
    const core::step* check = find_step(r, "The ends of the range, checked");
    REQUIRE(check);
    CHECK(check->proof); // the gcd method stays, as a proof step
    CHECK(contains(core::prose_text(check->text), "gcd(A(s), A(-s))"));
    const core::step* conds = find_step(r, "Stability conditions");
    REQUIRE(conds);
    CHECK(core::prose_text(conds->text) == "Stable for 0 < K < 6.");
}

TEST_CASE("defect 11: the course's steps hold no proof machinery and cite no project file") {
    for (const char* p : {"s^3-3*s+2", "s^5+2*s^4+24*s^3+48*s^2-25*s-50", "s^3+2*s^2+s+2",
                          "s^3+3*s^2+2*s+K", "s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)",
                          "s^4 + a*s^3 + b*s^2 + a*b*s + c"}) {
        const std::string input = p;
        CAPTURE(input);
        core::context ctx;
        auto r = stability::analyze_routh(parse_s(p, ctx), ctx);
        bool proof = false;
        for (const auto& st : r.steps.steps) {
            proof = proof || st.proof;
            std::string all = core::prose_text(st.title) + " " + core::prose_text(st.text) + " " +
                              math_text(st);
            CHECK(!contains(all, "DESIGN"));
            CHECK(!contains(all, "§"));
            if (st.proof) continue;
            CAPTURE(all);
            for (const char* word : {"Sturm", "gcd", "Cauchy", "cylindrical", "Lienard", "Brent",
                                     "Hurwitz determinant D_(n-1)", "cells"})
                CHECK(!contains(all, word));
        }
        // the engine's certificate is there, for --steps=proof (never stable by a vanishing
        // Hurwitz determinant needs none)
        if (std::string(p).find("a*b") == std::string::npos) CHECK(proof);
    }
}

TEST_CASE("defect 12: no empty steps, no step titled like the command") {
    for (const char* p : {"s^2 + F*s + Kp", "s^3+3*s^2+2*s+K", "s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)"}) {
        CAPTURE(p);
        core::context ctx;
        if (std::string(p) == "s^2 + F*s + Kp") {
            ctx.add_assumption({parse_c("F", ctx), core::relation::gt, "F>0"});
            ctx.add_assumption({parse_c("Kp", ctx), core::relation::gt, "Kp>0"});
        }
        auto r = stability::analyze_routh(parse_s(p, ctx), ctx);
        for (const auto& st : r.steps.steps) {
            CAPTURE(core::prose_text(st.title));
            CHECK((!st.text.empty() || !st.math.empty()));
            CHECK(core::prose_text(st.title).rfind("Routh", 0) != 0);
        }
    }
}

TEST_CASE("issue 15 item 6: never stable is said in words") {
    core::context ctx;
    auto r = stability::analyze_routh(parse_s("s^4 + a*s^3 + b*s^2 + a*b*s + c", ctx), ctx);
    CHECK(stability::stable_set_prose(r).empty());
    const core::step* st = find_step(r, "Never stable");
    REQUIRE(st);
    CHECK(core::prose_text(st->text).rfind("No values of a, b and c make the polynomial stable: "
                                           "the Hurwitz determinant D_2 = a1*a2 - a0*a3",
                                           0) == 0);
    CHECK(contains(core::prose_latex(st->text), "$\\Delta_{2} = a_1 a_2 - a_0 a_3"));
}

TEST_CASE("issue 15 item 7: the shift reads s = z - 1/2") {
    core::context ctx;
    stability::routh_options o;
    o.has_shift = true;
    o.shift = GiNaC::numeric(1, 2);
    auto r = stability::analyze_routh(parse_s("s^3+3*s^2+2*s+K", ctx), ctx, o);
    std::string plain, latex;
    stability::shift_forms(r, plain, latex);
    CHECK(plain == "z - 1/2");
    CHECK(latex == "z - \\frac{1}{2}");
    const core::step* st = find_step(r, "Shift");
    REQUIRE(st);
    CHECK(core::prose_text(st->text).rfind("Substitute s = z - 1/2: ", 0) == 0);
    o.shift = -2;
    core::context c2;
    auto r2 = stability::analyze_routh(parse_s("s^2+s+1", c2), c2, o);
    stability::shift_forms(r2, plain, latex);
    CHECK(plain == "z + 2");
}
