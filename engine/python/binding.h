// engine/python: the `_sdomain` extension module. Each bind_*.cpp registers the functions
// of one concept (the CLI runner, transfer functions, sampled data, vectorised stability)
// with register_binding(); module.cpp calls them all. The Python package (sdomain/) wraps
// them in objects.
//
// Thread safety: GiNaC is not thread-safe (reference counts, the symbol table, global
// flags such as Digits), so every call into the engine holds one process-wide lock, taken
// with engine_lock. No GiNaC object outlives its locked call: what Python keeps is text
// (the canonical exact form) and plain numbers, so nothing GiNaC is ever freed by Python's
// garbage collector outside the lock.
#pragma once

#include <pybind11/pybind11.h>

#include <mutex>
#include <string>

namespace sdomain::core {
class context;
}

namespace sdomain::python {

using binder = void (*)(pybind11::module_&);

/// Adds `b` to the functions module.cpp calls when the module is imported; returns true
/// (for a namespace-scope `const bool registered = register_binding(...)`).
bool register_binding(binder b);

/// The engine's process-wide lock. Construct it with the GIL held: the GIL is released only
/// while waiting for the lock (so a thread inside the engine can take the GIL back to build
/// its Python results), then held again; a py::gil_scoped_release inside the locked scope
/// hands the GIL back for a long computation that touches no Python object.
class engine_lock {
public:
    engine_lock();
    engine_lock(const engine_lock&) = delete;
    engine_lock& operator=(const engine_lock&) = delete;

private:
    std::unique_lock<std::mutex> lock_;
};

/// The parameters of `text` created in `ctx` in name order before it is parsed, so that its
/// canonical text does not depend on the order the names were written in (bind_expr.cpp;
/// used by every binding that prints a canonical form: Expr, TransferFunction).
void create_parameters_in_name_order(const std::string& text, core::context& ctx);

} // namespace sdomain::python
