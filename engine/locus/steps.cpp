#include "locus/steps.h"

#include "core/context.h"
#include "core/print.h"
#include "core/prose.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sdomain::locus {

using core::math;
using core::math_line;
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

// Degrees with four decimals ("144.7356", "90").
std::string deg(double a) { return core::format_fixed(a, 4); }

std::string num(double x) { return core::format_significant(x, 6); }

// 60 deg, -60 deg; in LaTeX braced, so a minus after words reads as a sign ({-60}^\circ)
math_line& degrees(math_line& l, const std::string& value) {
    return l.note(value + " deg", "{" + value + "}^\\circ");
}

// Inline degrees in prose: 180 deg / 180°.
std::string deg_math(const std::string& value) {
    return math(value + " deg", value + "^\\circ");
}

// "  (~ -0.4226)" after an exact value that is not rational.
void approx_note(math_line& l, const ex& e, std::complex<double> v) {
    if (is_a<numeric>(e)) return;
    std::string t = v.imag() == 0 ? num(v.real())
                                  : num(v.real()) + (v.imag() < 0 ? " - " : " + ") +
                                        num(std::abs(v.imag())) + "j";
    l.note("  (~ " + t + ")", "\\quad(\\approx " + t + ")");
}

// The names every step uses: the gain K (its text and LaTeX spellings) and whether this is
// the root locus (K > 0) or the complementary one.
struct names {
    std::string kn, kl; ///< the gain: K / K
    bool pos = true;
    int eff = 1; ///< the sign the angle criterion works with (rules.h: effective_sign)

    std::string K() const { return math(kn, kl); }
    /// "K > 0" with the gain's name
    std::string K_rel(const std::string& rel, const std::string& rel_latex,
                      const std::string& rhs, const std::string& rhs_latex) const {
        return math(kn + " " + rel + " " + rhs, kl + " " + rel_latex + " " + rhs_latex);
    }
    std::string infinity() const {
        return pos ? K_rel("->", "\\to", "oo", "\\infty") : K_rel("->", "\\to", "-oo", "-\\infty");
    }
    /// K*B(s) in a formula
    /// A(s) + K*B(s), followed by `tail` (" = 0") in the same piece
    std::string KB(const std::string& tail = "") const {
        return math("A(s) + " + kn + "*B(s)" + tail, "A(s) + " + kl + " B(s)" + tail);
    }
};

void characteristic_step(root_locus& r, const names& nm) {
    const ex& s = r.s;
    ex Ae = r.loop.A.to_expr(s), Be = r.loop.B.to_expr(s);
    core::step& st = r.steps.add(
        "Characteristic equation",
        "The closed-loop poles are the roots of " + math("1 + G(s)H(s) = 0", "1 + G(s)H(s) = 0") +
            ". With the open loop " +
            math(nm.kn + "*B(s)/A(s)", nm.kl + " B(s)/A(s)") + " this is " + nm.KB(" = 0") + "; the root locus is the set of its roots as " + nm.K() +
            (nm.pos ? " goes from 0 to " + math("oo", "\\infty") + "."
                    : " goes from 0 to " + math("-oo", "-\\infty") +
                          " (the complementary root locus)."));
    math_line l;
    l.note("1 + ", "1 + ") << headline_loop(r);
    l.note(" = 0", " = 0");
    st.math.push_back(l);
    math_line c;
    c.note("A(s) + " + nm.kn + "*B(s)", "A(s) + " + nm.kl + " B(s)").eq() << Ae + r.loop.gain * Be;
    c.note(" = 0", " = 0");
    st.math.push_back(c);
}

// poles: 0, -1, -2 (a multiple one as "-1 (x2)")
math_line& point_list(math_line& l, const std::vector<algebraic_point>& pts) {
    if (pts.empty()) l.note("none", "\\text{none}");
    for (size_t i = 0; i < pts.size(); ++i) {
        if (i) l.note(", ", ",\\ ");
        shown_point(l, pts[i]);
        if (pts[i].multiplicity > 1)
            l.note(" (x" + std::to_string(pts[i].multiplicity) + ")",
                   "\\ (\\times " + std::to_string(pts[i].multiplicity) + ")");
    }
    return l;
}

