#include "core/numeric_roots.h"

#include "core/deadline.h"
#include "core/digits.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::numeric;

std::complex<double> to_complex(const numeric& z) {
    return {z.real().to_double(), z.imag().to_double()};
}

namespace {


numeric to_float(double x) { return numeric(x); }

numeric from_complex(std::complex<double> z) {
    return to_float(z.real()) + GiNaC::I * to_float(z.imag());
}

// p(x) and p'(x) by Horner in long floats.
void horner(const qpoly& p, const numeric& x, numeric& v, numeric& d) {
    v = 0;
    d = 0;
    const auto& c = p.coeffs();
    for (auto it = c.rbegin(); it != c.rend(); ++it) {
        d = d * x + v;
        v = v * x + *it;
    }
}

// Fujiwara's bound: every root has |z| <= 2 max_k |a_(n-k) / a_n|^(1/k) (in doubles of
// the logarithms, so that huge coefficients do not overflow).
numeric cauchy_bound(const qpoly& p) {
    int n = p.degree();
    double lc = std::log(GiNaC::abs(p.leading()).to_double() > 0 ? GiNaC::abs(p.leading()).to_double() : 1);
    double best = -1e300;
    for (int k = 1; k <= n; ++k) {
        numeric a = GiNaC::abs(p.coeff(n - k));
        if (a.is_zero()) continue;
        // log|a| from the digits for numbers beyond double range
        double la = a.to_double();
        la = std::isfinite(la) && la > 0 ? std::log(la)
                                         : std::log(10.0) * (GiNaC::numeric(a.numer()).int_length() -
                                                             GiNaC::numeric(a.denom()).int_length()) / std::log2(10.0);
        best = std::max(best, (la - lc) / k);
    }
    double b = 2 * std::exp(std::min(best, 700.0));
    return numeric(std::max(b, 1.0));
}

bool newton(const qpoly& p, numeric& x, int digits) {
    numeric tol = GiNaC::pow(numeric(10), numeric(-digits));
    numeric far = 4 * cauchy_bound(p); // an iterate beyond every root has diverged
    for (int it = 0; it < 80; ++it) {
        numeric v, d;
        horner(p, x, v, d);
        if (v.is_zero()) return true;
        if (d.is_zero()) return false;
        numeric step = v / d;
        x -= step;
        if (GiNaC::abs(x) > far) return false;
        numeric scale = GiNaC::abs(x);
        if (scale < 1) scale = 1;
        if (GiNaC::abs(step) <= tol * scale) return true;
    }
    return false;
}

// Durand-Kerner on all roots at once (fallback when Newton runs two roots together).
bool durand_kerner(const qpoly& p, std::vector<numeric>& z, int digits) {
    qpoly m = p.monic();
    numeric tol = GiNaC::pow(numeric(10), numeric(-digits));
    numeric far = 4 * cauchy_bound(p);
    size_t n = z.size();
    for (int it = 0; it < 500; ++it) {
        check_deadline();
        numeric worst = 0;
        for (size_t i = 0; i < n; ++i) {
            numeric v, d;
            horner(m, z[i], v, d);
            numeric den = 1;
            for (size_t j = 0; j < n; ++j)
                if (j != i) den *= z[i] - z[j];
            if (den.is_zero()) den = tol;
            numeric step = v / den;
            z[i] -= step;
            if (GiNaC::abs(z[i]) > far) return false; // diverged
            numeric scale = std::max(numeric(1), GiNaC::abs(z[i]));
            worst = std::max(worst, GiNaC::abs(step) / scale);
        }
        if (worst <= tol) return true;
    }
    return false;
}

} // namespace

