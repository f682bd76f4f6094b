// Property test: random block diagrams (seeded; up to 8 signals; symbolic and numeric
// blocks). For each, the elimination, Mason's formula on the implied graph, the same
// diagram given as a signal-flow graph, and the reduction by the rules of block-diagram
// algebra give identical transfer functions, which also solve (I - A) x = B u exactly at a
// random rational point (GiNaC's own linear solver as the oracle).
#include "blocks/blocks.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"

#include <doctest/doctest.h>

#include <random>
#include <sstream>

using namespace sdomain;
using namespace sdomain::blocks;
using GiNaC::ex;

namespace {

const char* const symbolic_pool[] = {"G1",      "G2",      "G3",           "H1",      "H2",
                                     "K",       "-H1",     "-1",           "2",       "1/2",
                                     "-3",      "1/(s+1)", "10/(s*(s+2))", "s/(s+3)", "(s+1)/(s+2)",
                                     "K/(s+1)", "-G2",     "G1*H2",        "1"};
// Numeric blocks only (a quarter of the diagrams): the fraction-free path of the solver.
const char* const numeric_pool[] = {
    "-1",      "2",           "1/2",      "-3", "1/(s+1)",        "10/(s*(s+2))",
    "s/(s+3)", "(s+1)/(s+2)", "-2/(s+5)", "1",  "(s-1)/(s^2+s+1)"};

struct random_diagram {
    std::string text, inputs;
};

random_diagram make(std::mt19937& rng, bool numeric) {
    std::uniform_int_distribution<int> nsig(2, 8), coin(0, 1);
    std::discrete_distribution<int> nterms({0, 50, 35, 15}); // 1, 2 or 3 terms
    const char* const* block_pool = numeric ? numeric_pool : symbolic_pool;
    const int pool_size = numeric
                              ? static_cast<int>(sizeof(numeric_pool) / sizeof(numeric_pool[0]))
                              : static_cast<int>(sizeof(symbolic_pool) / sizeof(symbolic_pool[0]));
    std::uniform_int_distribution<int> pick(0, pool_size - 1);
    int n = nsig(rng);
    bool two_inputs = coin(rng) == 1;
    std::vector<std::string> sources = {"R"};
    if (two_inputs) sources.push_back("D");
    for (int i = 1; i <= n; ++i) sources.push_back("X" + std::to_string(i));
    std::uniform_int_distribution<int> src(0, static_cast<int>(sources.size()) - 1);
    std::ostringstream os;
    bool used_r = false, used_d = false;
    for (int i = 1; i <= n; ++i) {
        os << "X" << i << " = ";
        int k = nterms(rng);
        for (int t = 0; t < k; ++t) {
            std::string s = sources[src(rng)];
            used_r = used_r || s == "R";
            used_d = used_d || s == "D";
            os << (t ? " + " : "") << "(" << block_pool[pick(rng)] << ")*" << s;
        }
        if (i == 1 && !used_r) {
            os << " + R";
            used_r = true;
        }
        if (i == n && two_inputs && !used_d) os << " + (" << block_pool[pick(rng)] << ")*D";
        os << (i < n ? (coin(rng) ? "; " : "\n") : "");
    }
    return {os.str(), two_inputs ? "R,D" : "R"};
}

blocks_result analyze(core::context& ctx, const std::string& text, const std::string& inputs,
                      bool with_mason) {
    blocks_options o;
    o.io.have_inputs = true;
    o.io.inputs = inputs;
    o.mason = with_mason;
    // every signal an output, so that each one is checked
    core::context scratch;
    diagram d = parse_diagram(text, scratch, o.io);
    for (int i : d.order) o.io.outputs += (o.io.outputs.empty() ? "" : ",") + d.signals[i].name;
    o.io.have_outputs = true;
    return analyze_blocks(text, ctx, o);
}

ex tf_of(const blocks_result& r, const std::string& out, const std::string& in) {
    int o = r.d.find(out), u = r.d.find(in);
    for (const auto& t : r.sol.tfs)
        if (t.output == o && t.input == u) return t.tf;
    return GiNaC::symbol("missing");
}

// The graph text of a diagram: one branch per line.
std::string graph_text(const diagram& d) {
    std::string s;
    for (const auto& b : d.branches)
        s += d.signals[b.from].name + " -> " + d.signals[b.to].name + " : " +
             core::to_text(b.gain) + "\n";
    return s;
}

// det(I - A) and the solution of (I - A) x = B e_u at a rational point, by GiNaC.
bool oracle_agrees(const blocks_result& r, const core::context& ctx, std::mt19937& rng) {
    const diagram& d = r.d;
    const auto& ord = d.order;
    const unsigned n = static_cast<unsigned>(ord.size());
    std::uniform_int_distribution<int> num(1, 30), den(1, 7);
    for (int attempt = 0; attempt < 5; ++attempt) {
        GiNaC::exmap pt;
        pt[ctx.s()] = GiNaC::numeric(num(rng), den(rng));
        for (const auto& p : ctx.parameters()) pt[p] = GiNaC::numeric(num(rng), den(rng));
        try {
            GiNaC::matrix M(n, n), vars(n, 1);
            for (unsigned i = 0; i < n; ++i) {
                M(i, i) = 1;
                vars(i, 0) = GiNaC::symbol();
            }
            std::vector<GiNaC::matrix> rhs(d.inputs.size(), GiNaC::matrix(n, 1));
            for (const auto& b : d.branches) {
                unsigned to =
                    static_cast<unsigned>(std::find(ord.begin(), ord.end(), b.to) - ord.begin());
                ex g = b.gain.subs(pt);
                auto from = std::find(ord.begin(), ord.end(), b.from);
                if (from != ord.end())
                    M(to, static_cast<unsigned>(from - ord.begin())) -= g;
                else
                    for (size_t u = 0; u < d.inputs.size(); ++u)
                        if (d.inputs[u] == b.from) rhs[u](to, 0) += g;
            }
            if (GiNaC::normal(M.determinant()).is_zero()) continue; // singular at this point only
            for (size_t u = 0; u < d.inputs.size(); ++u) {
                GiNaC::matrix x = M.solve(vars, rhs[u]);
                for (unsigned i = 0; i < n; ++i) {
                    ex want = x(i, 0);
                    ex got = tf_of(r, d.signals[ord[i]].name, d.signals[d.inputs[u]].name).subs(pt);
                    if (!GiNaC::normal(want - got).is_zero()) return false;
                }
            }
            return true;
        } catch (const std::exception&) {
            // a block's pole at this point
        }
    }
    return true; // no usable point (every point hit a pole): nothing to contradict
}

} // namespace

