#include "render/response_render.h"

#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"
#include "response/decide.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>

namespace sdomain::render {

using GiNaC::ex;
using response::limit_value;
using response::spec_value;
using core::math_name;

namespace {

// A number for reading (10 significant digits); JSON keeps the full double.
std::string short_number(double x) { return core::format_significant(x, 10); }

json opt_number(const std::optional<double>& v) {
    if (!v || !std::isfinite(*v)) return nullptr;
    return *v;
}

void put_theorem(json& j, const std::string& key, const laplace::theorem_value& v) {
    if (v.applies) {
        put_expr(j, key, v.value);
        j[key + "_value"] = number_value(v.value);
    } else {
        j[key] = nullptr;
        j[key + "_note"] = v.note;
    }
}

json identification_json(const response::identification& id) {
    json j;
    j["order"] = id.order;
    if (id.has_first) {
        const auto& f = id.first;
        json o;
        put_expr(o, "T", f.T);
        put_expr(o, "K", f.K);
        o["canonical"] = f.canonical;
        put_expr(o, "c0", f.c0);
        put_expr(o, "c_at_T", f.cT);
        o["c_at_T_value"] = number_value(f.cT);
        put_expr(o, "initial_slope", f.slope);
        put_expr(o, "half_life", f.half_life);
        o["half_life_value"] = number_value(f.half_life);
        j["first_order"] = o;
    } else {
        j["first_order"] = nullptr;
    }
    if (id.has_second && !id.second.wn.is_zero()) {
        const auto& q = id.second;
        json o;
        put_expr(o, "wn", q.wn);
        put_expr(o, "zeta", q.zeta);
        put_expr(o, "sigma", q.sigma);
        if (q.has_wd)
            put_expr(o, "wd", q.wd);
        else
            o["wd"] = nullptr;
        if (!q.K.is_zero() || q.a0.is_zero()) put_expr(o, "K", q.K);
        o["class"] = q.cls.empty() ? json(nullptr) : json(q.cls);
        json cc = json::array();
        for (const auto& c : q.cases)
            cc.push_back({{"condition", c.condition},
                          {"condition_latex", c.condition_latex},
                          {"class", c.cls}});
        o["class_cases"] = cc;
        put_expr(o, "discriminant", q.discriminant);
        o["canonical"] = q.canonical;
        o["zeros"] = expr_list(q.zeros);
        if (q.has_impulse_peak) {
            json pk;
            put_expr(pk, "t0", q.impulse_t0);
            pk["t0_value"] = number_value(q.impulse_t0);
            put_expr(pk, "c_t0", q.impulse_peak);
            pk["c_t0_value"] = number_value(q.impulse_peak);
            o["impulse_peak"] = pk;
        }
        j["second_order"] = o;
    } else {
        j["second_order"] = nullptr;
    }
    return j;
}

json poles_json(const std::vector<response::pole_location>& poles) {
    json a = json::array();
    for (const auto& p : poles) {
        json o;
        o["value"] = text(p.value);
        o["multiplicity"] = p.multiplicity;
        o["exact"] = p.exact;
        if (p.numeric) o["value_numeric"] = {p.approx.real(), p.approx.imag()};
        o["half_plane"] = p.region == -1  ? json("left")
                          : p.region == 0 ? json("axis")
                          : p.region == 1 ? json("right")
                                          : json(nullptr);
        a.push_back(o);
    }
    return a;
}

void put_dominant(json& j, const response::dominant_result& d) {
    if (!d.available) {
        j["dominant_poles"] = nullptr;
        j["dominant_poles_note"] = d.note;
        return;
    }
    j["dominant_poles"] = expr_list(d.poles);
    j["next_poles"] = expr_list(d.next);
    if (d.has_ratio_exact)
        put_expr(j, "dominant_ratio", d.ratio_exact);
    else
        j["dominant_ratio"] = nullptr;
    j["dominant_ratio_value"] = opt_number(d.ratio);
    if (d.reduced) {
        j["reduced_model"] = core::fraction_text(d.reduced_num, d.reduced_den);
        j["reduced_model_latex"] = core::fraction_latex(d.reduced_num, d.reduced_den);
        j["reduced_model_exact"] = d.reduced_exact;
    } else {
        j["reduced_model"] = nullptr;
    }
    if (!d.note.empty()) j["dominant_poles_note"] = d.note;
}

// A final value, or why the theorem does not apply (with the assumption that would let it).
math_line theorem_line(const laplace::theorem_value& v, const std::vector<std::string>& hints = {}) {
    math_line m;
    if (v.applies) {
        m << v.value;
        return m;
    }
    std::string why = "does not apply: " + v.note;
    if (!hints.empty() && v.note.find("not decided") != std::string::npos) {
        std::string add;
        for (const auto& h : hints) add += (add.empty() ? "" : " ") + core::code("--assume \"" + h + "\"");
        why += "; add " + add;
    }
    return text_line(why);
}

// A condition for reading: "zeta = 0", not the assumption syntax "zeta == 0".
std::string readable(std::string c) {
    for (size_t at; (at = c.find(" == ")) != std::string::npos;) c.replace(at, 4, " = ");
    return c;
}

// An exact value with its decimal when it is a number: 2*sqrt(3)*pi/9 = 1.2092.
math_line with_value(const ex& e) {
    math_line m;
    m << e;
    if (!core::has_symbol(e)) {
        json n = number_value(e);
        if (n.is_number()) m.note(" = " + short_number(n.get<double>()), " = " + short_number(n.get<double>()));
    }
    return m;
}

// The first-order facts of the input (the step's c(T) and slope, the ramp's lag, the
// impulse's c(0+)), and the second-order names, typeset (zeta, wn, wd only where it is real).
std::vector<field> identification_fields(const response::identification& id,
                                         const std::string& input) {
    using core::math;
    std::vector<field> f;
    if (id.has_first) {
        const auto& o = id.first;
        f.push_back({"time constant " + math("T", "T"), expr_line(o.T)});
        if (input == "step") {
            math_line c;
            c << o.cT;
            if (!core::has_symbol(o.cT)) {
                json n = number_value(o.cT);
                if (n.is_number())
                    c.note(" = " + short_number(n.get<double>()),
                           " = " + short_number(n.get<double>()));
            }
            f.push_back({math("c(T)", "c(T)"), c});
            f.push_back({"initial slope " + math("dc/dt(0+)", "\\dot c(0^+)"), expr_line(o.slope)});
            f.push_back({"half-life " + math("T ln 2", "T\\ln 2"), expr_line(o.half_life)});
        } else if (input == "ramp" && o.canonical) {
            f.push_back({"steady-state lag", expr_line(o.T)});
        } else if (input == "impulse" && o.canonical) {
            f.push_back({math("c(0+) = K/T", "c(0^+) = K/T") + " (the peak)",
                         expr_line(o.impulse_c0)});
        }
    }
    if (id.has_second && !id.second.wn.is_zero()) {
        const auto& q = id.second;
        // no "wn  wn" when G is written in wn and zeta themselves
        if (core::to_text(q.wn) != "wn") f.push_back({math_name("wn"), expr_line(q.wn)});
        if (core::to_text(q.zeta) != "zeta") f.push_back({math_name("zeta"), expr_line(q.zeta)});
        f.push_back({math("sigma = zeta wn", "\\sigma = \\zeta\\omega_n"), expr_line(q.sigma)});
        if (q.has_wd) {
            std::string when;
            if (q.cls.empty())
                for (const auto& c : q.cases)
                    if (c.cls == "underdamped")
                        when = " (" + math(readable(c.condition), c.condition_latex) + ")";
            f.push_back({math("wd = wn sqrt(1 - zeta^2)", "\\omega_d = \\omega_n\\sqrt{1 - \\zeta^2}") +
                             when,
                         expr_line(q.wd)});
        }
        if (input == "impulse" && q.has_impulse_peak) {
            // the course's t0 = tan^-1(sqrt(1 - zeta^2)/zeta)/wd and c(t0)
            f.push_back({"first peak " + math("t0", "t_0"), with_value(q.impulse_t0)});
            f.push_back({"peak value " + math("c(t0)", "c(t_0)"), with_value(q.impulse_peak)});
        }
        if (!q.cls.empty()) {
            f.push_back({"class", text_line(q.cls)});
        } else {
            std::string m;
            for (const auto& c : q.cases)
                m += (m.empty() ? "" : "; ") + math(readable(c.condition), c.condition_latex) + ": " +
                     c.cls;
            f.push_back({"class", text_line(m)});
        }
    }
    return f;
}

// The user's form kept (the factor (s + 3/5), not (5 s + 3) with a rescaled gain).
// The symbol s of an expression, if it has one.
std::optional<ex> symbol_s(const ex& e) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it) && GiNaC::ex_to<GiNaC::symbol>(*it).get_name() == "s") return *it;
    return std::nullopt;
}

