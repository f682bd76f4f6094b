// The forward Laplace transform by the rules (rules/laplace.txt): linearity, then the
// pairs (first match wins), then the properties that peel a factor off (frequency shift,
// multiplication by t^n, time delay, time scaling), recursively. Every rule application is
// recorded for the derivation. A shift a in Heaviside(t - a) or DiracDelta(t - a) whose sign
// the assumptions leave open splits the answer into the cases a >= 0 and a < 0.
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/parser.h"
#include "core/verification.h"
#include "laplace/rules.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::laplace {

/// One term of the linear split and its transform.
struct forward_term {
    GiNaC::ex time;
    GiNaC::ex transform;
    std::vector<std::string> rules; ///< the rules used, outermost first
};

struct forward_case;

struct forward_result {
    GiNaC::ex input;
    bool has_result = true; ///< false: the answer is given by `cases`
    GiNaC::ex result;       ///< F(s): the sum of the term transforms
    GiNaC::ex combined;     ///< the same as one fraction
    std::vector<forward_term> terms;
    std::vector<forward_case> cases;
    std::vector<std::string> rules_used;
    /// Conditions the answer holds under that are not the user's assumptions ("T >= 0" when
    /// the case T < 0 has no rule).
    std::vector<std::string> conditions;
    std::vector<core::assumption> assumed; ///< the same as assumptions (for --verify)
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check; ///< --verify
};

struct forward_case {
    std::string condition, condition_latex;
    forward_result result;
};

/// L[f(t)]. Throws unsupported_error naming the part of f no rule covers.
forward_result laplace_transform(const GiNaC::ex& f, const core::context& ctx,
                                 const rule_set& rules = builtin_rules(), bool steps = true);

/// --verify: F(s) against the defining integral of f(t) e^(-st), numerically, at three real
/// points right of the poles (delta terms exactly); parameters at sample values inside the
/// assumptions.
core::verification verify_transform(const forward_result& r, const core::context& ctx);

/// --verify with abstract functions: the letter number i of the alphabet (f is 5) stands for
/// the test function (1 + (i+2) t) e^(-(i+1) t) + cos((i+2) t) and its capital for that
/// function's exact transform; with_test_functions puts them (and their derivatives, at the
/// arguments written) in for every abstract function of e.
GiNaC::ex test_function(int i, const GiNaC::ex& t);
GiNaC::ex test_transform(int i, const GiNaC::ex& s);
GiNaC::ex with_test_functions(const GiNaC::ex& e, const core::context& ctx);
/// "f(t) = ..., g(t) = ..." for the letters (either case), for the verification's text.
std::string test_functions_text(const std::string& letters, const core::context& ctx);

/// The parse hooks for time functions: diff(EXPR, t[, n]) (diff(DiracDelta(t), t, n) is
/// DiracDelta(t, n)) and integral(EXPR) (from 0 to t).
bool time_function_hook(const std::string& name, const std::vector<GiNaC::ex>& args,
                        const core::context& ctx, GiNaC::ex& result);

/// Install on `o` the hooks of a function of time: time_function_hook and the abstract
/// functions (a small letter called with one argument, f(t), with Derivative and Subs;
/// capitals too unless `time_only`), refusing a letter used as a parameter as well.
void add_time_function_hooks(core::parse_options& o, const core::context& ctx,
                             bool time_only = true);

} // namespace sdomain::laplace
