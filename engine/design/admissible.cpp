#include "design/admissible.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/prose.h"
#include "frequency/crossings.h"
#include "frequency/nyquist.h"
#include "response/specs.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

namespace sdomain::design {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// An expression holds no float (then it is exact).
bool exact_expr(const ex& e) {
    if (GiNaC::is_a<numeric>(e))
        return GiNaC::ex_to<numeric>(e).is_rational() || GiNaC::ex_to<numeric>(e).is_crational();
    for (size_t i = 0; i < e.nops(); ++i)
        if (!exact_expr(e.op(i))) return false;
    return true;
}

double to_double(const ex& e) {
    ex v = GiNaC::evalf(e);
    return GiNaC::is_a<numeric>(v) ? GiNaC::ex_to<numeric>(v).real().to_double() : std::nan("");
}

gain_end finite_end(const ex& value, bool open, const std::string& reason) {
    gain_end e;
    e.exact = value;
    e.has_exact = exact_expr(value);
    e.value = to_double(value);
    e.open = open;
    e.reason = reason;
    return e;
}

gain_end zero_end() {
    return finite_end(0, true, "K > 0");
}

gain_end infinite_end() {
    gain_end e;
    e.infinite = true;
    e.open = true;
    return e;
}

// {K >= b} or {K <= b} within K > 0.
std::vector<gain_interval_set> at_least(const ex& b, const std::string& reason) {
    if (to_double(b) <= 0) return {{zero_end(), infinite_end()}};
    return {{finite_end(b, false, reason), infinite_end()}};
}

std::vector<gain_interval_set> at_most(const ex& b, const std::string& reason) {
    if (to_double(b) <= 0) return {};
    return {{zero_end(), finite_end(b, false, reason)}};
}

// The stable intervals of K > 0, from the Nyquist count (its ends the crossing values).
spec_constraint stability_set(const frequency::open_loop& loop) {
    spec_constraint c;
    c.name = "stability";
    c.limit = 0;
    c.method = "the Nyquist count between the crossing values, checked by Routh";
    frequency::nyquist_result ny = frequency::count_encirclements(loop, false, false);
    for (const frequency::gain_interval& g : ny.ranges) {
        if (!g.stable || (!g.upper_infinite && g.upper_value <= 0)) continue;
        gain_interval_set s;
        s.lower = g.lower_infinite || g.lower_value <= 0 ? zero_end()
                                                         : finite_end(g.lower, true, "stability");
        s.upper = g.upper_infinite ? infinite_end() : finite_end(g.upper, true, "stability");
        c.exact = c.exact && s.lower.has_exact && (s.upper.infinite || s.upper.has_exact);
        c.set.push_back(s);
    }
    return c;
}

// e_ss through the static error constant of the input's order q (0 step, 1 ramp, 2
// parabola): K·c with c = lim s^type L0 when type = q; 0 above, infinite below.
spec_constraint error_set(const admissible_result& r, int q, const numeric& E,
                          const std::string& name) {
    spec_constraint c;
    c.name = name;
    c.limit = E;
    c.method = "the static error constant";
    if (r.type > q) {
        c.set = {{zero_end(), infinite_end()}};
        c.notes.push_back("The loop's type is above the input's order: " +
                          core::math("e_ss = 0", "e_{ss} = 0") + " for every K.");
        return c;
    }
    if (r.type < q) {
        c.notes.push_back("The loop's type is below the input's order: " +
                          core::math("e_ss = oo", "e_{ss} = \\infty") + " for every K.");
        return c;
    }
    numeric k0 = GiNaC::ex_to<numeric>(r.error_constant), a = abs(k0);
    if (k0.is_zero()) { // a zero of L0 at s = 0: the output settles at 0, e_ss = 1 for any K
        if (E >= 1) c.set = {{zero_end(), infinite_end()}};
        c.notes.push_back("The loop has a zero at the origin: the step response settles at 0, "
                          "so " +
                          core::math("e_ss = 1", "e_{ss} = 1") + " for every K.");
        return c;
    }
    if (q > 0) {
        c.set = at_least(1 / (E * a), name); // 1/(K|c|) <= E
        return c;
    }
    // |1/(1 + K c)| <= E  <=>  |1 + K c| >= 1/E
    if (k0 > 0) {
        c.set = at_least((1 / E - 1) / k0, name);
        return c;
    }
    if (E > 1) c.set = at_most((1 - 1 / E) / a, name);
    std::vector<gain_interval_set> high = at_least((1 + 1 / E) / a, name);
    c.set.insert(c.set.end(), high.begin(), high.end());
    return c;
}

// Mp and tp of the second-order closed loop d2 s² + d1 s + d0 + K n0 (no zeros), exactly.
bool second_order(const frequency::open_loop& loop) {
    return loop.den.degree() == 2 && loop.num.degree() == 0 && loop.num.coeff(0) > 0 &&
           loop.den.coeff(1) > 0 && loop.delay.is_zero();
}

spec_constraint second_order_set(const frequency::open_loop& loop, const std::string& name,
                                 const numeric& limit) {
    spec_constraint c;
    c.name = name;
    c.limit = limit;
    numeric d0 = loop.den.coeff(0), d1 = loop.den.coeff(1), d2 = loop.den.coeff(2),
            n0 = loop.num.coeff(0);
    if (name == "Mp") {
        c.method = core::math("zeta", "\\zeta") + " of the second-order closed loop";
        if (limit >= 1) return c.set = {{zero_end(), infinite_end()}}, c;
        // ζ >= ζm with ζm² = ln²Mp/(π² + ln²Mp) (ζm = 1 for Mp = 0)
        ex zm2 = limit.is_zero()
                     ? ex(1)
                     : GiNaC::pow(GiNaC::log(ex(1 / limit)), 2) /
                           (GiNaC::pow(GiNaC::Pi, 2) + GiNaC::pow(GiNaC::log(ex(1 / limit)), 2));
        c.set = at_most(GiNaC::expand(GiNaC::normal((d1 * d1 / (4 * d2 * zm2) - d0) / n0)), name);
        return c;
    }
    // tp = π/ωd <= T  <=>  ωd² = (d0 + K n0)/d2 − d1²/(4 d2²) >= π²/T²
    c.method = core::math("omega_d", "\\omega_d") + " of the second-order closed loop";
    c.set = at_least(
        GiNaC::normal((d2 * GiNaC::pow(GiNaC::Pi, 2) / (limit * limit) + d1 * d1 / (4 * d2) - d0) /
                      n0),
        name);
    return c;
}

// The spec's value at a rational gain from the exact step response (nullopt: not met —
// unstable, no peak, ...).
// The step specs at one gain (Mp, tp, ts, tr; nullopt each when there is none), kept for the
// other specs asked about the same gain: one exact step response per gain.
using spec_sample = std::array<std::optional<double>, 4>;
using spec_cache = std::map<std::string, spec_sample>;

spec_sample specs_at(const frequency::open_loop& loop, const numeric& k, int band,
                     const core::context& ctx, spec_cache& cache) {
    std::string key = core::to_text(k);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    const ex& s = ctx.s();
    ex N = loop.num.to_expr(s) * k, T = N / (loop.den.to_expr(s) + N);
    spec_sample v;
    try {
        response::specs_options so;
        so.band_percent = band;
        so.steps = false;
        response::specs_result r = response::analyze_specs(T, ctx, so);
        v = {r.Mp.value ? *r.Mp.value : 0.0, r.tp.value, r.ts.value, r.tr.value};
    } catch (const unsupported_error&) { // unstable at k, ...
    }
    return cache[key] = v;
}

std::optional<double> spec_at(const frequency::open_loop& loop, const std::string& name,
                              const numeric& k, int band, const core::context& ctx,
                              spec_cache& cache) {
    spec_sample v = specs_at(loop, k, band, ctx, cache);
    return v[name == "Mp" ? 0 : name == "tp" ? 1 : name == "ts" ? 2 : 3];
}

numeric rational_near(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.12g", x);
    return frequency::rational_of_decimal(buf);
}

// The set where spec_at <= limit, on a geometric grid of K over each stable interval, each
// change of verdict bisected to 1e-9 (relative).
spec_constraint sampled_set(const frequency::open_loop& loop, const spec_constraint& stable,
                            const std::string& name, const numeric& limit, double scale, int band,
                            const core::context& ctx, spec_cache& cache) {
    spec_constraint c;
    c.name = name;
    c.limit = limit;
    c.exact = false;
    c.method = "the exact step response at each gain, bracketed and bisected (where the other "
               "specifications hold)";
    double L = limit.to_double();
    auto ok = [&](double k) {
        auto v = spec_at(loop, name, rational_near(k), band, ctx, cache);
        return v && *v <= L;
    };
    for (const gain_interval_set& iv : stable.set) {
        double lo = iv.lower.value, hi = iv.upper.infinite ? 0 : iv.upper.value;
        double a = lo > 0 ? lo : (hi > 0 ? hi : scale) * 1e-4, b = hi > 0 ? hi : scale * 1e3;
        const int n = 48;
        std::vector<double> ks(n);
        std::vector<char> pass(n);
        for (int i = 0; i < n; ++i) {
            ks[i] = a * std::pow(b / a, (i + 0.5) / n);
            pass[i] = ok(ks[i]);
        }
        auto bisect = [&](double x, double y) { // verdict(x) != verdict(y)
            bool px = ok(x);
            while (y / x - 1 > 1e-9) {
                double m = std::sqrt(x * y);
                (ok(m) == px ? x : y) = m;
            }
            gain_end e = finite_end(rational_near(std::sqrt(x * y)), false, name);
            e.has_exact = false; // a bracket, not the end itself
            return e;
        };
        for (int i = 0; i < n; ++i) {
            if (!pass[i] || (i > 0 && pass[i - 1])) continue;
            gain_interval_set s;
            s.lower = i == 0 ? iv.lower : bisect(ks[i - 1], ks[i]);
            int j = i;
            while (j + 1 < n && pass[j + 1]) ++j;
            s.upper = j == n - 1 ? iv.upper : bisect(ks[j], ks[j + 1]);
            c.set.push_back(s);
        }
        auto K_is = [](double k) {
            return core::math(core::math_line().note("K = ", "K = ")
                              << frequency::shown_number(numeric(k)));
        };
        if (iv.upper.infinite && pass[n - 1])
            c.notes.push_back(c.name + ": checked up to " + K_is(b) +
                              "; beyond, the verdict there is taken to hold.");
        if (!(lo > 0) && pass[0])
            c.notes.push_back(c.name + ": checked down to " + K_is(a) +
                              "; below, the verdict there is taken to hold.");
    }
    return c;
}

// The larger of two lower ends / the smaller of two upper ends (ties: the open one).
const gain_end& tighter_lower(const gain_end& a, const gain_end& b) {
    if (a.value != b.value) return a.value > b.value ? a : b;
    return a.open ? a : b;
}

const gain_end& tighter_upper(const gain_end& a, const gain_end& b) {
    if (a.infinite != b.infinite) return a.infinite ? b : a;
    if (a.value != b.value) return a.value < b.value ? a : b;
    return a.open ? a : b;
}

std::vector<gain_interval_set> intersect(const std::vector<gain_interval_set>& x,
                                         const std::vector<gain_interval_set>& y) {
    std::vector<gain_interval_set> out;
    for (const auto& p : x)
        for (const auto& q : y) {
            gain_interval_set s{tighter_lower(p.lower, q.lower), tighter_upper(p.upper, q.upper)};
            bool nonempty = s.upper.infinite || s.lower.value < s.upper.value ||
                            (s.lower.value == s.upper.value && !s.lower.open && !s.upper.open);
            if (nonempty) out.push_back(s);
        }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.lower.value < b.lower.value; });
    return out;
}

