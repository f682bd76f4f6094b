#include "render/report.h"

#include "core/errors.h"
#include "core/print.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace sdomain::render {

format parse_format(const std::string& name) {
    if (name == "text") return format::text;
    if (name == "json") return format::json;
    if (name == "latex") return format::latex;
    if (name == "markdown" || name == "md") return format::markdown;
    if (name == "csv") return format::csv;
    throw input_error("unknown format '" + name + "' (text, json, latex, markdown, csv)");
}

report& report::paragraph(std::string text) {
    block b;
    b.kind = block::paragraph;
    b.text = std::move(text);
    blocks.push_back(std::move(b));
    return *this;
}

report& report::fields(std::vector<field> items) {
    block b;
    b.kind = block::fields;
    b.items = std::move(items);
    blocks.push_back(std::move(b));
    return *this;
}

report& report::add_table(table t) {
    block b;
    b.kind = block::table_block;
    b.tab = std::move(t);
    blocks.push_back(std::move(b));
    return *this;
}

report& report::display(std::vector<math_line> lines) {
    block b;
    b.kind = block::display;
    b.math = std::move(lines);
    blocks.push_back(std::move(b));
    return *this;
}

namespace {

std::string latex_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '_': case '%': case '&': case '#': case '$': case '{': case '}':
            out += '\\';
            out += c;
            break;
        case '\\': out += "\\textbackslash{}"; break;
        case '^': out += "\\^{}"; break;
        case '~': out += "\\~{}"; break;
        default: out += c;
        }
    }
    return out;
}

// Plain text in Markdown: * _ ` [ ] < are literal (a1*a2 - a0*a3 is not emphasis).
std::string markdown_escape_text(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '*' || c == '_' || c == '`' || c == '[' || c == ']' || c == '<' || c == '\\') out += '\\';
        out += c;
    }
    return out;
}

std::string markdown_escape_cell(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '|') out += "\\|";
        else out += c;
    }
    return out;
}

size_t display_width(const std::string& s) {
    size_t n = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) ++n;
    return n;
}

std::string pad(const std::string& s, size_t w) {
    size_t n = display_width(s);
    return n >= w ? s : s + std::string(w - n, ' ');
}

// ---- text ----------------------------------------------------------------------------

void text_derivation(const core::derivation& d, std::ostream& os) {
    os << "\nDerivation\n----------\n";
    int k = 1;
    for (const auto& st : d.steps) {
        os << k++ << ". " << st.title << "\n";
        if (!st.text.empty()) os << "   " << st.text << "\n";
        for (const auto& m : st.math) os << "     " << to_plain(m) << "\n";
    }
}

std::string write_text(const report& r, const options& opt) {
    std::ostringstream os;
    if (!r.title.empty()) os << r.title << "\n" << std::string(display_width(r.title), '=') << "\n";
    for (const auto& b : r.blocks) {
        switch (b.kind) {
        case block::paragraph: os << b.text << "\n"; break;
        case block::display:
            for (const auto& m : b.math) os << "  " << to_plain(m) << "\n";
            break;
        case block::fields: {
            size_t w = 0;
            for (const auto& f : b.items) w = std::max(w, display_width(f.label));
            for (const auto& f : b.items) os << pad(f.label, w) << "  " << to_plain(f.value) << "\n";
            break;
        }
        case block::table_block: {
            const table& t = b.tab;
            if (!t.caption.empty()) os << t.caption << "\n";
            size_t cols = t.header.size();
            for (const auto& row : t.rows) cols = std::max(cols, row.size());
            std::vector<std::vector<std::string>> cells;
            std::vector<size_t> w(cols, 0);
            if (!t.header.empty()) cells.push_back(t.header);
            for (const auto& row : t.rows) {
                std::vector<std::string> c;
                for (const auto& m : row) c.push_back(to_plain(m));
                cells.push_back(c);
            }
            for (const auto& row : cells)
                for (size_t i = 0; i < row.size(); ++i) w[i] = std::max(w[i], display_width(row[i]));
            for (size_t r0 = 0; r0 < cells.size(); ++r0) {
                os << " ";
                for (size_t i = 0; i < cells[r0].size(); ++i)
                    os << " " << (i + 1 < cells[r0].size() ? pad(cells[r0][i], w[i]) : cells[r0][i]) << (i + 1 < cells[r0].size() ? " " : "");
                os << "\n";
                if (r0 == 0 && !t.header.empty()) {
                    size_t total = 0;
                    for (size_t i = 0; i < cols; ++i) total += w[i] + (i ? 2 : 0);
                    os << "  " << std::string(std::max<size_t>(total, 1), '-') << "\n";
                }
            }
            break;
        }
        }
        os << "\n";
    }
    if (!r.notes.empty()) {
        os << "Notes\n";
        for (const auto& n : r.notes) os << "  - " << n << "\n";
    }
    if (opt.steps && r.steps && !r.steps->empty()) text_derivation(*r.steps, os);
    std::string out = os.str();
    while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
    return out;
}

