// sdomain blocks EQUATIONS: a block diagram (signal equations or a signal-flow graph) ->
// every output/input transfer function, superposition, loops; --mason for Mason's formula.
#include "blocks/blocks.h"
#include "cli/common.h"
#include "core/errors.h"
#include "render/blocks_render.h"

#include <fstream>
#include <sstream>

namespace sdomain::cli {
namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw input_error("--file: cannot read " + path);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}

int run_blocks(invocation& inv) {
    std::string text;
    if (inv.has("file")) {
        if (!inv.args.empty())
            throw input_error("give the equations either as an argument or with --file, not both");
        text = read_file(inv.value("file"));
    } else {
        if (inv.args.empty())
            throw input_error(
                "blocks needs the signal equations: sdomain blocks \"E = R - H*Y; Y = G*E\" "
                "(or --file PATH, or - for stdin)");
        text = inv.args[0];
    }
    blocks::blocks_options opt;
    opt.io.have_inputs = inv.has("inputs");
    opt.io.inputs = inv.value("inputs");
    opt.io.have_outputs = inv.has("outputs");
    opt.io.outputs = inv.value("outputs");
    opt.mason = inv.has("mason");
    opt.steps = inv.out.steps;
    opt.verify = inv.verify;
    core::context ctx;
    blocks::blocks_result r = blocks::analyze_blocks(text, ctx, opt);
    apply_assumptions(inv, ctx);
    return emit(inv, render::render_blocks(r, inv.out), r.check);
}

const bool registered = register_command({
    "blocks",
    "block diagrams and signal-flow graphs: every transfer function, superposition, Mason's "
    "formula",
    "blocks EQUATIONS",
    "EQUATIONS are signal equations, one per line or separated by ';', each defining one\n"
    "signal as blocks times signals: \"E = R - H*Y; U = C*E; F = D + U; Y = G*F\".\n"
    "Blocks are names (G, G1, H2, C) or expressions in s (Y = 10/(s*(s+2))*E);\n"
    "feedback(G, H), series(...), parallel(...) work inside them. A name is a signal iff an\n"
    "equation defines it or --inputs/--outputs lists it; every other name is a block.\n"
    "Instead of equations, a signal-flow graph: one branch per line, \"A -> B : gain\"\n"
    "(Mason's gain formula is then applied). '#' starts a comment; - reads stdin.\n"
    "The diagram's characteristic polynomial (det(I - A) times the equations' denominators)\n"
    "holds every mode; a transfer function that lacks one lists it in hidden_modes, and\n"
    "internally_stable says whether every mode is stable.\n"
    "example: sdomain blocks \"E = R - H*Y; U = C*E; F = D + U; Y = G*F\" --inputs R,D --steps",
    {
        {"inputs", "R,D", "the input signals (default: the signals used but never defined)"},
        {"outputs", "Y",
         "the output signals (default: the signals at the end of the diagram: those no "
         "equation uses, and the end of the forward path of a loop that feeds nothing further)"},
        {"mason", "",
         "Mason's gain formula: loops, non-touching loops, Delta, forward paths, Delta_k"},
        {"file", "PATH", "read the equations (or the graph) from a file"},
    },
    0,
    1,
    run_blocks,
});

} // namespace
} // namespace sdomain::cli
