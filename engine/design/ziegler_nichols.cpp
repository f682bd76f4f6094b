#include "design/ziegler_nichols.h"

#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/parser.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/sign.h"
#include "frequency/crossings.h"
#include "stability/conditions.h"
#include "stability/routh.h"
#include "stability/routh_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <iomanip>
#include <limits>
#include <sstream>

namespace sdomain::design {

using core::math;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

double to_double(const ex& e) {
    ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<numeric>(v)) return std::nan("");
    return GiNaC::ex_to<numeric>(v).real().to_double();
}

// A factored, normalised form for people: a*b*(a + b) rather than a^2*b + a*b^2.
ex tidy(const ex& e) {
    ex n = GiNaC::normal(e);
    if (GiNaC::is_a<numeric>(n)) return n;
    ex nd = GiNaC::numer_denom(n);
    return GiNaC::factor(nd.op(0)) / GiNaC::factor(nd.op(1));
}

// An exact number printed by the stability analysis ("6", "sqrt(11)", "2/3*sqrt(3)") read
// back; nullopt for a CRootOf or anything the parser does not take.
std::optional<ex> read_number(const std::string& text) {
    if (text.find("CRootOf") != std::string::npos) return std::nullopt;
    try {
        core::context c;
        core::parse_options po;
        po.where = core::domain::constants;
        return core::parse(text, c, po).value;
    } catch (...) {
        return std::nullopt;
    }
}

// --- the gain and the loop without it --------------------------------------------------

void choose_gain(zn_result& r, core::context& ctx, const zn_options& opt) {
    const ex& G = r.G;
    std::vector<ex> params = ctx.parameters_in(G);
    if (!opt.gain.empty()) {
        auto k = ctx.find(opt.gain);
        if (!k || !G.has(*k))
            throw input_error("--gain: the parameter '" + opt.gain + "' does not occur in G");
        r.gain = *k;
    } else {
        std::vector<ex> factors;
        for (const ex& p : params)
            if (!GiNaC::normal(G / p).has(p)) factors.push_back(p);
        if (factors.size() > 1) {
            std::string names;
            for (const ex& p : factors) names += (names.empty() ? "" : ", ") + core::to_text(p);
            throw unsupported_error("design zn: several parameters are gains of the loop (" +
                                    names + "): choose the one to tune with --gain NAME");
        }
        if (factors.size() == 1) r.gain = factors[0];
    }
    if (r.gain.is_zero() || r.gain.is_equal(1)) {
        if (ctx.find("K") && G.has(*ctx.find("K")))
            throw unsupported_error("design zn: K is not a gain factor of the loop (G = K*L0(s)); "
                                    "name the gain with --gain or give K a value with --subs");
        r.gain = ctx.parameter("K");
        r.gain_in_loop = false;
        r.L0 = G;
    } else {
        r.L0 = GiNaC::normal(G / r.gain);
        if (r.L0.has(r.gain))
            throw unsupported_error("design zn: " + core::to_text(r.gain) +
                                    " is not a gain of the loop (G = " + core::to_text(r.gain) +
                                    "*L0(s) with L0 free of it)");
    }
    ex s = ctx.s();
    if (r.L0.has(GiNaC::exp(GiNaC::wild())))
        throw unsupported_error("design zn: a dead time moves the crossing off the Routh "
                                "boundary; use margins for the gain margin of a delayed loop");
    ex nd = GiNaC::numer_denom(GiNaC::normal(r.L0));
    r.N = GiNaC::expand(nd.op(0));
    r.D = GiNaC::expand(nd.op(1));
    if (!r.N.is_polynomial(s) || !r.D.is_polynomial(s))
        throw unsupported_error("design zn: the loop must be a rational function of s");
    if (r.D.degree(s) < r.N.degree(s))
        throw unsupported_error("design zn: the loop is improper (more zeros than poles)");
    if (r.N.is_zero()) throw input_error("design zn: the loop is zero");
    if (r.D.degree(s) == 0)
        throw unsupported_error("design zn: the loop is a static gain (no poles): the closed "
                                "loop has no poles to reach the imaginary axis");
    ex lead = r.D.lcoeff(s);
    if (GiNaC::is_a<numeric>(lead) && GiNaC::ex_to<numeric>(lead).is_negative()) {
        r.N = -r.N;
        r.D = -r.D;
    }
    r.characteristic = GiNaC::collect(GiNaC::expand(r.D + r.gain * r.N), s);
    r.symbolic = !ctx.parameters_in(r.L0).empty();
}

