// Writer for the `blocks` command: JSON with the binding fields of DESIGN.md §3
// (transfer_functions, loops, forward_paths, delta) and a report for text/Markdown/LaTeX.
#pragma once

#include "blocks/blocks.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_blocks(const blocks::blocks_result& r, const options& opt);

} // namespace sdomain::render
