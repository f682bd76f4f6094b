// The documented limits of the engine. Input beyond them is refused with exit status 3
// and a message naming the limit and how to raise it (`--limit NAME=N` on every command),
// instead of running for ever or exhausting memory.
#pragma once

#include <cstddef>
#include <string>

namespace sdomain::core {

/// The process-wide limits (one engine per process: GiNaC is not thread-safe).
struct engine_limits {
    int degree = 200;                  ///< largest degree in s of any polynomial
    int exponent = 1000;               ///< largest integer exponent in the input (x^1000)
    std::size_t input_length = 100000; ///< longest input, in characters
    int nesting = 200;                 ///< deepest bracket nesting
    long number_bits = 1000000;        ///< largest exact number computed from the input
    int parameters = 64;               ///< most distinct parameters in one problem
};

/// The limits in force (the CLI sets them from --limit for one command and restores them).
engine_limits& limits();

/// Sets one limit by name (degree, exponent, input, nesting, number_bits, parameters);
/// throws input_error for an unknown name or a value that is not a positive integer.
void set_limit(const std::string& assignment);

/// Throws unsupported_error when degree d (in the variable named `var`) is over the limit.
void check_degree_limit(long d, const std::string& var = "s");

/// " (raise it with --limit NAME=N)" for the messages that refuse an input.
std::string raise_hint(const char* name);

} // namespace sdomain::core
