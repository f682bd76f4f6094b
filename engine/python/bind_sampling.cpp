// Sampled data as numpy arrays (issue 18 item 3): a time response compiled once into its
// modes and sampled straight into numpy buffers, the root-locus branches of the engine's
// trace, and what the frequency response needs to be evaluated at numpy frequencies.
//
// The compile/trace functions read the system in a fresh context under the engine lock and
// return plain numbers (no GiNaC object outlives the call). `ModeSum` holds a
// response::mode_sum, which is complex doubles only: sampling it takes no engine lock and
// runs with the GIL released.
//
// Errors: the engine's exceptions are caught here and returned as {"error_status": 2 or 3
// or 1, "error": "message (column N)"}; sdomain/_sampling.py raises the package's
// ParseError / Unsupported / InternalError from them (through _core._raise).
#include "cli/command.h"
#include "cli/common.h"
#include "core/deadline.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "frequency/freq.h"
#include "locus/locus.h"
#include "python/binding.h"
#include "response/signals.h"
#include "response/time_response.h"

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <functional>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace py = pybind11;

namespace sdomain::python {
namespace {

using real_array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// ---- errors ------------------------------------------------------------------------------

py::dict error_dict(int status, const std::string& message) {
    py::dict d;
    d["error_status"] = status;
    d["error"] = message;
    return d;
}

/// Runs `body` (which touches the engine) under the engine lock, turning the engine's
/// exceptions into the error dict the .py side raises from.
py::dict guarded(const std::function<py::dict()>& body) {
    engine_lock lock;
    try {
        return body();
    } catch (const input_error& e) {
        return error_dict(2, describe(e));
    } catch (const unsupported_error& e) {
        return error_dict(3, describe(e));
    } catch (const core::time_limit_error& e) {
        return error_dict(3, e.what());
    } catch (const std::bad_alloc&) {
        return error_dict(3, "out of memory (the problem is too large)");
    } catch (const py::error_already_set&) {
        throw; // Python's own error (a MemoryError building the result): not the engine's
    } catch (const std::exception& e) {
        return error_dict(1, std::string("internal error: ") + e.what() +
                                 " (please report this as a bug)");
    }
}

/// An invocation carrying the options the CLI helpers read (--subs, --assume).
cli::invocation make_invocation(const std::vector<std::string>& subs,
                                const std::vector<std::string>& assume) {
    cli::invocation inv;
    if (!subs.empty()) inv.values["subs"] = subs;
    inv.assumptions = assume;
    return inv;
}

std::vector<double> to_doubles(const core::qpoly& p) {
    std::vector<double> v;
    for (const auto& c : p.coeffs()) v.push_back(c.to_double());
    return v;
}

// ---- the time response ----------------------------------------------------------------------

/// The modes of c(t) and e(t) as a Python value: rows (c, p, k, weight, delay).
py::list terms_list(const response::mode_sum& m) {
    py::list out;
    for (const auto& t : m.terms()) out.append(py::make_tuple(t.c, t.p, t.k, t.weight, t.delay));
    return out;
}

py::list impulses_list(const laplace::compiled_modes& m) {
    py::list out;
    for (const auto& i : m.impulses) out.append(py::make_tuple(i.order, i.coefficient, i.delay));
    return out;
}

/// What compile_response keeps of the analysis: text and numbers only.
struct compiled_system {
    std::string G, c_text, e_text, compile_error;
    std::vector<std::string> parameters;
    bool cases = false, compiled = false;
    double tmax = 0;
    response::compiled_response m; ///< complex doubles (when `compiled`)
};

/// The engine's part of compile_response (no Python object: run with the GIL released).
compiled_system compile_system(const std::string& g_text, const std::string& input,
                               const std::vector<std::string>& subs,
                               const std::vector<std::string>& assume) {
    core::context ctx;
    cli::invocation inv = make_invocation(subs, assume);
    GiNaC::ex g = cli::parse_argument(g_text, ctx, cli::transfer_function_options());
    response::input_signal in = cli::read_input_option(input, ctx);
    cli::apply_subs(inv, ctx, {&g});
    cli::apply_assumptions(inv, ctx);
    response::response_options ro;
    ro.steps = false;
    response::response_result r = response::analyze_response(g, in, ctx, ro);
    compiled_system cs;
    cs.G = core::to_text(g);
    for (const auto& p : r.parameters) cs.parameters.push_back(core::to_text(p));
    cs.cases = !r.has_result;
    cs.tmax = response::default_tmax(r);
    if (cs.cases || !cs.parameters.empty()) return cs;
    try {
        cs.m = response::compile_response(r);
        cs.compiled = true;
    } catch (const unsupported_error& e) {
        // the report exists (the CLI gives it); only the samples are refused
        cs.compile_error = describe(e);
        return cs;
    }
    cs.c_text = core::to_text(r.c_t);
    cs.e_text = core::to_text(r.e_t);
    return cs;
}

/// response G --input SIGNAL, compiled for sampling. Returns the canonical text of G (after
/// --subs: what the CLI renders the report of), and either the compiled modes or why there
/// are none ("parameters": the names left; "cases": the answer is split; "compile_error").
py::dict compile_response(const std::string& g_text, const std::string& input,
                          const std::vector<std::string>& subs,
                          const std::vector<std::string>& assume) {
    return guarded([&] {
        compiled_system cs;
        {
            py::gil_scoped_release release; // the analysis touches no Python object
            cs = compile_system(g_text, input, subs, assume);
        }
        py::dict d;
        d["G"] = cs.G;
        d["parameters"] = cs.parameters;
        d["cases"] = cs.cases;
        d["tmax"] = cs.tmax;
        if (!cs.compile_error.empty()) d["compile_error"] = cs.compile_error;
        if (!cs.compiled) return d;
        const response::compiled_response& m = cs.m;
        d["c"] = terms_list(m.c);
        d["e"] = terms_list(m.e);
        d["c_impulses"] = impulses_list(m.output);
        d["e_impulses"] = impulses_list(m.error);
        d["c_text"] = cs.c_text;
        d["e_text"] = cs.e_text;
        d["final_value"] = m.has_final_value ? py::object(py::float_(m.final_value)) : py::none();
        d["final_error"] = m.has_final_error ? py::object(py::float_(m.final_error)) : py::none();
        return d;
    });
}

/// A mode sum built from the rows terms_list gives (plain numbers: safe to keep in Python).
response::mode_sum mode_sum_from(
    const std::vector<std::tuple<std::complex<double>, std::complex<double>, int, double, double>>&
        rows) {
    laplace::compiled_modes cm;
    for (const auto& [c, p, k, weight, delay] : rows) {
        laplace::mode x;
        x.coefficient = c;
        x.pole = p;
        x.power = k;
        x.conjugate = weight == 2;
        x.delay = delay;
        if (weight != 1 && weight != 2) x.coefficient *= weight; // any other weight: scaled in
        cm.modes.push_back(x);
    }
    return response::mode_sum(cm);
}

/// True when t[i] = t0 + i*dt to within rounding for every i (dt from the end points), the
/// grid the recurrence samples: then the recurrence's values are f at the caller's times
/// (each off by at most a few ulps of t, i.e. |f'| * 1e-15 * |t|).
bool uniform_grid(const double* t, std::size_t n, double& t0, double& dt) {
    if (n < 2) return false;
    t0 = t[0];
    dt = (t[n - 1] - t[0]) / static_cast<double>(n - 1);
    if (!(dt > 0) || !std::isfinite(dt) || !std::isfinite(t0)) return false;
    // np.linspace computes t0 + i*step (and sets the last point); arange t0 + i*step: both
    // within a few ulps of the largest |t|
    double tol =
        16 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t[0]), std::abs(t[n - 1]));
    for (std::size_t i = 0; i < n; ++i)
        if (!(std::abs(t[i] - (t0 + dt * static_cast<double>(i))) <= tol)) return false;
    return true;
}

