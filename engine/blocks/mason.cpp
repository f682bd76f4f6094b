#include "blocks/mason.h"

#include "blocks/show.h"
#include "blocks/solve.h"
#include "core/deadline.h"
#include "core/print.h"

namespace sdomain::blocks {

using core::math_line;
using GiNaC::ex;

namespace {

ex set_gain(const std::vector<chain>& loops, const std::vector<int>& set) {
    ex g = 1;
    for (int l : set) g *= loops[l].gain;
    return g;
}

// 1 + sum over the sets whose loops all satisfy `keep` of (-1)^k * product.
ex determinant(const mason_result& m, const std::vector<bool>& keep) {
    ex sum = 1;
    for (size_t k = 0; k < m.sets.size(); ++k) {
        int sign = k % 2 == 0 ? -1 : 1;
        for (const auto& set : m.sets[k]) {
            core::check_deadline(); // the sets of touching loops can be many
            bool ok = true;
            for (int l : set)
                if (!keep[l]) {
                    ok = false;
                    break;
                }
            if (ok) sum += sign * set_gain(m.loops, set);
        }
    }
    return sum;
}

std::string loop_name(int l, bool latex) {
    return latex ? "L_{" + std::to_string(l + 1) + "}" : "L" + std::to_string(l + 1);
}

std::string set_name(const std::vector<int>& set, bool latex) {
    std::string s;
    for (size_t k = 0; k < set.size(); ++k)
        s += (k ? (latex ? " " : "*") : "") + loop_name(set[k], latex);
    return s;
}

// 1 - (L1 + L2) + (L1*L2) - ..., over the sets whose loops all satisfy keep.
std::pair<std::string, std::string> determinant_formula(const mason_result& m,
                                                        const std::vector<bool>& keep) {
    std::string p = "1", l = "1";
    for (size_t k = 0; k < m.sets.size(); ++k) {
        std::vector<const std::vector<int>*> in;
        for (const auto& set : m.sets[k]) {
            bool ok = true;
            for (int x : set) ok = ok && keep[x];
            if (ok) in.push_back(&set);
        }
        if (in.empty()) continue;
        std::string sp, sl;
        for (size_t j = 0; j < in.size(); ++j) {
            sp += (j ? " + " : "") + set_name(*in[j], false);
            sl += (j ? " + " : "") + set_name(*in[j], true);
        }
        const char* sign = k % 2 == 0 ? " - " : " + ";
        bool paren = in.size() > 1;
        p += sign + (paren ? "(" + sp + ")" : sp);
        l += sign + (paren ? "\\left(" + sl + "\\right)" : sl);
    }
    return {p, l};
}

} // namespace

mason_result mason(const diagram& d) {
    mason_result m;
    const size_t n = d.signals.size();
    m.loops = find_loops(d, true);
    m.sets = non_touching_sets(m.loops, n);
    std::vector<bool> all(m.loops.size(), true);
    m.delta_written = determinant(m, all);
    m.delta = GiNaC::normal(m.delta_written);
    if (m.delta.is_zero()) {
        std::vector<int> on;
        for (const auto& l : m.loops)
            for (int s : l.signals) on.push_back(s);
        throw_singular(d, on);
    }
    std::vector<signal_set> loop_sets;
    for (const auto& l : m.loops) loop_sets.push_back(signals_of(l, n));
    for (int o : d.outputs)
        for (int u : d.inputs) {
            mason_pair pr;
            pr.output = o;
            pr.input = u;
            ex num = 0;
            for (auto& p : find_paths(d, u, o)) {
                mason_path mp;
                signal_set ps = signals_of(p, n);
                std::vector<bool> keep(m.loops.size(), false);
                for (size_t l = 0; l < m.loops.size(); ++l)
                    if (!ps.meets(loop_sets[l])) {
                        keep[l] = true;
                        mp.untouched.push_back(static_cast<int>(l));
                    }
                mp.cofactor = GiNaC::normal(determinant(m, keep));
                num += p.gain * mp.cofactor;
                mp.path = std::move(p);
                pr.paths.push_back(std::move(mp));
            }
            pr.numerator = GiNaC::normal(num);
            pr.tf = GiNaC::normal(pr.numerator / m.delta);
            m.pairs.push_back(std::move(pr));
        }
    return m;
}

void mason_steps(const diagram& d, const mason_result& m, core::derivation& steps) {
    {
        core::step& st = steps.add(
            "Signal-flow graph",
            d.from_graph ? "The branches as given: each is a block from one signal to another."
                         : "The graph the equations imply: one branch per term, from the signal on "
                           "the right to "
                           "the signal on the left.");
        for (const auto& b : d.branches) {
            math_line l;
            l.note(d.signals[b.from].name + " -> " + d.signals[b.to].name + " : ",
                   signal_latex(d, b.from) + " \\to " + signal_latex(d, b.to) + " :\\ ")
                << b.gain;
            st.math.push_back(l);
        }
    }
    {
        core::step& st = steps.add(
            "Loops", m.loops.empty() ? "The graph has no loops: Delta = 1."
                                     : "Each loop gain is the product of the gains around it.");
        for (size_t l = 0; l < m.loops.size(); ++l) {
            math_line line;
            line.note(loop_name(static_cast<int>(l), false), loop_name(static_cast<int>(l), true))
                    .eq()
                << m.loops[l].gain;
            std::string path = chain_text(d, m.loops[l], true);
            line.note("   (" + path + ")", "\\quad (\\text{" + path + "})");
            st.math.push_back(line);
        }
    }
    if (!m.loops.empty()) {
        bool any = m.sets.size() > 1;
        core::step& st =
            steps.add("Non-touching loops",
                      any ? "Loops that share no signal; their products enter Delta."
                          : "Every two loops share a signal: there are no non-touching loops.");
        for (size_t k = 1; k < m.sets.size(); ++k)
            for (const auto& set : m.sets[k]) {
                math_line line;
                line.note(set_name(set, false), set_name(set, true)).eq() << set_gain(m.loops, set);
                st.math.push_back(line);
            }
    }
    {
        core::step& st =
            steps.add("Determinant",
                      "Delta = 1 - (sum of all loop gains) + (sum of products of two non-touching "
                      "loops) - (three) + ...");
        std::vector<bool> all(m.loops.size(), true);
        auto f = determinant_formula(m, all);
        math_line line;
        line.note("Delta", "\\Delta").eq().note(f.first, f.second);
        if (!m.loops.empty()) line.eq() << m.delta;
        st.math.push_back(line);
    }
    for (const auto& pr : m.pairs) {
        const std::string o = d.signals[pr.output].name, u = d.signals[pr.input].name;
        core::step& st =
            steps.add("Forward paths " + u + " to " + o,
                      pr.paths.empty()
                          ? "No path leads from " + u + " to " + o + ": the transfer function is 0."
                          : "Each path gain P_k with its cofactor Delta_k, the Delta of the loops "
                            "the path does "
                            "not touch.");
        std::string sum_p, sum_l;
        for (size_t k = 0; k < pr.paths.size(); ++k) {
            const auto& mp = pr.paths[k];
            std::string ks = std::to_string(k + 1);
            math_line line;
            line.note("P" + ks, "P_{" + ks + "}").eq() << mp.path.gain;
            std::string path = chain_text(d, mp.path, false);
            line.note("   (" + path + ")", "\\quad (\\text{" + path + "})");
            st.math.push_back(line);
            std::vector<bool> keep(m.loops.size(), false);
            for (int l : mp.untouched) keep[l] = true;
            auto f = determinant_formula(m, keep);
            math_line c;
            c.note("Delta" + ks, "\\Delta_{" + ks + "}").eq();
            if (f.first != "1") c.note(f.first, f.second).eq();
            c << mp.cofactor;
            st.math.push_back(c);
            sum_p += (k ? " + " : "") + std::string("P") + ks + "*Delta" + ks;
            sum_l += (k ? " + " : "") + std::string("P_{") + ks + "} \\Delta_{" + ks + "}";
        }
        math_line t;
        t.note(o + "/" + u,
               "\\frac{" + signal_latex(d, pr.output) + "}{" + signal_latex(d, pr.input) + "}")
            .eq();
        if (!pr.paths.empty())
            t.note("(" + sum_p + ")/Delta", "\\frac{" + sum_l + "}{\\Delta}").eq();
        t << pr.tf;
        st.math.push_back(t);
    }
}

} // namespace sdomain::blocks
