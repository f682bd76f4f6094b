#include "render/json_support.h"

#include "core/print.h"
#include "core/prose.h"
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

namespace {

json step_json(const core::step& st) {
    json s;
    s["title"] = core::prose_text(st.title);
    s["text"] = core::prose_text(st.text);
    json m = json::array(), ml = json::array();
    for (const auto& line : st.math) {
        m.push_back(to_plain(line));
        ml.push_back(to_latex(line));
    }
    s["math"] = m;
    s["math_latex"] = ml;
    return s;
}

// Every string of a JSON value with its prose marks resolved to plain text: no mark can
// leave the engine in a field that a writer forgot.
void resolve_prose(json& j) {
    if (j.is_string()) {
        const std::string& s = j.get_ref<const std::string&>();
        if (core::has_math(s)) j = core::prose_text(s);
    } else if (j.is_structured()) {
        for (auto& v : j) resolve_prose(v);
    }
}

} // namespace

void put_steps(json& obj, const core::derivation& d, const options& opt) {
    if (!opt.steps) return;
    json course = json::array(), proof = json::array();
    for (const auto& st : d.steps) (st.proof ? proof : course).push_back(step_json(st));
    obj["steps"] = course;
    if (opt.proof) obj["proof_steps"] = proof;
}

json prose_list(const std::vector<std::string>& v) {
    json a = json::array();
    for (const auto& s : v) a.push_back(core::prose_text(s));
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

std::string dump(const json& j) {
    json out = j;
    resolve_prose(out);
    return (compact_json ? out.dump() : out.dump(2)) + "\n";
}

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
