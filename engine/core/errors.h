// Errors of the engine. Each maps to one exit status of the CLI:
//   parse_error / input_error -> 2 (bad input), unsupported_error -> 3 (valid but beyond
//   what is supported or over a limit). Anything else escaping is a bug (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace sdomain {

/// Bad input. `column()` is the 1-based column in the input text where it went wrong,
/// 0 when the problem has no single position (then the message says which input).
class input_error : public std::invalid_argument {
public:
    explicit input_error(const std::string& message, int column = 0)
        : std::invalid_argument(message), column_(column) {}
    int column() const noexcept { return column_; }

private:
    int column_;
};

/// Malformed expression text (tokens, brackets, unknown names): always has a column.
class parse_error : public input_error {
public:
    parse_error(const std::string& message, int column) : input_error(message, column) {}
};

/// Well-formed input that the engine does not handle, or a limit that was hit.
class unsupported_error : public std::runtime_error {
public:
    explicit unsupported_error(const std::string& message, int column = 0)
        : std::runtime_error(message), column_(column) {}
    int column() const noexcept { return column_; }

private:
    int column_;
};

/// The message as the CLI prints it: "what (column N)".
std::string describe(const input_error& e);
std::string describe(const unsupported_error& e);

} // namespace sdomain
