#include "blocks/parse_diagram.h"

#include "blocks/loops.h"

#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/prose.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

namespace sdomain::blocks {

// Branch counts from the first input that reaches each signal (-1: none reaches it).
std::vector<int> distances_from_inputs(const diagram& d) {
    const size_t n = d.signals.size();
    std::vector<int> best(n, -1);
    for (int u : d.inputs) {
        std::vector<int> dist(n, -1);
        std::vector<int> queue = {u};
        dist[u] = 0;
        for (size_t q = 0; q < queue.size(); ++q)
            for (const auto& b : d.branches)
                if (b.from == queue[q] && dist[b.to] < 0) {
                    dist[b.to] = dist[queue[q]] + 1;
                    queue.push_back(b.to);
                }
        for (size_t i = 0; i < n; ++i)
            if (best[i] < 0) best[i] = dist[i];
    }
    return best;
}

std::vector<int> default_outputs(const diagram& d) {
    int count = 0;
    std::vector<int> comp = strong_components(d, &count);
    std::vector<bool> feeds_on(static_cast<size_t>(count), false);
    for (const auto& b : d.branches)
        if (comp[b.from] != comp[b.to]) feeds_on[comp[b.from]] = true;
    // of each part that feeds nothing further, the signal farthest from the input (the
    // later-defined one on a tie): the end of the forward path, where the feedback is taken
    std::vector<int> dist = distances_from_inputs(d);
    std::vector<int> last(static_cast<size_t>(count), -1);
    for (int i : d.order) {
        if (d.signals[i].input || feeds_on[comp[i]]) continue;
        int& pick = last[comp[i]];
        if (pick < 0 || dist[i] >= dist[pick]) pick = i;
    }
    std::vector<int> out;
    for (int i : d.order)
        if (last[comp[i]] == i) out.push_back(i);
    return out;
}

using GiNaC::ex;

namespace {

// ---- text positions ----------------------------------------------------------------------

// Characters (not bytes) in s[0, n): columns count characters, like the core parser.
int chars(const std::string& s, size_t n) {
    int c = 0;
    for (size_t i = 0; i < n && i < s.size(); ++i)
        if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) ++c;
    return c;
}

/// One equation or branch: its text and where it starts in its line.
struct segment {
    std::string text;
    int line = 0;
    size_t start = 0; ///< byte offset of text in the line
    std::string line_text;
    int column_of(size_t byte_in_text) const { return chars(line_text, start + byte_in_text) + 1; }
    int offset_of(size_t byte_in_text) const { return chars(line_text, start + byte_in_text); }
};

std::string where(int line) {
    return "line " + std::to_string(line) + ": ";
}

[[noreturn]] void fail(const segment& s, size_t at, const std::string& msg) {
    throw input_error(where(s.line) + msg, s.column_of(at));
}

std::vector<segment> split_segments(const std::string& text) {
    std::vector<segment> out;
    int line = 0;
    size_t pos = 0;
    while (pos <= text.size()) {
        size_t nl = text.find('\n', pos);
        if (nl == std::string::npos) nl = text.size();
        std::string l = text.substr(pos, nl - pos);
        if (!l.empty() && l.back() == '\r') l.pop_back();
        ++line;
        size_t hash = l.find('#');
        size_t end = hash == std::string::npos ? l.size() : hash;
        size_t a = 0;
        while (a <= end) {
            size_t semi = l.find(';', a);
            if (semi == std::string::npos || semi > end) semi = end;
            std::string piece = l.substr(a, semi - a);
            if (piece.find_first_not_of(" \t") != std::string::npos)
                out.push_back({piece, line, a, l});
            a = semi + 1;
        }
        pos = nl + 1;
    }
    return out;
}

bool is_name_start(char c) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_';
}
bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// A signal name alone (optionally written X(s)), surrounded by blanks: returns the name
// and sets `at` to its byte offset; "" when the text is not that.
std::string lone_name(const std::string& t, size_t& at) {
    size_t a = t.find_first_not_of(" \t");
    if (a == std::string::npos || !is_name_start(t[a])) return "";
    size_t b = a;
    while (b < t.size() && is_name_char(t[b])) ++b;
    size_t c = b;
    while (c < t.size() && (t[c] == ' ' || t[c] == '\t')) ++c;
    if (t.compare(c, 3, "(s)") == 0) c += 3;
    while (c < t.size() && (t[c] == ' ' || t[c] == '\t')) ++c;
    if (c != t.size()) return "";
    at = a;
    return t.substr(a, b - a);
}