void poles_zeros_step(root_locus& r, const names& nm) {
    const ex& s = r.s;
    core::step& st =
        r.steps.add("Open-loop poles and zeros",
                    "The branches start at the open-loop poles (" +
                        nm.K_rel("=", "=", "0", "0") +
                        ") and end at the open-loop zeros or at infinity (" + nm.infinity() + ").");
    math_line a;
    a.note("A(s)", "A(s)").eq() << factored_expr(r.loop.A.leading(), factors_of(r.poles), s);
    st.math.push_back(a);
    // a long list goes on as many lines as it needs, three poles a line
    for (size_t from = 0; from < std::max<size_t>(r.poles.size(), 1); from += 3) {
        std::vector<algebraic_point> part(
            r.poles.begin() + static_cast<long>(std::min(from, r.poles.size())),
            r.poles.begin() + static_cast<long>(std::min(from + 3, r.poles.size())));
        math_line p;
        if (from == 0)
            p.note("poles: ", "\\text{poles: }");
        else
            p.note("       ", "\\phantom{\\text{poles: }}");
        point_list(p, part);
        if (from + 3 < r.poles.size()) p.note(",", ",");
        st.math.push_back(p);
    }
    math_line b;
    b.note("B(s)", "B(s)").eq() << factored_expr(r.loop.B.leading(), factors_of(r.zeros), s);
    st.math.push_back(b);
    math_line z;
    point_list(z.note("zeros: ", "\\text{zeros: }"), r.zeros);
    st.math.push_back(z);
    math_line nmline;
    std::string n = std::to_string(r.n), m = std::to_string(r.m), d = std::to_string(r.n - r.m);
    nmline.note("n = " + n + ", m = " + m + ": " + n + " branches, n - m = " + d +
                    " of them go to infinity",
                "n = " + n + ",\\ m = " + m + ":\\ " + n + "\\text{ branches, } n - m = " + d +
                    "\\text{ of them go to infinity}");
    st.math.push_back(nmline);
}

void segments_step(root_locus& r, const names& nm) {
    std::string rule = nm.eff > 0 ? "odd" : "even";
    std::string why =
        nm.eff > 0 ? ""
                   : (nm.pos ? " (B(s) has a negative leading coefficient, so the angle criterion "
                               "asks for " +
                                   deg_math("0") + ": the count is even)"
                             : " (" + nm.K_rel("<", "<", "0", "0") +
                                   ": the angle criterion asks for " + deg_math("0") +
                                   ", so the count is even)");
    core::step& st = r.steps.add(
        "Rule 3: real-axis segments",
        "A point on the real axis lies on the locus if the number of open-loop poles plus zeros "
        "on the real axis to the right of this point is " +
            rule + why + ".");
    math_line l;
    if (r.segments.empty()) l.note("no part of the real axis", "\\text{no part of the real axis}");
    for (size_t i = 0; i < r.segments.size(); ++i) {
        const auto& g = r.segments[i];
        if (i) l.note(", ", ",\\ ");
        if (g.lower_infinite)
            l.note("(-oo, ", "(-\\infty, ");
        else
            l.note("[", "[") << short_floats(g.lower), l.note(", ", ", ");
        if (g.upper_infinite)
            l.note("oo)", "\\infty)");
        else
            l << short_floats(g.upper), l.note("]", "]");
    }
    st.math.push_back(l);
}

// A sum of poles or zeros inside the centroid's fraction: parenthesised when it is
// negative or a sum ((-3 - (-2))/1), bare otherwise (-3 - 0).
math_line& sum_term(math_line& l, const ex& e) {
    bool wrap = is_a<GiNaC::add>(e) || (is_a<numeric>(e) && ex_to<numeric>(e).is_negative());
    if (wrap) l.note("(", "\\left(");
    l << e;
    if (wrap) l.note(")", "\\right)");
    return l;
}

