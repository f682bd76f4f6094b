#include "render/report.h"

#include "core/errors.h"
#include "core/print.h"
#include "core/prose.h"

#include <algorithm>
#include <cctype>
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

using core::prose_latex;
using core::prose_markdown;
using core::prose_text;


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

// A line made of words only (text_line): set as prose where the format can wrap it.
bool words_only(const math_line& m) {
    if (m.pieces.empty()) return false;
    for (const auto& p : m.pieces)
        if (!p.words) return false;
    return true;
}

std::string words_plain(const math_line& m) {
    std::string out;
    for (const auto& p : m.pieces) out += p.plain;
    return out;
}

bool blank(const math_line& m) { return m.pieces.empty() || to_latex(m).empty() || to_latex(m) == "\\text{}"; }

// The steps a writer shows: the course's, and the engine's certificates with --steps=proof.
std::vector<const core::step*> shown_steps(const report& r, const options& opt) {
    std::vector<const core::step*> out;
    if (!opt.steps || !r.steps) return out;
    for (const auto& st : r.steps->steps)
        if (!st.proof || opt.proof) out.push_back(&st);
    return out;
}

// ---- text ----------------------------------------------------------------------------

void text_derivation(const std::vector<const core::step*>& steps, std::ostream& os) {
    os << "\nDerivation\n----------\n";
    int k = 1;
    for (const core::step* st : steps) {
        os << k++ << ". " << (st->proof ? "[check] " : "") << prose_text(st->title) << "\n";
        if (!st->text.empty()) os << "   " << prose_text(st->text) << "\n";
        for (const auto& m : st->math) os << "     " << to_plain(m) << "\n";
    }
}

void text_table(const table& t, std::ostream& os) {
    if (!t.caption.empty()) os << prose_text(t.caption) << "\n";
    size_t cols = t.header.size();
    for (const auto& row : t.rows) cols = std::max(cols, row.size());
    std::vector<std::vector<std::string>> cells;
    std::vector<size_t> w(cols, 0);
    if (!t.header.empty()) {
        std::vector<std::string> h;
        for (const auto& c : t.header) h.push_back(prose_text(c));
        cells.push_back(h);
    }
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
}

std::string write_text(const report& r, const options& opt) {
    std::ostringstream os;
    const std::string title = prose_text(r.title);
    if (!title.empty()) os << title << "\n" << std::string(display_width(title), '=') << "\n";
    for (const auto& b : r.blocks) {
        switch (b.kind) {
        case block::paragraph: os << prose_text(b.text) << "\n"; break;
        case block::display:
            for (const auto& m : b.math) os << "  " << to_plain(m) << "\n";
            break;
        case block::fields: {
            size_t w = 0;
            for (const auto& f : b.items) w = std::max(w, display_width(prose_text(f.label)));
            for (const auto& f : b.items) os << pad(prose_text(f.label), w) << "  " << to_plain(f.value) << "\n";
            break;
        }
        case block::table_block: text_table(b.tab, os); break;
        }
        os << "\n";
    }
    if (!r.notes.empty()) {
        os << "Notes\n";
        for (const auto& n : r.notes) os << "  - " << prose_text(n) << "\n";
    }
    auto steps = shown_steps(r, opt);
    if (!steps.empty()) text_derivation(steps, os);
    std::string out = os.str();
    while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
    return out;
}

// ---- markdown ------------------------------------------------------------------------

// A value in Markdown: words as prose, notation as inline math.
std::string md_value(const math_line& m) {
    if (words_only(m)) return prose_markdown(words_plain(m));
    return "$" + to_latex(m) + "$";
}

// A cell longer than this (in characters of its text form) would wrap into a column of
// single words: it goes into display math below the table, the cell pointing to it.
constexpr size_t md_cell_width = 36;