// Factors printed one by one (GiNaC would multiply (s + 3/5) back into (5 s + 3)/5).
void factor_list(const std::vector<ex>& fs, std::string& plain, std::string& latex) {
    for (size_t i = 0; i < fs.size(); ++i) {
        bool sum = GiNaC::is_a<GiNaC::add>(fs[i]);
        std::string t = core::to_text(fs[i]), l = core::to_latex(fs[i]);
        plain += (i ? "*" : "") + (sum && fs.size() > 1 ? "(" + t + ")" : t);
        latex += (i ? " " : "") + (sum && fs.size() > 1 ? "\\left(" + l + "\\right)" : l);
    }
}

// G(s) in the course's pole-zero form when GiNaC has rescaled a factor the user wrote
// monic: 6000/(s (s + 3/5)(s^2 + 12 s + 100)). False when nothing was rescaled.
bool written_monic(math_line& m, const ex& e) {
    std::optional<ex> s = symbol_s(e);
    if (!s) return false;
    response::pole_zero_form f = response::monic_form(e, *s);
    if (!f.rescaled || f.den.empty()) return false;
    // only where the pole form reads better: a whole-number gain (6000 over (s + 3/5)), not
    // 1/2 over (s + 1/2) for the course's time-constant form 1/(2 s + 1)
    GiNaC::numeric c = GiNaC::ex_to<GiNaC::numeric>(f.gain.integer_content());
    if (!c.is_integer()) return false;
    // s, then factors by degree: s (s + 3/5)(s^2 + 12 s + 100)
    auto by_degree = [&](const ex& a, const ex& b) {
        auto key = [&](const ex& x) {
            ex base = GiNaC::is_a<GiNaC::power>(x) ? x.op(0) : x;
            return std::make_pair(base.is_equal(*s) ? 0 : base.degree(*s) + 1, core::to_text(x));
        };
        return key(a) < key(b);
    };
    std::stable_sort(f.num.begin(), f.num.end(), by_degree);
    std::stable_sort(f.den.begin(), f.den.end(), by_degree);
    std::string np, nl, dp, dl;
    std::vector<ex> num = f.num;
    if (!f.gain.is_equal(1) || num.empty()) num.insert(num.begin(), f.gain);
    factor_list(num, np, nl);
    factor_list(f.den, dp, dl);
    bool wrap_num = num.size() == 1 && GiNaC::is_a<GiNaC::add>(num[0]);
    m.note((wrap_num ? "(" + np + ")" : np) + "/" + (f.den.size() > 1 || GiNaC::is_a<GiNaC::add>(f.den[0]) ? "(" + dp + ")" : dp),
           "\\frac{" + nl + "}{" + dl + "}");
    return true;
}

