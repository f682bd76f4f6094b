#include "render/locus_render.h"

#include "core/print.h"
#include "core/prose.h"
#include "locus/steps.h"
#include "render/json_support.h"
#include "render/report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace sdomain::render {

using GiNaC::ex;
using locus::point_kind;

namespace {

// Six significant digits for prose ("140.296", "2.806e+10").
std::string short_number(double x) { return core::format_significant(x, 6); }

json complex_value(std::complex<double> z) {
    return json::array({z.real(), z.imag()});
}

std::string fixed(double x, int digits) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", digits, x);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

json points_list(const std::vector<locus::algebraic_point>& pts) {
    json a = json::array();
    for (const auto& p : pts)
        for (int k = 0; k < p.multiplicity; ++k) a.push_back(text(p.value));
    return a;
}

json points_values(const std::vector<locus::algebraic_point>& pts) {
    json a = json::array();
    for (const auto& p : pts)
        for (int k = 0; k < p.multiplicity; ++k) a.push_back(complex_value(p.approx));
    return a;
}

// The expression of the k-th root counted with multiplicity.
ex nth_value(const std::vector<locus::algebraic_point>& pts, int k) {
    for (const auto& p : pts) {
        if (k < p.multiplicity) return p.value;
        k -= p.multiplicity;
    }
    return 0;
}

json crossing_json(const locus::jw_crossing& c) {
    json o;
    put_expr(o, "omega", c.omega);
    o["omega_value"] = c.omega_value;
    put_expr(o, "K", c.K);
    o["K_value"] = c.K_value;
    o["exact"] = c.exact;
    o["on_locus"] = c.on_locus;
    if (c.omega_value == 0)
        o["roots"] = json::array({"0"});
    else
        o["roots"] = json::array({text(GiNaC::I * c.omega), text(-GiNaC::I * c.omega)});
    return o;
}

json angles_json(const std::vector<locus::angle_rule>& list, const char* key) {
    json a = json::array();
    for (const auto& x : list) {
        json o;
        put_expr(o, key, x.at.value);
        put_expr(o, "angle", x.angle);
        o["angle_value"] = x.angle_value;
        o["exact"] = x.exact;
        o["multiplicity"] = x.at.multiplicity;
        o["branch"] = x.branch;
        a.push_back(o);
    }
    return a;
}

std::string kind_text(point_kind k, bool pos, const std::string& kn) {
    std::string kl = core::latex_name(kn);
    auto rel = [&](const std::string& r) { return core::math(kn + " " + r + " 0", kl + " " + r + " 0"); };
    switch (k) {
    case point_kind::locus:
        return pos ? "on the locus (" + rel(">") + ")" : "root locus (" + rel(">") + "), not this one";
    case point_kind::complementary:
        return pos ? "complementary locus (" + rel("<") + ")" : "on the locus (" + rel("<") + ")";
    case point_kind::pole:
        return "multiple pole (" + rel("=") + ")";
    case point_kind::off:
        break;
    }
    return "complex " + core::math_name(kn) + ": on neither locus";
}

// The decimal of an exact value that is not rational, for its own table column (short
// cells that do not wrap: the exact value and its decimal side by side); empty otherwise.
math_line decimal_line(const ex& e, std::complex<double> v, bool exact) {
    math_line m;
    if (GiNaC::is_a<GiNaC::numeric>(e) || !exact) return m;
    std::string t = v.imag() == 0 ? fixed(v.real(), 6)
                                  : fixed(v.real(), 6) + (v.imag() < 0 ? " - " : " + ") +
                                        fixed(std::abs(v.imag()), 6) + "j";
    m.note(t, t);
    return m;
}

// Drop the columns whose cells are all empty (a decimal column of rational values).
void drop_empty_columns(table& t) {
    for (size_t c = t.header.size(); c-- > 0;) {
        bool empty = true;
        for (const auto& row : t.rows) empty = empty && (c >= row.size() || row[c].pieces.empty());
        if (!empty) continue;
        t.header.erase(t.header.begin() + static_cast<long>(c));
        for (auto& row : t.rows)
            if (c < row.size()) row.erase(row.begin() + static_cast<long>(c));
    }
}

std::string approx_header() {
    return core::math("~", "\\approx");
}

math_line value_line(const ex& e, std::complex<double> v, bool exact) {
    math_line m;
    m << e;
    if (!GiNaC::is_a<GiNaC::numeric>(e) && exact) {
        std::string t = v.imag() == 0 ? fixed(v.real(), 6)
                                      : fixed(v.real(), 6) + (v.imag() < 0 ? " - " : " + ") +
                                            fixed(std::abs(v.imag()), 6) + "j";
        m.note("  (~ " + t + ")", "\\ (\\approx " + t + ")");
    }
    return m;
}

math_line list_line(const std::vector<locus::algebraic_point>& pts) {
    math_line m;
    if (pts.empty()) m.note("none", "\\text{none}");
    for (size_t i = 0; i < pts.size(); ++i) {
        if (i) m.note(", ", ",\\ ");
        locus::shown_point(m, pts[i]);
        if (pts[i].multiplicity > 1)
            m.note(" (x" + std::to_string(pts[i].multiplicity) + ")",
                   "\\ (\\times " + std::to_string(pts[i].multiplicity) + ")");
    }
    return m;
}

std::string csv(const locus::root_locus& r) {
    std::ostringstream os;
    os << "branch,K,re,im\n";
    for (size_t b = 0; b < r.trace.branches.size(); ++b) {
        const auto& br = r.trace.branches[b];
        for (size_t k = 0; k < br.s.size(); ++k)
            os << b << ',' << core::format_double(r.trace.gains[k]) << ','
               << core::format_double(br.s[k].real()) << ',' << core::format_double(br.s[k].imag())
               << '\n';
    }
    return os.str();
}

} // namespace

