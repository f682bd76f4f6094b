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

/// A factor with a non-real coefficient (s - I): no Routh array holds it, but its modes
/// are decided from their exact roots (classify_hidden_modes) and counted beside one.
bool has_complex_coefficients(const core::hidden_mode& m, const GiNaC::ex& s);

} // namespace sdomain::stability
