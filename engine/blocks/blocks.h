// The `blocks` command's computation: read a block diagram (signal equations or a
// signal-flow graph), solve it exactly for every output/input transfer function, and on
// request apply Mason's gain formula, reduce it by the rules of block-diagram algebra
// for the derivation, and check the answer.
#pragma once

#include "blocks/diagram.h"
#include "blocks/loops.h"
#include "blocks/mason.h"
#include "blocks/parse_diagram.h"
#include "blocks/reduction.h"
#include "blocks/solve.h"
#include "core/derivation.h"
#include "core/verification.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::blocks {

struct blocks_options {
    diagram_options io;  ///< --inputs / --outputs
    bool mason = false;  ///< Mason's gain formula too (always for a signal-flow graph)
    bool steps = false;  ///< write the derivation
    bool verify = false; ///< check the answer
};

struct blocks_result {
    diagram d;
    solution sol;               ///< the exact solve; sol.tfs are the transfer functions
    std::vector<chain> loops;   ///< the loops of the graph
    bool loops_complete = true; ///< false when there were too many to list
    std::optional<mason_result> mason;
    std::vector<reduction_result> reductions; ///< one per output (with steps)
    /// The diagram's characteristic polynomial: det(I - A) times the least common
    /// denominator of each signal equation times the factors cancelled inside the gains
    /// (0: not formed, e.g. a dead time or over max_characteristic_degree). Its roots are every mode of the diagram;
    /// a transfer function N/D hides the factors of characteristic / D (sol.tfs[i].hidden_modes).
    GiNaC::ex characteristic = 0;
    /// `characteristic` as printed: factored, else collected in powers of s.
    GiNaC::ex characteristic_shown = 0;
    std::optional<bool> internally_stable; ///< every root of `characteristic` in Re s < 0
    /// Cancelled inside the gains as written: hidden from every transfer function.
    std::vector<core::hidden_mode> hidden_in_blocks;
    core::derivation steps;
    core::verification check;
    std::vector<std::string> notes;
};

blocks_result analyze_blocks(const std::string& text, core::context& ctx,
                             const blocks_options& opt);

/// The characteristic polynomial is formed up to this degree in s (the product of the
/// equations' denominators); beyond, hidden modes are not looked for (and a note says so).
constexpr int max_characteristic_degree = 60;

/// Diagrams up to this many signals get the course-style derivation in full.
constexpr int max_steps_signals = 40;
/// The rule-based reduction is written (and checked) for this many outputs at most.
constexpr size_t max_reduced_outputs = 4;

} // namespace sdomain::blocks
