// Block diagrams: the course's examples, Mason's formula, the rules of block-diagram
// algebra, series/parallel/feedback inside blocks, and bad input with lines and columns.
#include "blocks/blocks.h"
#include "blocks/rules.h"
#include "blocks/show.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/prose.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace sdomain;
using namespace sdomain::blocks;
using GiNaC::ex;

namespace {

blocks_result run(core::context& ctx, const std::string& text, const std::string& inputs = "",
                  const std::string& outputs = "", bool use_mason = false, bool steps = false) {
    blocks_options o;
    o.io.have_inputs = !inputs.empty();
    o.io.inputs = inputs;
    o.io.have_outputs = !outputs.empty();
    o.io.outputs = outputs;
    o.mason = use_mason;
    o.steps = steps;
    o.verify = true;
    return analyze_blocks(text, ctx, o);
}

// An expression in the same context (block names are the same parameters).
ex P(core::context& ctx, const std::string& text) {
    core::parse_options o;
    o.where = core::domain::s_domain;
    return core::parse(text, ctx, o).value;
}

bool same(const ex& a, const ex& b) {
    return GiNaC::normal(a - b).is_zero();
}

ex tf_of(const blocks_result& r, const std::string& out, const std::string& in) {
    int o = r.d.find(out), u = r.d.find(in);
    for (const auto& t : r.sol.tfs)
        if (t.output == o && t.input == u) return t.tf;
    FAIL("no transfer function " << out << "/" << in);
    return 0;
}

ex mason_tf(const blocks_result& r, const std::string& out, const std::string& in) {
    int o = r.d.find(out), u = r.d.find(in);
    for (const auto& p : r.mason->pairs)
        if (p.output == o && p.input == u) return p.tf;
    FAIL("no Mason pair " << out << "/" << in);
    return 0;
}

std::vector<std::string> signal_names(const blocks_result& r, const std::vector<int>& v) {
    std::vector<std::string> out;
    for (int i : v) out.push_back(r.d.signals[i].name);
    return out;
}

std::string all_math(const core::derivation& d) {
    std::string s;
    for (const auto& st : d.steps) {
        s += core::prose_text(st.title) + "\n" + core::prose_text(st.text) + "\n";
        for (const auto& m : st.math) {
            for (const auto& p : m.pieces) s += p.is_expr ? core::to_text(p.expr) : p.plain;
            s += "\n";
        }
    }
    return s;
}

// The error an input raises: its message and column.
template <class E>
std::pair<std::string, int> error_of(const std::string& text, const std::string& inputs = "",
                                     const std::string& outputs = "") {
    core::context ctx;
    try {
        run(ctx, text, inputs, outputs);
    } catch (const E& e) {
        return {e.what(), e.column()};
    }
    FAIL("no error for " << text);
    return {"", 0};
}

} // namespace

TEST_CASE("blocks: the course's disturbance diagram, Y = CG/(1+HGC) R + G/(1+HGC) D") {
    core::context ctx;
    auto r = run(ctx, "E = R - H*Y; U = C*E; F = D + U; Y = G*F", "R,D", "E,U,F,Y", false, true);
    CHECK(same(tf_of(r, "Y", "R"), P(ctx, "C*G/(1+H*G*C)")));
    CHECK(same(tf_of(r, "Y", "D"), P(ctx, "G/(1+H*G*C)")));
    CHECK(same(tf_of(r, "E", "R"), P(ctx, "1/(1+H*G*C)")));
    CHECK(same(tf_of(r, "E", "D"), P(ctx, "-H*G/(1+H*G*C)")));
    CHECK(signal_names(r, r.sol.cut) == std::vector<std::string>{"E"});
    CHECK(signal_names(r, r.d.outputs) == std::vector<std::string>{"E", "U", "F", "Y"});
    REQUIRE(r.loops.size() == 1);
    CHECK(same(r.loops[0].gain, P(ctx, "-C*G*H")));
    // The elimination as the course writes it.
    std::string m = all_math(r.steps);
    CHECK(m.find("E = R - G*H*(D + U)") != std::string::npos);
    CHECK(m.find("E = R - G*H*D - C*G*H*E") != std::string::npos);
    CHECK(m.find("(1 + C*G*H)*E = R - G*H*D") != std::string::npos);
    CHECK(m.find("Y = G*D + C*G*E") != std::string::npos);
    CHECK(r.check.done);
    CHECK(r.check.passed);
    // The reduction by the rules gives the same, for every output (--verify).
    REQUIRE(r.reductions.size() == 4);
    for (const auto& red : r.reductions) {
        CHECK(red.complete);
        for (const auto& g : red.gains)
            CHECK(
                same(g.coeff, tf_of(r, r.d.signals[red.output].name, r.d.signals[g.signal].name)));
    }
}

