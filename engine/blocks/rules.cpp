#include "blocks/rules.h"

#include "blocks_rules_data.h" // generated from rules/block_algebra.txt (engine/blocks/CMakeLists.txt)
#include "core/errors.h"
#include "core/context.h"
#include "core/parser.h"
#include "core/prose.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace sdomain::blocks {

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
            out.push_back(trim(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(trim(cur));
    return out;
}

bool is_name(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    return true;
}

class reader {
public:
    explicit reader(const std::string& text) : text_(text) {}

    rule_set run() {
        std::istringstream in(text_);
        std::string l;
        while (std::getline(in, l)) {
            ++line_;
            size_t hash = l.find('#');
            if (hash != std::string::npos) l = l.substr(0, hash);
            l = trim(l);
            if (l.empty()) continue;
            size_t sp = l.find_first_of(" \t");
            std::string key = l.substr(0, sp),
                        value = sp == std::string::npos ? "" : trim(l.substr(sp));
            if (key == "rule") {
                finish();
                if (!is_name_or_dash(value)) bad("a rule needs an id: rule ID");
                cur_ = rule{};
                cur_.id = value;
                cur_.line = line_;
                open_ = true;
                continue;
            }
            if (!open_) bad("'" + key + "' outside a rule (start one with: rule ID)");
            if (key == "title")
                cur_.title = value;
            else if (key == "course")
                cur_.course = value;
            else if (key == "text")
                cur_.text = value;
            else if (key == "node") {
                if (!is_name(value)) bad("node takes one signal name");
                cur_.node = value;
            } else if (key == "match")
                cur_.match = edges(value, false);
            else if (key == "each")
                cur_.each = edges(value, false);
            else if (key == "give")
                cur_.give = edges(value, true);
            else if (key == "remove") {
                for (const auto& n : split(value, ',')) {
                    if (!is_name(n)) bad("remove takes signal names");
                    cur_.remove.push_back(n);
                }
            } else if (key == "where") {
                for (const auto& c : split(value, ',')) cur_.where.push_back(cond(c));
            } else {
                bad("unknown key '" + key + "'");
            }
        }
        finish();
        return std::move(set_);
    }

private:
    const std::string& text_;
    int line_ = 0;
    rule cur_;
    bool open_ = false;
    rule_set set_;
    core::context scratch_; // only for parsing give gains (their names are placeholders)

    [[noreturn]] void bad(const std::string& msg) const {
        throw std::runtime_error("rules/block_algebra.txt line " + std::to_string(line_) + ": " +
                                 msg);
    }

    static bool is_name_or_dash(const std::string& s) {
        if (s.empty()) return false;
        for (char c : s)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
                return false;
        return true;
    }

    std::vector<edge_pattern> edges(const std::string& value, bool give) {
        std::vector<edge_pattern> out;
        for (const auto& e : split(value, ',')) {
            size_t arrow = e.find("->"), colon = e.find(':');
            if (arrow == std::string::npos || colon == std::string::npos || colon < arrow)
                bad("expected A -> B : GAIN, got '" + e + "'");
            edge_pattern p;
            p.from = trim(e.substr(0, arrow));
            p.to = trim(e.substr(arrow + 2, colon - arrow - 2));
            p.gain = trim(e.substr(colon + 1));
            if (!is_name(p.from) || !is_name(p.to))
                bad("signal names expected around '->' in '" + e + "'");
            if (!give && !is_name(p.gain)) bad("a matched gain is one name, got '" + p.gain + "'");
            if (give) {
                core::parse_options po;
                po.where = core::domain::constants;
                po.allow_tf_ops = false;
                po.on_name = [&](const std::string& n, int, GiNaC::ex& r) {
                    auto it = set_.placeholders.find(n);
                    if (it == set_.placeholders.end())
                        bad("the gain " + p.gain + " uses " + n + ", which no match or each binds");
                    r = it->second;
                    return true;
                };
                try {
                    p.gain_expr = core::parse(p.gain, scratch_, po).value;
                } catch (const input_error& x) {
                    bad("cannot read the gain '" + p.gain + "': " + x.what());
                }
            } else if (!set_.placeholders.count(p.gain)) {
                set_.placeholders.emplace(p.gain, GiNaC::symbol(p.gain));
            }
            out.push_back(p);
        }
        return out;
    }

    condition cond(const std::string& c) {
        condition k;
        if (size_t ne = c.find("!="); ne != std::string::npos) {
            k.kind = condition::distinct;
            k.a = trim(c.substr(0, ne));
            k.b = trim(c.substr(ne + 2));
            if (!is_name(k.a) || !is_name(k.b)) bad("A != B takes two signal names");
            return k;
        }
        size_t open = c.find('('), close = c.find(')');
        if (open == std::string::npos || close == std::string::npos || close < open)
            bad("cannot read the condition '" + c + "'");
        std::string f = trim(c.substr(0, open));
        k.a = trim(c.substr(open + 1, close - open - 1));
        if (!is_name(k.a)) bad("a signal name expected in '" + c + "'");
        std::string rest = trim(c.substr(close + 1));
        if (f == "internal" || f == "loop" || f == "noloop") {
            if (!rest.empty()) bad("nothing may follow " + f + "(...)");
            k.kind = f == "internal" ? condition::internal
                     : f == "loop"   ? condition::loop
                                     : condition::noloop;
            return k;
        }
        if (f != "in" && f != "out") bad("unknown condition '" + f + "'");
        k.kind = f == "in" ? condition::in_degree : condition::out_degree;
        if (rest.empty() || std::string("=<>").find(rest[0]) == std::string::npos)
            bad("in(X)/out(X) need = n, > n or < n");
        k.op = rest[0];
        std::string n = trim(rest.substr(1));
        if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos)
            bad("a count expected in '" + c + "'");
        k.value = std::stoi(n);
        return k;
    }

    void finish() {
        if (!open_) return;
        open_ = false;
        if (cur_.title.empty()) bad("rule " + cur_.id + " has no title");
        if (cur_.match.empty() && cur_.each.empty())
            bad("rule " + cur_.id + " matches nothing (match or each)");
        // Every signal of give / remove / where is bound by node, match or each.
        std::set<std::string> bound;
        if (!cur_.node.empty()) bound.insert(cur_.node);
        for (const auto* list : {&cur_.match, &cur_.each})
            for (const auto& p : *list) {
                bound.insert(p.from);
                bound.insert(p.to);
            }
        auto need = [&](const std::string& n) {
            if (!bound.count(n))
                bad("rule " + cur_.id + ": " + n + " is not bound by node, match or each");
        };
        std::set<std::string> gains;
        for (const auto* list : {&cur_.match, &cur_.each})
            for (const auto& p : *list) gains.insert(p.gain);
        for (const auto& p : cur_.give) {
            need(p.from);
            need(p.to);
            for (const auto& [n, sym] : set_.placeholders)
                if (p.gain_expr.has(sym) && !gains.count(n))
                    bad("rule " + cur_.id + ": the gain " + p.gain + " uses " + n +
                        ", which its match or each does not bind");
        }
        for (const auto& n : cur_.remove) need(n);
        for (const auto& c : cur_.where) {
            need(c.a);
            if (c.kind == condition::distinct) need(c.b);
        }
        for (const std::string* t : {&cur_.text, &cur_.title, &cur_.course})
            if (std::count(t->begin(), t->end(), '$') % 3 != 0)
                bad("rule " + cur_.id + ": notation is written $PLAIN$LATEX$ (three $ each)");
        for (const std::string* t : {&cur_.text, &cur_.title, &cur_.course})
            for (size_t a = t->find("{="); a != std::string::npos; a = t->find("{=", a + 1)) {
                size_t b = t->find('}', a);
                if (b == std::string::npos) bad("rule " + cur_.id + ": '{=' without '}'");
                try {
                    rule_expression(set_, t->substr(a + 2, b - a - 2));
                } catch (const input_error& x) {
                    bad("rule " + cur_.id + ": " + x.what());
                }
            }
        set_.rules.push_back(std::move(cur_));
    }
};

} // namespace

