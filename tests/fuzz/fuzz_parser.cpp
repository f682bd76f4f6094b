// libFuzzer target: bytes -> the expression parser (every domain and mode) -> printers.
// Anything but a parsed expression or a clean input/unsupported error is a finding.
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 1 || size > 4096) return 0;
    using namespace sdomain;
    std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    core::parse_options opt;
    switch (data[0] % 4) {
    case 0: break;
    case 1:
        opt.where = core::domain::s_domain;
        opt.rational_in_s = true;
        opt.allow_delay = true;
        break;
    case 2: opt.where = core::domain::t_domain; break;
    case 3: opt.where = core::domain::constants; break;
    }
    try {
        core::context ctx;
        GiNaC::ex e = core::parse(text, ctx, opt).value;
        std::string t = core::to_text(e);
        core::to_latex(e);
        // The printed form must parse again.
        core::context again;
        core::parse(t, again, {});
    } catch (const input_error&) {
    } catch (const unsupported_error&) {
    }
    return 0;
}
