// _sdomain: the engine inside Python (see binding.h). The `sdomain` package wraps it.
#include "python/binding.h"

#include <vector>

namespace sdomain::python {
namespace {

std::vector<binder>& binders() {
    static std::vector<binder> all;
    return all;
}

std::mutex& engine_mutex() {
    static std::mutex m;
    return m;
}

} // namespace

bool register_binding(binder b) {
    binders().push_back(b);
    return true;
}

engine_lock::engine_lock() {
    pybind11::gil_scoped_release release; // wait without the GIL: the holder may need it
    lock_ = std::unique_lock<std::mutex>(engine_mutex());
}

} // namespace sdomain::python

PYBIND11_MODULE(_sdomain, m) {
    m.doc() = "sdomain engine (use the sdomain package)";
    for (sdomain::python::binder b : sdomain::python::binders()) b(m);
}