void asymptotes_step(root_locus& r, const names& nm) {
    const auto& as = r.asymptotes;
    if (as.count == 0) {
        r.steps.add("Rules 4 and 5: asymptotes",
                    math("n = m", "n = m") +
                        ": no branch goes to infinity, so there are no asymptotes.");
        return;
    }
    core::step& st = r.steps.add(
        "Rules 4 and 5: asymptotes",
        "The " + math("n - m", "n - m") +
            " branches that tend to infinity do so along straight-line asymptotes at the angles " +
            math("phi_A", "\\phi_A") + " below, which cross the real axis at the centroid " +
            math("sigma_A", "\\sigma_A") + ".");
    math_line l;
    std::string q = std::to_string(as.count);
    if (nm.eff > 0)
        l.note("phi_A = (2k + 1)*180 deg/" + q, "\\phi_A = \\frac{(2k+1)\\,180^\\circ}{" + q + "}");
    else
        l.note("phi_A = k*360 deg/" + q, "\\phi_A = \\frac{k\\,360^\\circ}{" + q + "}");
    l.eq();
    for (size_t i = 0; i < as.angles.size(); ++i) {
        if (i) l.note(", ", ",\\ ");
        l << as.angles[i];
        l.note(" deg", "^\\circ");
    }
    st.math.push_back(l);
    math_line c;
    c.note("sigma_A = (sum of poles - sum of zeros)/(n - m)",
           "\\sigma_A = \\frac{\\sum p_j - \\sum z_i}{n - m}")
        .eq();
    c.note("(", "\\frac{") << as.pole_sum;
    c.note(" - ", " - ");
    sum_term(c, as.zero_sum);
    c.note(")/" + q, "}{" + q + "}").eq() << as.centroid;
    st.math.push_back(c);
}

void break_point_line(core::step& st, const break_point& bp, const names& nm) {
    // two lines, s and then K, so that neither runs off the page
    math_line at;
    at.note("s", "s").eq() << short_floats(bp.s.value);
    approx_note(at, bp.s.value, bp.s.approx);
    st.math.push_back(at);
    math_line l;
    l.note(nm.kn, nm.kl).eq() << short_floats(bp.K);
    if (bp.kind != point_kind::off) approx_note(l, bp.K, bp.K_value);
    switch (bp.kind) {
    case point_kind::locus:
        l.note("  > 0: on the root locus", " > 0:\\ \\text{on the root locus}");
        break;
    case point_kind::complementary:
        l.note("  < 0: on the complementary root locus",
               " < 0:\\ \\text{on the complementary root locus}");
        break;
    case point_kind::pole:
        l.note("  (a multiple open-loop pole: the branches break away at K = 0)",
               "\\ (\\text{a multiple open-loop pole: the branches break away at } " + nm.kl +
                   " = 0)");
        break;
    case point_kind::off:
        l.note("  (complex: not on a locus)", "\\ (\\text{complex: not on a locus})");
        break;
    }
    st.math.push_back(l);
}

void breaks_step(root_locus& r, const names& nm) {
    const ex& s = r.s;
    ex Ae = r.loop.A.to_expr(s), Be = r.loop.B.to_expr(s);
    const std::string& kn = nm.kn;
    const std::string& kl = nm.kl;
    core::step& st = r.steps.add(
        "Rule 6: break points",
        "Break points (points where multiple roots of the characteristic equation occur) are "
        "solutions of " +
            math("d" + kn + "/ds = 0", "d" + kl + "/ds = 0") + ". From " + nm.KB(" = 0") + ", " +
            math(kn + " = -A(s)/B(s)", kl + " = -A(s)/B(s)") + " and " +
            math("d" + kn + "/ds = -(B(s)A'(s) - B'(s)A(s))/B(s)^2",
                 "d" + kl + "/ds = -\\bigl(B(s)A'(s) - B'(s)A(s)\\bigr)/B(s)^2") +
            ", so " + math("B(s)A'(s) - B'(s)A(s) = 0", "B(s)A'(s) - B'(s)A(s) = 0") +
            ". The gain at each root tells where it lies: " + nm.K_rel(">", ">", "0", "0") +
            " on the root locus, " + nm.K_rel("<", "<", "0", "0") +
            " on the complementary locus, complex on neither.");
    math_line k;
    k.note(kn + " = -A(s)/B(s)", kl + " = -\\frac{A(s)}{B(s)}").eq();
    if (r.loop.B.degree() == 0)
        k << GiNaC::expand(-Ae / Be);
    else
        k.note("-", "-").frac(Ae, Be);
    st.math.push_back(k);
    ex D = r.breaks.derivative_numerator.to_expr(s);
    math_line dk;
    dk.note("d" + kn + "/ds", "\\frac{d" + kl + "}{ds}").eq();
    if (r.loop.B.degree() == 0)
        dk << GiNaC::expand(-D / (Be * Be));
    else
        dk.note("-", "-").frac(D, GiNaC::pow(Be, 2));
    dk.note(" = 0", " = 0");
    st.math.push_back(dk);
    math_line e;
    e.note("B(s)A'(s) - B'(s)A(s)", "B(s)A'(s) - B'(s)A(s)").eq() << D;
    ex f = factored_expr(r.breaks.derivative_numerator.leading(), r.breaks.factors, s);
    if (!f.is_equal(D)) e.eq() << f;
    e.note(" = 0", " = 0");
    st.math.push_back(e);
    for (const auto& bp : r.breaks.points) break_point_line(st, bp, nm);
    if (r.breaks.points.empty()) {
        math_line l;
        l.note("no real or complex roots: no break points", "\\text{no break points}");
        st.math.push_back(l);
    }
}

