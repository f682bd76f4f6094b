// sdomain plot KIND ... -o FILE.svg|FILE.png: pictures drawn from the engine's exact results
// (step/impulse/ramp responses with their specs, pole-zero maps, root loci, stability
// regions). The figure data also comes as --format json (curves and markers) or csv.
#include "cli/common.h"
#include "cli/design_commands.h"
#include "core/assumptions.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/transfer_function.h"
#if __has_include("frequency/bode.h")
#include "design/spec_check.h"
#include "design/zeta_ray.h"
#include "frequency/bode.h"
#define SDOMAIN_PLOT_BODE_ASYMPTOTES 1
#endif
#include "frequency/margins.h"
#include "frequency/nyquist.h"
#include "frequency/open_loop.h"
#include "frequency/phase.h"
#include "locus/locus.h"
#include "render/plot_frequency.h"
#include "render/plot_locus.h"
#include "render/plot_pzmap.h"
#include "render/plot_region.h"
#include "render/plot_response.h"
#include "render/plot_util.h"
#include "render/svg_plot.h"
#include "response/signals.h"
#include "response/specs.h"
#include "response/time_response.h"
#include "stability/routh.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <list>
#include <sstream>
#include <unistd.h>

namespace sdomain::cli {
namespace {

const char* const kinds = "step, impulse, ramp, pzmap, locus, region, bode, nyquist, nichols";

bool frequency_kind(const std::string& kind) {
    return kind == "bode" || kind == "nyquist" || kind == "nichols";
}

double number_of(const GiNaC::ex& v, const std::string& what) {
    GiNaC::ex f = GiNaC::evalf(v);
    if (core::has_symbol(v) || !GiNaC::is_a<GiNaC::numeric>(f) ||
        !GiNaC::ex_to<GiNaC::numeric>(f).is_real())
        throw input_error(what + ": a real number, not " + core::to_text(v));
    double d = GiNaC::ex_to<GiNaC::numeric>(f).to_double();
    if (!std::isfinite(d))
        throw unsupported_error(what + ": " + core::to_text(v) + " is too large");
    return d;
}

GiNaC::ex parse_constant(const std::string& text, core::context& ctx, const std::string& what) {
    core::parse_options po;
    po.where = core::domain::constants;
    return parse_argument(text, ctx, po, nullptr, what);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    for (auto& x : out) {
        size_t a = x.find_first_not_of(" \t"), b = x.find_last_not_of(" \t");
        x = a == std::string::npos ? "" : x.substr(a, b - a + 1);
    }
    return out;
}

// "NAME=VALUE": the name (a parameter) and the text of the value.
std::pair<std::string, std::string> name_value(const std::string& text, const std::string& opt) {
    auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw input_error(opt + ": NAME=VALUE expected, not '" + text + "'");
    return {split(text.substr(0, eq), ',')[0], text.substr(eq + 1)};
}

// The values of --family NAME=v1,v2,...: "..." (or the ellipsis character) continues the
// arithmetic progression of the two values before it up to the value after it.
std::vector<GiNaC::ex> family_values(const std::string& list, core::context& ctx) {
    std::vector<std::string> items = split(list, ',');
    std::vector<GiNaC::ex> out;
    for (size_t k = 0; k < items.size(); ++k) {
        const std::string& it = items[k];
        if (it == "..." || it == "\xe2\x80\xa6") {
            if (out.size() < 2 || k + 1 >= items.size())
                throw input_error("--family: '...' needs two values before it and one after it");
            GiNaC::ex step = out[out.size() - 1] - out[out.size() - 2];
            GiNaC::ex last = parse_constant(items[k + 1], ctx, "--family");
            double st = number_of(step, "--family"), end = number_of(last, "--family");
            if (st == 0 || (end - number_of(out.back(), "--family")) / st < 0)
                throw input_error("--family: the values before '...' do not step towards " +
                                  items[k + 1]);
            while ((end - number_of(out.back() + step, "--family")) / st > -1e-9) {
                out.push_back(out.back() + step);
                if (out.size() > static_cast<size_t>(render::plot::max_systems))
                    throw unsupported_error("--family: more than " +
                                            std::to_string(render::plot::max_systems) + " values");
            }
            ++k;
            if (number_of(out.back(), "--family") != end) out.push_back(last);
            continue;
        }
        if (it.empty()) throw input_error("--family: an empty value in '" + list + "'");
        out.push_back(parse_constant(it, ctx, "--family"));
    }
    if (out.size() > static_cast<size_t>(render::plot::max_systems))
        throw unsupported_error("--family: more than " + std::to_string(render::plot::max_systems) +
                                " values");
    return out;
}

std::vector<double> parse_number_list(const std::string& text, core::context& ctx,
                                      const std::string& what) {
    std::vector<double> out;
    for (const auto& it : split(text, ',')) {
        if (it.empty()) throw input_error(what + ": an empty value in '" + text + "'");
        out.push_back(number_of(parse_constant(it, ctx, what), what));
    }
    return out;
}

// The systems of the command: the arguments, with --subs applied, times the --family.
struct system_in {
    std::string label;
    GiNaC::ex g;
    GiNaC::ex given;                     ///< before --subs (the parameters' names)
    std::vector<std::string> subs_signs; ///< "T>0" for --subs T=1: the values' signs
};

std::vector<system_in> read_systems(invocation& inv, size_t first, core::context& ctx,
                                    const core::parse_options& po, std::vector<std::string>& notes,
                                    std::string& family_title) {
    std::vector<system_in> out;
    for (size_t k = first; k < inv.args.size(); ++k) {
        GiNaC::ex g = parse_argument(inv.args[k], ctx, po, &notes,
                                     k == first ? "" : "argument " + std::to_string(k + 1));
        out.push_back({"", g, {}, {}});
    }
    GiNaC::exmap subs;
    for (const auto& text : inv.all("subs")) {
        auto [name, value] = name_value(text, "--subs");
        auto sym = ctx.find(name);
        bool occurs = false;
        if (sym)
            for (const auto& s : out) occurs = occurs || s.g.has(*sym);
        if (!sym || !occurs)
            throw input_error("--subs: the parameter '" + name + "' does not occur in the system");
        subs[*sym] = parse_constant(value, ctx, "--subs");
    }
    std::vector<std::string> signs;
    for (const auto& [sym, value] : subs) {
        GiNaC::ex v = GiNaC::evalf(value);
        if (GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real() &&
            !v.is_zero())
            signs.push_back(core::to_text(sym) +
                            (GiNaC::ex_to<GiNaC::numeric>(v).is_positive() ? ">0" : "<0"));
    }
    for (auto& s : out) {
        s.given = s.g;
        s.subs_signs = signs;
        s.g = s.g.subs(subs);
    }
    if (inv.has("family")) {
        auto [name, list] = name_value(inv.value("family"), "--family");
        auto sym = ctx.find(name);
        if (out.size() != 1)
            throw input_error("--family takes one system G (with the parameter " + name + ")");
        if (!sym || !out[0].g.has(*sym))
            throw input_error("--family: the parameter '" + name + "' does not occur in " +
                              core::to_text(out[0].g));
        std::vector<GiNaC::ex> values = family_values(list, ctx);
        GiNaC::ex base = out[0].g;
        std::vector<system_in> fam;
        for (const auto& v : values) {
            GiNaC::ex g = out[0].g.subs(GiNaC::exmap{{*sym, v}});
            fam.push_back({render::plot::name_markup(name) + " = " +
                               render::plot::short_number(number_of(v, "--family")),
                           g,
                           {},
                           {}});
        }
        out = fam;
        // the values as given: a list stays a list (0.5, 1, 2, 5, 10), a progression keeps
        // its "..." (0.1, 0.2, ..., 1)
        std::string given;
        for (const auto& it : split(list, ',')) given += (given.empty() ? "" : ", ") + it;
        family_title = render::plot::math_markup(base) + " for " + render::plot::name_markup(name) +
                       " = " + given;
    }
    if (out.size() > static_cast<size_t>(render::plot::max_systems))
        throw unsupported_error("plot: more than " + std::to_string(render::plot::max_systems) +
                                " systems in one figure");
    for (auto& s : out)
        if (s.label.empty()) s.label = out.size() == 1 ? "G(s)" : render::plot::math_markup(s.g);
    return out;
}

void require_numeric(const system_in& s, const core::context& ctx) {
    auto ps = ctx.parameters_in(s.g);
    if (!ps.empty())
        throw input_error("plot: " + core::to_text(s.g) + " has the parameter " +
                          core::to_text(ps[0]) + ": give it a value with --subs " +
                          core::to_text(ps[0]) + "=VALUE (or --family)");
}

// e(oo) of the system as given, before --subs (the ramp's lag T of 1/(T*s+1) with T=2), with
// the substituted parameters of the signs of their values; "" when it does not apply or has
// no parameter.
std::string symbolic_final_error(const system_in& s, const response::input_signal& in,
                                 core::context& ctx) {
    if (s.given.is_equal(s.g)) return "";
    try {
        for (const auto& a : s.subs_signs) core::add_assumption(ctx, a);
        response::response_options ro;
        ro.steps = false;
        response::response_result r = response::analyze_response(s.given, in, ctx, ro);
        if (!r.final_error.applies || !core::has_symbol(r.final_error.value)) return "";
        return core::to_text(r.final_error.value);
    } catch (const std::exception&) {
        return ""; // the numeric value stands alone
    }
}

// plot step --mp X --ts T --tp T --tr T: the specs marked as met or not (design/spec_check).
void limits_of(const invocation& inv, const response::specs_result& r, core::context& ctx,
               render::plot::response_plot_options& opt) {
    design::spec_request q;
    auto read = [&](const char* name, std::optional<GiNaC::numeric>& slot) {
        if (!inv.has(name)) return;
        slot = spec_number(inv, name, ctx);
        if (*slot < 0)
            throw input_error(std::string("--") + name + ": a non-negative number expected");
    };
    read("mp", q.mp);
    read("ts", q.ts);
    read("tp", q.tp);
    read("tr", q.tr);
    for (const design::spec_check& c : design::check_specs(r, q))
        opt.limits.push_back({c.name, c.limit, c.value, c.met});
}

render::plot::figure response_plot(invocation& inv, const std::string& kind, core::context& ctx,
                                   std::vector<std::string>& notes) {
    std::string family_title;
    std::vector<system_in> systems =
        read_systems(inv, 1, ctx, transfer_function_options(), notes, family_title);
    apply_assumptions(inv, ctx);
    render::plot::response_plot_options opt;
    opt.input = kind;
    if (inv.has("band")) {
        std::string b = inv.value("band");
        if (b != "2" && b != "5") throw input_error("--band: 2 or 5 (percent), not '" + b + "'");
        opt.band_percent = b == "2" ? 2 : 5;
    }
    opt.envelope = inv.has("envelope");
    opt.marks = !inv.has("no-marks");
    if (inv.has("tmax")) {
        opt.tmax = number_of(parse_constant(inv.value("tmax"), ctx, "--tmax"), "--tmax");
        if (!(opt.tmax > 0)) throw input_error("--tmax: a positive time");
    }
    opt.title = inv.value("title");
    if (opt.title.empty() && !family_title.empty())
        opt.title = std::string(kind == "step"      ? "Step"
                                : kind == "impulse" ? "Impulse"
                                                    : "Ramp") +
                    " responses of " + family_title;
    response::input_signal in = response::read_input(kind, ctx);
    std::list<response::specs_result> specs; // stable addresses
    std::vector<render::plot::response_system> drawn;
    double hint = 0;
    for (const auto& s : systems) {
        require_numeric(s, ctx);
        render::plot::response_system rs;
        rs.label = s.label;
        rs.expression = core::to_text(s.g);
        response::response_options ro;
        ro.steps = false;
        response::response_result r = response::analyze_response(s.g, in, ctx, ro);
        response::compiled_response m = response::compile_response(r);
        rs.c = m.c;
        rs.impulses = static_cast<int>(m.output.impulses.size());
        if (m.has_final_value) rs.final_value = m.final_value;
        if (m.has_final_error) rs.final_error = m.final_error;
        if (r.final_error.applies) rs.final_error_exact = core::to_text(r.final_error.value);
        if (kind == "ramp" && systems.size() == 1 && rs.final_error)
            rs.final_error_symbolic = symbolic_final_error(s, in, ctx);
        hint = std::max(hint, response::default_tmax(r));
        rs.span = response::default_tmax(r);
        if (kind != "step" && systems.size() > 1) {
            // a family's time axis comes from the members' step responses (as for step)
            try {
                response::specs_options so;
                so.steps = false;
                rs.span = response::analyze_specs(s.g, ctx, so).t_plot;
            } catch (const unsupported_error&) {
            }
        }
        if (kind == "step") {
            try {
                response::specs_options so;
                so.band_percent = opt.band_percent;
                so.steps = false;
                specs.push_back(response::analyze_specs(s.g, ctx, so));
                rs.specs = &specs.back();
                if (systems.size() == 1) limits_of(inv, specs.back(), ctx, opt);
                const auto& sp = specs.back();
                if (sp.id.has_second && sp.id.second.canonical && sp.has_damping && sp.has_wd) {
                    double z = render::plot::complex_value(sp.zeta).real();
                    double w = render::plot::complex_value(sp.wn).real();
                    if (z > 0 && z < 1 && w > 0) {
                        rs.zeta = z;
                        rs.wn = w;
                    }
                }
            } catch (const unsupported_error& e) {
                rs.specs_note = e.what();
                notes.push_back(s.label + ": no specs marked (" + e.what() + ")");
            }
        }
        drawn.push_back(std::move(rs));
    }
    render::plot::figure f = render::plot::response_figure(drawn, opt, hint);
    return f;
}

render::plot::figure pzmap_plot(invocation& inv, core::context& ctx,
                                std::vector<std::string>& notes) {
    std::string family_title;
    std::vector<system_in> systems =
        read_systems(inv, 1, ctx, transfer_function_options(), notes, family_title);
    apply_assumptions(inv, ctx);
    std::vector<core::tf_result> tfs;
    tfs.reserve(systems.size());
    for (const auto& s : systems) {
        require_numeric(s, ctx);
        tfs.push_back(core::analyze_tf(s.g, ctx));
    }
    std::vector<render::plot::pzmap_system> in;
    for (size_t k = 0; k < systems.size(); ++k)
        in.push_back({systems.size() == 1 ? "" : systems[k].label, &tfs[k]});
    render::plot::pzmap_options opt;
    if (inv.has("zeta-lines")) {
        if (inv.value("zeta-lines") != "auto")
            opt.zeta = parse_number_list(inv.value("zeta-lines"), ctx, "--zeta-lines");
        else
            opt.grid = true;
        for (double z : opt.zeta)
            if (z < 0 || z > 1) throw input_error("--zeta-lines: each zeta between 0 and 1");
    }
    if (inv.has("wn-circles")) {
        if (inv.value("wn-circles") != "auto")
            opt.wn = parse_number_list(inv.value("wn-circles"), ctx, "--wn-circles");
        else
            opt.grid = true;
        for (double w : opt.wn)
            if (!(w > 0)) throw input_error("--wn-circles: each wn positive");
    }
    if (inv.has("grid")) opt.grid = true;
    opt.title = inv.value("title");
    if (opt.title.empty() && !family_title.empty())
        opt.title = "Poles and zeros of " + family_title;
    return render::plot::pzmap_figure(in, opt);
}

// plot locus --zeta Z: the ray and where the locus meets it, from design (the zeta-ray).
void add_zeta_design(const invocation& inv, const GiNaC::ex& g, core::context& ctx,
                     render::plot::locus_plot_options& opt) {
    core::parse_options po;
    po.where = core::domain::constants;
    GiNaC::ex z = parse_argument(inv.value("zeta"), ctx, po, nullptr, "--zeta");
    if (!GiNaC::is_a<GiNaC::numeric>(z))
        throw input_error("--zeta: a number expected, not '" + inv.value("zeta") + "'");
    design::zeta_result d = design::gain_for_zeta(g, z, ctx, false);
    opt.zeta = GiNaC::ex_to<GiNaC::numeric>(z).to_double();
    for (const design::ray_gain& k : d.gains) {
        GiNaC::ex v = GiNaC::evalf(k.pole);
        const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
        opt.designs.push_back({n.real().to_double(), n.imag().to_double(), k.K.value,
                               core::to_text(k.K.best()), core::to_text(k.pole)});
    }
}

render::plot::figure locus_plot(invocation& inv, core::context& ctx,
                                std::vector<std::string>& notes) {
    if (inv.args.size() != 2) throw input_error("plot locus takes one open loop GH");
    std::string gain = inv.value("gain", "K");
    try {
        ctx.parameter(gain);
    } catch (const input_error& e) {
        throw input_error(std::string("--gain: ") + e.what());
    }
    GiNaC::ex g = parse_argument(inv.args[1], ctx, transfer_function_options(), &notes);
    apply_assumptions(inv, ctx);
    locus::locus_options lo;
    lo.sign = inv.has("negative") ? -1 : 1;
    if (inv.has("kmax")) {
        lo.gain_end = number_of(parse_constant(inv.value("kmax"), ctx, "--kmax"), "--kmax");
        if (!(lo.gain_end > 0) || lo.gain_end > 1e100)
            throw input_error("--kmax: a positive number up to 1e100");
    }
    locus::loop_form loop = locus::make_loop(g, ctx, gain);
    locus::root_locus r = locus::analyze_locus(loop, ctx, lo);
    render::plot::locus_plot_options opt;
    opt.title = inv.value("title");
    if (opt.title.empty()) opt.title = "Root locus of " + render::plot::math_markup(g);
    if (inv.has("zeta")) add_zeta_design(inv, g, ctx, opt);
    render::plot::figure f = render::plot::locus_figure(r, opt);
    return f;
}

render::plot::figure region_plot(invocation& inv, core::context& ctx,
                                 std::vector<std::string>& notes) {
    if (inv.args.size() != 2)
        throw input_error("plot region takes one polynomial or loop transfer function");
    core::parse_options po = transfer_function_options();
    po.rational_parameters = true;
    po.allow_delay = false;
    // a factor cancelled inside the loop (s/s in (Kd*s^2+Kp*s+Ki)/s*s/(s+1)) is a
    // closed-loop mode all the same, as in `stability`
    std::vector<core::cancellation> cancelled;
    GiNaC::ex g = parse_argument(inv.args[1], ctx, po, &notes, {}, &cancelled);
    // --subs first: the parameters that stay are the axes
    GiNaC::exmap subs;
    for (const auto& text : inv.all("subs")) {
        auto [name, value] = name_value(text, "--subs");
        auto sym = ctx.find(name);
        if (!sym || !g.has(*sym))
            throw input_error("--subs: the parameter '" + name + "' does not occur in " +
                              core::to_text(g));
        subs[*sym] = parse_constant(value, ctx, "--subs");
    }
    g = g.subs(subs);
    std::vector<GiNaC::ex> params = ctx.parameters_in(g);
    auto axis = [&](const char* opt, int index) -> GiNaC::ex {
        if (inv.has(opt)) {
            std::string name = inv.value(opt);
            auto sym = ctx.find(name);
            if (!sym || !g.has(*sym))
                throw input_error(
                    std::string("--") + opt + ": the parameter '" + name + "' does not occur in " +
                    core::to_text(g) +
                    (params.empty()
                         ? std::string()
                         : " (its parameters: " + core::to_text(params[0]) +
                               (params.size() > 1 ? ", " + core::to_text(params[1]) : "") + ")"));
            return *sym;
        }
        if (static_cast<int>(params.size()) <= index) return GiNaC::ex(0);
        return params[static_cast<size_t>(index)];
    };
    GiNaC::ex x = axis("x", 0);
    GiNaC::ex y = axis("y", params.size() > 1 && params[0] == x ? 1 : 0);
    if (x.is_zero())
        throw input_error("plot region: " + core::to_text(g) + " has no parameter to draw against");
    bool two = !y.is_zero() && !(y == x) && (inv.has("y") || params.size() >= 2);
    if (inv.has("y") && y == x) throw input_error("--x and --y name the same parameter");
    for (const auto& p : params)
        if (!(p == x) && !(two && p == y))
            throw input_error("plot region: the parameter " + core::to_text(p) +
                              " is not an axis: give it a value with --subs " + core::to_text(p) +
                              "=VALUE");
    apply_assumptions(inv, ctx);
    render::plot::region_plot_options opt;
    opt.title = inv.value("title");
    if (inv.has("box")) {
        std::vector<double> b = parse_number_list(inv.value("box"), ctx, "--box");
        if (b.size() != (two ? 4u : 2u))
            throw input_error(std::string("--box: ") + (two ? "x0,x1,y0,y1" : "x0,x1") + " (" +
                              std::to_string(two ? 4 : 2) + " numbers)");
        if (!(b[0] < b[1]) || (two && !(b[2] < b[3])))
            throw input_error("--box: each range increasing (x0 < x1)");
        opt.box = b;
    }
    stability::routh_options ro;
    ro.steps = false;
    core::tf_result tf = core::analyze_tf(g, ctx);
    bool polynomial = tf.g.den.degree() == 0;
    stability::routh_result r = polynomial
                                    ? stability::analyze_routh(g, ctx, ro)
                                    : stability::analyze_stability(g, 1, false, ctx, ro, cancelled);
    GiNaC::ex p = r.polynomial.to_expr(ctx.s());
    if (!two) return render::plot::gain_axis_figure(r, opt);
    // the polynomial with its denominators cleared (they do not depend on s)
    GiNaC::ex pn = GiNaC::numer(GiNaC::normal(p));
    return render::plot::region_figure(pn, ctx.s(), x, y, &r, opt);
}

// The engine's results a frequency picture is laid out from (stable addresses).
struct frequency_results {
    std::list<frequency::open_loop> loops;
    std::list<frequency::phase_function> phases;
    std::list<frequency::margins_result> margins;
    std::list<frequency::nyquist_result> nyquist;
};

// Each analysis names its own frequency variable ω (omega_symbol refuses a second one), so
// each runs in a copy of the context (the copies share s and the parameters).
render::plot::frequency_system frequency_system_of(const system_in& s, const std::string& kind,
                                                   const core::context& ctx, frequency_results& r) {
    render::plot::frequency_system fs;
    fs.label = s.label;
    fs.expression = core::to_text(s.g);
    frequency::loop_options lo;
    lo.command = "plot " + kind;
    lo.require_proper = false; // an improper loop has a Bode diagram, not margins
    lo.allow_gain = false;
    r.loops.push_back(frequency::make_open_loop(s.g, GiNaC::ex(1), ctx, lo));
    fs.loop = &r.loops.back();
    render::svg::chart marked;
    marked.markup = true;
    std::string who = s.label == "G(s)" ? "" : render::svg::plain_text(marked, s.label) + ": ";
    try {
        core::context mctx = ctx;
        r.margins.push_back(
            frequency::analyze_margins(s.g, GiNaC::ex(1), mctx, frequency::margins_options{}));
        fs.margins = &r.margins.back();
        fs.phase = &r.margins.back().phase;
    } catch (const unsupported_error& e) {
        fs.notes.push_back(who + "no margins marked (" + e.what() + ")");
    }
    if (!fs.phase) {
        core::context pctx = ctx;
        GiNaC::ex omega = frequency::omega_symbol(pctx);
        r.phases.push_back(frequency::continuous_phase(r.loops.back(), omega, pctx));
        fs.phase = &r.phases.back();
    }
    try {
        core::context nctx = ctx;
        r.nyquist.push_back(
            frequency::analyze_nyquist(s.g, GiNaC::ex(1), nctx, frequency::nyquist_options{}));
        fs.nyquist = &r.nyquist.back();
    } catch (const unsupported_error& e) {
        if (kind == "nyquist") fs.notes.push_back(who + "no encirclement count (" + e.what() + ")");
    }
    return fs;
}

// The straight-line asymptotes of `bode` (frequency/bode.h) as pieces to draw; none when
// the construction does not apply (the figure says nothing of them then).
void add_asymptotes(render::plot::frequency_system& fs, const system_in& s, core::context& ctx) {
#ifdef SDOMAIN_PLOT_BODE_ASYMPTOTES
    frequency::bode_result b;
    try {
        b = frequency::analyze_bode(s.g, ctx, false);
    } catch (const unsupported_error&) {
        return;
    } catch (const input_error&) {
        return;
    }
    const double inf = std::numeric_limits<double>::infinity();
    auto value = [](const GiNaC::ex& e) { return render::plot::complex_value(e).real(); };
    for (const auto& m : b.magnitude) {
        render::plot::asymptote_piece p;
        p.omega0 = value(m.from);
        p.omega1 = m.to_infinite ? inf : value(m.to);
        p.slope = m.slope;
        if (m.from_db_known && p.omega0 > 0) {
            p.omega_ref = p.omega0;
            p.value_ref = m.from_db;
        } else if (m.to_db_known && !m.to_infinite) {
            p.omega_ref = p.omega1;
            p.value_ref = m.to_db;
        } else if (!(p.omega0 > 0) && b.low_db_known) {
            p.omega_ref = 1; // the low-frequency line: 20 log10 |K_B| at ω = 1
            p.value_ref = b.low_db_at_1;
        } else {
            fs.magnitude_asymptotes.clear();
            break;
        }
        fs.magnitude_asymptotes.push_back(p);
    }
    if (!b.delay.is_zero()) return; // the straight-line phase leaves the delay's −ωT out
    for (const auto& ph : b.phase) {
        if (ph.jump) continue; // the pieces either side meet in a vertical step
        render::plot::asymptote_piece p;
        p.omega0 = value(ph.from);
        p.omega1 = ph.to_infinite ? inf : value(ph.to);
        p.slope = ph.slope_value;
        if (p.omega0 > 0) {
            p.omega_ref = p.omega0;
            p.value_ref = ph.from_phase_value;
        } else if (!ph.to_infinite) {
            p.omega_ref = p.omega1;
            p.value_ref = ph.to_phase_value;
        } else {
            p.value_ref = ph.from_phase_value;
            p.slope = 0;
        }
        fs.phase_asymptotes.push_back(p);
    }
#else
    (void)fs;
    (void)s;
    (void)ctx;
#endif
}

double positive_option(invocation& inv, const char* name, core::context& ctx,
                       const char* what_it_is) {
    if (!inv.has(name)) return 0;
    std::string what = std::string("--") + name;
    double v = number_of(parse_constant(inv.value(name), ctx, what), what);
    if (!(v > 0) || v > 1e12) throw input_error(what + ": " + what_it_is);
    return v;
}

render::plot::figure frequency_plot(invocation& inv, const std::string& kind, core::context& ctx,
                                    std::vector<std::string>& notes) {
    std::string family_title;
    std::vector<system_in> systems =
        read_systems(inv, 1, ctx, transfer_function_options(), notes, family_title);
    apply_assumptions(inv, ctx);
    render::plot::frequency_plot_options opt;
    opt.omega_min = positive_option(inv, "omega-min", ctx, "a positive frequency (rad/s)");
    opt.omega_max = positive_option(inv, "omega-max", ctx, "a positive frequency (rad/s)");
    opt.radius = positive_option(inv, "radius", ctx, "a positive radius");
    if (opt.omega_min > 0 && opt.omega_max > 0 && !(opt.omega_min < opt.omega_max))
        throw input_error("--omega-min must be below --omega-max");
    opt.asymptotes = !inv.has("no-asymptotes");
    opt.margins = !inv.has("no-marks");
    opt.title = inv.value("title");
    if (opt.title.empty()) {
        std::string what = kind == "bode"      ? "Bode diagram"
                           : kind == "nyquist" ? "Nyquist diagram"
                                               : "Nichols chart";
        if (!family_title.empty())
            opt.title = what + "s of " + family_title;
        else if (systems.size() == 1)
            opt.title = what + " of " + render::plot::math_markup(systems[0].g);
        else
            opt.title = what + "s";
    }
    for (const auto& s : systems) require_numeric(s, ctx);
    frequency_results results;
    std::vector<render::plot::frequency_system> in;
    for (const auto& s : systems) {
        in.push_back(frequency_system_of(s, kind, ctx, results));
        if (kind == "bode" && opt.asymptotes) add_asymptotes(in.back(), s, ctx);
    }
    if (kind == "bode") return render::plot::bode_figure(in, opt);
    if (kind == "nyquist") return render::plot::nyquist_figure(in, opt);
    return render::plot::nichols_figure(in, opt);
}

bool ends_with(const std::string& file, const std::string& e) {
    return file.size() >= e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0;
}

// Write the SVG to `file`, or a PNG or PDF made from it by rsvg-convert (librsvg).
void write_picture(const std::string& file, const std::string& svg, double width) {
    if (ends_with(file, ".svg")) {
        std::ofstream o(file, std::ios::binary);
        if (!o) throw input_error("-o: cannot write " + file);
        o << svg;
        if (!o) throw input_error("-o: cannot write " + file);
        return;
    }
    bool pdf = ends_with(file, ".pdf");
    if (!pdf && !ends_with(file, ".png"))
        throw input_error("-o: the file name ends in .svg, .png or .pdf, not '" + file + "'");
    const std::string what = pdf ? "PDF" : "PNG";
    if (std::system("command -v rsvg-convert >/dev/null 2>&1") != 0)
        throw unsupported_error(
            what + " output needs rsvg-convert (Debian package librsvg2-bin), which is not "
                   "installed; write FILE.svg instead");
    char tmpl[] = "/tmp/sdomain-plot-XXXXXX";
    int fd = mkstemp(tmpl);
    if (fd < 0) throw unsupported_error(what + " output: cannot create a temporary file");
    close(fd);
    std::string tmp = tmpl;
    {
        std::ofstream o(tmp, std::ios::binary);
        o << svg;
    }
    auto quote = [](const std::string& s) {
        std::string q = "'";
        for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    };
    std::ostringstream cmd;
    // PNG: the chart's width in pixels on white; PDF: vector, the page the chart's size
    if (pdf)
        cmd << "rsvg-convert -f pdf -o " << quote(file) << " " << quote(tmp) << " 2>/dev/null";
    else
        cmd << "rsvg-convert -b white -w " << static_cast<int>(width) << " -o " << quote(file)
            << " " << quote(tmp) << " 2>/dev/null";
    int rc = std::system(cmd.str().c_str());
    std::remove(tmp.c_str());
    if (rc != 0) throw input_error("-o: rsvg-convert could not write " + file);
}

// What `plot -o FILE` says it did: one line ("wrote l.svg: root locus of K/(s(s+1)(s+2))"),
// then the notes, one a line; --steps gives the whole report of the figure instead.
std::string written_line(const render::plot::figure& f, const std::string& file) {
    std::string title = render::svg::plain_text(f.chart, f.chart.title);
    if (!title.empty() && title[0] >= 'A' && title[0] <= 'Z' &&
        !(title.size() > 1 && title[1] >= 'A' && title[1] <= 'Z'))
        title[0] = static_cast<char>(title[0] - 'A' + 'a');
    std::string out = "wrote " + file + (title.empty() ? "" : ": " + title) + "\n";
    for (const auto& n : f.notes) out += "note: " + n + "\n";
    return out;
}

int run_plot(invocation& inv) {
    const std::string kind = inv.args[0];
    if (kind != "step" && kind != "impulse" && kind != "ramp" && kind != "pzmap" &&
        kind != "locus" && kind != "region" && !frequency_kind(kind))
        throw input_error("plot: unknown plot kind '" + kind + "' (one of " + kinds + ")");
    if (inv.args.size() < 2)
        throw input_error("plot " + kind + " needs a system: sdomain plot " + kind +
                          " G -o FILE.svg");
    bool response_kind = kind == "step" || kind == "impulse" || kind == "ramp";
    auto only = [&](const char* opt, bool ok, const char* where) {
        if (inv.has(opt) && !ok)
            throw input_error(std::string("--") + opt + " applies to " + where + " plots only");
    };
    only("band", kind == "step", "step");
    only("envelope", kind == "step", "step");
    only("no-marks", kind == "step" || frequency_kind(kind), "step, bode, nyquist and nichols");
    only("tmax", response_kind, "step, impulse and ramp");
    only("family", response_kind || kind == "pzmap" || frequency_kind(kind),
         "step, impulse, ramp, pzmap, bode, nyquist and nichols");
    only("omega-min", frequency_kind(kind), "bode, nyquist and nichols");
    only("omega-max", frequency_kind(kind), "bode, nyquist and nichols");
    only("no-asymptotes", kind == "bode", "bode");
    only("radius", kind == "nyquist", "nyquist");
    only("zeta-lines", kind == "pzmap", "pzmap");
    only("wn-circles", kind == "pzmap", "pzmap");
    only("grid", kind == "pzmap", "pzmap");
    only("gain", kind == "locus", "locus");
    only("negative", kind == "locus", "locus");
    only("kmax", kind == "locus", "locus");
    only("zeta", kind == "locus", "locus");
    for (const char* spec : {"mp", "ts", "tp", "tr"})
        only(spec, kind == "step" && inv.args.size() == 2, "step (one system)");
    only("x", kind == "region", "region");
    only("y", kind == "region", "region");
    only("box", kind == "region", "region");
    if (inv.has("o") && inv.has("output"))
        throw input_error("-o and --output name the same file: give one");
    std::string file = inv.has("o") ? inv.value("o") : inv.value("output");
    core::context ctx;
    std::vector<std::string> notes;
    render::plot::figure f;
    if (response_kind)
        f = response_plot(inv, kind, ctx, notes);
    else if (kind == "pzmap")
        f = pzmap_plot(inv, ctx, notes);
    else if (kind == "locus")
        f = locus_plot(inv, ctx, notes);
    else if (frequency_kind(kind))
        f = frequency_plot(inv, kind, ctx, notes);
    else
        f = region_plot(inv, ctx, notes);
    f.notes.insert(f.notes.begin(), notes.begin(), notes.end());
    bool words = inv.out.fmt == render::format::text || inv.out.fmt == render::format::markdown ||
                 inv.out.fmt == render::format::latex;
    if (!file.empty()) {
        write_picture(file, render::plot::figure_svg(f), render::plot::figure_width(f));
        if (words && !inv.out.steps) return emit(inv, written_line(f, file));
    } else if (words) {
        // no file: the SVG itself on stdout is what a pipeline wants
        return emit(inv, render::plot::figure_svg(f));
    }
    return emit(inv, render::plot::render_figure(f, inv.out, file));
}

const bool registered = register_command({
    "plot",
    "pictures: step/impulse/ramp responses with specs, pole-zero maps, root loci, stability "
    "regions, Bode, Nyquist and Nichols diagrams",
    "plot step|impulse|ramp|pzmap|locus|region|bode|nyquist|nichols ARG... "
    "[-o FILE.svg|FILE.png|FILE.pdf]",
    "plot step G [G2 ...]       unit-step responses from the closed form; one system shows c(oo),\n"
    "                           the +-2% band (--band 5), td, tr, tp with Mp and ts\n"
    "plot impulse|ramp G ...    impulse / ramp responses\n"
    "plot pzmap G [G2 ...]      poles (x) and zeros (o); --zeta-lines 0.2,0.5 --wn-circles 1,2\n"
    "                           (or 'auto'), --grid for both\n"
    "plot locus GH              traced branches, poles, zeros, asymptotes, break points and jw\n"
    "                           crossings with their gains, arrows for increasing K\n"
    "plot region POLY|G [--x K1 --y K2] [--box x0,x1,y0,y1]\n"
    "                           D-decomposition: real-, complex- and infinite-root boundaries,\n"
    "                           the stable set shaded, each region labelled with its RHP roots;\n"
    "                           one parameter: the gain axis with the stable intervals\n"
    "plot bode G [G2 ...]       |G(jw)| in dB over the continuous phase on a log-w axis, the\n"
    "                           asymptotes dashed, GM at each phase crossover, PM at each gain\n"
    "                           crossover (--no-marks: none); --omega-min/--omega-max\n"
    "plot nyquist G [G2 ...]    G(jw) for w from -oo to oo (w < 0 dashed) with arrows, -1, the\n"
    "                           unit circle, the real-axis crossings, the arcs at infinity of\n"
    "                           the indentations around poles on the jw axis; N, P, Z;\n"
    "                           --radius R: the disc drawn (zoom in on -1)\n"
    "plot nichols G [G2 ...]    dB against the phase, the critical point (-180 deg, 0 dB)\n"
    "G with a parameter: --subs NAME=VALUE, or --family \"zeta=0.1,0.2,...,1\" (one curve per "
    "value).\n"
    "-o FILE.svg writes SVG; FILE.png and FILE.pdf go through rsvg-convert (librsvg2-bin), and\n"
    "one line says what was written (--steps: the figure's facts and marks as a report).\n"
    "Without -o the SVG goes to stdout (text format); --format json|csv gives the figure's data.\n"
    "examples: sdomain plot step \"4/(s^2+2*s+4)\" -o step.svg\n"
    "          sdomain plot step \"1/(s^2+2*zeta*s+1)\" --family \"zeta=0.1,0.2,...,1\" -o "
    "family.svg\n"
    "          sdomain plot region \"s^4+K2*s^3+(2+K1)*s^2+K2*s+K1\" --x K1 --y K2 -o region.png\n"
    "          sdomain plot bode \"K/(s*(s+1)*(s+2))\" --family \"K=1,2,5\" -o bode.png\n"
    "          sdomain plot nyquist \"1/(s*(s^2+4))\" -o nyquist.svg",
    {
        {"o", "FILE", "the picture: FILE.svg, FILE.png or FILE.pdf"},
        {"output", "FILE", "the same as -o"},
        {"title", "TEXT", "the title (default: from the system)"},
        {"subs", "NAME=VALUE", "give a parameter a value", true},
        {"family", "NAME=V1,V2,...",
         "one curve per value of the parameter ('...' continues a progression)"},
        {"band", "2|5", "step: the settling band in percent (default 2)"},
        {"envelope", "", "step: the envelope 1 +- e^(-zeta wn t)/sqrt(1-zeta^2) (second order)"},
        {"no-marks", "", "step: no td, tr, tp, ts markers; bode/nyquist/nichols: no margins"},
        {"tmax", "T", "step/impulse/ramp: the time span"},
        {"omega-min", "W", "bode/nyquist/nichols: the lowest frequency (rad/s)"},
        {"omega-max", "W", "bode/nyquist/nichols: the highest frequency (rad/s)"},
        {"no-asymptotes", "", "bode: no straight-line asymptotes"},
        {"radius", "R", "nyquist: the disc drawn (the arcs at infinity on its edge)"},
        {"zeta-lines", "Z1,Z2,...|auto", "pzmap: lines of constant damping"},
        {"wn-circles", "W1,W2,...|auto", "pzmap: circles of constant natural frequency"},
        {"grid", "", "pzmap: default zeta lines and wn circles"},
        {"gain", "NAME", "locus: the gain symbol (default K)"},
        {"negative", "", "locus: the complementary locus (K < 0)"},
        {"kmax", "K", "locus: end of the traced gain range"},
        {"zeta", "Z", "locus: draw the zeta-ray and mark the gains where the locus meets it"},
        {"mp", "X", "step: mark the overshoot limit (10% or 0.1), met or not"},
        {"ts", "T", "step: mark the settling-time limit, met or not"},
        {"tp", "T", "step: mark the peak-time limit, met or not"},
        {"tr", "T", "step: mark the rise-time limit, met or not"},
        {"x", "NAME", "region: the parameter on the horizontal axis"},
        {"y", "NAME", "region: the parameter on the vertical axis"},
        {"box", "x0,x1,y0,y1", "region: the part of the plane drawn (one parameter: x0,x1)"},
    },
    1,
    1 + render::plot::max_systems,
    run_plot,
});

} // namespace
} // namespace sdomain::cli
