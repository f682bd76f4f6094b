// Writers for the Laplace results: `laplace`, `ilaplace`, `parfrac`, `ode` (JSON fields of
// DESIGN.md §3, and text / Markdown / LaTeX reports).
#pragma once

#include "laplace/forward.h"
#include "laplace/inverse.h"
#include "laplace/ode.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_laplace(const laplace::forward_result& r, const options& opt);
std::string render_ilaplace(const laplace::inverse_result& r, const options& opt);
std::string render_parfrac(const laplace::inverse_result& r, const options& opt);
std::string render_ode(const laplace::ode_result& r, const std::string& equation,
                       const options& opt);

} // namespace sdomain::render
