#include "design/zeta_ray.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/radicals.h"
#include "core/roots.h"
#include "frequency/numbers.h"

#include <algorithm>
#include <cmath>
#include <complex>

namespace sdomain::design {

using frequency::algebraic_value;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

// A polynomial p(s) on a curve s(u): p(s(u)) = re(u) + j·w(u)·im(u), where w = √w2 > 0 on the
// curve (the ray: w = c; the circle: w = √(1 − ζ²); the line: w = ω).
struct split {
    core::qpoly re, im;
};

const core::qpoly& variable() {
    static const core::qpoly x({numeric(0), numeric(1)});
    return x;
}

// On the ray s = r(−ζ + jc): Σ p_k r^k (a_k + jc β_k), with (−ζ + jc)^k = a_k + jc β_k.
split on_ray(const core::qpoly& p, const numeric& zeta, const numeric& c2) {
    std::vector<numeric> a(p.coeffs().size()), b(p.coeffs().size());
    numeric ak = 1, bk = 0;
    for (int k = 0; k <= p.degree(); ++k) {
        a[k] = p.coeff(k) * ak;
        b[k] = p.coeff(k) * bk;
        numeric na = -zeta * ak - c2 * bk, nb = ak - zeta * bk; // times (−ζ + jc)
        ak = na;
        bk = nb;
    }
    return {core::qpoly(a), core::qpoly(b)};
}

// On the circle s = W(−ζ + j√(1 − ζ²)), as polynomials in ζ: (−ζ + jw)^k = a_k(ζ) + jw b_k(ζ)
// with w² = 1 − ζ² (Chebyshev's recurrence, T_k and U_(k−1) at x = −ζ).
split on_circle(const core::qpoly& p, const numeric& W) {
    const core::qpoly& z = variable();
    core::qpoly w2 = core::qpoly({numeric(1), numeric(0), numeric(-1)});
    core::qpoly a({numeric(1)}), b, re, im;
    numeric wk = 1;
    for (int k = 0; k <= p.degree(); ++k, wk *= W) {
        re = re + a * (p.coeff(k) * wk);
        im = im + b * (p.coeff(k) * wk);
        core::qpoly na = a * z * numeric(-1) - b * w2, nb = a - b * z;
        a = na;
        b = nb;
    }
    return {re, im};
}

// p(x + a), by Horner's rule.
core::qpoly shifted(const core::qpoly& p, const numeric& a) {
    core::qpoly q, step({a, numeric(1)});
    for (int k = p.degree(); k >= 0; --k) q = q * step + core::qpoly({p.coeff(k)});
    return q;
}

// On the line s = −S + jω: p(−S + jω) = E(ω²) + jω O(ω²), in u = ω².
split on_line(const core::qpoly& p, const numeric& S) {
    core::qpoly q = shifted(p, -S);
    std::vector<numeric> e, o;
    for (int k = 0; k <= q.degree(); ++k) {
        numeric c = (k / 2) % 2 == 0 ? q.coeff(k) : -q.coeff(k);
        (k % 2 == 0 ? e : o).push_back(c);
    }
    return {core::qpoly(e), core::qpoly(o)};
}

// D + K N = 0 with K real on the curve: Im(D·conj N) = w·(Di Nr − Dr Ni) = 0, and there
// K = −Re(D·conj N)/|N|² = −(Dr Nr + w² Di Ni)/(Nr² + w² Ni²).
struct curve_equations {
    core::qpoly condition, Kn, Kd;
};

curve_equations equations(const split& D, const split& N, const core::qpoly& w2) {
    return {D.im * N.re - D.re * N.im, (D.re * N.re + D.im * N.im * w2) * numeric(-1),
            N.re * N.re + N.im * N.im * w2};
}

// A rational number as an exact algebraic value.
algebraic_value constant_value(const numeric& x) {
    return frequency::value_at_square(core::qpoly({x}), core::qpoly({numeric(1)}),
                                      core::real_root{variable(), 0, 0});
}

numeric rational_number(const ex& e, const std::string& what) {
    if (!GiNaC::is_a<numeric>(e) || !GiNaC::ex_to<numeric>(e).is_rational())
        throw unsupported_error(what + " must be a rational number here (exact on the ray)");
    return GiNaC::ex_to<numeric>(e);
}

std::complex<double> complex_of(const ex& e) {
    ex v = GiNaC::evalf(e);
    if (!GiNaC::is_a<numeric>(v)) return {std::nan(""), 0};
    const numeric& n = GiNaC::ex_to<numeric>(v);
    return {n.real().to_double(), n.imag().to_double()};
}

// The closed-loop poles at the gain K (exact when K is rational), each root repeated by
// its multiplicity.
std::vector<ex> closed_loop_poles(const frequency::open_loop& loop, const algebraic_value& K,
                                  const core::context& ctx) {
    numeric k =
        K.has_exact && GiNaC::is_a<numeric>(K.exact) && GiNaC::ex_to<numeric>(K.exact).is_rational()
            ? GiNaC::ex_to<numeric>(K.exact)
            : frequency::rational_of_decimal(K.digits);
    core::qpoly chr = loop.den + loop.num * k;
    core::root_set rs = core::find_roots(chr.to_poly(), ctx);
    return rs.values_with_multiplicity();
}

// The pair on the ray out of all poles; the others, and whether the pair dominates.
void split_pair(ray_gain& g) {
    std::complex<double> p = complex_of(g.pole);
    std::vector<std::pair<double, ex>> by_distance;
    for (const ex& z : g.poles)
        by_distance.push_back(
            {std::min(std::abs(complex_of(z) - p), std::abs(complex_of(z) - std::conj(p))), z});
    std::sort(by_distance.begin(), by_distance.end(),
              [](const auto& x, const auto& y) { return x.first < y.first; });
    size_t pair = std::abs(p.imag()) > 1e-12 ? 2 : 1;
    double re_pair = std::abs(p.real()), nearest = 1e300;
    for (size_t i = pair; i < by_distance.size(); ++i) {
        g.others.push_back(by_distance[i].second);
        nearest = std::min(nearest, -complex_of(by_distance[i].second).real());
    }
    g.dominant = g.others.empty() || nearest > re_pair;
    g.dominance = g.others.empty() || re_pair == 0 ? 0 : nearest / re_pair;
}

// Does f vanish at the real algebraic number u (exactly: a common factor with a root in u's
// interval)?
bool zero_at(const core::qpoly& f, const core::real_root& u) {
    if (u.is_rational()) return f.sign_at(u.lo) == 0;
    core::qpoly g = core::gcd(f, u.p);
    return g.degree() > 0 && core::count_real_roots(core::sturm_sequence(g), u.lo, u.hi) > 0;
}

// ζ = 1: a double pole at s = −r, the break points on the negative real axis.
core::qpoly critical_condition(const core::qpoly& D, const core::qpoly& N, core::qpoly& Kn,
                               core::qpoly& Kd) {
    core::qpoly bp = D * N.derivative() - D.derivative() * N; // dK/ds = 0
    Kn = D.mirrored() * numeric(-1);                          // K(−r) = −D(−r)/N(−r)
    Kd = N.mirrored();
    return bp.mirrored();
}

// The split polynomials and the condition, shown in the curve's variable.
std::vector<core::math_line> split_lines(const zeta_result& r, const split& D, const split& N) {
    GiNaC::symbol x(r.variable == "omega^2" ? "u" : r.variable);
    core::math_line l1, l2, cond;
    l1.note("D_r = ", "D_r = ") << D.re.to_expr(x);
    l1.note(",  D_i = ", ",\\quad D_i = ") << D.im.to_expr(x);
    l2.note("N_r = ", "N_r = ") << N.re.to_expr(x);
    l2.note(",  N_i = ", ",\\quad N_i = ") << N.im.to_expr(x);
    cond << r.condition.to_expr(x);
    cond.eq() << ex(0);
    return {l1, l2, cond};
}

std::string curve_text(const zeta_result& r) {
    using core::math;
    switch (r.kind) {
    case curve_kind::zeta_ray:
        return "The closed-loop poles with damping ratio " +
               math(core::math_line().note("zeta = ", "\\zeta = ") << r.zeta) + " lie on " +
               math("s = r*(-zeta + j*sqrt(1 - zeta^2))",
                    "s = r\\left(-\\zeta + j\\sqrt{1-\\zeta^2}\\right)") +
               ", " + math("r = omega_n > 0", "r = \\omega_n > 0") + ".";
    case curve_kind::wn_circle:
        return "The closed-loop poles with natural frequency " +
               math(core::math_line().note("omega_n = ", "\\omega_n = ") << r.target) +
               " lie on the circle " +
               math(core::math_line().note("s = ", "s = ")
                    << r.target *
                           (-GiNaC::symbol("zeta") +
                            GiNaC::I * GiNaC::sqrt(1 - GiNaC::pow(GiNaC::symbol("zeta"), 2)))) +
               ", " + math("0 < zeta <= 1", "0 < \\zeta \\le 1") + ".";
    case curve_kind::sigma_line:
        return "The closed-loop poles with real part " + math(-r.target) + " lie on " +
               math(core::math_line().note("s = ", "s = ")
                    << -r.target + GiNaC::I * GiNaC::symbol("omega")) +
               ", " + math("omega >= 0", "\\omega \\ge 0") + ".";
    }
    return {};
}

std::string split_text(const zeta_result& r) {
    using core::math;
    std::string w =
        r.kind == curve_kind::zeta_ray    ? math("c = sqrt(1 - zeta^2)", "c = \\sqrt{1 - \\zeta^2}")
        : r.kind == curve_kind::wn_circle ? math("c = sqrt(1 - zeta^2)", "c = \\sqrt{1 - \\zeta^2}")
                                          : math("c = omega", "c = \\omega");
    std::string in = r.kind == curve_kind::zeta_ray    ? math("r", "r")
                     : r.kind == curve_kind::wn_circle ? math("zeta", "\\zeta")
                                                       : math("u = omega^2", "u = \\omega^2");
    return "With " + math("D(s) + K*N(s) = 0", "D(s) + K N(s) = 0") + ", write " +
           math("D = Dr + j*c*Di", "D = D_r + jc\\,D_i") + " and " +
           math("N = Nr + j*c*Ni", "N = N_r + jc\\,N_i") + " (" + w + "), polynomials in " + in +
           ". K is real where " + math("Di*Nr - Dr*Ni = 0", "D_i N_r - D_r N_i = 0") + ":";
}

void add_steps(zeta_result& r, const split& D, const split& N) {
    using core::math;
    const char* titles[] = {"The zeta-ray", "The circle of the natural frequency",
                            "The line of the real part"};
    auto& s1 =
        r.steps.add(r.kind == curve_kind::zeta_ray ? "The " + math("zeta", "\\zeta") + "-ray"
                                                   : std::string(titles[static_cast<int>(r.kind)]),
                    curve_text(r));
    if (r.kind == curve_kind::zeta_ray) {
        GiNaC::symbol rr("r");
        s1.math.push_back(core::math_line().note("s = ", "s = ")
                          << GiNaC::expand(rr * (-r.zeta + GiNaC::I * r.c)));
    }
    auto& s2 = r.steps.add("Substitute into the characteristic equation", split_text(r));
    s2.math = split_lines(r, D, N);
    auto& s3 = r.steps.add("The gains", "Each root in range with " +
                                            math("K = -D(s)/N(s) > 0", "K = -D(s)/N(s) > 0") + ":");
    for (const ray_gain& g : r.gains) {
        core::math_line m;
        m.note("omega_n = ", "\\omega_n = ") << g.wn.shown();
        m.note(",  zeta = ", ",\\quad \\zeta = ") << g.zeta.shown();
        m.note(",  K = ", ",\\quad K = ") << g.K.shown();
        m.note(",  s = ", ",\\quad s = ") << frequency::shown_number(g.pole);
        s3.math.push_back(m);
    }
}

// The pole on the curve at the root u: its ωn, ζ and position.
using point_of = void (*)(const zeta_result&, core::real_root&, ray_gain&);

void point_on_ray(const zeta_result& r, core::real_root& u, ray_gain& g) {
    g.wn = frequency::value_at_square(variable(), core::qpoly({numeric(1)}), u);
    g.zeta = constant_value(GiNaC::ex_to<numeric>(r.zeta));
    ex dir = -r.zeta + GiNaC::I * r.c;
    g.pole = g.wn.has_exact ? ex(GiNaC::expand(g.wn.exact * dir))
                            : ex(numeric(g.wn.value) * GiNaC::evalf(dir));
}

// a + b√d from an expanded quadratic irrational (false for anything else).
bool quadratic_parts(const ex& e, numeric& a, numeric& b, numeric& d) {
    a = b = 0;
    d = 1;
    ex x = GiNaC::expand(e);
    auto term = [&](const ex& t) {
        if (GiNaC::is_a<numeric>(t)) return (a += GiNaC::ex_to<numeric>(t)), true;
        ex c = 1, r = t;
        if (GiNaC::is_a<GiNaC::mul>(t) && t.nops() == 2 && GiNaC::is_a<numeric>(t.op(1)))
            c = t.op(1), r = t.op(0);
        else if (GiNaC::is_a<GiNaC::mul>(t) && t.nops() == 2 && GiNaC::is_a<numeric>(t.op(0)))
            c = t.op(0), r = t.op(1);
        if (!GiNaC::is_a<GiNaC::power>(r) || !r.op(1).is_equal(GiNaC::numeric(1, 2)) ||
            !GiNaC::is_a<numeric>(r.op(0)) || !GiNaC::is_a<numeric>(c))
            return false;
        numeric dd = GiNaC::ex_to<numeric>(r.op(0));
        if (!b.is_zero() && dd != d) return false;
        d = dd;
        b += GiNaC::ex_to<numeric>(c);
        return true;
    };
    if (GiNaC::is_a<GiNaC::add>(x)) {
        for (const ex& t : x)
            if (!term(t)) return false;
        return true;
    }
    return term(x);
}

// √(a + b√d) = √x ± √y when a² − b²d is a rational square (x, y = (a ± √(a² − b²d))/2);
// else the root of the expanded radicand.
ex denested_sqrt(const ex& e) {
    numeric a, b, d;
    ex x = GiNaC::expand(e);
    if (quadratic_parts(x, a, b, d) && !b.is_zero()) {
        numeric disc = a * a - b * b * d;
        if (disc >= 0) {
            ex r = core::sqrt_simplified(disc);
            if (GiNaC::is_a<numeric>(r) && GiNaC::ex_to<numeric>(r).is_rational()) {
                numeric q = GiNaC::ex_to<numeric>(r), u = (a + q) / 2, v = (a - q) / 2;
                if (u >= 0 && v >= 0)
                    return GiNaC::expand(core::sqrt_simplified(u) +
                                         (b > 0 ? 1 : -1) * core::sqrt_simplified(v));
            }
        }
    }
    return GiNaC::sqrt(x);
}

void point_on_circle(const zeta_result& r, core::real_root& u, ray_gain& g) {
    g.zeta = frequency::value_at_square(variable(), core::qpoly({numeric(1)}), u);
    g.wn = constant_value(GiNaC::ex_to<numeric>(r.target));
    g.pole =
        g.zeta.has_exact
            ? ex(GiNaC::expand(
                  r.target *
                  (-g.zeta.exact + GiNaC::I * denested_sqrt(1 - GiNaC::pow(g.zeta.exact, 2)))))
            : ex(GiNaC::evalf(r.target * (-numeric(g.zeta.value) +
                                          GiNaC::I * std::sqrt(1 - g.zeta.value * g.zeta.value))));
}

void point_on_line(const zeta_result& r, core::real_root& u, ray_gain& g) {
    numeric S = GiNaC::ex_to<numeric>(r.target);
    algebraic_value omega = frequency::frequency_from_square(u);
    // ωn² = S² + ω²: the root u shifted by S²
    core::real_root w2{shifted(u.p, -S * S), u.lo + S * S, u.hi + S * S};
    g.wn = frequency::frequency_from_square(w2);
    g.zeta.value = S.to_double() / g.wn.value;
    g.zeta.has_exact = g.wn.has_exact;
    if (g.wn.has_exact) g.zeta.exact = GiNaC::normal(S / g.wn.exact);
    g.pole = omega.has_exact ? ex(-S + GiNaC::I * omega.exact)
                             : ex(-S + GiNaC::I * numeric(omega.value));
}

// Every root u of the condition in range with K > 0: the pole, K and the closed loop there.
void collect_gains(zeta_result& r, const curve_equations& eq, std::vector<core::real_root> us,
                   point_of point, const core::context& ctx) {
    for (core::real_root& u : us) {
        if (zero_at(eq.Kd, u)) continue; // a zero of the loop on the curve: no finite K
        ray_gain g;
        g.K = frequency::value_at_square(eq.Kn, eq.Kd, u);
        if (!(g.K.value > 0)) continue;
        point(r, u, g);
        g.exact = g.wn.has_exact && g.K.has_exact && g.zeta.has_exact;
        g.poles = closed_loop_poles(r.loop, g.K, ctx);
        split_pair(g);
        r.gains.push_back(g);
    }
}

// A real closed-loop pole at s = x < 0 on the curve (ζ = 1): K = −D(x)/N(x) > 0.
void real_point(zeta_result& r, const numeric& x, const core::context& ctx) {
    numeric n = r.loop.num.eval(x);
    if (n.is_zero()) return;
    numeric k = -r.loop.den.eval(x) / n;
    if (!(k > 0)) return;
    ray_gain g;
    g.K = constant_value(k);
    g.wn = constant_value(-x);
    g.zeta = constant_value(1);
    g.pole = x;
    g.poles = closed_loop_poles(r.loop, g.K, ctx);
    split_pair(g);
    r.gains.push_back(g);
}

void no_gain_note(zeta_result& r) {
    if (!r.gains.empty()) return;
    std::string what =
        r.kind == curve_kind::zeta_ray
            ? "the ray of " + core::math(core::math_line().note("zeta = ", "\\zeta = ") << r.zeta)
        : r.kind == curve_kind::wn_circle
            ? "the circle of " +
                  core::math(core::math_line().note("omega_n = ", "\\omega_n = ") << r.target)
            : "the line " + core::math(core::math_line().note("Re s = ", "\\mathrm{Re}\\, s = ")
                                       << -r.target);
    r.notes.push_back("The root locus of K > 0 does not meet " + what + ".");
}

numeric positive_number(const ex& e, const std::string& option) {
    numeric x = rational_number(e, option);
    if (!(x > 0))
        throw input_error("--" + option + ": a positive number expected, not " + core::to_text(e));
    return x;
}

} // namespace

