// sdomain locus GH: the root-locus rules computed exactly and the branches traced.
#include "cli/common.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "locus/locus.h"
#include "render/locus_render.h"

#include <cmath>

namespace sdomain::cli {
namespace {

int parse_steps(const std::string& text) {
    std::size_t used = 0;
    long v = 0;
    try {
        v = std::stol(text, &used);
    } catch (const std::invalid_argument&) {
        used = 0;
    } catch (const std::out_of_range&) {
        used = 0;
    }
    if (used != text.size() || text.empty())
        throw input_error("--samples: '" + text + "' is not a whole number of gain steps");
    if (v < 1) throw input_error("--samples: at least 1 gain step");
    if (v > locus::max_locus_steps)
        throw unsupported_error("--samples: " + text + " gain steps is above the limit of " +
                                std::to_string(locus::max_locus_steps));
    return static_cast<int>(v);
}

int run_locus(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    std::string gain = inv.value("gain", "K");
    try {
        ctx.parameter(gain); // the gain is the first parameter (a reserved name is an error)
    } catch (const input_error& e) {
        throw input_error(std::string("--gain: ") + e.what());
    }
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    locus::locus_options opt;
    opt.sign = inv.has("negative") ? -1 : 1;
    if (inv.has("samples")) opt.steps = parse_steps(inv.value("samples"));
    if (inv.has("kmax")) {
        core::parse_options po;
        po.where = core::domain::constants;
        GiNaC::ex k = parse_argument(inv.value("kmax"), ctx, po, &notes, "--kmax");
        GiNaC::ex f = GiNaC::evalf(k);
        if (core::has_symbol(k) || !GiNaC::is_a<GiNaC::numeric>(f) ||
            !GiNaC::ex_to<GiNaC::numeric>(f).is_real() ||
            !GiNaC::ex_to<GiNaC::numeric>(f).is_positive())
            throw input_error(
                "--kmax: the end of the gain range must be a positive number (|K| for --negative)");
        opt.gain_end = GiNaC::ex_to<GiNaC::numeric>(f).to_double();
        if (!std::isfinite(opt.gain_end) || opt.gain_end > 1e100)
            throw unsupported_error("--kmax: " + inv.value("kmax") +
                                    " is beyond the range traced (1e100)");
    }
    if (inv.has("at")) {
        core::parse_options po;
        po.where = core::domain::constants;
        GiNaC::ex s0 = parse_argument(inv.value("at"), ctx, po, &notes, "--at"); // -1+j, 2j, j*sqrt(2)
        if (core::has_symbol(s0))
            throw input_error("--at: the test point must be a number such as -1+2j, not " +
                              core::to_display(s0));
        opt.at = s0;
    }
    apply_assumptions(inv, ctx);
    locus::loop_form loop = locus::make_loop(g, ctx, gain);
    locus::root_locus r = locus::analyze_locus(loop, ctx, opt);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = locus::verify_locus(r);
    return emit(inv, render::render_locus(r, inv.out), r.check);
}

const bool registered = register_command({
    "locus",
    "root locus: segments, asymptotes, break points, jw crossings, departure angles (exact), "
    "traced branches",
    "locus GH",
    "GH is the open loop K*B(s)/A(s), rational in s; the gain is the symbol named by --gain\n"
    "(default K), or, when GH has no such symbol, a gain multiplying the whole loop. The\n"
    "closed-loop poles are the roots of A(s) + K*B(s) = 0 (1 + GH = 0 must be linear in K).\n"
    "Every rule is exact where the roots of linear and quadratic factors suffice (radicals),\n"
    "numeric otherwise; the branches are traced numerically (--format csv gives the points).\n"
    "examples: sdomain locus \"K/(s*(s+1)*(s+2))\" --steps\n"
    "          sdomain locus \"K*(s+2)/(s^2+2*s+3)\" --at \"-3\"",
    {
        {"gain", "NAME", "the gain symbol (default K)"},
        {"negative", "", "the complementary root locus (K < 0)"},
        {"at", "S0",
         "test point (-1+2j, j*sqrt(2) or -1+2*I): angle criterion (on the locus?) and the gain "
         "by the magnitude criterion"},
        {"samples", "N", "gain steps of the traced branches (default 400)"},
        {"kmax", "K",
         "end of the traced gain range, |K| (default: chosen to show every branch's limit)"},
    },
    1,
    1,
    run_locus,
});

} // namespace
} // namespace sdomain::cli