// (j*omega)^3 + 3*(j*omega)^2 + 2*(j*omega) + K: the substitution as the course writes it.
math_line jw_substitution(const root_locus& r, const std::string& w_name) {
    const ex& K = r.loop.gain;
    math_line sub;
    bool first = true;
    for (int k = std::max(r.loop.A.degree(), r.loop.B.degree()); k >= 0; --k) {
        ex c = GiNaC::expand(r.loop.A.coeff(k) + K * r.loop.B.coeff(k));
        if (c.is_zero()) continue;
        bool neg = is_a<numeric>(c) && ex_to<numeric>(c).is_negative();
        if (neg) c = -c;
        if (!first || neg)
            sub.note(neg ? (first ? "-" : " - ") : " + ", neg ? (first ? "-" : " - ") : " + ");
        first = false;
        bool one = c.is_equal(1) && k > 0;
        if (!one) {
            bool paren = is_a<GiNaC::add>(c);
            if (paren) sub.note("(", "\\left(");
            sub << c;
            if (paren) sub.note(")", "\\right)");
            if (k > 0) sub.note("*", " ");
        }
        if (k == 1)
            sub.note("(j*" + w_name + ")", "(j\\omega)");
        else if (k > 1)
            sub.note("(j*" + w_name + ")^" + std::to_string(k),
                     "(j\\omega)^{" + std::to_string(k) + "}");
    }
    return sub;
}

void jw_crossing_lines(core::step& st, const root_locus& r, const names& nm,
                       const std::string& w_name) {
    if (r.loop.A.coeff(0).is_zero()) {
        math_line x;
        x.note(w_name + " = 0,  " + nm.kn +
                   " = 0  (the open-loop pole at s = 0: a branch starts there)",
               "\\omega = 0,\\quad " + nm.kl + " = 0\\ (\\text{the open-loop pole at } s = 0)");
        st.math.push_back(x);
    }
    for (const auto& c : r.jw.crossings) {
        math_line x;
        // two lines, omega and then K, so that neither runs off the page
        math_line wl;
        wl.note(w_name, "\\omega").eq() << short_floats(c.omega);
        approx_note(wl, c.omega, c.omega_value);
        st.math.push_back(wl);
        x.note(nm.kn, nm.kl).eq() << short_floats(c.K);
        approx_note(x, c.K, c.K_value);
        bool positive = c.on_locus == nm.pos;
        std::string where = c.on_locus ? (nm.pos ? "the locus crosses here"
                                                 : "the complementary locus crosses here")
                                       : (nm.pos ? "complementary locus" : "the root locus");
        x.note("  (" + nm.kn + (positive ? " > 0: " : " < 0: ") + where + ")",
               "\\ (" + nm.kl + (positive ? " > 0" : " < 0") + ":\\ \\text{" + where + "})");
        st.math.push_back(x);
    }
    if (r.jw.crossings.empty()) {
        math_line x;
        x.note(r.jw.whole_axis ? "the locus runs along the jw axis" : "no crossings",
               r.jw.whole_axis ? "\\text{the locus runs along the } j\\omega \\text{ axis}"
                               : "\\text{no crossings}");
        st.math.push_back(x);
    }
}

