#include "render/bode_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"

#include <cmath>

namespace sdomain::render {

using core::math;
using GiNaC::ex;

namespace {

json finite(double v, bool known = true) {
    if (!known || !std::isfinite(v)) return nullptr;
    return v;
}

json corner_json(const frequency::bode_corner& c) {
    json j;
    j["omega"] = text(c.omega);
    j["omega_value"] = c.omega_value;
    j["kind"] = c.pole ? "pole" : "zero";
    j["order"] = c.order;
    j["factor"] = c.quadratic ? "quadratic" : "real";
    j["multiplicity"] = c.multiplicity;
    if (c.quadratic) {
        j["zeta"] = text(c.zeta);
        j["zeta_value"] = c.zeta_value;
    }
    j["right_half_plane"] = c.right_half_plane;
    j["bode_factor"] = c.factor_text;
    j["bode_factor_latex"] = c.factor_latex;
    j["slope_change_db_per_decade"] = c.slope_change;
    j["phase_change_deg"] = c.phase_change;
    j["exact"] = c.exact;
    return j;
}

json magnitude_json(const frequency::magnitude_segment& m) {
    json j;
    j["from"] = text(m.from);
    j["to"] = m.to_infinite ? std::string("oo") : text(m.to);
    j["slope_db_per_decade"] = m.slope;
    j["from_magnitude"] = m.from.is_zero() ? json(nullptr) : json(text(m.from_magnitude));
    j["from_db_value"] = finite(m.from_db, m.from_db_known);
    j["to_magnitude"] = m.to_infinite ? json(nullptr) : json(text(m.to_magnitude));
    j["to_db_value"] = finite(m.to_db, m.to_db_known);
    return j;
}

json phase_json(const frequency::phase_segment& p) {
    json j;
    j["from"] = text(p.from);
    j["to"] = p.to_infinite ? std::string("oo") : text(p.to);
    j["from_phase_deg"] = text(p.from_phase);
    j["from_phase_value"] = finite(p.from_phase_value);
    j["to_phase_deg"] = text(p.to_phase);
    j["to_phase_value"] = finite(p.to_phase_value);
    j["slope_deg_per_decade"] = text(p.slope);
    j["slope_deg_per_decade_value"] = finite(p.slope_value);
    if (p.jump) j["jump"] = true;
    return j;
}

json resonance_json(const frequency::bode_resonance& r) {
    json j;
    j["omega_n"] = text(r.omega_n);
    j["zeta"] = text(r.zeta);
    put_expr(j, "omega_r", r.omega_r);
    j["omega_r_value"] = r.omega_r_value;
    put_expr(j, "M_r", r.M_r);
    j["M_r_value"] = r.M_r_value;
    j["M_r_db_value"] = r.M_r_db;
    j["exact"] = r.exact;
    return j;
}

json bandwidth_json(const frequency::bode_bandwidth& b) {
    json j;
    j["computed"] = b.computed;
    put_expr(j, "closed_loop", b.T);
    if (!b.computed) {
        j["omega"] = nullptr;
        j["note"] = core::prose_text(b.reason);
        return j;
    }
    const auto& w = b.crossings.front();
    j["omega"] = text(w.omega);
    j["omega_value"] = w.omega_value;
    j["exact"] = w.exact;
    j["T0"] = text(b.T0);
    j["equation_in_omega_squared"] = text(b.equation) + " = 0";
    json all = json::array();
    for (const auto& c : b.crossings)
        all.push_back(
            {{"omega", text(c.omega)}, {"omega_value", c.omega_value}, {"exact", c.exact}});
    j["crossings"] = all;
    return j;
}

std::string render_json(const frequency::bode_result& r, const options& opt) {
    json j;
    j["command"] = "bode";
    put_expr(j, "G", r.G);
    put_expr(j, "bode_gain", r.bode_gain);
    j["bode_gain_value"] = r.bode_gain_numeric ? finite(r.bode_gain_value) : json(nullptr);
    j["type"] = r.type;
    j["bode_form"] = r.bode_form_text;
    j["bode_form_latex"] = r.bode_form_latex;
    put_expr(j, "delay", r.delay);
    json cs = json::array();
    for (const auto& c : r.corners) cs.push_back(corner_json(c));
    j["corner_frequencies"] = cs;
    json ms = json::array();
    for (const auto& m : r.magnitude) ms.push_back(magnitude_json(m));
    j["magnitude_asymptotes"] = ms;
    j["low_frequency_slope_db_per_decade"] = r.low_slope;
    j["high_frequency_slope_db_per_decade"] = r.high_slope;
    j["magnitude_at_1"] = text(r.low_magnitude_at_1);
    put_expr(j, "low_frequency_line_db", r.low_line_db);
    j["db_at_1_value"] = finite(r.low_db_at_1, r.low_db_known);
    json ps = json::array();
    for (const auto& p : r.phase) ps.push_back(phase_json(p));
    j["phase_asymptotes"] = ps;
    j["phase_approximation"] =
        "Nise: real factor linear from w_c/10 to 10*w_c (+-90 deg per order), quadratic pair "
        "from wn/10 to 10*wn (+-180 deg); zeta = 0: a jump at wn";
    j["low_frequency_phase_deg"] = text(r.low_phase);
    j["high_frequency_phase_deg"] = text(r.high_phase);
    json rs = json::array();
    for (const auto& x : r.resonances) rs.push_back(resonance_json(x));
    j["resonances"] = rs;
    j["bandwidth"] = bandwidth_json(r.bandwidth);
    j["exact"] = r.exact;
    j["notes"] = prose_list(r.notes);
    put_verification(j, r.check, opt.verify);
    put_steps(j, r.steps, opt);
    return dump(j);
}

std::string deg_plain(const ex& e) {
    return core::to_display(e) + " deg";
}

math_line deg_line(const ex& e) {
    math_line l;
    l.note(deg_plain(e), core::to_latex(e) + "^\\circ");
    return l;
}

math_line slope_line(int slope, bool signed_change = false) {
    std::string n = (signed_change && slope > 0 ? "+" : "") + std::to_string(slope);
    math_line l;
    l.note(n + " dB/decade", n + "\\ \\text{dB/decade}");
    return l;
}

math_line to_line(bool infinite, const ex& e) {
    math_line l;
    if (infinite)
        l.note("oo", "\\infty");
    else
        l << e;
    return l;
}

/// A level in dB: the value, or 20 log10 of the exact magnitude when a parameter is in it.
math_line db_line(double v, bool known, const ex& magnitude = 0) {
    if (!known) {
        if (magnitude.is_zero()) return text_line("");
        math_line l;
        l.note("20 log10(" + core::to_display(magnitude) + ") dB",
               "20\\log_{10}\\left(" + core::to_latex(magnitude) + "\\right)\\ \\text{dB}");
        return l;
    }
    std::string n = core::format_significant(v, 6);
    math_line l;
    l.note(n + " dB", n + "\\ \\text{dB}");
    return l;
}

math_line deg_value_line(double v) {
    std::string n = core::format_significant(v, 6);
    math_line l;
    l.note(n + " deg", n + "^\\circ");
    return l;
}

table corners_table(const frequency::bode_result& r) {
    table t;
    t.caption = "Corner frequencies";
    t.header = {core::math("w_c", "\\omega_c"), "kind",        "Bode factor", "order",
                core::math_name("zeta"),        "slope change"};
    for (const auto& c : r.corners) {
        std::string kind = std::string(c.pole ? "pole" : "zero") + (c.quadratic ? " pair" : "") +
                           (c.right_half_plane ? " (RHP)" : "");
        math_line z = c.quadratic ? expr_line(c.zeta) : text_line("");
        std::string m =
            c.pole ? "-" + std::to_string(c.multiplicity) : std::to_string(c.multiplicity);
        math_line f;
        if (m == "1")
            f.note(c.factor_text, c.factor_latex);
        else
            f.note("(" + c.factor_text + ")^" + m,
                   "\\left(" + c.factor_latex + "\\right)^{" + m + "}");
        t.rows.push_back({expr_line(c.omega), text_line(kind), f,
                          text_line(std::to_string(c.order)), z, slope_line(c.slope_change, true)});
    }
    return t;
}

table magnitude_table(const frequency::bode_result& r) {
    table t;
    t.caption = "Magnitude asymptotes";
    t.header = {"from", "to", "slope", "level at from", "level at to"};
    for (const auto& m : r.magnitude)
        t.rows.push_back(
            {expr_line(m.from), to_line(m.to_infinite, m.to), slope_line(m.slope),
             db_line(m.from_db, m.from_db_known, m.from.is_zero() ? ex(0) : m.from_magnitude),
             db_line(m.to_db, m.to_db_known, m.to_infinite ? ex(0) : m.to_magnitude)});
    return t;
}

table phase_table(const frequency::bode_result& r) {
    table t;
    t.caption = "Phase asymptotes (Nise's straight lines)";
    t.header = {"from", "to", "phase at from", "phase at to", "slope per decade"};
    for (const auto& p : r.phase) {
        math_line sl = deg_value_line(p.slope_value);
        t.rows.push_back({expr_line(p.from), to_line(p.to_infinite, p.to),
                          deg_value_line(p.from_phase_value), deg_value_line(p.to_phase_value),
                          p.jump ? text_line("jump") : sl});
    }
    return t;
}

} // namespace

std::string render_bode(const frequency::bode_result& r, const options& opt) {
    if (opt.fmt == format::json) return render_json(r, opt);
    report rep;
    rep.title = "Bode asymptotes";
    math_line head;
    head.note("G(s)", "G(s)").eq() << r.G;
    head.eq().note(r.bode_form_text, r.bode_form_latex);
    rep.display({head});
    std::vector<field> f;
    f.push_back({"Bode gain " + math("K_B", "K_B"), expr_line(r.bode_gain)});
    f.push_back({"type " + math("N", "N"), text_line(std::to_string(r.type))});
    f.push_back({"low-frequency slope", slope_line(r.low_slope)});
    f.push_back({"high-frequency slope", slope_line(r.high_slope)});
    f.push_back({"low-frequency line at " + math("w = 1", "\\omega = 1"),
                 db_line(r.low_db_at_1, r.low_db_known, r.low_magnitude_at_1)});
    f.push_back({"phase at low frequency", deg_line(r.low_phase)});
    f.push_back({"phase at high frequency", deg_line(r.high_phase)});
    rep.fields(f);
    if (!r.corners.empty()) rep.add_table(corners_table(r));
    rep.add_table(magnitude_table(r));
    rep.add_table(phase_table(r));
    std::vector<field> extra;
    for (const auto& x : r.resonances) {
        math_line l;
        l.note("w_r = ", "\\omega_r = ") << x.omega_r;
        l.note(", M_r = ", ",\\ M_r = ") << x.M_r;
        l.note(" (" + core::format_significant(x.M_r_db, 6) + " dB)",
               "\\ (" + core::format_significant(x.M_r_db, 6) + "\\ \\text{dB})");
        extra.push_back({"resonance", l});
    }
    if (r.bandwidth.computed) {
        const auto& w = r.bandwidth.crossings.front();
        math_line l;
        l << w.omega;
        if (w.exact)
            l.note(" = " + core::format_significant(w.omega_value, 12),
                   " = " + core::format_significant(w.omega_value, 12));
        extra.push_back({"closed-loop bandwidth " + math("w_BW", "\\omega_{BW}"), l});
    } else {
        extra.push_back({"closed-loop bandwidth", text_line(r.bandwidth.reason)});
    }
    if (opt.verify) extra.push_back(verification_field(r.check));
    rep.fields(extra);
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
