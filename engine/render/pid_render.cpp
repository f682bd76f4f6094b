#include "render/pid_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"
#include "render/stability_render.h"

namespace sdomain::render {

using core::math;
using GiNaC::ex;

namespace {

bool never(const design::pid_region_result& r) {
    const auto& cs = r.routh.conditions.conditions;
    return cs.size() == 1 && cs[0].text == "False";
}

std::string plane(const design::pid_region_result& r) {
    return "(" + math(r.x) + ", " + math(r.y) + ")";
}

std::string fixed_math(const design::pid_region_result& r) {
    return math(core::to_text(r.fixed_param) + " = " + core::to_text(r.fixed_value),
                core::to_latex(r.fixed_param) + " = " + core::to_latex(r.fixed_value));
}

// The fields of the stability command's two-parameter JSON (its Routh array, first column,
// conditions, regions), from its own renderer.
json stability_fields(const design::pid_region_result& r) {
    options o;
    o.fmt = format::json;
    return json::parse(render_routh(r.routh, o));
}

json curve_json(const design::pid_curve& c) {
    json o;
    o["curve"] = core::to_text(c.f); // f = 0
    o["curve_latex"] = core::to_latex(c.f);
    o["equation"] = c.equation;
    o["equation_latex"] = c.latex;
    o["kind"] = c.kind;
    o["description"] = core::prose_text(c.description);
    return o;
}

json end_json(const design::pid_end& e) {
    if (!e.finite) return nullptr;
    return e.exact ? json(core::to_text(e.value)) : json(e.approx);
}

json extent_json(const std::optional<design::pid_extent>& e) {
    if (!e) return nullptr;
    json o;
    o["lower"] = end_json(e->lower);
    o["upper"] = end_json(e->upper);
    o["lower_value"] = e->lower.finite ? json(e->lower.approx) : json(nullptr);
    o["upper_value"] = e->upper.finite ? json(e->upper.approx) : json(nullptr);
    return o;
}

std::string render_json(const design::pid_region_result& r, const options& opt) {
    json j;
    j["command"] = "design";
    j["method"] = "pid";
    put_expr(j, "G", r.G);
    put_expr(j, "controller", r.controller);
    j["fixed"] = {{core::to_text(r.fixed_param), core::to_text(r.fixed_value)}};
    j["parameters"] = {core::to_text(r.x), core::to_text(r.y)};
    put_expr(j, "characteristic", r.characteristic);
    json base = stability_fields(r);
    for (const char* k : {"conditions", "conditions_latex", "conditions_exact",
                          "conditions_minimal", "conditions_form"})
        j[k] = base[k];
    json bd = json::array();
    for (const auto& c : r.boundary) bd.push_back(curve_json(c));
    j["boundary"] = bd;
    j["empty"] = r.empty ? json(*r.empty) : json(nullptr);
    j["bounded"] = r.bounded ? json(*r.bounded) : json(nullptr);
    if (r.sample)
        j["stable_sample"] = {{core::to_text(r.x), core::to_text(r.sample->first)},
                              {core::to_text(r.y), core::to_text(r.sample->second)}};
    else
        j["stable_sample"] = nullptr;
    // where the set lies along each gain (null: unbounded that way)
    j["extent"] = {{core::to_text(r.x), extent_json(r.x_extent)},
                   {core::to_text(r.y), extent_json(r.y_extent)}};
    j["plot_command"] = r.plot_command;
    j["plot_box"] = r.plot_box;
    // the rest of the stability command's fields, as it writes them (its `parameters` are
    // in name order, its `boundary` is the one-parameter list: ours stand)
    for (auto it = base.begin(); it != base.end(); ++it)
        if (!j.contains(it.key()) && it.key() != "notes") j[it.key()] = it.value();
    put_verification(j, r.check, opt.verify);
    j["notes"] = prose_list(r.notes);
    put_steps(j, r.steps, opt);
    return dump(j);
}

std::string stable_for(const design::pid_region_result& r) {
    if (never(r)) return "no gains (" + r.routh.conditions.empty_reason + ")";
    if (r.routh.conditions.conditions.empty()) return "every " + plane(r);
    return stability::stable_set_prose(r.routh);
}

std::string extent_math(const design::pid_region_result& r) {
    if (!r.x_extent || !r.y_extent) return "";
    return math(design::extent_text(*r.x_extent, false) + ", " +
                    design::extent_text(*r.y_extent, false),
                design::extent_text(*r.x_extent, true) + ",\\ " +
                    design::extent_text(*r.y_extent, true));
}

std::string bounded_words(const design::pid_region_result& r) {
    std::string e = extent_math(r);
    std::string spans = e.empty() ? "" : "; its gains range over " + e;
    if (!r.bounded) return "not decided" + spans;
    return (*r.bounded ? "yes" : "no") + spans;
}


} // namespace

std::string render_pid_region(const design::pid_region_result& r, const options& opt) {
    if (opt.fmt == format::json) return render_json(r, opt);
    report rep;
    rep.title = "PID stabilising set in the " + plane(r) + " plane for " + fixed_math(r);
    math_line c;
    c.note("C(s) = ", "C(s) = ") << r.controller;
    math_line g;
    g.note("G(s) = ", "G(s) = ") << r.G;
    math_line a;
    a.note("1 + C(s)G(s) = 0:  ", "1 + C(s)G(s) = 0:\\quad ") << r.characteristic;
    a.note(" = 0", " = 0");
    rep.display({c, g, a});
    std::vector<field> f;
    f.push_back({"stable for", text_line(stable_for(r))});
    for (const auto& b : r.boundary)
        f.push_back({"boundary", text_line(math(b.plain, b.latex) + ": " + b.description)});
    if (!never(r)) f.push_back({"bounded", text_line(bounded_words(r))});
    if (r.sample)
        f.push_back({"stable point",
                     text_line(math(core::to_text(r.x) + " = " + core::to_text(r.sample->first) +
                                        ", " + core::to_text(r.y) + " = " +
                                        core::to_text(r.sample->second),
                                    core::to_latex(r.x) + " = " + core::to_latex(r.sample->first) +
                                        ",\\ " + core::to_latex(r.y) + " = " +
                                        core::to_latex(r.sample->second)))});
    if (!never(r))
        f.push_back({"plot", text_line(core::code(r.plot_command))});
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
