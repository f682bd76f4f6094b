// --verify for `laplace`: F(s) against the defining integral int_0^oo f(t) e^(-s t) dt,
// computed numerically (Gauss-Legendre on panels split at every step of f) at three real
// points right of the poles of F; delta terms DiracDelta(t - a, k) contribute s^k e^(-a s).
#include "laplace/forward.h"

#include "core/abstract_function.h"
#include "core/delta.h"
#include "core/expr_util.h"
#include "core/numeric_eval.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/refusals.h"
#include "core/qpoly.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace sdomain::laplace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::numeric;

ex test_function(int i, const ex& t) {
    return (1 + (i + 2) * t) * GiNaC::exp(-(i + 1) * t) + GiNaC::cos((i + 2) * t);
}

ex test_transform(int i, const ex& s) {
    return 1 / (s + i + 1) + (i + 2) / GiNaC::pow(s + i + 1, 2) +
           s / (GiNaC::pow(s, 2) + (i + 2) * (i + 2));
}

namespace {

std::vector<ex> operands(const ex& e, bool split) {
    std::vector<ex> v;
    if (split)
        for (size_t i = 0; i < e.nops(); ++i) v.push_back(e.op(i));
    else
        v.push_back(e);
    return v;
}

// Values for the parameters inside their assumptions (the first that fit), or nothing.
std::optional<GiNaC::exmap> sample_parameters(const ex& e, const core::context& ctx) {
    GiNaC::exmap m;
    static const double candidates[] = {0.7, 1.3, 2.1, 0.45, 3.7, 0.2, 5.5, -0.6, -1.7};
    for (const auto& p : ctx.parameters_in(e)) {
        core::bounds b = ctx.bounds_of(p);
        bool found = false;
        for (double c : candidates) {
            numeric v = numeric(static_cast<long>(std::lround(c * 100)), 100);
            if (b.lower && (b.lower_open ? v <= *b.lower : v < *b.lower)) continue;
            if (b.upper && (b.upper_open ? v >= *b.upper : v > *b.upper)) continue;
            m[p] = v;
            found = true;
            break;
        }
        if (!found) return std::nullopt;
    }
    return m;
}

// The abscissa: the largest real part of a pole of F (0 when F is not rational in s).
double abscissa(const ex& F, const ex& s) {
    return core::defined_or(
        [&]() -> double {
            ex nd = GiNaC::numer_denom(GiNaC::normal(F.subs(GiNaC::exp(GiNaC::wild()) == 1)));
            ex den = GiNaC::expand(nd.op(1));
            if (!den.is_polynomial(s) || den.degree(s) < 1) return 0;
            auto q = core::qpoly::rational_from_expr(den, s);
            if (!q) return 0; // coefficients beyond Q: no numeric abscissa
            core::numeric_roots r = core::solve_numeric(*q, 20);
            double a = -1e300;
            for (const auto& z : r.roots) a = std::max(a, GiNaC::real(z).to_double());
            return r.roots.empty() ? 0 : a;
        },
        [] { return 0.0; });
}

// int_0^T f(t) e^(-s t) dt with 16-point Gauss-Legendre panels, split at the breaks.
double laplace_integral(const core::compiled_function& f, double s0, std::vector<double> breaks,
                        double T) {
    static const double x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                0.9445750230732326, 0.9894009349916499};
    static const double w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                0.0622535239386479, 0.0271524594117541};
    breaks.push_back(0);
    breaks.push_back(T);
    std::sort(breaks.begin(), breaks.end());
    double total = 0, h = 0.05;
    for (size_t b = 0; b + 1 < breaks.size(); ++b) {
        double a0 = breaks[b], a1 = std::min(breaks[b + 1], T);
        if (a1 <= a0) continue;
        int panels = std::max(1, static_cast<int>(std::ceil((a1 - a0) / h)));
        double len = (a1 - a0) / panels;
        for (int k = 0; k < panels; ++k) {
            double c = a0 + (k + 0.5) * len, r = len / 2, sum = 0;
            for (int i = 0; i < 8; ++i)
                for (double sg : {-1.0, 1.0}) {
                    double t = c + sg * r * x[i];
                    sum += w[i] * f(t) * std::exp(-s0 * t);
                }
            total += sum * r;
        }
    }
    return total;
}

// An abstract function is checked through a test function: the letter number i of the
// alphabet stands for phi_i(t) = (1 + (i+2) t) e^(-(i+1) t) + cos((i+2) t), its capital for
// the exact transform Phi_i(s); derivatives and shifted arguments follow (f'(0) = phi_i'(0),
// F(s+a) = Phi_i(s+a)), so the theorems used are checked, not assumed.
struct instantiate : GiNaC::map_function {
    const core::context& ctx;
    explicit instantiate(const core::context& c) : ctx(c) {}
    ex operator()(const ex& e) override {
        char letter = 0;
        int order = 0;
        if (!core::is_abstract_function(e, &letter, &order)) return e.map(*this);
        int i = std::tolower(static_cast<unsigned char>(letter)) - 'a';
        ex at = e.op(2).map(*this);
        bool time = std::islower(static_cast<unsigned char>(letter));
        const GiNaC::symbol& v = time ? static_cast<const GiNaC::symbol&>(ctx.t()) : ctx.s();
        ex g = GiNaC::diff(time ? test_function(i, ctx.t()) : test_transform(i, ctx.s()), v, order);
        return g.subs(v == at);
    }
};

} // namespace

