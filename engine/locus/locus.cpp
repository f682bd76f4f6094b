#include "locus/locus.h"

#include "core/digits.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/poly.h"
#include "core/refusals.h"
#include "core/print.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace sdomain::locus {

using core::math_line;
using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

std::vector<double> to_doubles(const core::qpoly& p) {
    std::vector<double> out;
    for (const auto& c : p.coeffs()) out.push_back(c.to_double());
    return out;
}

std::vector<std::complex<double>> with_multiplicity(const std::vector<algebraic_point>& pts) {
    std::vector<std::complex<double>> out;
    for (const auto& p : pts)
        for (int k = 0; k < p.multiplicity; ++k) out.push_back(p.approx);
    return out;
}

// Degrees with four decimals ("144.7356", "90").
std::string deg(double a) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.4f", a);
    std::string s = buf;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

std::string num(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

math_line& degrees(math_line& l, const std::string& value) {
    return l.note(value + " deg", value + "^\\circ");
}

// "  (~ -0.4226)" after an exact value that is not rational.
void approx_note(math_line& l, const ex& e, std::complex<double> v) {
    if (is_a<numeric>(e)) return;
    std::string t = v.imag() == 0 ? num(v.real())
                                  : num(v.real()) + (v.imag() < 0 ? " - " : " + ") +
                                        num(std::abs(v.imag())) + "j";
    l.note("  (~ " + t + ")", "\\quad(\\approx " + t + ")");
}

// Features of the picture: poles, zeros, break points on a locus, jw crossings, centroid.
void frame(root_locus& r) {
    std::vector<std::complex<double>> pts = with_multiplicity(r.poles);
    for (const auto& z : r.zeros) pts.push_back(z.approx);
    for (const auto& b : r.breaks.points)
        if (b.kind != point_kind::off && std::abs(b.s.approx) < 1e12) pts.push_back(b.s.approx);
    for (const auto& c : r.jw.crossings)
        if (c.on_locus) {
            pts.push_back({0, c.omega_value});
            pts.push_back({0, -c.omega_value});
        }
    if (r.asymptotes.count > 0) pts.push_back(r.asymptotes.centroid_value);
    double xmin = pts[0].real(), xmax = xmin, ymin = pts[0].imag(), ymax = ymin;
    for (const auto& p : pts) {
        xmin = std::min(xmin, p.real());
        xmax = std::max(xmax, p.real());
        ymin = std::min(ymin, p.imag());
        ymax = std::max(ymax, p.imag());
    }
    std::complex<double> c(0.5 * (xmin + xmax), 0.5 * (ymin + ymax));
    double R = 0.5 * std::hypot(xmax - xmin, ymax - ymin);
    R = std::max(R, 0.25 * std::abs(c));
    if (!(R > 0)) R = 1;
    r.problem.center = c;
    r.problem.radius = R;
    double margin = 0.5 * R;
    r.view = {std::min(xmin, c.real() - R) - margin, std::max(xmax, c.real() + R) + margin,
              std::min(ymin, -R) - margin, std::max(ymax, R) + margin};
}

void describe(root_locus& r, core::context& ctx) {
    core::derivation& d = r.steps;
    const ex& s = ctx.s();
    const ex& K = r.loop.gain;
    const std::string& kn = r.loop.gain_name;
    ex Ae = r.loop.A.to_expr(s), Be = r.loop.B.to_expr(s);
    bool pos = r.sign > 0;
    int eff = effective_sign(r.loop.B, r.sign);

    {
        core::step& st =
            d.add("Characteristic equation",
                  "The closed-loop poles are the roots of 1 + G(s)H(s) = 0. With the open loop " +
                      kn + "*B(s)/A(s) this is A(s) + " + kn +
                      "*B(s) = 0; the root locus is the set of its "
                      "roots as " +
                      kn +
                      (pos ? " goes from 0 to oo."
                           : " goes from 0 to -oo (the complementary root locus)."));
        math_line l;
        l.note("1 + ", "1 + ").frac(K * Be, Ae).note(" = 0", " = 0");
        st.math.push_back(l);
        math_line c;
        c.note("f(s) = A(s) + " + kn + "*B(s)", "f(s) = A(s) + " + core::latex_name(kn) + " B(s)")
                .eq()
            << Ae + K * Be;
        c.note(" = 0", " = 0");
        st.math.push_back(c);
    }
    {
        core::step& st =
            d.add("Open-loop poles and zeros", "The branches start at the open-loop poles (" + kn +
                                                   " = 0) and end at the open-loop zeros or at "
                                                   "infinity (" +
                                                   kn + " -> " + (pos ? "oo" : "-oo") + ").");
        math_line a;
        a.note("A(s)", "A(s)").eq() << factored_expr(r.loop.A.leading(), factors_of(r.poles), s);
        st.math.push_back(a);
        math_line p;
        p.note("poles: ", "\\text{poles: }");
        for (size_t i = 0; i < r.poles.size(); ++i) {
            if (i) p.note(", ", ",\\ ");
            p << r.poles[i].value;
            if (r.poles[i].multiplicity > 1)
                p.note(" (x" + std::to_string(r.poles[i].multiplicity) + ")",
                       "\\ (\\times " + std::to_string(r.poles[i].multiplicity) + ")");
        }
        st.math.push_back(p);
        math_line b;
        b.note("B(s)", "B(s)").eq() << factored_expr(r.loop.B.leading(), factors_of(r.zeros), s);
        st.math.push_back(b);
        math_line z;
        z.note("zeros: ", "\\text{zeros: }");
        if (r.zeros.empty()) z.note("none", "\\text{none}");
        for (size_t i = 0; i < r.zeros.size(); ++i) {
            if (i) z.note(", ", ",\\ ");
            z << r.zeros[i].value;
            if (r.zeros[i].multiplicity > 1)
                z.note(" (x" + std::to_string(r.zeros[i].multiplicity) + ")",
                       "\\ (\\times " + std::to_string(r.zeros[i].multiplicity) + ")");
        }
        st.math.push_back(z);
        math_line nm;
        std::string t = "n = " + std::to_string(r.n) + ", m = " + std::to_string(r.m) + ": " +
                        std::to_string(r.n) + " branches, n - m = " + std::to_string(r.n - r.m) +
                        " of them go to infinity";
        nm.note(t, "n = " + std::to_string(r.n) + ",\\ m = " + std::to_string(r.m) + ":\\ " +
                       std::to_string(r.n) + "\\text{ branches, } n - m = " +
                       std::to_string(r.n - r.m) + "\\text{ of them go to infinity}");
        st.math.push_back(nm);
    }
    {
        std::string rule = eff > 0 ? "odd" : "even";
        std::string why =
            eff > 0 ? ""
                    : (pos ? " (B has a negative leading coefficient, so the angle criterion asks "
                             "for 0 deg: the count is even)"
                           : " (K < 0: the angle criterion asks for 0 deg, so the count is even)");
        core::step& st =
            d.add("Rule 3: real-axis segments", "A point on the real axis lies on the locus if the "
                                                "number of open-loop poles plus zeros on "
                                                "the real axis to the right of this point is " +
                                                    rule + why + ".");
        math_line l;
        if (r.segments.empty())
            l.note("no part of the real axis", "\\text{no part of the real axis}");
        for (size_t i = 0; i < r.segments.size(); ++i) {
            const auto& g = r.segments[i];
            if (i) l.note(", ", ",\\ ");
            if (g.lower_infinite)
                l.note("(-oo, ", "(-\\infty, ");
            else
                l.note("[", "[") << g.lower;
            if (!g.lower_infinite) l.note(", ", ", ");
            if (g.upper_infinite)
                l.note("oo)", "\\infty)");
            else
                l << g.upper, l.note("]", "]");
        }
        st.math.push_back(l);
    }
    {
        const auto& as = r.asymptotes;
        if (as.count == 0) {
            d.add("Rules 4 and 5: asymptotes",
                  "n = m: no branch goes to infinity, so there are no asymptotes.");
        } else {
            core::step& st =
                d.add("Rules 4 and 5: asymptotes",
                      "The n - m branches that tend to infinity do so along straight-line "
                      "asymptotes at the "
                      "angles below, which cross the real axis at the centroid sigma_A.");
            math_line l;
            std::string q = std::to_string(as.count);
            if (eff > 0)
                l.note("phi_A = (2k + 1)*180 deg/" + q,
                       "\\phi_A = \\frac{(2k+1)\\,180^\\circ}{" + q + "}");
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
            c.note(" - (", " - (") << as.zero_sum;
            c.note("))/" + q, ")}{" + q + "}").eq() << as.centroid;
            st.math.push_back(c);
        }
    }
    {
        core::step& st = d.add(
            "Rule 6: break points",
            "Break points (points where multiple roots of the characteristic equation occur) are "
            "solutions of dK/ds = 0. From A(s) + " +
                kn + "*B(s) = 0, " + kn +
                " = -A(s)/B(s) and dK/ds = "
                "-(B(s)A'(s) - B'(s)A(s))/B(s)^2, so B(s)A'(s) - B'(s)A(s) = 0. The gain at each "
                "root "
                "tells where it lies: " +
                kn + " > 0 on the root locus, " + kn +
                " < 0 on the complementary "
                "locus, complex on neither.");
        math_line k;
        k.note(kn + " = -A(s)/B(s)", core::latex_name(kn) + " = -\\frac{A(s)}{B(s)}").eq();
        if (r.loop.B.degree() == 0)
            k << GiNaC::expand(-Ae / Be);
        else
            k.frac(-Ae, Be);
        st.math.push_back(k);
        ex D = r.breaks.derivative_numerator.to_expr(s);
        math_line dk;
        dk.note("dK/ds", "\\frac{dK}{ds}").eq();
        if (r.loop.B.degree() == 0)
            dk << GiNaC::expand(-D / (Be * Be));
        else
            dk.frac(-D, GiNaC::pow(Be, 2));
        dk.note(" = 0", " = 0");
        st.math.push_back(dk);
        math_line e;
        e.note("B(s)A'(s) - B'(s)A(s)", "B(s)A'(s) - B'(s)A(s)").eq() << D;
        ex f = factored_expr(r.breaks.derivative_numerator.leading(), r.breaks.factors, s);
        if (!f.is_equal(D)) e.eq() << f;
        e.note(" = 0", " = 0");
        st.math.push_back(e);
        for (const auto& bp : r.breaks.points) {
            math_line l;
            l.note("s", "s").eq() << bp.s.value;
            approx_note(l, bp.s.value, bp.s.approx);
            l.note(":  " + kn, ":\\quad " + core::latex_name(kn)).eq() << bp.K;
            if (bp.kind != point_kind::off) approx_note(l, bp.K, bp.K_value);
            switch (bp.kind) {
            case point_kind::locus:
                l.note("  > 0: on the root locus", "> 0:\\ \\text{on the root locus}");
                break;
            case point_kind::complementary:
                l.note("  < 0: on the complementary root locus",
                       "< 0:\\ \\text{on the complementary root locus}");
                break;
            case point_kind::pole:
                l.note("  (a multiple open-loop pole: the branches break away at K = 0)",
                       "\\ (\\text{a multiple open-loop pole})");
                break;
            case point_kind::off:
                l.note("  complex: on neither locus", "\\ \\text{complex: on neither locus}");
                break;
            }
            if (!bp.s.exact) l.note("  (numeric)", "\\ (\\text{numeric})");
            st.math.push_back(l);
        }
        if (r.breaks.points.empty()) {
            math_line l;
            l.note("no break points", "\\text{no break points}");
            st.math.push_back(l);
        }
    }
    {
        core::step& st =
            d.add("Crossings of the jw axis", "Substitute s = jw in the characteristic equation "
                                              "and set its real and imaginary parts to "
                                              "zero; the solutions w > 0 (and w = 0, a root "
                                              "through the origin) with their gains are the "
                                              "crossings.");
        std::string w_name = kn == "omega" ? "w" : "omega";
        ex w = ctx.parameter(w_name);
        ex u = GiNaC::pow(w, 2);
        ex re = GiNaC::expand(r.jw.RA.to_expr(u) + K * r.jw.RB.to_expr(u));
        ex im = GiNaC::expand(w * (r.jw.IA.to_expr(u) + K * r.jw.IB.to_expr(u)));
        {
            // the substitution as the course writes it: (jw)^3 + 3 (jw)^2 + 2 (jw) + K = 0
            math_line sub;
            bool first = true;
            for (int k = std::max(r.loop.A.degree(), r.loop.B.degree()); k >= 0; --k) {
                ex c = GiNaC::expand(r.loop.A.coeff(k) + K * r.loop.B.coeff(k));
                if (c.is_zero()) continue;
                bool neg = is_a<numeric>(c) && ex_to<numeric>(c).is_negative();
                if (neg) c = -c;
                if (!first || neg)
                    sub.note(neg ? (first ? "-" : " - ") : " + ",
                             neg ? (first ? "-" : " - ") : " + ");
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
            sub.note(" = 0", " = 0");
            st.math.push_back(sub);
        }
        math_line l;
        l.note("A(jw) + " + kn + "*B(jw)", "A(j\\omega) + " + core::latex_name(kn) + " B(j\\omega)")
            .eq();
        l.note("(", "\\left(") << re;
        l.note(") + j*(", "\\right) + j\\left(") << im;
        l.note(") = 0", "\\right) = 0");
        st.math.push_back(l);
        math_line lr;
        lr.note("real part: ", "\\text{real part: }") << re;
        lr.note(" = 0,   imaginary part: ", " = 0,\\quad \\text{imaginary part: }") << im;
        lr.note(" = 0", " = 0");
        st.math.push_back(lr);
        if (r.loop.B.degree() > 0 && !r.jw.whole_axis) {
            math_line el;
            ex E = GiNaC::expand(w * r.jw.eliminant.to_expr(u));
            el.note("eliminating " + kn + ": ",
                    "\\text{eliminating } " + core::latex_name(kn) + ":\\ ")
                << E;
            ex fe = w * factored_expr(r.jw.eliminant.leading(), r.jw.eliminant_factors, u);
            if (!fe.is_equal(E)) el.eq() << fe;
            el.note(" = 0", " = 0");
            st.math.push_back(el);
        }
        if (r.loop.A.coeff(0).is_zero()) {
            math_line x;
            x.note(w_name + " = 0,  " + kn +
                       " = 0  (the open-loop pole at s = 0: a branch starts there)",
                   "\\omega = 0,\\quad " + core::latex_name(kn) +
                       " = 0\\ (\\text{the open-loop pole at } s = 0)");
            st.math.push_back(x);
        }
        for (const auto& c : r.jw.crossings) {
            math_line x;
            x.note(w_name, "\\omega").eq() << c.omega;
            approx_note(x, c.omega, c.omega_value);
            x.note(",  " + kn, ",\\quad " + core::latex_name(kn)).eq() << c.K;
            approx_note(x, c.K, c.K_value);
            x.note(c.on_locus ? (pos ? "  (K > 0: the locus crosses here)"
                                     : "  (K < 0: the complementary locus crosses here)")
                              : (pos ? "  (K < 0: complementary locus)"
                                     : "  (K > 0: the root locus, not the complementary one)"),
                   c.on_locus ? "\\ (\\text{the locus crosses here})"
                              : "\\ (\\text{the other locus})");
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
    for (int pass = 0; pass < 2; ++pass) {
        const auto& list = pass == 0 ? r.departures : r.arrivals;
        if (list.empty()) continue;
        bool dep = pass == 0;
        std::string base = eff > 0 ? "180" : "0";
        core::step& st = d.add(
            dep ? "Rule 7: departure angles" : "Rule 7: arrival angles",
            std::string(
                dep ? "Take a test point close to the complex pole p: the other poles and the "
                      "zeros "
                      "contribute the angles of the vectors from them to p. The angle criterion "
                      "gives "
                      "the angle of departure theta = " +
                          base +
                          " deg + phi (mod 360 deg), phi = sum of the angles "
                          "from the zeros - sum of the angles from the other poles."
                    : "At a complex zero z the same argument gives the angle of arrival theta = " +
                          base +
                          " deg + phi (mod 360 deg), phi = sum of the angles from the poles - sum "
                          "of the "
                          "angles from the other zeros.") +
                " A root of multiplicity k has k branches: k*theta = " + base +
                " deg + phi + j*360 deg.");
        for (const auto& a : list) {
            if (a.branch > 0) {
                math_line l;
                l.note("theta", "\\theta").eq() << a.angle;
                degrees(l.note("  = ", " = "), deg(a.angle_value));
                l.note("  (branch " + std::to_string(a.branch + 1) + ")",
                       "\\ (\\text{branch } " + std::to_string(a.branch + 1) + ")");
                st.math.push_back(l);
                continue;
            }
            math_line h;
            h.note(dep ? "at the pole p = " : "at the zero z = ",
                   dep ? "\\text{at the pole } p = " : "\\text{at the zero } z = ")
                << a.at.value;
            st.math.push_back(h);
            for (const auto& t : a.terms) {
                math_line l;
                l.note(t.is_zero ? "from the zero " : "from the pole ",
                       t.is_zero ? "\\text{from the zero } " : "\\text{from the pole } ")
                    << t.from;
                l.note(": angle(", ":\\ \\angle\\left(") << GiNaC::expand(a.at.value - t.from);
                degrees(l.note(") = ", "\\right) = "), deg(t.angle));
                if (t.multiplicity > 1)
                    l.note(" (x" + std::to_string(t.multiplicity) + ")",
                           "\\ (\\times " + std::to_string(t.multiplicity) + ")");
                st.math.push_back(l);
            }
            math_line p;
            degrees(p.note("phi = ", "\\phi = "), deg(a.net));
            st.math.push_back(p);
            math_line th;
            int k = a.at.multiplicity;
            th.note(k > 1
                        ? std::to_string(k) + "*theta = " + base + " deg + phi (mod 360 deg): theta"
                        : "theta = " + base + " deg + phi (mod 360 deg)",
                    k > 1 ? std::to_string(k) + "\\theta = " + base +
                                "^\\circ + \\phi \\pmod{360^\\circ}:\\ \\theta"
                          : "\\theta = " + base + "^\\circ + \\phi \\pmod{360^\\circ}");
            th.eq() << a.angle;
            if (!is_a<numeric>(a.angle))
                degrees(th.note(" = ", " = "), deg(a.angle_value));
            else
                th.note(" deg", "^\\circ");
            st.math.push_back(th);
        }
    }
    if (r.traced) {
        const auto& tr = r.trace;
        core::step& st =
            d.add("Branches", "The roots of A(s) + " + kn + "*B(s) are computed numerically for " +
                                  kn + " from 0 to " + num(r.sign * tr.gain_end) + " in " +
                                  std::to_string(tr.gains.size() - 1) +
                                  " adaptive steps (finer where the roots move fast, as near break "
                                  "points); each step's roots "
                                  "are matched to the previous step's by minimum-cost assignment, "
                                  "so branches never swap.");
        for (const auto& b : tr.branches) {
            math_line l;
            l.note("from ", "\\text{from } ");
            int idx = b.from_pole, acc = 0;
            for (const auto& p : r.poles) {
                if (idx < acc + p.multiplicity) {
                    l << p.value;
                    break;
                }
                acc += p.multiplicity;
            }
            if (b.to_zero >= 0) {
                int zi = b.to_zero, za = 0;
                for (const auto& z : r.zeros) {
                    if (zi < za + z.multiplicity) {
                        l.note(" to the zero ", "\\text{ to the zero } ") << z.value;
                        break;
                    }
                    za += z.multiplicity;
                }
            } else if (b.to_infinity) {
                degrees(l.note(" to infinity along the asymptote at ",
                               "\\text{ to infinity along the asymptote at } "),
                        deg(b.asymptote_angle));
            } else {
                l.note(" (not settled at the end of the range)",
                       "\\ (\\text{not settled at the end of the range})");
            }
            if (b.through_infinity)
                l.note(" (through infinity at " + kn + " = " + num(r.sign * tr.infinity_gain) + ")",
                       "\\ (\\text{through infinity at } " + core::latex_name(kn) + " = " +
                           num(r.sign * tr.infinity_gain) + ")");
            st.math.push_back(l);
        }
    }
    if (r.at) {
        const point_test& t = *r.at;
        core::step& st = d.add("Angle and magnitude criteria at s0",
                               "s0 is on the locus when the angle of G(s0) is " +
                                   std::string(pos ? "180 deg (2k + 1)" : "0 deg (mod 360)") +
                                   " (angle criterion); the gain there follows from |G(s0)| = 1 "
                                   "(magnitude criterion).");
        math_line h;
        h.note("s0", "s_0").eq() << t.s0;
        st.math.push_back(h);
        if (t.at_pole || t.at_zero) {
            math_line l;
            l.note(t.at_pole ? "s0 is an open-loop pole: the locus starts there (K = 0)"
                             : "s0 is an open-loop zero: a branch ends there (K -> oo)",
                   t.at_pole ? "s_0 \\text{ is an open-loop pole: } K = 0"
                             : "s_0 \\text{ is an open-loop zero: } K \\to \\infty");
            st.math.push_back(l);
        } else {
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
            m.note("|" + kn + "| = |A(s0)|/|B(s0)|",
                   "|" + core::latex_name(kn) + "| = \\frac{|A(s_0)|}{|B(s_0)|}")
                    .eq()
                << t.K_magnitude;
            approx_note(m, t.K_magnitude, t.K_magnitude_value);
            st.math.push_back(m);
            // the course's form: |K| = prod |s0 - p_j| / (|b_m| prod |s0 - z_i|)
            double pp = 1, zz = 1;
            for (size_t i = 0; i < t.terms.size(); ++i)
                (t.terms[i].is_zero ? zz : pp) *= std::pow(t.lengths[i], t.terms[i].multiplicity);
            math_line lm;
            lm.note("|" + kn + "| = prod |s0 - p_j| / (|b_m| prod |s0 - z_i|) = " + num(pp) + "/(" +
                        num(std::abs(r.loop.B.leading().to_double())) + "*" + num(zz) +
                        ") = " + num(pp / (std::abs(r.loop.B.leading().to_double()) * zz)),
                    "|" + core::latex_name(kn) +
                        "| = \\frac{\\prod |s_0 - p_j|}{|b_m| \\prod |s_0 - z_i|} = \\frac{" +
                        num(pp) + "}{" + num(std::abs(r.loop.B.leading().to_double())) +
                        " \\cdot " + num(zz) +
                        "} = " + num(pp / (std::abs(r.loop.B.leading().to_double()) * zz)));
            st.math.push_back(lm);
        }
    }
}

} // namespace

root_locus analyze_locus(const loop_form& loop, core::context& ctx, const locus_options& opt) {
    if (opt.steps < 1) throw input_error("the number of gain steps must be at least 1");
    if (opt.steps > max_locus_steps)
        throw unsupported_error(std::to_string(opt.steps) + " gain steps is above the limit of " +
                                std::to_string(max_locus_steps));
    if (opt.sign != 1 && opt.sign != -1)
        throw std::invalid_argument("analyze_locus: sign must be +1 or -1");
    root_locus r;
    r.loop = loop;
    r.s = ctx.s();
    r.sign = opt.sign;
    r.notes = loop.notes;
    const core::qpoly &A = loop.A, &B = loop.B;
    r.n = A.degree();
    r.m = B.degree();
    r.poles = roots_of(A, ctx);
    r.zeros = roots_of(B, ctx);
    for (const auto* l : {&r.poles, &r.zeros})
        for (const auto& p : *l) r.exact = r.exact && p.exact;
    int eff = effective_sign(B, r.sign);
    r.segments = real_axis_segments(r.poles, r.zeros, eff);
    r.asymptotes = asymptotes(A, B, eff);
    r.breaks = break_points(A, B, r.sign, ctx);
    r.numerator = B.to_expr(r.s);
    r.denominator = A.to_expr(r.s);
    r.characteristic = r.denominator + loop.gain * r.numerator;
    r.break_polynomial = r.breaks.derivative_numerator.to_expr(r.s);
    r.jw = jw_crossings(A, B, r.sign, ctx);
    r.departures = departure_angles(A, B, r.poles, r.zeros, r.sign);
    r.arrivals = arrival_angles(A, B, r.poles, r.zeros, r.sign);
    r.notes.insert(r.notes.end(), r.breaks.notes.begin(), r.breaks.notes.end());
    r.notes.insert(r.notes.end(), r.jw.notes.begin(), r.jw.notes.end());
    if (!r.exact)
        r.notes.push_back("some poles or zeros are roots of irreducible factors of degree >= 3: "
                          "numeric (exact: false)");

    locus_problem& p = r.problem;
    p.A = to_doubles(A);
    p.B = to_doubles(B);
    p.sign = r.sign;
    p.poles = with_multiplicity(r.poles);
    p.zeros = with_multiplicity(r.zeros);
    p.centroid = r.asymptotes.centroid_value;
    p.asymptote_angles = r.asymptotes.angle_values;
    for (const auto& b : r.breaks.points)
        if (b.on_locus && b.kind != point_kind::pole)
            p.critical_gains.push_back(std::abs(b.K_value.real()));
    for (const auto& c : r.jw.crossings)
        if (c.on_locus) p.critical_gains.push_back(std::abs(c.K_value));
    frame(r);

    if (opt.trace) {
        trace_options to;
        to.steps = opt.steps;
        to.gain_end = opt.gain_end;
        r.trace = trace_branches(p, to);
        r.traced = true;
        if (r.trace.max_residual > 1e-9)
            r.notes.push_back(
                "some traced points are roots of A + K*B only to a relative residual of " +
                num(r.trace.max_residual) + " (ill-conditioned clusters of roots)");
        if (!r.trace.complete)
            r.notes.push_back(
                opt.gain_end > 0
                    ? "at " + loop.gain_name + " = " + num(r.sign * r.trace.gain_end) +
                          " (--kmax) some branches have not reached their zeros or asymptotes"
                    : "no gain below 1e60 brings every branch to its zero or asymptote; the "
                      "trace stops at " +
                          loop.gain_name + " = " + num(r.sign * r.trace.gain_end));
    }
    if (opt.at) {
        r.at = test_point(*opt.at, A, B, r.poles, r.zeros, r.sign);
        if (r.at->on_locus && !r.at->at_pole && !r.at->at_zero)
            r.at->closed_loop_poles = roots_at_gain(p, r.at->K_value);
    }
    describe(r, ctx);
    return r;
}

core::verification verify_locus(const root_locus& r) {
    core::verification v;
    v.done = true;
    v.what = "break points: B*A' - B'*A = 0 and K = -A/B; jw crossings: A(jw) + K*B(jw) = 0 (40 "
             "digits); "
             "traced points: |A + K*B| relative residual <= 1e-9";
    core::digits_guard digits(40);
    auto rel = [](const core::qpoly& p, const numeric& x) { // |p(x)| / sum |c_i| |x|^i
        numeric val = 0, size = 0, ax = GiNaC::abs(x);
        const auto& c = p.coeffs();
        for (auto it = c.rbegin(); it != c.rend(); ++it) {
            val = val * x + *it;
            size = size * ax + GiNaC::abs(*it);
        }
        return size.is_zero() ? 0.0 : (GiNaC::abs(val) / size).to_double();
    };
    // a value that does not evaluate to a number fails the check (caught below)
    auto value = [](const ex& e) {
        std::optional<numeric> v = core::numeric_value(e);
        if (!v) throw std::domain_error("not a number: " + core::to_text(e));
        return *v;
    };
    auto closed = [](const core::qpoly& A, const core::qpoly& B, const numeric& K,
                     const numeric& x) {
        // |A(x) + K*B(x)| / (sum |a_i| |x|^i + |K| sum |b_i| |x|^i)
        numeric va = 0, vb = 0, sa = 0, sb = 0, ax = GiNaC::abs(x);
        for (auto it = A.coeffs().rbegin(); it != A.coeffs().rend(); ++it) {
            va = va * x + *it;
            sa = sa * ax + GiNaC::abs(*it);
        }
        for (auto it = B.coeffs().rbegin(); it != B.coeffs().rend(); ++it) {
            vb = vb * x + *it;
            sb = sb * ax + GiNaC::abs(*it);
        }
        return (GiNaC::abs(va + K * vb) / (sa + GiNaC::abs(K) * sb)).to_double();
    };
    try {
        const core::qpoly &A = r.loop.A, &B = r.loop.B;
        for (const auto& b : r.breaks.points) {
            numeric s = value(b.s.value);
            v.max_error = std::max(v.max_error, rel(r.breaks.derivative_numerator, s));
            if (b.kind == point_kind::pole) continue;
            numeric K = value(b.K);
            v.max_error =
                std::max(v.max_error, closed(A, B, K, s)); // K = -A/B: s is a root of A + K*B
        }
        for (const auto& c : r.jw.crossings) {
            numeric s = GiNaC::I * value(c.omega), K = value(c.K);
            v.max_error = std::max(v.max_error, closed(A, B, K, s));
        }
    } catch (const std::domain_error&) { // a value that is not a number
        v.passed = false;
    }
    if (v.max_error > 1e-20) v.passed = false;
    if (r.traced && r.trace.max_residual > 1e-9) v.passed = false;
    if (r.traced) v.max_error = std::max(v.max_error, r.trace.max_residual);
    return v;
}

} // namespace sdomain::locus
