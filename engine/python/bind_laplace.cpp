// The inverse Laplace transform in-process, built from laplace::inverse_result directly: the
// fields of the CLI's JSON (result, terms, impulses, cases, initial_value, ...) as Python
// values, expressions as canonical text and numbers, no LaTeX (the package computes a LaTeX
// twin only when asked) and no derivation unless steps are requested (then the package uses
// the command itself).
#include "cli/common.h"
#include "core/assumptions.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/refusals.h"
#include "laplace/inverse.h"
#include "python/binding.h"

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <complex>
#include <string>
#include <vector>

namespace py = pybind11;

namespace sdomain::python {
namespace {

using laplace::inverse_result;

// The fields of the CLI's JSON, built from the result; every expression prints through one
// text_session (f(t), then its modes one by one, share their sub-expressions' print work).
struct fields_builder {
    core::text_session text;

    py::object complex_or_none(const GiNaC::ex& e) {
        std::optional<GiNaC::numeric> n = core::numeric_value(e);
        if (!n) return py::none();
        return py::cast(core::to_complex(*n));
    }

    py::list text_list(const std::vector<GiNaC::ex>& es) {
        py::list l;
        for (const auto& e : es) l.append(text(e));
        return l;
    }

    py::list prose_list(const std::vector<std::string>& notes) {
        py::list l;
        for (const auto& n : notes) l.append(core::prose_text(n));
        return l;
    }

    py::list terms(const inverse_result& r) {
        py::list a;
        for (const auto& t : r.terms) {
            py::dict o;
            o["pole"] = text(t.pole);
            o["multiplicity"] = t.multiplicity;
            o["coefficients"] = text_list(t.coefficients);
            o["conjugate"] = t.conjugate;
            o["exact"] = t.exact;
            o["factor"] = text(r.factors[t.factor].factor);
            if (!t.delay.is_zero()) o["delay"] = text(t.delay);
            o["time_function"] = text(t.time_function);
            o["pole_value"] = complex_or_none(t.pole);
            py::list cv;
            for (const auto& c : t.coefficients) cv.append(complex_or_none(c));
            o["coefficient_values"] = cv;
            a.append(o);
        }
        return a;
    }

    py::list impulses(const inverse_result& r) {
        py::list a;
        for (const auto& im : r.impulses) {
            py::dict o;
            o["order"] = im.order;
            o["coefficient"] = text(im.coefficient);
            if (!im.delay.is_zero()) o["delay"] = text(im.delay);
            a.append(o);
        }
        return a;
    }

    void put_theorem(py::dict& d, const char* key, const laplace::theorem_value& v) {
        if (v.applies) {
            d[key] = text(v.value);
        } else {
            d[key] = py::none();
            d[(std::string(key) + "_note").c_str()] = core::prose_text(v.note);
        }
    }

    /// The fields of one leaf result (as render_ilaplace's inverse_fields).
    void leaf_fields(py::dict& d, const inverse_result& r) {
        d["result"] = text(r.result);
        d["exact"] = r.exact;
        d["terms"] = terms(r);
        d["impulses"] = impulses(r);
        d["expansion"] = text(r.expansion);
        put_theorem(d, "initial_value", r.initial_value);
        put_theorem(d, "final_value", r.final_value);
        d["conditions"] = r.conditions;
    }

    py::dict result_dict(const inverse_result& r) {
        py::dict d;
        d["command"] = "ilaplace";
        d["input"] = text(r.input);
        if (r.has_result) {
            leaf_fields(d, r);
        } else {
            d["result"] = py::none();
            d["exact"] = r.exact;
            d["terms"] = py::list();
            d["initial_value"] = py::none();
            d["initial_value_note"] = "depends on the case";
            d["final_value"] = py::none();
            d["final_value_note"] = "depends on the case";
        }
        py::list cases;
        for (const auto& c : r.cases) {
            py::dict o;
            o["condition"] = c.condition;
            leaf_fields(o, c.result);
            cases.append(o);
        }
        d["cases"] = cases;
        d["notes"] = prose_list(r.notes);
        return d;
    }
};

/// (status, fields or error message): status 0, or 2/3 for bad/unsupported input as the
/// CLI's exit status (the package raises ParseError/Unsupported from it).
py::tuple inverse(const std::string& text, const std::vector<std::string>& assumptions) {
    engine_lock lock;
    try {
        core::context ctx;
        std::vector<std::string> notes;
        core::parse_options opt = cli::transfer_function_options();
        opt.allow_tf_ops = true;
        opt.rational_parameters = true;
        GiNaC::ex F = cli::parse_argument(text, ctx, opt, &notes);
        for (const auto& a : assumptions) core::add_assumption(ctx, a);
        laplace::inverse_options io;
        io.steps = false;
        io.course_form = false;
        inverse_result r;
        {
            py::gil_scoped_release release; // the transform touches no Python object
            r = laplace::inverse_laplace(F, ctx, io);
        }
        r.notes.insert(r.notes.begin(), notes.begin(), notes.end());
        return py::make_tuple(0, fields_builder().result_dict(r));
    } catch (const input_error& e) {
        return py::make_tuple(2, std::string(e.what()));
    } catch (const unsupported_error& e) {
        return py::make_tuple(3, std::string(e.what()));
    } catch (const py::error_already_set&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        // a failure of the engine: the package runs the command, which reports it
        return py::make_tuple(1, std::string(e.what()));
    }
}

void bind(py::module_& m) {
    m.def("ilaplace", &inverse, py::arg("text"),
          py::arg("assumptions") = std::vector<std::string>{},
          "The inverse Laplace transform of TEXT: (0, fields) or (exit status, message).");
}

const bool registered = register_binding(&bind);

} // namespace
} // namespace sdomain::python
