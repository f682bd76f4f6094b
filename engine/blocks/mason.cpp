#include "blocks/mason.h"

#include "blocks/show.h"
#include "blocks/solve.h"
#include "core/deadline.h"
#include "core/print.h"
#include "core/prose.h"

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

namespace {

std::string sig(const diagram& d, int i) {
    return core::math(d.signals[i].name, signal_latex(d, i));
}

// A line's text form, to tell two spellings of one fraction apart.
std::string to_plain_text(const math_line& m) {
    std::string out;
    for (const auto& p : m.pieces) out += p.is_expr ? core::to_display(p.expr) : p.plain;
    return out;
}

const std::string delta_word = core::math("Delta", "\\Delta");

// sum over the sets of k loops (kept) of the product of their gains, as written.
ex set_sum(const mason_result& m, size_t k, const std::vector<bool>& keep) {
    ex sum = 0;
    for (const auto& set : m.sets[k]) {
        bool ok = true;
        for (int l : set) ok = ok && keep[l];
        if (ok) sum += set_gain(m.loops, set);
    }
    return sum;
}

// 1 - (L1 + L2) + L1*L2 with the loop gains put in: 1 - (-G1*G2*G3 + G1*G2*H1 - G2*G3*H2).
math_line& gains_formula(math_line& line, const mason_result& m, const std::vector<bool>& keep) {
    line.note("1", "1");
    for (size_t k = 0; k < m.sets.size(); ++k) {
        ex sum = set_sum(m, k, keep);
        if (sum.is_zero()) continue;
        line.note(k % 2 == 0 ? " - " : " + ", k % 2 == 0 ? " - " : " + ");
        bool wrap = GiNaC::is_a<GiNaC::add>(sum) || prints_negative(sum);
        if (wrap) line.note("(", "\\left(");
        line << sum;
        if (wrap) line.note(")", "\\right)");
    }
    return line;
}

// " = 1 - (loop gains put in) = value", the middle left out when it reads as the value.
void with_gains(math_line& line, const mason_result& m, const std::vector<bool>& keep,
                const ex& value) {
    math_line g;
    gains_formula(g, m, keep);
    if (to_plain_text(g) != core::to_display(value)) {
        line.eq();
        line.pieces.insert(line.pieces.end(), g.pieces.begin(), g.pieces.end());
    }
    line.eq() << value;
}

void graph_step(const diagram& d, core::derivation& steps) {
    core::step& st = steps.add(
        "Signal-flow graph",
        d.from_graph ? "The branches as given: each is a block from one signal to another."
                     : "The graph the equations imply: one branch per term, from the signal on "
                       "the right to the signal on the left.");
    for (const auto& b : d.branches) {
        math_line l;
        l.note(d.signals[b.from].name + " -> " + d.signals[b.to].name + " : ",
               signal_latex(d, b.from) + " \\to " + signal_latex(d, b.to) + " :\\ ")
            << b.gain;
        st.math.push_back(l);
    }
}

void loop_steps(const diagram& d, const mason_result& m, core::derivation& steps) {
    core::step& st = steps.add(
        "Loops", m.loops.empty()
                     ? "The graph has no loops: " + core::math("Delta = 1", "\\Delta = 1") + "."
                     : "Each loop gain " + core::math("L_i", "L_i") +
                           " is the product of the gains around the loop.");
    for (size_t l = 0; l < m.loops.size(); ++l) {
        math_line line;
        line.note(loop_name(static_cast<int>(l), false), loop_name(static_cast<int>(l), true)).eq()
            << m.loops[l].gain;
        std::string path = chain_text(d, m.loops[l], true), path_latex;
        for (size_t k = 0; k <= m.loops[l].signals.size(); ++k)
            path_latex += (k ? " \\to " : "") +
                          signal_latex(d, m.loops[l].signals[k % m.loops[l].signals.size()]);
        line.note("   (" + path + ")", "\\quad (" + path_latex + ")");
        st.math.push_back(line);
    }
    if (m.loops.empty()) return;
    bool any = m.sets.size() > 1;
    core::step& nt = steps.add(
        "Non-touching loops",
        any ? "Loops that share no signal; the products of their gains enter " + delta_word + "."
            : "Every two loops share a signal: there are no non-touching loops.");
    for (size_t k = 1; k < m.sets.size(); ++k)
        for (const auto& set : m.sets[k]) {
            math_line line;
            line.note(set_name(set, false), set_name(set, true)).eq() << set_gain(m.loops, set);
            nt.math.push_back(line);
        }
}

void determinant_step(const mason_result& m, core::derivation& steps) {
    core::step& st = steps.add(
        "The determinant " + delta_word,
        "Mason's determinant (the products over loops that touch nowhere): " +
            core::math("Delta = 1 - (sum of the loop gains) + (sum of the products of two "
                       "non-touching loops) - (three) + ...",
                       "\\Delta = 1 - \\sum L_i + \\sum L_i L_j - \\sum L_i L_j L_k + \\dots"));
    std::vector<bool> all(m.loops.size(), true);
    auto f = determinant_formula(m, all);
    math_line line;
    line.note("Delta", "\\Delta").eq().note(f.first, f.second);
    if (!m.loops.empty()) with_gains(line, m, all, tidy_sign(m.delta));
    st.math.push_back(line);
}

void pair_step(const diagram& d, const mason_result& m, const mason_pair& pr,
               const solution& sol, core::derivation& steps) {
    const std::string o = sig(d, pr.output), u = sig(d, pr.input);
    core::step& st = steps.add(
        "Forward paths from " + u + " to " + o,
        pr.paths.empty()
            ? "No path leads from " + u + " to " + o + ": the transfer function is 0."
            : "Each forward path gain " + core::math("P_k", "P_k") + " with its cofactor " +
                  core::math("Delta_k", "\\Delta_k") + ", the " + delta_word +
                  " of the loops that do not touch the path; then " +
                  core::math("T = (sum of P_k*Delta_k)/Delta",
                             "T = \\bigl(\\sum_k P_k \\Delta_k\\bigr)/\\Delta") +
                  ".");
    std::string sum_p, sum_l;
    ex written = 0;
    for (size_t k = 0; k < pr.paths.size(); ++k) {
        const auto& mp = pr.paths[k];
        std::string ks = std::to_string(k + 1);
        math_line line;
        line.note("P" + ks, "P_{" + ks + "}").eq() << mp.path.gain;
        std::string path = chain_text(d, mp.path, false), path_latex;
        for (size_t q = 0; q < mp.path.signals.size(); ++q)
            path_latex += (q ? " \\to " : "") + signal_latex(d, mp.path.signals[q]);
        line.note("   (" + path + ")", "\\quad (" + path_latex + ")");
        st.math.push_back(line);
        std::vector<bool> keep(m.loops.size(), false);
        for (int l : mp.untouched) keep[l] = true;
        auto f = determinant_formula(m, keep);
        math_line c;
        c.note("Delta" + ks, "\\Delta_{" + ks + "}").eq();
        if (f.first != "1")
            with_gains(c.note(f.first, f.second), m, keep, tidy_sign(mp.cofactor));
        else
            c << tidy_sign(mp.cofactor);
        st.math.push_back(c);
        sum_p += (k ? " + " : "") + std::string("P") + ks + "*Delta" + ks;
        sum_l += (k ? " + " : "") + std::string("P_{") + ks + "} \\Delta_{" + ks + "}";
        written += mp.path.gain * tidy_sign(mp.cofactor);
    }
    math_line t;
    t.note(d.signals[pr.output].name + "/" + d.signals[pr.input].name,
           "\\frac{" + signal_latex(d, pr.output) + "}{" + signal_latex(d, pr.input) + "}")
        .eq();
    const transfer* tf = nullptr;
    for (const auto& x : sol.tfs)
        if (x.output == pr.output && x.input == pr.input) tf = &x;
    if (!pr.paths.empty()) {
        t.note("(" + sum_p + ")/Delta", "\\frac{" + sum_l + "}{\\Delta}").eq();
        // the sum over the Delta printed above; then the transfer function as the headline
        // writes it, where the two differ (a common factor cancelled, blocks in s)
        ex delta = tidy_sign(m.delta);
        math_line q;
        show_fraction(q, written, delta);
        t.pieces.insert(t.pieces.end(), q.pieces.begin(), q.pieces.end());
        math_line fin;
        if (tf) show_fraction(fin, tf->num, tf->den);
        if (tf && to_plain_text(fin) != to_plain_text(q)) {
            t.eq();
            t.pieces.insert(t.pieces.end(), fin.pieces.begin(), fin.pieces.end());
        }
    } else {
        t << 0;
    }
    st.math.push_back(t);
}

} // namespace

void mason_steps(const diagram& d, const mason_result& m, const solution& sol,
                 core::derivation& steps) {
    graph_step(d, steps);
    loop_steps(d, m, steps);
    determinant_step(m, steps);
    for (const auto& pr : m.pairs) pair_step(d, m, pr, sol, steps);
}

} // namespace sdomain::blocks
