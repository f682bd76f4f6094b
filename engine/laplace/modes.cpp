#include "laplace/modes.h"

#include "core/errors.h"
#include "core/numeric_roots.h"
#include "core/print.h"

#include <cmath>

namespace sdomain::laplace {

using GiNaC::ex;

namespace {

std::complex<double> value(const ex& e, const GiNaC::exmap& values, const char* what) {
    ex v = GiNaC::evalf(values.empty() ? e : e.subs(values));
    if (!GiNaC::is_a<GiNaC::numeric>(v))
        throw unsupported_error(std::string("compile_modes: the ") + what + " " + core::to_text(e) +
                                " is not a number (give every parameter a value)");
    return core::to_complex(GiNaC::ex_to<GiNaC::numeric>(v));
}

double factorial(int k) {
    double f = 1;
    for (int i = 2; i <= k; ++i) f *= i;
    return f;
}

double power(double x, int k) {
    double r = 1;
    for (int i = 0; i < k; ++i) r *= x;
    return r;
}

} // namespace

compiled_modes compile_modes(const inverse_result& r, const GiNaC::exmap& values) {
    if (!r.has_result)
        throw unsupported_error("compile_modes: the answer is split into cases; compile one case");
    compiled_modes out;
    for (const auto& t : r.terms) {
        std::complex<double> p = value(t.pole, values, "pole");
        double T = value(t.delay, values, "delay").real();
        for (size_t j = 0; j < t.coefficients.size(); ++j) {
            std::complex<double> c = value(t.coefficients[j], values, "coefficient");
            if (c == std::complex<double>(0, 0)) continue;
            mode m;
            m.coefficient =
                c / factorial(static_cast<int>(j)); // c_j/(s-p)^(j+1) <-> c_j t^j/j! e^(pt)
            m.power = static_cast<int>(j);
            m.pole = p;
            m.conjugate = t.conjugate;
            m.delay = T;
            out.modes.push_back(m);
        }
    }
    for (const auto& im : r.impulses)
        out.impulses.push_back({im.order,
                                value(im.coefficient, values, "impulse coefficient").real(),
                                value(im.delay, values, "delay").real()});
    return out;
}

double compiled_modes::operator()(double t) const {
    double sum = 0;
    for (const auto& m : modes) {
        double u = t - m.delay;
        if (u < 0) continue;
        std::complex<double> v = m.coefficient * power(u, m.power) * std::exp(m.pole * u);
        sum += m.conjugate ? 2 * v.real() : v.real();
    }
    return sum;
}

std::vector<double> compiled_modes::sample(double t0, double dt, size_t n) const {
    std::vector<double> out(n, 0.0);
    for (const auto& m : modes) {
        std::complex<double> step = std::exp(m.pole * dt);
        std::complex<double> e;
        for (size_t i = 0; i < n; ++i) {
            double t = t0 + dt * static_cast<double>(i);
            double u = t - m.delay;
            if (u < 0) continue;
            if (i % 1024 == 0 || t - dt - m.delay < 0)
                e = std::exp(m.pole * u);
            else
                e *= step;
            std::complex<double> v = m.coefficient * power(u, m.power) * e;
            out[i] += m.conjugate ? 2 * v.real() : v.real();
        }
    }
    return out;
}

} // namespace sdomain::laplace