// --- numeric loops: the exact stable ranges of K ---------------------------------------

void set_value(const stability::number_view& v, ex& exact, double& value, bool& is_exact,
               std::string* text = nullptr, std::string* latex = nullptr) {
    value = v.value;
    auto e = v.algebraic ? std::nullopt : read_number(v.text);
    if (e) {
        exact = *e;
    } else {
        exact = numeric(v.value);
        is_exact = false;
    }
    if (text) *text = v.text;
    if (latex) *latex = v.latex;
}

// The first stable range that reaches K > 0 (the one holding small K when there is one).
const stability::range_view* first_range(const stability::routh_result& rr) {
    for (const auto& rg : rr.ranges)
        if (!rg.upper || rg.upper->value > 0) return &rg;
    return nullptr;
}

// The other finite ends of stable ranges at K > 0 (a conditionally stable loop).
void other_ends(zn_result& r, const stability::routh_result& rr,
                const stability::boundary_view* at) {
    for (const auto& b : rr.boundary) {
        if (&b == at || b.gain.value <= 0) continue;
        zn_crossing c;
        bool e = true;
        set_value(b.gain, c.K, c.K_value, e);
        c.kind = b.kinds.empty() ? "" : b.kinds[0];
        for (size_t i = 0; i < b.omega.size(); ++i)
            if (b.omega_value[i] > 0) {
                auto w = read_number(b.omega[i]);
                c.omega = w ? *w : ex(numeric(b.omega_value[i]));
                c.omega_value = b.omega_value[i];
                c.kind = "imaginary_axis";
            }
        r.others.push_back(c);
    }
}

// Why there is no ultimate gain when the first range ends elsewhere than on the axis, or
// does not end.
void no_ultimate_gain(zn_result& r, const stability::range_view* first,
                      const stability::boundary_view* at) {
    const ex& K = r.gain;
    std::string kt = core::to_text(K), kl = core::to_latex(K);
    if (!first) {
        r.none_reason = "the closed loop is unstable for every " + math(kt + " > 0", kl + " > 0") +
                        ": there is no stable proportional loop to start the experiment from";
    } else if (!first->upper) {
        bool above = first->lower && first->lower->value > 0;
        r.stays_stable = true;
        if (above) {
            bool e = true;
            set_value(*first->lower, r.stable_lower, r.stable_lower_value, e);
        }
        r.none_reason =
            "the closed loop is stable for every " +
            math(kt + " > " + (above ? first->lower->text : "0"),
                 kl + " > " + (above ? first->lower->latex : "0")) +
            (above ? ": it becomes stable there, and raising the gain never makes it "
                     "oscillate again, so there is no ultimate gain and the closed-loop method "
                     "does not apply"
                   : ": no pair of poles ever reaches the imaginary axis, so there is no "
                     "ultimate gain and the closed-loop method does not apply");
    } else {
        r.none_reason = "at " +
                        math(kt + " = " + first->upper->text, kl + " = " + first->upper->latex) +
                        " the loop becomes unstable through " +
                        (at ? at->description : std::string("a degree drop")) +
                        ", not by a pair on the imaginary axis: no sustained oscillation, so "
                        "there is no ultimate gain";
    }
}

// Ku and omega_u at the upper end of the first range (the lowest pair when several cross).
void ultimate_gain(zn_result& r, const stability::range_view& first,
                   const stability::boundary_view& at, size_t pair) {
    const ex& K = r.gain;
    r.found = true;
    set_value(at.gain, r.Ku, r.Ku_value, r.exact, &r.Ku_text, &r.Ku_latex);
    if (first.lower && first.lower->value > 0) {
        bool e = true;
        set_value(*first.lower, r.stable_lower, r.stable_lower_value, e);
        r.notes.push_back("the proportional loop is unstable for small gains: stable only from " +
                          math(core::to_text(K) + " = " + first.lower->text,
                               core::to_latex(K) + " = " + first.lower->latex) +
                          " up to the ultimate gain");
    }
    if (!r.exact && !r.Ku_text.empty())
        r.notes.push_back(
            "the ultimate gain is an algebraic number of degree above 2, " +
            math(core::to_text(K) + "u = " + r.Ku_text, core::to_latex(K) + "_u = " + r.Ku_latex) +
            " (a root of the Routh boundary polynomial): its values are given to "
            "10 digits");
    auto w = read_number(at.omega[pair]);
    r.omega_u_value = at.omega_value[pair];
    if (w && r.exact) {
        r.omega_u = *w;
    } else {
        r.omega_u = numeric(r.omega_u_value);
        r.exact = false;
    }
    int pairs = 0;
    for (double v : at.omega_value) pairs += v > 0;
    if (pairs > 1)
        r.notes.push_back("several pairs reach the imaginary axis at the ultimate gain; " +
                          math("omega_u", "\\omega_u") + " is the lowest of their frequencies");
    if (at.auxiliary_solved) {
        r.auxiliary = at.auxiliary;
        r.auxiliary_power = at.auxiliary_power;
        r.zero_power = at.zero_power;
    }
}

