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

double unbreakable_latex_width(const std::string& f);

// Prose in LaTeX: words escaped, each piece of mathematics inline -- or, when it is too wide
// to fit a line unbroken, shrunk to the line in a display of its own.
std::string prose_latex(std::string_view prose) {
    return core::prose_latex(prose, [](const std::string& f) {
        if (unbreakable_latex_width(f) <= 80) return "$" + f + "$";
        return "\n\\[\\resizebox{\\linewidth}{!}{$\\displaystyle " + f + "$}\\]\n";
    });
}

// The points of a LaTeX formula at brace depth 0 and outside \left...\right, where a line
// may be aligned or broken: each " = ", each clause separator (\quad, as in
// "s = -1:\quad K = 2"), each " + " / " - " between the terms of a sum.
struct top_level_marks {
    std::vector<size_t> equals, clauses, terms;
    std::vector<size_t> relations; ///< " < ", " > ", where inline math may break too
};

top_level_marks scan_top_level(const std::string& s) {
    top_level_marks m;
    int depth = 0;
    auto word_at = [&](size_t i, const char* w) {
        size_t n = std::char_traits<char>::length(w);
        return s.compare(i, n, w) == 0 && (i + n >= s.size() || !std::isalpha(static_cast<unsigned char>(s[i + n])));
    };
    for (size_t i = 0; i < s.size(); ++i) {
        char c = s[i];
        if (c == '\\') {
            if (word_at(i, "\\left")) ++depth, i += 4;
            else if (word_at(i, "\\right")) --depth, i += 5;
            else if (depth == 0 && (word_at(i, "\\quad") || word_at(i, "\\qquad"))) m.clauses.push_back(i), ++i;
            else ++i; // \{ \} \, and the first letter of a command
            continue;
        }
        if (c == '{') ++depth;
        else if (c == '}') --depth;
        else if (depth == 0 && i > 0 && i + 1 < s.size() && s[i - 1] == ' ' && s[i + 1] == ' ') {
            if (c == '=') m.equals.push_back(i);
            else if (c == '+' || c == '-') m.terms.push_back(i);
            else if (c == '<' || c == '>') m.relations.push_back(i);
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
            static const char* silent[] = {"frac", "left", "right", "text", "mathrm", "operatorname", "begin", "end"};
            bool quiet = false;
            for (const char* q : silent) quiet = quiet || name == q;
            w += name == "quad" ? 2 : name == "qquad" ? 4 : quiet ? 0 : 1;
            i = (j == i + 1) ? i + 1 : j - 1;
        } else if (c == '{' || c == '}' || c == '^' || c == '_' || c == '&') {
        } else if (c == ' ') {
            w += 0.3;
        } else if (c == '=' || c == '<' || c == '>' || c == '+') {
            w += 1.6; // a relation or an operator with its spaces
        } else {
            w += 1;
        }
    }
    return w;
}

// How wide a line of display mathematics may be on an A4 page with 2 cm margins, in the
// characters of latex_width.
constexpr double latex_line_width = 60;

// Cut `f` at the given positions: the pieces, each but the first starting at its cut.
std::vector<std::string> cut_at(const std::string& f, std::vector<size_t> cuts) {
    std::sort(cuts.begin(), cuts.end());
    std::vector<std::string> out;
    size_t from = 0;
    for (size_t c : cuts) {
        out.push_back(f.substr(from, c - from));
        from = c;
    }
    out.push_back(f.substr(from));
    return out;
}

// Pieces packed greedily into rows no wider than `room`; each row after the first starts
// with `lead` (\quad before a continued sum).
std::vector<std::string> pack(const std::vector<std::string>& pieces, double room, const std::string& lead) {
    std::vector<std::string> rows;
    std::string cur;
    for (const auto& piece : pieces) {
        if (!cur.empty() && latex_width(cur) + latex_width(piece) > room) {
            rows.push_back(cur);
            cur = lead;
        }
        cur += piece;
    }
    if (!cur.empty()) rows.push_back(cur);
    return rows;
}

// One formula as the rows of an align* block: aligned on its first top-level "=", broken
// where it would run off the page -- first at a later "=" or a clause separator (an "="
// inside a clause belongs to it), then between the terms of a sum.
std::vector<std::string> aligned_rows(const std::string& f) {
    top_level_marks m = scan_top_level(f);
    if (m.equals.empty()) return {"&" + f};
    const size_t first = m.equals[0];
    const std::string lhs = f.substr(0, first), rhs = f.substr(first);
    const double room = latex_line_width - latex_width(lhs);
    std::vector<size_t> cuts;
    size_t first_clause = m.clauses.empty() ? f.size() : m.clauses[0];
    for (size_t k = 1; k < m.equals.size(); ++k)
        if (m.equals[k] < first_clause) cuts.push_back(m.equals[k] - first);
    for (size_t c : m.clauses)
        if (c > first) cuts.push_back(c - first);
    std::vector<std::string> out;
    for (auto& row : pack(cut_at(rhs, cuts), room, "")) {
        if (latex_width(row) <= room) {
            out.push_back(row);
            continue;
        }
        std::vector<size_t> terms = scan_top_level(row).terms;
        for (auto& part : pack(cut_at(row, terms), room, "\\quad ")) out.push_back(part);
    }
    for (size_t k = 0; k < out.size(); ++k) {
        // a clause continued on its own row is indented past the "="
        std::string body = out[k];
        if (k > 0 && body.compare(0, 5, "\\quad") == 0 && body.compare(0, 6, "\\quad ") != 0) body = "\\qquad" + body.substr(5);
        out[k] = (k == 0 ? lhs : std::string()) + "&" + body;
    }
    return out;
}

