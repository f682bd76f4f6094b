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

// p(s) on the ray s = r(−ζ + jc): Σ p_k r^k (a_k + jc β_k) = re(r) + jc·im(r).
void on_ray(const core::qpoly& p, const numeric& zeta, const numeric& c2, core::qpoly& re,
            core::qpoly& im) {
    std::vector<numeric> a(p.coeffs().size()), b(p.coeffs().size());
    numeric ak = 1, bk = 0; // (−ζ + jc)^k = ak + jc bk
    for (int k = 0; k <= p.degree(); ++k) {
        a[k] = p.coeff(k) * ak;
        b[k] = p.coeff(k) * bk;
        numeric na = -zeta * ak - c2 * bk, nb = ak - zeta * bk; // times (−ζ + jc)
        ak = na;
        bk = nb;
    }
    re = core::qpoly(a);
    im = core::qpoly(b);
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

void add_steps(zeta_result& r, const core::qpoly& Dr, const core::qpoly& Di, const core::qpoly& Nr,
               const core::qpoly& Ni) {
    using core::math;
    GiNaC::symbol rr("r");
    auto& s1 = r.steps.add("The " + math("zeta", "\\zeta") + "-ray",
                           "The closed-loop poles with damping ratio " +
                               math(core::math_line().note("zeta = ", "\\zeta = ") << r.zeta) +
                               " lie on " +
                               math("s = r*(-zeta + j*sqrt(1 - zeta^2))",
                                    "s = r\\left(-\\zeta + j\\sqrt{1-\\zeta^2}\\right)") +
                               ", " + math("r = omega_n > 0", "r = \\omega_n > 0") + ".");
    s1.math.push_back(core::math_line().note("s = ", "s = ")
                      << GiNaC::expand(rr * (-r.zeta + GiNaC::I * r.c)));
    auto& s2 = r.steps.add("Substitute into the characteristic equation",
                           "With " + math("D(s) + K*N(s) = 0", "D(s) + K N(s) = 0") + ", write " +
                               math("D = Dr + j*c*Di", "D = D_r + jc\\,D_i") + " and " +
                               math("N = Nr + j*c*Ni", "N = N_r + jc\\,N_i") + " (" +
                               math("c = sqrt(1 - zeta^2)", "c = \\sqrt{1 - \\zeta^2}") +
                               "). K is real where " +
                               math("Di*Nr - Dr*Ni = 0", "D_i N_r - D_r N_i = 0") + ":");
    core::math_line l1, l2;
    l1.note("D_r(r) = ", "D_r(r) = ") << Dr.to_expr(rr);
    l1.note(",  D_i(r) = ", ",\\quad D_i(r) = ") << Di.to_expr(rr);
    l2.note("N_r(r) = ", "N_r(r) = ") << Nr.to_expr(rr);
    l2.note(",  N_i(r) = ", ",\\quad N_i(r) = ") << Ni.to_expr(rr);
    core::math_line cond;
    cond << r.condition.to_expr(rr);
    cond.eq() << ex(0);
    s2.math = {l1, l2, cond};
    auto& s3 = r.steps.add("The gains", "Each positive root " + math("r", "r") + " with " +
                                            math("K = -D(s)/N(s) > 0", "K = -D(s)/N(s) > 0") + ":");
    for (const ray_gain& g : r.gains) {
        core::math_line m;
        m.note("r = ", "r = ") << g.wn.shown();
        m.note(",  K = ", ",\\quad K = ") << g.K.shown();
        m.note(",  s = ", ",\\quad s = ") << frequency::shown_number(g.pole);
        s3.math.push_back(m);
    }
}

} // namespace

