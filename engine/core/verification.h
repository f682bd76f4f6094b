// The outcome of a self-check (--verify), carried by every result.
#pragma once

#include <string>

namespace sdomain::core {

struct verification {
    bool done = false;      ///< a check was run
    bool passed = true;
    double max_error = 0;   ///< the largest relative discrepancy seen
    std::string what;       ///< what was checked
};

} // namespace sdomain::core
