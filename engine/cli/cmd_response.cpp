// sdomain response G --input SIGNAL: the closed-form time response c(t), the error e(t),
// final values, dominant poles, identification; --samples N --tmax T for sampled data.
#include "cli/common.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "render/response_render.h"
#include "response/signals.h"
#include "response/time_response.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <vector>

namespace sdomain::cli {
namespace {

constexpr long max_samples = 10000000;

long parse_count(const std::string& text) {
    char* end = nullptr;
    long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0')
        throw input_error("--samples: '" + text + "' is not a whole number");
    if (v < 2) throw input_error("--samples: at least 2 samples");
    if (v > max_samples)
        throw unsupported_error("--samples: " + text + " is above the limit of " +
                                std::to_string(max_samples) + " samples");
    return v;
}

double parse_positive(const std::string& opt, const std::string& text, core::context& ctx) {
    core::parse_options po;
    po.where = core::domain::constants;
    GiNaC::ex v = parse_argument(text, ctx, po, nullptr, "--" + opt);
    GiNaC::ex f = GiNaC::evalf(v);
    if (core::has_symbol(v) || !GiNaC::is_a<GiNaC::numeric>(f) ||
        !GiNaC::ex_to<GiNaC::numeric>(f).is_real() ||
        !GiNaC::ex_to<GiNaC::numeric>(f).is_positive())
        throw input_error("--" + opt + ": a positive number, not '" + text + "'");
    double d = GiNaC::ex_to<GiNaC::numeric>(f).to_double();
    if (!std::isfinite(d)) throw unsupported_error("--" + opt + ": " + text + " is too large");
    return d;
}

int run_response(invocation& inv) {
    core::context ctx;
    std::vector<std::string> notes;
    GiNaC::ex g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    std::string input_text = inv.value("input", "step");
    response::input_signal in = read_input_option(input_text, ctx);
    apply_assumptions(inv, ctx);
    bool csv = inv.out.fmt == render::format::csv;
    bool sampled = inv.has("samples");
    if (csv && !sampled)
        throw input_error("--format csv writes sampled data: give --samples N (and --tmax T)");
    if (inv.has("tmax") && !sampled) throw input_error("--tmax needs --samples N");
    long n = sampled ? parse_count(inv.value("samples")) : 0;
    double tmax = inv.has("tmax") ? parse_positive("tmax", inv.value("tmax"), ctx) : 0;
    response::response_options ro;
    ro.steps = inv.out.steps && !csv;
    response::response_result r = response::analyze_response(g, in, ctx, ro);
    r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
    if (inv.verify) r.check = response::verify_response(r, ctx);
    if (sampled) {
        response::compiled_response m = response::compile_response(r);
        if (!inv.has("tmax")) tmax = response::default_tmax(r);
        if (csv) {
            // block by block: no series of 10^7 samples (or its text) is held in memory
            if (inv.verify && r.check.done && !r.check.passed) return emit(inv, "", r.check);
            const std::size_t block = 8192, total = static_cast<std::size_t>(n);
            double dt = tmax / static_cast<double>(total - 1);
            response::sampled_response s;
            // one buffer for a block's text, written at once (to_chars straight into it)
            std::vector<char> text(block * render::csv_row_chars);
            inv.os->write("t,c,e\n", 6);
            for (std::size_t first = 0; first < total; first += block) {
                response::sample_block(m, first, std::min(block, total - first), dt, s);
                char* end = render::write_response_csv(s, text.data());
                inv.os->write(text.data(), static_cast<std::streamsize>(end - text.data()));
            }
            return 0;
        }
        response::sampled_response s =
            response::sample_response(m, static_cast<std::size_t>(n), tmax);
        if (inv.out.fmt != render::format::json)
            throw input_error("--samples writes data: use --format csv or --format json");
        return emit(inv, render::render_response(r, inv.out, &s), r.check);
    }
    return emit(inv, render::render_response(r, inv.out), r.check);
}

const bool registered = register_command({
    "response",
    "closed-form time response c(t) to a step, impulse, ramp, parabola or r(t), with e(t)",
    "response G [--input SIGNAL]",
    "G is the transfer function C(s)/R(s). SIGNAL is step (default), impulse, ramp (r = t),\n"
    "parabola (r = t^2/2) or an expression in t (e.g. 2*t, sin(3*t), 1 - exp(-t), 3*step).\n"
    "Gives c(t) = L^-1[G(s)R(s)] in real form (cases when the assumptions leave the damping\n"
    "open), e(t) = r(t) - c(t), c(oo) and e(oo) by the final value theorem (when it applies),\n"
    "the dominant poles with the reduced model, and the first/second-order identification.\n"
    "--samples N [--tmax T] with --format csv writes t,c,e from the compiled closed form.\n"
    "example: sdomain response \"6000/((s^2+12*s+100)*(s+0.6))\" --input step",
    {{"input", "SIGNAL", "step (default), impulse, ramp, parabola or an expression in t"},
     {"samples", "N", "write N uniform samples of c(t) and e(t) (--format csv or json)"},
     {"tmax", "T", "the last sample time (default: 8 time constants of the slowest pole)"}},
    1,
    1,
    run_response,
});

} // namespace
} // namespace sdomain::cli
