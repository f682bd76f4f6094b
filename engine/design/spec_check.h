// Whether a step response meets a set of specifications (plot step --mp/--ts/--tp/--tr marks
// them; issue 17 item 6): each spec's value from response/specs.h beside its limit.
#pragma once

#include "design/admissible.h"
#include "response/specs.h"

#include <optional>
#include <string>
#include <vector>

namespace sdomain::design {

struct spec_check {
    std::string name; ///< "Mp", "ts", "tp", "tr"
    double limit = 0;
    std::optional<double> value; ///< nullopt: no such time (no peak: tp fails, Mp = 0)
    bool met = false;
};

/// Mp (fraction; no overshoot is 0), ts, tp and tr of `r` against the limits asked for.
std::vector<spec_check> check_specs(const response::specs_result& r, const spec_request& q);

} // namespace sdomain::design
