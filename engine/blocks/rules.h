// The rules of block-diagram algebra, read from rules/block_algebra.txt (embedded at build
// time): patterns of branches around a signal with conditions, and the branches that
// replace them. The file's header describes the format; engine/blocks/reduction.cpp
// applies the rules to reduce a diagram.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace sdomain::blocks {

/// `from -> to : gain` with names of the rule: signal variables and a gain variable (in
/// `give`, the gain is an expression in the matched gains).
struct edge_pattern {
    std::string from, to, gain;
    GiNaC::ex gain_expr; ///< `give` only: the gain in the rule's placeholder symbols
};

struct condition {
    enum kind_t { internal, in_degree, out_degree, loop, noloop, distinct } kind = internal;
    std::string a, b; ///< signal variables (b: the other one of `distinct`)
    char op = '=';    ///< for in/out: '=', '>' or '<'
    int value = 0;
};

struct rule {
    std::string id, title, course, text;
    std::string node; ///< the focus signal variable ("" when the rule has none)
    std::vector<edge_pattern> match, each, give;
    std::vector<condition> where;
    std::vector<std::string> remove;
    int line = 0; ///< where it starts in the file
};

struct rule_set {
    std::vector<rule> rules;
    std::map<std::string, GiNaC::symbol>
        placeholders; ///< gain variable -> its symbol in give gains
};

/// Read rules in the format of rules/block_algebra.txt. Throws std::runtime_error naming
/// the line for a malformed file (a bug in the data, not the user's input).
rule_set parse_rules(const std::string& text);

/// The embedded rules/block_algebra.txt, read once.
const rule_set& block_algebra_rules();
/// Its text (for tests and `--steps` references).
const std::string& block_algebra_text();

/// A value filled into a rule's text, in both spellings (plain text, LaTeX).
struct filled {
    std::string plain, latex;
};

/// "{X} feeds {G}" with the bound names filled in as marked mathematics (core/prose.h);
/// "{=G1*G2}" is handed to `evaluate` (an expression in the matched gains). Notation is
/// written $PLAIN$LATEX$ ("$G_f/(1 - G_f*H_f)$\frac{G_f}{1 - G_f H_f}$"), placeholders
/// allowed inside: each spelling gets the value's own.
std::string fill_text(const std::string& text, const std::map<std::string, filled>& values,
                      const std::function<filled(const std::string&)>& evaluate = {});
/// An expression of a rule (a give gain or a {=...} in a text) in the placeholder symbols.
GiNaC::ex rule_expression(const rule_set& rules, const std::string& text);

} // namespace sdomain::blocks
