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
    return "Gain for " + math(core::math_line().note("zeta = ", "\\zeta = ") << r.zeta);
}

} // namespace

std::string render_gain_for_zeta(const design::zeta_result& r, const options& opt) {
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "design";
        j["method"] = "zeta";
        put_expr(j, "L", r.loop.L);
        put_expr(j, "zeta", r.zeta);
        GiNaC::symbol x("r");
        j["condition_polynomial"] = core::to_text(r.condition.to_expr(x));
        json gains = json::array();
        for (const auto& g : r.gains) {
            json a;
            put_value(a, "K", g.K);
            put_value(a, "wn", g.wn);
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
    t.caption = "Where the root locus meets the " + math("zeta", "\\zeta") + "-ray";
    t.header = {math("omega_n", "\\omega_n"), "K", "pole on the ray", "other closed-loop poles",
                "dominant"};
    for (const auto& g : r.gains) {
        std::string others;
        for (const auto& z : g.others)
            others += (others.empty() ? "" : ", ") + math(frequency::shown_number(z));
        t.rows.push_back({expr_line(g.wn.shown()), expr_line(g.K.shown()),
                          expr_line(frequency::shown_number(g.pole)),
                          text_line(others.empty() ? "none" : others),
                          text_line(g.dominant ? "yes" : "no")});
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
