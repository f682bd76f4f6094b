#include "render/compensator_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "render/frequency_render.h"
#include "render/json_support.h"
#include "render/report.h"

#include <cmath>

namespace sdomain::render {

using core::math;
using GiNaC::ex;

namespace {

void put_angle(json& j, const std::string& key, const design::angle_value& a) {
    if (a.has_exact) {
        j[key] = core::to_text(a.exact);
        j[key + "_latex"] = core::to_latex(a.exact);
    } else {
        j[key] = nullptr;
    }
    j[key + "_deg"] = a.deg;
    ex deg = a.degrees_shown();
    // the degrees exactly when the angle is a rational multiple of π (30 for π/6)
    j[key + "_deg_exact"] = a.has_exact && GiNaC::is_a<GiNaC::numeric>(deg) &&
                                    GiNaC::ex_to<GiNaC::numeric>(deg).is_rational()
                                ? json(core::to_text(deg))
                                : json(nullptr);
    j[key + "_exact"] = a.has_exact;
}

json specs_json(const std::optional<response::specs_result>& s, const std::string& note) {
    if (!s) return json{{"available", false}, {"note", note}};
    json j;
    auto put = [&](const char* k, const response::spec_value& v) {
        j[k] = v.value ? json(*v.value) : json(nullptr);
    };
    put("Mp", s->Mp);
    j["Mp_percent"] = s->Mp.value ? json(*s->Mp.value * 100) : json(nullptr);
    put("tp", s->tp);
    put("tr", s->tr);
    j["tr_definition"] = s->tr_definition;
    put("ts", s->ts);
    j["band_percent"] = s->band_percent;
    j["exact"] = false;
    return j;
}

json complex_values(const std::vector<ex>& v) {
    json a = json::array();
    for (const ex& z : v) {
        ex n = GiNaC::evalf(z);
        if (!GiNaC::is_a<GiNaC::numeric>(n)) {
            a.push_back(nullptr);
            continue;
        }
        const GiNaC::numeric& c = GiNaC::ex_to<GiNaC::numeric>(n);
        a.push_back(json::array({c.real().to_double(), c.imag().to_double()}));
    }
    return a;
}

std::string poles_text(const std::vector<ex>& v) {
    std::string out;
    for (const ex& z : v) out += (out.empty() ? "" : ", ") + math(frequency::shown_number(z));
    return out.empty() ? "none" : out;
}

ex shown(const ex& e) {
    ex v = GiNaC::evalf(e);
    return frequency::shown_number(v);
}

// An exact number and, when it is irrational, its decimal beside it.
bool is_float(const ex& e) {
    if (!GiNaC::is_a<GiNaC::numeric>(e)) return false;
    const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(e);
    return !n.real().is_rational() || !n.imag().is_rational();
}

math_line exact_and_value(const ex& e) {
    math_line m;
    if (is_float(e)) {
        m << shown(e);
        return m;
    }
    m << e;
    if (!GiNaC::is_a<GiNaC::numeric>(e) || !GiNaC::ex_to<GiNaC::numeric>(e).is_rational()) {
        m.note(" = ", " = ") << shown(e);
    }
    return m;
}

math_line angle_line(const design::angle_value& a) {
    math_line m;
    ex deg = a.degrees_shown();
    bool rational_deg =
        a.has_exact && GiNaC::is_a<GiNaC::numeric>(GiNaC::normal(a.exact / GiNaC::Pi));
    if (a.has_exact && !rational_deg) {
        m << a.exact;
        m.note(" rad = ", " = ");
    }
    m << deg;
    m.note("°", "^\\circ");
    return m;
}

void specs_fields(std::vector<field>& f, const std::optional<response::specs_result>& s,
                  const std::string& note) {
    if (!s) {
        f.push_back({"step specifications", text_line("not available: " + note)});
        return;
    }
    auto num = [](const std::optional<double>& v) -> ex {
        return v ? frequency::shown_number(GiNaC::numeric(*v)) : ex(0);
    };
    math_line m;
    if (s->Mp.value) m.note("Mp = ", "M_p = ") << num(*s->Mp.value * 100), m.note(" %", "\\,\\%");
    if (s->tp.value) m.note(",  tp = ", ",\\quad t_p = ") << num(s->tp.value);
    if (s->tr.value) m.note(",  tr = ", ",\\quad t_r = ") << num(s->tr.value);
    if (s->ts.value)
        m.note(",  ts = ", ",\\quad t_s = ") << num(s->ts.value),
            m.note(" (" + std::to_string(s->band_percent) + " %)",
                   "\\ (" + std::to_string(s->band_percent) + "\\,\\%)");
    f.push_back({"step specifications (numeric)", m});
}

math_line loop_line(const frequency::open_loop& loop) {
    math_line head;
    head.note("G(s) = ", "G(s) = ") << (loop.H.is_equal(1) ? loop.G : loop.G * loop.H);
    return head;
}

std::string lead_json(const design::lead_result& r, const options& opt) {
    json j;
    j["command"] = "design";
    j["method"] = "lead";
    put_expr(j, "L", r.loop.L);
    put_expr(j, "desired_pole", r.s0);
    put_angle(j, "angle_G", r.angle_G);
    put_angle(j, "angle_deficiency", r.deficiency);
    j["lead_needed"] = r.lead_needed;
    j["placement"] = r.method;
    if (r.designed || r.method == "gain") {
        put_expr(j, "compensator", r.compensator);
        put_algebraic(j, "K", r.K);
    } else {
        j["compensator"] = nullptr;
        j["K"] = nullptr;
    }
    if (r.designed) {
        put_algebraic(j, "zero", r.zero);
        put_algebraic(j, "pole", r.pole);
        put_angle(j, "zero_angle", r.zero_angle);
        put_angle(j, "pole_angle", r.pole_angle);
        put_expr(j, "characteristic_polynomial", r.characteristic);
        j["closed_loop_poles"] = expr_list(r.closed_loop_poles);
        j["closed_loop_poles_value"] = complex_values(r.closed_loop_poles);
        j["other_poles"] = expr_list(r.other_poles);
        j["poles_exact"] = r.poles_exact;
        j["desired_pole_is_closed_loop_pole"] = r.s0_is_pole;
        j["dominant"] = r.dominant;
        j["dominance_ratio"] = r.dominance;
        j["specs"] = specs_json(r.specs, r.specs_note);
    } else {
        j["closed_loop_poles"] = nullptr;
    }
    json terms = json::array();
    for (const auto& t : r.terms) {
        json a;
        a["kind"] = t.is_zero ? "zero" : "pole";
        put_expr(a, "at", t.root);
        a["multiplicity"] = t.multiplicity;
        put_angle(a, "angle", t.angle);
        terms.push_back(a);
    }
    j["angles"] = terms;
    j["notes"] = prose_list(r.notes);
    put_verification(j, r.check, opt.verify);
    put_steps(j, r.steps, opt);
    return dump(j);
}

std::string lag_json(const design::lag_result& r, const options& opt) {
    json j;
    j["command"] = "design";
    j["method"] = "lag";
    put_expr(j, "L", r.loop.L);
    j["type"] = r.type;
    j["constant"] = r.constant;
    put_expr(j, "K", r.K);
    j["K_value"] = number_value(r.K);
    j["K_exact"] = r.K_exact;
    j["K_from"] = r.K_source;
    put_expr(j, "desired_pole", r.s0);
    j["desired_pole_exact"] = !is_float(r.s0);
    put_expr(j, "constant_needed", r.constant_needed);
    if (r.constant_infinite)
        j["constant_now"] = "oo";
    else
        put_expr(j, "constant_now", r.constant_now);
    j["lag_needed"] = r.lag_needed;
    if (r.lag_needed) {
        put_expr(j, "beta", r.beta);
        j["beta_value"] = number_value(r.beta);
        put_expr(j, "zero", r.zero);
        j["zero_value"] = number_value(r.zero);
        j["zero_exact"] = !is_float(r.zero);
        j["zero_rule"] = core::prose_text(r.zero_rule);
        put_expr(j, "pole", r.pole);
        j["pole_value"] = number_value(r.pole);
        put_expr(j, "compensator", r.compensator);
        put_expr(j, "constant_with_lag", GiNaC::normal(r.constant_now * r.zero / r.pole));
        put_angle(j, "angle_deficiency", r.angle);
        j["magnitude_ratio"] = r.magnitude;
        j["closed_loop_poles"] = expr_list(r.closed_loop_poles);
        j["closed_loop_poles_value"] = complex_values(r.closed_loop_poles);
        j["poles_exact"] = r.poles_exact;
        put_expr(j, "dominant_pole", r.new_pole);
        j["dominant_zeta"] = r.new_zeta;
        j["dominant_shift"] = r.shift;
        j["specs"] = specs_json(r.specs, r.specs_note);
    } else {
        j["compensator"] = nullptr;
        j["closed_loop_poles"] = nullptr;
    }
    j["notes"] = prose_list(r.notes);
    put_verification(j, r.check, opt.verify);
    put_steps(j, r.steps, opt);
    return dump(j);
}

} // namespace

std::string render_lead(const design::lead_result& r, const options& opt) {
    if (opt.fmt == format::json) return lead_json(r, opt);
    report rep;
    rep.title = "Lead compensator for " + math(core::math_line().note("s0 = ", "s_0 = ") << r.s0);
    rep.display({loop_line(r.loop)});
    std::vector<field> f;
    f.push_back({"desired pole", exact_and_value(r.s0)});
    f.push_back({"angle of " + math("G(s0)", "G(s_0)"), angle_line(r.angle_G)});
    f.push_back({"angle deficiency", angle_line(r.deficiency)});
    if (r.designed) {
        f.push_back(
            {r.method == "bisector" ? "compensator zero (bisector)" : "compensator zero (given)",
             exact_and_value(-r.zero.exact)});
        f.push_back({"compensator pole", exact_and_value(-r.pole.exact)});
        f.push_back({math("K", "K") + " (magnitude criterion)", exact_and_value(r.K.exact)});
        math_line c;
        c.note("Gc(s) = ", "G_c(s) = ");
        if (GiNaC::is_a<GiNaC::add>(r.K.exact)) {
            c.note("(", "\\left(") << r.K.exact;
            c.note(")", "\\right)");
        } else {
            c << r.K.exact;
        }
        c.note(" * ", " \\cdot ");
        c.frac(GiNaC::symbol("s") + r.zero.exact, GiNaC::symbol("s") + r.pole.exact);
        f.push_back({"compensator", c});
        f.push_back({"closed-loop poles", text_line(poles_text(r.closed_loop_poles))});
        f.push_back({math("s0", "s_0") + " a closed-loop pole",
                     text_line(r.s0_is_pole ? "yes, exactly" : "no")});
        f.push_back({"dominant", text_line(r.dominant ? "yes" : "no")});
        specs_fields(f, r.specs, r.specs_note);
    } else if (r.method == "gain") {
        f.push_back({math("K", "K") + " (the gain alone)", exact_and_value(r.K.exact)});
    }
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

std::string render_lag(const design::lag_result& r, const options& opt) {
    if (opt.fmt == format::json) return lag_json(r, opt);
    std::string kn = r.request.order == 0 ? "Kp" : r.request.order == 1 ? "Kv" : "Ka";
    std::string kl = r.request.order == 0 ? "K_p" : r.request.order == 1 ? "K_v" : "K_a";
    report rep;
    rep.title = "Lag compensator for " +
                math(core::math_line().note("e_ss = ", "e_{ss} = ") << r.request.ess);
    rep.display({loop_line(r.loop)});
    std::vector<field> f;
    f.push_back({r.K_source == "zeta"
                     ? "gain " + math("K", "K") + " for " +
                           math(core::math_line().note("zeta = ", "\\zeta = ") << *r.request.zeta)
                     : "gain (as given)",
                 exact_and_value(r.K)});
    f.push_back({"dominant pole", exact_and_value(r.s0)});
    f.push_back({math(kn, kl) + " needed", expr_line(r.constant_needed)});
    if (r.constant_infinite) {
        math_line inf;
        inf.note("oo", "\\infty");
        f.push_back({math(kn, kl) + " now", inf});
    } else {
        f.push_back({math(kn, kl) + " now", expr_line(r.constant_now)});
    }
    if (r.lag_needed) {
        f.push_back({math("beta", "\\beta") + " (improvement)", exact_and_value(r.beta)});
        f.push_back({math(kn, kl) + " with the lag",
                     expr_line(GiNaC::normal(r.constant_now * r.zero / r.pole))});
        f.push_back({"compensator zero", exact_and_value(-r.zero)});
        f.push_back({"compensator pole", exact_and_value(-r.pole)});
        math_line c;
        c.note("Gc(s) = ", "G_c(s) = ");
        c.frac(GiNaC::symbol("s") + (is_float(r.zero) ? shown(r.zero) : r.zero),
               GiNaC::symbol("s") + (is_float(r.pole) ? shown(r.pole) : r.pole));
        f.push_back({"compensator", c});
        f.push_back({"angle at the dominant pole", angle_line(r.angle)});
        f.push_back(
            {"closed-loop poles with the lag" + std::string(r.poles_exact ? "" : " (numeric)"),
             text_line(poles_text(r.closed_loop_poles))});
        math_line np;
        np << shown(r.new_pole);
        np.note(",  zeta = ", ",\\quad \\zeta = ")
            << frequency::shown_number(GiNaC::numeric(r.new_zeta));
        f.push_back({"dominant pole with the lag", np});
        specs_fields(f, r.specs, r.specs_note);
    }
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
