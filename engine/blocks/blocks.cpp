#include "blocks/blocks.h"

#include "core/context.h"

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
        try {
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
        } catch (const std::exception&) {
            // a pole of some block at this point: try another one
        }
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
        if (opt.steps) mason_steps(d, *r.mason, mason_terms);
    } else {
        r.loops = find_loops(d, false, &r.loops_complete);
        if (!r.loops_complete) r.notes.push_back("too many loops to list them all");
    }
    if ((opt.steps || opt.verify) && small) {
        for (size_t k = 0; k < d.outputs.size() && k < max_reduced_outputs; ++k)
            r.reductions.push_back(reduce_to(d, d.outputs[k], block_algebra_rules(),
                                             opt.steps ? &reduction : nullptr));
        if (opt.steps && d.outputs.size() > max_reduced_outputs)
            r.notes.push_back("the block-diagram reduction is written for the first " +
                              std::to_string(max_reduced_outputs) +
                              " outputs (--outputs chooses them)");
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
    if (opt.verify) r.check = check(r, ctx);
    return r;
}

} // namespace sdomain::blocks