// The static error constant of L0 for its type: lim s^type L0(s).
void error_constant(admissible_result& r) {
    r.type = std::max(0, r.loop.origin_poles);
    r.error_constant =
        r.loop.num.coeff(0).is_zero() ? numeric(0) : r.loop.num.coeff(0) / r.loop.den.coeff(r.type);
}

void check_request(const spec_request& q) {
    if (q.mp && (*q.mp < 0 || *q.mp >= 1))
        throw input_error("--mp: the overshoot must be in [0, 100%), not " + core::to_text(*q.mp));
    for (auto [v, name] : {std::pair{q.ts, "ts"},
                           {q.tr, "tr"},
                           {q.tp, "tp"},
                           {q.ess_step, "ess-step"},
                           {q.ess_ramp, "ess-ramp"},
                           {q.ess_parabola, "ess-parabola"}})
        if (v && !(*v > 0))
            throw input_error(std::string("--") + name + ": a positive number expected, not " +
                              core::to_text(*v));
}

// One spec's set as a line: "K >= 10", "0 < K <= 2.86", "no K".
core::math_line set_line(const spec_constraint& c, const ex& K) {
    core::math_line m;
    if (c.set.empty()) return m.note("no ", "\\text{no } ") << K, m;
    for (size_t i = 0; i < c.set.size(); ++i) {
        const auto& iv = c.set[i];
        if (i) m.note("  or  ", "\\quad\\text{or}\\quad ");
        auto val = [](const gain_end& e) {
            return e.has_exact ? e.exact : ex(frequency::shown_number(numeric(e.value)));
        };
        if (iv.upper.infinite) {
            m << K;
            m.note(iv.lower.open ? " > " : " >= ", iv.lower.open ? " > " : " \\ge ")
                << val(iv.lower);
            continue;
        }
        m << val(iv.lower);
        m.note(iv.lower.open ? " < " : " <= ", iv.lower.open ? " < " : " \\le ") << K;
        m.note(iv.upper.open ? " < " : " <= ", iv.upper.open ? " < " : " \\le ") << val(iv.upper);
    }
    return m;
}

