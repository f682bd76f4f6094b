#include "locus/trace.h"

#include "locus/assignment.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>

namespace sdomain::locus {

namespace {

using cd = std::complex<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();
/// Residual (relative to the size of the terms) at which a root counts as converged:
/// a few rounding errors of the evaluation, far below the 1e-9 the tests ask for.
constexpr double converged = 1e-13;

// |z| without hypot's care for overflow (the values here stay far below 1e150).
inline double mag(cd z) {
    return std::sqrt(z.real() * z.real() + z.imag() * z.imag());
}
inline double abs_fast(cd z) {
    return mag(z);
}
inline double mag2(cd z) {
    return z.real() * z.real() + z.imag() * z.imag();
}
// a/b without the C99 Annex G special cases of __divdc3.
inline cd quot(cd a, cd b) {
    double d = mag2(b);
    return {(a.real() * b.real() + a.imag() * b.imag()) / d,
            (a.imag() * b.real() - a.real() * b.imag()) / d};
}

std::vector<double> coefficients(const locus_problem& p, double K) {
    std::vector<double> c(p.A.size(), 0.0);
    for (size_t i = 0; i < p.A.size(); ++i) c[i] = p.A[i];
    for (size_t i = 0; i < p.B.size(); ++i) c[i] += K * p.B[i];
    while (c.size() > 1 && c.back() == 0.0) c.pop_back();
    return c;
}

// p(z), p'(z) and sum |p_i| |z|^i by Horner.
void horner(const std::vector<double>& c, cd z, cd& v, cd& d, double& scale) {
    int n = static_cast<int>(c.size()) - 1;
    v = c[n];
    d = 0;
    scale = std::abs(c[n]);
    double az = mag(z);
    for (int k = n - 1; k >= 0; --k) {
        d = d * z + v;
        v = v * z + c[k];
        scale = scale * az + std::abs(c[k]);
    }
}

double residual(const std::vector<double>& c, cd z) {
    cd v, d;
    double sc;
    horner(c, z, v, d, sc);
    return sc > 0 ? mag(v) / sc : 0.0;
}

// Aberth-Ehrlich iterations (Gauss-Seidel form) from the approximations z.
// On success `worst` is the largest relative residual of the converged roots.
bool aberth(const std::vector<double>& c, std::vector<cd>& z, int max_iter,
            double* worst = nullptr) {
    int n = static_cast<int>(z.size());
    std::vector<char> done(n, 0);
    double res = 0;
    for (int it = 0; it < max_iter; ++it) {
        bool all = true;
        for (int i = 0; i < n; ++i) {
            if (done[i]) continue;
            cd v, d;
            double sc;
            horner(c, z[i], v, d, sc);
            if (mag2(v) <= converged * converged * sc * sc) {
                done[i] = 1;
                if (sc > 0) res = std::max(res, mag(v) / sc);
                continue;
            }
            all = false;
            cd sum = 0;
            for (int j = 0; j < n; ++j) {
                if (j == i) continue;
                cd diff = z[i] - z[j];
                if (diff == 0.0) diff = cd(eps, eps) * std::max(1.0, mag(z[i]));
                sum += quot(1.0, diff);
            }
            if (d == 0.0) d = cd(eps, 0) * sc;
            cd ratio = quot(v, d);
            cd w = quot(ratio, 1.0 - ratio * sum);
            if (!std::isfinite(w.real()) || !std::isfinite(w.imag())) return false;
            z[i] -= w;
        }
        if (all) {
            if (worst) *worst = res;
            return true;
        }
    }
    return false;
}

// Vieta check: the sum and the sum of squares of the roots (Newton's identities) agree
// with the coefficients. Catches two approximations on one root with another missed.
bool vieta_ok(const std::vector<double>& c, const std::vector<cd>& z) {
    int n = static_cast<int>(c.size()) - 1;
    if (n < 1) return z.empty();
    cd s1 = 0, s2 = 0;
    double mag_sum = 0, mag2_sum = 0;
    for (const auto& r : z) {
        s1 += r;
        s2 += r * r;
        mag_sum += abs_fast(r);
        mag2_sum += std::norm(r);
    }
    double e1 = -c[n - 1] / c[n];
    double e2 = n >= 2 ? c[n - 2] / c[n] : 0.0;
    double want2 = e1 * e1 - 2 * e2;
    // Near a multiple root the converged approximations scatter by ~sqrt(1e-13); a lost
    // root shows as an error of the order of the distance between roots.
    return abs_fast(s1 - e1) <= 1e-6 * mag_sum + 1e-300 &&
           abs_fast(s2 - want2) <= 1e-6 * mag2_sum + 1e-300;
}

// Diagonal similarity scaling by powers of 2 so that rows and columns have comparable
// norms (Parlett and Reinsch 1969, as in LAPACK's xGEBAL): the eigenvalues of a companion
// matrix with widely varying coefficients become accurate.
void balance(Eigen::MatrixXd& m) {
    const double radix = 2.0, sq = radix * radix;
    int n = static_cast<int>(m.rows());
    for (bool done = false; !done;) {
        done = true;
        for (int i = 0; i < n; ++i) {
            double r = 0, c = 0;
            for (int j = 0; j < n; ++j)
                if (j != i) {
                    c += std::abs(m(j, i));
                    r += std::abs(m(i, j));
                }
            if (c == 0 || r == 0) continue;
            double g = r / radix, f = 1, total = c + r;
            while (c < g) {
                f *= radix;
                c *= sq;
            }
            g = r * radix;
            while (c > g) {
                f /= radix;
                c /= sq;
            }
            if ((c + r) / f < 0.95 * total) {
                done = false;
                m.row(i) /= f;
                m.col(i) *= f;
            }
        }
    }
}

std::vector<cd> eigen_roots(const std::vector<double>& c) {
    int n = static_cast<int>(c.size()) - 1;
    std::vector<cd> out;
    if (n < 1) return out;
    if (n == 1) {
        out.push_back(-c[0] / c[1]);
        return out;
    }
    // Scale s = alpha*t so that the monic coefficients are balanced.
    double alpha = std::pow(std::max(std::abs(c[0] / c[n]), 1e-300), 1.0 / n);
    if (!std::isfinite(alpha) || alpha == 0) alpha = 1;
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (int i = 1; i < n; ++i) m(i, i - 1) = 1.0;
    for (int i = 0; i < n; ++i) m(i, n - 1) = -c[i] / c[n] * std::pow(alpha, i - n);
    balance(m);
    Eigen::EigenSolver<Eigen::MatrixXd> es(m, false);
    if (es.info() != Eigen::Success) {
        // QR did not converge: start the polishing from points on the circle |s| = alpha
        // (the scale of the roots), off the real axis (Aberth/Durand-Kerner's usual start)
        for (int i = 0; i < n; ++i) out.push_back(alpha * std::polar(1.0, (2 * M_PI * i + 0.4) / n));
        return out;
    }
    for (int i = 0; i < n; ++i) out.push_back(alpha * cd(es.eigenvalues()[i]));
    return out;
}

struct solver {
    const locus_problem& p;
    int degree;
    int fallbacks = 0;
    double worst = 0; ///< largest relative residual of the roots returned so far

