// A derivation: the ordered steps of how a result was obtained, as the course writes
// them. Algorithms fill it with expressions and words; engine/render prints it as text,
// Markdown, LaTeX or JSON. Nothing here prints.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::core {

/// A piece of a displayed formula: an expression, or notation given in both spellings.
struct math_piece {
    bool is_expr = false;
    GiNaC::ex expr;
    std::string plain; ///< text form (when !is_expr)
    std::string latex; ///< LaTeX form (when !is_expr)
    /// Words rather than notation (render::text_line): `plain` is prose (core/prose.h),
    /// set as text where the writer can (a table cell that wraps), `latex` the \text{}
    /// form for inside a formula.
    bool words = false;
};

/// One displayed formula, e.g. b_1 = (a_1 a_2 - a_0 a_3)/a_1 = 3.
struct math_line {
    std::vector<math_piece> pieces;

    math_line& operator<<(const GiNaC::ex& e) {
        pieces.push_back({true, e, {}, {}, false});
        return *this;
    }
    /// Notation: `plain` in text, `latex` in LaTeX (defaults to plain).
    math_line& note(const std::string& plain, const std::string& latex = {}) {
        pieces.push_back({false, 0, plain, latex.empty() ? plain : latex, false});
        return *this;
    }
    math_line& eq() { return note(" = ", " = "); }
    /// num/den kept as written (see core::fraction_text).
    math_line& frac(const GiNaC::ex& num, const GiNaC::ex& den);
};

struct step {
    std::string title; ///< prose (core/prose.h: inline math marked)
    std::string text;  ///< prose
    std::vector<math_line> math;
    /// What the engine did to be sure (a Sturm chain, gcd(p(s), p(-s)), a cell
    /// decomposition, Euclid, Brent): shown with --steps=proof, not in the course's method.
    bool proof = false;
};

struct derivation {
    std::vector<step> steps;

    step& add(std::string title, std::string text = {}) {
        steps.push_back({std::move(title), std::move(text), {}, false});
        return steps.back();
    }
    /// A step of the engine's own certificate (--steps=proof).
    step& add_proof(std::string title, std::string text = {}) {
        steps.push_back({std::move(title), std::move(text), {}, true});
        return steps.back();
    }
    bool empty() const { return steps.empty(); }
};

} // namespace sdomain::core
