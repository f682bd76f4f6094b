// Writers for the response area: `response` (also its sampled CSV), `specs`, `sserror`
// (JSON fields of DESIGN.md §3, and text / Markdown / LaTeX reports).
#pragma once

#include "render/options.h"
#include "response/specs.h"
#include "response/steady_state.h"
#include "response/time_response.h"

#include <cstddef>
#include <string>

namespace sdomain::render {

/// `samples` (optional) are written into the JSON as {t, c, e}.
std::string render_response(const response::response_result& r, const options& opt,
                            const response::sampled_response* samples = nullptr);
/// t,c,e lines (shortest round-trip decimals) with the header line.
std::string render_response_csv(const response::sampled_response& s);
/// The lines alone, appended to `out` (for writing block by block).
void append_response_csv(const response::sampled_response& s, std::string& out);
/// The most characters one number of a CSV line takes (the shortest round trip of a
/// double: sign, 17 digits, point, exponent e-308), and one line (three numbers and their
/// separators).
constexpr std::size_t csv_number_chars = 24;
constexpr std::size_t csv_row_chars = 3 * (csv_number_chars + 1);
/// The lines written at `out` (room for s.t.size() * csv_row_chars characters); returns
/// the end of what was written.
char* write_response_csv(const response::sampled_response& s, char* out);
std::string render_specs(const response::specs_result& r, const options& opt);
std::string render_sserror(const response::sserror_result& r, const options& opt);

} // namespace sdomain::render