void markdown_table(const table& t, std::ostream& os) {
    if (!t.caption.empty()) os << "**" << prose_markdown(t.caption) << "**\n\n";
    size_t cols = t.header.size();
    for (const auto& row : t.rows) cols = std::max(cols, row.size());
    os << "|";
    for (size_t i = 0; i < cols; ++i) os << " " << (i < t.header.size() ? markdown_escape_cell(prose_markdown(t.header[i])) : "") << " |";
    os << "\n|";
    for (size_t i = 0; i < cols; ++i) os << " --- |";
    os << "\n";
    std::vector<const math_line*> below;
    for (const auto& row : t.rows) {
        os << "|";
        for (size_t i = 0; i < cols; ++i) {
            std::string cell;
            if (i < row.size() && !blank(row[i])) {
                if (!words_only(row[i]) && display_width(to_plain(row[i])) > md_cell_width) {
                    below.push_back(&row[i]);
                    cell = "see (" + std::to_string(below.size()) + ")";
                } else {
                    cell = md_value(row[i]);
                }
            }
            os << " " << markdown_escape_cell(cell) << " |";
        }
        os << "\n";
    }
    os << "\n";
    for (size_t k = 0; k < below.size(); ++k)
        os << "(" << k + 1 << ")\n$$" << to_latex(*below[k]) << "$$\n\n";
}

std::string write_markdown(const report& r, const options& opt) {
    std::ostringstream os;
    if (!r.title.empty()) os << "## " << prose_markdown(r.title) << "\n\n";
    for (const auto& b : r.blocks) {
        switch (b.kind) {
        case block::paragraph: os << prose_markdown(b.text) << "\n\n"; break;
        case block::display:
            for (const auto& m : b.math) os << "$$" << to_latex(m) << "$$\n\n";
            break;
        case block::fields:
            for (const auto& f : b.items) os << "- **" << prose_markdown(f.label) << ":** " << md_value(f.value) << "\n";
            os << "\n";
            break;
        case block::table_block: markdown_table(b.tab, os); break;
        }
    }
    if (!r.notes.empty()) {
        os << "**Notes**\n\n";
        for (const auto& n : r.notes) os << "- " << prose_markdown(n) << "\n";
        os << "\n";
    }
    auto steps = shown_steps(r, opt);
    if (!steps.empty()) {
        os << "### Derivation\n\n";
        int k = 1;
        for (const core::step* st : steps) {
            os << k++ << ". **" << (st->proof ? "Check: " : "") << prose_markdown(st->title) << "**";
            if (!st->text.empty()) os << " " << prose_markdown(st->text);
            os << "\n";
            for (const auto& m : st->math) os << "   $$" << to_latex(m) << "$$\n";
            os << "\n";
        }
    }
    std::string out = os.str();
    while (out.size() > 1 && out[out.size() - 1] == '\n' && out[out.size() - 2] == '\n') out.pop_back();
    return out;
}

// ---- LaTeX ---------------------------------------------------------------------------

// The points of a LaTeX formula at brace depth 0 and outside \left...\right, where a line
// may be aligned (=) or broken (between the terms of a sum).
struct top_level_marks {
    std::vector<size_t> equals; ///< each " = "
    std::vector<size_t> terms;  ///< each " + " / " - " between terms
};

top_level_marks scan_top_level(const std::string& s) {
    top_level_marks m;
    int depth = 0;
    for (size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '\\') {
            if (s.compare(i, 5, "\\left") == 0 && (i + 5 >= s.size() || !std::isalpha(static_cast<unsigned char>(s[i + 5])))) ++depth, i += 4;
            else if (s.compare(i, 6, "\\right") == 0 && (i + 6 >= s.size() || !std::isalpha(static_cast<unsigned char>(s[i + 6])))) --depth, i += 5;
            else ++i; // \{ \} \, and the first letter of a command
            continue;
        }
        if (c == '{') ++depth;
        else if (c == '}') --depth;
        else if (depth == 0 && i > 0 && i + 1 < s.size() && s[i - 1] == ' ' && s[i + 1] == ' ') {
            if (c == '=') m.equals.push_back(i);
            else if (c == '+' || c == '-') m.terms.push_back(i);
        }
    }
    return m;
}

// A rough width of typeset mathematics, in characters: command names count as one
// glyph, layout commands and braces as none. Enough to decide where a line must break.
double latex_width(const std::string& s) {
    double w = 0;
    for (size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '\\') {
            size_t j = i + 1;
            while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
            std::string name = s.substr(i + 1, j - i - 1);
            static const char* silent[] = {"frac", "left", "right", "text", "mathrm", "operatorname", "begin", "end", "quad", "qquad"};
            bool quiet = false;
            for (const char* q : silent) quiet = quiet || name == q;
            w += quiet ? (name == "quad" ? 1.5 : name == "qquad" ? 3 : 0) : 1;
            i = (j == i + 1) ? i + 1 : j - 1;
        } else if (c == '{' || c == '}' || c == '^' || c == '_' || c == '&') {
        } else if (c == ' ') {
            w += 0.3;
        } else {
            w += 1;
        }
    }
    return w;
}

