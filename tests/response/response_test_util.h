// Helpers shared by the response tests: parsing in the right domain, numeric equality of
// time functions, and an independent simulation of a transfer function's step response.
#pragma once

#include "core/assumptions.h"
#include "core/context.h"
#include "core/parser.h"
#include "support/expr.h"
#include "core/print.h"
#include "laplace/forward.h"

#include <Eigen/Dense>
#include <ginac/ginac.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace rt {

using test_support::s_expr;

inline GiNaC::ex t_expr(const std::string& text, sdomain::core::context& ctx) {
    sdomain::core::parse_options o;
    o.where = sdomain::core::domain::t_domain;
    return sdomain::core::parse(text, ctx, o).value;
}

using test_support::any_expr;

/// a == b as functions of t (and the parameters at `values`), 30 digits, at 3 times
inline bool same_values(const GiNaC::ex& a, const GiNaC::ex& b, const sdomain::core::context& ctx,
                        GiNaC::exmap values = {}) {
    long old = GiNaC::Digits;
    GiNaC::Digits = 30;
    bool ok = true;
    for (double tv : {0.3, 1.1, 2.7}) {
        values[ctx.t()] = GiNaC::numeric(tv);
        GiNaC::ex d = GiNaC::evalf((a - b).subs(values));
        GiNaC::ex m = GiNaC::evalf(GiNaC::abs(b.subs(values)) + 1);
        if (!GiNaC::is_a<GiNaC::numeric>(d) || !GiNaC::is_a<GiNaC::numeric>(m) ||
            GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(d)) >
                GiNaC::numeric(1, 1000000000000LL) * GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(m)))
            ok = false;
    }
    GiNaC::Digits = old;
    return ok;
}

inline double to_double(const GiNaC::ex& e) {
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e)).to_double();
}

/// The specs read off an independent simulation: the step response of N(s)/D(s) (numeric
/// coefficients, highest power first, D monic after scaling) in controllable canonical
/// form, integrated by classical Runge-Kutta with a fixed fine step; levels by linear
/// interpolation between samples, the peak by a parabola through three samples. Mp is the
/// overshoot at the first peak tp, Mp_max the largest one (at t_max).
struct simulated_specs {
    double final_value = 0;
    std::optional<double> td, t10, t90, t100, tp, t_max;
    double Mp = 0, Mp_max = 0, ts = 0;
};

inline simulated_specs simulate_step(std::vector<double> num, std::vector<double> den, double h,
                                     double t_end, double band) {
    int n = static_cast<int>(den.size()) - 1;
    double a0 = den[0];
    for (auto& d : den) d /= a0;
    for (auto& c : num) c /= a0;
    std::vector<double> b(n + 1, 0.0); // numerator padded to degree n, highest first
    for (size_t i = 0; i < num.size(); ++i) b[n + 1 - num.size() + i] = num[i];
    // x' = A x + B u, y = C x + D u; state x = (z, z', ..., z^(n-1)) with D(p) z = u
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i + 1 < n; ++i) A(i, i + 1) = 1;
    for (int j = 0; j < n; ++j) A(n - 1, j) = -den[n - j];
    Eigen::VectorXd B = Eigen::VectorXd::Zero(n);
    B(n - 1) = 1;
    Eigen::RowVectorXd C(n);
    double D = b[0];
    for (int j = 0; j < n; ++j) C(j) = b[n - j] - D * den[n - j];
    auto f = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return A * x + B; };
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    simulated_specs s;
    s.final_value = b[n] / den[n];
    long steps = static_cast<long>(t_end / h);
    std::vector<double> y(steps + 1);
    for (long k = 0; k <= steps; ++k) {
        y[k] = (C * x)(0) + D;
        Eigen::VectorXd k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2),
                        k4 = f(x + h * k3);
        x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    for (auto& v : y) v /= s.final_value;
    auto first = [&](double L) -> std::optional<double> {
        if (y[0] >= L) return 0.0;
        for (long k = 1; k <= steps; ++k)
            if (y[k] >= L) return h * (k - 1 + (L - y[k - 1]) / (y[k] - y[k - 1]));
        return std::nullopt;
    };
    s.td = first(0.5);
    s.t10 = first(0.1);
    s.t90 = first(0.9);
    s.t100 = first(1.0);
    auto vertex = [&](long k, double& t, double& v) {
        double ym = y[k - 1], y0 = y[k], yp = y[k + 1];
        double den2 = ym - 2 * y0 + yp;
        double d = den2 == 0 ? 0 : 0.5 * (ym - yp) / den2;
        t = h * (k + d);
        v = y0 - 0.25 * (ym - yp) * d;
    };
    auto peak = [&](double t, double v) {
        if (!s.tp) {
            s.tp = t;
            s.Mp = v - 1;
        }
        if (v - 1 > s.Mp_max) {
            s.Mp_max = v - 1;
            s.t_max = t;
        }
    };
    if (y[0] > 1 && y[1] <= y[0]) peak(0.0, y[0]);
    for (long k = 1; k < steps; ++k)
        if (y[k] > y[k - 1] && y[k] >= y[k + 1] && y[k] > 1) {
            double t, v;
            vertex(k, t, v);
            peak(t, v);
        }
    long last = -1;
    for (long k = 0; k <= steps; ++k)
        if (std::abs(y[k] - 1) > band) last = k;
    if (last >= 0 && last < steps) {
        double edge = y[last] > 1 ? 1 + band : 1 - band;
        s.ts = h * (last + (edge - y[last]) / (y[last + 1] - y[last]));
    }
    return s;
}

/// |a - b| <= rel * max(|a|, |b|) (relative, with 1e-12 absolute slack for zeros)
inline bool close(double a, double b, double rel) {
    return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + 1e-12;
}

} // namespace rt
