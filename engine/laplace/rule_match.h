// The matcher behind the rules: time functions in a canonical product form, the rule
// records compiled into patterns of that form, and matching with the pattern variables
// solved from linear equations.
//
// GiNaC's ex::match is syntactic (exp(-3*t) does not match exp(-a*t): the coefficient -3 is
// one number, not -1 times a wildcard), so both sides are first brought to one canonical
// form: coefficient * t^n * exp(k*t) * f(k*t + c)^m * Heaviside(t - a) * DiracDelta(t - a, n).
// Two canonical products match when their factors pair up by kind; the pairing gives linear
// equations in the pattern variables (pattern k = subject k, ...), solved with lsolve.
#pragma once

#include "core/context.h"
#include "laplace/rules.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::laplace {

struct tfactor {
    enum kind_t {
        power_of_t,
        exponential,
        function,
        heaviside,
        impulse,
        placeholder,
        integral,
        abstract ///< an abstract function f^(n)(k*t + c) (core/abstract_function.h)
    };
    kind_t kind = power_of_t;
    std::string head; ///< function: sin, cos, sinh, cosh; abstract: its letter
    GiNaC::ex k = 1;  ///< argument k*t + c (exponential: exp(k*t); heaviside, impulse: k = 1)
    GiNaC::ex c = 0;
    GiNaC::ex power = 1; ///< power_of_t: the exponent of t; function: its power
    GiNaC::ex order = 0; ///< impulse, abstract: the derivative order
    GiNaC::ex inner;     ///< integral: the integrand
};

struct tterm {
    GiNaC::ex coeff = 1;
    std::vector<tfactor> factors;
    GiNaC::ex expr(const GiNaC::ex& t) const;
};

/// The outcome of bringing one term to canonical form.
struct canon_outcome {
    enum status_t { ok, rewrite, no_rule, branch };
    status_t status = ok;
    tterm term;
    GiNaC::ex rewritten; ///< rewrite: the term as a sum to split again (sifting, u(c - t))
    GiNaC::ex offending; ///< no_rule: the factor no rule can cover
    GiNaC::ex shift;     ///< branch: the a in u(t - a) or delta(t - a) whose sign is needed
};

/// Canonical form of one product term in t (ctx.t()); signs of shifts are decided under the
/// assumptions of ctx.
canon_outcome canonicalise(const GiNaC::ex& term, const core::context& ctx);

struct compiled_condition {
    bool integer = false; ///< integer(e)
    GiNaC::ex e;          ///< e REL 0
    core::relation rel = core::relation::gt;
    std::string text;
};

struct compiled_rule {
    const rule_record* record = nullptr;
    std::vector<GiNaC::ex> vars; ///< local symbols, one per variable
    std::vector<tterm> pattern;  ///< one canonical term, or several for a sum pattern
    GiNaC::ex time;              ///< the pattern as parsed
    GiNaC::ex s_form;
    GiNaC::ex equals; ///< identities: the equal time function
    // properties
    bool has_f = false;
    GiNaC::ex f_sym;                 ///< the placeholder f(...) in the time pattern
    GiNaC::ex f_arg;                 ///< the argument of f in the time pattern
    GiNaC::ex F_sym, dF_sym, f0_sym; ///< placeholders in s_form for F(F_arg), d^n F/ds^n, f(0)
    GiNaC::ex F_arg, dF_order;
    std::vector<compiled_condition> conditions;
};

struct compiled_rules {
    std::vector<compiled_rule> pairs, properties, identities;
    const compiled_rule* property(const std::string& kind) const;
};

/// Parse the records' expressions with the symbols of ctx. Throws input_error naming the
/// record's line for an expression that does not parse.
compiled_rules compile_rules(const rule_set& rules, core::context& ctx);

/// The variable values that make `pattern` (with leftover subject factors allowed when
/// `rest` is given: they are returned there) equal to `subject`; false when no pairing of
/// the factors works. A pairing whose binding decides a condition that fails under ctx is
/// skipped (the next one is tried); conditions on variables still unbound are left to the
/// caller (conditions_hold).
bool match_term(const compiled_rule& rule, const tterm& pattern, const tterm& subject,
                const core::context& ctx, GiNaC::exmap& binding,
                std::vector<tfactor>* rest = nullptr);

/// The conditions a binding already decides (every variable in them bound) all hold; those
/// that still need a variable are skipped.
bool decidable_conditions_hold(const compiled_rule& rule, const GiNaC::exmap& binding,
                               const core::context& ctx);

/// Check the rule's conditions for a binding.
bool conditions_hold(const compiled_rule& rule, const GiNaC::exmap& binding,
                     const core::context& ctx);

/// integral(f): the integral of f from 0 to t (the input syntax `integral(EXPR)`).
GiNaC::ex time_integral(const GiNaC::ex& f);
bool is_time_integral(const GiNaC::ex& e);
/// d^k e/dt^k where e may hold integral(g) (from 0 to t): d/dt integral(g) = g. (GiNaC's
/// chain rule does not know the operator.)
GiNaC::ex diff_in_time(const GiNaC::ex& e, const GiNaC::ex& t, int k);

/// The expression of one canonical factor.
GiNaC::ex factor_expr(const tfactor& f, const GiNaC::ex& t);

} // namespace sdomain::laplace