numeric_roots solve_numeric(const qpoly& p, int digits) {
    numeric_roots out;
    out.digits = std::max(digits, 16);
    int n = p.degree();
    if (n < 1) return out;
    digits_guard guard(out.digits + 10);

    // Starting values: eigenvalues of the companion matrix of the monic polynomial.
    std::vector<std::complex<double>> start;
    if (n == 1) {
        start.push_back((-p.coeff(0) / p.coeff(1)).to_double());
    } else {
        Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, n);
        numeric lc = p.leading();
        for (int i = 1; i < n; ++i) c(i, i - 1) = 1.0;
        for (int i = 0; i < n; ++i) c(i, n - 1) = -(p.coeff(i) / lc).to_double();
        Eigen::EigenSolver<Eigen::MatrixXd> es(c, false);
        if (es.info() != Eigen::Success) {
            out.status = solver_status::not_converged;
            return out;
        }
        for (int i = 0; i < n; ++i) start.push_back(es.eigenvalues()[i]);
    }

    // Real roots: exact isolation, then Newton from inside the interval (bisection if
    // Newton leaves it).
    std::vector<numeric> result;
    auto reals = isolate_real_roots(p);
    bool ok = true;
    for (auto& r : reals) {
        if (r.is_rational()) {
            result.push_back(r.lo);
            continue;
        }
        // Refine to a width relative to the root itself (a root near 0, e.g. -451/48^24,
        // needs far more bisections than one near its interval's ends suggest).
        auto refine_relative = [&](const numeric& rel) {
            for (int round = 0; round < 80; ++round) {
                numeric m = (r.lo <= 0 && r.hi >= 0) ? numeric(0)
                                                     : std::min(GiNaC::abs(r.lo), GiNaC::abs(r.hi));
                if (m > 0 && r.hi - r.lo <= m * rel) return;
                r.refine((r.hi - r.lo) / (1 << 30));
            }
        };
        refine_relative(numeric(1, 1 << 20));
        numeric x = ex_to<numeric>(GiNaC::evalf(ex((r.lo + r.hi) / 2)));
        if (!newton(p, x, out.digits) || x < r.lo || x > r.hi) {
            refine_relative(GiNaC::pow(numeric(10), numeric(-out.digits)));
            x = ex_to<numeric>(GiNaC::evalf(ex((r.lo + r.hi) / 2)));
        }
        result.push_back(x);
    }

    // Complex roots: the eigenvalues farthest from the real axis, upper half, polished.
    int ncomplex = n - static_cast<int>(reals.size());
    std::sort(start.begin(), start.end(), [](auto a, auto b) {
        return std::abs(a.imag()) > std::abs(b.imag());
    });
    std::vector<numeric> upper;
    for (int i = 0; i < ncomplex && i < static_cast<int>(start.size()); ++i)
        if (start[i].imag() > 0) upper.push_back(from_complex(start[i]));
    if (static_cast<int>(upper.size()) * 2 != ncomplex) {
        // The doubles did not pair up; take the ncomplex/2 with the largest imaginary part.
        upper.clear();
        std::vector<std::complex<double>> byimag = start;
        std::sort(byimag.begin(), byimag.end(), [](auto a, auto b) { return a.imag() > b.imag(); });
        for (int i = 0; i < ncomplex / 2; ++i)
            upper.push_back(from_complex({byimag[i].real(), std::abs(byimag[i].imag())}));
    }
    for (auto& z : upper) ok = newton(p, z, out.digits) && ok;
    // Two starting values may have converged to the same root: redo all together.
    bool clash = false;
    for (size_t i = 0; i < upper.size(); ++i) {
        if (upper[i].imag() <= 0) clash = true;
        for (size_t j = i + 1; j < upper.size(); ++j)
            if (GiNaC::abs(upper[i] - upper[j]) < numeric(1e-12) * std::max(numeric(1), GiNaC::abs(upper[i])))
                clash = true;
    }
    if ((clash || !ok) && ncomplex > 0) {
        std::vector<numeric> all;
        for (auto z : start) all.push_back(from_complex(z) + numeric(1e-7) * GiNaC::I);
        ok = durand_kerner(p, all, out.digits);
        if (!ok) {
            // the classic start on a circle inside the root bound, (0.4 + 0.9 I)^k scaled
            all.clear();
            numeric r = cauchy_bound(p) / 2, w = numeric(2, 5) + numeric(9, 10) * GiNaC::I, z = 1;
            for (int k = 0; k < n; ++k) all.push_back(r * (z = z * w) / GiNaC::abs(z));
            ok = durand_kerner(p, all, out.digits);
        }
        upper.clear();
        std::sort(all.begin(), all.end(),
                  [](const numeric& a, const numeric& b) { return a.imag() > b.imag(); });
        for (int i = 0; i < ncomplex / 2; ++i) upper.push_back(all[i]);
    }
    for (const auto& z : upper) {
        numeric re = z.real(), im = GiNaC::abs(z.imag());
        result.push_back(re + GiNaC::I * im);
        result.push_back(re - GiNaC::I * im);
    }

    std::sort(result.begin(), result.end(), [](const numeric& a, const numeric& b) {
        if (a.real() != b.real()) return a.real() > b.real();
        return a.imag() > b.imag();
    });
    // Residual check in doubles, relative to the size of the terms.
    for (const auto& z : result) {
        std::complex<double> x = to_complex(z), v = 0;
        double scale = 0, ax = std::abs(x), pw = 1;
        const auto& c = p.coeffs();
        for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + it->to_double();
        for (const auto& a : c) {
            scale += std::abs(a.to_double()) * pw;
            pw *= ax;
        }
        out.max_residual = std::max(out.max_residual, scale > 0 ? std::abs(v) / scale : 0.0);
    }
    out.roots = std::move(result);
    out.status = ok ? solver_status::ok : solver_status::not_converged;
    return out;
}

} // namespace sdomain::core