// The course's way to each spec's bound on K.
void add_steps(admissible_result& r) {
    using core::math;
    ex K = r.loop.symbolic_gain ? r.gain : ex(GiNaC::symbol("k"));
    ex s = GiNaC::symbol("s");
    const char* constant[] = {"K_p", "K_v", "K_a"};
    for (const spec_constraint& c : r.specs) {
        core::step* st = nullptr;
        if (c.name == "stability") {
            st = &r.steps.add("Stability",
                              "The closed loop is stable (the Nyquist count, checked by "
                              "Routh) for:");
        } else if (c.name.rfind("ess_", 0) == 0) {
            int q = c.name == "ess_step" ? 0 : c.name == "ess_ramp" ? 1 : 2;
            st = &r.steps.add("The steady-state error", "The static error constant of the type-" +
                                                            std::to_string(r.type) +
                                                            " loop, and the error it leaves:");
            if (r.type == q) {
                core::math_line m;
                std::string lim = q == 0   ? "lim_{s->0} L(s)"
                                  : q == 1 ? "lim_{s->0} s*L(s)"
                                           : "lim_{s->0} s^2*L(s)";
                std::string liml = q == 0   ? "\\lim_{s\\to 0} L(s)"
                                   : q == 1 ? "\\lim_{s\\to 0} s\\,L(s)"
                                            : "\\lim_{s\\to 0} s^2 L(s)";
                m.note(std::string(constant[q]) + " = " + lim + " = ",
                       std::string(constant[q]) + " = " + liml + " = ")
                    << K * r.error_constant;
                st->math.push_back(m);
                core::math_line e;
                e.note("e_ss = ", "e_{ss} = ")
                    << (q == 0 ? 1 / (1 + K * r.error_constant) : 1 / (K * r.error_constant));
                e.note(" <= ", " \\le ") << c.limit;
                st->math.push_back(e);
            }
        } else if (!c.searched) {
            st = &r.steps.add("The " + c.name,
                              "Not searched: the other specifications leave no gain.");
        } else if (second_order(r.loop) && (c.name == "Mp" || c.name == "tp")) {
            numeric d0 = r.loop.den.coeff(0), d1 = r.loop.den.coeff(1), d2 = r.loop.den.coeff(2),
                    n0 = r.loop.num.coeff(0);
            st = &r.steps.add(
                "The second-order closed loop",
                "From " +
                    math(core::math_line().note("s^2 + 2*zeta*omega_n*s + omega_n^2 = ",
                                                "s^2 + 2\\zeta\\omega_n s + \\omega_n^2 = ")
                         << GiNaC::expand((d2 * GiNaC::pow(s, 2) + d1 * s + d0 + K * n0) / d2)) +
                    ":");
            core::math_line m;
            if (c.name == "Mp") {
                m.note("zeta = ", "\\zeta = ") << d1 / (2 * GiNaC::sqrt(d2 * (d0 + K * n0)));
                m.note(" >= ", " \\ge ");
                m.note("ln(1/Mp)/sqrt(pi^2 + ln(1/Mp)^2)",
                       "\\frac{\\ln(1/M_p)}{\\sqrt{\\pi^2 + \\ln^2(1/M_p)}}");
                double L = std::log(1 / GiNaC::ex_to<numeric>(c.limit).to_double());
                if (!GiNaC::ex_to<numeric>(c.limit).is_zero())
                    m.note(" = ", " = ")
                        << frequency::shown_number(numeric(L / std::hypot(M_PI, L)));
            } else {
                m.note("omega_d^2 = ", "\\omega_d^2 = ")
                    << GiNaC::expand((d0 + K * n0) / d2 - d1 * d1 / (4 * d2 * d2));
                m.note(" >= (pi/tp)^2", " \\ge (\\pi/t_p)^2");
            }
            st->math.push_back(m);
        } else {
            st = &r.steps.add("The " + c.name + " of the exact step response",
                              "Computed from the closed form of the step response at each gain, "
                              "the ends bracketed and bisected:");
        }
        if (!c.searched) continue;
        core::math_line res;
        if (c.name != "stability") res.note("=>  ", "\\Rightarrow\\ ");
        for (auto& piece : set_line(c, K).pieces) res.pieces.push_back(piece);
        st->math.push_back(res);
    }
}

} // namespace

