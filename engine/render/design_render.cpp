#include "render/design_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"

namespace sdomain::render {

using core::math;

namespace {

void put_value(json& j, const std::string& key, const frequency::algebraic_value& v) {
    j[key] = v.has_exact ? core::to_text(v.exact) : v.digits;
    if (v.has_exact) j[key + "_latex"] = core::to_latex(v.exact);
    j[key + "_value"] = v.value;
    j[key + "_exact"] = v.has_exact;
}

std::string zeta_title(const design::zeta_result& r) {
    switch (r.kind) {
    case design::curve_kind::zeta_ray:
        return "Gain for " + math(core::math_line().note("zeta = ", "\\zeta = ") << r.zeta);
    case design::curve_kind::wn_circle:
        return "Gain for " + math(core::math_line().note("omega_n = ", "\\omega_n = ") << r.target);
    case design::curve_kind::sigma_line:
        return "Gain for a real part " + math(-r.target);
    }
    return {};
}

const char* method_name(design::curve_kind k) {
    return k == design::curve_kind::zeta_ray    ? "zeta"
           : k == design::curve_kind::wn_circle ? "wn"
                                                : "sigma";
}

std::string curve_name(design::curve_kind k) {
    return k == design::curve_kind::zeta_ray ? "the " + math("zeta", "\\zeta") + "-ray"
           : k == design::curve_kind::wn_circle
               ? "the circle " + math("|s| = omega_n", "|s| = \\omega_n")
               : "the line " + math("Re s = -sigma", "\\mathrm{Re}\\, s = -\\sigma");
}

} // namespace

std::string render_gain_for_zeta(const design::zeta_result& r, const options& opt) {
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "design";
        j["method"] = method_name(r.kind);
        put_expr(j, "L", r.loop.L);
        put_expr(j, method_name(r.kind), r.target);
        GiNaC::symbol x(r.variable == "omega^2" ? "u" : r.variable);
        j["condition_polynomial"] = core::to_text(r.condition.to_expr(x));
        j["condition_variable"] = r.variable == "omega^2" ? "u = omega^2" : r.variable;
        json gains = json::array();
        for (const auto& g : r.gains) {
            json a;
            put_value(a, "K", g.K);
            put_value(a, "wn", g.wn);
            put_value(a, "zeta", g.zeta);
            put_expr(a, "pole", g.pole);
            a["poles"] = expr_list(g.poles);
            a["other_poles"] = expr_list(g.others);
            a["dominant"] = g.dominant;
            a["dominance_ratio"] = g.dominance;
            a["exact"] = g.exact;
            gains.push_back(a);
        }
        j["gains"] = gains;
        j["notes"] = prose_list(r.notes);
        put_verification(j, r.check, opt.verify);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = zeta_title(r);
    math_line head;
    head.note("L(s) = ", "L(s) = ") << (r.loop.H.is_equal(1) ? r.loop.G : r.loop.G * r.loop.H);
    rep.display({head});
    table t;
    bool ray = r.kind == design::curve_kind::zeta_ray;
    t.caption = "Where the root locus meets " + curve_name(r.kind);
    t.header = {ray ? math("omega_n", "\\omega_n") : math("zeta", "\\zeta"), "K",
                "pole on the " + std::string(ray                                       ? "ray"
                                             : r.kind == design::curve_kind::wn_circle ? "circle"
                                                                                       : "line"),
                "other closed-loop poles", "dominant"};
    if (r.kind == design::curve_kind::sigma_line)
        t.header.insert(t.header.begin() + 1, math("omega_n", "\\omega_n"));
    for (const auto& g : r.gains) {
        std::string others;
        for (const auto& z : g.others)
            others += (others.empty() ? "" : ", ") + math(frequency::shown_number(z));
        std::vector<math_line> row = {
            expr_line(ray ? g.wn.shown() : g.zeta.shown()), expr_line(g.K.shown()),
            expr_line(frequency::shown_number(g.pole)), text_line(others.empty() ? "none" : others),
            text_line(g.dominant ? "yes" : "no")};
        if (r.kind == design::curve_kind::sigma_line)
            row.insert(row.begin() + 1, expr_line(g.wn.shown()));
        t.rows.push_back(row);
    }
    if (!t.rows.empty()) rep.add_table(t);
    if (opt.verify) rep.fields(std::vector<field>{verification_field(r.check)});
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

std::string render_gain_for_pole(const design::pole_result& r, const options& opt) {
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "design";
        j["method"] = "pole";
        put_expr(j, "L", r.loop.L);
        put_expr(j, "pole", r.s0);
        j["on_locus"] = r.on_locus;
        j["angle_deg"] = r.angle_deg;
        if (r.on_locus) {
            put_expr(j, "K", r.K);
            j["K_value"] = number_value(r.K);
            j["poles"] = expr_list(r.poles);
        } else {
            j["K"] = nullptr;
        }
        j["notes"] = prose_list(r.notes);
        put_verification(j, r.check, opt.verify);
        return dump(j);
    }
    report rep;
    rep.title = "Gain for a closed-loop pole at " + core::to_display(r.s0);
    math_line head;
    head.note("L(s) = ", "L(s) = ") << (r.loop.H.is_equal(1) ? r.loop.G : r.loop.G * r.loop.H);
    rep.display({head});
    std::vector<field> f;
    f.push_back({"angle criterion",
                 text_line(r.on_locus ? "holds (the angle of " + math("L0", "L_0") + " is 180°)"
                                      : "fails")});
    if (r.on_locus) {
        f.push_back({"K", expr_line(r.K)});
        std::string poles;
        for (const auto& z : r.poles) poles += (poles.empty() ? "" : ", ") + math(z);
        if (!poles.empty()) f.push_back({"closed-loop poles", text_line(poles)});
    }
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    return write(rep, opt);
}

} // namespace sdomain::render
