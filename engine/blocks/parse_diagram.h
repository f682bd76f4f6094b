// Reading a block diagram: signal equations (`E = R - H*Y; Y = G*E`, `;` or newlines) or
// a signal-flow graph (`A -> B : gain`, one branch per line). `#` starts a comment.
//
// Which names are signals: a name is a signal iff it has an equation or is listed in
// --inputs / --outputs; every other name is a block or a parameter (a real symbol of the
// context). Without --inputs, the inputs are the names used but never defined that stand
// as a signal in a term with no defined signal (R in `E = R - H*Y`; in `F = K*D + U` the D,
// when K multiplies a signal elsewhere). Errors say the line and the column.
#pragma once

#include "blocks/diagram.h"
#include "core/context.h"

#include <string>

namespace sdomain::blocks {

struct diagram_options {
    bool have_inputs = false, have_outputs = false;
    std::string inputs, outputs; ///< comma-separated names, as given to --inputs / --outputs
};

/// Throws input_error / parse_error (exit 2) with "line L: ..." and the column, and
/// unsupported_error for limits.
diagram parse_diagram(const std::string& text, core::context& ctx, const diagram_options& opt = {});

/// The outputs without --outputs: the signals at the end of the diagram, in equation order.
/// A signal that no equation uses (a sink) is one; a loop that feeds nothing further gives
/// the signal it is closed from, the one farthest from the inputs along the branches (Y in
/// E = R - H*Y; U = C*E; F = D + U; Y = G*F, where Y is used only by the feedback H; the
/// later-defined one on a tie). The internal signals E, U, F are not.
std::vector<int> default_outputs(const diagram& d);

/// Limits (exit 3 beyond them).
constexpr int max_signals = 200;
constexpr int max_branches = 2000;

} // namespace sdomain::blocks
