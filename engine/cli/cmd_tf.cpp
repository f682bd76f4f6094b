// sdomain tf EXPR: a transfer function normalised and described.
#include "cli/common.h"
#include "core/errors.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/transfer_function.h"
#include "core/verify.h"
#include "laplace/ode.h"
#include "render/tf_render.h"
#include "stability/hidden_modes.h"

#include <algorithm>
#include <cctype>

namespace sdomain::cli {
namespace {

int run_tf(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    std::vector<core::cancellation> cancelled; // hidden modes (products, feedback, parallel)
    GiNaC::ex g;
    if (inv.has("ode")) {
        // --ode EQ: Y(s)/U(s) of a differential equation, zero initial values
        if (!inv.args.empty()) throw input_error("tf takes either EXPR or --ode EQ, not both");
        laplace::ode_tf o = laplace::ode_transfer_function(inv.value("ode"), ctx);
        g = o.tf;
        // the transforms are capitals: Y(s)/U(s) for y(t) and u(t)
        auto transform = [](std::string n) {
            if (!n.empty()) n[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(n[0])));
            return n + "(s)";
        };
        std::string ratio = transform(o.output) + "/" + transform(o.input);
        notes.push_back("from the ODE (zero initial values): " + core::math("G(s) = " + ratio, "G(s) = " + ratio));
    } else {
        if (inv.args.empty())
            throw input_error("tf needs an argument: sdomain tf EXPR (or tf --ode EQ)");
        g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes, {}, &cancelled);
    }
    apply_assumptions(inv, ctx);
    core::tf_result r = core::analyze_tf(g, ctx, /*cancel=*/!inv.has("ode"),
                                         stability::classify_hidden_modes(cancelled, ctx));
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) {
        r.check = core::verify_roots(r.g.den, r.poles);
        core::verification z = r.g.num.is_zero() ? core::verification{} : core::verify_roots(r.g.num, r.zeros);
        r.check.passed = r.check.passed && z.passed;
        r.check.max_error = std::max(r.check.max_error, z.max_error);
        r.check.what = "poles and zeros substituted into D(s) and N(s) (40 digits)";
    }
    return emit(inv, render::render_tf(r, inv.out), r.check);
}

const bool registered = register_command({
    "tf",
    "a transfer function normalised: numerator, denominator, poles, zeros, DC gain, type",
    "tf EXPR",
    "EXPR is rational in s, optionally times a delay exp(-T*s). Inside it,\n"
    "feedback(G, H) closes a negative loop (feedback(G, H, +1) a positive one),\n"
    "series(G1, G2, ...) and parallel(G1, G2, ...) combine blocks. A factor that cancels\n"
    "while G is built (K*(s-1)/((s-1)*(s+2)), a loop) is a hidden mode: listed with its\n"
    "roots and whether it is stable (hidden_modes); it stays in every loop built from G.\n"
    "example: sdomain tf \"feedback(10/(s*(s+2)), 1)\"\n"
    "With --ode EQ, the transfer function of a linear ODE relating an output and an input,\n"
    "with zero initial values, e.g. sdomain tf --ode \"y'' + 3*y' + 2*y = u' + u\"",
    {{"ode", "EQ",
      "the transfer function Y(s)/U(s) of a differential equation (zero initial values)"}},
    0,
    1,
    run_tf,
});

} // namespace
} // namespace sdomain::cli