TEST_CASE("blocks: inputs default to the signals used but never defined") {
    core::context ctx;
    auto r = run(ctx, "E = R - H*Y; U = C*E; F = D + U; Y = G*F");
    CHECK(signal_names(r, r.d.inputs) == std::vector<std::string>{"R", "D"});
    core::context c2;
    auto r2 = run(c2, "Y = G*(E + K*W)", "", "Y");
    // G multiplies nothing that is defined, so the last-written name of each term is the signal
    CHECK(signal_names(r2, r2.d.inputs) == std::vector<std::string>{"E", "W"});
    CHECK(same(tf_of(r2, "Y", "W"), P(c2, "G*K")));
    CHECK_FALSE(r2.notes.empty());
    core::context c3;
    auto r3 = run(c3, "E = R - H*Y; Y = G*E + H*D");
    // H multiplies the defined Y elsewhere: a block, so D is the input in H*D
    CHECK(signal_names(r3, r3.d.inputs) == std::vector<std::string>{"R", "D"});
    CHECK(same(tf_of(r3, "Y", "D"), P(c3, "H/(1+G*H)")));
}

TEST_CASE("blocks: the RLC circuit, a signal called I") {
    core::context ctx;
    auto r = run(ctx, "I = Ei/(L*s + R + 1/(C*s)); Eo = I/(C*s)", "Ei", "I,Eo");
    CHECK(same(tf_of(r, "Eo", "Ei"), P(ctx, "1/(L*C*s^2 + R*C*s + 1)")));
    CHECK(same(tf_of(r, "I", "Ei"), P(ctx, "C*s/(L*C*s^2 + R*C*s + 1)")));
    CHECK(r.d.find("I") >= 0);
    CHECK(r.d.inputs.size() == 1);
    // the transfer function is written with its numerator and denominator in s
    int eo = r.d.find("Eo");
    for (const auto& t : r.sol.tfs)
        if (t.output == eo) {
            CHECK(core::to_text(t.num) == "1");
            CHECK(core::to_text(t.den) == "L*C*s^2 + R*C*s + 1"); // the course's LCs^2 + RCs + 1
        }
}

TEST_CASE("blocks: numeric blocks, E(s) notation, monic closed loop") {
    core::context ctx;
    auto r = run(ctx, "E(s) = R(s) - C(s); C(s) = 10/(s*(s+2))*E(s)", "", "C");
    CHECK(same(tf_of(r, "C", "R"), P(ctx, "10/(s^2+2*s+10)")));
    const auto& t = r.sol.tfs.front();
    CHECK(core::to_text(t.den) == "s^2 + 2*s + 10");
    CHECK(core::to_text(t.num) == "10");
}

TEST_CASE("blocks: series, parallel and feedback inside blocks, positive and negative") {
    core::context ctx;
    auto r = run(
        ctx,
        "Y = feedback(G, H)*R; Z = feedback(G, H, +1)*R; W = series(G1, G2)*R + parallel(G1, G2)*Z",
        "R", "Y,Z,W");
    CHECK(same(tf_of(r, "Y", "R"), P(ctx, "G/(1+G*H)")));
    CHECK(same(tf_of(r, "Z", "R"), P(ctx, "G/(1-G*H)")));
    CHECK(same(tf_of(r, "W", "R"), P(ctx, "G1*G2 + (G1+G2)*G/(1-G*H)")));
    core::context c2;
    auto r2 = run(c2, "Y = feedback(10/(s*(s+2)), 1)*E", "E");
    CHECK(same(tf_of(r2, "Y", "E"), P(c2, "10/(s^2+2*s+10)")));
    // the same loop closed by equations: feedback() and the loop agree
    core::context c3;
    auto r3 = run(c3, "E = R + H*Y; Y = G*E; Z = feedback(G, H, 1)*R", "R");
    CHECK(same(tf_of(r3, "Y", "R"), tf_of(r3, "Z", "R")));
}

