// The design results as text, Markdown, LaTeX and JSON.
#pragma once

#include "design/admissible.h"
#include "design/zeta_ray.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_gain_for_zeta(const design::zeta_result& r, const options& opt);
std::string render_gain_for_pole(const design::pole_result& r, const options& opt);
std::string render_admissible(const design::admissible_result& r, const options& opt);

} // namespace sdomain::render