    std::vector<cd> solve(double K, const std::vector<cd>* start) {
        std::vector<double> c = coefficients(p, K);
        if (static_cast<int>(c.size()) - 1 != degree)
            throw std::logic_error("trace: degree drop at a node");
        if (start) {
            std::vector<cd> z = *start;
            bool distinct = true;
            for (size_t i = 0; i < z.size() && distinct; ++i)
                for (size_t j = i + 1; j < z.size(); ++j)
                    if (mag2(z[i] - z[j]) <= 1e-24 * std::max(1.0, mag2(z[i]))) {
                        distinct = false;
                        break;
                    }
            double res = 0;
            if (distinct && aberth(c, z, 40, &res) && vieta_ok(c, z)) {
                worst = std::max(worst, res);
                return z;
            }
        }
        ++fallbacks;
        std::vector<cd> z = eigen_roots(c);
        std::vector<cd> polished = z;
        double res = 0;
        if (aberth(c, polished, 200, &res) && vieta_ok(c, polished)) {
            worst = std::max(worst, res);
            return polished;
        }
        // keep whichever is closer to the polynomial
        double r1 = 0, r2 = 0;
        for (const auto& x : z) r1 = std::max(r1, residual(c, x));
        for (const auto& x : polished) r2 = std::max(r2, residual(c, x));
        bool take = vieta_ok(c, polished) && r2 <= r1;
        worst = std::max(worst, take ? r2 : r1);
        return take ? polished : z;
    }
};

// The point projected onto the disc of radius R about c (points far out all look alike).
cd clamp(cd z, cd c, double R) {
    cd d = z - c;
    double a = mag(d);
    return a <= R ? z : c + d * (R / a);
}

// A node of the gain grid: its roots, their projections onto the view disc, and the
// smallest distance between two of them.
struct node {
    std::vector<cd> roots, clamped;
    double sep = 0;
    bool out_of_view = false;