// Names that cannot be signals.
void check_signal_name(const std::string& name,
                       const std::function<void(const std::string&)>& bad) {
    if (name == "s" || name == "t")
        bad("'" + name + "' is the " + (name == "s" ? "Laplace variable" : "time variable") +
            " and cannot be a signal");
    if (name == "pi" || name == "oo" || (core::context::is_reserved(name) && name != "I" && name != "j"))
        bad("'" + name + "' is reserved and cannot be a signal");
}

/// A comma-separated option value (--inputs R,D): names with their columns.
struct listed {
    std::string name;
    int column;
};

std::vector<listed> parse_list(const std::string& text, const std::string& option) {
    std::vector<listed> out;
    size_t a = 0;
    while (true) {
        size_t comma = text.find(',', a);
        if (comma == std::string::npos) comma = text.size();
        std::string piece = text.substr(a, comma - a);
        size_t p = piece.find_first_not_of(" \t");
        if (p == std::string::npos)
            throw input_error("--" + option + ": an empty name in '" + text + "'",
                              chars(text, a) + 1);
        size_t q = p;
        while (q < piece.size() && is_name_char(piece[q])) ++q;
        size_t r = piece.find_first_not_of(" \t", q);
        if (!is_name_start(piece[p]) || r != std::string::npos)
            throw input_error(
                "--" + option + ": '" + piece.substr(p) + "' is not a signal name",
                chars(text, a + (r != std::string::npos && is_name_start(piece[p]) ? r : p)) + 1);
        std::string name = piece.substr(p, q - p);
        int col = chars(text, a + p) + 1;
        check_signal_name(
            name, [&](const std::string& m) { throw input_error("--" + option + ": " + m, col); });
        for (const auto& l : out)
            if (l.name == name)
                throw input_error("--" + option + ": " + name + " is listed twice", col);
        out.push_back({name, col});
        if (comma == text.size()) break;
        a = comma + 1;
    }
    return out;
}

// ---- the builder -------------------------------------------------------------------------

class builder {
public:
    builder(const std::string& text, core::context& ctx, const diagram_options& opt)
        : segs_(split_segments(text)), ctx_(ctx), opt_(opt) {}

    diagram run() {
        if (segs_.empty())
            throw input_error("no signal equations (write e.g. \"E = R - H*Y; Y = G*E\")");
        if (opt_.have_inputs) inputs_ = parse_list(opt_.inputs, "inputs");
        if (opt_.have_outputs) outputs_ = parse_list(opt_.outputs, "outputs");
        bool graph = segs_.front().text.find("->") != std::string::npos;
        for (const auto& s : segs_) {
            bool g = s.text.find("->") != std::string::npos;
            if (g != graph) {
                size_t at = s.text.find_first_not_of(" \t");
                fail(s, at,
                     graph
                         ? "expected a branch A -> B : gain (the first line is a signal-flow graph)"
                         : "expected an equation SIGNAL = ... (the first line is a signal "
                           "equation; a signal-flow graph has only A -> B lines)");
            }
        }
        d_.from_graph = graph;
        if (graph)
            read_graph();
        else
            read_equations();
        if (static_cast<int>(d_.signals.size()) > max_signals)
            throw unsupported_error("more than " + std::to_string(max_signals) + " signals");
        if (static_cast<int>(d_.branches.size()) > max_branches)
            throw unsupported_error("more than " + std::to_string(max_branches) + " branches");
        return std::move(d_);
    }

private:
    std::vector<segment> segs_;
    core::context& ctx_;
    const diagram_options& opt_;
    diagram d_;
    std::vector<listed> inputs_, outputs_;

    int add_signal(const std::string& name) {
        int i = d_.find(name);
        if (i >= 0) return i;
        signal s;
        s.name = name;
        s.sym = GiNaC::symbol(name, core::latex_name(name));
        d_.signals.push_back(s);
        return static_cast<int>(d_.signals.size()) - 1;
    }