void numeric_crossing(zn_result& r, const core::context& ctx) {
    stability::routh_options ro;
    ro.steps = false;
    stability::routh_result rr = stability::analyze_routh(r.characteristic, ctx, ro);
    if (!rr.one_parameter)
        throw unsupported_error("design zn: no exact stable range in the gain for this loop");
    bool plain = !rr.table.rows.empty();
    for (const auto& row : rr.table.rows)
        plain = plain && !row.entries.empty() && !row.entries[0].has(stability::epsilon_symbol());
    if (plain)
        for (const auto& row : rr.table.rows)
            r.first_column.push_back({row.power, tidy(row.entries[0])});
    const stability::range_view* first = first_range(rr);
    const stability::boundary_view* at = nullptr;
    if (first && first->upper)
        for (const auto& b : rr.boundary)
            if (b.gain.text == first->upper->text) at = &b;
    other_ends(r, rr, at);
    int pair = -1;
    if (at)
        for (size_t i = 0; i < at->omega.size(); ++i)
            if (at->omega_value[i] > 0 && (pair < 0 || at->omega_value[i] < at->omega_value[pair]))
                pair = static_cast<int>(i);
    if (!at || pair < 0)
        no_ultimate_gain(r, first, at);
    else
        ultimate_gain(r, *first, *at, static_cast<size_t>(pair));
}

// --- symbolic loops: Re and Im of D(jω) + K N(jω) ----------------------------------------

// p(jω) = re(ω²) + jω·im(ω²) for a polynomial p in s; re, im in u = ω².
void on_axis(const ex& p, const ex& s, const ex& u, ex& re, ex& im) {
    re = 0;
    im = 0;
    for (int k = 0; k <= p.degree(s); ++k) {
        ex c = p.coeff(s, k);
        int h = k / 2;
        ex sgn = (h % 2 == 0) ? 1 : -1;
        if (k % 2 == 0)
            re += c * sgn * GiNaC::pow(u, h);
        else
            im += c * sgn * GiNaC::pow(u, h);
    }
    re = GiNaC::expand(re);
    im = GiNaC::expand(im);
}

void require_sign(zn_result& r, const ex& e, const std::string& what, const core::context& ctx,
                  bool& impossible) {
    core::sign sg = core::sign_of(e, ctx);
    if (sg == core::sign::positive) return;
    if (sg == core::sign::negative || sg == core::sign::nonpositive || sg == core::sign::zero) {
        impossible = true;
        return;
    }
    r.conditions.push_back(math(core::to_text(e) + " > 0", core::to_latex(e) + " > 0") + " (" +
                           what + ")");
}

