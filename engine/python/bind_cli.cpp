// The CLI in-process: run(argv) -> (status, stdout, stderr), and the command names. The
// generic command functions of the package (sdomain.routh, sdomain.laplace, ...) use it.
#include "cli/command.h"
#include "python/binding.h"

#include <pybind11/stl.h>

#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace py = pybind11;

namespace sdomain::python {
namespace {

std::tuple<int, std::string, std::string> run(const std::vector<std::string>& argv) {
    std::ostringstream out, err;
    int status;
    {
        engine_lock lock;
        // the command touches no Python object: other Python threads run meanwhile
        py::gil_scoped_release release;
        status = cli::run(argv, out, err);
    }
    return {status, out.str(), err.str()};
}

std::vector<std::string> command_names() {
    std::vector<std::string> names;
    for (const auto& [name, spec] : cli::commands()) names.push_back(name);
    return names;
}

void bind(py::module_& m) {
    m.def("run", &run, py::arg("argv"),
          "Run `sdomain ARGV...` in-process; returns (exit status, stdout, stderr).");
    m.def("commands", &command_names, "The names of the sub-commands.");
}

const bool registered = register_binding(&bind);

} // namespace
} // namespace sdomain::python