    static bool listed_has(const std::vector<listed>& l, const std::string& n) {
        return std::any_of(l.begin(), l.end(), [&](const listed& x) { return x.name == n; });
    }

    // Parse an expression (a right side or a gain). `name_of` maps a name to a signal
    // symbol (true) or lets it become a parameter (false).
    ex parse_expr(const segment& s, size_t at, const std::string& text,
                  const std::function<bool(const std::string&, int, ex&)>& name_of) {
        core::parse_options po;
        po.where = core::domain::s_domain;
        po.rational_in_s = true;
        po.allow_delay = true;
        po.column_offset = s.offset_of(at);
        po.on_name = name_of;
        po.on_name_sees_constants = true;
        // X(s) is the signal (or block) X, as the course writes E(s) = R(s) - H(s)*C(s).
        po.on_function = [&](const std::string& name, const std::vector<ex>& args, int column,
                             ex& result) {
            if (args.size() != 1 || !args[0].is_equal(ctx_.s())) return false;
            if (name_of(name, column, result)) return true;
            if (name == "I" || name == "pi") return false;
            result = ctx_.parameter(name, column);
            return true;
        };
        po.track_cancellations = true;
        try {
            core::parsed p = core::parse(text, ctx_, po);
            for (const auto& c : p.cancellations) { // a text may be read more than once
                bool seen = false;
                for (const auto& x : d_.cancellations)
                    seen = seen || (x.column == c.column && x.where == c.where &&
                                    x.factor.is_equal(c.factor));
                if (!seen) d_.cancellations.push_back(c);
            }
            if (!p.cancellations_complete)
                d_.notes.push_back(where(s.line) + "too large to check every product for "
                                                   "pole-zero cancellations (hidden modes)");
            // the imaginary unit (I or j that names no signal) has no place in a real block
            if (p.value.has(GiNaC::I))
                throw input_error("a complex coefficient (the imaginary unit j): blocks are "
                                  "real transfer functions",
                                  s.offset_of(at) + 1);
            return p.value;
        } catch (const parse_error& e) {
            throw parse_error(where(s.line) + e.what(), e.column());
        } catch (const input_error& e) {
            throw input_error(where(s.line) + e.what(), e.column());
        } catch (const unsupported_error& e) {
            throw unsupported_error(where(s.line) + e.what(), e.column());
        }
    }

    // ---- equations ----

    struct eq_text {
        int signal;
        const segment* seg;
        size_t rhs_at; ///< byte offset of the right side in seg->text
        std::string rhs;
    };