void jw_step(root_locus& r, const names& nm, core::context& ctx) {
    const ex& K = r.loop.gain;
    std::string w_name = nm.kn == "omega" ? "w" : "omega";
    std::string jw = math("jw", "j\\omega");
    core::step& st = r.steps.add(
        "Crossings of the " + jw + " axis",
        "Substitute " + math("s = j*" + w_name, "s = j\\omega") +
            " in the characteristic equation and set its real and imaginary parts to zero; the "
            "solutions " +
            math(w_name + " > 0", "\\omega > 0") + " (and " + math(w_name + " = 0", "\\omega = 0") +
            ", a root through the origin) with their gains are the crossings.");
    ex w = ctx.parameter(w_name);
    ex u = GiNaC::pow(w, 2);
    ex re = GiNaC::expand(r.jw.RA.to_expr(u) + K * r.jw.RB.to_expr(u));
    ex im = GiNaC::expand(w * (r.jw.IA.to_expr(u) + K * r.jw.IB.to_expr(u)));
    // A(jw) + K B(jw) = (jw)^3 + 3 (jw)^2 + 2 (jw) + K, then = (...) + j(...) = 0: each
    // on its own line under the same short left side
    auto lhs = [&](math_line& m) {
        return m.note("A(j*" + w_name + ") + " + nm.kn + "*B(j*" + w_name + ")",
                      "A(j\\omega) + " + nm.kl + " B(j\\omega)").eq();
    };
    math_line sub;
    lhs(sub);
    math_line powers = jw_substitution(r, w_name);
    sub.pieces.insert(sub.pieces.end(), powers.pieces.begin(), powers.pieces.end());
    st.math.push_back(sub);
    math_line l;
    lhs(l);
    l.note("(", "\\left(") << re;
    l.note(") + j*(", "\\right) + j\\left(") << im;
    l.note(") = 0", "\\right) = 0");
    st.math.push_back(l);
    // each part on its own line, the formula first (short left sides align well)
    math_line lr, li;
    (lr << re).note(" = 0   (real part)", " = 0\\quad (\\text{real part})");
    (li << im).note(" = 0   (imaginary part)", " = 0\\quad (\\text{imaginary part})");
    st.math.push_back(lr);
    st.math.push_back(li);
    if (r.loop.B.degree() > 0 && !r.jw.whole_axis) {
        math_line el;
        ex E = GiNaC::expand(w * r.jw.eliminant.to_expr(u));
        el << E;
        ex fe = w * factored_expr(r.jw.eliminant.leading(), r.jw.eliminant_factors, u);
        if (!fe.is_equal(E)) el.eq() << fe;
        el.note(" = 0   (" + nm.kn + " eliminated)",
                " = 0\\quad (" + nm.kl + "\\text{ eliminated})");
        st.math.push_back(el);
    }
    jw_crossing_lines(st, r, nm, w_name);
}

// phi = 54.7356 deg - 90 deg = -35.2644 deg: the angles from the zeros added, those from
// the other poles subtracted (at a zero the other way round), each as often as its multiplicity.
math_line net_angle_line(const angle_rule& a, bool dep) {
    math_line p;
    p.note("phi = ", "\\phi = ");
    bool first = true;
    for (const auto& t : a.terms) {
        bool plus = t.is_zero == dep;
        for (int k = 0; k < t.multiplicity; ++k) {
            double v = plus ? t.angle : -t.angle;
            std::string mag = deg(std::abs(v));
            if (first)
                p.note(v < 0 ? "-" : "", v < 0 ? "-" : "");
            else
                p.note(v < 0 ? " - " : " + ", v < 0 ? " - " : " + ");
            degrees(p, mag);
            first = false;
        }
    }
    int count = 0;
    for (const auto& t : a.terms) count += t.multiplicity;
    if (count != 1) {
        if (count > 1) p.eq();
        degrees(p, deg(a.net));
    }
    return p;
}

