// The expression syntax of DESIGN.md §3: + - * / with ^ or ** for powers, numbers
// (decimals become exact rationals), identifiers (s, t, I, pi and parameters), and the
// functions exp sin cos tan sinh cosh tanh sqrt acos asin atan log abs Heaviside
// DiracDelta(x[, n]) plus feedback/series/parallel on transfer functions.
//
// Errors carry the 1-based column where the input went wrong.
#pragma once

#include "core/cancellation.h"
#include "core/context.h"
#include "core/limits.h"

#include <functional>
#include <string>
#include <vector>

namespace sdomain::core {

/// Which of the variables may occur.
enum class domain {
    any,       ///< both s and t (and no checks)
    s_domain,  ///< s allowed, t is an error
    t_domain,  ///< t allowed, s is an error
    constants  ///< neither (parameters and numbers only)
};

struct parse_options {
    domain where = domain::any;
    /// The result must be a rational function of s: powers of s-dependent bases need
    /// integer exponents, and s may appear in no function (but see allow_delay).
    bool rational_in_s = false;
    /// With rational_in_s: the parameters must enter rationally too (no sqrt(K), K^a,
    /// exp(-a)), for algorithms that take degrees and gcds in them (Routh, ilaplace).
    bool rational_parameters = false;
    /// With rational_in_s: allow exp(c*s) factors (dead time); the caller checks c.
    bool allow_delay = false;
    /// feedback(G, H[, sign]), series(G1, ...), parallel(G1, ...).
    bool allow_tf_ops = true;
    /// Column of the first character of `text` in the user's input (for substrings).
    int column_offset = 0;
    /// Called for a name followed by primes (x'' -> count 2), e.g. for ODEs; without it
    /// primes are an error.
    std::function<GiNaC::ex(const std::string& name, int primes, int column)> on_primes;
    /// Called for a call to a function the parser does not know (e.g. x(t), diff(...));
    /// return true and set the result to accept it. Without it an unknown function is an
    /// error.
    std::function<bool(const std::string& name, const std::vector<GiNaC::ex>& args,
                       int column, GiNaC::ex& result)>
        on_function;
    /// Called for every identifier that is not s, t, I or pi before it becomes a
    /// parameter; return true and set the result to substitute something else.
    std::function<bool(const std::string& name, int column, GiNaC::ex& result)> on_name;
    /// Ask on_name about I and pi too (before they become the constants), e.g. for a
    /// block-diagram signal called I (a current).
    bool on_name_sees_constants = false;
    /// Record the pole-zero cancellations of products, quotients, feedback(...) and
    /// parallel(...) in `parsed::cancellations` (transfer functions built from parts).
    bool track_cancellations = false;
};

/// At most this many operations (with s on both sides) are checked for cancellations, and
/// only on operands of at most max_cancellation_operand nodes: a size budget, the same on
/// every machine. Past it `parsed::cancellations_complete` is false.
constexpr int max_cancellation_checks = 64;
constexpr long max_cancellation_operand = 4000;

/// The highest tower of powers with symbolic exponents the parser reads (a^(b^c) is 2):
/// GiNaC's normal() is exponential in it (exit 3 beyond).
constexpr int max_exponent_tower = 6;

struct parsed {
    GiNaC::ex value;
    std::vector<std::string> notes; ///< e.g. "0.6 read as 3/5"
    std::vector<cancellation> cancellations; ///< with track_cancellations
    bool cancellations_complete = true;      ///< every operation was checked
};

/// Parse `text`. Throws parse_error (syntax), input_error (meaning: division by zero,
/// a variable where it makes no sense, not rational in s) or unsupported_error (limits).
parsed parse(const std::string& text, context& ctx, const parse_options& options = {});

} // namespace sdomain::core