// ---- markdown ------------------------------------------------------------------------

std::string md_math(const math_line& m) { return "$" + to_latex(m) + "$"; }

std::string write_markdown(const report& r, const options& opt) {
    std::ostringstream os;
    if (!r.title.empty()) os << "## " << r.title << "\n\n";
    for (const auto& b : r.blocks) {
        switch (b.kind) {
        case block::paragraph: os << b.text << "\n\n"; break;
        case block::display:
            for (const auto& m : b.math) os << "$$" << to_latex(m) << "$$\n\n";
            break;
        case block::fields:
            for (const auto& f : b.items) os << "- **" << f.label << ":** " << md_math(f.value) << "\n";
            os << "\n";
            break;
        case block::table_block: {
            const table& t = b.tab;
            if (!t.caption.empty()) os << "**" << t.caption << "**\n\n";
            size_t cols = t.header.size();
            for (const auto& row : t.rows) cols = std::max(cols, row.size());
            os << "|";
            for (size_t i = 0; i < cols; ++i) os << " " << (i < t.header.size() ? markdown_escape_cell(t.header[i]) : "") << " |";
            os << "\n|";
            for (size_t i = 0; i < cols; ++i) os << " --- |";
            os << "\n";
            for (const auto& row : t.rows) {
                os << "|";
                for (size_t i = 0; i < cols; ++i) {
                    bool blank = i >= row.size() || row[i].pieces.empty() || to_latex(row[i]) == "\\text{}" || to_latex(row[i]).empty();
                    os << " " << (blank ? "" : markdown_escape_cell(md_math(row[i]))) << " |";
                }
                os << "\n";
            }
            os << "\n";
            break;
        }
        }
    }
    if (!r.notes.empty()) {
        os << "**Notes**\n\n";
        for (const auto& n : r.notes) os << "- " << markdown_escape_text(n) << "\n";
        os << "\n";
    }
    if (opt.steps && r.steps && !r.steps->empty()) {
        os << "### Derivation\n\n";
        int k = 1;
        for (const auto& st : r.steps->steps) {
            os << k++ << ". **" << st.title << "**";
            if (!st.text.empty()) os << " " << markdown_escape_text(st.text);
            os << "\n";
            for (const auto& m : st.math) os << "   $$" << to_latex(m) << "$$\n";
            os << "\n";
        }
    }
    std::string out = os.str();
    while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
    return out;
}

// ---- LaTeX ---------------------------------------------------------------------------

