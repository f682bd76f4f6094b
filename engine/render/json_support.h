// Private to engine/render: JSON building blocks (nlohmann's ordered_json keeps fields in
// the order they are written). Expression fields are written through core::to_text, with
// a `_latex` twin.
#pragma once

#include "core/derivation.h"
#include "core/transfer_function.h"
#include "core/verification.h"
#include "render/options.h"

#include <ginac/ginac.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sdomain::render {

using json = nlohmann::ordered_json;

std::string text(const GiNaC::ex& e);
/// obj[key] = text(e) and obj[key + "_latex"] = LaTeX of e.
void put_expr(json& obj, const std::string& key, const GiNaC::ex& e);
json expr_list(const std::vector<GiNaC::ex>& v);
/// A float for `*_value` fields (null when not a finite real number).
json number_value(const GiNaC::ex& e);
/// obj["steps"] (the course's steps) and, with --steps=proof, obj["proof_steps"] (the
/// engine's certificates), when steps were asked for.
void put_steps(json& obj, const core::derivation& d, const options& opt);
/// Prose strings (notes) as plain text, their inline math as written.
json prose_list(const std::vector<std::string>& v);
/// `verified` (true/false, null when nothing could be checked) and `verify_max_error`,
/// only when a check was requested.
void put_verification(json& obj, const core::verification& v, bool requested);
/// The modes hidden by pole-zero cancellations: [{factor, multiplicity, roots, where,
/// stable, stable_if}] (stable null when it depends on the parameters).
json hidden_modes_json(const std::vector<core::hidden_mode>& modes);
/// The final text: one JSON object and a newline (indented, or on one line when
/// set_compact_json(true) was called, as batch does).
std::string dump(const json& j);

} // namespace sdomain::render
