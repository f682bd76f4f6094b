// The symbol table of one computation, and the assumptions on its parameters.
//
// GiNaC symbols are equal by object, not by name, so every symbol of a computation comes
// from here: `s` (the Laplace variable, complex), `t` (time, real) and the parameters
// (K, zeta, wn, ...), which are real and created on first use.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sdomain::core {

/// How a side of an assumption relates to zero: `expr REL 0`.
enum class relation { lt, le, gt, ge, eq, ne };

/// One assumption, kept as `expr REL 0` (e.g. "0<zeta<1" gives zeta > 0 and zeta - 1 < 0).
struct assumption {
    GiNaC::ex expr;
    relation rel;
    std::string text; ///< the text it came from
};

/// Bounds known for one parameter, collected from the assumptions that name it alone.
struct bounds {
    std::optional<GiNaC::numeric> lower, upper;
    bool lower_open = false, upper_open = false;
    bool nonzero = false;
};

class context {
public:
    context();

    const GiNaC::symbol& s() const { return s_; }
    const GiNaC::symbol& t() const { return t_; }

    /// Names that cannot be parameters: s, t, I, pi and the function names.
    static bool is_reserved(const std::string& name);

    /// The parameter called `name`, created (real) on first use. Throws input_error for a
    /// reserved name, with `column` as the position to report.
    GiNaC::ex parameter(const std::string& name, int column = 0);
    /// The symbol of that name (s, t or a parameter), if it exists.
    std::optional<GiNaC::ex> find(const std::string& name) const;

    /// Every parameter in the order of first use.
    const std::vector<GiNaC::ex>& parameters() const { return params_; }
    /// The parameters that occur in `e`, ordered by name (K1 before K2 before K10).
    std::vector<GiNaC::ex> parameters_in(const GiNaC::ex& e) const;
    bool is_parameter(const GiNaC::ex& e) const;

    /// Record an assumption already in the form `expr REL 0`.
    void add_assumption(assumption a);
    const std::vector<assumption>& assumptions() const { return assumptions_; }
    /// Bounds of a parameter (everything unset when nothing is known).
    bounds bounds_of(const GiNaC::ex& param) const;

private:
    GiNaC::symbol s_;
    GiNaC::realsymbol t_;
    std::map<std::string, GiNaC::ex> by_name_;
    std::vector<GiNaC::ex> params_;
    std::vector<assumption> assumptions_;
    std::map<std::string, bounds> bounds_;
};

/// The first sub-expression where a parameter of ctx enters non-rationally -- a power with
/// a parameter in its exponent, a non-integer power of an expression with a parameter, a
/// function of a parameter (a^b, sqrt(a), exp(-b), abs(a)) -- or nothing. The Routh,
/// partial-fraction and condition algorithms take degrees and gcds in the parameters.
std::optional<GiNaC::ex> irrational_parameter_part(const GiNaC::ex& e, const context& ctx);

/// Order names the way people count: K1 < K2 < K10, alphabetical otherwise.
bool natural_less(const std::string& a, const std::string& b);

} // namespace sdomain::core
