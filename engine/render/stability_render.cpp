#include "render/stability_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"

namespace sdomain::render {

using GiNaC::ex;
using stability::routh_result;

namespace {

const char* kind_name(stability::row_kind k) {
    switch (k) {
    case stability::row_kind::coefficients:
        return "coefficients";
    case stability::row_kind::computed:
        return "computed";
    case stability::row_kind::epsilon:
        return "epsilon";
    case stability::row_kind::derivative:
        return "derivative";
    }
    return "computed";
}

const char* sign_text(core::sign s) {
    switch (s) {
    case core::sign::positive:
        return "+";
    case core::sign::negative:
        return "-";
    case core::sign::zero:
        return "0";
    default:
        return "?";
    }
}

// A row label as its step writes it: s^3, s^1, s^0.
std::string power_text(const ex& var, int k) {
    return core::to_text(var) + "^" + std::to_string(k);
}

json counts_json(const std::optional<stability::root_counts>& c) {
    if (!c) return nullptr;
    json o;
    o["rhp"] = c->rhp;
    o["lhp"] = c->lhp;
    o["jw"] = c->jw;
    o["origin"] = c->origin;
    return o;
}

void put_number(json& o, const std::string& key, const std::optional<stability::number_view>& v) {
    if (!v) {
        o[key] = nullptr;
        o[key + "_latex"] = nullptr;
        o[key + "_value"] = nullptr;
        return;
    }
    o[key] = v->text;
    o[key + "_latex"] = v->latex;
    o[key + "_value"] = v->value;
    if (v->algebraic) {
        o[key + "_polynomial"] = v->polynomial;
        o[key + "_interval"] = {v->interval_lo, v->interval_hi};
    }
}

std::string range_text(const stability::range_view& v, const std::string& k) {
    std::string lo = v.lower ? v.lower->text + (v.lower_open ? " < " : " <= ") : "";
    std::string hi = v.upper ? (v.upper_open ? " < " : " <= ") + v.upper->text : "";
    if (v.lower && v.upper && v.lower->text == v.upper->text && !v.lower_open)
        return k + " = " + v.lower->text;
    if (!v.lower && !v.upper) return "every " + k;
    return lo + k + hi;
}
std::string range_latex(const stability::range_view& v, const std::string& k) {
    std::string lo = v.lower ? v.lower->latex + (v.lower_open ? " < " : " \\leq ") : "";
    std::string hi = v.upper ? (v.upper_open ? " < " : " \\leq ") + v.upper->latex : "";
    if (!v.lower && !v.upper) return "\\text{every } " + k;
    return lo + k + hi;
}

// No value of the parameters is stable (conditions == {False}).
bool never_stable(const routh_result& r) {
    return !r.parameters.empty() && r.stable && !*r.stable &&
           r.conditions.conditions.size() == 1 && r.conditions.conditions[0].text == "False";
}

std::string parameter_names(const routh_result& r) {
    std::string out;
    for (size_t i = 0; i < r.parameters.size(); ++i)
        out += (i == 0 ? "" : i + 1 == r.parameters.size() ? " and " : ", ") +
               core::math(r.parameters[i]);
    return out;
}

} // namespace

std::string render_routh(const routh_result& r, const options& opt) {
    const auto& t = r.table;
    std::string var = core::to_text(r.variable);
    std::string param = r.parameters.size() == 1 ? core::to_text(r.parameters[0]) : "";

    if (opt.fmt == format::json) {
        json j;
        j["command"] = r.command;
        if (r.command == "stability") {
            put_expr(j, "open_loop", r.open_loop);
            put_expr(j, "characteristic", r.characteristic);
            if (!r.reduced_characteristic.is_zero())
                put_expr(j, "reduced_characteristic", r.reduced_characteristic);
            j["hidden_modes"] = hidden_modes_json(r.hidden_modes);
            j["feedback"] = r.positive_feedback ? "positive" : "negative";
        }
        j["polynomial"] = stability::polynomial_text(r.shown, r.variable);
        j["polynomial_latex"] = stability::polynomial_latex(r.shown, r.variable);
        j["variable"] = var;
        j["degree"] = r.polynomial.degree();
        if (r.shifted) {
            put_expr(j, "shift", r.sigma);
            put_expr(j, "unshifted", r.input);
        }
        json nc;
        nc["holds"] = r.necessary ? json(*r.necessary) : json(nullptr);
        nc["missing_powers"] = r.missing_powers;
        nc["sign_change"] =
            r.coefficient_sign_change ? json(*r.coefficient_sign_change) : json(nullptr);
        j["necessary_condition"] = nc;
        json rows = json::array();
        for (const auto& row : t.rows) {
            json o;
            o["power"] = row.power;
            std::vector<ex> shown;
            for (const auto& e : row.entries) shown.push_back(stability::shown_entry(e));
            o["entries"] = expr_list(shown);
            json lt = json::array();
            for (const auto& e : shown) lt.push_back(core::to_latex(e));
            o["entries_latex"] = lt;
            o["kind"] = kind_name(row.kind);
            if (!row.computed.empty()) o["computed"] = expr_list(row.computed);
            rows.push_back(o);
        }
        j["rows"] = rows;
        // the array stopped early at this row (its entries grew over the size budgets)
        j["truncated_at"] = t.truncated ? json(t.truncated_at) : json(nullptr);
        json fc = json::array(), fcl = json::array(), lim = json::array(), sg = json::array();
        for (const auto& f : t.first_column) {
            fc.push_back(core::to_text(stability::shown_entry(f.value)));
            fcl.push_back(core::to_latex(stability::shown_entry(f.value)));
            lim.push_back(core::to_text(f.limit));
            sg.push_back(sign_text(f.sign));
        }
        j["first_column"] = fc;
        j["first_column_latex"] = fcl;
        j["first_column_limits"] = lim;
        j["first_column_signs"] = sg;
        json sp = json::array();
        for (const auto& sc : t.special) {
            json o;
            o["power"] = sc.power;
            if (sc.kind == stability::special_kind::zero_row) {
                o["kind"] = "zero_row";
                o["auxiliary"] = stability::polynomial_text(sc.auxiliary, r.variable);
                o["auxiliary_latex"] = stability::polynomial_latex(sc.auxiliary, r.variable);
                o["auxiliary_derivative"] =
                    stability::polynomial_text(sc.auxiliary_derivative, r.variable);
                o["auxiliary_derivative_latex"] =
                    stability::polynomial_latex(sc.auxiliary_derivative, r.variable);
                if (sc.auxiliary_solved) {
                    o["auxiliary_roots"] = expr_list(sc.auxiliary_roots.values_with_multiplicity());
                    o["auxiliary_roots_exact"] = sc.auxiliary_roots.exact;
                }
            } else {
                o["kind"] = "zero_first_element";
                o["sign_above"] = sc.sign_above;
                o["sign_below"] = sc.sign_below;
                o["meaning"] = core::prose_text(stability::epsilon_meaning(r, sc));
                o["whole_row"] = sc.whole_row;
                if (sc.whole_row) {
                    o["auxiliary"] = stability::polynomial_text(sc.auxiliary, r.variable);
                    o["auxiliary_latex"] = stability::polynomial_latex(sc.auxiliary, r.variable);
                    o["repeated_roots"] = sc.repeats_earlier;
                }
            }
            sp.push_back(o);
        }
        j["special_cases"] = sp;
        j["sign_changes"] = t.sign_changes ? json(*t.sign_changes) : json(nullptr);
        // false: the epsilon method miscounts here; `roots` holds the verified counts
        j["sign_changes_agree"] =
            t.sign_changes && r.roots ? json(*t.sign_changes == r.roots->rhp) : json(nullptr);
        j["roots"] = counts_json(r.roots);
        j["stable"] = r.stable ? json(*r.stable) : json(nullptr);
        j["never_stable_reason"] =
            never_stable(r) ? json(core::prose_text(r.conditions.empty_reason)) : json(nullptr);
        json ps = json::array();
        for (const auto& p : r.parameters) ps.push_back(core::to_text(p));
        j["parameters"] = ps;
        json cs = json::array(), csl = json::array();
        for (const auto& c : r.conditions.conditions) {
            cs.push_back(c.text);
            csl.push_back(c.latex);
        }
        j["conditions"] = cs;
        j["conditions_latex"] = csl;
        j["conditions_exact"] = r.conditions.exact;
        j["conditions_minimal"] = r.conditions.minimal;
        j["conditions_form"] = r.conditions.form;
        if (!r.conditions.polynomial_form.empty()) {
            json pf = json::array();
            for (const auto& c : r.conditions.polynomial_form) pf.push_back(c.text);
            j["conditions_polynomial"] = pf;
        }
        j["candidate_conditions"] = r.candidate_conditions;
        j["candidate_conditions_latex"] = r.candidate_conditions_latex;
        if (r.one_parameter) {
            json list = json::array();
            for (const auto& v : r.ranges) {
                json o;
                put_number(o, "lower", v.lower);
                put_number(o, "upper", v.upper);
                o["lower_open"] = v.lower_open;
                o["upper_open"] = v.upper_open;
                list.push_back(o);
            }
            json rg;
            rg[param] = list;
            j["ranges"] = rg;
        } else {
            j["ranges"] = nullptr;
        }
        json bd = json::array();
        for (const auto& b : r.boundary) {
            json o;
            o[param] = b.gain.text;
            o[param + "_latex"] = b.gain.latex;
            o[param + "_value"] = b.gain.value;
            o["parameter"] = param; // the same under fixed names, whatever the parameter is called
            o["gain"] = b.gain.text;
            o["gain_value"] = b.gain.value;
            o["omega"] = b.omega.empty() ? json(nullptr) : json(b.omega[0]);
            o["omega_value"] = b.omega_value.empty() ? json(nullptr) : json(b.omega_value[0]);
            o["omegas"] = b.omega;
            o["roots"] = b.roots;
            o["kind"] = b.kinds.empty() ? "" : b.kinds[0];
            o["kinds"] = b.kinds;
            o["exact"] = b.exact;
            o["description"] = core::prose_text(b.description);
            if (b.auxiliary_solved) {
                // the course's way: the auxiliary polynomial of the zero row at this gain
                o["auxiliary"] = stability::polynomial_text(b.auxiliary, r.variable);
                o["auxiliary_latex"] = stability::polynomial_latex(b.auxiliary, r.variable);
                o["auxiliary_row"] = b.auxiliary_power;
                o["zero_row"] = b.zero_power;
            }
            bd.push_back(o);
        }
        j["boundary"] = bd;
        if (r.one_parameter) {
            json cl = json::array();
            for (const auto& c : r.cells) {
                json o;
                o["point"] = c.point;
                put_number(o, "lower", c.lower);
                put_number(o, "upper", c.upper);
                if (!c.point) o["sample"] = c.sample;
                o["allowed"] = c.allowed;
                o["stable"] = c.stable;
                o["roots"] = counts_json(c.counts);
                cl.push_back(o);
            }
            j["cells"] = cl;
        }
        if (r.two_parameters) {
            json rg = json::array();
            std::string k1 = core::to_text(r.parameters[0]), k2 = core::to_text(r.parameters[1]);
            for (const auto& v : r.regions) {
                json o;
                json a;
                put_number(a, "lower", v.k1_lower);
                put_number(a, "upper", v.k1_upper);
                o[k1] = a;
                json b;
                b["lower_curve"] =
                    v.k2_lower_curve.empty() ? json(nullptr) : json(v.k2_lower_curve);
                b["lower_root"] = v.k2_lower_index;
                b["upper_curve"] =
                    v.k2_upper_curve.empty() ? json(nullptr) : json(v.k2_upper_curve);
                b["upper_root"] = v.k2_upper_index;
                o[k2] = b;
                o["sample"] = {{k1, v.sample_k1}, {k2, v.sample_k2}};
                rg.push_back(o);
            }
            j["regions"] = rg;
        }
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }

    report rep;
    rep.title = r.command == "stability" ? "Closed-loop stability (Routh-Hurwitz)" : "Routh array";
    std::vector<math_line> head;
    if (r.command == "stability") {
        math_line g;
        g.note("G(s)H(s) = ", "G(s)H(s) = ") << r.open_loop;
        head.push_back(g);
        math_line c;
        c.note(std::string("characteristic: 1 ") + (r.positive_feedback ? "-" : "+") +
                   " G(s)H(s) = 0:  ",
               std::string("1 ") + (r.positive_feedback ? "-" : "+") + " G(s)H(s) = 0:\\quad ");
        if (!r.reduced_characteristic.is_zero()) {
            // the hidden modes' factor is kept (they are closed-loop poles)
            c.note("(", "\\left(") << r.reduced_characteristic;
            c.note(")*(", "\\right)\\left(") << r.hidden_factor;
            c.note(") = ", "\\right) = ");
        }
        c << r.characteristic;
        c.note(" = 0", " = 0");
        head.push_back(c);
    }
    if (r.shifted) {
        std::string sub, sub_l;
        stability::shift_forms(r, sub, sub_l);
        math_line sh;
        sh.note("s = " + sub + ":  A(" + sub + ") = " +
                    stability::polynomial_text(r.shown, r.variable),
                "s = " + sub_l + ":\\quad A(" + sub_l + ") = " +
                    stability::polynomial_latex(r.shown, r.variable));
        head.push_back(sh);
    } else if (r.command != "stability") {
        math_line p;
        p.note("A(" + var + ") = " + stability::polynomial_text(r.shown, r.variable),
               "A(" + core::to_latex(r.variable) + ") = " +
                   stability::polynomial_latex(r.shown, r.variable));
        head.push_back(p);
    }
    rep.display(head);
    table tab;
    size_t cols = 0;
    for (const auto& row : t.rows) cols = std::max(cols, row.entries.size());
    for (const auto& row : t.rows) {
        std::vector<math_line> cells;
        cells.push_back(
            text_line(power_text(r.variable, row.power),
                      core::power_latex(r.variable, row.power)));
        for (const auto& e : row.entries) cells.push_back(expr_line(stability::shown_entry(e)));
        std::string mark, mark_latex;
        if (row.kind == stability::row_kind::epsilon) {
            mark = "(0 -> epsilon)";
            mark_latex = "(0 \\to \\varepsilon)";
        }
        if (row.kind == stability::row_kind::derivative) {
            mark = "(zero row -> dp/d" + var + ")";
            mark_latex = "(\\text{zero row} \\to dp/d" + core::to_latex(r.variable) + ")";
        }
        while (cells.size() < cols + 1) cells.push_back(text_line(""));
        cells.push_back(text_line(mark, mark_latex));
        tab.rows.push_back(cells);
    }
    rep.add_table(tab);
    std::vector<field> f;
    {
        math_line m;
        for (size_t i = 0; i < t.first_column.size(); ++i) {
            if (i) m.note(", ", ",\\ ");
            m << stability::shown_entry(t.first_column[i].value);
        }
        f.push_back({"first column", m});
        std::string sg, sg_l;
        bool open = false;
        for (size_t i = 0; i < t.first_column.size(); ++i) {
            sg += std::string(i ? " " : "") + sign_text(t.first_column[i].sign);
            sg_l += std::string(i ? "\\ " : "") + sign_text(t.first_column[i].sign);
            open = open || std::string(sign_text(t.first_column[i].sign)) == "?";
        }
        std::string words = core::math(sg, sg_l);
        if (open) {
            std::string names;
            for (size_t i = 0; i < r.parameters.size(); ++i)
                names += (i == 0 ? "" : i + 1 == r.parameters.size() ? " and " : ", ") +
                         core::math(r.parameters[i]);
            words += ", where ? is a sign that depends on " + names;
        }
        f.push_back({"signs", text_line(words)});
    }
    if (t.sign_changes) {
        std::string n = std::to_string(*t.sign_changes);
        if (r.roots && *t.sign_changes != r.roots->rhp)
            n += " (the epsilon method miscounts here: " + std::to_string(r.roots->rhp) +
                 " root" + (r.roots->rhp == 1 ? "" : "s") +
                 " in the right half-plane, verified below)";
        f.push_back({"sign changes", text_line(n)});
    }
    for (const auto& sc : t.special) {
        const std::string row = "row " + core::math(power_text(r.variable, sc.power),
                                                    core::power_latex(r.variable, sc.power));
        std::string w;
        if (sc.kind == stability::special_kind::zero_row) {
            const std::string vl = core::to_latex(r.variable);
            w = row + " all zero; the auxiliary polynomial is " +
                core::math("p(" + var + ") = " + stability::polynomial_text(sc.auxiliary, r.variable),
                           "p(" + vl + ") = " + stability::polynomial_latex(sc.auxiliary, r.variable));
            if (sc.auxiliary_solved)
                w += ", with the roots " +
                     stability::auxiliary_roots_prose(sc.auxiliary_roots, r.variable);
        } else {
            std::string m = stability::epsilon_meaning(r, sc);
            if (!m.empty()) m[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(m[0])));
            w = row + ": zero first element, replaced by " + core::math("epsilon", "\\varepsilon") +
                "; " + m;
        }
        f.push_back({"special case", text_line(w)});
    }
    if (r.roots) {
        std::string where =
            r.shifted ? " (right / left of s = -(" + core::to_text(r.sigma) + "), on it)" : "";
        f.push_back({"roots", text_line(std::to_string(r.roots->rhp) + " right half-plane, " +
                                        std::to_string(r.roots->lhp) + " left half-plane, " +
                                        std::to_string(r.roots->jw) + " imaginary axis" + where)});
    }
    if (never_stable(r))
        f.push_back({"stable", text_line("never stable (for any value of " + parameter_names(r) +
                                         (r.assumed ? " allowed by the assumptions" : "") +
                                         "): " + r.conditions.empty_reason)});
    else
        f.push_back({"stable", text_line(r.stable ? (*r.stable ? "yes" : "no")
                                                  : "depends on the parameters")});
    std::string stable_for = stability::stable_set_prose(r);
    if (!r.parameters.empty() && !never_stable(r)) {
        if (r.conditions.conditions.empty())
            f.push_back({"stable for", text_line("every allowed value of " + parameter_names(r))});
        else if (!stable_for.empty())
            f.push_back({"stable for", text_line(stable_for)});
    }
    // The ranges, where "stable for" has not already given the one range as a chain.
    bool one_chain = r.one_parameter && r.ranges.size() == 1 &&
                     r.conditions.form == "conjunction" && !r.conditions.conditions.empty();
    for (const auto& v : r.ranges)
        one_chain = one_chain && !(v.lower && v.lower->algebraic) && !(v.upper && v.upper->algebraic);
    if (r.one_parameter && !one_chain && !never_stable(r)) {
        math_line m;
        if (r.ranges.empty()) m.note("none", "\\text{none}");
        for (size_t i = 0; i < r.ranges.size(); ++i) {
            if (i) m.note(" or ", "\\ \\text{or}\\ ");
            m.note(range_text(r.ranges[i], param),
                   range_latex(r.ranges[i], core::to_latex(r.parameters[0])));
            for (const auto* e : {&r.ranges[i].lower, &r.ranges[i].upper})
                if (*e && (*e)->algebraic)
                    m.note("  [" + (*e)->text + " ~ " + core::format_double((*e)->value) +
                               ", the root of " + (*e)->polynomial + " in (" + (*e)->interval_lo +
                               ", " + (*e)->interval_hi + ")]",
                           "\\ [\\approx " + core::format_double((*e)->value) + "]");
        }
        f.push_back({"stable range", m});
    }
    if (r.one_parameter) {
        for (const auto& b : r.boundary) {
            const std::string pl = core::to_latex(r.parameters[0]);
            std::string w = core::math(param + " = " + b.gain.text, pl + " = " + b.gain.latex) +
                            ": " + b.description;
            if (b.auxiliary_solved) {
                const std::string v = core::to_text(r.variable), vl = core::to_latex(r.variable);
                w += "; from row " +
                     core::math(power_text(r.variable, b.auxiliary_power),
                                core::power_latex(r.variable, b.auxiliary_power)) +
                     ", " +
                     core::math("p(" + v + ") = " +
                                    stability::polynomial_text(b.auxiliary, r.variable) + " = 0",
                                "p(" + vl + ") = " +
                                    stability::polynomial_latex(b.auxiliary, r.variable) + " = 0");
            }
            f.push_back({"boundary", text_line(w)});
        }
    }
    if (!r.hidden_modes.empty()) f.push_back(hidden_modes_field(r.hidden_modes));
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
