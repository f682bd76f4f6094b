#include "core/context.h"
#include "core/parser.h"
#include "core/prose.h"
#include "core/transfer_function.h"
#include "render/report.h"
#include "render/tf_render.h"

#include <doctest/doctest.h>

using namespace sdomain;
using GiNaC::ex;

namespace {
render::report sample(const core::context& ctx, core::derivation& d) {
    const ex& s = ctx.s();
    render::report r;
    r.title = "Sample";
    core::math_line head;
    head.note("G(s)", "G(s)").eq().frac(s + 1, s * s + 2);
    r.display({head});
    r.fields({{"order", render::text_line("2", "2")}, {"poles", render::expr_line(GiNaC::sqrt(ex(2)) * GiNaC::I)}});
    render::table t;
    t.header = {"a", "b"};
    t.rows.push_back({render::expr_line(s), render::expr_line(ex(GiNaC::numeric(1, 2)))});
    r.add_table(t);
    r.notes = {"a note: " + core::math("K < 0", "K < 0") + " & 5% -- a*b"};
    auto& st = d.add("First at " + core::math(GiNaC::pow(s, 3)), "Prose with " + core::math_name("zeta") + ".");
    core::math_line m;
    m.note("x", "x").eq() << ex(3);
    st.math.push_back(m);
    auto& pr = d.add_proof("Sturm chain", "A certificate.");
    pr.math.push_back(m);
    r.steps = &d;
    return r;
}
} // namespace

TEST_CASE("render: text writer (golden)") {
    core::context ctx;
    core::derivation d;
    render::report r = sample(ctx, d);
    render::options o;
    o.steps = true;
    std::string want = "Sample\n"
                       "======\n"
                       "  G(s) = (s + 1)/(s^2 + 2)\n"
                       "\n"
                       "order  2\n"
                       "poles  j*sqrt(2)\n"
                       "\n"
                       "  a  b\n"
                       "  ------\n"
                       "  s  1/2\n"
                       "\n"
                       "Notes\n"
                       "  - a note: K < 0 & 5% -- a*b\n"
                       "\n"
                       "Derivation\n"
                       "----------\n"
                       "1. First at s^3\n"
                       "   Prose with zeta.\n"
                       "     x = 3\n";
    CHECK(render::write(r, o) == want);
    o.proof = true; // --steps=proof adds the engine's certificate, marked as a check
    CHECK(render::write(r, o) == want + "2. [check] Sturm chain\n"
                                        "   A certificate.\n"
                                        "     x = 3\n");
}

TEST_CASE("render: markdown writer (golden)") {
    core::context ctx;
    core::derivation d;
    render::report r = sample(ctx, d);
    render::options o;
    o.fmt = render::format::markdown;
    std::string want = "## Sample\n"
                       "\n"
                       "$$G(s) = \\frac{s + 1}{s^{2} + 2}$$\n"
                       "\n"
                       "- **order:** $2$\n"
                       "- **poles:** $j \\sqrt{2}$\n"
                       "\n"
                       "| a | b |\n"
                       "| --- | --- |\n"
                       "| $s$ | $\\frac{1}{2}$ |\n"
                       "\n"
                       "**Notes**\n"
                       "\n"
                       "- a note: $K < 0$ & 5% -- a\\*b\n";
    CHECK(render::write(r, o) == want);
    o.steps = true;
    CHECK(render::write(r, o) == want + "\n### Derivation\n"
                                        "\n"
                                        "1. **First at $s^{3}$** Prose with $\\zeta$.\n"
                                        "   $$x = 3$$\n");
}