// Ogata, Modern Control Engineering, the multiple-loop example: a positive loop G1 G2 H1
// nested in two negative ones (-G2 G3 H2, -G1 G2 G3).
// C/R = G1 G2 G3 / (1 - G1 G2 H1 + G2 G3 H2 + G1 G2 G3).
TEST_CASE("blocks: one positive and two negative nested loops, as equations and as a graph") {
    const char* eqs =
        "E1 = R - C\nE2 = E1 + H1*X2\nX1 = G1*E2\nE3 = X1 - H2*C\nX2 = G2*E3\nC = G3*X2";
    const char* graph = "R -> E1 : 1\nC -> E1 : -1\nE1 -> E2 : 1\nX2 -> E2 : H1\nE2 -> X1 : G1\n"
                        "X1 -> E3\nC -> E3 : -H2\nE3 -> X2 : G2\nX2 -> C : G3";
    const char* expected = "G1*G2*G3/(1 - G1*G2*H1 + G2*G3*H2 + G1*G2*G3)";
    const char* delta = "1 - G1*G2*H1 + G2*G3*H2 + G1*G2*G3";
    for (const char* text : {eqs, graph}) {
        CAPTURE(text);
        core::context ctx;
        auto r = run(ctx, text, "R", "C", true, true);
        CHECK(same(tf_of(r, "C", "R"), P(ctx, expected)));
        REQUIRE(r.mason);
        CHECK(same(mason_tf(r, "C", "R"), P(ctx, expected)));
        CHECK(same(r.mason->delta, P(ctx, delta)));
        REQUIRE(r.mason->loops.size() == 3);
        std::vector<ex> gains;
        for (const auto& l : r.mason->loops) gains.push_back(l.gain);
        for (const char* g : {"G1*G2*H1", "-G2*G3*H2", "-G1*G2*G3"})
            CHECK(std::any_of(gains.begin(), gains.end(),
                              [&](const ex& x) { return same(x, P(ctx, g)); }));
        CHECK(r.mason->sets.size() == 1); // the loops touch pairwise: no products
        REQUIRE(r.mason->pairs.size() == 1);
        REQUIRE(r.mason->pairs[0].paths.size() == 1);
        CHECK(same(r.mason->pairs[0].paths[0].path.gain, P(ctx, "G1*G2*G3")));
        CHECK(r.mason->pairs[0].paths[0].cofactor.is_equal(1));
        REQUIRE(r.reductions.size() == 1);
        CHECK(r.reductions[0].complete);
        CHECK(same(r.reductions[0].gains.at(0).coeff, P(ctx, expected)));
        CHECK(r.check.passed);
    }
}

// Two loops that do not touch, each path missing one of them: Delta_k != 1.
TEST_CASE("blocks: Mason with non-touching loops and cofactors") {
    const char* graph = "R -> A\nA -> B : G1\nB -> A : -H1\nB -> Y : G2\nR -> C : G3\nC -> D : G4\n"
                        "D -> C : -H2\nD -> Y";
    core::context ctx;
    auto r = run(ctx, graph, "", "Y", true, true);
    REQUIRE(r.mason);
    const auto& m = *r.mason;
    REQUIRE(m.loops.size() == 2);
    REQUIRE(m.sets.size() == 2);
    CHECK(m.sets[1].size() == 1);
    CHECK(same(m.delta, P(ctx, "1 + G1*H1 + G4*H2 + G1*H1*G4*H2")));
    REQUIRE(m.pairs.size() == 1);
    REQUIRE(m.pairs[0].paths.size() == 2);
    for (const auto& p : m.pairs[0].paths) {
        if (same(p.path.gain, P(ctx, "G1*G2")))
            CHECK(same(p.cofactor, P(ctx, "1 + G4*H2")));
        else {
            CHECK(same(p.path.gain, P(ctx, "G3*G4")));
            CHECK(same(p.cofactor, P(ctx, "1 + G1*H1")));
        }
    }
    ex want = P(ctx, "G1*G2/(1+G1*H1) + G3*G4/(1+G4*H2)");
    CHECK(same(mason_tf(r, "Y", "R"), want));
    CHECK(same(tf_of(r, "Y", "R"), want));
    std::string s = all_math(r.steps);
    CHECK(s.find("L1*L2") != std::string::npos);
    CHECK(s.find("Delta = 1 - (L1 + L2) + L1*L2") != std::string::npos);
}