// How wide a line of display mathematics may be on an A4 page with 2 cm margins, in the
// characters of latex_width.
constexpr double latex_line_width = 62;

// One formula as the rows of an align* block: aligned on its first top-level "=", broken
// at later "=" and then between terms where it would run off the page.
std::vector<std::string> aligned_rows(const std::string& f) {
    top_level_marks m = scan_top_level(f);
    if (m.equals.empty()) {
        std::string row = "&" + f;
        return {row};
    }
    std::vector<std::string> rows;
    std::string lhs = f.substr(0, m.equals[0]);
    // the pieces after each "=" (each starts with "= ")
    std::vector<std::string> rhs;
    for (size_t k = 0; k < m.equals.size(); ++k) {
        size_t from = m.equals[k], to = k + 1 < m.equals.size() ? m.equals[k + 1] - 1 : f.size();
        rhs.push_back(f.substr(from, to - from));
    }
    double room = latex_line_width - latex_width(lhs);
    std::string cur;
    for (const auto& piece : rhs) {
        if (!cur.empty() && latex_width(cur) + latex_width(piece) > room) {
            rows.push_back(cur);
            cur.clear();
        }
        cur += (cur.empty() ? "" : " ") + piece;
    }
    if (!cur.empty()) rows.push_back(cur);
    // a piece still too wide is broken between the terms of its sum
    std::vector<std::string> out;
    for (auto& row : rows) {
        if (latex_width(row) <= room) {
            out.push_back(row);
            continue;
        }
        top_level_marks t = scan_top_level(row);
        size_t start = 0;
        double used = 0;
        std::string part;
        for (size_t k = 0; k <= t.terms.size(); ++k) {
            size_t end = k < t.terms.size() ? t.terms[k] : row.size();
            std::string chunk = row.substr(start, end - start);
            if (!part.empty() && used + latex_width(chunk) > room) {
                out.push_back(part);
                part = "\\quad " + chunk;
                used = latex_width(part);
            } else {
                part += chunk;
                used += latex_width(chunk);
            }
            start = end;
        }
        if (!part.empty()) out.push_back(part);
    }
    for (size_t k = 0; k < out.size(); ++k) out[k] = (k == 0 ? lhs : std::string()) + "&" + out[k];
    return out;
}

void latex_align(const std::vector<math_line>& lines, const std::string& indent, std::ostream& os) {
    std::vector<std::string> rows;
    for (const auto& m : lines)
        for (auto& row : aligned_rows(to_latex(m))) rows.push_back(std::move(row));
    if (rows.empty()) return;
    os << indent << "\\begin{align*}\n";
    for (size_t i = 0; i < rows.size(); ++i) os << indent << "  " << rows[i] << (i + 1 < rows.size() ? " \\\\\n" : "\n");
    os << indent << "\\end{align*}\n";
}

// A value in a LaTeX table: words as text (they wrap in a p column), notation as inline
// mathematics (TeX breaks it after a relation or an operator when it must).
std::string latex_value(const math_line& m) {
    if (words_only(m)) return prose_latex(words_plain(m));
    return "$" + to_latex(m) + "$";
}

void latex_fields(const std::vector<field>& items, std::ostream& os) {
    os << "\\begin{longtable}{@{}>{\\raggedright\\arraybackslash}p{0.3\\linewidth}>{\\raggedright\\arraybackslash}p{0.66\\linewidth}@{}}\n";
    for (const auto& f : items) os << "  " << prose_latex(f.label) << " & " << latex_value(f.value) << " \\\\\n";
    os << "\\end{longtable}\n\n";
}

