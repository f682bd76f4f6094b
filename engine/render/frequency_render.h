// The frequency-domain results as text, Markdown, LaTeX and JSON: freq, margins, nyquist.
#pragma once

#include "frequency/freq.h"
#include "frequency/margins.h"
#include "frequency/nyquist.h"
#include "render/json_support.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_freq(const frequency::freq_result& r, const options& opt);
std::string render_margins(const frequency::margins_result& r, const options& opt);
std::string render_nyquist(const frequency::nyquist_result& r, const options& opt);

/// An algebraic value in JSON: `key` the exact string (or the decimal), `key_value` the float,
/// `key_digits`, `key_exact`, and `key_polynomial` when there is no radical form.
void put_algebraic(json& j, const std::string& key, const frequency::algebraic_value& v);

} // namespace sdomain::render
