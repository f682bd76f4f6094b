// Writer for `hurwitz`, the fast exact stability check of a numeric coefficient list.
// Its JSON is one line built directly (batch's fast lane writes the same bytes).
#pragma once

#include "render/options.h"
#include "stability/fast_count.h"

#include <string>

namespace sdomain::render {

/// {"command":"hurwitz","degree":N,"stable":...,"roots":{...},"method":"..."} (no newline)
std::string hurwitz_json(int degree, const stability::fast_counts& r);
std::string render_hurwitz(const std::vector<std::int64_t>& coeffs, const stability::fast_counts& r,
                           const options& opt);

} // namespace sdomain::render
