#include "render/zn_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "core/refusals.h"
#include "frequency/crossings.h"
#include "render/json_support.h"
#include "render/report.h"

#include <cmath>

namespace sdomain::render {

using core::math;
using GiNaC::ex;

namespace {

bool is_rational_number(const ex& e) {
    return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
}

// An exact value with its decimal beside it when it is not a plain rational: √2·π/2 ≈ 2.221.
math_line value_line(const ex& e, bool exact) {
    math_line m;
    std::optional<GiNaC::numeric> n = core::numeric_value(e);
    if (!exact && n) {
        m << frequency::shown_number(e);
        return m;
    }
    m << e;
    if (n && !is_rational_number(e)) m.note(" ≈ " + core::format_significant(n->to_double(), 4),
                                            " \\approx " + core::format_significant(n->to_double(), 4));
    return m;
}

void put_number(json& j, const std::string& key, const ex& e, bool exact,
                const std::string& algebraic = {}) {
    if (!algebraic.empty() && algebraic.find("CRootOf") != std::string::npos)
        j[key] = algebraic;
    else
        put_expr(j, key, e);
    j[key + "_value"] = number_value(e);
    (void)exact;
}

json specs_json(const design::zn_row& row, int band) {
    if (!row.specs) return nullptr;
    const response::specs_result& s = *row.specs;
    json j;
    j["exact"] = false;
    auto put = [&](const char* key, const response::spec_value& v) {
        if (v.value)
            j[key] = *v.value;
        else
            j[key] = nullptr;
    };
    put("td", s.td);
    put("tr", s.tr);
    j["tr_definition"] = s.tr_definition;
    put("tp", s.tp);
    put("Mp", s.Mp);
    j["Mp_percent"] = s.Mp.value ? json(*s.Mp.value * 100) : json(nullptr);
    put("ts", s.ts);
    j["band_percent"] = band;
    put_expr(j, "final_value", s.final_value);
    return j;
}

json table_json(const design::zn_result& r) {
    json rows = json::array();
    for (const auto& row : r.table) {
        json a;
        a["controller"] = row.controller;
        put_number(a, "Kp", row.Kp, r.exact);
        if (row.has_ti)
            put_number(a, "Ti", row.Ti, r.exact);
        else {
            a["Ti"] = "oo";
            a["Ti_value"] = nullptr;
        }
        put_number(a, "Td", row.Td, r.exact);
        put_number(a, "Ki", row.Ki, r.exact);
        put_number(a, "Kd", row.Kd, r.exact);
        put_expr(a, "C", row.C);
        if (!r.symbolic) {
            a["specs"] = specs_json(row, r.band_percent);
            if (!row.specs_note.empty()) a["specs_note"] = core::prose_text(row.specs_note);
            a["tuned_loop_stable"] = !row.unstable;
        }
        rows.push_back(a);
    }
    return rows;
}

std::string render_json(const design::zn_result& r, const options& opt) {
    json j;
    j["command"] = "design";
    j["method"] = "zn";
    put_expr(j, "G", r.G);
    j["gain"] = core::to_text(r.gain);
    j["gain_multiplies_loop"] = !r.gain_in_loop;
    put_expr(j, "characteristic", r.characteristic);
    j["ultimate_gain"] = r.found;
    if (!r.found) {
        j["Ku"] = nullptr;
        j["omega_u"] = nullptr;
        j["Pu"] = nullptr;
        j["table"] = json::array();
        j["reason"] = core::prose_text(r.none_reason);
    } else {
        put_number(j, "Ku", r.Ku, r.exact, r.Ku_text);
        put_number(j, "omega_u", r.omega_u, r.exact);
        put_number(j, "Pu", r.Pu, r.exact);
        j["exact"] = r.exact;
        if (!r.symbolic) {
            json range;
            range["lower"] = core::to_text(r.stable_lower);
            range["upper"] = j["Ku"];
            j["stable_range"] = range;
        }
        j["table"] = table_json(r);
        if (!r.symbolic) j["band_percent"] = r.band_percent;
    }
    json others = json::array();
    for (const auto& c : r.others) {
        json o;
        put_number(o, "K", c.K, true);
        if (c.kind == "imaginary_axis") put_number(o, "omega", c.omega, true);
        o["kind"] = c.kind;
        others.push_back(o);
    }
    j["other_crossings"] = others;
    j["conditions"] = prose_list(r.conditions);
    j["notes"] = prose_list(r.notes);
    put_verification(j, r.check, opt.verify);
    put_steps(j, r.steps, opt);
    return dump(j);
}

std::string gain_name(const design::zn_result& r, const std::string& sub) {
    return math(core::to_text(r.gain) + sub, core::to_latex(r.gain) + "_" + sub);
}

table settings_table(const design::zn_result& r) {
    table t;
    t.caption = "Ziegler–Nichols settings (closed-loop method), " +
                math("C(s) = Kp + Ki/s + Kd*s", "C(s) = K_p + K_i/s + K_d s");
    t.header = {"controller", math("Kp", "K_p"), math("Ti", "T_i"), math("Td", "T_d"),
                math("Ki", "K_i"), math("Kd", "K_d")};
    for (const auto& row : r.table) {
        math_line inf;
        inf.note("∞", "\\infty");
        t.rows.push_back({text_line(row.controller), value_line(row.Kp, r.exact),
                          row.has_ti ? value_line(row.Ti, r.exact) : inf,
                          value_line(row.Td, r.exact), value_line(row.Ki, r.exact),
                          value_line(row.Kd, r.exact)});
    }
    return t;
}

std::string seconds(const std::optional<double>& v) {
    return v ? core::format_significant(*v, 4) : std::string("none");
}

table specs_table(const design::zn_result& r) {
    table t;
    t.caption = r.gain_in_loop
                    ? "Unit-step response of each tuned loop " +
                          math("C(s)*L0(s)/(1 + C(s)*L0(s))", "C(s)L_0(s)/(1 + C(s)L_0(s))") +
                          ", " + math("C(s)", "C(s)") + " in place of " + math(r.gain) + " (numeric)"
                    : "Unit-step response of each tuned loop " +
                          math("C(s)*G(s)/(1 + C(s)*G(s))", "C(s)G(s)/(1 + C(s)G(s))") +
                          " (numeric)";
    t.header = {"controller", math("Mp", "M_p"), math("tp", "t_p"), math("tr", "t_r"),
                math("ts", "t_s") + " (" + std::to_string(r.band_percent) + " %)"};
    for (const auto& row : r.table) {
        if (!row.specs) {
            t.rows.push_back({text_line(row.controller), text_line(row.unstable ? "unstable (see the notes)" : "not computed (see the notes)"),
                              text_line(""), text_line(""), text_line("")});
            continue;
        }
        const auto& s = *row.specs;
        std::string mp = s.Mp.value ? core::format_significant(*s.Mp.value * 100, 4) + " %"
                                    : std::string("none");
        t.rows.push_back({text_line(row.controller), text_line(mp), text_line(seconds(s.tp.value)),
                          text_line(seconds(s.tr.value) +
                                    (s.tr_definition.empty() ? "" : " (" + s.tr_definition + ")")),
                          text_line(seconds(s.ts.value))});
    }
    return t;
}

} // namespace

std::string render_ziegler_nichols(const design::zn_result& r, const options& opt) {
    if (opt.fmt == format::json) return render_json(r, opt);
    report rep;
    if (r.gain_in_loop)
        rep.title = "Ziegler–Nichols tuning of the gain " + math(r.gain);
    else
        rep.title = "Ziegler–Nichols tuning of " + math("G(s)", "G(s)");
    math_line head;
    head.note("G(s) = ", "G(s) = ") << r.G;
    rep.display({head});
    std::vector<field> f;
    if (!r.found) {
        f.push_back({"ultimate gain", text_line("none: " + r.none_reason)});
    } else {
        math_line ku = value_line(r.Ku, r.exact);
        f.push_back({"ultimate gain " + gain_name(r, "u"), ku});
        f.push_back({"crossing frequency " + math("omega_u", "\\omega_u"), value_line(r.omega_u, r.exact)});
        f.push_back({"ultimate period " + math("Pu = 2*pi/omega_u", "P_u = 2\\pi/\\omega_u"),
                     value_line(r.Pu, r.exact)});
        if (!r.symbolic)
            f.push_back({"stable proportional gains", text_line(design::stable_range(r))});
        for (const auto& c : r.conditions) f.push_back({"requires", text_line(c)});
    }
    if (!r.others.empty()) {
        std::string o;
        for (const auto& c : r.others) {
            o += (o.empty() ? "" : "; ") +
                 math(core::math_line().note(core::to_text(r.gain) + " = ",
                                             core::to_latex(r.gain) + " = ")
                      << frequency::shown_number(c.K));
            if (c.kind == "imaginary_axis")
                o += " (" + math(core::math_line().note("omega = ", "\\omega = ")
                                    << frequency::shown_number(c.omega)) + ")";
            else if (c.kind == "origin")
                o += " (a root at " + math("s = 0", "s = 0") + ")";
        }
        f.push_back({"other ends of stable ranges", text_line(o)});
    }
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    if (r.found) {
        rep.add_table(settings_table(r));
        if (!r.symbolic) rep.add_table(specs_table(r));
    }
    rep.notes = r.notes;
    for (const auto& row : r.table)
        if (!row.specs && !row.specs_note.empty() && !r.symbolic)
            rep.notes.push_back(row.unstable ? row.specs_note
                                             : "no step specs for the " + row.controller +
                                                   " loop: " + row.specs_note);
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
