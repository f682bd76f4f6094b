// Writers for the `locus` result: JSON (DESIGN.md §3 field names), CSV (the traced
// branches) and the text/Markdown/LaTeX report. They only lay out what
// engine/locus computed.
#pragma once

#include "locus/locus.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_locus(const locus::root_locus& r, const options& opt);

} // namespace sdomain::render