void angle_lines(core::step& st, const angle_rule& a, bool dep, const std::string& base) {
    math_line h;
    h.note(dep ? "at the pole p = " : "at the zero z = ",
           dep ? "\\text{at the pole } p = " : "\\text{at the zero } z = ")
        << short_floats(a.at.value);
    st.math.push_back(h);
    for (const auto& t : a.terms) {
        // angle(1 + j*sqrt(2)) = 54.7356 deg   (from the zero -2): the vector first, so
        // that the left sides stay short
        math_line l;
        l.note("angle(", "\\angle\\left(") << short_floats(GiNaC::expand(a.at.value - t.from));
        degrees(l.note(") = ", "\\right) = "), deg(t.angle));
        if (t.multiplicity > 1)
            l.note(" (x" + std::to_string(t.multiplicity) + ")",
                   "\\ (\\times " + std::to_string(t.multiplicity) + ")");
        l.note(t.is_zero ? "   (from the zero " : "   (from the pole ",
               t.is_zero ? "\\quad (\\text{from the zero } " : "\\quad (\\text{from the pole } ")
            << short_floats(t.from);
        l.note(")", ")");
        st.math.push_back(l);
    }
    st.math.push_back(net_angle_line(a, dep));
    // theta = 180 deg + phi = 180 deg - 35.2644 deg = 144.7356 deg, brought into
    // (-180, 180]; then the exact angle where it is not a number
    int k = a.at.multiplicity;
    double raw = std::stod(base) + a.net;
    math_line th;
    th.note(k > 1 ? std::to_string(k) + "*theta" : "theta",
            k > 1 ? std::to_string(k) + "\\theta" : "\\theta");
    degrees(th.eq(), base).note(" + phi", " + \\phi").eq();
    degrees(th, base).note(a.net < 0 ? " - " : " + ", a.net < 0 ? " - " : " + ");
    degrees(th, deg(std::abs(a.net)));
    if (k == 1) {
        bool wraps = std::abs(raw - a.angle_value) > 1e-9;
        if (wraps) degrees(th.eq(), deg(raw));
        degrees(th.eq(), deg(a.angle_value));
        if (wraps) th.note(" (mod 360 deg)", "\\pmod{360^\\circ}");
    } else {
        degrees(th.eq(), deg(raw));
        th.note(" (mod 360 deg): theta", "\\pmod{360^\\circ}:\\ \\theta");
        degrees(th.eq(), deg(a.angle_value));
    }
    st.math.push_back(th);
    if (!is_a<numeric>(a.angle)) {
        math_line exact;
        bool sum = !is_a<numeric>(a.angle) && !is_a<GiNaC::symbol>(a.angle);
        exact.note("exactly: theta", "\\text{exactly: } \\theta").eq();
        if (sum) exact.note("(", "\\left(");
        exact << a.angle;
        exact.note(sum ? ") deg" : " deg", sum ? "\\right)^\\circ" : "^\\circ");
        st.math.push_back(exact);
    }
}

void angles_steps(root_locus& r, const names& nm) {
    std::string base = nm.eff > 0 ? "180" : "0";
    std::string phi = math("phi", "\\phi");
    std::string rule = math("theta = " + base + " deg + phi (mod 360 deg)",
                            "\\theta = " + base + "^\\circ + \\phi \\pmod{360^\\circ}");
    std::string multiple = " A root of multiplicity " + math("k", "k") + " has " + math("k", "k") +
                           " branches: " +
                           math("k*theta = " + base + " deg + phi + q*360 deg (q = 0, ..., k - 1)",
                                "k\\theta = " + base + "^\\circ + \\phi + q \\cdot 360^\\circ\\ "
                                                       "(q = 0, \\dots, k - 1)") +
                           ".";
    for (int pass = 0; pass < 2; ++pass) {
        const auto& list = pass == 0 ? r.departures : r.arrivals;
        if (list.empty()) continue;
        bool dep = pass == 0;
        bool any_multiple = false;
        for (const auto& a : list) any_multiple = any_multiple || a.at.multiplicity > 1;
        core::step& st = r.steps.add(
            dep ? "Rule 7: departure angles" : "Rule 7: arrival angles",
            (dep ? "Take a test point close to the complex pole " + math("p", "p") +
                       ": the other poles and the zeros contribute the angles of the vectors "
                       "from them to " +
                       math("p", "p") + ". The angle criterion gives the angle of departure " +
                       rule + ", where " + phi +
                       " is the sum of the angles from the zeros minus the sum of the angles "
                       "from the other poles."
                 : "At a complex zero " + math("z", "z") +
                       " the same argument gives the angle of arrival " + rule + ", where " + phi +
                       " is the sum of the angles from the poles minus the sum of the angles "
                       "from the other zeros.") +
                (any_multiple ? multiple : ""));
        for (const auto& a : list) {
            if (a.branch == 0) {
                angle_lines(st, a, dep, base);
                continue;
            }
            math_line l;
            l.note("theta", "\\theta").eq() << short_floats(a.angle);
            degrees(l.note("  = ", " = "), deg(a.angle_value));
            l.note("  (branch " + std::to_string(a.branch + 1) + ")",
                   "\\ (\\text{branch } " + std::to_string(a.branch + 1) + ")");
            st.math.push_back(l);
        }
    }
}