admissible_result admissible_gains(const ex& G, const spec_request& req, core::context& ctx,
                                   bool steps) {
    check_request(req);
    admissible_result r;
    r.loop = frequency::make_open_loop(G, 1, ctx, {"design", true, true});
    if (!r.loop.delay.is_zero())
        throw unsupported_error("design with specifications: a loop with a delay is not supported");
    r.gain = r.loop.gain;
    error_constant(r);
    r.specs.push_back(stability_set(r.loop));
    auto add = [&](spec_constraint c) { r.specs.push_back(std::move(c)); };
    if (req.ess_step) add(error_set(r, 0, *req.ess_step, "ess_step"));
    if (req.ess_ramp) add(error_set(r, 1, *req.ess_ramp, "ess_ramp"));
    if (req.ess_parabola) add(error_set(r, 2, *req.ess_parabola, "ess_parabola"));
    bool so = second_order(r.loop);
    if (req.mp && so) add(second_order_set(r.loop, "Mp", *req.mp));
    if (req.tp && so) add(second_order_set(r.loop, "tp", *req.tp));
    // the scale of the sampled search: the largest finite end met so far (at least 1)
    double scale = 1;
    for (const auto& c : r.specs)
        for (const auto& iv : c.set) {
            scale = std::max(scale, iv.lower.value);
            if (!iv.upper.infinite) scale = std::max(scale, iv.upper.value);
        }
    // the sampled specs are searched only where the exact ones leave gains (the admissible
    // set lies there); none is searched when that window is empty
    spec_cache cache;
    spec_constraint window = r.specs.front();
    for (size_t i = 1; i < r.specs.size(); ++i) window.set = intersect(window.set, r.specs[i].set);
    for (auto [v, name] : {std::pair{so ? std::nullopt : req.mp, "Mp"},
                           {so ? std::nullopt : req.tp, "tp"},
                           {req.ts, "ts"},
                           {req.tr, "tr"}}) {
        if (!v) continue;
        if (window.set.empty()) {
            spec_constraint c;
            c.name = name;
            c.limit = *v;
            c.searched = false;
            c.exact = false;
            c.method = "not searched: the other specifications leave no gain";
            add(c);
            continue;
        }
        add(sampled_set(r.loop, window, name, *v, scale, req.band_percent, ctx, cache));
    }
    r.admissible = r.specs.front().set;
    for (size_t i = 1; i < r.specs.size(); ++i)
        r.admissible = intersect(r.admissible, r.specs[i].set);
    for (const auto& c : r.specs) {
        r.exact = r.exact && c.exact;
        r.notes.insert(r.notes.end(), c.notes.begin(), c.notes.end());
    }
    r.band_percent = req.band_percent;
    if (steps) add_steps(r);
    return r;
}

