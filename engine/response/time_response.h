// The time response c(t) = L^-1[G(s) R(s)] of a system G = C(s)/R(s) to a test signal, in
// closed form through laplace::inverse_laplace (real form, symbolic parameters, cases when
// the assumptions leave the damping open), the error e(t) = r(t) - c(t) = L^-1[R(s)(1 -
// G(s))], the final values by the final value theorem with its applicability check, the
// dominant poles with the reduced model, and the first/second-order identification.
#pragma once

#include "core/context.h"
#include "core/derivation.h"
#include "core/transfer_function.h"
#include "core/verification.h"
#include "laplace/inverse.h"
#include "laplace/modes.h"
#include "response/identify.h"
#include "response/mode_sum.h"
#include "response/poles.h"
#include "response/signals.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::response {

struct response_options {
    bool steps = true;
};

/// One parametric case of the answer.
struct response_case {
    std::string condition, condition_latex; ///< as assumed (the transform's own split)
    /// As the course states it: the identification's case ("0 < zeta < 1",
    /// "(F + Kd)^2 - 4*J*Kp == 0"), or the condition itself
    std::string label, label_latex;
    std::string cls; ///< "underdamped", ... of a second-order system ("" otherwise)
    /// c(t) in the course's notation (sigma, wd, s1, s2) and the values of those names
    std::vector<core::math_line> course_form;
    GiNaC::ex output;                                        ///< c(t)
    GiNaC::ex error;                                         ///< e(t)
    laplace::theorem_value final_value;                      ///< c(oo)
    laplace::theorem_value final_error;                      ///< e(oo)
    const laplace::inverse_result* output_inverse = nullptr; ///< into response_result::output
};

struct response_result {
    GiNaC::ex G;        ///< as given
    core::tf_result tf; ///< normalised, poles, zeros, DC gain
    input_signal input;
    GiNaC::ex C_s;                  ///< G(s) R(s) (normalised)
    GiNaC::ex C_shown;              ///< G(s) R(s) with G as given (for display)
    GiNaC::ex E_s;                  ///< R(s) (1 - G(s))
    laplace::inverse_result output; ///< c(t) (its cases, if any)
    laplace::inverse_result error;  ///< e(t)
    bool has_result = true;         ///< false: the answer is given by `cases`
    GiNaC::ex c_t, e_t;             ///< when has_result
    laplace::theorem_value final_value, final_error;
    std::vector<response_case> cases;
    std::vector<pole_location> poles;
    dominant_result dominant;
    identification id;
    std::vector<core::math_line> course_form; ///< of the single result (second order)
    /// "T > 0" when the final value theorem is refused only for want of an assumption
    std::vector<std::string> fvt_hints;
    bool exact = true;
    std::vector<GiNaC::ex> parameters; ///< the parameters the answer depends on
    std::vector<std::string> notes;
    core::derivation steps;
    core::verification check;
};

response_result analyze_response(const GiNaC::ex& G, const input_signal& input,
                                 const core::context& ctx, const response_options& opt = {});

/// c(t) and e(t) compiled for sampling (and plotting): the modes of the closed form, in
/// complex double, with the final values. Throws unsupported_error when parameters remain
/// or the answer is split into cases.
struct compiled_response {
    laplace::compiled_modes output, error;
    mode_sum c, e; ///< the same, prepared for sampling
    bool has_final_value = false, has_final_error = false;
    double final_value = 0, final_error = 0;
};
compiled_response compile_response(const response_result& r);

/// Uniform samples t_i = i * tmax / (n - 1), i < n, of c and e.
struct sampled_response {
    std::vector<double> t, c, e;
};
sampled_response sample_response(const compiled_response& m, std::size_t n, double tmax);
/// The samples i = first .. first + count - 1 of the grid t_i = i * dt into `out` (its
/// storage reused: long series are written block by block without fresh memory).
void sample_block(const compiled_response& m, std::size_t first, std::size_t count, double dt,
                  sampled_response& out);

/// A time span that shows the response: 8 time constants of the slowest decaying pole
/// (10 / |p| for a pole at the origin or on the axis, 10 when nothing decides it).
double default_tmax(const response_result& r);

/// --verify: c(t) and e(t) of each case transformed back by the forward rules and compared
/// with C(s) and E(s) at complex sample points, and c + e = r checked at sample times
/// (40 digits, parameters at sample values inside their bounds).
core::verification verify_response(const response_result& r, const core::context& ctx);

} // namespace sdomain::response