std::string render_locus(const locus::root_locus& r, const options& opt) {
    const auto& lf = r.loop;
    const ex& K = lf.gain;
    bool pos = r.sign > 0;
    const ex &Ae = r.denominator, &Be = r.numerator;

    if (opt.fmt == format::csv) return csv(r);

    if (opt.fmt == format::json) {
        json j;
        j["command"] = "locus";
        j["gain"] = lf.gain_name;
        j["negative"] = !pos;
        j["loop"] = core::fraction_text(K * Be, Ae);
        j["loop_latex"] = core::fraction_latex(K * Be, Ae);
        put_expr(j, "numerator", Be);
        put_expr(j, "denominator", Ae);
        put_expr(j, "characteristic", r.characteristic);
        j["poles"] = points_list(r.poles);
        j["zeros"] = points_list(r.zeros);
        j["poles_value"] = points_values(r.poles);
        j["zeros_value"] = points_values(r.zeros);
        j["n"] = r.n;
        j["m"] = r.m;
        j["n_minus_m"] = r.n - r.m;
        j["exact"] = r.exact;

        json segs = json::array();
        for (const auto& g : r.segments) {
            json o;
            o["lower"] = g.lower_infinite ? json(nullptr) : json(text(g.lower));
            o["upper"] = g.upper_infinite ? json(nullptr) : json(text(g.upper));
            o["lower_value"] = g.lower_infinite ? json(nullptr) : json(g.lower_value);
            o["upper_value"] = g.upper_infinite ? json(nullptr) : json(g.upper_value);
            segs.push_back(o);
        }
        j["real_axis_segments"] = segs;

        json as;
        as["count"] = r.asymptotes.count;
        as["angles"] = expr_list(r.asymptotes.angles);
        as["angles_value"] = r.asymptotes.angle_values;
        if (r.asymptotes.count > 0) {
            put_expr(as, "centroid", r.asymptotes.centroid);
            as["centroid_value"] = r.asymptotes.centroid_value;
        } else {
            as["centroid"] = nullptr;
            as["centroid_value"] = nullptr;
        }
        j["asymptotes"] = as;

        json bps = json::array();
        for (const auto& b : r.breaks.points) {
            json o;
            put_expr(o, "s", b.s.value);
            o["s_value"] = complex_value(b.s.approx);
            put_expr(o, "K", b.K);
            bool realK = b.kind != point_kind::off;
            o["K_value"] = realK ? json(b.K_value.real()) : json(nullptr);
            if (!realK) o["K_complex_value"] = complex_value(b.K_value);
            o["on_locus"] = b.on_locus;
            o["kind"] = locus::to_string(b.kind);
            o["branches"] = b.branches;
            o["exact"] = b.s.exact && b.K_exact;
            bps.push_back(o);
        }
        j["break_points"] = bps;
        put_expr(j, "break_polynomial", r.break_polynomial);

        json jw = json::array(), other = json::array();
        for (const auto& c : r.jw.crossings) (c.on_locus ? jw : other).push_back(crossing_json(c));
        j["jw_crossings"] = jw;
        j["complementary_jw_crossings"] = other;
        j["jw_axis_locus"] = r.jw.whole_axis;

        j["departure_angles"] = angles_json(r.departures, "pole");
        j["arrival_angles"] = angles_json(r.arrivals, "zero");

        json brs = json::array();
        if (r.traced) {
            const auto& tr = r.trace;
            for (const auto& b : tr.branches) {
                json o;
                o["from"] = text(nth_value(r.poles, b.from_pole));
                o["to"] = b.to_zero >= 0  ? json(text(nth_value(r.zeros, b.to_zero)))
                          : b.to_infinity ? json("oo")
                                          : json(nullptr);
                o["asymptote_angle"] = b.to_infinity ? json(b.asymptote_angle) : json(nullptr);
                o["through_infinity"] = b.through_infinity;
                o["K"] = tr.gains;
                json pts = json::array();
                for (const auto& z : b.s) pts.push_back(complex_value(z));
                o["points"] = pts;
                brs.push_back(o);
            }
            json g;
            g["K_end"] = r.sign * tr.gain_end;
            g["steps"] = static_cast<int>(tr.gains.size()) - 1;
            g["complete"] = tr.complete;
            g["max_residual"] = tr.max_residual;
            g["infinity_gain"] =
                tr.infinity_gain > 0 ? json(r.sign * tr.infinity_gain) : json(nullptr);
            j["gain_range"] = g;
        }
        j["branches"] = brs;
        j["view"] = {{"xmin", r.view.xmin},
                     {"xmax", r.view.xmax},
                     {"ymin", r.view.ymin},
                     {"ymax", r.view.ymax}};

        if (r.at) {
            const auto& t = *r.at;
            json o;
            put_expr(o, "s", t.s0);
            o["s_value"] = complex_value(t.s0_value);
            o["on_locus"] = t.on_locus;
            o["kind"] = t.at_zero ? "zero" : locus::to_string(t.kind);
            o["exact"] = t.exact;
            if (t.at_pole || t.at_zero) {
                o["angle"] = nullptr;
                o["angle_value"] = nullptr;
            } else {
                put_expr(o, "angle", t.angle);
                o["angle_value"] = t.angle_value;
            }
            if (t.at_zero) {
                o["K"] = "oo";
                o["K_value"] = nullptr;
                o["K_magnitude"] = "oo";
                o["K_magnitude_value"] = nullptr;
            } else {
                bool realK = t.kind != point_kind::off;
                o["K"] = realK ? json(text(t.K)) : json(nullptr);
                o["K_value"] = realK ? json(t.K_value) : json(nullptr);
                put_expr(o, "K_magnitude", t.K_magnitude);
                o["K_magnitude_value"] = t.K_magnitude_value;
            }
            json cl = json::array();
            for (const auto& z : t.closed_loop_poles) cl.push_back(complex_value(z));
            o["closed_loop_poles"] = cl;
            j["at"] = o;
        }
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }

    report rep;
    rep.title = pos ? "Root locus" : "Complementary root locus (" + core::math(lf.gain_name + " < 0", core::latex_name(lf.gain_name) + " < 0") + ")";
    math_line head;
    head.note("G(s)H(s)", "G(s)H(s)").eq() << r.headline;
    math_line ch;
    ch.note("characteristic equation: ", "\\text{characteristic equation: }") << r.characteristic;
    ch.note(" = 0", " = 0");
    rep.display({head, ch});
    std::vector<field> f;
    f.push_back({"poles", list_line(r.poles)});
    f.push_back({"zeros", list_line(r.zeros)});
    f.push_back({"branches", text_line(std::to_string(r.n) + " (" +
                                       core::math("n - m = " + std::to_string(r.n - r.m),
                                                  "n - m = " + std::to_string(r.n - r.m)) +
                                       " to infinity)")});
    math_line seg;
    if (r.segments.empty()) seg.note("none", "\\text{none}");
    for (size_t i = 0; i < r.segments.size(); ++i) {
        const auto& g = r.segments[i];
        if (i) seg.note(", ", ",\\ ");
        if (g.lower_infinite)
            seg.note("(-oo", "(-\\infty");
        else
            seg.note("[", "[") << locus::short_floats(g.lower);
        seg.note(", ", ", ");
        if (g.upper_infinite)
            seg.note("oo)", "\\infty)");
        else
            seg << locus::short_floats(g.upper), seg.note("]", "]");
    }
    f.push_back({"real-axis segments", seg});
    if (r.asymptotes.count > 0) {
        math_line a;
        for (size_t i = 0; i < r.asymptotes.angles.size(); ++i) {
            if (i) a.note(", ", ",\\ ");
            a << r.asymptotes.angles[i];
            a.note(" deg", "^\\circ");
        }
        f.push_back({"asymptote angles", a});
        f.push_back({"centroid", expr_line(r.asymptotes.centroid)});
    } else {
        f.push_back({"asymptotes", text_line("none (" + core::math("n = m", "n = m") + ")")});
    }
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);

    std::string kn = lf.gain_name, kl = core::latex_name(kn);
    std::string jw = core::math("jw", "j\\omega");
    if (!r.breaks.points.empty()) {
        table t;
        t.caption = "Break points (" + core::math("d" + kn + "/ds = 0", "d" + kl + "/ds = 0") + ")";
        t.header = {core::math("s", "s"), approx_header(), core::math_name(kn), approx_header(), "where"};
        for (const auto& b : r.breaks.points) {
            bool k_exact = b.K_exact && b.kind != point_kind::off;
            t.rows.push_back({expr_line(locus::short_floats(b.s.value)), decimal_line(b.s.value, b.s.approx, b.s.exact),
                              expr_line(locus::short_floats(b.K)), decimal_line(b.K, b.K_value, k_exact),
                              text_line(kind_text(b.kind, pos, kn))});
        }
        drop_empty_columns(t);
        rep.add_table(t);
    }
    {
        table t;
        t.caption = "Crossings of the " + jw + " axis";
        t.header = {core::math_name("omega"), approx_header(), core::math_name(kn), approx_header(), "where"};
        for (const auto& c : r.jw.crossings)
            t.rows.push_back({expr_line(locus::short_floats(c.omega)), decimal_line(c.omega, c.omega_value, c.exact),
                              expr_line(locus::short_floats(c.K)), decimal_line(c.K, c.K_value, c.exact),
                              text_line(c.on_locus ? "the locus crosses here" : "the other locus")});
        drop_empty_columns(t);
        if (!t.rows.empty())
            rep.add_table(t);
        else
            rep.paragraph(r.jw.whole_axis ? "The locus runs along the " + jw + " axis."
                                          : "The locus does not cross the " + jw + " axis.");
    }
    for (int pass = 0; pass < 2; ++pass) {
        const auto& list = pass == 0 ? r.departures : r.arrivals;
        if (list.empty()) continue;
        table t;
        t.caption = pass == 0 ? "Departure angles" : "Arrival angles";
        t.header = {pass == 0 ? "pole" : "zero", "angle (" + core::math("deg", "{}^\\circ") + ")"};
        for (const auto& a : list) {
            math_line m;
            m << locus::short_floats(a.angle);
            if (!GiNaC::is_a<GiNaC::numeric>(a.angle))
                m.note("  (" + fixed(a.angle_value, 4) + ")",
                       "\\ (" + fixed(a.angle_value, 4) + ")");
            t.rows.push_back({expr_line(locus::short_floats(a.at.value)), m});
        }
        rep.add_table(t);
    }
    if (r.traced) {
        const auto& tr = r.trace;
        table t;
        t.caption = "Branches (traced for " + core::math_name(kn) + " from 0 to " +
                    core::math(short_number(r.sign * tr.gain_end), short_number(r.sign * tr.gain_end)) +
                    ", " + std::to_string(tr.gains.size() - 1) +
                    " steps; " + core::code("--format csv") + " gives the points)";
        t.header = {"from", "to"};
        for (const auto& b : tr.branches) {
            math_line to;
            if (b.to_zero >= 0)
                to << locus::short_floats(nth_value(r.zeros, b.to_zero));
            else if (b.to_infinity)
                to.note("oo along " + fixed(b.asymptote_angle, 4) + " deg",
                        "\\infty \\text{ along } {" + fixed(b.asymptote_angle, 4) + "}^\\circ");
            else
                to.note("(unsettled)", "\\text{(unsettled)}");
            if (b.through_infinity)
                to.note("  (through oo at " + kn + " = " +
                            core::format_double(r.sign * tr.infinity_gain) + ")",
                        "\\ (\\text{through } \\infty \\text{ at } " + core::latex_name(kn) +
                            " = " + core::format_double(r.sign * tr.infinity_gain) + ")");
            t.rows.push_back({expr_line(locus::short_floats(nth_value(r.poles, b.from_pole))), to});
        }
        rep.add_table(t);
    }
    if (r.at) {
        const auto& t = *r.at;
        std::vector<field> af;
        af.push_back({core::math("s0", "s_0"), expr_line(t.s0)});
        if (t.at_pole) {
            af.push_back({"on the locus", text_line("yes: an open-loop pole (" + core::math(kn + " = 0", kl + " = 0") + ")")});
        } else if (t.at_zero) {
            af.push_back({"on the locus", text_line("yes: an open-loop zero (" + core::math(kn + " -> oo", kl + " \\to \\infty") + ")")});
        } else {
            math_line a;
            a << t.angle;
            a.note(" deg", "^\\circ");
            if (!GiNaC::is_a<GiNaC::numeric>(t.angle))
                a.note("  (" + fixed(t.angle_value, 4) + " deg)",
                       "\\ (" + fixed(t.angle_value, 4) + "^\\circ)");
            af.push_back({"angle of " + core::math("G(s0)", "G(s_0)"), a});
            af.push_back({"on the locus",
                          text_line(t.on_locus                  ? "yes (angle criterion)"
                                    : t.kind == point_kind::off ? "no"
                                                                : "no (on the other locus)")});
            af.push_back({core::math("|" + kn + "|", "|" + kl + "|") + " by the magnitude criterion",
                          value_line(t.K_magnitude, t.K_magnitude_value, t.exact)});
            if (t.kind != point_kind::off) af.push_back({core::math_name(kn), value_line(t.K, t.K_value, t.exact)});
        }
        rep.paragraph("Test point:");
        rep.fields(af);
    }
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
