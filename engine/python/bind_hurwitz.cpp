// Vectorised exact stability (stability/batch_hurwitz.h): numpy rows of coefficients in,
// boolean and count arrays out. The floating-point filter is plain double arithmetic and
// runs without the engine lock and without the GIL; only the rows it cannot decide go to
// the exact counter, under the lock (the GIL released meanwhile). sdomain/_hurwitz.py
// wraps these in sdomain.hurwitz.
#include "core/errors.h"
#include "core/qpoly.h"
#include "python/binding.h"
#include "stability/batch_hurwitz.h"
#include "stability/root_count.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace sdomain::python {
namespace {

using stability::filter_status;

// (stable, rhp, jw, lhp, origin, certified) for every row; the counts are None unless
// `counts`. Errors: ValueError naming the row (not finite, the zero polynomial, shape),
// for an unsupported degree too (sdomain/_hurwitz.py checks that first).
template <class T> py::tuple batch(const py::array_t<T, py::array::c_style>& a, bool counts) {
    if (a.ndim() != 2) throw py::value_error("expected a 2-D array of coefficients");
    const auto rows = static_cast<std::size_t>(a.shape(0));
    const auto cols = static_cast<std::size_t>(a.shape(1));
    try {
        stability::check_batch_shape(cols);
    } catch (const std::exception& e) {
        throw py::value_error(e.what());
    }
    py::array_t<bool> stable(static_cast<py::ssize_t>(rows));
    py::array_t<bool> certified(static_cast<py::ssize_t>(rows));
    py::object rhp = py::none(), jw = py::none(), lhp = py::none(), origin = py::none();
    stability::batch_output out;
    out.stable = reinterpret_cast<std::uint8_t*>(stable.mutable_data());
    if (counts) {
        const auto n = static_cast<py::ssize_t>(rows);
        py::array_t<std::int32_t> r(n), j(n), l(n), o(n);
        out.rhp = r.mutable_data();
        out.jw = j.mutable_data();
        out.lhp = l.mutable_data();
        out.origin = o.mutable_data();
        rhp = r, jw = j, lhp = l, origin = o;
    }
    std::vector<filter_status> status(rows);
    const T* data = a.data();
    {
        // no GiNaC here: neither the engine lock nor the GIL is needed
        py::gil_scoped_release release;
        stability::hurwitz_filter(data, rows, cols, status.data(), out);
    }
    try {
        stability::check_filter_status(status.data(), rows);
    } catch (const input_error& e) {
        throw py::value_error(e.what());
    }
    bool* cert = certified.mutable_data();
    std::size_t exact = 0;
    for (std::size_t i = 0; i < rows; ++i) {
        cert[i] = status[i] == filter_status::certified;
        exact += !cert[i];
    }
    if (exact > 0) {
        engine_lock lock;
        py::gil_scoped_release release;
        stability::hurwitz_exact_pass(data, rows, cols, status.data(), out);
    }
    return py::make_tuple(stable, rhp, jw, lhp, origin, certified);
}

// Exact counts of polynomials with rational coefficients given as (numerator, denominator)
// decimal strings, highest power first: (rhp, jw, lhp, origin) per row.
std::vector<std::tuple<int, int, int, int>>
exact_rows(const std::vector<std::vector<std::pair<std::string, std::string>>>& rows) {
    std::vector<std::tuple<int, int, int, int>> result;
    engine_lock lock;
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        std::vector<GiNaC::numeric> low;
        for (auto it = rows[i].rbegin(); it != rows[i].rend(); ++it)
            low.push_back(GiNaC::numeric(it->first.c_str()) / GiNaC::numeric(it->second.c_str()));
        core::qpoly p(low);
        if (p.is_zero()) // (a C++ exception: no Python object, no GIL needed)
            throw py::value_error("row " + std::to_string(i) +
                                  ": the zero polynomial has no root counts");
        stability::root_counts c = stability::count_roots(p);
        result.emplace_back(c.rhp, c.jw, c.lhp, c.origin);
    }
    return result;
}

void bind(py::module_& m) {
    m.def("hurwitz_float", &batch<double>, py::arg("coeffs"), py::arg("counts") = false,
          "Exact stability of each row of a C-contiguous 2-D float64 array (highest power "
          "first): (stable, rhp, jw, lhp, origin, certified), counts None unless asked.");
    m.def("hurwitz_int", &batch<std::int64_t>, py::arg("coeffs"), py::arg("counts") = false,
          "The same for an int64 array (exact for every value).");
    m.def("hurwitz_exact", &exact_rows, py::arg("rows"),
          "Exact (rhp, jw, lhp, origin) of rows of (numerator, denominator) strings.");
    m.attr("hurwitz_max_degree") = stability::batch_max_degree;
}

const bool registered = register_binding(&bind);

} // namespace
} // namespace sdomain::python