/// The recurrence block by block, as the CLI's --format csv samples (block t0 + first*dt,
/// same block size: the same numbers for the same grid): each block's output stays in the
/// cache while every mode adds into it (one pass over 8 MB per mode would be bound by memory).
void sample_blocks(const response::mode_sum& m, double t0, double dt, std::size_t n, double* out) {
    constexpr std::size_t block = 8192; // cmd_response.cpp's block
    for (std::size_t first = 0; first < n; first += block)
        m.sample(t0 + dt * static_cast<double>(first), dt, std::min(block, n - first), out + first);
}

/// c(t) and e(t) compiled: complex doubles only (no engine lock needed to sample).
class mode_pair {
public:
    template <class Rows>
    mode_pair(const Rows& c, const Rows& e) : c_(mode_sum_from(c)), e_(mode_sum_from(e)) {}

    /// (c, e) at the times t (any shape): the recurrence when t is a uniform grid, the
    /// closed form per point otherwise.
    py::tuple samples(const real_array& t_in) const {
        real_array t = t_in;
        std::size_t n = static_cast<std::size_t>(t.size());
        // c and e in one (2, n) buffer, handed out as its two rows: one allocation, which
        // glibc keeps in its heap for the next call (two separate 8 MB arrays are returned to
        // the system and faulted in afresh, page by page, every time: most of the cost)
        py::array_t<double> both({static_cast<py::ssize_t>(2), static_cast<py::ssize_t>(n)});
        const double* tp = t.data();
        double* cp = both.mutable_data();
        double* ep = cp + n;
        bool uniform;
        {
            py::gil_scoped_release release; // numbers only: other threads run meanwhile
            double t0 = 0, dt = 0;
            uniform = uniform_grid(tp, n, t0, dt);
            if (uniform) {
                sample_blocks(c_, t0, dt, n, cp);
                sample_blocks(e_, t0, dt, n, ep);
            } else {
                for (std::size_t i = 0; i < n; ++i) {
                    cp[i] = c_.value(tp[i]);
                    ep[i] = e_.value(tp[i]);
                }
            }
        }
        std::vector<py::ssize_t> shape(t.shape(), t.shape() + t.ndim());
        py::object c = both[py::int_(0)].attr("reshape")(shape);
        py::object e = both[py::int_(1)].attr("reshape")(shape);
        return py::make_tuple(c, e, uniform);
    }

private:
    response::mode_sum c_, e_;
};

