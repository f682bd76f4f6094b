// Exact expressions for Python (sdomain.Expr): canonical text, LaTeX, numeric value,
// substitution and exact equality. Python keeps only the canonical text (core::to_text);
// every call parses it again in a fresh context under the engine lock.
//
// The engine's errors cross into Python as _sdomain.EngineInputError (bad input, the CLI's
// status 2), _sdomain.EngineUnsupported (status 3) and _sdomain.EngineInternal (status 1, any
// other failure of the engine), with the message as the CLI prints
// it ("what (column N)"); the package turns them into sdomain.ParseError / Unsupported.
// The translator registered here serves every binding.
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "python/binding.h"

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cctype>
#include <complex>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace py = pybind11;

namespace sdomain::python {

// GiNaC orders the terms of a normal form (and picks the sign of a denominator whose
// leading coefficient has no known sign) by the creation order of the symbols. Creating the
// parameters of `text` first, in name order, makes the canonical text a function of the
// expression alone, not of the order in which its names were written (K*(s+a)/(T*s+1) and
// a feedback(...) built from parts give the same text, and the same hash).
void create_parameters_in_name_order(const std::string& text, core::context& ctx) {
    std::vector<std::string> names;
    for (size_t i = 0; i < text.size();) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        if (!(std::isalpha(c) || c == '_')) {
            // skip a number with its exponent or engineering suffix (1e-3, 2j)
            if (std::isdigit(c) || c == '.')
                while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) ||
                                           text[i] == '.' || text[i] == '_'))
                    ++i;
            else
                ++i;
            continue;
        }
        size_t j = i;
        while (j < text.size() &&
               (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_'))
            ++j;
        std::string name = text.substr(i, j - i);
        size_t k = j;
        while (k < text.size() && text[k] == ' ') ++k;
        bool call = k < text.size() && text[k] == '(';
        if (!call && !core::context::is_reserved(name)) names.push_back(name);
        i = j;
    }
    std::sort(names.begin(), names.end(), core::natural_less);
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const auto& n : names) {
        try {
            ctx.parameter(n);
        } catch (const std::exception&) {
            // not a parameter (nan, oo, a limit): the parser reports it where it occurs
        }
    }
}

namespace {

using GiNaC::ex;

PyObject* input_error_type = nullptr;
PyObject* unsupported_type = nullptr;
PyObject* internal_type = nullptr;

// The engine's errors as the package's: bad input, unsupported, and any other failure of the
// engine (GiNaC's and CLN's own exceptions) as an internal error; pybind11's own exceptions
// (a TypeError of the arguments, a ValueError a binding raises) and running out of memory
// pass on to pybind11's translation.
void translate(std::exception_ptr p) {
    try {
        if (p) std::rethrow_exception(p);
    } catch (const input_error& e) {
        PyErr_SetString(input_error_type, describe(e).c_str());
    } catch (const unsupported_error& e) {
        PyErr_SetString(unsupported_type, describe(e).c_str());
    } catch (const py::builtin_exception&) {
        throw;
    } catch (const py::error_already_set&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw;
    } catch (const std::exception& e) {
        PyErr_SetString(internal_type, e.what());
    }
}

// Every symbol of e (s, t and the parameters), ordered by name.
std::vector<std::string> symbol_names(const ex& e) {
    std::map<std::string, bool> names;
    struct collect : GiNaC::visitor, GiNaC::symbol::visitor {
        std::map<std::string, bool>* out;
        void visit(const GiNaC::symbol& s) override { (*out)[s.get_name()] = true; }
    } v;
    v.out = &names;
    e.traverse(v);
    std::vector<std::string> out;
    for (const auto& [n, _] : names) out.push_back(n);
    return out;
}

// The complex value of a symbol-free expression (nullopt when it has none: a symbol,
// or a value that is not a finite number).
std::optional<std::complex<double>> numeric_value(const ex& e) {
    if (!symbol_names(e).empty()) return std::nullopt;
    ex v = e.evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
    const auto& n = GiNaC::ex_to<GiNaC::numeric>(v);
    return std::complex<double>(GiNaC::real(n).to_double(), GiNaC::imag(n).to_double());
}

ex parse_any(const std::string& text, core::context& ctx) {
    create_parameters_in_name_order(text, ctx);
    core::parse_options opt;
    opt.allow_tf_ops = true;
    return core::parse(text, ctx, opt).value;
}

using info = std::tuple<std::string, std::vector<std::string>, std::optional<std::complex<double>>>;

info describe_expr(const ex& e) {
    return {core::to_text(e), symbol_names(e), numeric_value(e)};
}

/// (canonical text, symbol names, complex value or None).
info expr_info(const std::string& text) {
    engine_lock lock;
    core::context ctx;
    return describe_expr(parse_any(text, ctx));
}

/// expr_info of each text (one call for a list: coefficients, roots).
std::vector<info> expr_infos(const std::vector<std::string>& texts) {
    engine_lock lock;
    core::context ctx;
    std::vector<info> out;
    for (const auto& t : texts) out.push_back(describe_expr(parse_any(t, ctx)));
    return out;
}

std::string expr_latex(const std::string& text) {
    engine_lock lock;
    core::context ctx;
    return core::to_latex(parse_any(text, ctx));
}

/// text with each name replaced by the value (text of a constant expression): its info.
info expr_subs(const std::string& text, const std::map<std::string, std::string>& values) {
    engine_lock lock;
    core::context ctx;
    ex e = parse_any(text, ctx);
    GiNaC::exmap m;
    for (const auto& [name, value] : values) {
        std::optional<ex> sym = ctx.find(name);
        ex v = parse_any(value, ctx);
        if (sym) m[*sym] = v;
    }
    return describe_expr(GiNaC::normal(e.subs(m)));
}

/// a and b are the same expression: a - b normalises to 0.
bool expr_equal(const std::string& a, const std::string& b) {
    engine_lock lock;
    core::context ctx;
    ex d = parse_any(a, ctx) - parse_any(b, ctx);
    return GiNaC::normal(d).is_zero() || GiNaC::normal(GiNaC::expand(d)).is_zero();
}

void bind(py::module_& m) {
    // never destroyed: their references must not be dropped after the interpreter is gone
    input_error_type = (new py::exception<std::exception>(m, "EngineInputError"))->ptr();
    unsupported_type = (new py::exception<std::exception>(m, "EngineUnsupported"))->ptr();
    internal_type = (new py::exception<std::exception>(m, "EngineInternal"))->ptr();
    py::register_exception_translator(&translate);
    m.def("expr_info", &expr_info, py::arg("text"),
          "(canonical text, symbol names, complex value or None) of an expression.");
    m.def("expr_infos", &expr_infos, py::arg("texts"), "expr_info of each text.");
    m.def("expr_latex", &expr_latex, py::arg("text"), "The expression in LaTeX.");
    m.def("expr_subs", &expr_subs, py::arg("text"), py::arg("values"),
          "expr_info of the expression with names replaced by values (texts).");
    m.def("expr_equal", &expr_equal, py::arg("a"), py::arg("b"),
          "True when a - b normalises to 0.");
}

const bool registered = register_binding(&bind);

} // namespace
} // namespace sdomain::python
