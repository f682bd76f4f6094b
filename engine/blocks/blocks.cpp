#include "blocks/blocks.h"

#include "core/refusals.h"
#include "core/context.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "blocks/show.h"
#include "core/qpoly.h"
#include "stability/hidden_modes.h"
#include "stability/root_count.h"

#include <algorithm>
#include <random>

namespace sdomain::blocks {

using GiNaC::ex;

namespace {

ex coefficient_of(const linear_form& f, int signal) {
    for (const auto& t : f)
        if (t.signal == signal) return t.coeff;
    return 0;
}

// The solution substituted into every signal equation at a random rational point (s and
// every parameter), exactly; and the other methods compared with the elimination.
core::verification check(const blocks_result& r, const core::context& ctx) {
    core::verification v;
    v.done = true;
    v.what =
        "every signal's solution substituted into its equation at random rational s and parameters "
        "(exact)";
    const diagram& d = r.d;
    std::mt19937 rng(20240607);
    std::uniform_int_distribution<int> num(1, 40), den(1, 13);
    bool evaluated = false;
    for (int attempt = 0; attempt < 8 && !evaluated; ++attempt) {
        GiNaC::exmap point;
        point[ctx.s()] = GiNaC::numeric(num(rng), den(rng));
        for (const auto& p : ctx.parameters()) point[p] = GiNaC::numeric(num(rng), den(rng));
        // a pole of some block at this point: try another one
        core::defined_or([&] {
            bool ok = true;
            for (int u : d.inputs) {
                std::vector<ex> x(d.signals.size(), 0);
                for (size_t i = 0; i < d.signals.size(); ++i)
                    x[i] = coefficient_of(r.sol.of[i], u).subs(point);
                for (int i : d.order) {
                    ex rhs = 0;
                    for (const auto& b : d.branches)
                        if (b.to == i) rhs += b.gain.subs(point) * x[b.from];
                    if (!GiNaC::normal(x[i] - rhs).is_zero()) ok = false;
                }
            }
            evaluated = true;
            v.passed = ok;
            if (!ok) v.max_error = 1;
        }, [] {});
    }
    if (!evaluated) {
        v.done = false;
        v.what = "no rational point avoided the blocks' poles";
    }
    auto compare = [&](int o, int u, const ex& tf, const std::string& what) {
        for (const auto& t : r.sol.tfs)
            if (t.output == o && t.input == u && !GiNaC::normal(t.tf - tf).is_zero()) {
                v.passed = false;
                v.max_error = 1;
                v.what +=
                    "; " + what + " disagrees for " + d.signals[o].name + "/" + d.signals[u].name;
            }
    };
    if (r.mason) {
        v.what += "; Mason's gain formula against the elimination";
        for (const auto& p : r.mason->pairs) compare(p.output, p.input, p.tf, "Mason's formula");
    }
    if (!r.reductions.empty()) {
        v.what += "; the rule-based reduction against the elimination";
        for (const auto& red : r.reductions)
            if (red.complete)
                for (int u : d.inputs)
                    compare(red.output, u, coefficient_of(red.gains, u), "the reduction");
    }
    return v;
}

bool has_exp_of_s(const ex& e, const ex& s) {
    if (core::is_function(e, "exp") && e.has(s)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_exp_of_s(e.op(i), s)) return true;
    return false;
}

std::string gain_list(const std::vector<std::string>& v) {
    std::string out;
    for (size_t i = 0; i < v.size(); ++i)
        out += (i == 0 ? "" : i + 1 == v.size() ? " and " : ", ") + v[i];
    return out;
}

// Where the factor f hides in output/input: the blocks with f in a denominator and the
// blocks with f in a numerator; a closed-loop pole when no block has it.
std::string hidden_where(const diagram& d, const transfer& t, const ex& f) {
    std::vector<std::string> poles, zeros;
    for (const auto& b : d.branches) {
        ex nd = GiNaC::numer_denom(b.gain), q;
        std::string g = core::to_text(b.gain);
        if (GiNaC::divide(GiNaC::expand(nd.op(1)), f, q)) {
            if (std::find(poles.begin(), poles.end(), g) == poles.end()) poles.push_back(g);
        } else if (GiNaC::divide(GiNaC::expand(nd.op(0)), f, q)) {
            if (std::find(zeros.begin(), zeros.end(), g) == zeros.end()) zeros.push_back(g);
        }
    }
    std::string tf = d.signals[t.output].name + "/" + d.signals[t.input].name;
    if (poles.empty()) return "in " + tf + " (a closed-loop pole cancelled by a zero)";
    std::vector<std::string> all = poles;
    all.insert(all.end(), zeros.begin(), zeros.end());
    return "in " + tf + ", between the block" + (all.size() > 1 ? "s " : " ") + gain_list(all);
}

// The characteristic polynomial of the diagram and the modes each transfer function hides
// (Doyle-Francis-Tannenbaum, Feedback Control Theory, §3.2 internal stability). Each
// signal equation x_i = sum g_ij x_j is realised with the least common denominator L_i of
// its coefficients (V = 1/s*I1 - 1/s*I2 is one integrator, not two); every root of
// det(I - A) * prod L_i, times the factors cancelled inside the gains, is a mode.
void find_hidden_modes(blocks_result& r, const core::context& ctx) {
    const diagram& d = r.d;
    const ex& s = ctx.s();
    bool any_s = !d.cancellations.empty();
    for (const auto& b : d.branches) any_s = any_s || b.gain.has(s);
    if (!any_s) return; // gains free of s: no modes to hide
    for (const auto& b : d.branches)
        if (has_exp_of_s(b.gain, s)) return; // a dead time: no polynomial
    ex denominators = 1;
    int degree = 0;
    for (int i : d.order) {
        ex L = 1;
        for (const auto& t : d.equation(i)) {
            if (!t.coeff.has(s)) continue;
            ex den = GiNaC::expand(GiNaC::numer_denom(GiNaC::normal(t.coeff)).op(1));
            if (!den.is_polynomial(s)) return;
            L = GiNaC::lcm(L, den);
        }
        L = GiNaC::expand(L);
        degree += L.degree(s);
        denominators *= L;
    }
    if (degree > max_characteristic_degree) {
        r.notes.push_back("the signal equations' denominators have degree " +
                          std::to_string(degree) + " together, over " +
                          std::to_string(max_characteristic_degree) +
                          ": the characteristic polynomial is not formed and hidden modes are "
                          "not looked for");
        return;
    }
    ex nd = GiNaC::numer_denom(GiNaC::normal(r.sol.determinant * denominators));
    if (nd.op(1).has(s) || !nd.op(0).is_polynomial(s)) return;
    ex chi = GiNaC::expand(nd.op(0));
    r.characteristic = GiNaC::expand(chi * core::cancelled_product(d.cancellations));
    ex shown = core::factor_or_self(r.characteristic);
    r.characteristic_shown = GiNaC::is_a<GiNaC::add>(shown) ? collected_in_s(shown, s) : shown;
    for (auto& t : r.sol.tfs) {
        ex q;
        if (t.num.is_zero() || !GiNaC::divide(chi, GiNaC::expand(t.den), q)) continue;
        std::vector<core::cancellation> cs;
        std::vector<std::pair<ex, int>> parts;
        core::product_parts(core::factor_or_self(q), 1, parts);
        for (auto& [f0, k] : parts) {
            if (!f0.has(s) || k <= 0) continue;
            ex f = GiNaC::expand(f0);
            if (GiNaC::is_a<GiNaC::numeric>(f.lcoeff(s))) f = GiNaC::expand(f / f.lcoeff(s));
            cs.push_back({f, k, hidden_where(d, t, f), 0});
        }
        t.hidden_modes = stability::classify_hidden_modes(cs, ctx);
        std::string tf = d.signals[t.output].name + "/" + d.signals[t.input].name;
        for (const auto& m : t.hidden_modes)
            if (!m.stable || !*m.stable)
                r.notes.push_back(core::math(tf + " = " + core::to_display(t.tf),
                                             "\\frac{" + signal_latex(d, t.output) + "}{" +
                                                 signal_latex(d, t.input) + "} = " +
                                                 core::to_latex(t.tf)) +
                                  " hides a mode: " +
                                  core::hidden_mode_note(
                                      m, "a root of the diagram's characteristic polynomial, so "
                                         "the diagram is not internally stable"));
    }
    r.hidden_in_blocks = stability::classify_hidden_modes(d.cancellations, ctx);
    for (const auto& m : r.hidden_in_blocks)
        if (!m.stable || !*m.stable)
            r.notes.push_back(core::hidden_mode_note(
                m, "a mode of that block, so the diagram is not internally stable"));
    core::poly p = core::poly::from_expr(r.characteristic, s);
    if (p.is_rational() && !p.is_zero())
        r.internally_stable = stability::count_roots(core::qpoly::from_poly(p)).stable();
}

// The output the block-diagram reduction is written for: the first output at the end of
// the diagram (parse_diagram.h: default_outputs), else the first output.
int reduced_output(const diagram& d) {
    if (d.outputs.empty()) return -1;
    std::vector<int> ends = default_outputs(d);
    for (int o : d.outputs)
        if (std::find(ends.begin(), ends.end(), o) != ends.end()) return o;
    return d.outputs.front();
}

} // namespace

blocks_result analyze_blocks(const std::string& text, core::context& ctx,
                             const blocks_options& opt) {
    blocks_result r;
    r.d = parse_diagram(text, ctx, opt.io);
    const diagram& d = r.d;
    r.notes = d.notes;
    bool use_mason = opt.mason || d.from_graph;
    if (d.from_graph && !opt.mason)
        r.notes.push_back("a signal-flow graph: Mason's gain formula is applied");
    bool small = static_cast<int>(d.signals.size()) <= max_steps_signals;
    core::derivation elimination, reduction, mason_terms;
    r.sol = solve(d, ctx, opt.steps ? &elimination : nullptr);
    if (use_mason) {
        r.mason = mason(d);
        r.loops = r.mason->loops;
        if (opt.steps) mason_steps(d, *r.mason, r.sol, mason_terms);
    } else {
        r.loops = find_loops(d, false, &r.loops_complete);
        if (!r.loops_complete) r.notes.push_back("too many loops to list them all");
    }
    if ((opt.steps || opt.verify) && small) {
        // The reduction by block-diagram algebra is written once, for the main output, and
        // only when Mason's formula is not the second method shown; --verify checks it for
        // the first outputs.
        int shown = opt.steps && !use_mason ? reduced_output(d) : -1;
        if (shown >= 0)
            r.reductions.push_back(reduce_to(d, shown, block_algebra_rules(), &reduction));
        if (opt.verify)
            for (size_t k = 0; k < d.outputs.size() && k < max_reduced_outputs; ++k)
                if (d.outputs[k] != shown)
                    r.reductions.push_back(reduce_to(d, d.outputs[k], block_algebra_rules()));
    }
    if (opt.steps && !small)
        r.notes.push_back("more than " + std::to_string(max_steps_signals) +
                          " signals: the derivation shows the equations and the result only");
    auto append = [&](const core::derivation& part) {
        r.steps.steps.insert(r.steps.steps.end(), part.steps.begin(), part.steps.end());
    };
    if (d.from_graph) {
        append(mason_terms);
        append(elimination);
    } else {
        append(elimination);
        append(mason_terms);
    }
    append(reduction);
    find_hidden_modes(r, ctx);
    if (opt.verify) r.check = check(r, ctx);
    return r;
}

} // namespace sdomain::blocks