    void read_equations() {
        std::vector<eq_text> eqs;
        for (const auto& s : segs_) {
            size_t e = s.text.find('=');
            size_t first = s.text.find_first_not_of(" \t");
            if (e == std::string::npos)
                fail(s, first, "expected an equation SIGNAL = ... (no '=')");
            if (size_t e2 = s.text.find('=', e + 1); e2 != std::string::npos)
                fail(s, e2, "one '=' per equation (separate equations with ';' or new lines)");
            size_t at = 0;
            std::string lhs = s.text.substr(0, e);
            std::string name = lone_name(lhs, at);
            if (name.empty())
                fail(s, first == e ? e : first,
                     first == e ? "missing the signal on the left of '='"
                                : "the left side must be one signal name (SIGNAL = linear "
                                  "combination of signals)");
            check_signal_name(name, [&](const std::string& m) { fail(s, at, m); });
            int i = d_.find(name);
            if (i >= 0 && d_.signals[i].defined) {
                const auto& p = d_.signals[i].defined_at;
                fail(s, at,
                     name + " is defined twice; the first definition is on line " +
                         std::to_string(p.line) + " at column " + std::to_string(p.column));
            }
            if (listed_has(inputs_, name))
                fail(s, at,
                     name + " is listed in --inputs but has an equation here (an input is "
                            "never defined by an equation)");
            i = add_signal(name);
            d_.signals[i].defined = true;
            d_.signals[i].defined_at = {s.line, s.column_of(at)};
            d_.order.push_back(i);
            std::string rhs = s.text.substr(e + 1);
            if (rhs.find_first_not_of(" \t") == std::string::npos)
                fail(s, e, "missing the right side of the equation for " + name);
            eqs.push_back({i, &s, e + 1, rhs});
        }
        for (const auto& l : inputs_) add_signal(l.name);
        for (const auto& l : outputs_) {
            int i = d_.find(l.name);
            if (i < 0 || !d_.signals[i].defined) {
                if (listed_has(inputs_, l.name))
                    throw input_error("--outputs: " + l.name + " is an input (listed in --inputs)",
                                      l.column);
                pending_outputs_.push_back(l);
            }
        }
        // An output must have an equation: say where it is used instead, if it is.
        for (const auto& l : pending_outputs_) {
            for (const auto& q : eqs) {
                size_t at = find_word(q.rhs, l.name);
                if (at != std::string::npos)
                    throw input_error(
                        where(q.seg->line) + "the output " + l.name +
                            " (--outputs) is not defined by any equation; it is only used here",
                        q.seg->column_of(q.rhs_at + at));
            }
            throw input_error("--outputs: " + l.name +
                              " is not a signal of the diagram: no equation defines it (column " +
                              std::to_string(l.column) + " of --outputs)");
        }
        if (!opt_.have_inputs) infer_inputs(eqs);
        // The right sides, now that the signals are known.
        for (const auto& q : eqs) read_rhs(q);
        // Inputs and outputs.
        if (opt_.have_inputs) {
            for (const auto& l : inputs_) {
                int i = d_.find(l.name);
                d_.signals[i].input = true;
                d_.inputs.push_back(i);
                if (d_.signals[i].first_use.line == 0)
                    d_.notes.push_back("the input " + l.name +
                                       " appears in no equation: its transfer functions are 0");
            }
        } else {
            std::vector<int> ins;
            for (size_t i = 0; i < d_.signals.size(); ++i)
                if (d_.signals[i].input) ins.push_back(static_cast<int>(i));
            std::sort(ins.begin(), ins.end(), [&](int a, int b) {
                const auto &p = d_.signals[a].first_use, &q = d_.signals[b].first_use;
                return p.line != q.line ? p.line < q.line : p.column < q.column;
            });
            d_.inputs = ins;
        }
        if (d_.inputs.empty())
            throw input_error("no inputs: every signal used is defined by an equation (name the "
                              "inputs with --inputs)");
        set_outputs();
    }

    std::vector<listed> pending_outputs_;

    void set_outputs() {
        if (opt_.have_outputs) {
            for (const auto& l : outputs_) {
                int i = d_.find(l.name);
                d_.signals[i].output = true;
                d_.outputs.push_back(i);
            }
        } else {
            for (int i : default_outputs(d_)) {
                d_.signals[i].output = true;
                d_.outputs.push_back(i);
            }
        }
    }

