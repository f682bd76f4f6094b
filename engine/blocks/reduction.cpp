#include "blocks/reduction.h"

#include "blocks/show.h"
#include "core/refusals.h"
#include "core/errors.h"
#include "core/print.h"
#include "core/prose.h"

#include <algorithm>
#include <functional>
#include <set>
#include <stdexcept>

namespace sdomain::blocks {

using GiNaC::ex;

namespace {

struct edge {
    int from, to;
    ex gain;
    bool alive = true;
};

struct binding {
    std::map<std::string, int> node;
    std::map<std::string, ex> gain;
    std::vector<int> used; ///< edges matched
};

class reducer {
public:
    reducer(const diagram& d, int output, const rule_set& rules, core::derivation* steps)
        : d_(d), output_(output), rules_(rules), steps_(steps),
          n_(static_cast<int>(d.signals.size())) {
        for (const auto& b : d.branches) edges_.push_back({b.from, b.to, b.gain, true});
        alive_node_.assign(n_, true);
        terminal_.assign(n_, false);
        for (int u : d.inputs) terminal_[u] = true;
        terminal_[output] = true;
    }

    reduction_result run() {
        reduction_result r;
        r.output = output_;
        if (steps_) {
            std::string others;
            for (int i = 0; i < n_; ++i)
                if (!terminal_[i]) others += (others.empty() ? "" : ", ") + sig(i);
            std::string ins;
            for (int u : d_.inputs) ins += (ins.empty() ? "" : ", ") + sig(u);
            steps_->add("Reduce the diagram to " + sig(output_),
                        "The same result by the rules of block-diagram algebra (Table 4-3): keep "
                        "the input" +
                            std::string(d_.inputs.size() > 1 ? "s " : " ") + ins +
                            " and the output " + sig(output_) +
                            (others.empty() ? "" : "; eliminate " + others) +
                            " (move branch points and summing points, combine blocks, eliminate "
                            "feedback loops).");
        }
        const int limit = 100000;
        while (r.applications < limit) {
            bool applied = false;
            for (const auto& rule : rules_.rules) {
                if (try_rule(rule)) {
                    applied = true;
                    ++r.applications;
                    r.rules_used.push_back(rule.id);
                    break;
                }
            }
            if (!applied) break;
        }
        if (r.applications >= limit)
            throw unsupported_error("the block-diagram reduction did not finish");
        r.complete = true;
        for (const auto& e : edges_) {
            if (!e.alive) continue;
            if (!(terminal_[e.from] && e.to == output_ && e.from != output_)) r.complete = false;
        }
        for (int u : d_.inputs) {
            ex g = 0;
            for (const auto& e : edges_)
                if (e.alive && e.from == u && e.to == output_) g += e.gain;
            g = GiNaC::normal(g);
            if (!g.is_zero()) r.gains.push_back({u, g});
        }
        if (steps_) {
            core::step& st =
                steps_->add(sig(output_) + " reduced",
                            r.complete ? "Only blocks from the inputs to the output are left."
                                       : "No rule of block-diagram algebra applies any more; the "
                                         "diagram is not fully reduced.");
            st.math.push_back(equation_line(d_, output_, r.gains));
        }
        return r;
    }

private:
    const diagram& d_;
    int output_;
    const rule_set& rules_;
    core::derivation* steps_;
    int n_;
    std::vector<edge> edges_;
    std::vector<bool> alive_node_, terminal_;

    int in_degree(int x) const {
        int c = 0;
        for (const auto& e : edges_) c += e.alive && e.to == x;
        return c;
    }
    int out_degree(int x) const {
        int c = 0;
        for (const auto& e : edges_) c += e.alive && e.from == x;
        return c;
    }
    // A signal's name in prose (typeset in LaTeX and Markdown).
    std::string sig(int i) const { return core::math(d_.signals[i].name, signal_latex(d_, i)); }

    bool has_loop(int x) const {
        for (const auto& e : edges_)
            if (e.alive && e.from == x && e.to == x) return true;
        return false;
    }

    static bool bind(binding& b, const std::string& var, int sig, std::vector<std::string>& added) {
        auto it = b.node.find(var);
        if (it != b.node.end()) return it->second == sig;
        b.node[var] = sig;
        added.push_back(var);
        return true;
    }

    // Every way of matching pats[i..] with unused alive edges; f returns true to stop.
    bool match(const std::vector<edge_pattern>& pats, size_t i, binding& b,
               const std::function<bool(binding&)>& f) {
        if (i == pats.size()) return f(b);
        const edge_pattern& p = pats[i];
        for (size_t k = 0; k < edges_.size(); ++k) {
            const edge& e = edges_[k];
            if (!e.alive ||
                std::find(b.used.begin(), b.used.end(), static_cast<int>(k)) != b.used.end())
                continue;
            std::vector<std::string> added;
            bool ok = bind(b, p.from, e.from, added) && bind(b, p.to, e.to, added);
            if (ok) {
                b.gain[p.gain] = e.gain;
                b.used.push_back(static_cast<int>(k));
                bool stop = match(pats, i + 1, b, f);
                b.used.pop_back();
                b.gain.erase(p.gain);
                if (stop) {
                    for (const auto& v : added) b.node.erase(v);
                    return true;
                }
            }
            for (const auto& v : added) b.node.erase(v);
        }
        return false;
    }

    bool holds(const condition& c, const binding& b) const {
        int a = b.node.at(c.a);
        auto cmp = [&](int v) {
            return c.op == '=' ? v == c.value : c.op == '>' ? v > c.value : v < c.value;
        };
        switch (c.kind) {
        case condition::internal:
            return !terminal_[a];
        case condition::in_degree:
            return cmp(in_degree(a));
        case condition::out_degree:
            return cmp(out_degree(a));
        case condition::loop:
            return has_loop(a);
        case condition::noloop:
            return !has_loop(a);
        case condition::distinct:
            return a != b.node.at(c.b);
        }
        return false;
    }