namespace {

// The spec's value at the gain k, by the formula (e_ss) or the exact step response.
std::optional<double> value_at(const admissible_result& r, const spec_constraint& c, double k,
                               const core::context& ctx, spec_cache& cache) {
    double e = GiNaC::ex_to<numeric>(r.error_constant).to_double();
    if (c.name == "ess_step") return r.type > 0 ? 0.0 : std::abs(1 / (1 + k * e));
    if (c.name == "ess_ramp" || c.name == "ess_parabola") {
        int q = c.name == "ess_ramp" ? 1 : 2;
        if (r.type > q) return 0.0;
        if (r.type < q) return std::nullopt;
        return 1 / (k * std::abs(e));
    }
    return spec_at(r.loop, c.name, rational_near(k), r.band_percent, ctx, cache);
}

bool met(const std::optional<double>& v, const spec_constraint& c) {
    return v && *v <= GiNaC::ex_to<numeric>(c.limit).to_double() * (1 + 1e-12);
}

bool stable_numerically(const frequency::open_loop& loop, double k) {
    core::qpoly chr = loop.den + loop.num * rational_near(k);
    for (const auto& z : core::solve_numeric(core::squarefree_part(chr), 20).roots)
        if (!(core::to_complex(z).real() < 0)) return false;
    return true;
}

} // namespace

