// Transfer functions for Python (sdomain.TransferFunction). Python keeps the canonical
// text of the normalised G(s) (core::fraction_text of N and D, times exp(-T*s) when
// delayed); every call parses what it needs in a fresh context under the engine lock and
// returns plain values. Combinations (G*H, feedback(G, H), ...) are written by the package
// as one expression over the operands' texts, so the engine's parser builds and
// normalises them in one context and one call, and records what cancels (hidden modes).
#include "cli/common.h"
#include "core/assumptions.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/sign.h"
#include "core/transfer_function.h"
#include "laplace/ode.h"
#include "python/binding.h"
#include "stability/hidden_modes.h"

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <cmath>
#include <complex>
#include <map>
#include <string>
#include <vector>

namespace py = pybind11;

namespace sdomain::python {

namespace {

using GiNaC::ex;

// Parse a transfer function (parameters created in name order first).
core::parsed parse_tf(const std::string& text, core::context& ctx, bool track = false) {
    create_parameters_in_name_order(text, ctx);
    core::parse_options opt = cli::transfer_function_options();
    opt.track_cancellations = track;
    return core::parse(text, ctx, opt);
}

void add_assumptions(core::context& ctx, const std::vector<std::string>& assume) {
    for (const auto& a : assume) core::add_assumption(ctx, a);
}

// G with each named parameter replaced by its value (a constant's text).
ex substitute(ex g, core::context& ctx, const std::map<std::string, std::string>& values) {
    cli::substitute_values(ctx, {values.begin(), values.end()}, {&g}, "subs");
    return g;
}

// A denominator whose leading coefficient has no known sign (-T*s + 1, T unknown) keeps the
// sign GiNaC's normal form gave it, which follows its internal (hash) order and so varies
// with the process's history. Made to read with a leading plus (to_text decides that
// deterministically: a sum and its negation never both lead positive), the text of G is a
// function of G alone, and equal functions hash equal.
void canonical_sign(core::rational_function& rf, const core::context& ctx) {
    if (rf.den.is_rational()) return; // monic already
    core::sign sg = core::sign_of(rf.den.leading(), ctx);
    if (sg == core::sign::positive || sg == core::sign::nonnegative || sg == core::sign::negative ||
        sg == core::sign::nonpositive)
        return; // decided: the engine made it positive
    if (core::to_text(rf.den.leading()).rfind('-', 0) == 0) {
        rf.num = rf.num * ex(-1);
        rf.den = rf.den * ex(-1);
    }
}

std::string tf_text(const core::rational_function& rf, const ex& s) {
    std::string t = core::fraction_text(rf.num.to_expr(s), rf.den.to_expr(s));
    if (!rf.delay.is_zero()) t += "*" + core::to_text(GiNaC::exp(-rf.delay * s));
    return t;
}

std::vector<std::string> coefficient_texts(const core::poly& p) {
    std::vector<std::string> out;
    for (const auto& c : p.coeffs()) out.push_back(core::to_text(c));
    if (out.empty()) out.push_back("0");
    return out;
}

py::dict hidden_modes_dict(const std::vector<core::hidden_mode>& modes) {
    py::list out;
    for (const auto& m : modes) {
        py::dict d;
        d["factor"] = core::to_text(m.c.factor);
        d["multiplicity"] = m.c.multiplicity;
        d["where"] = core::prose_text(m.c.where);
        py::list roots;
        for (const auto& r : m.roots.roots)
            for (int k = 0; k < r.multiplicity; ++k) roots.append(core::to_text(r.value));
        d["roots"] = roots;
        d["stable"] = m.stable ? py::object(py::bool_(*m.stable)) : py::object(py::none());
        d["note"] = core::prose_text(core::hidden_mode_note(m));
        out.append(d);
    }
    py::dict d;
    d["hidden_modes"] = out;
    return d;
}

/// Normalise G (text, or an ODE with `ode`), with assumptions and substitutions: a dict
/// {text, num, den, delay, symbols, order, relative_degree, type, hidden_modes}.
py::dict tf_make(const std::string& text, const std::vector<std::string>& assume,
                 const std::map<std::string, std::string>& subs, bool ode) {
    engine_lock lock;
    core::context ctx;
    ex g;
    std::vector<core::cancellation> cancelled;
    if (ode) {
        g = laplace::ode_transfer_function(text, ctx).tf;
    } else {
        core::parsed p = parse_tf(text, ctx, true);
        g = p.value;
        cancelled = p.cancellations;
    }
    add_assumptions(ctx, assume);
    g = substitute(g, ctx, subs);
    const ex& s = ctx.s();
    core::rational_function rf = core::make_rational_function(g, ctx);
    canonical_sign(rf, ctx);
    if (ode && !rf.cancelled.is_equal(1)) {
        // the ODE's own common factor: a mode of the equation the ratio Y/U does not show
        core::cancellation c;
        c.factor = rf.cancelled;
        c.where = "between the two sides of the ODE";
        cancelled.push_back(c);
    }
    py::dict d = hidden_modes_dict(stability::classify_hidden_modes(cancelled, ctx));
    d["text"] = tf_text(rf, s);
    d["num"] = coefficient_texts(rf.num);
    d["den"] = coefficient_texts(rf.den);
    d["delay"] = rf.delay.is_zero() ? std::string() : core::to_text(rf.delay);
    std::vector<std::string> symbols;
    for (const auto& p : ctx.parameters_in(rf.to_expr(s))) symbols.push_back(core::to_text(p));
    d["symbols"] = symbols;
    d["order"] = rf.den.degree();
    d["relative_degree"] = rf.num.is_zero() ? 0 : rf.den.degree() - rf.num.degree();
    d["type"] = rf.den.zero_root_multiplicity();
    d["zero"] = rf.num.is_zero();
    return d;
}

py::list roots_list(const core::root_set& rs, const core::context& ctx) {
    py::list out;
    for (const auto& r : rs.roots) {
        py::dict d;
        d["value"] = core::to_text(r.value);
        d["exact"] = r.exact;
        d["multiplicity"] = r.multiplicity;
        std::vector<std::string> symbols;
        for (const auto& p : ctx.parameters_in(r.value)) symbols.push_back(core::to_text(p));
        d["symbols"] = symbols;
        if (r.has_approx) {
            d["approx"] = r.approx;
        } else {
            ex v = r.value.evalf();
            if (GiNaC::is_a<GiNaC::numeric>(v)) {
                const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
                d["approx"] =
                    std::complex<double>(GiNaC::real(n).to_double(), GiNaC::imag(n).to_double());
            } else {
                d["approx"] = py::none(); // parametric root
            }
        }
        out.append(d);
    }
    return out;
}

py::list unsolved_list(const core::root_set& rs) {
    py::list out;
    for (const auto& f : rs.factors)
        if (!f.solved) out.append(py::make_tuple(core::to_text(f.expr), f.multiplicity));
    return out;
}

/// Poles, zeros and the DC gain (analyze_tf): {poles, zeros, poles_unsolved,
/// zeros_unsolved, dc_gain ("oo" for a pole at 0), proper, strictly_proper}.
py::dict tf_roots(const std::string& text, const std::vector<std::string>& assume) {
    engine_lock lock;
    core::context ctx;
    ex g = parse_tf(text, ctx).value;
    add_assumptions(ctx, assume);
    core::tf_result r = core::analyze_tf(g, ctx);
    py::dict d;
    d["poles"] = roots_list(r.poles, ctx);
    d["zeros"] = roots_list(r.zeros, ctx);
    d["poles_unsolved"] = unsolved_list(r.poles);
    d["zeros_unsolved"] = unsolved_list(r.zeros);
    d["dc_gain"] = r.dc_gain_infinite ? std::string("oo") : core::to_text(r.dc_gain);
    d["proper"] = r.proper;
    d["strictly_proper"] = r.strictly_proper;
    return d;
}

/// $G(s) = ...$ body: N/D as a fraction (times the delay).
std::string tf_latex(const std::string& text) {
    engine_lock lock;
    core::context ctx;
    ex g = parse_tf(text, ctx).value;
    core::rational_function rf = core::make_rational_function(g, ctx);
    canonical_sign(rf, ctx);
    const ex& s = ctx.s();
    std::string t = core::fraction_latex(rf.num.to_expr(s), rf.den.to_expr(s));
    if (!rf.delay.is_zero()) t += " " + core::to_latex(GiNaC::exp(-rf.delay * s));
    return t;
}

// The complex value of a numeric expression; input_error naming the symbols otherwise.
std::complex<double> complex_value(const ex& e, const core::context& ctx) {
    ex v = e.evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) {
        std::string list;
        for (const auto& p : ctx.parameters_in(v))
            list += (list.empty() ? "" : ", ") + core::to_text(p);
        throw input_error("G(s) has symbols without values: " +
                          (list.empty() ? core::to_text(v) : list));
    }
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
    return {GiNaC::real(n).to_double(), GiNaC::imag(n).to_double()};
}

/// G(s0) with the parameters given values (texts of constants); a pole gives inf.
std::complex<double> tf_eval(const std::string& text, std::complex<double> s0,
                             const std::map<std::string, std::string>& subs) {
    if (!std::isfinite(s0.real()) || !std::isfinite(s0.imag()))
        throw input_error("G(s) is evaluated at a finite s only");
    engine_lock lock;
    core::context ctx;
    ex g = substitute(parse_tf(text, ctx).value, ctx, subs);
    core::rational_function rf = core::make_rational_function(g, ctx);
    ex at = GiNaC::numeric(s0.real()) + GiNaC::numeric(s0.imag()) * GiNaC::I;
    std::complex<double> n = complex_value(rf.num.eval(at), ctx);
    std::complex<double> d = complex_value(rf.den.eval(at), ctx);
    std::complex<double> delay = complex_value(GiNaC::exp(-rf.delay * at), ctx);
    if (d == 0.0) return {n == 0.0 ? std::nan("") : HUGE_VAL, 0.0};
    return n / d * delay;
}

/// G1 = G2 exactly (G1 - G2 normalises to 0).
bool tf_equal(const std::string& a, const std::string& b) {
    engine_lock lock;
    core::context ctx;
    ex ga = parse_tf(a, ctx).value;
    ex gb = parse_tf(b, ctx).value;
    return GiNaC::normal(ga - gb).is_zero();
}

void bind(py::module_& m) {
    m.def("tf_make", &tf_make, py::arg("text"), py::arg("assume"), py::arg("subs"), py::arg("ode"),
          "Normalise a transfer function: dict of text, num, den, delay, symbols, order, type, "
          "relative_degree, hidden_modes.");
    m.def("tf_roots", &tf_roots, py::arg("text"), py::arg("assume"),
          "Poles, zeros (dicts value/exact/multiplicity/approx), DC gain of G.");
    m.def("tf_latex", &tf_latex, py::arg("text"), "N(s)/D(s) in LaTeX.");
    m.def("tf_eval", &tf_eval, py::arg("text"), py::arg("s"), py::arg("subs"),
          "G(s) at a complex s.");
    m.def("tf_equal", &tf_equal, py::arg("a"), py::arg("b"), "G1 - G2 normalises to 0.");
}

const bool registered = register_binding(&bind);

} // namespace
} // namespace sdomain::python
