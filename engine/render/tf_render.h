// Writers for the foundation's results: `tf` and `roots`.
#pragma once

#include "core/roots.h"
#include "core/transfer_function.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_tf(const core::tf_result& r, const options& opt);
std::string render_roots(const core::roots_result& r, const options& opt);

} // namespace sdomain::render