zeta_result gain_for_zeta(const ex& G, const ex& zeta_in, core::context& ctx, bool steps) {
    zeta_result r;
    r.zeta = r.target = zeta_in;
    r.variable = "r";
    numeric zeta = rational_number(zeta_in, "zeta");
    if (!(zeta > 0) || zeta > 1)
        throw input_error("--zeta: the damping ratio must be in (0, 1], not " +
                          core::to_text(zeta_in));
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design", true, true});
    numeric c2 = 1 - zeta * zeta;
    r.c = core::sqrt_simplified(c2);
    split D = on_ray(r.loop.den, zeta, c2), N = on_ray(r.loop.num, zeta, c2);
    curve_equations eq;
    if (c2.is_zero())
        eq.condition = critical_condition(r.loop.den, r.loop.num, eq.Kn, eq.Kd);
    else
        eq = equations(D, N, core::qpoly({c2}));
    r.condition = eq.condition;
    if (r.condition.is_zero())
        throw unsupported_error(
            "design: the whole zeta-ray lies on the locus (every r gives a real K)");
    collect_gains(r, eq, frequency::positive_roots(r.condition), point_on_ray, ctx);
    no_gain_note(r);
    if (steps) add_steps(r, D, N);
    return r;
}

zeta_result gain_for_wn(const ex& G, const ex& wn, core::context& ctx, bool steps) {
    zeta_result r;
    r.kind = curve_kind::wn_circle;
    r.target = wn;
    r.variable = "zeta";
    numeric W = positive_number(wn, "wn");
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design", true, true});
    split D = on_circle(r.loop.den, W), N = on_circle(r.loop.num, W);
    curve_equations eq = equations(D, N, core::qpoly({numeric(1), numeric(0), numeric(-1)}));
    r.condition = eq.condition;
    if (r.condition.is_zero())
        throw unsupported_error(
            "design: the whole circle lies on the locus (every zeta gives a real K)");
    std::vector<core::real_root> us;
    for (core::real_root& u : frequency::positive_roots(r.condition))
        if (core::compare(u, numeric(1)) < 0) us.push_back(u);
    collect_gains(r, eq, us, point_on_circle, ctx);
    real_point(r, -W, ctx);
    no_gain_note(r);
    if (steps) add_steps(r, D, N);
    return r;
}