zeta_result gain_for_zeta(const ex& G, const ex& zeta_in, core::context& ctx, bool steps) {
    zeta_result r;
    r.zeta = zeta_in;
    numeric zeta = rational_number(zeta_in, "zeta");
    if (!(zeta > 0) || zeta > 1)
        throw input_error("--zeta: the damping ratio must be in (0, 1], not " +
                          core::to_text(zeta_in));
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design", false, true});
    numeric c2 = 1 - zeta * zeta;
    r.c = core::sqrt_simplified(c2);
    core::qpoly Dr, Di, Nr, Ni, Kn, Kd;
    on_ray(r.loop.den, zeta, c2, Dr, Di);
    on_ray(r.loop.num, zeta, c2, Nr, Ni);
    if (c2.is_zero()) {
        r.condition = critical_condition(r.loop.den, r.loop.num, Kn, Kd);
    } else {
        r.condition = Di * Nr - Dr * Ni;
        Kn = (Dr * Nr + Di * Ni * c2) * numeric(-1);
        Kd = Nr * Nr + Ni * Ni * c2;
    }
    if (r.condition.is_zero())
        throw unsupported_error(
            "design: the whole zeta-ray lies on the locus (every r gives a real K)");
    for (core::real_root& u : frequency::positive_roots(r.condition)) {
        ray_gain g;
        if (zero_at(Kd, u)) continue; // a zero of the loop on the ray: no finite K
        g.wn = frequency::value_at_square(core::qpoly({numeric(0), numeric(1)}),
                                          core::qpoly({numeric(1)}), u);
        g.K = frequency::value_at_square(Kn, Kd, u);
        if (!(g.K.value > 0)) continue;
        g.exact = g.wn.has_exact && g.K.has_exact;
        ex dir = -r.zeta + GiNaC::I * r.c;
        g.pole = g.wn.has_exact ? ex(GiNaC::expand(g.wn.exact * dir))
                                : ex(numeric(g.wn.value) * GiNaC::evalf(dir));
        g.poles = closed_loop_poles(r.loop, g.K, ctx);
        split_pair(g);
        r.gains.push_back(g);
    }
    if (r.gains.empty())
        r.notes.push_back("The root locus of K > 0 does not meet the ray of " +
                          core::math(core::math_line().note("zeta = ", "\\zeta = ") << r.zeta) +
                          ".");
    if (steps) add_steps(r, Dr, Di, Nr, Ni);
    return r;
}

core::verification verify_zeta(const zeta_result& r) {
    core::verification v;
    double zeta = GiNaC::ex_to<numeric>(GiNaC::evalf(r.zeta)).to_double();
    for (const ray_gain& g : r.gains) {
        std::complex<double> s = complex_of(g.pole), dv = 0, nv = 0;
        double scale = 0;
        for (int k = r.loop.den.degree(); k >= 0; --k)
            dv = dv * s + r.loop.den.coeff(k).to_double();
        for (int k = r.loop.num.degree(); k >= 0; --k)
            nv = nv * s + r.loop.num.coeff(k).to_double();
        for (int k = 0; k <= r.loop.den.degree(); ++k)
            scale += std::abs(r.loop.den.coeff(k).to_double()) * std::pow(std::abs(s), k);
        double e1 = std::abs(dv + g.K.value * nv) / std::max(1.0, scale);
        double e2 = std::abs(s.real() / std::abs(s) + zeta);
        v.done = true;
        v.max_error = std::max({v.max_error, e1, e2});
        if (!(e1 <= 1e-9 && e2 <= 1e-9)) v.passed = false;
    }
    v.what = r.gains.empty()
                 ? "no gain to check"
                 : "each pole on the zeta-ray and a root of D + K*N at its K, in doubles";
    return v;
}

pole_result gain_for_pole(const ex& G, const ex& s0, core::context& ctx, bool steps) {
    pole_result r;
    r.s0 = s0;
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design", false, true});
    ex D = r.loop.den.to_expr(ctx.s()).subs(ctx.s() == s0),
       N = r.loop.num.to_expr(ctx.s()).subs(ctx.s() == s0);
    if (GiNaC::normal(N).is_zero())
        throw input_error("--pole: the loop has a zero there (K would be infinite)");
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
    std::complex<double> s = complex_of(r.s0), dv = 0, nv = 0;
    for (int k = r.loop.den.degree(); k >= 0; --k) dv = dv * s + r.loop.den.coeff(k).to_double();
    for (int k = r.loop.num.degree(); k >= 0; --k) nv = nv * s + r.loop.num.coeff(k).to_double();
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
