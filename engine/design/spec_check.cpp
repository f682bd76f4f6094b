#include "design/spec_check.h"

namespace sdomain::design {

std::vector<spec_check> check_specs(const response::specs_result& r, const spec_request& q) {
    std::vector<spec_check> out;
    auto add = [&](const char* name, const std::optional<GiNaC::numeric>& limit,
                   std::optional<double> value) {
        if (!limit) return;
        spec_check c;
        c.name = name;
        c.limit = limit->to_double();
        c.value = value;
        c.met = value && *value <= c.limit;
        out.push_back(c);
    };
    add("Mp", q.mp, r.Mp.value ? r.Mp.value : std::optional<double>(0.0));
    add("tp", q.tp, r.tp.value);
    add("tr", q.tr, r.tr.value);
    add("ts", q.ts, r.ts.value);
    return out;
}

} // namespace sdomain::design
