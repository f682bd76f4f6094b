// The PID stabilising set (design pid) as text, Markdown, LaTeX and JSON.
#pragma once

#include "design/pid_region.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_pid_region(const design::pid_region_result& r, const options& opt);

} // namespace sdomain::render
