#include "core/prose.h"

#include "core/print.h"

namespace sdomain::core {

namespace {

// Calls `word(text)` for each stretch of words and `piece(plain, latex)` for each marked
// piece, in order. An unterminated mark is read as words (it cannot come from math()).
template <class Word, class Piece>
void walk(std::string_view s, Word&& word, Piece&& piece) {
    size_t i = 0;
    while (i < s.size()) {
        size_t open = s.find(math_open, i);
        if (open == std::string_view::npos) {
            word(s.substr(i));
            return;
        }
        size_t sep = s.find(math_sep, open + 1), close = s.find(math_close, open + 1);
        if (sep == std::string_view::npos || close == std::string_view::npos || sep > close) {
            word(s.substr(i));
            return;
        }
        if (open > i) word(s.substr(i, open - i));
        piece(s.substr(open + 1, sep - open - 1), s.substr(sep + 1, close - sep - 1));
        i = close + 1;
    }
}

// Words for LaTeX's text mode. < and > are not in OT1 (they print as ¡ ¿), -- would be an
// en dash, ~ a tie: each gets its own spelling.
std::string latex_words(std::string_view w) {
    std::string out;
    for (size_t i = 0; i < w.size(); ++i) {
        char c = w[i];
        switch (c) {
        case '_': case '%': case '&': case '#': case '$': case '{': case '}':
            out += '\\';
            out += c;
            break;
        case '\\': out += "\\textbackslash{}"; break;
        case '^': out += "\\textasciicircum{}"; break;
        case '~': out += "\\textasciitilde{}"; break;
        case '<': out += "\\textless{}"; break;
        case '>': out += "\\textgreater{}"; break;
        case '|': out += "\\textbar{}"; break;
        case '-':
            out += c;
            if (i + 1 < w.size() && w[i + 1] == '-') out += "{}";
            break;
        default: out += c;
        }
    }
    return out;
}

// Words for CommonMark: emphasis, code, link and escape characters literal; < as an entity
// (a backslash before < is shown literally by Jupyter's MathJax 2 pipeline); $ escaped so no
// math delimiter is invented.
std::string markdown_words(std::string_view w) {
    std::string out;
    for (char c : w) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else {
            if (c == '*' || c == '_' || c == '`' || c == '[' || c == ']' || c == '\\' || c == '$') out += '\\';
            out += c;
        }
    }
    return out;
}

} // namespace

std::string math(const std::string& plain, const std::string& latex) {
    std::string out;
    out.reserve(plain.size() + latex.size() + 3);
    out += math_open;
    out += plain;
    out += math_sep;
    out += latex;
    out += math_close;
    return out;
}

std::string math(const GiNaC::ex& e) { return math(to_display(e), to_latex(e)); }

std::string math(const math_line& m) {
    std::string plain, latex;
    for (const auto& p : m.pieces) {
        plain += p.is_expr ? to_display(p.expr) : p.plain;
        latex += p.is_expr ? to_latex(p.expr) : p.latex;
    }
    return math(plain, latex);
}

std::string code(const std::string& text) {
    std::string tt = "\\texttt{";
    for (char c : text) {
        switch (c) {
        case '\\': tt += "\\textbackslash{}"; break;
        case '^': tt += "\\textasciicircum{}"; break;
        case '~': tt += "\\textasciitilde{}"; break;
        case '{': case '}': case '_': case '%': case '#': case '&': case '$':
            tt += '\\';
            tt += c;
            break;
        default: tt += c;
        }
    }
    return math(text, tt + "}");
}

std::string math_name(const std::string& name) { return math(name, latex_name(name)); }

std::vector<std::string> math_pieces_latex(std::string_view prose) {
    std::vector<std::string> out;
    walk(prose, [](std::string_view) {}, [&](std::string_view, std::string_view latex) { out.emplace_back(latex); });
    return out;
}

bool has_math(std::string_view prose) { return prose.find(math_open) != std::string_view::npos; }

std::string prose_text(std::string_view prose) {
    std::string out;
    walk(prose, [&](std::string_view w) { out += w; }, [&](std::string_view plain, std::string_view) { out += plain; });
    return out;
}

std::string prose_latex(std::string_view prose) {
    std::string out;
    walk(prose, [&](std::string_view w) { out += latex_words(w); },
         [&](std::string_view, std::string_view latex) {
             out += '$';
             out += latex;
             out += '$';
         });
    return out;
}

std::string prose_latex(std::string_view prose, const std::function<std::string(const std::string&)>& piece) {
    std::string out;
    walk(prose, [&](std::string_view w) { out += latex_words(w); },
         [&](std::string_view, std::string_view latex) { out += piece(std::string(latex)); });
    return out;
}

namespace {
// A code piece (code()) in Markdown is a code span, not math: MathJax reads \texttt's
// argument as plain text, so its LaTeX escapes (\textasciicircum{}) would show literally.
void markdown_code(std::string& out, std::string_view plain) {
    bool tick = plain.find('`') != std::string_view::npos;
    out += tick ? "`` " : "`";
    out += plain;
    out += tick ? " ``" : "`";
}
} // namespace

std::string prose_markdown(std::string_view prose) {
    std::string out;
    walk(prose, [&](std::string_view w) { out += markdown_words(w); },
         [&](std::string_view plain, std::string_view latex) {
             if (latex.substr(0, 8) == "\\texttt{") {
                 markdown_code(out, plain);
                 return;
             }
             out += '$';
             out += latex;
             out += '$';
         });
    return out;
}

std::string prose_latex_in_text(std::string_view prose) {
    std::string out;
    walk(prose, [&](std::string_view w) { out += latex_text_escape(std::string(w)); },
         [&](std::string_view, std::string_view latex) {
             out += '$';
             out += latex;
             out += '$';
         });
    return out;
}

} // namespace sdomain::core
