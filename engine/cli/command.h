// The sub-command registry of the CLI. Each cmd_*.cpp registers one command (its name,
// options and help) and stays thin: parse the arguments, call the engine, render.
#pragma once

#include "render/options.h"

#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace sdomain::cli {

struct option_spec {
    std::string name;     ///< without the dashes: "H", "shift", "ic"
    std::string metavar;  ///< empty for a flag
    std::string help;
    bool repeatable = false;
};

struct invocation;

/// Seconds a command may run before it is stopped with exit status 3 (--timeout).
constexpr double default_timeout = 60;

struct command_spec {
    std::string name;
    std::string summary;   ///< one line for `sdomain --help`
    std::string usage;     ///< e.g. "tf EXPR"
    std::string details;   ///< the rest of `sdomain CMD --help`
    std::vector<option_spec> options;
    int min_args = 1, max_args = 1;
    std::function<int(invocation&)> run;
    /// The command applies --timeout itself (batch: per line) instead of to its whole run.
    bool own_timeout = false;
    /// Positional arguments are file names ("-" is stdin), opened by the command itself.
    bool reads_files = false;
};

/// What the command line asked for.
struct invocation {
    const command_spec* command = nullptr;
    std::vector<std::string> args;                           ///< positional ("-" = stdin, already read)
    std::map<std::string, std::vector<std::string>> values;  ///< command options
    render::options out;
    std::vector<std::string> assumptions;
    bool verify = false;
    double timeout = default_timeout; ///< seconds; 0 = none
    std::ostream* os = nullptr;

    bool has(const std::string& opt) const { return values.count(opt) > 0; }
    std::string value(const std::string& opt, const std::string& fallback = {}) const;
    const std::vector<std::string>& all(const std::string& opt) const;
};

/// The CLI executable's hard time limit, on top of the cooperative deadline that every
/// caller has (core::deadline_scope, an exception): once enabled, arm_timeout starts
/// (seconds > 0) or stops (0) a timer that, `hard_limit_grace` seconds after the deadline,
/// writes one error line and ends the process with status 3. In-process callers (Python,
/// the fuzzers) never enable it: a deadline there raises in the caller.
void enable_hard_time_limit();
void arm_timeout(double seconds);
constexpr double hard_limit_grace = 2;

/// Register a command (called from a static initialiser in each cmd_*.cpp).
bool register_command(command_spec spec);
const std::map<std::string, command_spec>& commands();

/// Run `sdomain ARGV...` (argv without the program name); returns the exit status and
/// writes the error line to `err` on failure.
int run(const std::vector<std::string>& argv, std::ostream& out, std::ostream& err);

} // namespace sdomain::cli