ex nth_value(const std::vector<algebraic_point>& pts, int k) {
    for (const auto& p : pts) {
        if (k < p.multiplicity) return p.value;
        k -= p.multiplicity;
    }
    return 0;
}

void branches_step(root_locus& r, const names& nm) {
    const auto& tr = r.trace;
    core::step& st = r.steps.add(
        "Branches", "Each branch starts at an open-loop pole (" + nm.K_rel("=", "=", "0", "0") +
                        ") and ends at an open-loop zero or goes to infinity along an asymptote "
                        "(" +
                        nm.infinity() + "); traced for " + nm.K() + " from 0 to " +
                        math(num(r.sign * tr.gain_end), num(r.sign * tr.gain_end)) + ":");
    for (const auto& b : tr.branches) {
        math_line l;
        l.note("from ", "\\text{from } ") << short_floats(nth_value(r.poles, b.from_pole));
        if (b.to_zero >= 0) {
            l.note(" to the zero ", "\\text{ to the zero } ") << short_floats(nth_value(r.zeros, b.to_zero));
        } else if (b.to_infinity) {
            degrees(l.note(" to infinity along the asymptote at ",
                           "\\text{ to infinity along the asymptote at } "),
                    deg(b.asymptote_angle));
        } else {
            l.note(" (not settled at the end of the range)",
                   "\\ (\\text{not settled at the end of the range})");
        }
        if (b.through_infinity)
            l.note(" (through infinity at " + nm.kn + " = " + num(r.sign * tr.infinity_gain) + ")",
                   "\\ (\\text{through infinity at } " + nm.kl + " = " +
                       num(r.sign * tr.infinity_gain) + ")");
        st.math.push_back(l);
    }
    r.steps.add_proof("Tracing the branches",
                      "The roots of " + nm.KB() + " are computed numerically in " +
                          std::to_string(tr.gains.size() - 1) +
                          " adaptive gain steps (finer where the roots move fast, as near break "
                          "points); each step's roots are matched to the previous step's by "
                          "minimum-cost assignment, so branches never swap.");
}