// A formula too wide for the line even when broken (a long factor inside one pair of
// brackets): shrunk to the line width (graphicx), alone in its display.
void latex_scaled(const std::string& f, const std::string& indent, std::ostream& os) {
    os << indent << "\\[\\resizebox{\\linewidth}{!}{$\\displaystyle " << f << "$}\\]\n";
}

void latex_align(const std::vector<math_line>& lines, const std::string& indent, std::ostream& os) {
    std::vector<std::string> rows;
    auto flush = [&]() {
        if (rows.empty()) return;
        os << indent << "\\begin{align*}\n";
        for (size_t i = 0; i < rows.size(); ++i) os << indent << "  " << rows[i] << (i + 1 < rows.size() ? " \\\\\n" : "\n");
        os << indent << "\\end{align*}\n";
        rows.clear();
    };
    for (const auto& m : lines) {
        const std::string f = to_latex(m);
        std::vector<std::string> mine = aligned_rows(f);
        bool fits = true;
        for (const auto& row : mine) fits = fits && latex_width(row) <= 1.1 * latex_line_width;
        if (!fits) {
            flush();
            latex_scaled(f, indent, os);
            continue;
        }
        for (auto& row : mine) rows.push_back(std::move(row));
    }
    flush();
}

// A value in a LaTeX table: words as text (they wrap in a p column), notation as inline
// mathematics (TeX breaks it after a relation or an operator when it must).
std::string latex_value(const math_line& m) {
    if (words_only(m)) return prose_latex(words_plain(m));
    return "$" + to_latex(m) + "$";
}

double unbreakable_width(const math_line& m);

// Labelled values: a two-column table, except that a value too wide for its column (an
// expression TeX cannot break inside its brackets) is set as display mathematics under
// its label.
void latex_fields(const std::vector<field>& items, std::ostream& os) {
    constexpr double value_column = 0.66 * 80; // characters
    bool open = false;
    for (const auto& f : items) {
        bool wide = unbreakable_width(f.value) > value_column;
        if (wide) {
            if (open) os << "\\end{longtable}\n\n";
            open = false;
            os << "\\noindent " << prose_latex(f.label) << ":";
            if (words_only(f.value)) {
                os << " " << prose_latex(words_plain(f.value)) << "\n\n"; // the whole line's width
            } else {
                os << "\n";
                latex_align({f.value}, "", os);
            }
            continue;
        }
        if (!open)
            os << "\\begin{longtable}{@{}>{\\raggedright\\arraybackslash}p{0.3\\linewidth}>{\\raggedright\\arraybackslash}p{0.66\\linewidth}@{}}\n";
        open = true;
        os << "  " << prose_latex(f.label) << " & " << latex_value(f.value) << " \\\\\n";
    }
    if (open) os << "\\end{longtable}\n\n";
}

// The widest piece of a cell that TeX cannot break: a word of text, or the mathematics
// between two top-level relations or operators (inline math breaks only there).
double unbreakable_latex_width(const std::string& f) {
    top_level_marks marks = scan_top_level(f);
    std::vector<size_t> cuts = marks.terms;
    cuts.insert(cuts.end(), marks.equals.begin(), marks.equals.end());
    cuts.insert(cuts.end(), marks.relations.begin(), marks.relations.end());
    double widest = 0;
    for (const auto& piece : cut_at(f, cuts)) widest = std::max(widest, latex_width(piece));
    return widest;
}

double unbreakable_width(const math_line& m) {
    double widest = 0;
    if (words_only(m)) {
        const std::string prose = words_plain(m);
        for (const auto& f : core::math_pieces_latex(prose)) widest = std::max(widest, unbreakable_latex_width(f));
        std::istringstream words(prose_text(prose));
        std::string w;
        while (words >> w) widest = std::max(widest, double(display_width(w)));
        return widest;
    }
    return unbreakable_latex_width(to_latex(m));
}

double natural_width(const math_line& m) {
    return words_only(m) ? double(display_width(prose_text(words_plain(m)))) : latex_width(to_latex(m));
}

