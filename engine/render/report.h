// A result laid out for reading: a title, a headline formula, labelled fields, tables,
// prose, notes and the derivation. The writers turn one report into text, Markdown or
// LaTeX, so each result only says what to show, not how each format spells it.
#pragma once

#include "core/derivation.h"
#include "core/transfer_function.h"
#include "core/verification.h"
#include "render/options.h"

#include <string>
#include <vector>

namespace sdomain::render {

using core::math_line;

struct field {
    std::string label;
    math_line value;
};

struct table {
    std::string caption;
    std::vector<std::string> header;
    std::vector<std::vector<math_line>> rows;
};

struct block {
    enum kind_t { paragraph, fields, table_block, display } kind = paragraph;
    std::string text;            ///< paragraph
    std::vector<field> items;    ///< fields
    render::table tab;           ///< table_block
    std::vector<math_line> math; ///< display formulas
};

struct report {
    std::string title;
    std::vector<block> blocks;
    std::vector<std::string> notes;
    const core::derivation* steps = nullptr;

    report& paragraph(std::string text);
    report& fields(std::vector<field> items);
    report& add_table(table t);
    report& display(std::vector<math_line> lines);
};

/// Text, Markdown or LaTeX (format::json and csv are written by each result itself).
std::string write(const report& r, const options& opt);

/// The preamble of --standalone LaTeX, which the fragments (without --standalone) also
/// need: article, T1 fontenc and lmodern (< and > as glyphs), amsmath and amssymb, array
/// and longtable (tables that wrap and break across pages), graphicx (a formula too wide
/// to break is shrunk to the line), geometry (A4, 2 cm margins).
const char* latex_preamble();

/// A math line printed in one style.
std::string to_plain(const math_line& m);
std::string to_latex(const math_line& m);

/// The field line of a --verify check.
field verification_field(const core::verification& v);

/// The field line listing the modes hidden by pole-zero cancellations (s = 1 (unstable),
/// ...); the notes say where each was cancelled.
field hidden_modes_field(const std::vector<core::hidden_mode>& modes);

/// Shorthands for fields. A text_line is words (prose, core/prose.h): set as text in
/// table cells, as \text{} inside a formula.
math_line expr_line(const GiNaC::ex& e);
math_line text_line(const std::string& plain, const std::string& latex = {});

} // namespace sdomain::render
