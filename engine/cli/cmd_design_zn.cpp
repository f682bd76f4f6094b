// sdomain design zn G (placeholder until the sub-command lands; issue 17).
#include "cli/design_commands.h"
#include "core/errors.h"

namespace sdomain::cli {

int run_design_zn(invocation&) {
    throw unsupported_error("design zn is not available yet (issue 17)");
}

} // namespace sdomain::cli
