#include "render/tf_render.h"

#include "core/print.h"
#include "render/json_support.h"
#include "render/report.h"

namespace sdomain::render {

using GiNaC::ex;

namespace {

math_line root_list(const core::root_set& rs) {
    math_line m;
    if (rs.roots.empty() && rs.complete) {
        m.note("none", "\\text{none}");
        return m;
    }
    bool first = true;
    for (const auto& r : rs.roots) {
        if (!first) m.note(", ", ",\\ ");
        first = false;
        m << r.value;
        if (r.multiplicity > 1)
            m.note(" (x" + std::to_string(r.multiplicity) + ")", "\\ (\\times " + std::to_string(r.multiplicity) + ")");
    }
    for (const auto& f : rs.factors) {
        if (f.solved) continue;
        if (!first) m.note(", ", ",\\ ");
        first = false;
        m.note("roots of ", "\\text{roots of } ") << f.expr;
    }
    if (!rs.exact) m.note("  (numeric)", "\\quad(\\text{numeric})");
    return m;
}

json roots_detail(const core::root_set& rs) {
    json a = json::array();
    for (const auto& r : rs.roots) {
        json o;
        o["value"] = text(r.value);
        o["multiplicity"] = r.multiplicity;
        o["exact"] = r.exact;
        if (r.has_approx) o["value_numeric"] = {r.approx.real(), r.approx.imag()};
        o["factor"] = text(rs.factors[r.factor].expr);
        a.push_back(o);
    }
    return a;
}

json factors_json(const core::root_set& rs) {
    json a = json::array();
    for (const auto& f : rs.factors) {
        json o;
        o["factor"] = text(f.expr);
        o["multiplicity"] = f.multiplicity;
        o["degree"] = f.degree;
        o["exact"] = f.exact && f.solved;
        o["solved"] = f.solved;
        a.push_back(o);
    }
    return a;
}

} // namespace

std::string render_tf(const core::tf_result& r, const options& opt) {
    const auto& g = r.g;
    const ex &num = r.numerator, &den = r.denominator;

    if (opt.fmt == format::json) {
        json j;
        j["command"] = "tf";
        bool delayed = !g.delay.is_zero();
        j["transfer_function"] = core::fraction_text(num, den) + (delayed ? "*" + text(r.delay_factor) : "");
        j["transfer_function_latex"] =
            core::fraction_latex(num, den) + (delayed ? " " + core::to_latex(r.delay_factor) : "");
        put_expr(j, "numerator", num);
        put_expr(j, "denominator", den);
        if (!g.delay.is_zero()) put_expr(j, "delay", g.delay);
        j["order"] = r.order;
        j["relative_degree"] = r.relative_degree;
        j["poles"] = expr_list(r.poles.values_with_multiplicity());
        j["zeros"] = expr_list(r.zeros.values_with_multiplicity());
        j["poles_detail"] = roots_detail(r.poles);
        j["zeros_detail"] = roots_detail(r.zeros);
        j["exact"] = r.poles.exact && r.zeros.exact;
        if (r.dc_gain_infinite) j["dc_gain"] = "oo";
        else put_expr(j, "dc_gain", r.dc_gain);
        j["dc_gain_value"] = r.dc_gain_infinite ? json(nullptr) : number_value(r.dc_gain);
        j["type"] = r.type;
        j["proper"] = r.proper;
        j["strictly_proper"] = r.strictly_proper;
        if (!g.cancelled.is_equal(1)) j[g.reduced ? "cancelled" : "common_factor"] = text(g.cancelled);
        put_verification(j, r.check, opt.verify);
        j["hidden_modes"] = hidden_modes_json(r.hidden_modes);
        j["notes"] = r.notes;
        if (opt.steps) j["steps"] = steps_json(r.steps);
        return dump(j);
    }

    report rep;
    rep.title = "Transfer function";
    math_line head;
    head.note("G(s)", "G(s)").eq().frac(num, den);
    if (!g.delay.is_zero()) head.note("*", " ") << r.delay_factor;
    rep.display({head});
    std::vector<field> f;
    f.push_back({"numerator", expr_line(num)});
    f.push_back({"denominator", expr_line(den)});
    if (!g.delay.is_zero()) f.push_back({"delay", expr_line(g.delay)});
    f.push_back({"order", text_line(std::to_string(r.order), std::to_string(r.order))});
    f.push_back({"poles", root_list(r.poles)});
    f.push_back({"zeros", root_list(r.zeros)});
    math_line dc;
    if (r.dc_gain_infinite) dc.note("oo (pole at s = 0)", "\\infty \\ (\\text{pole at } s = 0)");
    else dc << r.dc_gain;
    f.push_back({"DC gain", dc});
    f.push_back({"type", text_line(std::to_string(r.type), std::to_string(r.type))});
    std::string prop = r.strictly_proper ? "strictly proper" : r.proper ? "proper (not strictly)" : "improper";
    prop += " (relative degree " + std::to_string(r.relative_degree) + ")";
    f.push_back({"properness", text_line(prop)});
    if (!r.hidden_modes.empty()) f.push_back(hidden_modes_field(r.hidden_modes));
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

std::string render_roots(const core::roots_result& r, const options& opt) {
    const ex& p = r.expr;
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "roots";
        put_expr(j, "polynomial", p);
        j["degree"] = r.p.degree();
        j["roots"] = expr_list(r.roots.values_with_multiplicity());
        j["distinct_roots"] = roots_detail(r.roots);
        j["factors"] = factors_json(r.roots);
        put_expr(j, "content", r.roots.content);
        j["exact"] = r.roots.exact;
        j["complete"] = r.roots.complete;
        put_verification(j, r.check, opt.verify);
        j["notes"] = r.notes;
        if (opt.steps) j["steps"] = steps_json(r.steps);
        return dump(j);
    }
    report rep;
    rep.title = "Roots";
    math_line head;
    head << p;
    ex fac = r.roots.content;
    for (const auto& f : r.roots.factors) fac *= GiNaC::pow(f.expr, f.multiplicity);
    head.eq() << fac;
    rep.display({head});
    table t;
    t.header = {"root", "multiplicity", "exact"};
    for (const auto& rt : r.roots.roots)
        t.rows.push_back({expr_line(rt.value), text_line(std::to_string(rt.multiplicity), std::to_string(rt.multiplicity)),
                          text_line(rt.exact ? "yes" : "no (numeric)")});
    for (const auto& f : r.roots.factors)
        if (!f.solved) {
            math_line m;
            m.note("roots of ", "\\text{roots of } ") << f.expr;
            t.rows.push_back({m, text_line(std::to_string(f.multiplicity), std::to_string(f.multiplicity)), text_line("no closed form")});
        }
    rep.add_table(t);
    if (opt.verify) rep.fields({verification_field(r.check)});
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
