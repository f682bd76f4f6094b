// Linear constant-coefficient ODEs solved by the Laplace transform, as the course does it:
// transform both sides with the derivative rule (initial values included), solve for X(s),
// partial fractions, invert. The equation is text: x'' + 3*x' + 2*x = 0, or with
// diff(x(t), t, 2), x(t); initial values may be symbolic.
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/verification.h"
#include "laplace/inverse.h"

#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <vector>

namespace sdomain::laplace {

struct ode_case;

struct ode_result {
    std::string unknown;              ///< the name of the unknown function (x)
    /// The equation as the course writes it: highest derivative first (x'' + 3x' + 2x = 0).
    core::math_line equation_line;
    std::string transform_name = "X"; ///< its transform's letter: X, Y (the capital)
    int order = 0;
    std::vector<GiNaC::ex> coefficients; ///< a_k of x^(k), k = 0..order
    std::vector<GiNaC::ex> initial;      ///< x^(k)(0), k = 0..order-1
    GiNaC::ex forcing;                   ///< g(t): the right side once the x terms are moved left
    GiNaC::ex forcing_transform;         ///< G(s)
    GiNaC::ex characteristic;            ///< A(s) = sum a_k s^k
    GiNaC::ex initial_terms;             ///< P(s): A(s) X(s) - P(s) = G(s)
    GiNaC::ex transform;                 ///< X(s)
    /// false: the answer is `cases`, or (result_note) there is no time function because the
    /// right side holds an abstract input g(t); X(s) is then the answer, in terms of G(s)
    bool has_result = true;
    GiNaC::ex result; ///< x(t)
    std::string result_note;
    inverse_result inverse; ///< the inversion of X(s): terms, cases, theorems
    std::vector<ode_case> cases;
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

struct ode_case {
    std::string condition, condition_latex;
    ode_result result;
};

/// Solve `equation` with initial values `ics` ("x(0)=a", "x'(0)=b"; missing ones are 0,
/// with a note). Throws input_error (bad equation, column of the problem) or
/// unsupported_error (non-linear, non-constant coefficients, a right side no rule covers).
/// `after_parse` runs once the equation and initial values are read (the CLI adds the
/// --assume conditions there, so the parameters keep the order of the equation).
ode_result solve_ode(const std::string& equation, const std::vector<std::string>& ics,
                     core::context& ctx, bool steps = true,
                     const std::function<void(core::context&)>& after_parse = {});

/// The transfer function Y(s)/U(s) of `equation` (zero initial values): the output is the
/// function on the left, the input the other one (u(t), u', diff(u(t), t, n), or a bare u).
struct ode_tf {
    GiNaC::ex tf;
    std::string output, input;
};
ode_tf ode_transfer_function(const std::string& equation, core::context& ctx);

/// --verify: the solution substituted into the equation at sample times (40 digits).
core::verification verify_ode(const ode_result& r, const core::context& ctx);

} // namespace sdomain::laplace