    // Without --inputs: which undefined names are input signals (see the header).
    void infer_inputs(const std::vector<eq_text>& eqs) {
        std::map<std::string, GiNaC::symbol> scratch;
        std::set<std::string> defined;
        for (const auto& s : d_.signals) defined.insert(s.name);
        struct free_term {
            ex term;
            const eq_text* eq;
            std::map<std::string, int> columns; // first column of each name in the equation
            bool resolved = false;
        };
        std::vector<free_term> free_terms;
        std::set<std::string> blocks;
        for (const auto& q : eqs) {
            std::map<std::string, int> columns;
            auto name_of = [&](const std::string& n, int column, ex& r) {
                if (n != "I" && n != "j" && n != "pi" && core::context::is_reserved(n)) return false;
                auto it = scratch.find(n);
                if (it == scratch.end()) it = scratch.emplace(n, GiNaC::symbol(n)).first;
                if (!columns.count(n)) columns[n] = column;
                r = it->second;
                return true;
            };
            ex rhs = parse_expr(*q.seg, q.rhs_at, q.rhs, name_of);
            ex e = GiNaC::expand(rhs);
            std::vector<ex> terms;
            if (GiNaC::is_a<GiNaC::add>(e))
                for (const auto& t : e) terms.push_back(t);
            else
                terms.push_back(e);
            for (const auto& t : terms) {
                bool has_signal = false;
                for (const auto& n : defined)
                    if (scratch.count(n) && t.has(scratch.at(n))) has_signal = true;
                if (has_signal) {
                    for (const auto& [n, sym] : scratch)
                        if (!defined.count(n) && t.has(sym)) blocks.insert(n);
                } else {
                    free_terms.push_back({t, &q, columns});
                }
            }
        }
        std::set<std::string> inputs;
        auto candidates = [&](const ex& t) {
            std::vector<std::string> c;
            ex nd = GiNaC::numer_denom(t);
            for (const auto& [n, sym] : scratch) {
                if (defined.count(n) || blocks.count(n) || !t.has(sym)) continue;
                if (nd.op(1).has(sym)) continue;
                ex num = GiNaC::expand(nd.op(0));
                if (num.is_polynomial(sym) && num.degree(sym) == 1 && num.ldegree(sym) == 1)
                    c.push_back(n);
            }
            return c;
        };
        for (bool changed = true; changed;) {
            changed = false;
            for (auto& f : free_terms) {
                if (f.resolved) continue;
                auto c = candidates(f.term);
                bool known = std::any_of(c.begin(), c.end(),
                                         [&](const std::string& n) { return inputs.count(n) > 0; });
                if (known) {
                    f.resolved = true;
                } else if (c.size() == 1) {
                    inputs.insert(c[0]);
                    f.resolved = changed = true;
                }
            }
        }
        // Still open: a product of several unknown names (H*D). The course writes the
        // block first and the signal last (G*E, C*E), so the last-written name is the signal.
        for (auto& f : free_terms) {
            if (f.resolved) continue;
            auto c = candidates(f.term);
            if (c.empty()) {
                // No name stands alone to the first power: a signal used nonlinearly (E^2, 1/E)
                // or a constant. Its unknown names become signals, so that reading the
                // equation reports the nonlinearity where it is.
                for (const auto& [n, sym] : scratch)
                    if (!defined.count(n) && !blocks.count(n) && f.term.has(sym)) inputs.insert(n);
                continue;
            }
            if (std::any_of(c.begin(), c.end(),
                            [&](const std::string& n) { return inputs.count(n) > 0; }))
                continue;
            std::string last = c[0];
            for (const auto& n : c)
                if (f.columns[n] > f.columns[last]) last = n;
            inputs.insert(last);
            std::string others;
            for (const auto& n : c)
                if (n != last) others += (others.empty() ? "" : ", ") + n;
            d_.notes.push_back("line " + std::to_string(f.eq->seg->line) + ": in " +
                               core::math(f.term) + " the input signal is taken to be " + last +
                               " (written last) and " + others +
                               " a block; --inputs says otherwise");
        }
        for (const auto& n : inputs) {
            int i = add_signal(n);
            d_.signals[i].input = true;
        }
    }