void written(math_line& m, const ex& e) {
    if (written_monic(m, e)) return;
    ex num, den;
    response::as_written(e, num, den);
    if (den.is_equal(1))
        m << e;
    else
        m.frac(num, den);
}

math_line pole_line(const std::vector<ex>& v) {
    math_line m;
    for (size_t i = 0; i < v.size(); ++i) {
        if (i) m.note(", ", ",\\ ");
        m << v[i];
    }
    return m;
}

} // namespace

std::string render_response(const response::response_result& r, const options& opt,
                            const response::sampled_response* samples) {
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "response";
        put_expr(j, "system", r.tf.expr);
        json in;
        in["name"] = r.input.name;
        put_expr(in, "r", r.input.r_t);
        put_expr(in, "R", r.input.R_s);
        j["input"] = in;
        put_expr(j, "transform", r.C_shown);
        put_expr(j, "error_transform", r.E_s);
        if (r.has_result) {
            put_expr(j, "output", r.c_t);
            put_expr(j, "error", r.e_t);
            put_theorem(j, "final_value", r.final_value);
            put_theorem(j, "final_error", r.final_error);
        } else {
            j["output"] = nullptr;
            j["error"] = nullptr;
            if (r.final_value.applies) {
                put_theorem(j, "final_value", r.final_value);
            } else {
                j["final_value"] = nullptr;
                j["final_value_note"] = "depends on the case";
            }
            if (r.final_error.applies) {
                put_theorem(j, "final_error", r.final_error);
            } else {
                j["final_error"] = nullptr;
                j["final_error_note"] = "depends on the case";
            }
        }
        j["exact"] = r.exact;
        json cs = json::array();
        for (const auto& c : r.cases) {
            json o;
            o["condition"] = c.condition;
            o["condition_latex"] = c.condition_latex;
            o["label"] = c.label; // as the course states the case ("0 < zeta < 1")
            o["label_latex"] = c.label_latex;
            o["class"] = c.cls.empty() ? json(nullptr) : json(c.cls);
            put_expr(o, "output", c.output);
            put_expr(o, "error", c.error);
            put_theorem(o, "final_value", c.final_value);
            put_theorem(o, "final_error", c.final_error);
            cs.push_back(o);
        }
        j["cases"] = cs;
        put_dominant(j, r.dominant);
        j["poles"] = poles_json(r.poles);
        j["zeros"] = expr_list(r.tf.zeros.values_with_multiplicity());
        j["identification"] = identification_json(r.id);
        if (samples) j["samples"] = {{"t", samples->t}, {"c", samples->c}, {"e", samples->e}};
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = "Time response (" + r.input.name + " input)";
    math_line head;
    head.note("C(s) = G(s) R(s)", "C(s) = G(s)R(s)").eq();
    written(head, r.C_shown);
    std::vector<math_line> lines{head};
    // a second-order system: c(t) in the course's notation first, then with the numbers
    lines.insert(lines.end(), r.course_form.begin(), r.course_form.end());
    if (r.has_result) {
        math_line c, e;
        c.note("c(t)", "c(t)").eq() << r.c_t;
        e.note("e(t) = r(t) - c(t)", "e(t) = r(t) - c(t)").eq() << r.e_t;
        lines.push_back(c);
        lines.push_back(e);
    }
    rep.display(lines);
    std::vector<field> f;
    math_line in;
    in.note("r(t) = ", "r(t) = ") << r.input.r_t;
    in.note(",  R(s) = ", ",\\quad R(s) = ") << r.input.R_s;
    f.push_back({"input", in});
    const std::string cinf = core::math("c(oo)", "c(\\infty)"), einf = core::math("e(oo)", "e(\\infty)");
    if (r.has_result || r.final_value.applies)
        f.push_back({"final value " + cinf, theorem_line(r.final_value, r.fvt_hints)});
    if (r.has_result || r.final_error.applies)
        f.push_back({"final error " + einf, theorem_line(r.final_error, r.fvt_hints)});
    f.push_back({"exact", text_line(r.exact ? "yes" : "no (numeric poles)")});
    // a second-order system split into cases: its poles are the cases' (s1, s2 or
    // -sigma +- j wd), not one list for all
    bool second_cases = r.id.has_second && !r.cases.empty();
    if (second_cases) {
    } else if (r.dominant.available) {
        f.push_back({"dominant poles", pole_line(r.dominant.poles)});
        if (r.dominant.ratio) {
            math_line q;
            if (r.dominant.has_ratio_exact)
                q << r.dominant.ratio_exact;
            else
                q.note(core::format_double(*r.dominant.ratio));
            q.note("  (next poles: ", "\\quad(\\text{next poles: }");
            math_line nx = pole_line(r.dominant.next);
            q.pieces.insert(q.pieces.end(), nx.pieces.begin(), nx.pieces.end());
            q.note(")", ")");
            f.push_back({"distance ratio", q});
        }
        if (r.dominant.reduced) {
            math_line m;
            m.frac(r.dominant.reduced_num, r.dominant.reduced_den);
            f.push_back({"reduced model", m});
        }
    } else {
        f.push_back({"dominant poles", text_line(r.dominant.note)});
    }
    auto idf = identification_fields(r.id, r.input.name);
    f.insert(f.end(), idf.begin(), idf.end());
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    for (const auto& c : r.cases) {
        rep.paragraph("Case " + core::math(c.label, c.label_latex) +
                      (c.cls.empty() ? "" : " (" + c.cls + ")") + ":");
        math_line co, e;
        co.note("c(t)", "c(t)").eq() << c.output;
        e.note("e(t)", "e(t)").eq() << c.error;
        std::vector<math_line> lines;
        lines.insert(lines.end(), c.course_form.begin(), c.course_form.end());
        lines.push_back(co);
        lines.push_back(e);
        rep.display(lines);
        rep.fields({{"final value " + cinf, theorem_line(c.final_value, r.fvt_hints)},
                    {"final error " + einf, theorem_line(c.final_error, r.fvt_hints)}});
    }
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

char* write_response_csv(const response::sampled_response& s, char* out) {
    // shortest round-trip decimals (std::to_chars), written in place: no intermediate
    // string per number (most of the time is to_chars itself)
    auto put = [](char* p, double v, char end) {
        p = std::to_chars(p, p + csv_number_chars, v).ptr;
        *p++ = end;
        return p;
    };
    const std::size_t n = s.t.size();
    const double *t = s.t.data(), *c = s.c.data(), *e = s.e.data();
    for (std::size_t i = 0; i < n; ++i) {
        out = put(out, t[i], ',');
        out = put(out, c[i], ',');
        out = put(out, e[i], '\n');
    }
    return out;
}

void append_response_csv(const response::sampled_response& s, std::string& out) {
    std::vector<char> buf(s.t.size() * csv_row_chars);
    char* end = write_response_csv(s, buf.data());
    out.append(buf.data(), end);
}

std::string render_response_csv(const response::sampled_response& s) {
    std::string out = "t,c,e\n";
    out.reserve(out.size() + s.t.size() * 64);
    append_response_csv(s, out);
    return out;
}

namespace {

json spec_json(const spec_value& v) {
    json o;
    o["value"] = opt_number(v.value);
    if (v.has_formula) {
        put_expr(o, "formula", v.formula);
        o["formula_general"] = v.formula_general;
        o["formula_general_latex"] = v.formula_general_latex;
        o["formula_value"] = number_value(v.formula);
    }
    if (v.has_approx) {
        put_expr(o, "approx", v.approx);
        o["approx_general"] = v.approx_general;
        o["approx_general_latex"] = v.approx_general_latex;
        o["approx_value"] = number_value(v.approx);
    }
    if (!v.note.empty()) o["note"] = v.note;
    return o;
}

void put_opt_expr(json& j, const std::string& key, bool has, const ex& e) {
    if (has) {
        put_expr(j, key, e);
        j[key + "_value"] = number_value(e);
    } else {
        j[key] = nullptr;
    }
}

math_line value_cell(const std::optional<double>& v, const char* suffix = "") {
    math_line m;
    if (v)
        m.note(short_number(*v) + suffix, short_number(*v) + suffix);
    else
        m.note("-", "-");
    return m;
}

math_line formula_cell(const spec_value& v, bool approx) {
    math_line m;
    if (approx ? !v.has_approx : !v.has_formula) {
        m.note("", "");
        return m;
    }
    const ex& f = approx ? v.approx : v.formula;
    const std::string& g = approx ? v.approx_general : v.formula_general;
    const std::string& gl = approx ? v.approx_general_latex : v.formula_general_latex;
    m.note(g + " = ", gl + " = ") << f;
    if (!core::has_symbol(f)) {
        json n = number_value(f);
        std::string x = n.is_number() ? short_number(n.get<double>()) : "";
        if (!x.empty() && x != core::to_text(f)) m.note(" = " + x, " = " + x);
    }
    return m;
}

} // namespace

std::string render_specs(const response::specs_result& r, const options& opt) {
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "specs";
        put_expr(j, "system", r.tf.expr);
        j["order"] = r.order;
        j["poles"] = poles_json(r.poles);
        j["zeros"] = expr_list(r.tf.zeros.values_with_multiplicity());
        j["stable"] = r.stability.stable ? json(*r.stability.stable) : json(nullptr);
        j["stability_conditions"] = r.stability.conditions;
        put_opt_expr(j, "zeta", r.has_damping, r.zeta);
        put_opt_expr(j, "wn", r.has_damping, r.wn);
        put_opt_expr(j, "wd", r.has_damping && r.has_wd, r.wd);
        put_opt_expr(j, "sigma", r.has_damping, r.sigma);
        j["class"] = r.cls.empty() ? json(nullptr) : json(r.cls);
        json cc = json::array();
        for (const auto& c : r.class_cases)
            cc.push_back({{"condition", c.condition},
                          {"condition_latex", c.condition_latex},
                          {"class", c.cls}});
        j["class_cases"] = cc;
        j["damping_from"] = r.from_dominant ? json("dominant poles")
                            : r.has_damping ? json("system")
                                            : json(nullptr);
        put_opt_expr(j, "time_constant", r.has_time_constant, r.time_constant);
        put_expr(j, "final_value", r.final_value);
        j["final_value_value"] = number_value(r.final_value);
        if (!r.delay.is_zero()) put_expr(j, "delay", r.delay);
        j["band"] = r.band_percent;
        j["exact"] = r.exact;
        j["td"] = spec_json(r.td);
        json tr = spec_json(r.tr);
        tr["definition"] = r.tr_definition.empty() ? json(nullptr) : json(r.tr_definition);
        tr["value_0_100"] = opt_number(r.tr_0_100);
        tr["value_10_90"] = opt_number(r.tr_10_90);
        j["tr"] = tr;
        j["tp"] = spec_json(r.tp);
        json mp = spec_json(r.Mp);
        mp["percent"] = r.Mp.value ? json(100 * *r.Mp.value) : json(nullptr);
        j["Mp"] = mp;
        // the largest overshoot when it is at a later peak than tp (null: Mp is the largest)
        j["Mp_max"] =
            r.Mp_max ? json{{"value", *r.Mp_max}, {"percent", 100 * *r.Mp_max}} : json(nullptr);
        j["t_max"] = r.t_max ? json{{"value", *r.t_max}} : json(nullptr);
        json ts = spec_json(r.ts);
        ts["band"] = r.band_percent;
        j["ts"] = ts;
        if (r.numeric) {
            put_expr(j, "step_response", r.step_response.result);
            json marks = json::array();
            for (const auto& m : r.marks)
                marks.push_back({{"name", m.name}, {"t", m.t}, {"c", m.c}});
            j["marks"] = marks;
        }
        j["dominant_poles"] = r.dominant.available ? expr_list(r.dominant.poles) : json(nullptr);
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title =
        "Transient specifications (unit step, " + std::to_string(r.band_percent) + "% band)";
    math_line head;
    head.note("G(s)", "G(s)").eq();
    written(head, r.G);
    rep.display({head});
    std::vector<field> f;
    f.push_back({"order", text_line(std::to_string(r.order), std::to_string(r.order))});
    std::vector<ex> pv;
    for (const auto& p : r.poles)
        for (int k = 0; k < p.multiplicity; ++k) pv.push_back(p.value);
    f.push_back({"poles", pole_line(pv)});
    if (r.stability.stable)
        f.push_back({"stable", text_line("yes")});
    else {
        std::string c;
        for (size_t i = 0; i < r.stability.conditions.size(); ++i)
            c += (c.empty() ? "" : " and ") +
                 core::math(r.stability.conditions[i], i < r.stability.conditions_latex.size()
                                                           ? r.stability.conditions_latex[i]
                                                           : r.stability.conditions[i]);
        f.push_back({"stable", text_line(c.empty() ? "open" : "when " + c)});
    }
    f.push_back({"final value " + core::math("c(oo)", "c(\\infty)"), expr_line(r.final_value)});
    std::string from = r.from_dominant ? " (dominant poles)" : "";
    if (r.has_damping) {
        if (core::to_text(r.zeta) != "zeta") f.push_back({math_name("zeta") + from, expr_line(r.zeta)});
        if (core::to_text(r.wn) != "wn") f.push_back({math_name("wn"), expr_line(r.wn)});
        if (r.has_wd) {
            std::string when; // wd is real in the underdamped case only
            if (r.cls.empty())
                for (const auto& c : r.class_cases)
                    if (c.cls == "underdamped")
                        when = " (" + core::math(readable(c.condition), c.condition_latex) + ")";
            f.push_back({math_name("wd") + when, expr_line(r.wd)});
        }
        f.push_back({math_name("sigma"), expr_line(r.sigma)});
    }
    if (r.has_time_constant)
        f.push_back({"time constant " + core::math("T", "T") + from, expr_line(r.time_constant)});
    if (!r.cls.empty())
        f.push_back({"class", text_line(r.cls)});
    else if (!r.class_cases.empty()) {
        std::string m;
        for (const auto& c : r.class_cases)
            m += (m.empty() ? "" : "; ") + core::math(readable(c.condition), c.condition_latex) +
                 ": " + c.cls;
        f.push_back({"class", text_line(m)});
    }
    if (!r.delay.is_zero()) f.push_back({"dead time", expr_line(r.delay)});
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    table t;
    t.header = {"spec", "value", "formula", "approximation"};
    // the names typeset, the % of a band outside the maths (MathJax 2 shows \\% literally
    // inside \\text)
    using core::math;
    auto name = [](const char* plain, const char* latex, const std::string& words = "") {
        return text_line(math(plain, latex) + (words.empty() ? "" : " " + words));
    };
    auto tr_words = [](const std::string& def) { return def.empty() ? "" : "(" + def + ")"; };
    t.rows.push_back({name("td", "t_d"), value_cell(r.td.value), formula_cell(r.td, false),
                      formula_cell(r.td, true)});
    t.rows.push_back({name("tr", "t_r", tr_words(r.tr_definition)), value_cell(r.tr.value),
                      formula_cell(r.tr, false), formula_cell(r.tr, true)});
    if (r.tr_0_100 && r.tr_10_90) {
        bool first = r.tr_definition == "0-100%";
        t.rows.push_back({name("tr", "t_r", first ? "(10-90%)" : "(0-100%)"),
                          value_cell(first ? r.tr_10_90 : r.tr_0_100), text_line(""),
                          text_line("")});
    }
    t.rows.push_back({name("tp", "t_p"), value_cell(r.tp.value), formula_cell(r.tp, false),
                      formula_cell(r.tp, true)});
    math_line mp = value_cell(r.Mp.value);
    if (r.Mp.value)
        mp.note(" (" + short_number(100 * *r.Mp.value) + "%)",
                "\\ (" + short_number(100 * *r.Mp.value) + "\\%)");
    t.rows.push_back({r.Mp_max ? text_line(math("Mp", "M_p") + " (at " + math("tp", "t_p") + ")")
                               : name("Mp", "M_p"),
                      mp, formula_cell(r.Mp, false), formula_cell(r.Mp, true)});
    if (r.Mp_max && r.t_max) {
        // a later peak overshoots more: the largest one beside the course's tp and Mp
        t.rows.push_back({name("t_max", "t_{max}", "(largest peak)"), value_cell(r.t_max),
                          text_line(""), text_line("")});
        math_line mx = value_cell(r.Mp_max);
        mx.note(" (" + short_number(100 * *r.Mp_max) + "%)",
                "\\ (" + short_number(100 * *r.Mp_max) + "\\%)");
        t.rows.push_back({text_line(math("Mp_max", "M_{p,max}") + " (at " +
                                    math("t_max", "t_{max}") + ")"),
                          mx, text_line(""), text_line("")});
    }
    t.rows.push_back({name("ts", "t_s", "(" + std::to_string(r.band_percent) + "%)"),
                      value_cell(r.ts.value), formula_cell(r.ts, false), formula_cell(r.ts, true)});
    rep.add_table(t);
    std::vector<std::string> notes = r.notes;
    for (const auto* v : {&r.td, &r.tr, &r.tp, &r.Mp, &r.ts})
        if (!v->note.empty() && std::find(notes.begin(), notes.end(), v->note) == notes.end())
            notes.push_back(v->note);
    rep.notes = notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

namespace {

json limit_json(const limit_value& v) {
    return v.infinite ? json("oo") : json(text(v.value));
}

json limit_value_json(const limit_value& v) {
    if (v.infinite) return nullptr;
    return number_value(v.value);
}

json ess_json(const response::error_constants& c) {
    return {{"step", limit_json(c.step)},
            {"ramp", limit_json(c.ramp)},
            {"parabola", limit_json(c.parabola)}};
}

void constants_json(json& j, const response::error_constants& c) {
    j["open_loop"] = core::fraction_text(c.open_loop_num, c.open_loop_den);
    j["open_loop_latex"] = core::fraction_latex(c.open_loop_num, c.open_loop_den);
    j["type"] = c.type;
    j["Kp"] = limit_json(c.Kp);
    j["Kv"] = limit_json(c.Kv);
    j["Ka"] = limit_json(c.Ka);
    j["Kp_value"] = limit_value_json(c.Kp);
    j["Kv_value"] = limit_value_json(c.Kv);
    j["Ka_value"] = limit_value_json(c.Ka);
}

// `ess` and `ess_value` of one error (null, with the errors kept beside, when the closed
// loop is unstable).
void errors_json(json& j, const response::error_constants& c, bool holds) {
    if (holds) {
        j["ess"] = ess_json(c);
    } else {
        j["ess"] = {{"step", nullptr}, {"ramp", nullptr}, {"parabola", nullptr}};
        j["ess_note"] = "the closed loop is unstable: the error grows without bound";
        j["ess_if_stable"] = ess_json(c);
    }
    json values = {{"step", limit_value_json(c.step)},
                   {"ramp", limit_value_json(c.ramp)},
                   {"parabola", limit_value_json(c.parabola)}};
    j["ess_value"] = holds ? values : json(nullptr);
}

math_line limit_cell(const limit_value& v) {
    math_line m;
    if (v.infinite)
        m.note("oo", "\\infty");
    else
        m << v.value;
    return m;
}

math_line type_cell(int type) {
    return text_line(std::to_string(type), std::to_string(type));
}

// Non-unity feedback: the actuating error E = R - HC (the course's, from G H) and the
// output error r - c (from the equivalent unity loop) side by side, each column with the
// loop, type and constants its errors come from.
table two_errors_table(const response::sserror_result& r, bool holds) {
    const response::error_constants &a = r.loop, &o = r.equivalent;
    table t;
    using core::math;
    t.caption = holds ? "Steady-state errors " +
                            math("e_ss = lim e(t)", "e_{ss} = \\lim_{t\\to\\infty} e(t)") +
                            " for unit inputs"
                      : "Steady-state errors if the loop were stable (it is not)";
    t.header = {"", "actuating error " + math("E = R - H*C", "E = R - HC") + " (course)",
                "output error " + math("r - c", "r - c")};
    math_line lg, le;
    lg.note("G(s)H(s) = ", "G(s)H(s) = ").frac(a.open_loop_num, a.open_loop_den);
    le.note("G_eq(s) = ", "G_{eq}(s) = ").frac(o.open_loop_num, o.open_loop_den);
    t.rows.push_back({text_line("from the loop"), lg, le});
    t.rows.push_back({text_line("type " + math("N", "N")), type_cell(a.type), type_cell(o.type)});
    t.rows.push_back({text_line(math("Kp", "K_p")), limit_cell(a.Kp), limit_cell(o.Kp)});
    t.rows.push_back({text_line(math("Kv", "K_v")), limit_cell(a.Kv), limit_cell(o.Kv)});
    t.rows.push_back({text_line(math("Ka", "K_a")), limit_cell(a.Ka), limit_cell(o.Ka)});
    const std::string ess = math("e_ss", "e_{ss}");
    t.rows.push_back({text_line(ess + ", unit step " + math("r = 1", "r = 1")), limit_cell(a.step),
                      limit_cell(o.step)});
    t.rows.push_back({text_line(ess + ", unit ramp " + math("r = t", "r = t")), limit_cell(a.ramp),
                      limit_cell(o.ramp)});
    t.rows.push_back({text_line(ess + ", unit parabola " + math("r = t^2/2", "r = t^2/2")),
                      limit_cell(a.parabola), limit_cell(o.parabola)});
    return t;
}

} // namespace

std::string render_sserror(const response::sserror_result& r, const options& opt) {
    bool holds = !(r.stable && !*r.stable);
    if (opt.fmt == format::json) {
        // the contract fields (type, Kp, Kv, Ka, ess) are the course's actuating error
        // E = R - HC; output_error holds r - c with the type and constants of G_eq
        json j;
        j["command"] = "sserror";
        put_expr(j, "G", r.G);
        put_expr(j, "H", r.H);
        j["unity_feedback"] = r.unity;
        j["error"] = "E = R - H*C";
        constants_json(j, r.loop);
        put_expr(j, "gain", r.loop.gain);
        errors_json(j, r.loop, holds);
        json o;
        o["error"] = "r - c";
        constants_json(o, r.equivalent);
        errors_json(o, r.equivalent, holds);
        j["output_error"] = o;
        put_expr(j, "characteristic", r.characteristic);
        j["closed_loop_stable"] = r.stable ? json(*r.stable) : json(nullptr);
        j["stability_conditions"] = r.conditions;
        if (!r.stability_reason.empty()) j["stability_note"] = r.stability_reason;
        j["unstable_poles"] = expr_list(r.rhp);
        j["axis_poles"] = expr_list(r.jw);
        j["notes"] = prose_list(r.notes);
        put_verification(j, r.check, opt.verify);
        put_steps(j, r.steps, opt);
        return dump(j);
    }
    report rep;
    rep.title = "Steady-state error";
    math_line head;
    head.note("G(s)H(s)", "G(s)H(s)").eq().frac(r.loop.open_loop_num, r.loop.open_loop_den);
    rep.display({head});
    std::vector<field> f;
    if (r.unity) {
        f.push_back({"type " + core::math("N", "N"), type_cell(r.loop.type)});
        f.push_back({core::math("Kp", "K_p"), limit_cell(r.loop.Kp)});
        f.push_back({core::math("Kv", "K_v"), limit_cell(r.loop.Kv)});
        f.push_back({core::math("Ka", "K_a"), limit_cell(r.loop.Ka)});
    } else {
        math_line h;
        h.note("non-unity, H(s) = ", "\\text{non-unity, } H(s) = ") << r.H;
        f.push_back({"feedback", h});
    }
    std::string st =
        r.stable ? (*r.stable ? "stable" : "unstable (" + r.stability_reason + ")") : "not decided";
    if (!r.stable && !r.conditions.empty()) {
        st = "stable when ";
        for (size_t i = 0; i < r.conditions.size(); ++i)
            st += (i ? " and " : "") +
                  core::math(r.conditions[i],
                             i < r.conditions_latex.size() ? r.conditions_latex[i] : r.conditions[i]);
    }
    f.push_back({"closed loop", text_line(st)});
    rep.fields(f);
    if (r.unity) {
        table t;
        t.caption = holds ? "Steady-state error " +
                                core::math("e_ss = lim (r - c)",
                                           "e_{ss} = \\lim_{t\\to\\infty}\\left(r - c\\right)") +
                                " (unity feedback: " + core::math("E = R - C", "E = R - C") + ")"
                          : "Steady-state error if the loop were stable (it is not)";
        t.header = {"input", core::math("r(t)", "r(t)"), core::math("e_ss", "e_{ss}")};
        t.rows.push_back({text_line("unit step"), text_line("1"), limit_cell(r.loop.step)});
        t.rows.push_back({text_line("unit ramp"), text_line("t"), limit_cell(r.loop.ramp)});
        t.rows.push_back(
            {text_line("unit parabola"), text_line("t^2/2", "t^2/2"), limit_cell(r.loop.parabola)});
        rep.add_table(t);
    } else {
        rep.add_table(two_errors_table(r, holds));
        using core::math;
        rep.paragraph(math("E = R - H*C", "E = R - HC") + " is the course's actuating error, " +
                      math("e_ss = lim s R/(1 + GH)", "e_{ss} = \\lim_{s\\to 0} sR/(1 + GH)") +
                      " with the type and constants of " + math("G(s)H(s)", "G(s)H(s)") +
                      ". The output error " + math("r - c", "r - c") +
                      " is the actuating error of the equivalent unity loop " +
                      math("G_eq = G/(1 + G(H - 1))", "G_{eq} = \\frac{G}{1 + G(H - 1)}") +
                      ", with the type and constants of " + math("G_eq", "G_{eq}") + ".");
    }
    if (opt.verify) rep.fields({verification_field(r.check)});
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