core::verification verify_admissible(const admissible_result& r, const core::context& ctx) {
    core::verification v;
    spec_cache cache;
    v.done = true;
    v.what = "stability by numeric roots and every spec at a gain inside each interval; each "
             "spec's ends by its value there";
    auto fail = [&](double err) {
        v.max_error = std::max(v.max_error, err);
        if (err > 1e-6) v.passed = false;
    };
    for (const auto& iv : r.admissible) {
        double k =
            iv.upper.infinite ? 2 * iv.lower.value + 1 : (iv.lower.value + iv.upper.value) / 2;
        if (!stable_numerically(r.loop, k)) fail(1);
        for (const auto& c : r.specs)
            if (c.name != "stability" && !met(value_at(r, c, k, ctx, cache), c)) fail(1);
    }
    for (const auto& c : r.specs) {
        if (c.name == "stability") continue;
        double limit = GiNaC::ex_to<numeric>(c.limit).to_double();
        for (const auto& iv : c.set)
            for (const gain_end* e : {&iv.lower, &iv.upper}) {
                if (e->infinite || e->reason != c.name || e->value <= 0) continue;
                if (c.exact) {
                    auto x = value_at(r, c, e->value, ctx, cache);
                    fail(x ? std::abs(*x - limit) / std::max(1.0, limit) : 1);
                } else {
                    bool in = met(value_at(r, c, e->value * (e == &iv.lower ? 1 + 1e-6 : 1 - 1e-6),
                                           ctx, cache),
                                  c),
                         out = met(value_at(r, c, e->value * (e == &iv.lower ? 1 - 1e-6 : 1 + 1e-6),
                                            ctx, cache),
                                   c);
                    if (!in || out) fail(1);
                }
            }
    }
    return v;
}

} // namespace sdomain::design