void symbolic_crossing(zn_result& r, const core::context& ctx) {
    const ex& s = ctx.s();
    GiNaC::symbol u("u");
    ex Dr, Di, Nr, Ni;
    on_axis(r.D, s, u, Dr, Di);
    on_axis(r.N, s, u, Nr, Ni);
    // Dr + K Nr = 0 and Di + K Ni = 0 (ω ≠ 0): K real where Dr Ni - Di Nr = 0.
    ex cond = GiNaC::expand(Dr * Ni - Di * Nr);
    if (cond.is_zero() || !cond.has(u))
        throw unsupported_error(
            "design zn: the crossing condition on the imaginary axis does "
            "not fix the frequency for these parameters; give values with --subs");
    ex f = GiNaC::factor(cond);
    std::vector<ex> parts;
    if (GiNaC::is_a<GiNaC::mul>(f))
        for (size_t i = 0; i < f.nops(); ++i) parts.push_back(f.op(i));
    else
        parts.push_back(f);
    std::vector<ex> linear;
    for (ex q : parts) {
        if (GiNaC::is_a<GiNaC::power>(q)) q = q.op(0);
        if (!q.has(u) || q.is_equal(u)) continue;
        if (q.degree(u) != 1)
            throw unsupported_error(
                "design zn: the crossing condition has degree " + std::to_string(q.degree(u)) +
                " in omega^2 with symbolic parameters; give values with --subs");
        linear.push_back(q);
    }
    if (linear.size() != 1)
        throw unsupported_error("design zn: the crossing condition has several roots in omega^2 "
                                "with symbolic parameters; give values with --subs");
    ex u0 = tidy(-linear[0].coeff(u, 0) / linear[0].coeff(u, 1));
    ex nr = GiNaC::normal(Nr.subs(u == u0));
    ex Ku = !nr.is_zero() ? -Dr.subs(u == u0) / nr
                          : -Di.subs(u == u0) / GiNaC::normal(Ni.subs(u == u0));
    Ku = tidy(Ku);
    r.omega_square = u0;
    bool impossible = false;
    require_sign(r, u0, "a real frequency", ctx, impossible);
    require_sign(r, Ku, "a positive gain", ctx, impossible);
    if (impossible) {
        r.conditions.clear();
        r.none_reason = "under the assumptions the only crossing of the imaginary axis (" +
                        math(core::to_text(r.gain) + " = " + core::to_text(Ku) +
                                 ", omega^2 = " + core::to_text(u0),
                             core::to_latex(r.gain) + " = " + core::to_latex(Ku) +
                                 ",\\ \\omega^2 = " + core::to_latex(u0)) +
                        ") is not at a positive gain and a real frequency: no ultimate gain";
        return;
    }
    r.found = true;
    r.Ku = Ku;
    r.omega_u = GiNaC::sqrt(u0);
    r.notes.push_back("with symbolic parameters the ultimate gain is the gain where a pair "
                      "crosses the imaginary axis; that the loop is stable below it is the Routh "
                      "condition (see stability), taken here as the premise of the method");
}

// --- the table -----------------------------------------------------------------------

zn_row make_row(const std::string& name, const ex& Kp, const ex& Ti, const ex& Td, const ex& s) {
    zn_row row;
    row.controller = name;
    row.Kp = tidy(Kp);
    row.has_ti = !Ti.is_zero();
    row.has_td = !Td.is_zero();
    row.Ti = row.has_ti ? tidy(Ti) : ex(0);
    row.Td = row.has_td ? tidy(Td) : ex(0);
    row.Ki = row.has_ti ? tidy(Kp / Ti) : ex(0);
    row.Kd = row.has_td ? tidy(Kp * Td) : ex(0);
    row.C = row.Kp + row.Ki / s + row.Kd * s;
    return row;
}

void fill_table(zn_result& r, const ex& s) {
    r.Pu_value = 2 * M_PI / r.omega_u_value;
    // With symbolic parameters omega_u = sqrt(a*b) is kept as one unit (a placeholder while
    // simplifying): 2*pi/sqrt(a*b), not 2*pi/(sqrt(a)*sqrt(b)).
    // Likewise a nested radical, sqrt(1 - 2*sqrt(5)/5): normal() would rewrite it by its
    // negative conjugate and bring in j.
    GiNaC::symbol w("omega_u");
    ex w2 = GiNaC::normal(GiNaC::pow(r.omega_u, 2));
    bool rational_square = GiNaC::is_a<numeric>(w2) && GiNaC::ex_to<numeric>(w2).is_rational();
    bool unit = r.exact && !rational_square;
    ex omega = unit ? ex(w) : r.omega_u;
    ex Pu = r.exact ? tidy(2 * GiNaC::Pi / omega) : ex(numeric(r.Pu_value));
    const ex& Ku = r.Ku;
    r.table.push_back(make_row("P", numeric(1, 2) * Ku, 0, 0, s));
    r.table.push_back(make_row("PI", numeric(9, 20) * Ku, Pu * numeric(5, 6), 0, s));
    r.table.push_back(make_row("PID", numeric(3, 5) * Ku, Pu / 2, Pu / 8, s));
    r.Pu = Pu;
    if (!unit) return;
    GiNaC::exmap back{{w, r.omega_u}};
    r.Pu = r.Pu.subs(back);
    for (auto& row : r.table)
        for (ex* e : {&row.Kp, &row.Ti, &row.Td, &row.Ki, &row.Kd, &row.C}) *e = e->subs(back);
}

// A gain as a rational within double precision: the tuned loop's response is computed from
// exact partial fractions, which need rational coefficients (the specs are numeric anyway).
ex rational_gain(const ex& e) {
    if (GiNaC::is_a<numeric>(e) && GiNaC::ex_to<numeric>(e).is_rational()) return e;
    std::ostringstream os;
    os << std::setprecision(17) << to_double(e);
    return frequency::rational_of_decimal(os.str());
}

