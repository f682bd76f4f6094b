// How a result is to be written.
#pragma once

#include <string>

namespace sdomain::render {

enum class format { text, json, latex, markdown, csv };

struct options {
    format fmt = format::text;
    bool steps = false;  ///< include the derivation (the course's method)
    bool proof = false;  ///< --steps=proof: also the engine's certificates (step::proof)
    bool standalone = false; ///< --standalone: LaTeX as a whole document
    bool verify = false; ///< show the outcome of the --verify self-check
};

/// Write JSON on one line (batch output) instead of indented.
void set_compact_json(bool on);

/// "text" -> format::text ...; throws sdomain::input_error for an unknown name.
format parse_format(const std::string& name);

} // namespace sdomain::render
