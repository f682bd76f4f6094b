#include "locus/loop.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/poly.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/transfer_function.h"

namespace sdomain::locus {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

ex loop_form::loop_expr(const ex& s) const {
    return gain * B.to_expr(s) / A.to_expr(s);
}

ex loop_form::characteristic(const ex& s) const {
    return A.to_expr(s) + gain * B.to_expr(s);
}

namespace {

std::string names_of(const std::vector<ex>& params) {
    std::string out;
    for (size_t i = 0; i < params.size(); ++i) out += (i ? ", " : "") + core::to_text(params[i]);
    return out;
}

// A polynomial in s with rational coefficients, or unsupported_error naming what is wrong.
core::qpoly rational_poly(const ex& e, const ex& s) {
    core::poly p = core::poly::from_expr(GiNaC::expand(e), s);
    for (const auto& c : p.coeffs()) {
        if (!core::is_rational_number(c))
            throw unsupported_error(
                "the loop has the coefficient " + core::to_text(c) +
                "; the root locus needs rational coefficients (decimals are fine)");
    }
    return core::qpoly::from_poly(p);
}

} // namespace

loop_form make_loop(const ex& g, core::context& ctx, const std::string& gain_name) {
    loop_form lf;
    lf.input = g;
    lf.gain_name = gain_name;
    const ex& s = ctx.s();
    lf.gain = ctx.parameter(gain_name);
    const ex& K = lf.gain;

    core::rational_function rf = core::make_rational_function(g, ctx);
    if (!rf.delay.is_zero())
        throw unsupported_error("the loop has a dead time " +
                                core::to_text(GiNaC::exp(-rf.delay * s)) +
                                "; the root locus of a delayed loop is not a polynomial problem "
                                "and is not supported");
    ex N = rf.num.to_expr(s), D = rf.den.to_expr(s);
    lf.gain_in_input = GiNaC::expand(N).has(K) || GiNaC::expand(D).has(K);

    std::vector<ex> others;
    for (const auto& p : ctx.parameters_in(N * D))
        if (!p.is_equal(K)) others.push_back(p);
    if (!others.empty()) {
        std::string hint = !lf.gain_in_input && others.size() == 1
                               ? "; to vary it, name it with --gain " + core::to_text(others[0])
                               : "; give them numeric values";
        throw input_error("the loop depends on " + names_of(others) + " besides the gain " +
                          gain_name + hint);
    }
    if (GiNaC::expand(N).is_zero()) throw input_error("the loop is zero: there is no root locus");

    ex P0, P1; // 1 + G = 0  <=>  D + N = 0  <=>  P0 + K*P1 = 0
    if (lf.gain_in_input) {
        ex P = GiNaC::expand(D + N);
        if (!P.is_polynomial(K))
            throw unsupported_error("the gain " + gain_name +
                                    " enters the loop non-polynomially; a root "
                                    "locus needs 1 + G = 0 in the form A(s) + " +
                                    gain_name + "*B(s) = 0");
        int deg = P.degree(K);
        if (deg == 0)
            throw input_error("the gain " + gain_name +
                              " cancels from 1 + G = 0: the closed-loop poles do not "
                              "depend on it");
        if (deg > 1)
            throw unsupported_error("the gain " + gain_name + " enters 1 + G = 0 non-linearly (" +
                                    core::to_text(P.collect(K)) + " = 0 has degree " +
                                    std::to_string(deg) + " in " + gain_name +
                                    "); a root locus needs A(s) + " + gain_name + "*B(s) = 0");
        P0 = P.coeff(K, 0);
        P1 = P.coeff(K, 1);
        lf.standard_form = !GiNaC::expand(D).has(K) && GiNaC::expand(N / K).is_polynomial(s) &&
                           !GiNaC::expand(N / K).has(K);
        if (!lf.standard_form)
            lf.notes.push_back(core::math("1 + G = 0", "1 + G = 0") + " is linear in " +
                               core::math_name(gain_name) + ": it reads " +
                               core::math("A(s) + " + gain_name + "*B(s) = 0",
                                          "A(s) + " + core::latex_name(gain_name) + " B(s) = 0") +
                               " with the equivalent loop " +
                               core::math(gain_name + "*B(s)/A(s)",
                                          core::latex_name(gain_name) + " B(s)/A(s)") +
                               " below");
    } else {
        P0 = D;
        P1 = N;
        lf.notes.push_back(core::math("G", "G") + " has no " + core::math_name(gain_name) +
                           ": the gain " + core::math_name(gain_name) +
                           " multiplies the whole loop, " +
                           core::math(gain_name + "*G(s)", core::latex_name(gain_name) + " G(s)"));
    }

    core::qpoly A = rational_poly(P0, s), B = rational_poly(P1, s);
    if (A.is_zero())
        throw input_error("1 + G = 0 reads " + gain_name + "*(" + core::to_text(B.to_expr(s)) +
                          ") = 0: no open-loop poles, no root locus");
    if (B.is_zero()) throw input_error("the loop is zero: there is no root locus");
    core::qpoly g0 = core::gcd(A, B);
    lf.fixed = core::qpoly({numeric(1)});
    if (g0.degree() > 0) {
        A = core::quo(A, g0);
        B = core::quo(B, g0);
        lf.fixed = g0;
        lf.notes.push_back(
            "the factor " + core::math(g0.to_expr(s)) + " is common to both sides of " +
            core::math("A + " + gain_name + "*B = 0",
                       "A + " + core::latex_name(gain_name) + " B = 0") +
            ": its roots are closed-loop poles for every gain and are left out of the locus");
    }
    if (B.degree() > A.degree())
        throw unsupported_error("the loop has more zeros than poles (" +
                                std::to_string(B.degree()) + " > " + std::to_string(A.degree()) +
                                "): improper loops are not supported");
    if (A.degree() < 1)
        throw input_error("the characteristic equation has no roots that move with " + gain_name);
    if (A.degree() > max_locus_order)
        throw unsupported_error("order " + std::to_string(A.degree()) + " is above the limit of " +
                                std::to_string(max_locus_order) + " for a root locus");
    numeric lc = A.leading();
    lf.A = A * (1 / lc);
    lf.B = B * (1 / lc);
    return lf;
}

} // namespace sdomain::locus