void tuned_specs(zn_result& r, const core::context& ctx) {
    response::specs_options so;
    so.band_percent = r.band_percent;
    so.steps = false;
    bool rounded = false;
    for (auto& row : r.table) {
        ex C = rational_gain(row.Kp) + rational_gain(row.Ki) / r.s + rational_gain(row.Kd) * r.s;
        rounded = rounded || !C.is_equal(row.C);
        ex CL = GiNaC::normal(C * r.L0);
        ex T = GiNaC::normal(CL / (1 + CL));
        if (auto q = core::qpoly::rational_from_expr(GiNaC::numer_denom(T).op(1), r.s)) {
            std::string rhp;
            for (const auto& z : core::solve_numeric(*q, 30).roots) {
                std::complex<double> p = core::to_complex(z);
                if (p.real() < 0 || p.imag() < 0) continue;
                std::string v = "s = " + core::format_significant(p.real(), 4);
                core::math_line m;
                if (p.imag() > 0)
                    m.note(v + " ± " + core::format_significant(p.imag(), 4) + "j",
                           v + " \\pm " + core::format_significant(p.imag(), 4) + "j");
                else
                    m.note(v, v);
                rhp += (rhp.empty() ? "" : ", ") + math(m);
            }
            if (!rhp.empty()) {
                row.unstable = true;
                row.specs_note = "the tuned " + row.controller +
                                 " loop is unstable (closed-loop poles " + rhp + ")";
                continue;
            }
        }
        try {
            row.specs =
                std::make_shared<response::specs_result>(response::analyze_specs(T, ctx, so));
        } catch (const unsupported_error& e) {
            row.specs_note = e.what();
        } catch (const input_error& e) {
            row.specs_note = e.what();
        }
    }
    if (rounded)
        r.notes.push_back("the step specs of the tuned loops are numeric: computed with the gains "
                          "rounded to 17 significant digits");
}

// --- the course's steps ----------------------------------------------------------------

} // namespace

std::string stable_range(const zn_result& r) {
    std::string kt = core::to_text(r.gain), kl = core::to_latex(r.gain);
    ex ku = frequency::shown_number(r.Ku);
    ex lo = frequency::shown_number(r.stable_lower);
    core::math_line m;
    m << lo;
    m.note(" < " + kt + " < ", " < " + kl + " < ") << ku;
    return math(m);
}

