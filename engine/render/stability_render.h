// Writers for the `routh` and `stability` results (DESIGN.md §3 field names).
#pragma once

#include "render/options.h"
#include "stability/routh.h"

#include <string>

namespace sdomain::render {

std::string render_routh(const stability::routh_result& r, const options& opt);

} // namespace sdomain::render
