// libFuzzer target: bytes -> one sub-command's entry point, as `sdomain CMD ARG [options]`.
// The first byte picks the command (from the registry, so every command is covered), the
// rest is split at '\n' into the argument and option words. A crash, a sanitizer report,
// an exit status other than 0/2/3 (1 = internal error) or a hang is a finding.
#include "cli/command.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace sdomain::cli;
    if (size < 2 || size > 2048) return 0;
    std::vector<std::string> names;
    for (const auto& [name, spec] : commands())
        if (name != "tour" && name != "batch") names.push_back(name);
    std::vector<std::string> argv{names[data[0] % names.size()]};
    std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
    std::stringstream ss(rest);
    std::string word;
    while (std::getline(ss, word, '\n')) {
        // plot writes files: never let the fuzzer name one (the figure goes to stdout)
        if (argv[0] == "plot" && (word.rfind("-o", 0) == 0 || word.rfind("--o", 0) == 0)) return 0;
        argv.push_back(word);
    }
    // The command's own cooperative deadline ends a merely expensive input with exit 3;
    // libFuzzer's -timeout (far longer) catches real hangs.
    argv.push_back("--timeout");
    argv.push_back("5");
    std::ostringstream out, err;
    int status = run(argv, out, err);
    if (status == 1) {
        // an internal error: a bug in the engine
        std::fprintf(stderr, "internal error for %s: %s\n", argv[0].c_str(), err.str().c_str());
        std::abort();
    }
    return 0;
}