zeta_result gain_for_sigma(const ex& G, const ex& sigma, core::context& ctx, bool steps) {
    zeta_result r;
    r.kind = curve_kind::sigma_line;
    r.target = sigma;
    r.variable = "omega^2";
    numeric S = positive_number(sigma, "sigma");
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design", true, true});
    split D = on_line(r.loop.den, S), N = on_line(r.loop.num, S);
    curve_equations eq = equations(D, N, variable());
    r.condition = eq.condition;
    if (r.condition.is_zero())
        throw unsupported_error(
            "design: the whole line lies on the locus (every omega gives a real K)");
    real_point(r, -S, ctx);
    collect_gains(r, eq, frequency::positive_roots(r.condition), point_on_line, ctx);
    no_gain_note(r);
    if (steps) add_steps(r, D, N);
    return r;
}

core::verification verify_zeta(const zeta_result& r) {
    core::verification v;
    for (const ray_gain& g : r.gains) {
        double zeta = g.zeta.value;
        std::complex<double> s = complex_of(g.pole), dv = r.loop.den.eval_complex(s),
                             nv = r.loop.num.eval_complex(s);
        double scale = r.loop.den.term_scale(std::abs(s));
        double e1 = std::abs(dv + g.K.value * nv) / std::max(1.0, scale);
        double e2 = std::abs(s.real() / std::abs(s) + zeta) +
                    std::abs(std::abs(s) - g.wn.value) / std::max(1.0, g.wn.value);
        v.done = true;
        v.max_error = std::max({v.max_error, e1, e2});
        if (!(e1 <= 1e-9 && e2 <= 1e-9)) v.passed = false;
    }
    v.what =
        r.gains.empty()
            ? "no gain to check"
            : "each pole on the curve (its zeta and wn) and a root of D + K*N at its K, in doubles";
    return v;
}

