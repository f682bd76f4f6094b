#include "render/json_support.h"

#include "core/print.h"
#include "core/refusals.h"
#include "render/report.h"

#include <cmath>

namespace sdomain::render {

std::string text(const GiNaC::ex& e) { return core::to_text(e); }

void put_expr(json& obj, const std::string& key, const GiNaC::ex& e) {
    obj[key] = core::to_text(e);
    obj[key + "_latex"] = core::to_latex(e);
}

json expr_list(const std::vector<GiNaC::ex>& v) {
    json a = json::array();
    for (const auto& e : v) a.push_back(core::to_text(e));
    return a;
}

json number_value(const GiNaC::ex& e) {
    std::optional<GiNaC::numeric> n = core::numeric_value(e);
    if (!n || !n->is_real()) return nullptr;
    double d = n->to_double();
    if (!std::isfinite(d)) return nullptr;
    return d;
}

json steps_json(const core::derivation& d) {
    json a = json::array();
    for (const auto& st : d.steps) {
        json s;
        s["title"] = st.title;
        s["text"] = st.text;
        json m = json::array(), ml = json::array();
        for (const auto& line : st.math) {
            m.push_back(to_plain(line));
            ml.push_back(to_latex(line));
        }
        s["math"] = m;
        s["math_latex"] = ml;
        a.push_back(s);
    }
    return a;
}

void put_verification(json& obj, const core::verification& v, bool requested) {
    if (!requested) return;
    obj["verified"] = v.done ? json(v.passed) : json(nullptr);
    obj["verify_max_error"] = v.done ? json(v.max_error) : json(nullptr);
    obj["verify_method"] = v.what;
}

namespace {
bool compact_json = false;
}

void set_compact_json(bool on) { compact_json = on; }

std::string dump(const json& j) { return (compact_json ? j.dump() : j.dump(2)) + "\n"; }

json hidden_modes_json(const std::vector<core::hidden_mode>& modes) {
    json list = json::array();
    for (const auto& m : modes) {
        json o;
        put_expr(o, "factor", m.c.factor);
        o["multiplicity"] = m.c.multiplicity;
        o["roots"] = expr_list(m.roots.values_with_multiplicity());
        o["where"] = m.c.where;
        o["column"] = m.c.column;
        o["stable"] = m.stable ? json(*m.stable) : json(nullptr);
        o["stable_if"] = m.stable_if;
        list.push_back(o);
    }
    return list;
}

} // namespace sdomain::render
