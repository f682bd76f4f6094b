#include "laplace/rules.h"

#include "core/errors.h"

#include <sstream>

namespace sdomain::laplace {

namespace detail {
extern const char* const laplace_rules_text; // generated from rules/laplace.txt
}

namespace {

std::string trim(const std::string& s) {
    size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    size_t b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    int depth = 0;
    for (char c : s) {
        if (c == '(') ++depth;
        if (c == ')') --depth;
        if (c == sep && depth == 0) {
            if (!trim(cur).empty()) out.push_back(trim(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!trim(cur).empty()) out.push_back(trim(cur));
    return out;
}

} // namespace

rule_set parse_rules(const std::string& text, const std::string& source) {
    rule_set rs;
    rs.source = source;
    std::istringstream in(text);
    std::string line;
    int n = 0;
    rule_record cur;
    bool open = false;
    auto fail = [&](const std::string& why, int at) {
        throw input_error(source + ": line " + std::to_string(at) + ": " + why);
    };
    auto close = [&]() {
        if (!open) return;
        if (cur.time.empty()) fail("the record '" + cur.name + "' has no time: line", cur.line);
        if (cur.kind == rule_record::identity) {
            if (cur.equals.empty())
                fail("the identity '" + cur.name + "' has no equals: line", cur.line);
            if (!cur.s.empty())
                fail("the identity '" + cur.name + "' is an equality in t: it has no s: line",
                     cur.line);
        } else if (cur.s.empty()) {
            fail("the record '" + cur.name + "' has no s: line", cur.line);
        } else if (!cur.equals.empty()) {
            fail("only an identity has an equals: line ('" + cur.name + "')", cur.line);
        }
        if (cur.kind == rule_record::property && cur.property_kind.empty())
            fail("the property '" + cur.name + "' has no kind: line", cur.line);
        rs.records.push_back(cur);
        cur = rule_record{};
        open = false;
    };
    while (std::getline(in, line)) {
        ++n;
        std::string t = trim(line);
        if (!t.empty() && t[0] == '#') continue;
        if (t.empty()) {
            close();
            continue;
        }
        size_t colon = t.find(':');
        if (colon == std::string::npos) fail("expected 'key: value'", n);
        std::string key = trim(t.substr(0, colon)), value = trim(t.substr(colon + 1));
        if (key == "pair" || key == "property" || key == "identity") {
            close();
            open = true;
            cur.kind = key == "pair"       ? rule_record::pair
                       : key == "property" ? rule_record::property
                                           : rule_record::identity;
            cur.name = value;
            cur.line = n;
            if (value.empty()) fail("a " + key + " needs a name", n);
            continue;
        }
        if (!open)
            fail("'" + key +
                     ":' outside a record (start one with 'pair: NAME', 'property: NAME' or "
                     "'identity: NAME')",
                 n);
        if (key == "time")
            cur.time = value;
        else if (key == "s")
            cur.s = value;
        else if (key == "equals")
            cur.equals = value;
        else if (key == "vars")
            cur.vars = split(value, ',');
        else if (key == "conditions")
            cur.conditions = split(value, ';');
        else if (key == "latex")
            cur.latex = value;
        else if (key == "kind") {
            if (value != "linearity" && value != "factor" && value != "derivative" &&
                value != "integral" && value != "definition")
                fail("unknown property kind '" + value +
                         "' (linearity, factor, derivative, integral, definition)",
                     n);
            cur.property_kind = value;
        } else {
            fail("unknown key '" + key + "'", n);
        }
    }
    close();
    return rs;
}

const char* builtin_rules_text() {
    return detail::laplace_rules_text;
}

const rule_set& builtin_rules() {
    static const rule_set rs = parse_rules(detail::laplace_rules_text, "rules/laplace.txt");
    return rs;
}

} // namespace sdomain::laplace