pole_result gain_for_pole(const ex& G, const ex& s0, core::context& ctx, bool steps) {
    pole_result r;
    r.s0 = s0;
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design", true, true});
    ex D = r.loop.den.to_expr(ctx.s()).subs(ctx.s() == s0),
       N = r.loop.num.to_expr(ctx.s()).subs(ctx.s() == s0);
    if (GiNaC::normal(N).is_zero())
        throw input_error("--pole: the loop has a zero there (K would be infinite)");
    if (GiNaC::normal(D).is_zero())
        throw input_error("--pole: the loop has a pole there (the root locus starts there, at "
                          "K = 0)");
    r.value = GiNaC::normal(GiNaC::expand(-D * GiNaC::conjugate(N)) /
                            GiNaC::expand(N * GiNaC::conjugate(N)));
    r.value = GiNaC::normal(GiNaC::expand(r.value));
    std::complex<double> v = complex_of(r.value);
    std::complex<double> l0 = -1.0 / v;
    r.angle_deg = std::arg(l0) * 180 / frequency::pi;
    ex im = GiNaC::normal(GiNaC::expand(r.value).imag_part());
    r.on_locus = im.is_zero() && v.real() > 0;
    if (r.on_locus) {
        r.K = GiNaC::normal(GiNaC::expand(r.value).real_part());
        if (GiNaC::is_a<numeric>(r.K) && GiNaC::ex_to<numeric>(r.K).is_rational()) {
            core::qpoly chr = r.loop.den + r.loop.num * GiNaC::ex_to<numeric>(r.K);
            r.poles = core::find_roots(chr.to_poly(), ctx).values_with_multiplicity();
        }
    } else {
        r.notes.push_back("The angle criterion fails there: the angle of " +
                          core::math("L0(s0)", "L_0(s_0)") + " is " +
                          core::format_significant(r.angle_deg, 10) + "°, not 180°.");
    }
    (void)steps;
    return r;
}

core::verification verify_pole(const pole_result& r) {
    core::verification v;
    std::complex<double> s = complex_of(r.s0), dv = r.loop.den.eval_complex(s),
                         nv = r.loop.num.eval_complex(s);
    double angle = std::arg(nv / dv) * 180 / frequency::pi;
    double off = std::abs(std::abs(angle) - 180);
    v.done = true;
    if (r.on_locus) {
        double k = complex_of(r.K).real();
        v.max_error = std::max(off / 180, std::abs(dv + k * nv) / std::max(1.0, std::abs(dv)));
        v.passed = v.max_error <= 1e-9;
    } else {
        v.passed = off > 1e-9;
        v.max_error = 0;
    }
    v.what = "the angle of L0(s0) in doubles, and D(s0) + K*N(s0) = 0 at the gain found";
    return v;
}

} // namespace sdomain::design
