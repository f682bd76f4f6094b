#include "render/design_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "render/frequency_render.h"
#include "render/json_support.h"
#include "render/report.h"

namespace sdomain::render {

using core::math;
using GiNaC::ex;

namespace {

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
            put_algebraic(a, "K", g.K);
            put_algebraic(a, "wn", g.wn);
            put_algebraic(a, "zeta", g.zeta);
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

namespace {

// A spec as people read it: "Mp <= 10 %", "e_ss (ramp) <= 1/5", "stable".
math_line spec_label(const design::spec_constraint& c) {
    math_line m;
    if (c.name == "stability") return m.note("stable", "\\text{stable}"), m;
    if (c.name == "Mp") {
        m.note("Mp <= ", "M_p \\le ") << c.limit * 100;
        m.note(" %", "\\,\\%");
        return m;
    }
    if (c.name.rfind("ess_", 0) == 0) {
        std::string in = c.name.substr(4);
        m.note("e_ss (" + in + ") <= ", "e_{ss}\\ (\\text{" + in + "}) \\le ") << c.limit;
        return m;
    }
    std::string latex = c.name == "ts" ? "t_s" : c.name == "tr" ? "t_r" : "t_p";
    m.note(c.name + " <= ", latex + " \\le ") << c.limit;
    return m;
}

std::string spec_words(const design::spec_constraint& c) {
    return math(spec_label(c));
}

ex end_value(const design::gain_end& e) {
    return e.has_exact ? e.exact : ex(frequency::shown_number(GiNaC::numeric(e.value)));
}

// "10 <= K", "0 < K <= 2.8", "K > 0" for one interval.
math_line interval_line(const design::gain_interval_set& iv, const ex& K) {
    math_line m;
    bool from_zero = iv.lower.value == 0 && iv.lower.open;
    if (from_zero && iv.upper.infinite) return m << K, m.note(" > ", " > ") << ex(0), m;
    if (iv.upper.infinite) {
        m << K;
        m.note(iv.lower.open ? " > " : " >= ", iv.lower.open ? " > " : " \\ge ");
        return m << end_value(iv.lower), m;
    }
    {
        m << end_value(iv.lower);
        m.note(iv.lower.open ? " < " : " <= ", iv.lower.open ? " < " : " \\le ");
    }
    m << K;
    if (!iv.upper.infinite) {
        m.note(iv.upper.open ? " < " : " <= ", iv.upper.open ? " < " : " \\le ");
        m << end_value(iv.upper);
    }
    return m;
}

std::string set_words(const std::vector<design::gain_interval_set>& set, const ex& K) {
    if (set.empty()) return "no " + math(K);
    std::string out;
    for (const auto& iv : set) out += (out.empty() ? "" : " or ") + math(interval_line(iv, K));
    return out;
}

json end_json(const design::gain_end& e) {
    if (e.infinite) return nullptr;
    return e.has_exact ? json(core::to_text(e.exact)) : json(core::format_significant(e.value, 12));
}

json intervals_json(const std::vector<design::gain_interval_set>& set) {
    json a = json::array();
    for (const auto& iv : set) {
        json o;
        o["lower"] = end_json(iv.lower);
        o["upper"] = end_json(iv.upper);
        o["lower_open"] = iv.lower.open;
        o["upper_open"] = iv.upper.open;
        o["lower_value"] = iv.lower.value;
        o["upper_value"] = iv.upper.infinite ? json(nullptr) : json(iv.upper.value);
        o["lower_reason"] = iv.lower.reason;
        o["upper_reason"] = iv.upper.infinite ? json(nullptr) : json(iv.upper.reason);
        o["exact"] = iv.lower.has_exact && (iv.upper.infinite || iv.upper.has_exact);
        a.push_back(o);
    }
    return a;
}

// "empty: e_ss (ramp) <= 1/5 needs 10 <= K, Mp <= 10 % needs K <= 2.86" — every spec that
// bounds K, in words.
std::string conflict_words(const design::admissible_result& r, const ex& K) {
    std::string out;
    for (const auto& c : r.specs) {
        bool all = c.set.size() == 1 && c.set[0].lower.value == 0 && c.set[0].upper.infinite;
        if (all || !c.searched) continue;
        out += (out.empty() ? "" : ", ") + spec_words(c) + " needs " + set_words(c.set, K);
    }
    return "empty: " + out;
}

} // namespace

std::string render_admissible(const design::admissible_result& r, const options& opt) {
    ex K = r.loop.symbolic_gain ? r.gain : ex(GiNaC::symbol("k"));
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "design";
        j["method"] = "specifications";
        put_expr(j, "L", r.loop.L);
        j["gain"] = core::to_text(K);
        j["type"] = r.type;
        j["admissible"] = intervals_json(r.admissible);
        j["empty"] = r.admissible.empty();
        json reasons = json::array();
        for (const auto& iv : r.admissible)
            reasons.push_back(
                {{"lower", iv.lower.reason},
                 {"upper", iv.upper.infinite ? json(nullptr) : json(iv.upper.reason)}});
        j["reasons"] = reasons;
        if (r.admissible.empty()) j["conflict"] = core::prose_text(conflict_words(r, K));
        json specs = json::array();
        for (const auto& c : r.specs) {
            json o;
            o["spec"] = c.name;
            o["limit"] = core::to_text(c.limit);
            o["set"] = intervals_json(c.set);
            o["exact"] = c.exact;
            o["searched"] = c.searched;
            o["method"] = c.method;
            specs.push_back(o);
        }
        j["specs"] = specs;
        j["exact"] = r.exact;
        j["notes"] = prose_list(r.notes);
        put_verification(j, r.check, opt.verify);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = "Admissible gains";
    math_line head;
    head.note("L(s) = ", "L(s) = ") << (r.loop.symbolic_gain ? r.loop.G : K * r.loop.G);
    rep.display({head});
    table t;
    t.caption = "What each specification allows";
    t.header = {"specification", "gains", "found by"};
    for (const auto& c : r.specs)
        t.rows.push_back({spec_label(c), text_line(c.searched ? set_words(c.set, K) : "—"),
                          text_line(c.method + (c.exact ? "" : " (numeric)"))});
    rep.add_table(t);
    std::vector<field> f;
    f.push_back({"admissible", text_line(r.admissible.empty() ? conflict_words(r, K)
                                                              : set_words(r.admissible, K))});
    for (const auto& iv : r.admissible) {
        std::string bound = "lower end: " + iv.lower.reason;
        if (!iv.upper.infinite) bound += "; upper end: " + iv.upper.reason;
        f.push_back({"bounded by", text_line(bound)});
    }
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
