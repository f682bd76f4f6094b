#include "response/mode_sum.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sdomain::response {

namespace {

double ipow(double x, int k) {
    double r = 1;
    for (int i = 0; i < k; ++i) r *= x;
    return r;
}

bool is_constant(const mode_sum::term& m) {
    return m.k == 0 && m.p == std::complex<double>(0, 0);
}

constexpr std::size_t anchor_every = 1024;
constexpr int lanes = 4;
constexpr double negligible = 1e-250;

} // namespace

mode_sum::mode_sum(const laplace::compiled_modes& m, double scale) {
    for (const auto& x : m.modes) {
        term t;
        t.c = x.coefficient * scale;
        t.p = x.pole;
        t.k = x.power;
        t.weight = x.conjugate ? 2 : 1;
        t.delay = x.delay;
        if (t.c == std::complex<double>(0, 0)) continue;
        terms_.push_back(t);
    }
}

mode_sum mode_sum::undelayed() const {
    mode_sum r = *this;
    for (auto& t : r.terms_) t.delay = 0;
    return r;
}

double mode_sum::max_delay() const {
    double d = 0;
    for (const auto& t : terms_) d = std::max(d, t.delay);
    return d;
}

double mode_sum::value(double t) const {
    double sum = 0;
    for (const auto& m : terms_) {
        double u = t - m.delay;
        if (u < 0) continue;
        sum += m.weight * (m.c * ipow(u, m.k) * std::exp(m.p * u)).real();
    }
    return sum;
}

void mode_sum::value_and_derivative(double t, double& f, double& df) const {
    f = 0;
    df = 0;
    for (const auto& m : terms_) {
        double u = t - m.delay;
        if (u < 0) continue;
        std::complex<double> e = m.c * std::exp(m.p * u);
        double uk = ipow(u, m.k);
        f += m.weight * (e * uk).real();
        // d/du [u^k e^(pu)] = (k u^(k-1) + p u^k) e^(pu)
        std::complex<double> d = m.p * uk;
        if (m.k > 0) d += static_cast<double>(m.k) * ipow(u, m.k - 1);
        df += m.weight * (e * d).real();
    }
}

double mode_sum::derivative(double t) const {
    double f, df;
    value_and_derivative(t, f, df);
    return df;
}

double mode_sum::constant() const {
    double c = 0;
    for (const auto& m : terms_)
        if (is_constant(m)) c += m.weight * m.c.real();
    return c;
}

bool mode_sum::decays() const {
    for (const auto& m : terms_)
        if (!is_constant(m) && !(m.p.real() < 0)) return false;
    return true;
}

double mode_sum::envelope(double t) const {
    double b = 0;
    for (const auto& m : terms_) {
        if (is_constant(m)) continue;
        double u = t - m.delay;
        if (u < 0) u = 0;
        b += m.weight * std::abs(m.c) * ipow(u, m.k) * std::exp(m.p.real() * u);
    }
    return b;
}

double mode_sum::settled_after(double eps) const {
    // Beyond max(T + k/|Re p|) every term of the envelope decreases.
    double t0 = 0;
    for (const auto& m : terms_) {
        if (is_constant(m)) continue;
        t0 = std::max(t0, m.delay + m.k / -m.p.real());
    }
    if (envelope(t0) < eps) return t0;
    double step = 1;
    for (const auto& m : terms_)
        if (!is_constant(m)) step = std::min(step, 1 / -m.p.real());
    double lo = t0, hi = t0 + step;
    while (!(envelope(hi) < eps)) {
        lo = hi;
        hi = t0 + 2 * (hi - t0);
        if (hi > 1e300) return std::numeric_limits<double>::infinity();
    }
    for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
        double mid = 0.5 * (lo + hi);
        (envelope(mid) < eps ? hi : lo) = mid;
    }
    return hi;
}

double mode_sum::fastest_rate(double t, double scale) const {
    double rate = 0;
    double floor = 1e-14 * std::abs(scale);
    for (const auto& m : terms_) {
        if (is_constant(m)) continue;
        double u = std::max(0.0, t - m.delay);
        double re = m.p.real();
        // still rising (t^k growth, or before its delay) or above the floor
        bool alive = t < m.delay || (m.k > 0 && re < 0 && u < m.k / -re) || re >= 0 ||
                     m.weight * std::abs(m.c) * ipow(u, m.k) * std::exp(re * u) > floor;
        if (alive) rate = std::max(rate, std::abs(m.p));
    }
    return rate;
}

