// `design zn`: the Ziegler–Nichols result as text, Markdown, LaTeX and JSON.
#pragma once

#include "design/ziegler_nichols.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_ziegler_nichols(const design::zn_result& r, const options& opt);

} // namespace sdomain::render