TEST_CASE("blocks: equations reported with --mason give the implied graph") {
    core::context ctx;
    auto r = run(ctx, "E = R - H*Y; U = C*E; F = D + U; Y = G*F", "R,D", "Y", true);
    REQUIRE(r.mason);
    CHECK(same(r.mason->delta, P(ctx, "1 + C*G*H")));
    CHECK(same(mason_tf(r, "Y", "D"), P(ctx, "G/(1+H*G*C)")));
    CHECK(same(mason_tf(r, "Y", "R"), P(ctx, "C*G/(1+H*G*C)")));
    REQUIRE(r.mason->pairs.size() == 2);
    for (const auto& p : r.mason->pairs) CHECK(p.paths.size() == 1);
}

TEST_CASE("blocks: zero diagonal pivots are solved by general elimination") {
    // x1 = x1 + x2 + r and x2 = x2 + x1 + u: each 1 - loop gain is 0, the system is not
    // singular: x2 = -r, x1 = -u.
    core::context ctx;
    auto r = run(ctx, "X1 = X1 + X2 + R; X2 = X2 + X1 + U", "R,U", "X1,X2", true);
    CHECK(same(tf_of(r, "X1", "U"), -1));
    CHECK(same(tf_of(r, "X1", "R"), 0));
    CHECK(same(tf_of(r, "X2", "R"), -1));
    CHECK(same(tf_of(r, "X2", "U"), 0));
    CHECK(same(mason_tf(r, "X1", "U"), -1));
    CHECK(same(r.mason->delta, -1));
    CHECK(r.check.passed);
}

TEST_CASE("blocks: an algebraic loop that makes the equations singular is exit 3, named") {
    auto e = error_of<unsupported_error>("X = Y + R; Y = X");
    CHECK(e.first.find("X -> Y -> X") != std::string::npos);
    CHECK(e.first.find("singular") != std::string::npos);
    auto e2 = error_of<unsupported_error>("A = B/2 + C/2 + R; B = A; C = A");
    CHECK(e2.first.find("A -> B -> A") != std::string::npos);
    CHECK(e2.first.find("A -> C -> A") != std::string::npos);
    auto e3 = error_of<unsupported_error>("R -> X\nX -> Y : 2\nY -> X : 1/2");
    CHECK(e3.first.find("X -> Y -> X") != std::string::npos);
}

TEST_CASE("blocks: bad input names the line and the column") {
    // not linear in the signals
    auto a = error_of<input_error>("E = R - H*Y\nY = G*E^2");
    CHECK(a.first.find("line 2") == 0);
    CHECK(a.first.find("not linear") != std::string::npos);
    CHECK(a.second == 7);
    auto a2 = error_of<input_error>("Y = E^2");
    CHECK(a2.first.find("not linear") != std::string::npos);
    CHECK(a2.second == 5);
    auto a3 = error_of<input_error>("E = R - Y; Y = G*E*Y", "R");
    CHECK(a3.first.find("line 1") == 0);
    CHECK(a3.second == 18);
    // a signal defined twice
    auto b = error_of<input_error>("E = R - H*Y\nY = G*E\n  Y = K*E");
    CHECK(b.first.find("line 3") == 0);
    CHECK(b.first.find("defined twice") != std::string::npos);
    CHECK(b.first.find("line 2") != std::string::npos);
    CHECK(b.second == 3);
    // an undefined output: where it is used, or its place in --outputs
    auto c = error_of<input_error>("E = R - H*Y; Y = G*E", "", "H");
    CHECK(c.first.find("line 1") == 0);
    CHECK(c.first.find("output H") != std::string::npos);
    CHECK(c.second == 9);
    auto c2 = error_of<input_error>("E = R - H*Y; Y = G*E", "", "Y,Z");
    CHECK(c2.first.find("Z") != std::string::npos);
    CHECK(c2.first.find("column 3 of --outputs") != std::string::npos);
    // a term with no signal, an input defined by an equation
    auto d = error_of<input_error>("Y = G*E + D", "E");
    CHECK(d.first.find("no signal") != std::string::npos);
    CHECK(d.second == 11);
    auto e = error_of<input_error>("R = 1*X; Y = G*R", "R");
    CHECK(e.first.find("--inputs") != std::string::npos);
    CHECK(e.second == 1);
    // parse errors keep the user's column on the line
    auto f = error_of<parse_error>("E = R - H*Y\nY = G*E/(");
    CHECK(f.first.find("line 2") == 0);
    CHECK(f.second == 10);
    auto g = error_of<input_error>("Y = G*E; Z = 3*s^^2*Y", "E");
    CHECK(g.second == 18);
    // graphs
    auto h = error_of<input_error>("A -> B : G\nB -> C : 2*B");
    CHECK(h.first.find("line 2") == 0);
    CHECK(h.second == 12);
    auto i = error_of<input_error>("A -> B : G; C = D");
    CHECK(i.second == 13);
    auto j = error_of<input_error>("Y = G*E", "E,,F");
    CHECK(j.second == 3);
    auto k = error_of<input_error>("s = G*E");
    CHECK(k.second == 1);
}