ex with_test_functions(const ex& e, const core::context& ctx) {
    instantiate with(ctx);
    return with(e);
}

std::string test_functions_text(const std::string& letters, const core::context& ctx) {
    std::string out, seen;
    for (char c : letters) {
        char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (seen.find(l) != std::string::npos) continue;
        seen += l;
        if (!out.empty()) out += ", ";
        out += std::string(1, l) + "(t) = " + core::to_text(test_function(l - 'a', ctx.t()));
    }
    return out;
}

core::verification verify_transform(const forward_result& r, const core::context& ctx) {
    if (r.has_result &&
        (core::has_abstract_function(r.input) || core::has_abstract_function(r.result))) {
        forward_result x = r;
        x.input = with_test_functions(r.input, ctx);
        x.result = with_test_functions(r.result, ctx);
        core::verification v = verify_transform(x, ctx);
        if (v.done)
            v.what += "; the abstract functions taken as " +
                      test_functions_text(core::abstract_letters(r.input + r.result), ctx) +
                      " (their transforms exact), so the theorems are checked on them";
        return v;
    }
    core::verification v;
    v.what = "F(s) against the integral of f(t) e^(-st) at three real s (Gauss-Legendre)";
    if (!r.has_result) {
        v.what = "nothing checked (the answer is given by cases)";
        return v;
    }
    const ex& s = ctx.s();
    const ex& t = ctx.t();
    // sample inside the conditions the answer holds under (T >= 0 of a delay) too
    core::context within = ctx;
    for (const auto& a : r.assumed) within.add_assumption(a);
    auto params = sample_parameters(r.input + r.result, within);
    if (!params) {
        v.what = "nothing checked (no sample values inside the assumptions)";
        return v;
    }
    ex f = GiNaC::expand(r.input.subs(*params));
    ex F = r.result.subs(*params);
    // split off the delta terms: DiracDelta(t - a, k) -> s^k e^(-a s)
    ex regular = 0, delta_part = 0;
    for (const ex& term : operands(f, GiNaC::is_a<GiNaC::add>(f))) {
        if (!term.has(GiNaC::DiracDelta(GiNaC::wild(0), GiNaC::wild(1)))) {
            regular += term;
            continue;
        }
        ex coeff = 1, arg;
        int order = -1;
        for (const ex& fac : operands(term, GiNaC::is_a<GiNaC::mul>(term))) {
            int k = 0;
            if (core::is_dirac_delta(fac, &k) && order < 0) {
                order = k;
                arg = fac.op(0);
            } else {
                coeff *= fac;
            }
        }
        ex a = -arg.subs(t == 0);
        if (order < 0 || coeff.has(t) || !GiNaC::expand(arg - (t - a)).is_zero() ||
            core::has_symbol(a)) {
            v.what = "nothing checked (a delta term this check does not take)";
            return v;
        }
        delta_part += coeff * GiNaC::pow(s, order) * GiNaC::exp(-a * s);
    }
    auto fc = core::compile_function(regular, t);
    if (!fc) {
        v.what = "nothing checked (f(t) has parts the numeric integral cannot evaluate)";
        return v;
    }
    // the steps of f split the panels
    std::vector<double> breaks;
    for (GiNaC::const_preorder_iterator it = regular.preorder_begin(); it != regular.preorder_end();
         ++it)
        if (core::is_heaviside(*it)) {
            ex a = GiNaC::evalf(-it->op(0).subs(t == 0) / it->op(0).coeff(t, 1));
            if (GiNaC::is_a<numeric>(a) && ex_to<numeric>(a).is_real() && ex_to<numeric>(a) > 0)
                breaks.push_back(ex_to<numeric>(a).to_double());
        }
    double sigma = std::max(0.0, abscissa(F, s));
    v.done = true;
    for (double d : {1.0, 1.7, 2.9}) {
        // a point with three decimals, exact for F and the same for the integral
        long milli = std::lround((sigma + d) * 1000);
        double s0 = milli / 1000.0;
        // integrate far enough that the tail is negligible (t^n factors need longer)
        double T = 60 / d, got = 0, prev = NAN;
        for (int grow = 0; grow < 6; ++grow, T *= 2) {
            got = laplace_integral(*fc, s0, breaks, T);
            if (std::fabs(got - prev) <= 1e-13 * (1 + std::fabs(got))) break;
            prev = got;
        }
        ex want_e = GiNaC::evalf((F - delta_part).subs(s == numeric(milli, 1000)));
        if (!GiNaC::is_a<numeric>(want_e)) {
            v.done = false;
            v.what = "nothing checked (F(s) did not evaluate to a number)";
            return v;
        }
        double want = ex_to<numeric>(GiNaC::real(ex_to<numeric>(want_e))).to_double();
        double err = std::fabs(got - want) / (1 + std::fabs(want));
        v.max_error = std::max(v.max_error, err);
        if (!(err < 1e-7)) v.passed = false;
    }
    return v;
}

} // namespace sdomain::laplace