    node() = default;
    node(std::vector<cd> r, cd c, double R) : roots(std::move(r)) {
        double s2 = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < roots.size(); ++i) {
            clamped.push_back(clamp(roots[i], c, R));
            if (mag2(roots[i] - c) > R * R) out_of_view = true;
            for (size_t j = i + 1; j < roots.size(); ++j)
                s2 = std::min(s2, mag2(roots[i] - roots[j]));
        }
        sep = std::sqrt(s2);
    }
};

// Hausdorff distance between two root sets, each root clamped to the view.
double spread(const node& a, const node& b) {
    double worst = 0;
    for (int pass = 0; pass < 2; ++pass) {
        const auto &x = pass ? b.clamped : a.clamped, &y = pass ? a.clamped : b.clamped;
        for (const auto& u : x) {
            double best = std::numeric_limits<double>::infinity();
            for (const auto& v : y) best = std::min(best, mag2(u - v));
            worst = std::max(worst, best);
        }
    }
    return std::sqrt(worst);
}

} // namespace

double relative_residual(const locus_problem& p, double K, std::complex<double> s) {
    return residual(coefficients(p, K), s);
}

std::vector<std::complex<double>> roots_at_gain(const locus_problem& p, double K) {
    std::vector<double> c = coefficients(p, K);
    std::vector<cd> z = eigen_roots(c);
    std::vector<cd> polished = z;
    if (aberth(c, polished, 200) && vieta_ok(c, polished)) return polished;
    return z;
}

double choose_gain_end(const locus_problem& p, bool* complete) {
    int n = static_cast<int>(p.A.size()) - 1, m = static_cast<int>(p.B.size()) - 1;
    int q = n - m;
    double bm = std::abs(p.B.back());
    double R = p.radius;
    double t = 0;
    for (double g : p.critical_gains) t = std::max(t, 1.5 * g);
    if (q > 0) t = std::max(t, std::pow(3.0 * R, q) / bm);
    if (t <= 0) t = 1.0 / bm;
    auto ok = [&](double tt) {
        double K = p.sign * tt;
        std::vector<double> c = coefficients(p, K);
        if (static_cast<int>(c.size()) - 1 != n) return false;
        for (const auto& r : roots_at_gain(p, K)) {
            double dz = std::numeric_limits<double>::infinity();
            for (const auto& z : p.zeros) dz = std::min(dz, std::abs(r - z));
            bool near_zero = dz <= 0.02 * R;
            bool far = q > 0 && std::abs(r - cd(p.centroid, 0)) >= 2.5 * R;
            if (!near_zero && !far) return false;
        }
        return true;
    };
    for (int i = 0; i < 400; ++i) {
        if (ok(t)) {
            if (complete) *complete = true;
            return t;
        }
        if (t > 1e60) break;
        t *= 2;
    }
    if (complete) *complete = false;
    return t;
}

