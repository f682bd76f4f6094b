#include "render/tf_render.h"

#include "core/print.h"
#include "render/json_support.h"
#include "render/report.h"

namespace sdomain::render {

using GiNaC::ex;

namespace {

void add_values(math_line& m, const std::vector<ex>& values, int multiplicity, bool& first) {
    for (const auto& v : values) {
        if (!first) m.note(", ", ",\\ ");
        first = false;
        m << v;
        if (multiplicity > 1)
            m.note(" (x" + std::to_string(multiplicity) + ")",
                   "\\ (\\times " + std::to_string(multiplicity) + ")");
    }
}

// The roots of a root set, and for a factor without a closed form "no closed form: the
// roots of <factor>" (never "none" for a nonconstant polynomial).
math_line root_list(const core::root_set& rs) {
    math_line m;
    if (rs.roots.empty() && rs.complete) {
        m.note("none", "\\text{none}");
        return m;
    }
    bool first = true;
    for (const auto& r : rs.roots) add_values(m, {r.value}, r.multiplicity, first);
    for (const auto& f : rs.factors) {
        if (f.solved) continue;
        if (!first) m.note(", ", ",\\ ");
        first = false;
        m.note("no closed form: the roots of ", "\\text{no closed form: the roots of } ") << f.expr;
        if (f.multiplicity > 1)
            m.note(" (x" + std::to_string(f.multiplicity) + ")",
                   "\\ (\\times " + std::to_string(f.multiplicity) + ")");
    }
    if (!rs.exact) m.note("  (numeric)", "\\quad(\\text{numeric})");
    bool principal = false;
    for (const auto& f : rs.factors) principal = principal || !f.cases.empty();
    if (principal)
        m.note("  (principal roots, right for either sign; the real forms below)",
               "\\quad(\\text{principal roots, right for either sign; the real forms below})");
    return m;
}

// The fields "<what> if <condition>" of the factors whose real roots depend on a sign: the
// whole list when one factor has cases, otherwise the roots of each factor.
std::vector<field> case_fields(const std::string& what, const core::root_set& rs) {
    std::vector<field> out;
    int with_cases = 0;
    for (const auto& f : rs.factors) with_cases += f.cases.empty() ? 0 : 1;
    for (size_t i = 0; i < rs.factors.size(); ++i) {
        const core::poly_factor& f = rs.factors[i];
        for (const auto& c : f.cases) {
            math_line m;
            bool first = true;
            if (with_cases == 1)
                for (const auto& r : rs.roots)
                    if (r.factor != static_cast<int>(i))
                        add_values(m, {r.value}, r.multiplicity, first);
            add_values(m, c.values, f.multiplicity, first);
            std::string label = with_cases == 1 ? what : "roots of " + core::to_text(f.expr);
            out.push_back({label + " if " + c.condition, m});
        }
    }
    return out;
}

// JSON: `key` lists the roots repeated by multiplicity, or is null when a factor has no
// closed form (`key_note` names it, `key_unsolved` lists such factors); `key_cases` holds
// the real forms of binomial roots by the sign that decides them (per factor, the other
// factors' roots unchanged).
void put_roots(json& j, const std::string& key, const core::root_set& rs) {
    if (rs.complete) {
        j[key] = expr_list(rs.values_with_multiplicity());
    } else {
        j[key] = nullptr;
        std::string note;
        json unsolved = json::array();
        for (const auto& f : rs.factors) {
            if (f.solved) continue;
            note += (note.empty() ? "" : "; ") + std::string("no closed form: the roots of ") +
                    text(f.expr);
            unsolved.push_back(
                {{"factor", text(f.expr)}, {"multiplicity", f.multiplicity}, {"degree", f.degree}});
        }
        j[key + "_note"] = note;
        j[key + "_unsolved"] = unsolved;
    }
    json cases = json::array();
    for (const auto& f : rs.factors)
        for (const auto& c : f.cases) {
            std::vector<ex> values;
            for (const auto& v : c.values)
                for (int k = 0; k < f.multiplicity; ++k) values.push_back(v);
            cases.push_back({{"factor", text(f.expr)},
                             {"condition", c.condition},
                             {"condition_latex", c.condition_latex},
                             {key, expr_list(values)}});
        }
    j[key + "_cases"] = cases;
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
        o["method"] = f.method;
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
        put_roots(j, "poles", r.poles);
        put_roots(j, "zeros", r.zeros);
        j["poles_detail"] = roots_detail(r.poles);
        j["zeros_detail"] = roots_detail(r.zeros);
        j["exact"] = r.poles.exact && r.zeros.exact;
        j["complete"] = r.poles.complete && r.zeros.complete;
        if (r.dc_gain_infinite) j["dc_gain"] = "oo";
        else put_expr(j, "dc_gain", r.dc_gain);
        j["dc_gain_value"] = r.dc_gain_infinite ? json(nullptr) : number_value(r.dc_gain);
        j["type"] = r.type;
        j["proper"] = r.proper;
        j["strictly_proper"] = r.strictly_proper;
        if (!g.cancelled.is_equal(1)) j[g.reduced ? "cancelled" : "common_factor"] = text(g.cancelled);
        put_verification(j, r.check, opt.verify);
        j["hidden_modes"] = hidden_modes_json(r.hidden_modes);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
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
    for (auto& c : case_fields("poles", r.poles)) f.push_back(c);
    f.push_back({"zeros", root_list(r.zeros)});
    for (auto& c : case_fields("zeros", r.zeros)) f.push_back(c);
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
        put_roots(j, "roots", r.roots);
        j["distinct_roots"] = roots_detail(r.roots);
        j["factors"] = factors_json(r.roots);
        put_expr(j, "content", r.roots.content);
        j["exact"] = r.roots.exact;
        j["complete"] = r.roots.complete;
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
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
            m.note("the roots of ", "\\text{the roots of } ") << f.expr;
            t.rows.push_back({m, text_line(std::to_string(f.multiplicity), std::to_string(f.multiplicity)), text_line("no closed form")});
        }
    rep.add_table(t);
    for (const auto& f : r.roots.factors)
        for (const auto& c : f.cases) {
            table tc;
            tc.caption =
                "If " + c.condition + ": the roots of " + core::to_text(f.expr) + " in real form";
            tc.header = {"root", "multiplicity"};
            for (const auto& v : c.values)
                tc.rows.push_back({expr_line(v), text_line(std::to_string(f.multiplicity),
                                                           std::to_string(f.multiplicity))});
            rep.add_table(tc);
        }
    if (opt.verify) rep.fields({verification_field(r.check)});
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
