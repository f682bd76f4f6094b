// sdomain ilaplace F(s): the exact inverse transform of a rational function (with delays).
#include "cli/common.h"
#include "core/errors.h"
#include "laplace/inverse.h"
#include "render/laplace_render.h"

namespace sdomain::cli {
namespace {

int run_ilaplace(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    core::parse_options opt = transfer_function_options();
    opt.allow_tf_ops = true;
    opt.rational_parameters = true;
    GiNaC::ex F;
    auto constants_aside = [&]() {
        // A factor free of s is a constant, however the parameters enter it: exp(-b)/(s+a),
        // exp(-2*s - 2)/(s+1) = exp(-2) exp(-2*s)/(s+1). Read without the parser's checks and
        // accepted when F splits into such terms; otherwise the parser's message stands.
        core::context lax;
        core::parse_options o2 = opt;
        o2.rational_in_s = false;
        o2.rational_parameters = false;
        std::vector<std::string> n2;
        GiNaC::ex G;
        try {
            G = parse_argument(inv.args[0], lax, o2, &n2);
        } catch (const input_error&) {
            return false;
        } catch (const unsupported_error&) {
            return false;
        }
        if (!laplace::constant_factors_split(G, lax)) return false;
        ctx = lax;
        F = G;
        notes = n2;
        return true;
    };
    try {
        F = parse_argument(inv.args[0], ctx, opt, &notes);
    } catch (const parse_error&) {
        throw; // syntax
    } catch (const unsupported_error&) {
        if (!constants_aside()) throw;
    } catch (const input_error&) {
        if (!constants_aside()) throw;
    }
    apply_assumptions(inv, ctx);
    laplace::inverse_options io;
    io.steps = inv.out.steps;
    laplace::inverse_result r = laplace::inverse_laplace(F, ctx, io);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = laplace::verify_expansion(r, ctx);
    return emit(inv, render::render_ilaplace(r, inv.out), r.check);
}

const bool registered = register_command({
    "ilaplace",
    "the inverse Laplace transform f(t) of F(s), exact and in real form",
    "ilaplace F(s)",
    "F(s) is rational in s, or a sum of rational functions times delays exp(-T*s); a factor\n"
    "free of s is a constant, however the parameters enter it (exp(-b)/(s+a)).\n"
    "Partial fractions over the rationals (residues by Laurent expansion), complex pairs as\n"
    "e^(-a t)(A cos(b t) + B sin(b t)), impulses for the polynomial part, numeric poles only for\n"
    "irreducible factors of degree >= 3 (exact: false). With parameters the answer is split into\n"
    "cases where it depends on them (--assume narrows it). Also gives f(0+) and f(oo) by the\n"
    "initial and final value theorems.\n"
    "example: sdomain ilaplace \"3/(s*(s^2+2*s+5))\"",
    {},
    1,
    1,
    run_ilaplace,
});

} // namespace
} // namespace sdomain::cli