namespace {

core::math_line at_line(const std::string& plain, const std::string& latex, const ex& value) {
    core::math_line m;
    m.note(plain, latex) << value;
    return m;
}

void steps_characteristic(zn_result& r) {
    std::string kt = core::to_text(r.gain), kl = core::to_latex(r.gain);
    std::string text =
        r.gain_in_loop
            ? "The proportional gain " + math(r.gain) + " is the one the experiment raises: " +
                  math("1 + " + kt + "*L0(s) = 0", "1 + " + kl + " L_0(s) = 0") + " with " +
                  math("L0(s) = N(s)/D(s)", "L_0(s) = N(s)/D(s)") + " gives " +
                  math("D(s) + " + kt + "*N(s) = 0", "D(s) + " + kl + " N(s) = 0") + ":"
            : "A proportional controller " + math(r.gain) + " multiplies the loop: " +
                  math("1 + " + kt + "*G(s) = 0", "1 + " + kl + " G(s) = 0") + " with " +
                  math("G(s) = N(s)/D(s)", "G(s) = N(s)/D(s)") + " gives " +
                  math("D(s) + " + kt + "*N(s) = 0", "D(s) + " + kl + " N(s) = 0") + ":";
    auto& st = r.steps.add("The characteristic equation", text);
    core::math_line m;
    m << r.characteristic;
    m.eq() << ex(0);
    st.math.push_back(m);
}

// The first column of the Routh array in K, as fractions the way the course writes them.
void steps_routh(zn_result& r, const std::string& verdict) {
    if (r.first_column.empty()) return;
    auto& rs = r.steps.add("The Routh array", "The first column of the Routh array in terms of " +
                                                  math(r.gain) +
                                                  (verdict.empty() ? ":" : "; " + verdict + ":"));
    for (const auto& [power, entry] : r.first_column) {
        core::math_line m;
        m.note("s^" + std::to_string(power) + ":  ", "s^{" + std::to_string(power) + "}:\\quad ");
        // (6 - K)/3 as the course writes it, not 2 - K/3
        ex nd = GiNaC::numer_denom(GiNaC::normal(entry));
        ex num = GiNaC::expand(nd.op(0)), den = nd.op(1);
        numeric l = 1;
        for (int i = 0; i <= num.degree(r.gain); ++i) {
            ex c = num.coeff(r.gain, i);
            if (GiNaC::is_a<numeric>(c)) l = GiNaC::lcm(l, GiNaC::ex_to<numeric>(c).denom());
        }
        if (!l.is_equal(1)) {
            num = GiNaC::expand(num * l);
            den = GiNaC::expand(den * l);
        }
        if (den.is_equal(1))
            m << entry;
        else
            m.frac(num, den);
        rs.math.push_back(m);
    }
}

void steps_crossing(zn_result& r, const core::context& ctx) {
    std::string kt = core::to_text(r.gain), kl = core::to_latex(r.gain);
    core::math_line ku;
    ku.note(kt + "u = ", kl + "_u = ") << frequency::shown_number(r.Ku);
    if (!r.symbolic)
        steps_routh(r, "the loop is stable while every entry is positive, for " + stable_range(r) +
                           (r.others.empty() ? "" : " (the first of its stable ranges)"));
    if (!r.symbolic && r.auxiliary_power > 0) {
        std::string row_z =
            math("s^" + std::to_string(r.zero_power), "s^{" + std::to_string(r.zero_power) + "}");
        std::string row_a = math("s^" + std::to_string(r.auxiliary_power),
                                 "s^{" + std::to_string(r.auxiliary_power) + "}");
        auto& st = r.steps.add(
            "The critical gain",
            "At " + math(core::math_line().note(kt + " = ", kl + " = ") << r.Ku) + " row " + row_z +
                " of the Routh array vanishes (a row of zeros). The auxiliary polynomial "
                "from row " +
                row_a + " at that gain has its roots on the imaginary axis:");
        core::math_line a;
        a.note("A(s) = ", "A(s) = ") << r.auxiliary;
        if (r.omega_u.is_equal(1))
            a.note(" = 0,  s = ±j", " = 0,\\quad s = \\pm j");
        else
            a.note(" = 0,  s = ±j*", " = 0,\\quad s = \\pm j") << r.omega_u;
        core::math_line wu;
        wu.note("omega_u = ", "\\omega_u = ") << r.omega_u;
        st.math = {ku, a, wu};
    } else if (!r.symbolic) {
        auto& st = r.steps.add(
            "The critical gain",
            "The loop is stable for " + stable_range(r) +
                (r.others.empty() ? "" : " (the first of its stable ranges)") +
                "; at the upper end a pair of closed-loop poles reaches the imaginary axis: " +
                math("D(j*omega) + K*N(j*omega) = 0", "D(j\\omega) + K N(j\\omega) = 0") +
                " there.");
        st.math.push_back(ku);
    } else {
        GiNaC::symbol w("omega");
        ex Dr, Di, Nr, Ni;
        GiNaC::symbol u("u");
        on_axis(r.D, ctx.s(), u, Dr, Di);
        on_axis(r.N, ctx.s(), u, Nr, Ni);
        ex w2 = GiNaC::pow(w, 2);
        auto& st = r.steps.add(
            "The crossing of the imaginary axis",
            "On the axis " + math("s = j*omega", "s = j\\omega") +
                " the real and imaginary parts of " +
                math("D(j*omega) + " + kt + "*N(j*omega)", "D(j\\omega) + " + kl + " N(j\\omega)") +
                " vanish together (" + math("omega != 0", "\\omega \\ne 0") + "); eliminating " +
                math(r.gain) + " gives " +
                math(core::math_line().note("omega^2 = ", "\\omega^2 = ") << r.omega_square) +
                ", then the gain:");
        core::math_line re, im;
        re.note("Re:  ", "\\operatorname{Re}:\\quad ")
            << GiNaC::collect(GiNaC::expand(Dr.subs(u == w2) + r.gain * Nr.subs(u == w2)), w);
        re.eq() << ex(0);
        im.note("Im:  ", "\\operatorname{Im}:\\quad ")
            << GiNaC::collect(GiNaC::expand(w * (Di.subs(u == w2) + r.gain * Ni.subs(u == w2))), w);
        im.eq() << ex(0);
        core::math_line wu;
        wu.note("omega_u = ", "\\omega_u = ") << r.omega_u;
        st.math = {re, im, wu, ku};
    }
    auto& pu = r.steps.add("The ultimate period",
                           "The oscillation at the ultimate gain has the period " +
                               math("Pu = 2*pi/omega_u", "P_u = 2\\pi/\\omega_u") + ":");
    pu.math.push_back(at_line("Pu = ", "P_u = ", frequency::shown_number(r.Pu)));
}

void steps_table(zn_result& r) {
    std::string kt = core::to_text(r.gain), kl = core::to_latex(r.gain);
    auto& st = r.steps.add("The Ziegler–Nichols rows",
                           "The closed-loop (ultimate-gain) rules give each controller " +
                               math("C(s) = Kp*(1 + 1/(Ti*s) + Td*s)",
                                    "C(s) = K_p\\left(1 + \\frac{1}{T_i s} + T_d s\\right)") +
                               ", with " + math("Ki = Kp/Ti", "K_i = K_p/T_i") + " and " +
                               math("Kd = Kp*Td", "K_d = K_p T_d") + ":");
    const char* kp_rule[] = {"0.5", "0.45", "0.6"};
    for (size_t i = 0; i < r.table.size(); ++i) {
        const zn_row& row = r.table[i];
        core::math_line m;
        m.note(row.controller + ":  Kp = " + kp_rule[i] + "*" + kt + "u = ",
               "\\text{" + row.controller + "}:\\quad K_p = " + kp_rule[i] + "\\cdot " + kl +
                   "_u = ")
            << frequency::shown_number(row.Kp);
        if (row.has_ti) {
            m.note(i == 1 ? ",  Ti = Pu/1.2 = " : ",  Ti = Pu/2 = ",
                   i == 1 ? ",\\quad T_i = P_u/1.2 = " : ",\\quad T_i = P_u/2 = ")
                << frequency::shown_number(row.Ti);
        }
        if (row.has_td)
            m.note(",  Td = Pu/8 = ", ",\\quad T_d = P_u/8 = ") << frequency::shown_number(row.Td);
        st.math.push_back(m);
    }
}

} // namespace

