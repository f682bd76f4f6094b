#include "render/laplace_render.h"

#include "core/abstract_function.h"
#include "core/numeric_roots.h"
#include "core/refusals.h"
#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"

#include <cctype>
#include <complex>

namespace sdomain::render {

using GiNaC::ex;
using laplace::factor_term;
using laplace::inverse_result;
using laplace::pole_term;

namespace {

// A condition such as "T >= 0" or "J != 0" (the JSON's plain form) typeset: names by
// latex_name, the relations as \ge, \le, \ne, products as juxtaposition.
std::string condition_latex(const std::string& c) {
    std::string out;
    for (size_t i = 0; i < c.size();) {
        char ch = c[i];
        if (std::isalpha(static_cast<unsigned char>(ch)) || ch == '_') {
            size_t j = i;
            while (j < c.size() && (std::isalnum(static_cast<unsigned char>(c[j])) || c[j] == '_')) ++j;
            out += core::latex_name(c.substr(i, j - i));
            i = j;
            continue;
        }
        std::string two = c.substr(i, 2);
        if (two == ">=") out += "\\ge", i += 2;
        else if (two == "<=") out += "\\le", i += 2;
        else if (two == "!=") out += "\\ne", i += 2;
        else if (two == "==") out += "=", i += 2;
        else if (ch == '*') out += "\\,", ++i;
        else if (ch == '^' && i + 1 < c.size() && std::isdigit(static_cast<unsigned char>(c[i + 1]))) {
            size_t j = i + 1;
            while (j < c.size() && std::isdigit(static_cast<unsigned char>(c[j]))) ++j;
            out += "^{" + c.substr(i + 1, j - i - 1) + "}";
            i = j;
        } else out += ch, ++i;
    }
    return out;
}

// The conditions as one words-and-maths cell: "T >= 0, J != 0".
math_line conditions_line(const std::vector<std::string>& conditions) {
    std::string c;
    for (const auto& x : conditions) c += (c.empty() ? "" : ", ") + core::math(x, condition_latex(x));
    return text_line(c);
}

json complex_value(const ex& e) {
    std::optional<GiNaC::numeric> n = core::numeric_value(e);
    if (!n) return nullptr;
    std::complex<double> z = core::to_complex(*n);
    return json::array({z.real(), z.imag()});
}

const char* kind_name(factor_term::kind_t k) {
    switch (k) {
    case factor_term::real_pole:
        return "real_pole";
    case factor_term::complex_pair:
        return "complex_pair";
    case factor_term::real_pair:
        return "real_pair";
    default:
        return "numeric_roots";
    }
}

json terms_json(const inverse_result& r, bool time_domain) {
    json a = json::array();
    for (const auto& t : r.terms) {
        json o;
        o["pole"] = text(t.pole);
        o["multiplicity"] = t.multiplicity;
        o["coefficients"] = expr_list(t.coefficients);
        o["conjugate"] = t.conjugate;
        o["exact"] = t.exact;
        o["factor"] = text(r.factors[t.factor].factor);
        if (!t.delay.is_zero()) o["delay"] = text(t.delay);
        if (time_domain) o["time_function"] = text(t.time_function);
        o["pole_value"] = complex_value(t.pole);
        json cv = json::array();
        for (const auto& c : t.coefficients) cv.push_back(complex_value(c));
        o["coefficient_values"] = cv;
        a.push_back(o);
    }
    return a;
}

json factors_json(const inverse_result& r) {
    json a = json::array();
    for (const auto& f : r.factors) {
        json o;
        o["factor"] = text(f.factor);
        o["degree"] = f.degree;
        o["multiplicity"] = f.multiplicity;
        o["kind"] = kind_name(f.kind);
        o["numerators"] = expr_list(f.numerators);
        if (!f.delay.is_zero()) o["delay"] = text(f.delay);
        if (f.degree == 2 && !f.beta.is_zero()) {
            o["alpha"] = text(f.alpha);
            o["beta"] = text(f.beta);
        }
        a.push_back(o);
    }
    return a;
}

json impulses_json(const inverse_result& r) {
    json a = json::array();
    for (const auto& im : r.impulses) {
        json o;
        o["order"] = im.order;
        o["coefficient"] = text(im.coefficient);
        if (!im.delay.is_zero()) o["delay"] = text(im.delay);
        a.push_back(o);
    }
    return a;
}

void put_theorem(json& j, const std::string& key, const laplace::theorem_value& v) {
    if (v.applies) {
        put_expr(j, key, v.value);
    } else {
        j[key] = nullptr;
        j[key + "_note"] = v.note;
    }
}

// The fields of one (leaf) inverse result.
void inverse_fields(json& j, const inverse_result& r, bool time_domain) {
    if (time_domain)
        put_expr(j, "result", r.result);
    else
        put_expr(j, "result", r.expansion);
    j["exact"] = r.exact;
    j["terms"] = terms_json(r, time_domain);
    j["factors"] = factors_json(r);
    j["impulses"] = impulses_json(r);
    if (time_domain) {
        put_expr(j, "expansion", r.expansion);
        put_theorem(j, "initial_value", r.initial_value);
        put_theorem(j, "final_value", r.final_value);
    }
    j["conditions"] = r.conditions;
}

json cases_json(const inverse_result& r, bool time_domain) {
    json a = json::array();
    for (const auto& c : r.cases) {
        json o;
        o["condition"] = c.condition;
        o["condition_latex"] = c.condition_latex;
        inverse_fields(o, c.result, time_domain);
        a.push_back(o);
    }
    return a;
}

math_line case_line(const std::string& cond, const std::string& cond_latex) {
    math_line m;
    m.note("Case " + cond + ":", "\\text{Case } " + cond_latex + ":");
    return m;
}

math_line headline(const char* lhs, const char* lhs_latex, const ex& e) {
    math_line m;
    m.note(lhs, lhs_latex).eq() << e;
    return m;
}

void theorem_field(std::vector<field>& f, const std::string& label,
                   const laplace::theorem_value& v) {
    if (v.applies)
        f.push_back({label, expr_line(v.value)});
    else
        f.push_back({label, text_line("does not apply: " + v.note)});
}

table terms_table(const inverse_result& r, bool time_domain) {
    table t;
    t.caption = "Poles and residues";
    t.header = {"pole", "multiplicity", "coefficients"};
    if (time_domain) t.header.push_back("time function");
    for (const auto& p : r.terms) {
        math_line pole;
        pole << p.pole;
        if (p.conjugate) pole.note(" (and conjugate)", "\\ (\\text{and conjugate})");
        if (!p.exact) pole.note(" (numeric)", "\\ (\\text{numeric})");
        math_line coef;
        for (size_t i = 0; i < p.coefficients.size(); ++i) {
            if (i) coef.note(", ", ",\\ ");
            coef << p.coefficients[i];
        }
        std::vector<math_line> row = {pole, text_line(std::to_string(p.multiplicity)), coef};
        if (time_domain) {
            if (&p != &r.terms[0] && (&p - 1)->factor == p.factor &&
                r.factors[p.factor].kind == factor_term::real_pair)
                row.push_back(expr_line(p.time_function));
            else
                row.push_back(expr_line(p.time_function));
        }
        t.rows.push_back(row);
    }
    return t;
}

void add_inverse_blocks(report& rep, const inverse_result& r, bool time_domain,
                        const options& opt) {
    const std::string &F = r.transform_label, &f = r.time_label;
    std::vector<math_line> lines;
    if (time_domain) lines.push_back(headline(f.c_str(), f.c_str(), r.result));
    if (r.expansion_line.pieces.empty()) {
        lines.push_back(headline(F.c_str(), F.c_str(), r.expansion));
    } else {
        // the polynomial part first, the fractions in the derivation's order
        math_line m;
        m.note(F, F).eq();
        m.pieces.insert(m.pieces.end(), r.expansion_line.pieces.begin(),
                        r.expansion_line.pieces.end());
        lines.push_back(m);
    }
    rep.display(lines);
    std::vector<field> fields;
    fields.push_back(
        {"exact",
         text_line(r.exact ? "yes" : "no (numeric poles; their factors are kept exactly)")});
    if (time_domain) {
        // f(0+) and f(oo) with the time function's name: c(0+) for a response
        std::string name = f.substr(0, f.find('('));
        theorem_field(fields, "initial value " + core::math(name + "(0+)", name + "(0^+)"),
                      r.initial_value);
        theorem_field(fields, "final value " + core::math(name + "(oo)", name + "(\\infty)"),
                      r.final_value);
    }
    if (!r.conditions.empty()) fields.push_back({"valid for", conditions_line(r.conditions)});
    if (opt.verify) fields.push_back(verification_field(r.check));
    rep.fields(fields);
    if (!r.terms.empty()) rep.add_table(terms_table(r, time_domain));
}

} // namespace

std::string render_ilaplace(const inverse_result& r, const options& opt) {
    bool td = true;
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "ilaplace";
        put_expr(j, "input", r.input);
        if (r.has_result) {
            inverse_fields(j, r, td);
        } else {
            j["result"] = nullptr;
            j["exact"] = r.exact;
            j["terms"] = json::array();
            j["initial_value"] = nullptr;
            j["initial_value_note"] = "depends on the case";
            j["final_value"] = nullptr;
            j["final_value_note"] = "depends on the case";
        }
        j["cases"] = cases_json(r, td);
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = "Inverse Laplace transform";
    if (r.has_result) {
        add_inverse_blocks(rep, r, td, opt);
    } else {
        rep.display({headline("F(s)", "F(s)", r.input)});
        for (const auto& c : r.cases) {
            rep.display({case_line(c.condition, c.condition_latex)});
            add_inverse_blocks(rep, c.result, td, {opt.fmt, false, false});
        }
        if (opt.verify) rep.fields({verification_field(r.check)});
    }
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

std::string render_parfrac(const inverse_result& r, const options& opt) {
    bool td = false;
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "parfrac";
        put_expr(j, "input", r.input);
        if (r.has_result) {
            inverse_fields(j, r, td);
        } else {
            j["result"] = nullptr;
            j["exact"] = r.exact;
            j["terms"] = json::array();
        }
        j["cases"] = cases_json(r, td);
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = "Partial fractions";
    if (r.has_result) {
        add_inverse_blocks(rep, r, td, opt);
    } else {
        rep.display({headline("F(s)", "F(s)", r.input)});
        for (const auto& c : r.cases) {
            rep.display({case_line(c.condition, c.condition_latex)});
            add_inverse_blocks(rep, c.result, td, {opt.fmt, false, false});
        }
        if (opt.verify) rep.fields({verification_field(r.check)});
    }
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

std::string render_laplace(const laplace::forward_result& r, const options& opt) {
    auto fields_of = [](json& j, const laplace::forward_result& x) {
        put_expr(j, "result", x.result);
        put_expr(j, "combined", x.combined);
        j["exact"] = true;
        json ts = json::array();
        for (const auto& t : x.terms) {
            json o;
            put_expr(o, "time", t.time);
            put_expr(o, "transform", t.transform);
            o["rules"] = t.rules;
            ts.push_back(o);
        }
        j["terms"] = ts;
        j["rules_used"] = x.rules_used;
        j["conditions"] = x.conditions;
    };
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "laplace";
        put_expr(j, "input", r.input);
        if (r.has_result) {
            fields_of(j, r);
        } else {
            j["result"] = nullptr;
            j["exact"] = true;
            j["terms"] = json::array();
        }
        json cs = json::array();
        for (const auto& c : r.cases) {
            json o;
            o["condition"] = c.condition;
            o["condition_latex"] = c.condition_latex;
            fields_of(o, c.result);
            cs.push_back(o);
        }
        j["cases"] = cs;
        j["notes"] = prose_list(r.notes);
        put_verification(j, r.check, opt.verify);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = "Laplace transform";
    // With an abstract function the answer holds F(s) itself: write L[f''(t)] = s^2 F(s) - ...
    // rather than F(s) = ... F(s) ...
    bool abstract = core::has_abstract_function(r.input);
    auto label = [&](const ex& e) {
        math_line m;
        if (abstract)
            m.note("L[" + core::to_text(r.input) + "]",
                   "\\mathcal{L}\\left[" + core::to_latex(r.input) + "\\right]");
        else
            m.note("F(s)", "F(s)");
        m.eq() << e;
        return m;
    };
    auto blocks = [&](const laplace::forward_result& x) {
        std::vector<math_line> lines = {label(x.result)};
        if (!x.combined.is_equal(x.result)) lines.push_back(label(x.combined));
        rep.display(lines);
        std::string names;
        for (const auto& u : x.rules_used) names += (names.empty() ? "" : ", ") + u;
        std::vector<field> f = {{"rules", text_line(names)}};
        if (!x.conditions.empty()) f.push_back({"valid for", conditions_line(x.conditions)});
        rep.fields(f);
    };
    if (r.has_result) {
        math_line in;
        in.note("f(t)", "f(t)").eq() << r.input;
        if (!abstract) rep.display({in});
        blocks(r);
        rep.steps = &r.steps;
    } else {
        math_line in;
        in.note("f(t)", "f(t)").eq() << r.input;
        if (!abstract) rep.display({in});
        for (const auto& c : r.cases) {
            rep.display({case_line(c.condition, c.condition_latex)});
            blocks(c.result);
        }
        if (!r.cases.empty()) rep.steps = &r.cases[0].result.steps;
    }
    if (opt.verify) rep.fields({verification_field(r.check)});
    rep.notes = r.notes;
    return write(rep, opt);
}

std::string render_ode(const laplace::ode_result& r, const std::string& equation,
                       const options& opt) {
    auto fields_of = [](json& j, const laplace::ode_result& x) {
        put_expr(j, "result", x.result);
        put_expr(j, "transform", x.transform);
        j["exact"] = x.inverse.exact;
        j["terms"] = terms_json(x.inverse, true);
    };
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "ode";
        j["equation"] = equation;
        j["unknown"] = r.unknown;
        j["order"] = r.order;
        json iv = json::array();
        for (const auto& v : r.initial) iv.push_back(text(v));
        j["initial_values"] = iv;
        put_expr(j, "characteristic", r.characteristic);
        put_expr(j, "forcing", r.forcing);
        j["transform_name"] = r.transform_name;
        if (r.has_result) {
            fields_of(j, r);
        } else {
            j["result"] = nullptr;
            if (!r.result_note.empty()) j["result_note"] = r.result_note;
            // X(s) is one function when only its inversion splits (a case with a parameter
            // substituted carries its own); cases of the right side each have their own
            if (!r.transform.is_zero())
                put_expr(j, "transform", r.transform);
            else
                j["transform"] = nullptr;
            bool exact = true;
            for (const auto& c : r.cases) exact = exact && c.result.inverse.exact;
            j["exact"] = exact;
        }
        json cs = json::array();
        for (const auto& c : r.cases) {
            json o;
            o["condition"] = c.condition;
            o["condition_latex"] = c.condition_latex;
            fields_of(o, c.result);
            cs.push_back(o);
        }
        j["cases"] = cs;
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = "Differential equation";
    // the equation typeset (as the derivation writes it), the user's text as a fallback
    rep.paragraph(r.equation_line.pieces.empty() ? equation : core::math(r.equation_line));
    std::string Xs = r.transform_name + "(s)";
    auto blocks = [&](const laplace::ode_result& x) {
        rep.display({headline((r.unknown + "(t)").c_str(), (r.unknown + "(t)").c_str(), x.result),
                     headline(Xs.c_str(), Xs.c_str(), x.transform)});
    };
    if (r.has_result) {
        blocks(r);
    } else if (!r.result_note.empty()) {
        // an abstract input: the transform is the answer
        rep.display({headline(Xs.c_str(), Xs.c_str(), r.transform)});
        rep.paragraph(r.result_note + ".");
    } else {
        for (const auto& c : r.cases) {
            rep.display({case_line(c.condition, c.condition_latex)});
            blocks(c.result);
        }
    }
    std::vector<field> f;
    f.push_back({"order", text_line(std::to_string(r.order))});
    f.push_back({"characteristic polynomial", expr_line(r.characteristic)});
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    rep.notes = r.notes;
    rep.steps = r.has_result || r.cases.empty() ? &r.steps : &r.cases[0].result.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
