#include "core/assumptions.h"

#include "core/context.h"
#include "core/digits.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"

#include <vector>

namespace sdomain::core {

namespace {
struct piece {
    std::string text;
    int offset; // characters before it in the whole text
};
bool has_parameter(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_parameter(e.op(i))) return true;
    return false;
}

// The truth of `c REL 0` for a real constant c (a number, or made of pi, sqrt(2), ...),
// decided on its value to 60 digits.
bool constant_holds(const GiNaC::ex& c, relation rel) {
    GiNaC::numeric n;
    if (GiNaC::is_a<GiNaC::numeric>(c)) {
        n = GiNaC::ex_to<GiNaC::numeric>(c);
    } else {
        digits_guard digits(60);
        GiNaC::ex v = GiNaC::evalf(c);
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
            throw input_error("the assumption compares a value that is not a real number: " +
                              to_text(c));
        n = GiNaC::ex_to<GiNaC::numeric>(v);
    }
    int sg = n.is_zero() ? 0 : n.is_positive() ? 1 : -1;
    switch (rel) {
    case relation::lt: return sg < 0;
    case relation::le: return sg <= 0;
    case relation::gt: return sg > 0;
    case relation::ge: return sg >= 0;
    case relation::eq: return sg == 0;
    case relation::ne: return sg != 0;
    }
    return false;
}

} // namespace

void add_assumption(context& ctx, const std::string& text) {
    // Split at comparison operators outside brackets.
    std::vector<piece> parts;
    std::vector<relation> ops;
    std::vector<int> op_columns;
    int depth = 0;
    size_t start = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        char c = text[i];
        if (c == '(') ++depth;
        else if (c == ')') --depth;
        if (depth != 0) continue;
        relation r;
        size_t len = 0;
        if (c == '<' || c == '>') {
            bool eq = i + 1 < text.size() && text[i + 1] == '=';
            r = c == '<' ? (eq ? relation::le : relation::lt) : (eq ? relation::ge : relation::gt);
            len = eq ? 2 : 1;
        } else if (c == '!' && i + 1 < text.size() && text[i + 1] == '=') {
            r = relation::ne;
            len = 2;
        } else if (c == '=') {
            r = relation::eq;
            len = (i + 1 < text.size() && text[i + 1] == '=') ? 2 : 1;
        } else {
            continue;
        }
        parts.push_back({text.substr(start, i - start), static_cast<int>(start)});
        ops.push_back(r);
        op_columns.push_back(static_cast<int>(i) + 1);
        start = i + len;
        i += len - 1;
    }
    parts.push_back({text.substr(start), static_cast<int>(start)});
    if (ops.empty())
        throw parse_error("an assumption needs a comparison such as K>0 or 0<zeta<1", 1);

    std::vector<GiNaC::ex> sides;
    parse_options opt;
    opt.where = domain::constants;
    opt.allow_tf_ops = false;
    for (const auto& p : parts) {
        opt.column_offset = p.offset;
        if (p.text.find_first_not_of(" \t") == std::string::npos)
            throw parse_error("missing a side of the comparison", p.offset + 1);
        sides.push_back(parse(p.text, ctx, opt).value);
    }
    for (size_t k = 0; k < ops.size(); ++k) {
        GiNaC::ex e = GiNaC::expand(sides[k] - sides[k + 1]);
        // An assumption is about real parameter values: I (or anything made with it)
        // cannot be ordered, and a real parameter never equals a non-real value.
        if (e.has(GiNaC::I))
            throw input_error("the assumption '" + text +
                                  "' is not about real values (parameters are real; I is not)",
                              op_columns[k]);
        // A statement without parameters (3>0, pi<0) is true or false: check it, keep nothing.
        if (!has_parameter(e)) {
            if (!constant_holds(e, ops[k]))
                throw input_error("the assumption '" + text + "' is false", op_columns[k]);
            continue;
        }
        ctx.add_assumption({e, ops[k], text});
    }
}

} // namespace sdomain::core