TEST_CASE("blocks: the rules of block-diagram algebra are the embedded rules/block_algebra.txt") {
    std::ifstream in(std::string(SDOMAIN_SOURCE_DIR) + "/rules/block_algebra.txt");
    REQUIRE(in);
    std::stringstream ss;
    ss << in.rdbuf();
    CHECK(ss.str() == block_algebra_text());
    const rule_set& rules = block_algebra_rules();
    std::vector<std::string> ids;
    for (const auto& r : rules.rules) ids.push_back(r.id);
    for (const char* id :
         {"parallel", "self-loop", "feedback", "cascade", "summing-point", "branch-point"})
        CHECK(std::find(ids.begin(), ids.end(), id) != ids.end());
    // malformed rule files are refused with the line
    CHECK_THROWS_WITH_AS(parse_rules("rule x\n  title T\n  match A -> B\n"),
                         doctest::Contains("line 3"), std::runtime_error);
    CHECK_THROWS_AS(parse_rules("rule x\n  title T\n  match A -> B : G\n  give A -> C : G*Q\n"),
                    std::runtime_error);
    CHECK_THROWS_AS(parse_rules("title T\n"), std::runtime_error);
}

TEST_CASE("blocks: a rule file drives the reduction") {
    // Only cascade and self-loop: enough for a single loop, not for a summing point
    // with two inputs.
    rule_set rules =
        parse_rules("rule cascade\n  title Cascade\n  node X\n  match A -> X : G1, X -> B : G2\n"
                    "  where internal(X), in(X) = 1, out(X) = 1, noloop(X)\n  remove X\n"
                    "  give A -> B : G1*G2\n  text {X}: {=G1*G2}\n"
                    "rule loop\n  title Loop\n  node X\n  match X -> X : L\n  each A -> X : G\n"
                    "  give A -> X : G/(1 - L)\n");
    core::context ctx;
    auto r = run(ctx, "E = R - H*Y; U = G1*E; Y = G2*U", "R", "Y");
    core::derivation steps;
    auto red = reduce_to(r.d, r.d.find("Y"), rules, &steps);
    CHECK_FALSE(red.complete); // E sums two signals: no rule here moves a summing point
    auto full = reduce_to(r.d, r.d.find("Y"), block_algebra_rules());
    CHECK(full.complete);
    CHECK(same(full.gains.at(0).coeff, P(ctx, "G1*G2/(1+G1*G2*H)")));
    core::context c2;
    auto r2 = run(c2, "U = G1*R; Y = G2*U; Z = Y + H*Z", "R", "Z");
    core::derivation st2;
    auto red2 = reduce_to(r2.d, r2.d.find("Z"), rules, &st2);
    CHECK(red2.complete);
    CHECK(same(red2.gains.at(0).coeff, P(c2, "G1*G2/(1-H)")));
    CHECK(std::find(red2.rules_used.begin(), red2.rules_used.end(), "loop") !=
          red2.rules_used.end());
    CHECK(all_math(st2).find("U: G1*G2") != std::string::npos);
}

