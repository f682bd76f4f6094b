// Writer for `bode` (JSON fields of DESIGN.md §3, and text / Markdown / LaTeX reports).
#pragma once

#include "frequency/bode.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_bode(const frequency::bode_result& r, const options& opt);

} // namespace sdomain::render