TEST_CASE("render: LaTeX writer (golden)") {
    core::context ctx;
    core::derivation d;
    render::report r = sample(ctx, d);
    render::options o;
    o.fmt = render::format::latex;
    o.steps = true;
    std::string want = "\\subsection*{Sample}\n"
                       "\\begin{align*}\n"
                       "  G(s) &= \\frac{s + 1}{s^{2} + 2}\n"
                       "\\end{align*}\n"
                       "\\begin{longtable}{@{}>{\\raggedright\\arraybackslash}p{0.3\\linewidth}>{\\raggedright\\arraybackslash}p{0.66\\linewidth}@{}}\n"
                       "  order & $2$ \\\\\n"
                       "  poles & $j \\sqrt{2}$ \\\\\n"
                       "\\end{longtable}\n"
                       "\n"
                       "\\begin{longtable}{@{}ll@{}}\n"
                       "  \\textbf{a} & \\textbf{b} \\\\ \\hline\n"
                       "  $s$ & $\\frac{1}{2}$ \\\\\n"
                       "\\end{longtable}\n"
                       "\n"
                       "\\begin{itemize}\\raggedright\n"
                       "  \\item a note: $K < 0$ \\& 5\\% -{}- a*b\n"
                       "\\end{itemize}\n"
                       "\\paragraph{Derivation}\n"
                       "\\begin{enumerate}\\raggedright\n"
                       "  \\item \\textbf{First at $s^{3}$} Prose with $\\zeta$.\n"
                       "  \\begin{align*}\n"
                       "    x &= 3\n"
                       "  \\end{align*}\n"
                       "\\end{enumerate}\n";
    CHECK(render::write(r, o) == want);
    o.standalone = true; // a whole document: the preamble, then the same body
    CHECK(render::write(r, o) == std::string(render::latex_preamble()) + "\\begin{document}\n" + want + "\\end{document}\n");
}

TEST_CASE("render: a long chain of equalities is aligned on = and broken where it would run off the page") {
    core::context ctx;
    const ex& s = ctx.s();
    render::report r;
    ex big = 0;
    for (int k = 0; k < 30; ++k) big += GiNaC::pow(s, k) * (k + 1);
    core::math_line m;
    m.note("F(s)", "F(s)").eq() << big;
    m.eq() << ex(7);
    r.display({m});
    render::options o;
    o.fmt = render::format::latex;
    std::string out = render::write(r, o);
    CHECK(out.find("F(s) &= 30 s^{29}") != std::string::npos);
    CHECK(out.find("\\\\\n  &\\quad + ") != std::string::npos); // a sum broken between terms
    CHECK(out.find("&= 7") != std::string::npos);               // the next = on its own row
}

// Issue 15 item 2: a cell too long to read in a column goes below the table as display
// mathematics, the cell pointing to it (Markdown), and a table too wide for the page keeps
// its short cells (LaTeX).
TEST_CASE("render: long table cells go below the table as numbered formulas") {
    core::context ctx;
    const ex& s = ctx.s();
    ex longer = 0;
    for (int k = 0; k < 12; ++k) longer += GiNaC::pow(s, k) * (1000 + k);
    render::report r;
    render::table t;
    t.header = {"row", "entries"};
    t.rows.push_back({render::expr_line(GiNaC::pow(s, 2)), render::expr_line(ex(3))});
    t.rows.push_back({render::expr_line(s), render::expr_line(longer / (s + 7))});
    r.add_table(t);
    render::options o;
    o.fmt = render::format::markdown;
    std::string md = render::write(r, o);
    CHECK(md.find("| $s$ | see (1) |") != std::string::npos);
    CHECK(md.find("(1)\n$$\\frac{1011 s^{11}") != std::string::npos);
    CHECK(md.find("| $s^{2}$ | $3$ |") != std::string::npos);
    o.fmt = render::format::latex;
    std::string tex = render::write(r, o);
    CHECK(tex.find("$s$ & see (1)") != std::string::npos);
    CHECK(tex.find("(1)\\quad \\frac{1011 s^{11}") != std::string::npos);
}

TEST_CASE("render: tf JSON fields") {
    core::context ctx;
    core::parse_options po;
    po.rational_in_s = true;
    auto r = core::analyze_tf(core::parse("(s+3)/((s+1)*(s+2))", ctx, po).value, ctx);
    render::options o;
    o.fmt = render::format::json;
    std::string j = render::render_tf(r, o);
    CHECK(j.find("\"numerator\": \"s + 3\"") != std::string::npos);
    CHECK(j.find("\"denominator\": \"s^2 + 3*s + 2\"") != std::string::npos);
    CHECK(j.find("\"dc_gain\": \"3/2\"") != std::string::npos);
    CHECK(j.find("\"type\": 0") != std::string::npos);
    CHECK(j.find("\"strictly_proper\": true") != std::string::npos);
}