trace_result trace_branches(const locus_problem& p, const trace_options& opt) {
    int n = static_cast<int>(p.A.size()) - 1, m = static_cast<int>(p.B.size()) - 1;
    if (n < 1 || m < 0 || m > n || p.A.back() != 1.0 || static_cast<int>(p.poles.size()) != n ||
        static_cast<int>(p.zeros.size()) != m || (p.sign != 1 && p.sign != -1) || opt.steps < 1)
        throw std::invalid_argument("trace_branches: inconsistent locus problem");
    trace_result out;
    bool complete = true;
    double t_end = opt.gain_end > 0 ? opt.gain_end : choose_gain_end(p, &complete);
    out.complete = complete;
    out.gain_end = t_end;

    // n = m: the leading coefficient 1 + K*b_n vanishes at one gain, where a root passes
    // through infinity; that gain is never a node.
    double t_inf = 0;
    if (n == m) {
        double k_inf = -1.0 / p.B.back();
        if (k_inf * p.sign > 0 && std::abs(k_inf) < t_end) t_inf = std::abs(k_inf);
    }
    out.infinity_gain = t_inf;
    auto admissible = [&](double t) { return !(t_inf > 0 && std::abs(t - t_inf) <= 1e-9 * t_inf); };

    cd c = p.center;
    double R = p.radius, view = 3.0 * R;
    std::map<double, node> nodes; // |K| -> roots (unordered)
    nodes[0.0] = node(p.poles, c, view);
    solver sv{p, n};

    // Initial grid: t_end * (i/M)^3 (roots leave multiple poles like K^(1/k) and head out
    // like K^(1/(n-m))), the critical gains, the end.
    std::vector<double> init;
    for (double g : p.critical_gains)
        if (g > 0 && g < t_end && admissible(g)) init.push_back(g);
    int budget_nodes = opt.steps + 1;
    int M = std::max(2, std::min(opt.steps / 4, budget_nodes - 1 - static_cast<int>(init.size())));
    for (int i = 1; i < M; ++i) {
        double u = static_cast<double>(i) / M;
        double t = t_end * u * u * u;
        if (admissible(t)) init.push_back(t);
    }
    init.push_back(t_end);
    std::sort(init.begin(), init.end());
    init.erase(std::unique(init.begin(), init.end()), init.end());
    const std::vector<cd>* prev = &nodes[0.0].roots;
    for (double t : init) {
        auto roots = sv.solve(p.sign * t, prev);
        prev = &(nodes[t] = node(std::move(roots), c, view)).roots;
    }

    // Refinement: split the interval where the roots move most until the budget is spent.
    double min_width = 1e-13 * t_end;
    auto badness = [&](double a, double b) {
        const node &na = nodes.at(a), &nb = nodes.at(b);
        // Around the gain where a root passes through infinity nothing more is to be seen
        // once it is out of the picture on both sides.
        if (t_inf > a && t_inf < b && na.out_of_view && nb.out_of_view) return 0.0;
        double d = spread(na, nb);
        double sep = std::max(std::min(na.sep, nb.sep), 1e-3 * R);
        return d / std::min(R / 20.0, 0.5 * sep);
    };
    using item = std::pair<double, std::pair<double, double>>;
    std::priority_queue<item> heap;
    for (auto it = nodes.begin(); std::next(it) != nodes.end(); ++it) {
        double a = it->first, b = std::next(it)->first;
        heap.push({badness(a, b), {a, b}});
    }
    while (static_cast<int>(nodes.size()) < budget_nodes && !heap.empty()) {
        auto [bad, ab] = heap.top();
        heap.pop();
        auto [a, b] = ab;
        if (b - a <= min_width || bad <= 0) continue;
        double t = 0.5 * (a + b);
        if (!admissible(t)) t = t < t_inf ? t_inf * (1 - 1e-7) : t_inf * (1 + 1e-7);
        if (t <= a || t >= b || nodes.count(t)) continue;
        // start from the end whose roots are distinct (not the multiple poles at K = 0)
        const auto& from = a == 0.0 ? nodes.at(b).roots : nodes.at(a).roots;
        auto roots = sv.solve(p.sign * t, &from);
        nodes[t] = node(std::move(roots), c, view);
        heap.push({badness(a, t), {a, t}});
        heap.push({badness(t, b), {t, b}});
    }

    // Order every node's roots like the previous node's: the branches.
    std::vector<std::vector<cd>> ordered;
    ordered.reserve(nodes.size());
    for (auto& [t, nd] : nodes) {
        out.gains.push_back(p.sign * t);
        if (ordered.empty()) {
            ordered.push_back(nd.roots);
        } else {
            std::vector<cd> next = nd.roots;
            match_roots(ordered.back(), next);
            ordered.push_back(std::move(next));
        }
    }
    out.fallbacks = sv.fallbacks;
    out.max_residual = sv.worst; // the K = 0 node holds the poles, exact to rounding

    out.branches.resize(n);
    for (int i = 0; i < n; ++i) {
        traced_branch& br = out.branches[i];
        br.from_pole = i;
        br.s.reserve(ordered.size());
        for (const auto& row : ordered) br.s.push_back(row[i]);
        if (t_inf > 0) {
            // the branch whose root is largest on either side of t_inf
            auto after = nodes.upper_bound(t_inf);
            if (after != nodes.end() && after != nodes.begin()) {
                size_t k = static_cast<size_t>(std::distance(nodes.begin(), after));
                double big = 0;
                int who = 0;
                for (int j = 0; j < n; ++j)
                    if (std::abs(ordered[k][j]) > big) big = std::abs(ordered[k][j]), who = j;
                br.through_infinity = who == i;
            }
        }
    }
    // Where each branch ends: at a zero (closest assignment) or out along an asymptote.
    std::vector<int> near;
    for (int i = 0; i < n; ++i) {
        const cd& z = out.branches[i].s.back();
        double dz = std::numeric_limits<double>::infinity();
        for (const auto& zz : p.zeros) dz = std::min(dz, std::abs(z - zz));
        if (dz <= 0.05 * R) near.push_back(i);
    }
    if (!near.empty() && !p.zeros.empty()) {
        int k = static_cast<int>(std::max(near.size(), p.zeros.size()));
        std::vector<double> cost(static_cast<size_t>(k) * k, 0.0);
        for (int a = 0; a < k; ++a)
            for (int b = 0; b < k; ++b)
                cost[a * k + b] =
                    (a < static_cast<int>(near.size()) && b < static_cast<int>(p.zeros.size()))
                        ? std::norm(out.branches[near[a]].s.back() - p.zeros[b])
                        : 0.0;
        auto asg = min_cost_assignment(cost, k);
        for (size_t a = 0; a < near.size(); ++a)
            if (asg[a] < static_cast<int>(p.zeros.size())) out.branches[near[a]].to_zero = asg[a];
    }
    for (auto& br : out.branches) {
        if (br.to_zero >= 0 || n == m) continue;
        cd d = br.s.back() - cd(p.centroid, 0);
        double ang = std::atan2(d.imag(), d.real()) * 180.0 / M_PI;
        double best = 1e9;
        for (double a : p.asymptote_angles) {
            double diff = std::abs(std::remainder(ang - a, 360.0));
            if (diff < best) best = diff, br.asymptote_angle = a;
        }
        // out on its asymptote only when well outside the picture (a short --kmax may
        // stop a branch half way: then it is unsettled)
        br.to_infinity = mag(d) >= 2.0 * R;
    }
    for (const auto& br : out.branches)
        if (br.to_zero < 0 && !br.to_infinity) out.complete = false;
    return out;
}

} // namespace sdomain::locus