TEST_CASE("blocks: numeric blocks, an RC ladder (R = C = 1)") {
    // V_k = (I_k - I_{k+1})/s, I_k = V_{k-1} - V_k: Vn/Vin = 1/(s + 1), 1/(s^2 + 3s + 1),
    // 1/(s^3 + 5s^2 + 6s + 1).
    const char* ladders[] = {
        "I1 = Vin - V1; V1 = 1/s*I1",
        "I1 = Vin - V1; V1 = 1/s*I1 - 1/s*I2; I2 = V1 - V2; V2 = 1/s*I2",
        "I1 = Vin - V1; V1 = 1/s*I1 - 1/s*I2; I2 = V1 - V2; V2 = 1/s*I2 - 1/s*I3; "
        "I3 = V2 - V3; V3 = 1/s*I3"};
    const char* outs[] = {"V1", "V2", "V3"};
    const char* want[] = {"1/(s + 1)", "1/(s^2 + 3*s + 1)", "1/(s^3 + 5*s^2 + 6*s + 1)"};
    for (int k = 0; k < 3; ++k) {
        core::context ctx;
        auto r = run(ctx, ladders[k], "", outs[k], true);
        CHECK(same(tf_of(r, outs[k], "Vin"), P(ctx, want[k])));
        CHECK(same(mason_tf(r, outs[k], "Vin"), P(ctx, want[k])));
        CHECK(core::to_text(r.sol.tfs.front().num) == "1");
        CHECK(r.check.passed);
    }
    // the input current of the two-section ladder: Vin/I1 = 1 + (1/s || (1 + 1/s))
    core::context ctx;
    auto r = run(ctx, ladders[1], "", "I1");
    CHECK(same(tf_of(r, "I1", "Vin"), P(ctx, "s*(s+2)/(s^2+3*s+1)")));
    CHECK(core::to_text(r.sol.tfs.front().den) == "s^2 + 3*s + 1");
}

TEST_CASE("blocks: without --outputs the outputs are the sinks (issue 15: not every signal)") {
    core::context ctx;
    auto r = run(ctx, "E = R - H*Y; U = C*E; F = D + U; Y = G*F", "R,D");
    CHECK(signal_names(r, r.d.outputs) == std::vector<std::string>{"Y"});
    CHECK(r.sol.tfs.size() == 2);
    core::context c2; // a true sink after the loop
    auto r2 = run(c2, "E = R - Y; Y = G*E; Z = K*Y; W = M*Y");
    CHECK(signal_names(r2, r2.d.outputs) == std::vector<std::string>{"Z", "W"});
    core::context c3; // two separate loops, each closed from its last signal
    auto r3 = run(c3, "E = R - Y; Y = G*E; E2 = Y - Z; Z = G2*E2");
    CHECK(signal_names(r3, r3.d.outputs) == std::vector<std::string>{"Z"});
    core::context c4; // the loop's output is the end of the forward path, not the last equation
    auto r4 = run(c4, "E = R - Y; Y = (s-1)/(s+2)*U; U = 1/(s-1)*E");
    CHECK(signal_names(r4, r4.d.outputs) == std::vector<std::string>{"Y"});
}

TEST_CASE("blocks: tidy_sign writes a denominator's constant term positive (issue 15: no -1 + ...)") {
    core::context ctx;
    ex G1 = P(ctx, "G1"), G2 = P(ctx, "G2"), H1 = P(ctx, "H1"), H2 = P(ctx, "H2");
    ex c = G1 * G2 * GiNaC::pow(-1 + G2 * H1 - H2, -1);
    ex t = tidy_sign(c);
    CHECK(same(t, c));
    CHECK(core::to_text(t).rfind("-G1*G2/(1 ", 0) == 0);
    // a sum of negative terms in an equation line: " - G3*(1 + H2)*B", not "+ G3*(-1 - H2)*B"
    core::context c2;
    auto r = run(c2, "E = R - C; A = E + H1*B - H2*C; B = G1*G2*A; C = G3*B", "R", "C", false, true);
    std::string m = all_math(r.steps);
    CHECK(m.find("(-1 - H2)") == std::string::npos);
    CHECK(m.find("A = R - G3*(1 + H2)*B + H1*B") != std::string::npos);
    CHECK(core::to_text(tidy_sign(G1 / (1 + G1 * H1))) == "G1/(1 + G1*H1)");
}

TEST_CASE("blocks: Mason's steps keep the Delta printed (issue 15: C/R over 1 - ..., not -1 + ...)") {
    core::context ctx;
    auto r = run(ctx, "E = R - C; A = E + H1*B; B = G1*G2*A; C = G3*B", "R", "C", true, true);
    std::string m = all_math(r.steps);
    CHECK(m.find("Delta = 1 - (L1 + L2)") != std::string::npos);
    CHECK(m.find("C/R = (P1*Delta1)/Delta = G1*G2*G3/(1 + G1*G2*G3 - G1*G2*H1)") != std::string::npos);
    CHECK(m.find("(-1 +") == std::string::npos);
    CHECK(m.find("Reduce the diagram") == std::string::npos); // Mason is the second method
}
