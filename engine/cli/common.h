// Helpers shared by the sub-commands: reading expression arguments into a context with
// the user's assumptions, and writing the rendered result.
#pragma once

#include "cli/command.h"
#include "core/context.h"
#include "core/parser.h"
#include "core/verification.h"
#include "response/signals.h"

#include <string>
#include <utility>
#include <vector>

namespace sdomain::cli {

/// Parse argument `text` (with `what` naming it in errors other than the main argument).
/// Notes from the parser (decimals read as rationals) are appended to `notes`.
/// With `cancellations`, the pole-zero cancellations met while building the expression are
/// appended to it (a transfer function built from parts: hidden modes); when some were not
/// checked (size budget), a note says so.
GiNaC::ex parse_argument(const std::string& text, core::context& ctx,
                         const core::parse_options& opt, std::vector<std::string>* notes = nullptr,
                         const std::string& what = {},
                         std::vector<core::cancellation>* cancellations = nullptr);

/// Add the --assume conditions to the context (after the expressions were read, so the
/// parameters keep the order of the expression).
void apply_assumptions(const invocation& inv, core::context& ctx);

/// The --input SIGNAL of a response (step, ramp, A*t^2, ...), its errors naming the option.
response::input_signal read_input_option(const std::string& text, core::context& ctx);

/// Parse options for a transfer function G(s): rational in s, delays allowed.
core::parse_options transfer_function_options();

/// 'epsilon' names the Routh array's epsilon: a parameter called so is an input error.
void reserve_routh_epsilon(core::parse_options& opt);

/// Write a rendered result and return the exit status: 0, or 1 when --verify found the
/// answer wrong (then the error line says so: it is a bug).
int emit(const invocation& inv, const std::string& text, const core::verification& check = {});

} // namespace sdomain::cli

namespace sdomain::cli {

/// Replace each named parameter by its value (a constant's text) in every expression; `what`
/// names the source in errors (a name that does not occur, s, a value that is no constant).
void substitute_values(core::context& ctx,
                       const std::vector<std::pair<std::string, std::string>>& values,
                       std::vector<GiNaC::ex*> es, const std::string& what);

/// The values of --subs NAME=VALUE (repeatable) substituted into the systems `es` (each
/// name must occur in one of them; the value is a constant expression).
void apply_subs(const invocation& inv, core::context& ctx, std::vector<GiNaC::ex*> es);

/// The loop of a frequency-domain command: G (the argument) and H (--H, default 1), with
/// --subs and the assumptions applied. `sampled` names the command that has the sampled
/// data, for the refusal of --format csv.
void read_open_loop(invocation& inv, core::context& ctx, GiNaC::ex& g, GiNaC::ex& h,
                    std::vector<std::string>& notes, const std::string& sampled);

} // namespace sdomain::cli