// Each column as wide as its widest cell, as a share of the line: narrow tables keep their
// natural width, wide ones get p columns that wrap.
void latex_table(const table& t, std::ostream& os) {
    size_t cols = t.header.size();
    for (const auto& row : t.rows) cols = std::max(cols, row.size());
    if (cols == 0) return;
    std::vector<double> w(cols, 1);
    for (size_t i = 0; i < t.header.size(); ++i) w[i] = std::max(w[i], double(display_width(prose_text(t.header[i]))));
    for (const auto& row : t.rows)
        for (size_t i = 0; i < row.size(); ++i)
            w[i] = std::max(w[i], words_only(row[i]) ? double(display_width(prose_text(words_plain(row[i])))) : latex_width(to_latex(row[i])));
    double total = 0;
    for (double x : w) total += x;
    const double page = 80; // characters of a line of text
    std::string spec = "@{}";
    for (size_t i = 0; i < cols; ++i) {
        if (total <= page) {
            spec += "l";
        } else {
            double share = std::max(0.08, 0.96 * w[i] / total);
            char buf[80];
            std::snprintf(buf, sizeof buf, ">{\\raggedright\\arraybackslash}p{%.2f\\linewidth}", share - 0.02);
            spec += buf;
        }
    }
    spec += "@{}";
    if (!t.caption.empty()) os << "\\paragraph{" << prose_latex(t.caption) << "}\n";
    os << "\\begin{longtable}{" << spec << "}\n";
    if (!t.header.empty()) {
        for (size_t i = 0; i < cols; ++i) os << (i ? " & " : "  ") << (i < t.header.size() ? "\\textbf{" + prose_latex(t.header[i]) + "}" : "");
        os << " \\\\ \\hline\n";
    }
    for (const auto& row : t.rows) {
        for (size_t i = 0; i < cols; ++i) os << (i ? " & " : "  ") << (i < row.size() && !blank(row[i]) ? latex_value(row[i]) : "");
        os << " \\\\\n";
    }
    os << "\\end{longtable}\n\n";
}

std::string write_latex_body(const report& r, const options& opt) {
    std::ostringstream os;
    if (!r.title.empty()) os << "\\subsection*{" << prose_latex(r.title) << "}\n";
    for (const auto& b : r.blocks) {
        switch (b.kind) {
        case block::paragraph: os << prose_latex(b.text) << "\n\n"; break;
        case block::display: latex_align(b.math, "", os); break;
        case block::fields: latex_fields(b.items, os); break;
        case block::table_block: latex_table(b.tab, os); break;
        }
    }
    if (!r.notes.empty()) {
        os << "\\begin{itemize}\n";
        for (const auto& n : r.notes) os << "  \\item " << prose_latex(n) << "\n";
        os << "\\end{itemize}\n";
    }
    auto steps = shown_steps(r, opt);
    if (!steps.empty()) {
        os << "\\paragraph{Derivation}\n\\begin{enumerate}\n";
        for (const core::step* st : steps) {
            os << "  \\item \\textbf{" << (st->proof ? "Check: " : "") << prose_latex(st->title) << "}";
            if (!st->text.empty()) os << " " << prose_latex(st->text);
            os << "\n";
            latex_align(st->math, "  ", os);
        }
        os << "\\end{enumerate}\n";
    }
    return os.str();
}

std::string write_latex(const report& r, const options& opt) {
    if (!opt.standalone) return write_latex_body(r, opt);
    return std::string(latex_preamble()) + "\\begin{document}\n" + write_latex_body(r, opt) + "\\end{document}\n";
}

} // namespace

std::string to_plain(const math_line& m) {
    std::string out;
    for (const auto& p : m.pieces) out += p.is_expr ? core::to_display(p.expr) : p.words ? core::prose_text(p.plain) : p.plain;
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
    m.note(plain, latex.empty() ? "\\text{" + core::prose_latex_in_text(plain) + "}" : latex);
    m.pieces.back().words = latex.empty();
    return m;
}

const char* latex_preamble() {
    return "\\documentclass[11pt]{article}\n"
           "\\usepackage[T1]{fontenc}\n"
           "\\usepackage{lmodern}\n"
           "\\usepackage{amsmath,amssymb}\n"
           "\\usepackage{array,longtable}\n"
           "\\usepackage[a4paper,margin=2cm]{geometry}\n"
           "\\allowdisplaybreaks\n"
           "\\setlength{\\parindent}{0pt}\n";
}

std::string write(const report& r, const options& opt) {
    switch (opt.fmt) {
    case format::markdown: return write_markdown(r, opt);
    case format::latex: return write_latex(r, opt);
    default: return write_text(r, opt);
    }
}

} // namespace sdomain::render
