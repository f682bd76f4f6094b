// Assumptions as the user writes them: "K>0", "0<zeta<1", "wn>=0", "a!=b", "K1 > K2".
#pragma once

#include <string>

namespace sdomain::core {

class context;

/// Parse one assumption (a chain of comparisons) and record it in the context.
/// Throws parse_error / input_error with the column, input_error for contradictions.
void add_assumption(context& ctx, const std::string& text);

} // namespace sdomain::core
