// The frequency-domain results as text, Markdown, LaTeX and JSON: freq, margins, nyquist.
#pragma once

#include "frequency/freq.h"
#include "frequency/margins.h"
#include "frequency/nyquist.h"
#include "render/options.h"

#include <string>

namespace sdomain::render {

std::string render_freq(const frequency::freq_result& r, const options& opt);
std::string render_margins(const frequency::margins_result& r, const options& opt);
std::string render_nyquist(const frequency::nyquist_result& r, const options& opt);

} // namespace sdomain::render
