// The modes hidden by a pole-zero cancellation (core/cancellation.h), classified: the
// roots of each cancelled factor and whether they all lie in the open left half-plane
// (exactly: the root counter of root_count.h; with parameters, the Routh analysis of the
// factor under the assumptions).
#pragma once

#include "core/transfer_function.h"

#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::stability {

std::vector<core::hidden_mode> classify_hidden_modes(const std::vector<core::cancellation>& cs,
                                                     const core::context& ctx);

/// The product of the factors of the modes not known to be stable (1: none).
GiNaC::ex unstable_part(const std::vector<core::hidden_mode>& modes);

} // namespace sdomain::stability
