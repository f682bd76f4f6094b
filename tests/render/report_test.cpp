#include "core/context.h"
#include "core/parser.h"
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
    r.notes = {"a note"};
    auto& st = d.add("First", "Prose.");
    core::math_line m;
    m.note("x", "x").eq() << ex(3);
    st.math.push_back(m);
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
                       "poles  I*sqrt(2)\n"
                       "\n"
                       "  a  b\n"
                       "  ------\n"
                       "  s  1/2\n"
                       "\n"
                       "Notes\n"
                       "  - a note\n"
                       "\n"
                       "Derivation\n"
                       "----------\n"
                       "1. First\n"
                       "   Prose.\n"
                       "     x = 3\n";
    CHECK(render::write(r, o) == want);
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
                       "- **poles:** $i \\sqrt{2}$\n"
                       "\n"
                       "| a | b |\n"
                       "| --- | --- |\n"
                       "| $s$ | $\\frac{1}{2}$ |\n"
                       "\n"
                       "**Notes**\n"
                       "\n"
                       "- a note\n";
    CHECK(render::write(r, o) == want);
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
                       "  G(s) = \\frac{s + 1}{s^{2} + 2}\n"
                       "\\end{align*}\n"
                       "\\begin{tabular}{ll}\n"
                       "  order & $2$ \\\\\n"
                       "  poles & $i \\sqrt{2}$ \\\\\n"
                       "\\end{tabular}\n"
                       "\n"
                       "\\[\n"
                       "\\begin{array}{ll}\n"
                       "  \\text{a} & \\text{b} \\\\ \\hline\n"
                       "  s & \\frac{1}{2} \\\\\n"
                       "\\end{array}\n"
                       "\\]\n"
                       "\\begin{itemize}\n"
                       "  \\item a note\n"
                       "\\end{itemize}\n"
                       "\\paragraph{Derivation}\n"
                       "\\begin{enumerate}\n"
                       "  \\item \\textbf{First} Prose.\n"
                       "  \\begin{align*}\n"
                       "    x = 3\n"
                       "  \\end{align*}\n"
                       "\\end{enumerate}\n";
    CHECK(render::write(r, o) == want);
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