// The column specification of a table: natural width (l) when the table fits the line;
// otherwise p columns, each at least as wide as its widest unbreakable piece, the rest of
// the line shared in proportion to what each column holds. Empty when even the unbreakable
// pieces do not fit side by side: the rows are then set one below the other.
std::string latex_column_spec(const table& t, size_t cols) {
    std::vector<double> want(cols, 1), least(cols, 1);
    for (size_t i = 0; i < t.header.size(); ++i) {
        std::istringstream words(prose_text(t.header[i]));
        std::string w;
        double total = 0;
        while (words >> w) least[i] = std::max(least[i], 1.1 * display_width(w)), total += display_width(w) + 1;
        want[i] = std::max(want[i], total);
    }
    for (const auto& row : t.rows)
        for (size_t i = 0; i < row.size(); ++i) {
            want[i] = std::max(want[i], natural_width(row[i]));
            least[i] = std::max(least[i], unbreakable_width(row[i]));
        }
    const double page = 80; // characters of a line of text
    double sum_want = 0, sum_least = 0;
    for (size_t i = 0; i < cols; ++i) sum_want += want[i], sum_least += least[i];
    if (sum_want > page && sum_least > page) return {};
    std::string spec = "@{}";
    for (size_t i = 0; i < cols; ++i) {
        if (sum_want <= page) {
            spec += "l";
            continue;
        }
        double width = least[i] + (want[i] - least[i]) * (page - sum_least) / std::max(1e-9, sum_want - sum_least);
        char buf[80];
        std::snprintf(buf, sizeof buf, ">{\\raggedright\\arraybackslash}p{%.3f\\linewidth}", std::max(0.04, 0.97 * width / page - 0.02));
        spec += buf;
    }
    return spec + "@{}";
}

// A table too wide for the page, one row per item: "pole: ...; multiplicity: 1; ...".
void latex_table_as_list(const table& t, size_t cols, std::ostream& os) {
    os << "\\begin{itemize}\\raggedright\n";
    for (const auto& row : t.rows) {
        os << "  \\item ";
        bool first = true;
        for (size_t i = 0; i < cols && i < row.size(); ++i) {
            if (blank(row[i])) continue;
            os << (first ? "" : "; ") << (i < t.header.size() ? "\\textbf{" + prose_latex(t.header[i]) + "}: " : "") << latex_value(row[i]);
            first = false;
        }
        os << "\n";
    }
    os << "\\end{itemize}\n\n";
}

void latex_table(const table& t, std::ostream& os) {
    size_t cols = t.header.size();
    for (const auto& row : t.rows) cols = std::max(cols, row.size());
    if (cols == 0) return;
    if (!t.caption.empty()) os << "\\paragraph{" << prose_latex(t.caption) << "}\n";
    std::string spec = latex_column_spec(t, cols);
    table shown = t;
    std::vector<math_line> below;
    if (spec.empty()) {
        // the widest cells go below the table, each cell pointing to its formula
        const double share = 80.0 / static_cast<double>(cols);
        for (auto& row : shown.rows)
            for (auto& cell : row)
                if (!words_only(cell) && unbreakable_width(cell) > std::max(12.0, share)) {
                    math_line m;
                    m.note("(" + std::to_string(below.size() + 1) + ")  ", "(" + std::to_string(below.size() + 1) + ")\\quad ");
                    m.pieces.insert(m.pieces.end(), cell.pieces.begin(), cell.pieces.end());
                    below.push_back(m);
                    cell = text_line("see (" + std::to_string(below.size()) + ")");
                }
        spec = latex_column_spec(shown, cols);
    }
    if (spec.empty()) {
        latex_table_as_list(t, cols, os);
        return;
    }
    os << "\\begin{longtable}{" << spec << "}\n";
    if (!t.header.empty()) {
        for (size_t i = 0; i < cols; ++i) os << (i ? " & " : "  ") << (i < t.header.size() ? "\\textbf{" + prose_latex(t.header[i]) + "}" : "");
        os << " \\\\ \\hline\n";
    }
    for (const auto& row : shown.rows) {
        for (size_t i = 0; i < cols; ++i) os << (i ? " & " : "  ") << (i < row.size() && !blank(row[i]) ? latex_value(row[i]) : "");
        os << " \\\\\n";
    }
    os << "\\end{longtable}\n\n";
    latex_align(below, "", os);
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
        os << "\\begin{itemize}\\raggedright\n";
        for (const auto& n : r.notes) os << "  \\item " << prose_latex(n) << "\n";
        os << "\\end{itemize}\n";
    }
    auto steps = shown_steps(r, opt);
    if (!steps.empty()) {
        os << "\\paragraph{Derivation}\n\\begin{enumerate}\\raggedright\n";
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
           "\\usepackage{array,longtable,graphicx}\n"
           "\\usepackage[a4paper,margin=2cm]{geometry}\n"
           "\\allowdisplaybreaks\n"
           "\\setlength{\\emergencystretch}{3em}\n"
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