    void read_rhs(const eq_text& q) {
        const segment& s = *q.seg;
        std::map<int, int> first_col; // signal -> first column in this right side
        auto name_of = [&](const std::string& n, int column, ex& r) {
            int i = d_.find(n);
            if (i < 0) return false;
            r = d_.signals[i].sym;
            if (d_.signals[i].first_use.line == 0) d_.signals[i].first_use = {s.line, column};
            if (!first_col.count(i)) first_col[i] = column;
            return true;
        };
        ex rhs = parse_expr(s, q.rhs_at, q.rhs, name_of);
        std::vector<int> used;
        for (const auto& [i, c] : first_col) used.push_back(i);
        std::sort(used.begin(), used.end(),
                  [&](int a, int b) { return first_col[a] < first_col[b]; });
        const std::string& lhs = d_.signals[q.signal].name;
        auto signal_in = [&](const ex& e) {
            for (int j : used)
                if (e.has(d_.signals[j].sym)) return j;
            return -1;
        };
        ex rest = rhs;
        std::vector<std::pair<int, ex>> coeffs;
        for (int j : used) {
            const GiNaC::symbol& x = d_.signals[j].sym;
            if (!rhs.has(x)) continue;
            ex c = rhs.diff(x);
            if (signal_in(c) >= 0) {
                ex cn = GiNaC::normal(c);
                if (signal_in(cn) >= 0) nonlinear(s, q, rhs, used, first_col);
                c = cn;
            }
            coeffs.push_back({j, c});
            rest -= c * x;
        }
        rest = GiNaC::normal(rest);
        if (!rest.is_zero()) {
            // A term with no signal in it: say which, and where its first name is.
            int col = s.column_of(q.rhs_at + q.rhs.find_first_not_of(" \t"));
            std::string hint;
            for (const auto& p : ctx_.parameters_in(rest)) {
                std::string n = GiNaC::ex_to<GiNaC::symbol>(p).get_name();
                hint = " (" + n + " is neither defined by an equation nor listed in --inputs" +
                       (opt_.have_inputs ? "" : "; name the inputs with --inputs") + ")";
                size_t at = find_word(q.rhs, n);
                if (at != std::string::npos) col = s.column_of(q.rhs_at + at);
                break;
            }
            throw input_error(where(s.line) + "the equation for " + lhs +
                                  " has a term with no signal: " + core::to_text(rest) + hint +
                                  "; every term is a block times a signal",
                              col);
        }
        for (const auto& [j, c] : coeffs) {
            if (c.is_zero() || GiNaC::normal(c).is_zero()) continue;
            branch b;
            b.from = j;
            b.to = q.signal;
            b.gain = c;
            b.pos = {s.line, first_col[j]};
            d_.branches.push_back(b);
        }
    }

    static size_t find_word(const std::string& text, const std::string& w) {
        size_t p = 0;
        while ((p = text.find(w, p)) != std::string::npos) {
            bool left = p == 0 || !is_name_char(text[p - 1]);
            bool right = p + w.size() >= text.size() || !is_name_char(text[p + w.size()]);
            if (left && right) return p;
            p += w.size();
        }
        return std::string::npos;
    }

    [[noreturn]] void nonlinear(const segment& s, const eq_text& q, const ex& rhs,
                                const std::vector<int>& used, std::map<int, int>& first_col) {
        // Find the offending term of the expanded right side: signal degree other than 1.
        ex e = GiNaC::expand(rhs);
        std::vector<ex> terms;
        if (GiNaC::is_a<GiNaC::add>(e))
            for (const auto& t : e) terms.push_back(t);
        else
            terms.push_back(e);
        GiNaC::symbol lambda;
        GiNaC::exmap scale;
        for (int j : used) scale[d_.signals[j].sym] = lambda * d_.signals[j].sym;
        for (const auto& t : terms) {
            ex ratio = GiNaC::normal(t.subs(scale) / t);
            if (ratio.is_equal(lambda)) continue;
            int col = 0;
            for (int j : used)
                if (t.has(d_.signals[j].sym) && (col == 0 || first_col[j] < col))
                    col = first_col[j];
            throw input_error(where(s.line) + "the equation for " + d_.signals[q.signal].name +
                                  " is not linear in the signals: " + core::to_text(t) +
                                  " (each term must be a block times one signal)",
                              col);
        }
        int col = 0;
        for (int j : used)
            if (col == 0 || first_col[j] < col) col = first_col[j];
        throw input_error(
            where(s.line) + "the equation for " + d_.signals[q.signal].name +
                " is not linear in the signals (each term must be a block times one signal)",
            col);
    }

    // ---- signal-flow graph ----

