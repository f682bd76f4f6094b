// Lead and lag compensator designs as text, Markdown, LaTeX and JSON.
#pragma once

#include "design/compensator.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_lead(const design::lead_result& r, const options& opt);
std::string render_lag(const design::lag_result& r, const options& opt);

} // namespace sdomain::render
