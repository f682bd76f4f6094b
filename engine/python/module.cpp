// _sdomain: the engine inside Python. One entry point runs a sub-command in-process and
// returns (status, stdout, stderr); the `sdomain` package (sdomain/__init__.py) turns that
// into result objects, exceptions and Jupyter displays.
#include "cli/command.h"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <mutex>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace py = pybind11;

namespace {

// GiNaC is not thread-safe (reference counts, the symbol table, global flags such as
// Digits): every call into the engine holds this process-wide lock. The GIL is released
// while a thread waits for the lock and while it computes, so Python threads that do not
// call the engine keep running; two engine calls never overlap.
std::mutex& engine_mutex() {
    static std::mutex m;
    return m;
}

std::tuple<int, std::string, std::string> run(const std::vector<std::string>& argv) {
    std::ostringstream out, err;
    int status;
    {
        py::gil_scoped_release release;
        std::lock_guard<std::mutex> lock(engine_mutex());
        status = sdomain::cli::run(argv, out, err);
    }
    return {status, out.str(), err.str()};
}

std::vector<std::string> command_names() {
    std::vector<std::string> names;
    for (const auto& [name, spec] : sdomain::cli::commands()) names.push_back(name);
    return names;
}

} // namespace

PYBIND11_MODULE(_sdomain, m) {
    m.doc() = "sdomain engine (use the sdomain package)";
    m.def("run", &run, py::arg("argv"),
          "Run `sdomain ARGV...` in-process; returns (exit status, stdout, stderr).");
    m.def("commands", &command_names, "The names of the sub-commands.");
}
