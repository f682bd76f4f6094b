// Block-diagram reduction by the rules of block-diagram algebra (rules/block_algebra.txt):
// keep the inputs and one output, and apply the first rule that matches (in the file's
// order, on the signals in the diagram's order) until no other signal is left. Each
// application is a derivation step in the course's words. The gains left on the branches
// input -> output are the transfer functions (tested against the exact solve).
#pragma once

#include "blocks/diagram.h"
#include "blocks/rules.h"
#include "core/derivation.h"

#include <vector>

namespace sdomain::blocks {

struct reduction_result {
    int output = 0;
    std::vector<term> gains; ///< input -> simplified gain into the output (inputs in order)
    bool complete = false;   ///< only input -> output branches were left
    int applications = 0;    ///< rules applied
    std::vector<std::string> rules_used; ///< rule ids, in order of application
};

/// Reduce `d` to `output`; with `steps`, write each rule application into it.
reduction_result reduce_to(const diagram& d, int output, const rule_set& rules,
                           core::derivation* steps = nullptr);

} // namespace sdomain::blocks
