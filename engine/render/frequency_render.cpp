#include "render/frequency_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"

#include <cmath>

namespace sdomain::render {

using core::math;
using GiNaC::ex;

namespace {

std::string num(double v, int digits = 10) {
    return core::format_significant(v, digits);
}

// A value for people: an exact expression as it is, a float to 10 significant digits.
GiNaC::ex shown(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::numeric>(e) && !GiNaC::ex_to<GiNaC::numeric>(e).is_rational()) {
        double v = GiNaC::ex_to<GiNaC::numeric>(e).to_double();
        return GiNaC::numeric(core::format_significant(v, 10).c_str());
    }
    return e;
}

json finite_or_null(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

// The exact value, or "root of P near 1.234" for people.
math_line algebraic_line(const frequency::algebraic_value& v) {
    if (v.has_exact) {
        math_line m;
        m << v.exact;
        if (!GiNaC::is_a<GiNaC::numeric>(v.exact))
            m.note(" ≈ " + num(v.value), " \\approx " + num(v.value));
        return m;
    }
    math_line m;
    m.note(num(v.value, 12), num(v.value, 12));
    return m;
}

json gain_interval_json(const frequency::gain_interval& g) {
    json j;
    j["lower"] = g.lower_infinite ? json("-oo") : json(core::to_text(g.lower));
    j["upper"] = g.upper_infinite ? json("oo") : json(core::to_text(g.upper));
    j["lower_value"] = g.lower_infinite ? json(nullptr) : json(g.lower_value);
    j["upper_value"] = g.upper_infinite ? json(nullptr) : json(g.upper_value);
    j["N"] = g.N;
    j["Z"] = g.Z;
    j["stable"] = g.stable;
    j["routh_rhp"] = g.routh_rhp;
    return j;
}

// An end of a gain range: exact, or the value to 10 digits.
std::string end_text(const GiNaC::ex& e, double value, bool latex) {
    if (GiNaC::is_a<GiNaC::numeric>(e) && !GiNaC::ex_to<GiNaC::numeric>(e).is_rational())
        return num(value);
    return latex ? core::to_latex(e) : core::to_display(e);
}

std::string interval_prose(const frequency::gain_interval& g, const std::string& name,
                           const std::string& nl) {
    std::string lo = g.lower_infinite ? "" : end_text(g.lower, g.lower_value, false);
    std::string hi = g.upper_infinite ? "" : end_text(g.upper, g.upper_value, false);
    std::string lo_l = g.lower_infinite ? "" : end_text(g.lower, g.lower_value, true);
    std::string hi_l = g.upper_infinite ? "" : end_text(g.upper, g.upper_value, true);
    if (g.lower_infinite && g.upper_infinite) return "every " + math(name, nl);
    if (g.lower_infinite) return math(name + " < " + hi, nl + " < " + hi_l);
    if (g.upper_infinite) return math(name + " > " + lo, nl + " > " + lo_l);
    return math(lo + " < " + name + " < " + hi, lo_l + " < " + nl + " < " + hi_l);
}

// The loop as the user wrote it (G H, factors kept), not expanded.
GiNaC::ex as_given(const frequency::open_loop& loop) {
    return loop.H.is_equal(1) ? loop.G : loop.G * loop.H;
}

std::string gain_name(const frequency::open_loop& loop) {
    return loop.symbolic_gain ? core::to_text(loop.gain) : "k";
}

std::string gain_latex(const frequency::open_loop& loop) {
    return loop.symbolic_gain ? core::to_latex(loop.gain) : "k";
}

} // namespace

// An algebraic value in JSON: the exact string (or the decimal), the float, the digits and
// the polynomial it is a root of when there is no radical form.
void put_algebraic(json& j, const std::string& key, const frequency::algebraic_value& v) {
    j[key] = v.has_exact ? core::to_text(v.exact) : v.digits;
    if (v.has_exact) j[key + "_latex"] = core::to_latex(v.exact);
    j[key + "_value"] = v.value;
    if (!v.digits.empty()) j[key + "_digits"] = v.digits;
    j[key + "_exact"] = v.has_exact;
    if (!v.has_exact && v.polynomial.degree() > 0) {
        GiNaC::symbol x(v.variable == "omega" ? "omega" : "x");
        j[key + "_polynomial"] = core::to_text(v.polynomial.to_expr(x));
    }
}

// ---------------------------------------------------------------- freq

namespace {

json freq_json(const frequency::freq_result& r, const options& opt) {
    json j;
    j["command"] = "freq";
    put_expr(j, "G", r.loop.L);
    j["G_jw"] = core::fraction_text(r.G_jw_num, r.G_jw_den);
    j["G_jw_latex"] = core::fraction_latex(r.G_jw_num, r.G_jw_den);
    put_expr(j, "real", r.real);
    put_expr(j, "imag", r.imag);
    put_expr(j, "magnitude_squared", r.magnitude_squared);
    if (r.phase_known) {
        put_expr(j, "phase", r.phase.expr);
    } else {
        j["phase"] = nullptr;
        j["phase_note"] = core::prose_text(r.phase_note);
    }
    j["phase_exact"] = r.phase.exact;
    j["phase_unit"] = "rad";
    j["phase_low_deg"] = finite_or_null(r.phase.low * 180 / M_PI);
    j["symbolic"] = r.symbolic;
    json at = json::array();
    for (const frequency::freq_point& p : r.at) {
        json a;
        put_expr(a, "omega", p.omega);
        a["omega_value"] = p.omega_value;
        if (p.at_pole) {
            a["value"] = "zoo";
            a["magnitude"] = "oo";
            a["at_pole"] = true;
            at.push_back(a);
            continue;
        }
        put_expr(a, "value", p.value);
        a["value_real"] = r.symbolic ? json(nullptr) : json(p.value_approx.real());
        a["value_imag"] = r.symbolic ? json(nullptr) : json(p.value_approx.imag());
        put_expr(a, "magnitude", p.magnitude);
        a["magnitude_value"] = finite_or_null(p.magnitude_value);
        a["magnitude_db"] = finite_or_null(p.magnitude_db);
        if (r.phase_known) {
            put_expr(a, "phase", p.phase);
            a["phase_deg"] = finite_or_null(p.phase_deg_value);
            a["phase_deg_exact"] = core::to_text(p.phase_deg);
        } else {
            a["phase"] = nullptr;
            a["phase_deg"] = nullptr;
        }
        a["exact"] = p.exact;
        at.push_back(a);
    }
    j["at"] = at;
    j["notes"] = prose_list(r.notes);
    put_verification(j, r.check, opt.verify);
    put_steps(j, r.steps, opt);
    return j;
}

} // namespace

std::string render_freq(const frequency::freq_result& r, const options& opt) {
    if (opt.fmt == format::json) return dump(freq_json(r, opt));
    report rep;
    rep.title = "Frequency response";
    math_line head;
    head.note("G(j*omega) = ", "G(j\\omega) = ")
        .note(core::fraction_text(r.G_jw_num, r.G_jw_den, true),
              core::fraction_latex(r.G_jw_num, r.G_jw_den));
    rep.display({head});
    std::vector<field> f;
    f.push_back({"real part", expr_line(r.real)});
    f.push_back({"imaginary part", expr_line(r.imag)});
    f.push_back({math("|G(j*omega)|^2", "|G(j\\omega)|^2"), expr_line(r.magnitude_squared)});
    f.push_back({"phase (rad)", r.phase_known ? expr_line(r.phase.expr)
                                              : text_line("not given: " + r.phase_note)});
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    if (!r.at.empty()) {
        table t;
        t.header = {math("omega", "\\omega"), math("G(j*omega)", "G(j\\omega)"), math("|G|", "|G|"),
                    math("|G| (dB)", "|G|\\ (\\mathrm{dB})"), "phase"};
        for (const frequency::freq_point& p : r.at) {
            if (p.at_pole) {
                t.rows.push_back({expr_line(p.omega), text_line("a pole on the axis"),
                                  text_line(math("oo", "\\infty")),
                                  text_line(math("oo", "\\infty")), text_line("")});
                continue;
            }
            math_line ph = text_line("");
            if (r.phase_known) {
                ph = math_line();
                ph << p.phase_deg;
                ph.note("°", "^\\circ");
            }
            math_line db = r.symbolic ? text_line("") : text_line(num(p.magnitude_db, 6));
            t.rows.push_back(
                {expr_line(p.omega), expr_line(p.value), expr_line(p.magnitude), db, ph});
        }
        rep.add_table(t);
    }
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

// ---------------------------------------------------------------- margins

namespace {

// GM(K) = c/K with a decimal c (a delay's crossover) written as such: the printer would give
// the float a factor 1.
void put_gain_margin(json& c, const std::string& key, const GiNaC::ex& gm,
                     const frequency::open_loop& loop) {
    if (loop.symbolic_gain) {
        GiNaC::ex k = GiNaC::normal(gm * loop.gain);
        if (GiNaC::is_a<GiNaC::numeric>(k) && !GiNaC::ex_to<GiNaC::numeric>(k).is_rational()) {
            std::string n =
                core::format_significant(GiNaC::ex_to<GiNaC::numeric>(k).to_double(), 15);
            c[key] = n + "/" + core::to_text(loop.gain);
            c[key + "_latex"] = "\\frac{" + n + "}{" + core::to_latex(loop.gain) + "}";
            return;
        }
    }
    put_expr(c, key, gm);
}

json crossover_json(const frequency::phase_crossover& p, const frequency::open_loop& loop) {
    json c;
    put_algebraic(c, "omega", p.omega);
    put_algebraic(c, "value", p.value);
    put_gain_margin(c, "gain_margin", p.gain_margin, loop);
    c["gain_margin_value"] = p.gain_margin_value;
    c["gain_margin_db"] = p.gain_margin_db;
    c["exact"] = p.exact;
    return c;
}

json margins_json(const frequency::margins_result& r, const options& opt) {
    json j;
    j["command"] = "margins";
    put_expr(j, "L", r.loop.L);
    if (r.loop.symbolic_gain) j["gain"] = core::to_text(r.loop.gain);
    json pc = json::array(), pos = json::array(), gc = json::array();
    for (const auto& p : r.phase_crossovers) pc.push_back(crossover_json(p, r.loop));
    for (const auto& p : r.positive_crossings) pos.push_back(crossover_json(p, r.loop));
    for (const auto& g : r.gain_crossovers) {
        json c;
        put_algebraic(c, "omega", g.omega);
        c["phase_deg"] = g.phase_deg;
        c["phase_margin"] = g.phase_margin;
        if (g.has_exact) put_expr(c, "phase_margin_exact", g.phase_margin_exact);
        c["delay_margin"] = g.delay_margin;
        gc.push_back(c);
    }
    j["phase_crossovers"] = pc;
    j["positive_crossings"] = pos;
    j["gain_crossovers"] = gc;
    if (!r.loop.symbolic_gain) {
        GiNaC::symbol x("x");
        j["gain_crossover_polynomial"] = core::to_text(r.gain_crossover_polynomial.to_expr(x));
        j["gain_crossover_variable"] = "x = omega^2";
    }
    if (r.gain_margin_none) {
        j["gain_margin"] = nullptr;
        j["gain_margin_value"] = nullptr;
        j["gain_margin_reason"] = core::prose_text(r.gain_margin_reason);
    } else if (r.gain_margin_infinite) {
        j["gain_margin"] = "oo";
        j["gain_margin_value"] = nullptr;
        j["gain_margin_db"] = "oo";
        j["gain_margin_reason"] = core::prose_text(r.gain_margin_reason);
    } else {
        put_gain_margin(j, "gain_margin", r.gain_margin, r.loop);
        j["gain_margin_value"] = r.gain_margin_value;
        j["gain_margin_db"] = r.gain_margin_db;
    }
    if (r.lower_margin_unbounded) {
        j["gain_margin_lower"] = nullptr;
    } else {
        put_expr(j, "gain_margin_lower", r.gain_margin_lower);
        j["gain_margin_lower_value"] = r.gain_margin_lower_value;
    }
    if (r.loop.symbolic_gain) {
        j["phase_margin"] = nullptr;
        j["phase_margin_reason"] = core::prose_text(r.phase_margin_reason);
    } else if (r.phase_margin_infinite) {
        j["phase_margin"] = "oo";
        j["phase_margin_reason"] = core::prose_text(r.phase_margin_reason);
    } else {
        j["phase_margin"] = r.phase_margin;
        j["phase_margin_omega"] = r.phase_margin_omega;
        j["delay_margin"] = r.delay_margin;
    }
    j["stable"] = r.stable ? json(*r.stable) : json(nullptr);
    if (r.loop.symbolic_gain) {
        json curve = json::array();
        for (const auto& p : r.phase_margin_curve)
            curve.push_back({{"K", p.K},
                             {"omega", p.omega},
                             {"phase_margin", p.phase_margin},
                             {"delay_margin", p.delay_margin}});
        j["phase_margin_curve"] = curve;
        json ranges = json::array(), stable = json::array();
        for (const auto& g : r.gain_ranges) {
            ranges.push_back(gain_interval_json(g));
            if (g.stable) stable.push_back(gain_interval_json(g));
        }
        j["gain_ranges"] = ranges;
        j["stable_ranges"] = stable;
    }
    j["routh_agrees"] = r.routh_agrees;
    j["exact"] = r.exact;
    j["notes"] = prose_list(r.notes);
    put_verification(j, r.check, opt.verify);
    put_steps(j, r.steps, opt);
    return dump(j);
}

// c·K (times) or c/K (over) for a symbolic gain K, the coefficient exact or to 10 digits; a
// number alone otherwise.
void put_gain_term(math_line& m, const GiNaC::ex& value, const frequency::open_loop& loop,
                   bool over) {
    if (!loop.symbolic_gain) {
        m << shown(value);
        return;
    }
    GiNaC::ex c = GiNaC::normal(over ? value * loop.gain : value / loop.gain);
    if (GiNaC::is_a<GiNaC::numeric>(c) && !GiNaC::ex_to<GiNaC::numeric>(c).is_rational()) {
        std::string n = num(GiNaC::ex_to<GiNaC::numeric>(c).to_double());
        std::string k = core::to_display(loop.gain), kl = core::to_latex(loop.gain);
        if (over)
            m.note(n + "/" + k, "\\frac{" + n + "}{" + kl + "}");
        else
            m.note(n + "*" + k, n + "\\, " + kl);
        return;
    }
    m << value;
}

std::vector<field> margins_fields(const frequency::margins_result& r) {
    std::vector<field> f;
    for (const auto& p : r.phase_crossovers) {
        math_line m;
        m.note("omega_pc = ", "\\omega_{pc} = ");
        for (const auto& piece : algebraic_line(p.omega).pieces) m.pieces.push_back(piece);
        m.note(":  GM = ", ":\\quad GM = ");
        put_gain_term(m, p.gain_margin, r.loop, true);
        if (!r.loop.symbolic_gain)
            m.note(" (" + num(p.gain_margin_db, 6) + " dB)",
                   "\\ (" + num(p.gain_margin_db, 6) + "\\ \\mathrm{dB})");
        f.push_back({"phase crossover", m});
    }
    for (const auto& p : r.positive_crossings) {
        math_line m;
        m.note("omega = ", "\\omega = ");
        for (const auto& piece : algebraic_line(p.omega).pieces) m.pieces.push_back(piece);
        m.note(":  L = ", ":\\quad L = ");
        put_gain_term(m, p.value.best() * r.loop.gain, r.loop, false);
        f.push_back({"crossing of the positive axis", m});
    }
    for (const auto& g : r.gain_crossovers) {
        math_line m;
        m.note("omega_gc = ", "\\omega_{gc} = ");
        for (const auto& piece : algebraic_line(g.omega).pieces) m.pieces.push_back(piece);
        m.note(":  PM = " + num(g.phase_margin) + "°,  delay margin " + num(g.delay_margin, 7) +
                   " s",
               ":\\quad PM = " + num(g.phase_margin) + "^\\circ,\\quad \\text{delay margin } " +
                   num(g.delay_margin, 7) + "\\ \\mathrm{s}");
        f.push_back({"gain crossover", m});
    }
    if (r.gain_margin_none) {
        f.push_back({"gain margin", text_line("none: " + r.gain_margin_reason)});
    } else if (r.gain_margin_infinite) {
        f.push_back(
            {"gain margin", text_line(math("oo", "\\infty") + " (" + r.gain_margin_reason + ")")});
    } else {
        math_line m;
        put_gain_term(m, r.gain_margin, r.loop, true);
        if (!r.loop.symbolic_gain)
            m.note(" = " + num(r.gain_margin_db, 6) + " dB",
                   " = " + num(r.gain_margin_db, 6) + "\\ \\mathrm{dB}");
        f.push_back({"gain margin", m});
    }
    if (!r.lower_margin_unbounded) {
        std::string words;
        GiNaC::ex lo = r.gain_margin_lower;
        if (lo.is_zero())
            words = "the gain may be lowered to any positive fraction of its value";
        else if (r.gain_margin_lower_value < 0)
            words = "the gain may be lowered to 0 and even negated, down to " + math(shown(lo)) +
                    " times its value";
        else
            words = "the gain may be lowered to " + math(shown(lo)) + " times its value";
        f.push_back({"lower gain margin", text_line(words)});
    }
    if (r.loop.symbolic_gain)
        f.push_back({"phase margin", text_line(r.phase_margin_reason)});
    else if (r.phase_margin_infinite)
        f.push_back({"phase margin",
                     text_line(math("oo", "\\infty") + " (" + r.phase_margin_reason + ")")});
    else
        f.push_back(
            {"phase margin",
             text_line(math(num(r.phase_margin) + "°", num(r.phase_margin) + "^\\circ") + " at " +
                       math("omega", "\\omega") + " = " + num(r.phase_margin_omega) +
                       ", delay margin " + num(r.delay_margin, 7) + " s")});
    if (r.loop.symbolic_gain) {
        std::string st;
        for (const auto& g : r.gain_ranges)
            if (g.stable)
                st += (st.empty() ? "" : " or ") +
                      interval_prose(g, gain_name(r.loop), gain_latex(r.loop));
        f.push_back({"closed loop",
                     text_line(st.empty() ? "unstable for every gain" : "stable for " + st)});
    } else if (r.stable) {
        f.push_back({"closed loop", text_line(*r.stable ? "stable" : "unstable")});
    }
    return f;
}

} // namespace

std::string render_margins(const frequency::margins_result& r, const options& opt) {
    if (opt.fmt == format::json) return margins_json(r, opt);
    report rep;
    rep.title = "Gain and phase margins";
    math_line head;
    head.note("L(s) = ", "L(s) = ") << as_given(r.loop);
    rep.display({head});
    std::vector<field> fields = margins_fields(r);
    if (opt.verify) fields.push_back(verification_field(r.check));
    rep.fields(fields);
    if (!r.phase_margin_curve.empty()) {
        table t;
        std::string k = core::math(r.loop.gain);
        t.caption = "The phase margin as a function of " + k;
        t.header = {k, math("omega_gc", "\\omega_{gc}"), "PM", "delay margin"};
        for (const auto& p : r.phase_margin_curve)
            t.rows.push_back(
                {text_line(num(p.K, 6)), text_line(num(p.omega, 6)),
                 text_line(math(num(p.phase_margin, 6) + "°", num(p.phase_margin, 6) + "^\\circ")),
                 text_line(num(p.delay_margin, 6) + " s")});
        rep.add_table(t);
    }
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

// ---------------------------------------------------------------- nyquist

namespace {

json nyquist_json(const frequency::nyquist_result& r, const options& opt) {
    json j;
    j["command"] = "nyquist";
    put_expr(j, "L", r.loop.L);
    if (r.loop.symbolic_gain) j["gain"] = gain_name(r.loop);
    j["P"] = r.P;
    j["axis_poles"] = r.axis_poles;
    j["N"] = r.N ? json(*r.N) : json(nullptr);
    j["Z"] = r.Z ? json(*r.Z) : json(nullptr);
    j["through_minus_one"] = r.through_minus_one;
    json cr = json::array();
    for (const auto& c : r.crossings) {
        json a;
        put_algebraic(a, "omega", c.omega);
        put_algebraic(a, "value", c.value);
        a["direction"] = c.direction;
        cr.push_back(a);
    }
    j["real_axis_crossings"] = cr;
    if (r.crosses_at_infinity) j["value_at_infinity"] = r.value_at_infinity;
    json ind = json::array();
    for (const auto& i : r.indentations) {
        json a;
        put_algebraic(a, "omega", i.omega);
        a["multiplicity"] = i.multiplicity;
        a["start_deg"] = i.start_deg;
        a["end_deg"] = i.end_deg;
        a["encirclements"] = i.encirclements;
        ind.push_back(a);
    }
    j["indentations"] = ind;
    if (!r.loop.symbolic_gain) {
        j["routh_rhp"] = r.routh_rhp;
        j["routh_jw"] = r.routh_jw;
    }
    j["routh_agrees"] = r.routh_agrees;
    json ranges = json::array();
    for (const auto& g : r.ranges) ranges.push_back(gain_interval_json(g));
    j["ranges"] = ranges;
    j["ranges_parameter"] = gain_name(r.loop);
    j["notes"] = prose_list(r.notes);
    put_verification(j, r.check, opt.verify);
    put_steps(j, r.steps, opt);
    return j;
}

// P, the crossings, N and Z (or the curve through −1), the stable gains.
std::vector<field> nyquist_fields(const frequency::nyquist_result& r) {
    auto count = [](const std::string& what, int n) {
        return text_line(math(what + std::to_string(n), what + std::to_string(n)));
    };
    std::vector<field> f;
    f.push_back({"open-loop poles in the right half-plane", count("P = ", r.P)});
    if (r.axis_poles > 0)
        f.push_back({"poles on the imaginary axis",
                     text_line(std::to_string(r.axis_poles) + " (indented to the right)")});
    for (const auto& c : r.crossings) {
        math_line m;
        m.note("omega = ", "\\omega = ");
        for (const auto& piece : algebraic_line(c.omega).pieces) m.pieces.push_back(piece);
        m.note(":  L0(j*omega) = ", ":\\quad L_0(j\\omega) = ");
        for (const auto& piece : algebraic_line(c.value).pieces) m.pieces.push_back(piece);
        f.push_back({"real-axis crossing", m});
    }
    if (r.N) {
        f.push_back(
            {"encirclements of " + math(GiNaC::ex(-1)) + " (clockwise)", count("N = ", *r.N)});
        f.push_back({"closed-loop poles in the right half-plane",
                     text_line(math("Z = N + P = " + std::to_string(*r.Z),
                                    "Z = N + P = " + std::to_string(*r.Z)) +
                               (r.routh_agrees ? " (Routh agrees)" : " (Routh disagrees)"))});
    } else if (r.through_minus_one) {
        f.push_back({"the curve", text_line("passes through " + math(GiNaC::ex(-1)) +
                                            ": closed-loop poles on the imaginary axis")});
    }
    if (r.loop.symbolic_gain) {
        std::string st;
        for (const auto& g : r.ranges)
            if (g.stable)
                st += (st.empty() ? "" : " or ") +
                      interval_prose(g, gain_name(r.loop), gain_latex(r.loop));
        f.push_back({"closed loop",
                     text_line(st.empty() ? "unstable for every gain" : "stable for " + st)});
        f.push_back({"Routh", text_line(r.routh_agrees ? "agrees in every range" : "disagrees")});
    }
    return f;
}

// N and Z for each range of the gain (K, or a factor k of a numeric loop).
table nyquist_ranges_table(const frequency::nyquist_result& r) {
    table t;
    t.caption = r.loop.symbolic_gain
                    ? "The count for each range of the gain"
                    : "The count for each range of a gain factor " + math("k", "k") +
                          " (the loop " + math("k*L(s)", "kL(s)") + ")";
    t.header = {"range", "N", "Z", "closed loop"};
    for (const auto& g : r.ranges)
        t.rows.push_back({text_line(interval_prose(g, gain_name(r.loop), gain_latex(r.loop))),
                          text_line(std::to_string(g.N)), text_line(std::to_string(g.Z)),
                          text_line(g.stable ? "stable" : "unstable")});
    return t;
}

} // namespace

std::string render_nyquist(const frequency::nyquist_result& r, const options& opt) {
    if (opt.fmt == format::json) return dump(nyquist_json(r, opt));
    report rep;
    rep.title = "Nyquist criterion";
    math_line head;
    head.note("L(s) = ", "L(s) = ") << as_given(r.loop);
    rep.display({head});
    std::vector<field> f = nyquist_fields(r);
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    if (!r.ranges.empty()) rep.add_table(nyquist_ranges_table(r));
    rep.notes = r.notes;
    if (opt.steps) rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