zn_result ziegler_nichols(const ex& G, core::context& ctx, const zn_options& opt) {
    zn_result r;
    r.G = G;
    r.s = ctx.s();
    r.band_percent = opt.band_percent;
    choose_gain(r, ctx, opt);
    if (r.symbolic)
        symbolic_crossing(r, ctx);
    else
        numeric_crossing(r, ctx);
    if (opt.steps) steps_characteristic(r);
    if (!r.found) {
        if (opt.steps) {
            steps_routh(r, "");
            std::string why = r.none_reason;
            if (!why.empty())
                why[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(why[0])));
            r.steps.add("No ultimate gain", why + ".");
        }
        return r;
    }
    if (r.symbolic) {
        r.Ku_value = std::nan("");
        r.omega_u_value = std::nan("");
    }
    fill_table(r, ctx.s());
    if (r.symbolic) r.Pu_value = std::nan("");
    if (!r.symbolic) tuned_specs(r, ctx);
    if (!r.gain_in_loop)
        r.notes.insert(
            r.notes.begin(),
            "the gain " + math(r.gain) + " multiplies the given loop (" +
                math("1 + " + core::to_text(r.gain) + "*G(s) = 0",
                     "1 + " + core::to_latex(r.gain) + " G(s) = 0") +
                "): " + math(core::to_text(r.gain) + "u", core::to_latex(r.gain) + "_u") +
                " is the proportional gain in series with " + math("G(s)", "G(s)") +
                ", and the tuned controller " + math("C(s)", "C(s)") + " replaces it");
    if (opt.steps) {
        steps_crossing(r, ctx);
        steps_table(r);
    }
    return r;
}

namespace {

// No ultimate gain because the loop stays stable: the closed-loop poles at sampled gains
// above the range's lower end all lie in the left half-plane (numeric roots).
core::verification verify_none(const zn_result& r) {
    core::verification v;
    if (!r.stays_stable || r.symbolic) {
        v.what = "no ultimate gain to check";
        return v;
    }
    v.done = true;
    v.what = "the closed-loop poles in the left half-plane at sampled gains (numeric roots)";
    auto D = core::qpoly::rational_from_expr(r.D, r.s),
         N = core::qpoly::rational_from_expr(r.N, r.s);
    if (!D || !N) {
        v.done = false;
        return v;
    }
    for (double k : {0.5, 1.0, 10.0, 100.0, 1e4}) {
        numeric K = frequency::rational_of_decimal(std::to_string(k + r.stable_lower_value));
        auto roots = core::solve_numeric(*D + *N * K, 30);
        for (const auto& z : roots.roots) {
            double re = core::to_complex(z).real();
            if (!(re < 0)) v.passed = false;
            v.max_error = std::max(v.max_error, std::max(0.0, re));
        }
    }
    return v;
}

} // namespace