// ---- the root locus ---------------------------------------------------------------------

py::array_t<std::complex<double>> complex_array(const std::vector<std::complex<double>>& v) {
    py::array_t<std::complex<double>> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

py::array_t<double> real_array_of(const std::vector<double>& v) {
    py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

/// What trace_locus keeps: the trace (complex doubles) and the loop's numeric data.
struct traced_locus {
    locus::trace_result trace;
    locus::locus_problem problem; ///< plain numbers (A, B, poles, zeros, ...)
    bool traced = false;
    std::string G;
};

/// The engine's part of trace_locus (no Python object: run with the GIL released).
traced_locus trace_system(const std::string& g_text, const std::string& gain, bool negative,
                          int steps, const std::string& kmax,
                          const std::vector<std::string>& assume) {
    core::context ctx;
    cli::invocation inv = make_invocation({}, assume);
    try {
        ctx.parameter(gain); // the gain is the first parameter, as cmd_locus.cpp reads it
    } catch (const input_error& e) {
        throw input_error(std::string("--gain: ") + e.what());
    }
    GiNaC::ex g = cli::parse_argument(g_text, ctx, cli::transfer_function_options());
    locus::locus_options opt;
    opt.sign = negative ? -1 : 1;
    if (steps < 1) throw input_error("--samples: at least 1 gain step");
    if (steps > locus::max_locus_steps)
        throw unsupported_error("--samples: " + std::to_string(steps) +
                                " gain steps is above the limit of " +
                                std::to_string(locus::max_locus_steps));
    opt.steps = steps;
    if (!kmax.empty()) {
        core::parse_options po;
        po.where = core::domain::constants;
        GiNaC::ex k = GiNaC::evalf(cli::parse_argument(kmax, ctx, po, nullptr, "--kmax"));
        if (!GiNaC::is_a<GiNaC::numeric>(k) || !GiNaC::ex_to<GiNaC::numeric>(k).is_real() ||
            !GiNaC::ex_to<GiNaC::numeric>(k).is_positive())
            throw input_error(
                "--kmax: the end of the gain range must be a positive number (|K| for --negative)");
        opt.gain_end = GiNaC::ex_to<GiNaC::numeric>(k).to_double();
        if (!std::isfinite(opt.gain_end) || opt.gain_end > 1e100)
            throw unsupported_error("--kmax: " + kmax + " is beyond the range traced (1e100)");
    }
    cli::apply_assumptions(inv, ctx);
    locus::loop_form loop = locus::make_loop(g, ctx, gain);
    locus::root_locus r = locus::analyze_locus(loop, ctx, opt);
    traced_locus t;
    t.trace = std::move(r.trace);
    t.problem = r.problem;
    t.traced = r.traced;
    t.G = core::to_text(g);
    return t;
}

/// locus GH: the engine's traced branches (as `sdomain locus` traces them): gains (signed),
/// points (n_branches x n_gains complex; NaN where a branch has no point), A and B (lowest
/// power first), the open-loop poles and zeros.
py::dict trace_locus(const std::string& g_text, const std::string& gain, bool negative, int steps,
                     const std::string& kmax, const std::vector<std::string>& assume) {
    return guarded([&] {
        traced_locus t;
        {
            py::gil_scoped_release release; // the analysis touches no Python object
            t = trace_system(g_text, gain, negative, steps, kmax, assume);
        }
        const locus::trace_result& tr = t.trace;
        std::size_t nb = tr.branches.size(), np = tr.gains.size();
        py::array_t<std::complex<double>> pts(
            {static_cast<py::ssize_t>(nb), static_cast<py::ssize_t>(np)});
        auto* out = pts.mutable_data();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        py::list from_pole, to_zero, to_infinity;
        for (std::size_t b = 0; b < nb; ++b) {
            const auto& s = tr.branches[b].s;
            for (std::size_t i = 0; i < np; ++i)
                out[b * np + i] = i < s.size() ? s[i] : std::complex<double>(nan, nan);
            from_pole.append(tr.branches[b].from_pole);
            to_zero.append(tr.branches[b].to_zero);
            to_infinity.append(tr.branches[b].to_infinity);
        }
        py::dict d;
        d["traced"] = t.traced;
        d["gains"] = real_array_of(tr.gains);
        d["points"] = pts;
        d["from_pole"] = from_pole;
        d["to_zero"] = to_zero;
        d["to_infinity"] = to_infinity;
        d["A"] = real_array_of(t.problem.A);
        d["B"] = real_array_of(t.problem.B);
        d["poles"] = complex_array(t.problem.poles);
        d["zeros"] = complex_array(t.problem.zeros);
        d["complete"] = tr.complete;
        d["max_residual"] = tr.max_residual;
        d["G"] = t.G;
        return d;
    });
}

// ---- the frequency response -------------------------------------------------------------

/// What compile_freq keeps: L = k*num/den*e^(-Ts) in doubles and the phase's terms.
struct compiled_freq {
    std::string G, gain, phase_note; ///< gain: the symbolic gain's name ("" for none)
    std::vector<double> num, den;    ///< lowest power first
    double delay = 0;
    bool phase_known = true;
    /// (kind, signed multiplicity: + for a zero, the root, the constant of a gain_sign term)
    std::vector<std::tuple<int, int, std::complex<double>, double>> phase_terms;
};

/// The engine's part of compile_freq (no Python object: run with the GIL released).
compiled_freq compile_freq_system(const std::string& g_text, const std::vector<std::string>& subs,
                                  const std::vector<std::string>& assume) {
    core::context ctx;
    cli::invocation inv = make_invocation(subs, assume);
    GiNaC::ex g = cli::parse_argument(g_text, ctx, cli::transfer_function_options());
    cli::apply_subs(inv, ctx, {&g});
    cli::apply_assumptions(inv, ctx);
    frequency::freq_result r = frequency::analyze_freq(g, {}, ctx, false);
    const frequency::open_loop& L = r.loop;
    compiled_freq f;
    f.G = core::to_text(g);
    f.num = to_doubles(L.num);
    f.den = to_doubles(L.den);
    f.delay = L.delay_value;
    if (L.symbolic_gain) f.gain = core::to_text(L.gain);
    f.phase_known = r.phase_known;
    f.phase_note = r.phase_note;
    for (const auto& t : r.phase.terms) {
        int m = (t.zero ? 1 : -1) * t.multiplicity;
        double constant = t.kind == frequency::phase_term::gain_sign ? t.at(0) : 0;
        f.phase_terms.emplace_back(static_cast<int>(t.kind), m, t.approx, constant);
    }
    return f;
}

/// freq G: L = k*num/den*e^(-Ts) in doubles (coefficients lowest power first) and the
/// continuous phase's terms (kind, signed multiplicity, root, constant), as the Bode plot
/// draws the phase.
py::dict compile_freq(const std::string& g_text, const std::vector<std::string>& subs,
                      const std::vector<std::string>& assume) {
    return guarded([&] {
        compiled_freq f;
        {
            py::gil_scoped_release release; // the analysis touches no Python object
            f = compile_freq_system(g_text, subs, assume);
        }
        py::dict d;
        d["G"] = f.G;
        d["num"] = f.num;
        d["den"] = f.den;
        d["delay"] = f.delay;
        d["gain"] = f.gain.empty() ? py::object(py::none()) : py::object(py::str(f.gain));
        d["phase_known"] = f.phase_known;
        d["phase_note"] = f.phase_note;
        d["phase_terms"] = f.phase_terms;
        return d;
    });
}

/// k * N(jw)/D(jw) * e^(-jwT) at every w (Horner's rule in complex doubles; N, D lowest
/// power first), with the GIL released: plain numbers only.
py::array_t<std::complex<double>> freq_values(const std::vector<double>& num,
                                              const std::vector<double>& den, double delay,
                                              double k, const real_array& omega_in) {
    real_array omega = omega_in;
    std::vector<py::ssize_t> shape(omega.shape(), omega.shape() + omega.ndim());
    py::array_t<std::complex<double>> out(shape);
    const double* w = omega.data();
    std::complex<double>* g = out.mutable_data();
    std::size_t n = static_cast<std::size_t>(omega.size());
    {
        py::gil_scoped_release release;
        auto horner = [](const std::vector<double>& c, std::complex<double> z) {
            std::complex<double> v = 0;
            for (std::size_t i = c.size(); i-- > 0;) v = v * z + c[i];
            return v;
        };
        for (std::size_t i = 0; i < n; ++i) {
            std::complex<double> jw(0, w[i]);
            std::complex<double> v = k * horner(num, jw) / horner(den, jw);
            g[i] = delay != 0 ? v * std::exp(-jw * delay) : v;
        }
    }
    return out;
}

void bind(py::module_& m) {
    m.def("compile_response", &compile_response, py::arg("G"), py::arg("input") = "step",
          py::arg("subs") = std::vector<std::string>{},
          py::arg("assume") = std::vector<std::string>{},
          "compile_response(G, input, subs, assume) -> dict: c(t) and e(t) as modes "
          "(c, p, k, weight, delay) for ModeSum, or why not (parameters, cases).");
    using rows =
        std::vector<std::tuple<std::complex<double>, std::complex<double>, int, double, double>>;
    py::class_<mode_pair>(m, "ModePair",
                          "c(t) and e(t) compiled into modes (complex doubles only).")
        .def(py::init<const rows&, const rows&>(), py::arg("c"), py::arg("e"))
        .def("samples", &mode_pair::samples, py::arg("t"),
             "samples(t) -> (c, e, uniform): float64 arrays shaped like t; `uniform` says the "
             "recurrence was used (t a uniform grid).");
    m.def("trace_locus", &trace_locus, py::arg("G"), py::arg("gain") = "K",
          py::arg("negative") = false, py::arg("steps") = 400, py::arg("kmax") = "",
          py::arg("assume") = std::vector<std::string>{},
          "trace_locus(G, gain, negative, steps, kmax, assume) -> dict: gains, points "
          "(n_branches x n_gains complex), A, B, poles, zeros.");
    m.def("freq_values", &freq_values, py::arg("num"), py::arg("den"), py::arg("delay"),
          py::arg("k"), py::arg("omega"),
          "freq_values(num, den, delay, k, omega) -> complex128 array k*N(jw)/D(jw)*exp(-jwT) "
          "(coefficients lowest power first).");
    m.def("compile_freq", &compile_freq, py::arg("G"), py::arg("subs") = std::vector<std::string>{},
          py::arg("assume") = std::vector<std::string>{},
          "compile_freq(G, subs, assume) -> dict: num, den (lowest power first), delay, "
          "symbolic gain, the continuous phase's terms.");
}

const bool registered = register_binding(&bind);

} // namespace
} // namespace sdomain::python