std::vector<double> mode_sum::sample(double t0, double dt, std::size_t n) const {
    std::vector<double> out(n);
    sample(t0, dt, n, out.data());
    return out;
}

void mode_sum::sample(double t0, double dt, std::size_t n, double* out) const {
    std::fill(out, out + n, 0.0);
    for (const auto& m : terms_) {
        // first sample at or after the delay
        std::size_t i0 = 0;
        if (t0 < m.delay) {
            double k = std::ceil((m.delay - t0) / dt - 1e-9);
            if (k >= static_cast<double>(n)) continue;
            i0 = static_cast<std::size_t>(std::max(0.0, k));
            while (i0 < n && t0 + dt * static_cast<double>(i0) - m.delay < 0) ++i0;
        }
        auto u_at = [&](std::size_t i) { return t0 + dt * static_cast<double>(i) - m.delay; };
        if (is_constant(m)) {
            double v = m.weight * m.c.real();
            for (std::size_t i = i0; i < n; ++i) out[i] += v;
            continue;
        }
        const double re = m.p.real();
        const bool real_mode = m.p.imag() == 0 && m.c.imag() == 0;
        const std::complex<double> wl = std::exp(m.p * (dt * lanes)); // lane step
        for (std::size_t base = i0; base < n; base += anchor_every) {
            std::size_t end = std::min(n, base + anchor_every);
            bool last = false;
            double ub = u_at(base);
            if (re < 0 && ub > m.k / -re) {
                // decaying for good: stop where it falls below `negligible` (no subnormals)
                double logmag = std::log(std::abs(m.c) * m.weight) + re * ub +
                                (m.k > 0 ? m.k * std::log(std::max(ub, 1e-300)) : 0.0);
                double left = (std::log(negligible) - logmag) / (re * dt);
                if (!(left > 0)) break;
                if (left < static_cast<double>(end - base)) {
                    end = base + static_cast<std::size_t>(left);
                    last = true;
                    if (end == base) break;
                }
            }
            if (real_mode) {
                double z[lanes];
                for (int j = 0; j < lanes; ++j)
                    z[j] = m.weight * m.c.real() * std::exp(re * u_at(base + j));
                const double w = wl.real();
                std::size_t i = base;
                if (m.k == 0) {
                    for (; i + lanes <= end; i += lanes)
                        for (int j = 0; j < lanes; ++j) {
                            out[i + j] += z[j];
                            z[j] *= w;
                        }
                } else {
                    for (; i + lanes <= end; i += lanes)
                        for (int j = 0; j < lanes; ++j) {
                            out[i + j] += z[j] * ipow(u_at(i + j), m.k);
                            z[j] *= w;
                        }
                }
                for (int j = 0; i + j < end; ++j) out[i + j] += z[j] * ipow(u_at(i + j), m.k);
            } else {
                double zr[lanes], zi[lanes];
                for (int j = 0; j < lanes; ++j) {
                    std::complex<double> z = m.weight * m.c * std::exp(m.p * u_at(base + j));
                    zr[j] = z.real();
                    zi[j] = z.imag();
                }
                const double wr = wl.real(), wi = wl.imag();
                std::size_t i = base;
                if (m.k == 0) {
                    for (; i + lanes <= end; i += lanes)
                        for (int j = 0; j < lanes; ++j) {
                            out[i + j] += zr[j];
                            double a = zr[j] * wr - zi[j] * wi;
                            zi[j] = zr[j] * wi + zi[j] * wr;
                            zr[j] = a;
                        }
                } else {
                    for (; i + lanes <= end; i += lanes)
                        for (int j = 0; j < lanes; ++j) {
                            out[i + j] += zr[j] * ipow(u_at(i + j), m.k);
                            double a = zr[j] * wr - zi[j] * wi;
                            zi[j] = zr[j] * wi + zi[j] * wr;
                            zr[j] = a;
                        }
                }
                for (int j = 0; i + j < end; ++j) out[i + j] += zr[j] * ipow(u_at(i + j), m.k);
            }
            if (last) break;
        }
    }
}

} // namespace sdomain::response
