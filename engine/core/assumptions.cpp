#include "core/assumptions.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"

#include <vector>

namespace sdomain::core {

namespace {
struct piece {
    std::string text;
    int offset; // characters before it in the whole text
};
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
        if (GiNaC::is_a<GiNaC::numeric>(e)) {
            const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
            bool holds = false;
            switch (ops[k]) {
            case relation::lt: holds = n < 0; break;
            case relation::le: holds = n <= 0; break;
            case relation::gt: holds = n > 0; break;
            case relation::ge: holds = n >= 0; break;
            case relation::eq: holds = n.is_zero(); break;
            case relation::ne: holds = !n.is_zero(); break;
            }
            if (!holds) throw input_error("the assumption '" + text + "' is false", op_columns[k]);
            continue;
        }
        ctx.add_assumption({e, ops[k], text});
    }
}

} // namespace sdomain::core
