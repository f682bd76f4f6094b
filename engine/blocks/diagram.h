// A block diagram as the engine sees it: signals (the arrows of the diagram) and branches
// `from -> to : gain` (a block G between two signals, or a +/-1 into a summing point).
// Signal equations and signal-flow graphs both read into this one form: the equation of
// a signal X is the sum of the branches into X, X = sum gain * from (a linear form).
#pragma once

#include "core/cancellation.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::blocks {

/// Where something was written: 1-based line and column of the user's input (0: nowhere).
struct source_pos {
    int line = 0;
    int column = 0;
};

struct signal {
    std::string name;
    GiNaC::symbol sym;    ///< stands for the signal in displayed equations (never in a tf)
    bool defined = false; ///< has an equation (equations) or incoming branches (graph)
    bool input = false, output = false;
    source_pos defined_at; ///< the left side of its equation (equations input)
    source_pos first_use;  ///< first place it is used on a right side / in a branch
};

/// One branch of the signal-flow graph: `from -> to : gain`.
struct branch {
    int from = 0, to = 0;
    GiNaC::ex gain;
    source_pos pos;
};

/// One term of a linear form: coeff * signal.
struct term {
    int signal = 0;
    GiNaC::ex coeff;
};
/// sum coeff * signal, terms in the order they were written (no signal twice).
using linear_form = std::vector<term>;

struct diagram {
    std::vector<signal> signals;      ///< in the order of first appearance
    std::vector<branch> branches;     ///< in the order written
    std::vector<int> inputs, outputs; ///< signal indices, in the order given / defined
    std::vector<int> order;           ///< defined signals in the order of their equations
    bool from_graph = false;          ///< given as `A -> B : gain` lines
    std::vector<std::string> notes;
    /// Pole-zero cancellations inside the gains as written ((s+1)/s*s/(s+2)): modes of the
    /// blocks that no transfer function shows.
    std::vector<core::cancellation> cancellations;

    int find(const std::string& name) const; ///< -1 when there is no such signal
    /// The equation of signal i: the branches into i merged per source, in order.
    linear_form equation(int i) const;
    /// Branch indices into / out of signal i.
    std::vector<int> into(int i) const;
    std::vector<int> out_of(int i) const;
};

/// Add coeff*signal: a second term of the same signal adds to the first (unsimplified);
/// a coefficient that is literally 0 is not added.
void add_term(linear_form& f, int signal, const GiNaC::ex& coeff);
/// f with every coefficient normal()ed and zero terms dropped.
linear_form normalized(const linear_form& f);
/// sum coeff * symbol (for displays and checks).
GiNaC::ex to_expr(const linear_form& f, const diagram& d);

} // namespace sdomain::blocks