    bool try_rule(const rule& r) {
        std::vector<int> focus;
        if (r.node.empty())
            focus.push_back(-1);
        else
            for (int i = 0; i < n_; ++i)
                if (alive_node_[i]) focus.push_back(i);
        for (int x : focus) {
            binding b;
            if (x >= 0) b.node[r.node] = x;
            bool done = match(r.match, 0, b, [&](binding& m) {
                for (const auto& c : r.where)
                    if (!m.node.count(c.a) ||
                        (c.kind == condition::distinct && !m.node.count(c.b)) || !holds(c, m))
                        return false;
                return apply(r, m);
            });
            if (done) return true;
        }
        return false;
    }

    // Apply a match; false (and nothing changed) when a new gain cannot be formed, e.g.
    // G/(1 - L) for a loop gain L = 1.
    bool apply(const rule& r, const binding& m) {
        // The `each` combinations.
        std::vector<binding> combos;
        std::set<int> consumed(m.used.begin(), m.used.end());
        binding start = m;
        if (r.each.empty()) {
            combos.push_back(start);
        } else {
            match(r.each, 0, start, [&](binding& c) {
                combos.push_back(c);
                for (int k : c.used) consumed.insert(k);
                return false;
            });
            // edges of a pattern with no partner in the other patterns are consumed too
            for (size_t i = 0; i < r.each.size(); ++i) {
                std::vector<edge_pattern> one = {r.each[i]};
                binding s = m;
                match(one, 0, s, [&](binding& c) {
                    for (int k : c.used) consumed.insert(k);
                    return false;
                });
            }
        }
        std::vector<core::math_line> before;
        std::vector<int> targets;
        for (const auto& g : r.give)
            for (const auto& c : combos) {
                int t = c.node.at(g.to);
                if (std::find(targets.begin(), targets.end(), t) == targets.end())
                    targets.push_back(t);
            }
        if (steps_) {
            for (const auto& v : r.remove) before.push_back(equation_of(m.node.at(v)));
            for (int k : m.used)
                if (edges_[k].from == edges_[k].to) before.push_back(equation_of(edges_[k].to));
        }
        std::vector<edge> added;
        bool defined = core::defined_or([&] {
            for (const auto& c : combos)
                for (const auto& g : r.give) {
                    GiNaC::exmap sub;
                    for (const auto& [name, sym] : rules_.placeholders)
                        if (c.gain.count(name)) sub[sym] = c.gain.at(name);
                    ex gain = GiNaC::normal(g.gain_expr.subs(sub));
                    if (!gain.is_zero())
                        added.push_back({c.node.at(g.from), c.node.at(g.to), gain, true});
                }
            return true;
        }, [] { return false; });
        if (!defined) return false; // a division by zero: the rule does not apply here
        for (int k : consumed) edges_[k].alive = false;
        edges_.insert(edges_.end(), added.begin(), added.end());
        for (const auto& v : r.remove) {
            int x = m.node.at(v);
            for (const auto& e : edges_)
                if (e.alive && (e.from == x || e.to == x))
                    throw std::logic_error("rules/block_algebra.txt: rule " + r.id + " removes " +
                                           d_.signals[x].name + " but leaves a branch on it");
            alive_node_[x] = false;
        }
        if (!steps_) return true;
        auto signal_value = [&](int v) { return filled{d_.signals[v].name, signal_latex(d_, v)}; };
        auto gain_value = [](const ex& g) {
            ex t = tidy_sign(g);
            if (negative_inside(t))
                return filled{"-" + core::to_display(-t), "-" + core::to_latex(-t)};
            return filled{core::to_display(t), core::to_latex(t)};
        };
        std::map<std::string, filled> values;
        for (const auto& [k, v] : m.node) values[k] = signal_value(v);
        for (const auto& [k, v] : m.gain) values[k] = gain_value(v);
        if (!combos.empty()) {
            for (const auto& [k, v] : combos.front().node)
                if (!values.count(k)) values[k] = signal_value(v);
            for (const auto& [k, v] : combos.front().gain)
                if (!values.count(k)) values[k] = gain_value(v);
        }
        std::map<std::string, ex> gains = m.gain;
        if (!combos.empty())
            for (const auto& [k, v] : combos.front().gain) gains.emplace(k, v);
        auto evaluate = [&](const std::string& expr) {
            GiNaC::exmap sub;
            for (const auto& [name, sym] : rules_.placeholders)
                if (gains.count(name)) sub[sym] = gains.at(name);
            return gain_value(GiNaC::normal(rule_expression(rules_, expr).subs(sub)));
        };
        std::string title = fill_text(r.title, values, evaluate);
        core::step& st = steps_->add(
            title,
            fill_text(r.text, values, evaluate) +
                (r.course.empty() ? "" : " (" + fill_text(r.course, values, evaluate) + ")"));
        st.math = before;
        for (int t : targets) st.math.push_back(equation_of(t));
        return true;
    }

    core::math_line equation_of(int x) const {
        std::vector<shown_term> terms;
        for (const auto& e : edges_)
            if (e.alive && e.to == x) terms.push_back({e.gain, e.from, nullptr});
        return equation_line(d_, x, terms);
    }
};

} // namespace

reduction_result reduce_to(const diagram& d, int output, const rule_set& rules,
                           core::derivation* steps) {
    reducer r(d, output, rules, steps);
    return r.run();
}

} // namespace sdomain::blocks