core::verification verify_zn(const zn_result& r) {
    core::verification v;
    if (!r.found) return verify_none(r);
    v.done = true;
    v.what = "the characteristic equation at the ultimate gain and frequency, stable below it "
             "and unstable above it (numeric roots), and the table against the rules, in doubles";
    // symbolic parameters at sample values: the crossing is an identity in them
    GiNaC::exmap at;
    double sample = 1.3;
    for (GiNaC::const_preorder_iterator i = r.characteristic.preorder_begin();
         i != r.characteristic.preorder_end(); ++i)
        if (GiNaC::is_a<GiNaC::symbol>(*i) && !i->is_equal(r.s) && !i->is_equal(r.gain) &&
            at.find(*i) == at.end()) {
            at[*i] = numeric(sample);
            sample += 0.7;
        }
    auto num = [&](const ex& e) { return to_double(e.subs(at)); };
    double w = num(r.omega_u), Ku = num(r.Ku), Pu = num(r.Pu);
    std::complex<double> jw(0, w), d = 0, n = 0;
    double scale = 0;
    for (int k = r.D.degree(r.s); k >= 0; --k) {
        d = d * jw + num(r.D.coeff(r.s, k));
        scale += std::abs(num(r.D.coeff(r.s, k))) * std::pow(w, k);
    }
    for (int k = r.N.degree(r.s); k >= 0; --k) {
        n = n * jw + num(r.N.coeff(r.s, k));
        scale += Ku * std::abs(num(r.N.coeff(r.s, k))) * std::pow(w, k);
    }
    auto note = [&](double err) {
        if (!(err <= 1e-9)) v.passed = false;
        if (err > v.max_error || std::isnan(err)) v.max_error = std::isnan(err) ? 1 : err;
    };
    note(std::abs(d + Ku * n) / std::max(scale, 1e-300));
    // Ku ends the stable range: stable at Ku/2, unstable at 3Ku/2 (numeric roots; with
    // symbolic parameters at the sample values, when they give a positive Ku)
    if (Ku > 0 && w > 0) {
        auto rational = [](double x) {
            std::ostringstream os;
            os << std::setprecision(17) << x;
            return frequency::rational_of_decimal(os.str());
        };
        auto poly_at = [&](double k) {
            std::vector<numeric> c;
            for (int i = 0; i <= r.D.degree(r.s); ++i) {
                numeric di = rational(num(r.D.coeff(r.s, i)));
                numeric ni = i <= r.N.degree(r.s) ? rational(num(r.N.coeff(r.s, i))) : numeric(0);
                c.push_back(di + rational(k) * ni);
            }
            return core::qpoly(c);
        };
        auto max_re = [&](double k) {
            double m = -1e300;
            for (const auto& z : core::solve_numeric(poly_at(k), 30).roots)
                m = std::max(m, core::to_complex(z).real());
            return m;
        };
        double lower = r.symbolic ? 0 : r.stable_lower_value;
        if (max_re((lower + Ku) / 2) >= 0) note(1);
        double above = 1.5 * Ku; // below the next end of a stable range, if any
        for (const auto& c : r.others)
            if (c.K_value > Ku) above = std::min(above, (Ku + c.K_value) / 2);
        if (max_re(above) <= 0) note(1);
    }
    note(std::abs(Pu - 2 * M_PI / w) / Pu);
    const double kp[] = {0.5, 0.45, 0.6}, ti[] = {0, 1 / 1.2, 0.5}, td[] = {0, 0, 0.125};
    for (size_t i = 0; i < r.table.size() && i < 3; ++i) {
        const zn_row& row = r.table[i];
        note(std::abs(num(row.Kp) - kp[i] * Ku) / Ku);
        if (row.has_ti) {
            note(std::abs(num(row.Ti) - ti[i] * Pu) / Pu);
            note(std::abs(num(row.Ki) - num(row.Kp) / num(row.Ti)) / std::abs(num(row.Ki)));
        }
        if (row.has_td) {
            note(std::abs(num(row.Td) - td[i] * Pu) / Pu);
            note(std::abs(num(row.Kd) - num(row.Kp) * num(row.Td)) / std::abs(num(row.Kd)));
        }
    }
    return v;
}

} // namespace sdomain::design