std::string write_latex(const report& r, const options& opt) {
    std::ostringstream os;
    if (!r.title.empty()) os << "\\subsection*{" << latex_escape(r.title) << "}\n";
    for (const auto& b : r.blocks) {
        switch (b.kind) {
        case block::paragraph: os << latex_escape(b.text) << "\n\n"; break;
        case block::display:
            os << "\\begin{align*}\n";
            for (size_t i = 0; i < b.math.size(); ++i)
                os << "  " << to_latex(b.math[i]) << (i + 1 < b.math.size() ? " \\\\\n" : "\n");
            os << "\\end{align*}\n";
            break;
        case block::fields:
            os << "\\begin{tabular}{ll}\n";
            for (const auto& f : b.items)
                os << "  " << latex_escape(f.label) << " & $" << to_latex(f.value) << "$ \\\\\n";
            os << "\\end{tabular}\n\n";
            break;
        case block::table_block: {
            const table& t = b.tab;
            size_t cols = t.header.size();
            for (const auto& row : t.rows) cols = std::max(cols, row.size());
            if (!t.caption.empty()) os << "\\paragraph{" << latex_escape(t.caption) << "}\n";
            os << "\\[\n\\begin{array}{" << std::string(cols, 'l') << "}\n";
            if (!t.header.empty()) {
                for (size_t i = 0; i < cols; ++i)
                    os << (i ? " & " : "  ") << "\\text{" << (i < t.header.size() ? latex_escape(t.header[i]) : "") << "}";
                os << " \\\\ \\hline\n";
            }
            for (const auto& row : t.rows) {
                for (size_t i = 0; i < cols; ++i) os << (i ? " & " : "  ") << (i < row.size() ? to_latex(row[i]) : "");
                os << " \\\\\n";
            }
            os << "\\end{array}\n\\]\n";
            break;
        }
        }
    }
    if (!r.notes.empty()) {
        os << "\\begin{itemize}\n";
        for (const auto& n : r.notes) os << "  \\item " << latex_escape(n) << "\n";
        os << "\\end{itemize}\n";
    }
    if (opt.steps && r.steps && !r.steps->empty()) {
        os << "\\paragraph{Derivation}\n\\begin{enumerate}\n";
        for (const auto& st : r.steps->steps) {
            os << "  \\item \\textbf{" << latex_escape(st.title) << "}";
            if (!st.text.empty()) os << " " << latex_escape(st.text);
            os << "\n";
            if (!st.math.empty()) {
                os << "  \\begin{align*}\n";
                for (size_t i = 0; i < st.math.size(); ++i)
                    os << "    " << to_latex(st.math[i]) << (i + 1 < st.math.size() ? " \\\\\n" : "\n");
                os << "  \\end{align*}\n";
            }
        }
        os << "\\end{enumerate}\n";
    }
    return os.str();
}

} // namespace

std::string to_plain(const math_line& m) {
    std::string out;
    for (const auto& p : m.pieces) out += p.is_expr ? core::to_text(p.expr) : p.plain;
    return out;
}

std::string to_latex(const math_line& m) {
    std::string out;
    for (const auto& p : m.pieces) out += p.is_expr ? core::to_latex(p.expr) : p.latex;
    return out;
}

field verification_field(const core::verification& v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", v.max_error);
    std::string t = !v.done ? "not checked: " + v.what
                   : (v.passed ? "yes" : "NO") + std::string(" (") + v.what + ", largest error " + buf + ")";
    return {"verified", text_line(t)};
}

field hidden_modes_field(const std::vector<core::hidden_mode>& modes) {
    math_line m;
    for (size_t i = 0; i < modes.size(); ++i) {
        const core::hidden_mode& h = modes[i];
        if (i) m.note(", ", ",\\ ");
        const auto& rs = h.roots.roots;
        if (rs.empty())
            m.note("roots of ", "\\text{roots of } ") << h.c.factor;
        else
            m.note("s = ", "s = ");
        for (size_t k = 0; k < rs.size(); ++k) {
            if (k) m.note(", ", ",\\ ");
            m << rs[k].value;
        }
        std::string what = !h.stable ? "depends on the parameters" : *h.stable ? "stable" : "unstable";
        m.note(" (" + what + ")", "\\ (\\text{" + what + "})");
    }
    return {"hidden modes", m};
}

math_line expr_line(const GiNaC::ex& e) {
    math_line m;
    m << e;
    return m;
}

math_line text_line(const std::string& plain, const std::string& latex) {
    math_line m;
    m.note(plain, latex.empty() ? "\\text{" + latex_escape(plain) + "}" : latex);
    return m;
}

std::string write(const report& r, const options& opt) {
    switch (opt.fmt) {
    case format::markdown: return write_markdown(r, opt);
    case format::latex: return write_latex(r, opt);
    default: return write_text(r, opt);
    }
}

} // namespace sdomain::render