rule_set parse_rules(const std::string& text) {
    return reader(text).run();
}

const std::string& block_algebra_text() {
    static const std::string text = sdomain_block_algebra_rules;
    return text;
}

const rule_set& block_algebra_rules() {
    static const rule_set rules = parse_rules(block_algebra_text());
    return rules;
}

GiNaC::ex rule_expression(const rule_set& rules, const std::string& text) {
    core::context scratch;
    core::parse_options po;
    po.where = core::domain::constants;
    po.allow_tf_ops = false;
    po.on_name = [&](const std::string& n, int column, GiNaC::ex& r) {
        auto it = rules.placeholders.find(n);
        if (it == rules.placeholders.end())
            throw std::runtime_error("rules/block_algebra.txt: " + n + " in {=" + text +
                                     "} is no matched gain (column " + std::to_string(column) +
                                     ")");
        r = it->second;
        return true;
    };
    return core::parse(text, scratch, po).value;
}

namespace {

// The placeholders {X} and {=EXPR} of `text` replaced by one spelling of their values;
// `mark` wraps each value (as marked mathematics outside $...$, bare inside).
std::string substitute(const std::string& text, const std::map<std::string, filled>& values,
                       const std::function<filled(const std::string&)>& evaluate, bool latex,
                       bool mark) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '{') {
            size_t close = text.find('}', i);
            std::optional<filled> v;
            if (close != std::string::npos && evaluate && i + 1 < text.size() && text[i + 1] == '=')
                v = evaluate(text.substr(i + 2, close - i - 2));
            else if (close != std::string::npos) {
                auto it = values.find(text.substr(i + 1, close - i - 1));
                if (it != values.end()) v = it->second;
            }
            if (v) {
                out += mark ? core::math(v->plain, v->latex) : (latex ? v->latex : v->plain);
                i = close;
                continue;
            }
        }
        out += text[i];
    }
    return out;
}

} // namespace

std::string fill_text(const std::string& text, const std::map<std::string, filled>& values,
                      const std::function<filled(const std::string&)>& evaluate) {
    std::string out;
    size_t i = 0;
    while (i < text.size()) {
        size_t a = text.find('$', i);
        size_t b = a == std::string::npos ? a : text.find('$', a + 1);
        size_t c = b == std::string::npos ? b : text.find('$', b + 1);
        if (c == std::string::npos) {
            out += substitute(text.substr(i), values, evaluate, false, true);
            break;
        }
        out += substitute(text.substr(i, a - i), values, evaluate, false, true);
        out += core::math(substitute(text.substr(a + 1, b - a - 1), values, evaluate, false, false),
                          substitute(text.substr(b + 1, c - b - 1), values, evaluate, true, false));
        i = c + 1;
    }
    return out;
}

} // namespace sdomain::blocks
