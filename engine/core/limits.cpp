#include "core/limits.h"

#include "core/errors.h"

#include <cerrno>
#include <cstdlib>

namespace sdomain::core {

engine_limits& limits() {
    static engine_limits l;
    return l;
}

void set_limit(const std::string& assignment) {
    auto eq = assignment.find('=');
    std::string name = assignment.substr(0, eq);
    if (eq == std::string::npos)
        throw input_error("--limit needs NAME=N (degree, exponent, input, nesting, number_bits, "
                          "parameters), not '" +
                          assignment + "'");
    std::string v = assignment.substr(eq + 1);
    errno = 0;
    char* end = nullptr;
    long long n = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || errno != 0 || n < 1 || n > 1000000000LL)
        throw input_error("--limit " + name + ": a whole number from 1 to 10^9, not '" + v + "'");
    engine_limits& l = limits();
    if (name == "degree")
        l.degree = static_cast<int>(n);
    else if (name == "exponent")
        l.exponent = static_cast<int>(n);
    else if (name == "input")
        l.input_length = static_cast<std::size_t>(n);
    else if (name == "nesting")
        l.nesting = static_cast<int>(n);
    else if (name == "number_bits")
        l.number_bits = static_cast<long>(n);
    else if (name == "parameters")
        l.parameters = static_cast<int>(n);
    else
        throw input_error("--limit: unknown limit '" + name +
                          "' (degree, exponent, input, nesting, number_bits, parameters)");
}

void check_degree_limit(long d, const std::string& var) {
    if (d > limits().degree)
        throw unsupported_error("degree " + std::to_string(d) + " in " + var + " is over the limit of " +
                                std::to_string(limits().degree) + raise_hint("degree"));
}

std::string raise_hint(const char* name) {
    return std::string(" (raise it with --limit ") + name + "=N)";
}

} // namespace sdomain::core
