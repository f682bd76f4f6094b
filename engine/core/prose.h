// Prose with inline mathematics. The words of a derivation -- a step's title and text, a
// note, a paragraph, a field's label -- are plain strings in which each piece of mathematics
// is marked, so every writer spells it its own way: the text report as written (s^3,
// b1 = (a1*a2 - a0*a3)/a1), LaTeX and Markdown typeset in $...$ with the words escaped
// ($s^{3}$, $b_1 = (a_1a_2 - a_0a_3)/a_1$). Algorithms build prose with `math(...)`; only
// engine/render reads the marks.
//
// A marked piece is  MATH_OPEN plain MATH_SEP latex MATH_CLOSE  (ASCII control characters
// that no input can hold: the parser refuses them).
#pragma once

#include "core/derivation.h"

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace sdomain::core {

inline constexpr char math_open = '\x1e', math_sep = '\x1f', math_close = '\x1d';

/// Inline mathematics given in both spellings: math("K < 0", "K < 0"),
/// math("b1 = (a1*a2 - a0*a3)/a1", "b_1 = (a_1 a_2 - a_0 a_3)/a_1").
std::string math(const std::string& plain, const std::string& latex);
/// An expression inline: to_display in text, to_latex typeset.
std::string math(const GiNaC::ex& e);
/// A formula line inline.
std::string math(const math_line& m);
/// Something to type, such as an option (--assume "T>0"): as written in text, in a
/// typewriter face in LaTeX and Markdown.
std::string code(const std::string& text);
/// A name typeset: math_name("zeta") is "zeta" in text and \zeta in LaTeX; K1 -> K_{1}.
std::string math_name(const std::string& name);

/// The LaTeX of each marked piece, in order.
std::vector<std::string> math_pieces_latex(std::string_view prose);

/// Does the string hold a marked piece?
bool has_math(std::string_view prose);

/// The text report's form: the marks dropped, each piece as written in plain text.
std::string prose_text(std::string_view prose);
/// LaTeX text mode: words escaped (< > as \textless{} \textgreater{}, never OT1's ¡ ¿),
/// each piece in $...$.
std::string prose_latex(std::string_view prose);
/// prose_latex with each piece's LaTeX set by `piece` (which writes its own $...$).
std::string prose_latex(std::string_view prose, const std::function<std::string(const std::string&)>& piece);
/// Markdown: words escaped for CommonMark (* _ ` [ ] \ literal, < as &lt;), each piece in
/// $...$ for MathJax and KaTeX.
std::string prose_markdown(std::string_view prose);
/// Inside LaTeX's \text{...} (a label in a math cell): words escaped for \text, pieces in
/// $...$ (which \text{} switches back to math).
std::string prose_latex_in_text(std::string_view prose);

} // namespace sdomain::core