void criteria_step(root_locus& r, const names& nm) {
    const point_test& t = *r.at;
    std::string s0 = math("s0", "s_0");
    core::step& st = r.steps.add(
        "Angle and magnitude criteria at " + s0,
        s0 + " is on the locus when the angle of " + math("G(s0)", "G(s_0)") + " is " +
            (nm.pos ? math("180 deg (2k + 1)", "180^\\circ (2k + 1)")
                    : math("0 deg (mod 360 deg)", "0^\\circ \\pmod{360^\\circ}")) +
            " (angle criterion); the gain there follows from " +
            math("|G(s0)| = 1", "|G(s_0)| = 1") + " (magnitude criterion).");
    math_line h;
    h.note("s0", "s_0").eq() << t.s0;
    st.math.push_back(h);
    if (t.at_pole || t.at_zero) {
        math_line l;
        l.note(t.at_pole ? "s0 is an open-loop pole: the locus starts there (" + nm.kn + " = 0)"
                         : "s0 is an open-loop zero: a branch ends there (" + nm.kn + " -> oo)",
               t.at_pole ? "s_0 \\text{ is an open-loop pole: } " + nm.kl + " = 0"
                         : "s_0 \\text{ is an open-loop zero: } " + nm.kl + " \\to \\infty");
        st.math.push_back(l);
        return;
    }
    double sum = 0;
    for (const auto& x : t.terms) sum += (x.is_zero ? 1 : -1) * x.multiplicity * x.angle;
    math_line a;
    a.note("angle G(s0) = sum angle(s0 - z_i) - sum angle(s0 - p_j)",
           "\\angle G(s_0) = \\sum \\angle(s_0 - z_i) - \\sum \\angle(s_0 - p_j)");
    degrees(a.eq(), deg(sum));
    if (std::abs(sum - t.angle_value) > 1e-9)
        degrees(a.note(" = ", " \\equiv "), deg(t.angle_value));
    a.note(t.on_locus ? "  : on the locus" : "  : not on the locus",
           t.on_locus ? "\\ \\text{on the locus}" : "\\ \\text{not on the locus}");
    st.math.push_back(a);
    math_line m;
    m.note("|" + nm.kn + "| = |A(s0)|/|B(s0)|", "|" + nm.kl + "| = \\frac{|A(s_0)|}{|B(s_0)|}").eq()
        << t.K_magnitude;
    approx_note(m, t.K_magnitude, t.K_magnitude_value);
    st.math.push_back(m);
    // the course's form: |K| = prod |s0 - p_j| / (|b_m| prod |s0 - z_i|)
    double pp = 1, zz = 1;
    for (size_t i = 0; i < t.terms.size(); ++i)
        (t.terms[i].is_zero ? zz : pp) *= std::pow(t.lengths[i], t.terms[i].multiplicity);
    double bm = std::abs(r.loop.B.leading().to_double());
    math_line lm;
    lm.note("|" + nm.kn + "| = prod |s0 - p_j| / (|b_m| prod |s0 - z_i|) = " + num(pp) + "/(" +
                num(bm) + "*" + num(zz) + ") = " + num(pp / (bm * zz)),
            "|" + nm.kl + "| = \\frac{\\prod |s_0 - p_j|}{|b_m| \\prod |s_0 - z_i|} = \\frac{" +
                num(pp) + "}{" + num(bm) + " \\cdot " + num(zz) + "} = " + num(pp / (bm * zz)));
    st.math.push_back(lm);
}

} // namespace

namespace {

numeric six_digits(const numeric& x) {
    if (x.is_rational()) return x;
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", x.to_double());
    return numeric(buf);
}

struct cut_floats : GiNaC::map_function {
    ex operator()(const ex& e) override {
        if (is_a<numeric>(e)) {
            const numeric& x = ex_to<numeric>(e);
            if (x.is_rational()) return e;
            return six_digits(x.real()) + GiNaC::I * six_digits(x.imag());
        }
        return e.map(*this);
    }
};

} // namespace

ex short_floats(const ex& e) {
    cut_floats f;
    return f(e);
}

math_line& shown_point(math_line& l, const algebraic_point& p) {
    if (p.exact) return l << p.value;
    std::complex<double> v = p.approx;
    std::string t = num(v.real());
    if (v.imag() != 0) t = (v.real() == 0 ? "" : t + (v.imag() < 0 ? " - " : " + ")) +
                           num(v.real() == 0 ? v.imag() : std::abs(v.imag())) + "j";
    return l.note(t, t);
}

ex headline_loop(const root_locus& r) {
    const loop_form& lf = r.loop;
    if (lf.standard_form && lf.gain_in_input && lf.fixed.degree() == 0) return lf.input;
    return lf.gain * factored_expr(lf.B.leading(), factors_of(r.zeros), r.s) /
           factored_expr(lf.A.leading(), factors_of(r.poles), r.s);
}

void describe_locus(root_locus& r, core::context& ctx) {
    names nm;
    nm.kn = r.loop.gain_name;
    nm.kl = core::latex_name(nm.kn);
    nm.pos = r.sign > 0;
    nm.eff = effective_sign(r.loop.B, r.sign);
    characteristic_step(r, nm);
    poles_zeros_step(r, nm);
    segments_step(r, nm);
    asymptotes_step(r, nm);
    breaks_step(r, nm);
    jw_step(r, nm, ctx);
    angles_steps(r, nm);
    if (r.traced) branches_step(r, nm);
    if (r.at) criteria_step(r, nm);
}

} // namespace sdomain::locus
