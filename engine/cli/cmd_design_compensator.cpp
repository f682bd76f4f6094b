// sdomain design lead|lag G (placeholder until the sub-commands land; issue 17).
#include "cli/design_commands.h"
#include "core/errors.h"

namespace sdomain::cli {

int run_design_lead(invocation&) {
    throw unsupported_error("design lead is not available yet (issue 17)");
}
int run_design_lag(invocation&) {
    throw unsupported_error("design lag is not available yet (issue 17)");
}

} // namespace sdomain::cli