TEST_CASE("blocks: 200 random diagrams, equations = Mason = graph = rules = linear algebra") {
    int solved = 0, singular = 0;
    for (unsigned seed = 1; seed <= 200; ++seed) {
        std::mt19937 rng(seed);
        random_diagram rd = make(rng, seed % 4 == 0);
        CAPTURE(seed);
        CAPTURE(rd.text);
        core::context ctx;
        blocks_result r;
        try {
            r = analyze(ctx, rd.text, rd.inputs, true);
        } catch (const unsupported_error& e) {
            // singular: then det(I - A) is identically 0
            std::string what = e.what();
            REQUIRE(what.find("singular") != std::string::npos);
            core::context c2;
            blocks_options o;
            o.io.have_inputs = true;
            o.io.inputs = rd.inputs;
            diagram d = parse_diagram(rd.text, c2, o.io);
            const unsigned n = static_cast<unsigned>(d.order.size());
            GiNaC::matrix M(n, n);
            for (unsigned i = 0; i < n; ++i) M(i, i) = 1;
            for (const auto& b : d.branches) {
                auto from = std::find(d.order.begin(), d.order.end(), b.from);
                if (from == d.order.end()) continue;
                unsigned to = static_cast<unsigned>(
                    std::find(d.order.begin(), d.order.end(), b.to) - d.order.begin());
                M(to, static_cast<unsigned>(from - d.order.begin())) -= b.gain;
            }
            CHECK(GiNaC::normal(M.determinant()).is_zero());
            ++singular;
            continue;
        }
        ++solved;
        REQUIRE(r.mason);
        // Mason on the equations' implied graph
        for (const auto& p : r.mason->pairs) {
            ex a = tf_of(r, r.d.signals[p.output].name, r.d.signals[p.input].name);
            CHECK(GiNaC::normal(a - p.tf).is_zero());
        }
        // the same diagram as a signal-flow graph
        std::string g = graph_text(r.d);
        CAPTURE(g);
        core::context cg;
        blocks_result rg = analyze(cg, g, rd.inputs, false);
        for (const auto& t : r.sol.tfs) {
            std::string o = r.d.signals[t.output].name, u = r.d.signals[t.input].name;
            if (rg.d.find(o) < 0 || rg.d.find(u) < 0) {
                CHECK(t.tf.is_zero()); // a signal with no branch at all (X = G*X - G*X) is 0
                continue;
            }
            ex other = tf_of(rg, o, u);
            // the two contexts have different symbols of the same names: compare as text
            core::context back;
            core::parse_options po;
            po.where = core::domain::s_domain;
            ex x = core::parse(core::to_text(t.tf), back, po).value;
            ex y = core::parse(core::to_text(other), back, po).value;
            CHECK(GiNaC::normal(x - y).is_zero());
        }
        // the reduction by the rules, to the last signal and to one other
        std::vector<int> to = {r.d.order.back()};
        if (r.d.order.size() > 1) to.push_back(r.d.order[seed % (r.d.order.size() - 1)]);
        for (int o : to) {
            reduction_result red = reduce_to(r.d, o, block_algebra_rules());
            if (!red.complete) continue; // a loop gain of exactly 1 the rules cannot divide by
            for (int u : r.d.inputs) {
                ex got = 0;
                for (const auto& t : red.gains)
                    if (t.signal == u) got = t.coeff;
                CHECK(GiNaC::normal(got - tf_of(r, r.d.signals[o].name, r.d.signals[u].name))
                          .is_zero());
            }
        }
        CHECK(oracle_agrees(r, ctx, rng));
    }
    MESSAGE("solved " << solved << ", singular " << singular);
    CHECK(solved >= 180);
}