    void read_graph() {
        struct edge_text {
            const segment* seg;
            int from, to;
            size_t gain_at;
            std::string gain;
        };
        std::vector<edge_text> edges;
        for (const auto& s : segs_) {
            size_t arrow = s.text.find("->");
            size_t at = 0;
            std::string from = lone_name(s.text.substr(0, arrow), at);
            if (from.empty())
                fail(s,
                     s.text.find_first_not_of(" \t") == arrow ? arrow
                                                              : s.text.find_first_not_of(" \t"),
                     "expected a branch A -> B : gain (one signal name before '->')");
            check_signal_name(from, [&](const std::string& m) { fail(s, at, m); });
            size_t colon = s.text.find(':', arrow + 2);
            std::string right = s.text.substr(
                arrow + 2, colon == std::string::npos ? std::string::npos : colon - arrow - 2);
            if (right.find("->") != std::string::npos)
                fail(s, arrow + 2 + right.find("->"), "one branch per line (A -> B : gain)");
            size_t at2 = 0;
            std::string to = lone_name(right, at2);
            if (to.empty()) {
                size_t p = right.find_first_not_of(" \t");
                fail(s, arrow + 2 + (p == std::string::npos ? 0 : p),
                     "expected the signal after '->' (A -> B : gain)");
            }
            check_signal_name(to, [&](const std::string& m) { fail(s, arrow + 2 + at2, m); });
            int a = add_signal(from), b = add_signal(to);
            if (d_.signals[a].first_use.line == 0)
                d_.signals[a].first_use = {s.line, s.column_of(at)};
            if (d_.signals[b].first_use.line == 0)
                d_.signals[b].first_use = {s.line, s.column_of(arrow + 2 + at2)};
            std::string gain = colon == std::string::npos ? "1" : s.text.substr(colon + 1);
            if (colon != std::string::npos && gain.find_first_not_of(" \t") == std::string::npos)
                fail(s, colon, "missing the gain after ':'");
            if (!d_.signals[b].defined) {
                d_.signals[b].defined = true;
                d_.signals[b].defined_at = {s.line, s.column_of(arrow + 2 + at2)};
                d_.order.push_back(b);
            }
            edges.push_back(
                {&s, a, b, colon == std::string::npos ? std::string::npos : colon + 1, gain});
        }
        for (const auto& e : edges) {
            ex g = 1;
            if (e.gain_at != std::string::npos) {
                g = parse_expr(
                    *e.seg, e.gain_at, e.gain, [&](const std::string& n, int column, ex&) {
                        if (d_.find(n) >= 0)
                            throw input_error(
                                n + " is a signal of the graph; a gain cannot contain it", column);
                        return false;
                    });
            }
            if (GiNaC::normal(g).is_zero()) {
                d_.notes.push_back("line " + std::to_string(e.seg->line) +
                                   ": a branch with gain 0 is left out");
                continue;
            }
            branch b;
            b.from = e.from;
            b.to = e.to;
            b.gain = g;
            b.pos = {e.seg->line, e.seg->column_of(e.seg->text.find_first_not_of(" \t"))};
            d_.branches.push_back(b);
        }
        // Inputs: the sources (no incoming branches), or the listed ones.
        for (const auto& l : inputs_) {
            int i = d_.find(l.name);
            if (i < 0)
                throw input_error("--inputs: " + l.name + " is not a signal of the graph",
                                  l.column);
            if (d_.signals[i].defined) {
                const auto& p = d_.signals[i].defined_at;
                throw input_error(
                    where(p.line) + "the input " + l.name +
                        " has an incoming branch here (an input is a source of the graph)",
                    p.column);
            }
            d_.signals[i].input = true;
            d_.inputs.push_back(i);
        }
        for (size_t i = 0; i < d_.signals.size(); ++i) {
            auto& sg = d_.signals[i];
            if (sg.defined || sg.input) continue;
            if (opt_.have_inputs)
                throw input_error(where(sg.first_use.line) + sg.name +
                                      " has no incoming branch and is not listed in --inputs",
                                  sg.first_use.column);
            sg.input = true;
            d_.inputs.push_back(static_cast<int>(i));
        }
        if (d_.inputs.empty())
            throw input_error("no inputs: every signal of the graph has an incoming branch (name "
                              "the inputs with --inputs)");
        for (const auto& l : outputs_) {
            int i = d_.find(l.name);
            if (i < 0)
                throw input_error("--outputs: " + l.name + " is not a signal of the graph",
                                  l.column);
            if (d_.signals[i].input)
                throw input_error("--outputs: " + l.name + " is an input (a source of the graph)",
                                  l.column);
        }
        set_outputs();
    }
};

} // namespace

diagram parse_diagram(const std::string& text, core::context& ctx, const diagram_options& opt) {
    builder b(text, ctx, opt);
    return b.run();
}

} // namespace sdomain::blocks
