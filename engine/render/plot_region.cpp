#include "render/plot_region.h"

#include "core/errors.h"
#include "core/print.h"
#include "core/qpoly.h"
#include "render/plot_util.h"
#include "stability/root_count.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace sdomain::render::plot {

namespace {

// A polynomial in two parameters with double coefficients: sum c x^i y^j.
struct bivariate {
    struct term {
        double c;
        int i, j;
    };
    std::vector<term> terms;
    GiNaC::ex exact;
    int degree() const {
        int d = 0;
        for (const auto& t : terms) d = std::max(d, t.i + t.j);
        return d;
    }
    bool is_zero() const { return terms.empty(); }
    double operator()(double x, double y) const {
        double v = 0;
        for (const auto& t : terms) v += t.c * std::pow(x, t.i) * std::pow(y, t.j);
        return v;
    }
    /// The coefficient of 1, x or y of an affine polynomial.
    double part(int i, int j) const {
        for (const auto& t : terms)
            if (t.i == i && t.j == j) return t.c;
        return 0;
    }
};

bivariate to_bivariate(const GiNaC::ex& e, const GiNaC::ex& x, const GiNaC::ex& y) {
    bivariate b;
    b.exact = GiNaC::expand(e);
    for (int i = 0; i <= b.exact.degree(x); ++i) {
        GiNaC::ex cx = b.exact.coeff(x, i);
        for (int j = 0; j <= cx.degree(y); ++j) {
            GiNaC::ex v = cx.coeff(y, j);
            if (v.is_zero()) continue;
            if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_rational())
                throw input_error(
                    "region: the coefficient " + core::to_text(e) +
                    " is not a polynomial in the two parameters with rational numbers "
                    "(give other parameters values with --subs NAME=VALUE)");
            b.terms.push_back({GiNaC::ex_to<GiNaC::numeric>(v).to_double(), i, j});
        }
    }
    return b;
}

struct count_result {
    int rhp = 0;
    bool axis = false; ///< a root (numerically) on the imaginary axis
};

// Right-half-plane roots of a polynomial with double coefficients (highest first): the
// eigenvalues of its companion matrix.
count_result count_numeric(std::vector<double> a) {
    double scale = 0;
    for (double v : a) scale = std::max(scale, std::abs(v));
    count_result out;
    if (!(scale > 0)) {
        out.axis = true;
        return out;
    }
    size_t lead = 0;
    while (lead < a.size() && std::abs(a[lead]) <= 1e-13 * scale) ++lead;
    a.erase(a.begin(), a.begin() + static_cast<long>(lead));
    int n = static_cast<int>(a.size()) - 1;
    if (n <= 0) return out;
    if (n == 1) {
        double r = -a[1] / a[0];
        out.rhp = r > 1e-12 ? 1 : 0;
        out.axis = std::abs(r) <= 1e-12;
        return out;
    }
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k < n; ++k) C(0, k) = -a[static_cast<size_t>(k + 1)] / a[0];
    for (int k = 1; k < n; ++k) C(k, k - 1) = 1;
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, false);
    if (es.info() != Eigen::Success) { // no eigenvalues: the point is left undecided
        out.axis = true;
        return out;
    }
    for (int k = 0; k < n; ++k) {
        std::complex<double> z = es.eigenvalues()[k];
        double tol = 1e-9 * (1 + std::abs(z));
        if (z.real() > tol)
            ++out.rhp;
        else if (z.real() >= -tol)
            out.axis = true;
    }
    return out;
}

struct problem {
    std::vector<bivariate> coeffs; ///< highest power of s first
    std::vector<double> at(double x, double y) const {
        std::vector<double> a;
        a.reserve(coeffs.size());
        for (const auto& c : coeffs) a.push_back(c(x, y));
        return a;
    }
    count_result count(double x, double y) const { return count_numeric(at(x, y)); }
    bool stable(double x, double y) const {
        count_result c = count(x, y);
        return c.rhp == 0 && !c.axis;
    }
    bool affine() const {
        for (const auto& c : coeffs)
            if (c.degree() > 1) return false;
        return true;
    }
};

// --- marching squares ---------------------------------------------------------------------

// The curve f = 0 in the box as polylines (NaN between them), found on an n x n grid of
// cells, each crossing refined by bisection on its edge. `keep` may reject points.
template <class F, class Keep>
std::vector<svg::point> implicit_curve(F f, const view_box& box, int n, Keep keep) {
    int np = n + 1;
    std::vector<double> v(static_cast<size_t>(np * np));
    auto X = [&](int i) { return box.xmin + box.width() * i / n; };
    auto Y = [&](int j) { return box.ymin + box.height() * j / n; };
    for (int j = 0; j < np; ++j)
        for (int i = 0; i < np; ++i) v[static_cast<size_t>(j * np + i)] = f(X(i), Y(j));
    auto val = [&](int i, int j) { return v[static_cast<size_t>(j * np + i)]; };
    auto pos = [&](int i, int j) { return val(i, j) >= 0; };
    std::map<long, svg::point> cross;
    // edge ids: 2*(j*np+i) horizontal (i,j)-(i+1,j); +1 vertical (i,j)-(i,j+1)
    auto point_on = [&](long id) {
        auto it = cross.find(id);
        if (it != cross.end()) return it->second;
        long k = id / 2;
        int i = static_cast<int>(k % np), j = static_cast<int>(k / np);
        bool horizontal = id % 2 == 0;
        svg::point a{X(i), Y(j)},
            b = horizontal ? svg::point{X(i + 1), Y(j)} : svg::point{X(i), Y(j + 1)};
        double fa = val(i, j);
        for (int it2 = 0; it2 < 48; ++it2) {
            svg::point m{(a.x + b.x) / 2, (a.y + b.y) / 2};
            double fm = f(m.x, m.y);
            if ((fm >= 0) == (fa >= 0)) {
                a = m;
                fa = fm;
            } else {
                b = m;
            }
        }
        svg::point p{(a.x + b.x) / 2, (a.y + b.y) / 2};
        cross[id] = p;
        return p;
    };
    std::vector<std::pair<long, long>> segs;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            long e0 = 2L * (j * np + i), e1 = 2L * (j * np + i + 1) + 1,
                 e2 = 2L * ((j + 1) * np + i), e3 = 2L * (j * np + i) + 1;
            bool s0 = pos(i, j), s1 = pos(i + 1, j), s2 = pos(i + 1, j + 1), s3 = pos(i, j + 1);
            std::vector<long> ed;
            if (s0 != s1) ed.push_back(e0);
            if (s1 != s2) ed.push_back(e1);
            if (s3 != s2) ed.push_back(e2);
            if (s0 != s3) ed.push_back(e3);
            if (ed.size() == 2) {
                segs.push_back({ed[0], ed[1]});
            } else if (ed.size() == 4) {
                bool centre = f((X(i) + X(i + 1)) / 2, (Y(j) + Y(j + 1)) / 2) >= 0;
                if (centre == s0) {
                    segs.push_back({e0, e1});
                    segs.push_back({e2, e3});
                } else {
                    segs.push_back({e3, e0});
                    segs.push_back({e1, e2});
                }
            }
        }
    // chain the segments through their shared edges
    std::map<long, std::vector<size_t>> at_edge;
    for (size_t k = 0; k < segs.size(); ++k) {
        at_edge[segs[k].first].push_back(k);
        at_edge[segs[k].second].push_back(k);
    }
    std::vector<bool> used(segs.size(), false);
    std::vector<svg::point> out;
    auto walk = [&](size_t start, long from, std::deque<long>& chain, bool front) {
        size_t cur = start;
        long edge = from;
        while (true) {
            size_t next = segs.size();
            for (size_t k : at_edge[edge])
                if (!used[k] && k != cur) next = k;
            if (next == segs.size()) break;
            used[next] = true;
            edge = segs[next].first == edge ? segs[next].second : segs[next].first;
            if (front)
                chain.push_front(edge);
            else
                chain.push_back(edge);
            cur = next;
        }
    };
    for (size_t k = 0; k < segs.size(); ++k) {
        if (used[k]) continue;
        used[k] = true;
        std::deque<long> chain{segs[k].first, segs[k].second};
        walk(k, segs[k].second, chain, false);
        walk(k, segs[k].first, chain, true);
        bool open = false;
        for (long e : chain) {
            svg::point p = point_on(e);
            if (!keep(p)) {
                if (open) out.push_back(gap());
                open = false;
                continue;
            }
            out.push_back(p);
            open = true;
        }
        if (open) out.push_back(gap());
    }
    while (!out.empty() && !std::isfinite(out.back().x)) out.pop_back();
    return out;
}

// --- the complex-root boundary traced in w ---------------------------------------------------

// Re a(jw) = R0 + R1 x + R2 y, Im a(jw)/w = I0 + I1 x + I2 y for affine coefficients.
struct affine_jw {
    std::vector<double> r[3], i[3]; ///< by power of w (ascending)
    void build(const problem& pr) {
        int n = static_cast<int>(pr.coeffs.size()) - 1;
        for (int c = 0; c < 3; ++c) {
            r[c].assign(static_cast<size_t>(n + 1), 0.0);
            i[c].assign(static_cast<size_t>(n + 1), 0.0);
        }
        for (int k = 0; k <= n; ++k) {
            int m = n - k; // power of s
            const bivariate& a = pr.coeffs[static_cast<size_t>(k)];
            double parts[3] = {a.part(0, 0), a.part(1, 0), a.part(0, 1)};
            for (int c = 0; c < 3; ++c) {
                if (m % 2 == 0)
                    r[c][static_cast<size_t>(m)] += (m / 2 % 2 == 0 ? 1 : -1) * parts[c];
                else
                    i[c][static_cast<size_t>(m - 1)] += ((m - 1) / 2 % 2 == 0 ? 1 : -1) * parts[c];
            }
        }
    }
    static double horner(const std::vector<double>& p, double w) {
        double v = 0;
        for (size_t k = p.size(); k-- > 0;) v = v * w + p[k];
        return v;
    }
    // the point for w, its determinant (NaN point when singular)
    svg::point solve(double w, double& det) const {
        double R0 = horner(r[0], w), R1 = horner(r[1], w), R2 = horner(r[2], w);
        double I0 = horner(i[0], w), I1 = horner(i[1], w), I2 = horner(i[2], w);
        det = R1 * I2 - R2 * I1;
        double scale = (std::abs(R1) + std::abs(R2)) * (std::abs(I1) + std::abs(I2));
        if (!(std::abs(det) > 1e-12 * scale) || scale == 0) return gap();
        return {(-R0 * I2 + R2 * I0) / det, (-R1 * I0 + R0 * I1) / det};
    }
};

std::vector<svg::point> trace_jw(const affine_jw& a, const view_box& box, bool& degenerate) {
    view_box big = box.grown(10);
    struct sample {
        double theta;
        svg::point p;
        double det;
    };
    auto at = [&](double th) {
        sample s{th, {}, 0};
        s.p = a.solve(std::tan(th), s.det);
        return s;
    };
    const double lo = 1e-5, hi = M_PI / 2 - 1e-5;
    std::vector<sample> pts;
    const int n0 = 800;
    int finite_count = 0;
    for (int k = 0; k <= n0; ++k) {
        pts.push_back(at(lo + (hi - lo) * k / n0));
        if (std::isfinite(pts.back().p.x)) ++finite_count;
    }
    degenerate = finite_count == 0;
    auto joined = [&](const sample& u, const sample& v) {
        return std::isfinite(u.p.x) && std::isfinite(v.p.x) && big.contains(u.p) &&
               big.contains(v.p) && (u.det > 0) == (v.det > 0);
    };
    // refine where neighbouring points are far apart in the picture
    for (int pass = 0; pass < 10; ++pass) {
        std::vector<sample> next;
        bool changed = false;
        for (size_t k = 0; k + 1 < pts.size(); ++k) {
            next.push_back(pts[k]);
            const sample &u = pts[k], &v = pts[k + 1];
            bool near_box = box.grown(0.2).contains(u.p) || box.grown(0.2).contains(v.p);
            double d =
                std::isfinite(u.p.x) && std::isfinite(v.p.x)
                    ? std::hypot((u.p.x - v.p.x) / box.width(), (u.p.y - v.p.y) / box.height())
                    : 1;
            if (near_box && d > 0.004 && v.theta - u.theta > 1e-12) {
                next.push_back(at((u.theta + v.theta) / 2));
                changed = true;
            }
        }
        next.push_back(pts.back());
        pts.swap(next);
        if (!changed) break;
    }
    std::vector<svg::point> line;
    for (size_t k = 0; k < pts.size(); ++k) {
        if (k > 0 && !joined(pts[k - 1], pts[k])) line.push_back(gap());
        if (std::isfinite(pts[k].p.x) && big.contains(pts[k].p)) line.push_back(pts[k].p);
    }
    return clip_polyline(line, box.grown(0.01));
}

// The (n-1)-th Hurwitz determinant of a polynomial (coefficients highest first).
GiNaC::ex hurwitz_last(const std::vector<GiNaC::ex>& a) {
    int n = static_cast<int>(a.size()) - 1;
    int m = n - 1;
    if (m < 1) return 1;
    GiNaC::matrix H(static_cast<unsigned>(m), static_cast<unsigned>(m));
    for (int r = 0; r < m; ++r)
        for (int c = 0; c < m; ++c) {
            int k = 2 * (c + 1) - (r + 1); // a_k with a_0 the leading coefficient
            H(static_cast<unsigned>(r), static_cast<unsigned>(c)) =
                (k >= 0 && k <= n) ? a[static_cast<size_t>(k)] : 0;
        }
    return GiNaC::expand(H.determinant());
}

// The stable part of a coarse probe of [-R, R]^2: its extent, and whether it touches the
// probe's edge (then the set may go on beyond it).
struct probe_extent {
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    bool touches = false;
    bool empty() const { return x0 > x1; }
};

probe_extent probe(const problem& pr, double R) {
    probe_extent e;
    const int n = 40;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            double x = -R + 2 * R * i / n, y = -R + 2 * R * j / n;
            if (!pr.stable(x, y)) continue;
            e.x0 = std::min(e.x0, x);
            e.x1 = std::max(e.x1, x);
            e.y0 = std::min(e.y0, y);
            e.y1 = std::max(e.y1, y);
            e.touches = e.touches || i == 0 || j == 0 || i == n || j == n;
        }
    return e;
}

view_box default_box(const problem& pr) {
    // the stable part of a coarse probe of [-10, 10]^2, grown, with the origin; when it runs
    // into the probe's edge, a larger probe (up to [-10^4, 10^4]^2) that holds the whole
    // stable set is taken instead (an unbounded set keeps the first probe)
    probe_extent e = probe(pr, 10);
    for (double R = 40; e.touches && R <= 1e4; R *= 4) {
        probe_extent wide = probe(pr, R);
        if (!wide.empty() && !wide.touches) {
            e = wide;
            break;
        }
    }
    double x0 = e.x0, x1 = e.x1, y0 = e.y0, y1 = e.y1;
    if (x0 > x1) return {-10, 10, -10, 10};
    x0 = std::min(x0, 0.0);
    y0 = std::min(y0, 0.0);
    x1 = std::max(x1, 0.0);
    y1 = std::max(y1, 0.0);
    double w = std::max(x1 - x0, 1.0), h = std::max(y1 - y0, 1.0);
    view_box b{x0 - 0.15 * w, x1 + 0.1 * w, y0 - 0.15 * h, y1 + 0.1 * h};
    auto t = svg::nice_ticks(b.xmin, b.xmax, 6);
    auto u = svg::nice_ticks(b.ymin, b.ymax, 6);
    if (t.size() >= 2) {
        double st = t[1] - t[0];
        b.xmin = std::floor(b.xmin / st) * st;
        b.xmax = std::ceil(b.xmax / st) * st;
    }
    if (u.size() >= 2) {
        double st = u[1] - u[0];
        b.ymin = std::floor(b.ymin / st) * st;
        b.ymax = std::ceil(b.ymax / st) * st;
    }
    return b;
}

GiNaC::numeric rational_of(double v, double resolution) {
    long long den = 1;
    while (den < 1000000000LL && 1.0 / den > resolution) den *= 10;
    return GiNaC::numeric(static_cast<long>(std::llround(v * den))) /
           GiNaC::numeric(static_cast<long>(den));
}

std::string rhp_label(int rhp) {
    if (rhp == 0) return "stable: 0 RHP roots";
    return std::to_string(rhp) + " RHP root" + (rhp == 1 ? "" : "s");
}

} // namespace

figure region_figure(const GiNaC::ex& p, const GiNaC::ex& s, const GiNaC::ex& x, const GiNaC::ex& y,
                     const stability::routh_result* routh, const region_plot_options& opt) {
    figure fig;
    fig.kind = "region";
    svg::chart& ch = fig.chart;
    ch.markup = true;
    std::string xn = core::to_text(x), yn = core::to_text(y);
    ch.xlabel = name_markup(xn);
    ch.ylabel = name_markup(yn);
    ch.title = opt.title.empty()
                   ? "Stability region of " + math_markup(GiNaC::collect(GiNaC::expand(p), s))
                   : opt.title;
    ch.legend = svg::legend_place::outside_right;
    ch.width = 780;
    ch.height = 480;

    GiNaC::ex pe = GiNaC::expand(p);
    int n = pe.degree(s);
    if (n < 1) throw input_error("region: the polynomial has no roots (degree 0 in s)");
    problem pr;
    std::vector<GiNaC::ex> exact;
    for (int k = n; k >= 0; --k) {
        exact.push_back(pe.coeff(s, k));
        pr.coeffs.push_back(to_bivariate(exact.back(), x, y));
    }
    view_box box;
    if (opt.box)
        box = {(*opt.box)[0], (*opt.box)[1], (*opt.box)[2], (*opt.box)[3]};
    else
        box = default_box(pr);
    ch.xmin = box.xmin;
    ch.xmax = box.xmax;
    ch.ymin = box.ymin;
    ch.ymax = box.ymax;

    system_facts sf;
    std::string stable_label = "stable region";
    sf.label = "a(s)";
    sf.expression = core::to_text(p);
    sf.facts.push_back({"x", xn, std::nullopt});
    sf.facts.push_back({"y", yn, std::nullopt});
    if (routh) {
        std::string conds;
        for (const auto& c : routh->conditions.conditions)
            conds += (conds.empty() ? "" : ", ") + c.text;
        if (!routh->conditions.conditions.empty()) {
            sf.facts.push_back({"conditions", conds, std::nullopt});
            if (conds.size() < 60) stable_label = "stable region: " + math_markup(conds);
        }
    }

    // the counts on the grid (cell centres of the shading columns)
    const int NX = std::max(21, opt.columns), NY = std::max(21, opt.rows);
    auto X = [&](int i) { return box.xmin + box.width() * i / (NX - 1); };
    auto Y = [&](int j) { return box.ymin + box.height() * j / (NY - 1); };
    std::vector<int> cnt(static_cast<size_t>(NX * NY));
    for (int i = 0; i < NX; ++i)
        for (int j = 0; j < NY; ++j) {
            count_result c = pr.count(X(i), Y(j));
            cnt[static_cast<size_t>(i * NY + j)] = c.axis ? -1 : c.rhp;
        }
    auto C = [&](int i, int j) { return cnt[static_cast<size_t>(i * NY + j)]; };

    // the stable set, column by column, its ends refined by bisection in y
    auto stable_intervals = [&](int i) {
        std::vector<std::pair<double, double>> out;
        double x0 = X(i);
        auto edge = [&](double ya, double yb) { // stable(ya) != stable(yb)
            bool sa = pr.stable(x0, ya);
            for (int it = 0; it < 40; ++it) {
                double m = (ya + yb) / 2;
                if (pr.stable(x0, m) == sa)
                    ya = m;
                else
                    yb = m;
            }
            return (ya + yb) / 2;
        };
        bool in = C(i, 0) == 0;
        double start = box.ymin;
        for (int j = 1; j < NY; ++j) {
            bool st = C(i, j) == 0;
            if (st == in) continue;
            double e = edge(Y(j - 1), Y(j));
            if (in)
                out.push_back({start, e});
            else
                start = e;
            in = st;
        }
        if (in) out.push_back({start, box.ymax});
        return out;
    };
    svg::region shade;
    shade.color = "#2ca02c";
    shade.opacity = 0.3;
    shade.label = stable_label;
    shade.info.role = "stable_region";
    {
        std::vector<std::vector<std::pair<double, double>>> cols(static_cast<size_t>(NX));
        for (int i = 0; i < NX; ++i) cols[static_cast<size_t>(i)] = stable_intervals(i);
        double half = box.width() / (NX - 1) / 2;
        for (int i = 0; i < NX; ++i) {
            const auto& a = cols[static_cast<size_t>(i)];
            double xl = std::max(box.xmin, X(i) - half), xr = std::min(box.xmax, X(i) + half);
            // between neighbouring columns with the same intervals: trapezoids to the
            // neighbours' midpoints; otherwise rectangles of the column's own width
            const auto* L = i > 0 ? &cols[static_cast<size_t>(i - 1)] : nullptr;
            const auto* R = i + 1 < NX ? &cols[static_cast<size_t>(i + 1)] : nullptr;
            for (size_t k = 0; k < a.size(); ++k) {
                double lo_l = a[k].first, hi_l = a[k].second, lo_r = lo_l, hi_r = hi_l;
                if (L && L->size() == a.size()) {
                    lo_l = ((*L)[k].first + a[k].first) / 2;
                    hi_l = ((*L)[k].second + a[k].second) / 2;
                }
                if (R && R->size() == a.size()) {
                    lo_r = ((*R)[k].first + a[k].first) / 2;
                    hi_r = ((*R)[k].second + a[k].second) / 2;
                }
                shade.parts.push_back({{xl, lo_l},
                                       {X(i), a[k].first},
                                       {xr, lo_r},
                                       {xr, hi_r},
                                       {X(i), a[k].second},
                                       {xl, hi_l}});
            }
        }
    }
    if (!shade.parts.empty())
        ch.regions.push_back(shade);
    else
        fig.notes.push_back("no stable point in the box");

    // boundaries
    auto add_boundary = [&](std::vector<svg::point> pts, const std::string& name,
                            const std::string& label, const std::string& colour,
                            const std::string& equation, const std::string& dash) {
        if (pts.empty()) return;
        svg::curve cu;
        cu.pts = std::move(pts);
        cu.label = label;
        cu.color = colour;
        cu.width = 2.2;
        cu.dash = dash;
        cu.info.role = "boundary";
        cu.info.name = name;
        cu.info.exact = {{"equation", equation}};
        ch.curves.push_back(cu);
    };
    const int grid = 220;
    auto always = [](svg::point) { return true; };
    const bivariate& an = pr.coeffs.back();
    const bivariate& a0 = pr.coeffs.front();
    if (an.degree() > 0)
        add_boundary(implicit_curve(an, box, grid, always), "real_root",
                     "real-root boundary a(0) = 0", "#d62728", core::to_text(an.exact) + " = 0",
                     "");
    if (n >= 2) {
        bool done = false;
        if (pr.affine()) {
            affine_jw a;
            a.build(pr);
            bool degenerate = false;
            std::vector<svg::point> pts = trace_jw(a, box, degenerate);
            if (!degenerate) {
                add_boundary(pts, "complex_root", "complex-root boundary a(jω) = 0", "#1f4e9c",
                             "re(a(I*omega)) = 0, im(a(I*omega)) = 0", "");
                done = true;
            }
        }
        if (!done) {
            bivariate d = to_bivariate(hurwitz_last(exact), x, y);
            auto on_axis = [&](svg::point q) {
                std::vector<double> c = pr.at(q.x, q.y);
                count_result r = count_numeric(c);
                (void)r;
                // a pair +-jw (w > 0) among the roots
                double scale = 0;
                for (double v : c) scale = std::max(scale, std::abs(v));
                size_t lead = 0;
                while (lead < c.size() && std::abs(c[lead]) <= 1e-13 * scale) ++lead;
                c.erase(c.begin(), c.begin() + static_cast<long>(lead));
                int m = static_cast<int>(c.size()) - 1;
                if (m < 2) return false;
                Eigen::MatrixXd M = Eigen::MatrixXd::Zero(m, m);
                for (int k = 0; k < m; ++k) M(0, k) = -c[static_cast<size_t>(k + 1)] / c[0];
                for (int k = 1; k < m; ++k) M(k, k - 1) = 1;
                Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
                if (es.info() != Eigen::Success) return false; // undecided: not drawn
                for (int k = 0; k < m; ++k) {
                    std::complex<double> z = es.eigenvalues()[k];
                    if (std::abs(z.real()) <= 1e-6 * (1 + std::abs(z)) && std::abs(z.imag()) > 1e-9)
                        return true;
                }
                return false;
            };
            if (d.degree() > 0)
                add_boundary(implicit_curve(d, box, grid, on_axis), "complex_root",
                             "complex-root boundary a(jω) = 0", "#1f4e9c",
                             "re(a(I*omega)) = 0, im(a(I*omega)) = 0", "");
            fig.notes.push_back("the coefficients are not affine in " + xn + ", " + yn +
                                ": the complex-root boundary is drawn as the part of D_(n-1) = " +
                                core::to_text(d.exact) +
                                " = 0 where a(s) has roots on the imaginary axis");
        }
    }
    if (a0.degree() > 0)
        add_boundary(implicit_curve(a0, box, grid, always), "infinite_root",
                     "infinite-root boundary a_{0} = 0", "#ff7f0e",
                     core::to_text(a0.exact) + " = 0", "7 4");

    // the regions: connected sets of grid points with the same count, each labelled with
    // the count decided exactly at one rational point inside it
    std::vector<int> comp(cnt.size(), -1);
    int ncomp = 0, unlabelled = 0, disagreements = 0;
    double res = std::min(box.width() / (NX - 1), box.height() / (NY - 1)) / 20;
    for (int i0 = 0; i0 < NX; ++i0)
        for (int j0 = 0; j0 < NY; ++j0) {
            if (comp[static_cast<size_t>(i0 * NY + j0)] >= 0 || C(i0, j0) < 0) continue;
            int id = ncomp++, value = C(i0, j0);
            std::vector<std::pair<int, int>> members;
            std::deque<std::pair<int, int>> q{{i0, j0}};
            comp[static_cast<size_t>(i0 * NY + j0)] = id;
            while (!q.empty()) {
                auto [i, j] = q.front();
                q.pop_front();
                members.push_back({i, j});
                const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
                for (int k = 0; k < 4; ++k) {
                    int a = i + di[k], b = j + dj[k];
                    if (a < 0 || b < 0 || a >= NX || b >= NY) continue;
                    size_t at = static_cast<size_t>(a * NY + b);
                    if (comp[at] >= 0 || C(a, b) != value) continue;
                    comp[at] = id;
                    q.push_back({a, b});
                }
            }
            if (members.size() < 25) {
                ++unlabelled;
                continue;
            }
            // the member farthest from the rest of the plane (and from the box edge)
            std::map<std::pair<int, int>, int> dist;
            std::deque<std::pair<int, int>> bfs;
            for (auto m : members) {
                auto [i, j] = m;
                bool border = i == 0 || j == 0 || i == NX - 1 || j == NY - 1 ||
                              comp[static_cast<size_t>((i + 1) * NY + j)] != id ||
                              comp[static_cast<size_t>((i - 1) * NY + j)] != id ||
                              comp[static_cast<size_t>(i * NY + j + 1)] != id ||
                              comp[static_cast<size_t>(i * NY + j - 1)] != id;
                if (border) {
                    dist[m] = 0;
                    bfs.push_back(m);
                }
            }
            while (!bfs.empty()) {
                auto [i, j] = bfs.front();
                bfs.pop_front();
                int d = dist[{i, j}];
                const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
                for (int k = 0; k < 4; ++k) {
                    std::pair<int, int> nb{i + di[k], j + dj[k]};
                    if (nb.first < 0 || nb.second < 0 || nb.first >= NX || nb.second >= NY)
                        continue;
                    if (comp[static_cast<size_t>(nb.first * NY + nb.second)] != id ||
                        dist.count(nb))
                        continue;
                    dist[nb] = d + 1;
                    bfs.push_back(nb);
                }
            }
            // the deepest members; of those the one nearest the component's centre
            int deepest = 0;
            double cx = 0, cy = 0;
            for (const auto& [m, d] : dist) {
                deepest = std::max(deepest, d);
                cx += m.first;
                cy += m.second;
            }
            cx /= static_cast<double>(dist.size());
            cy /= static_cast<double>(dist.size());
            std::pair<int, int> best = members.front();
            double best_d2 = 1e300;
            for (const auto& [m, d] : dist) {
                if (d < std::max(deepest - 1, deepest * 3 / 4)) continue;
                double d2 = (m.first - cx) * (m.first - cx) + (m.second - cy) * (m.second - cy);
                if (d2 < best_d2) {
                    best_d2 = d2;
                    best = m;
                }
            }
            double bx = X(best.first), by = Y(best.second);
            GiNaC::numeric qx = rational_of(bx, res), qy = rational_of(by, res);
            GiNaC::ex e = GiNaC::expand(pe.subs(GiNaC::lst{x, y}, GiNaC::lst{qx, qy}));
            int rhp = value;
            bool exact_count = false;
            stability::root_counts rc;
            if (!e.is_zero()) {
                rc = stability::count_roots(core::qpoly::from_expr(e, s));
                exact_count = true;
                if (rc.rhp != value) ++disagreements;
                rhp = rc.rhp;
            }
            svg::text_note t;
            t.at = {qx.to_double(), qy.to_double()};
            t.text = rhp_label(rhp);
            t.anchor = "middle";
            t.size = 12;
            t.halo = true;
            t.color = rhp == 0 ? "#145a32" : "#333";
            t.info.role = "region_label";
            t.info.name = std::to_string(rhp);
            t.info.values = {
                {"rhp", static_cast<double>(rhp)}, {"x", qx.to_double()}, {"y", qy.to_double()}};
            if (exact_count) {
                t.info.values.push_back({"lhp", static_cast<double>(rc.lhp)});
                t.info.values.push_back({"jw", static_cast<double>(rc.jw)});
            }
            t.info.exact = {{"x", core::to_text(qx)}, {"y", core::to_text(qy)}};
            ch.notes.push_back(t);
        }
    if (unlabelled > 0)
        fig.notes.push_back(std::to_string(unlabelled) +
                            " small region(s) on the sampling grid are not labelled");
    if (disagreements > 0)
        fig.notes.push_back(
            std::to_string(disagreements) +
            " region label(s): the numeric count on the grid differed from the exact count at the "
            "label point (the exact one is shown)");
    fig.facts.push_back({"box", "", std::nullopt});
    fig.facts.back().text = short_number(box.xmin) + "," + short_number(box.xmax) + "," +
                            short_number(box.ymin) + "," + short_number(box.ymax);
    fig.systems.push_back(sf);
    return fig;
}

figure gain_axis_figure(const stability::routh_result& r, const region_plot_options& opt) {
    figure fig;
    fig.kind = "region";
    svg::chart& ch = fig.chart;
    ch.markup = true;
    ch.grid = false;
    ch.y_ticks = false;
    ch.place_labels = true;
    std::string kn = r.parameters.empty() ? "K" : core::to_text(r.parameters[0]);
    ch.xlabel = name_markup(kn);
    ch.ylabel = "";
    ch.title = opt.title.empty() ? "Stable values of " + name_markup(kn) + " for " +
                                       math_markup(r.polynomial.to_expr(r.variable))
                                 : opt.title;
    ch.height = 260;
    ch.legend = svg::legend_place::top_right;
    std::vector<double> crit;
    for (const auto& c : r.cells)
        if (c.point && c.lower) crit.push_back(c.lower->value);
    double lo, hi;
    if (opt.box) {
        lo = (*opt.box)[0];
        hi = (*opt.box)[1];
    } else if (crit.empty()) {
        lo = -10;
        hi = 10;
    } else {
        double a = *std::min_element(crit.begin(), crit.end()),
               b = *std::max_element(crit.begin(), crit.end());
        double m = std::max({1.0, 0.35 * (b - a), 0.35 * std::max(std::abs(a), std::abs(b))});
        lo = a - m;
        hi = b + m;
    }
    ch.xmin = lo;
    ch.xmax = hi;
    ch.ymin = -1;
    ch.ymax = 1.4;
    svg::line axis;
    axis.a = {lo, 0};
    axis.b = {hi, 0};
    axis.color = "#333";
    axis.dash = "";
    axis.width = 1.5;
    axis.info.role = "gain_axis";
    ch.lines.push_back(axis);
    svg::region shade;
    shade.color = "#2ca02c";
    shade.opacity = 0.35;
    shade.label = "stable";
    shade.info.role = "stable_region";
    for (const auto& rg : r.ranges) {
        double a = rg.lower ? rg.lower->value : lo, b = rg.upper ? rg.upper->value : hi;
        a = std::max(a, lo);
        b = std::min(b, hi);
        if (a < b) shade.parts.push_back({{a, -0.25}, {b, -0.25}, {b, 0.25}, {a, 0.25}});
        fact f;
        f.key = "stable_range";
        f.text = std::string(rg.lower_open ? "(" : "[") + (rg.lower ? rg.lower->text : "-oo") +
                 ", " + (rg.upper ? rg.upper->text : "oo") + (rg.upper_open ? ")" : "]");
        fig.facts.push_back(f);
    }
    if (!shade.parts.empty()) ch.regions.push_back(shade);
    for (const auto& c : r.cells) {
        if (c.point) {
            if (!c.lower || c.lower->value < lo || c.lower->value > hi) continue;
            svg::marker m;
            m.at = {c.lower->value, 0};
            m.shape = c.stable ? svg::marker::dot : svg::marker::circle;
            m.size = 5;
            m.color = "#c0392b";
            m.label = kn + " = " + c.lower->text;
            m.info.role = "critical";
            m.info.exact = {{kn, c.lower->text}};
            m.info.values = {{kn, c.lower->value}};
            if (c.counts) m.info.values.push_back({"rhp", static_cast<double>(c.counts->rhp)});
            ch.markers.push_back(m);
            continue;
        }
        if (!c.counts) continue;
        double a = c.lower ? c.lower->value : lo, b = c.upper ? c.upper->value : hi;
        a = std::max(a, lo);
        b = std::min(b, hi);
        if (!(a < b)) continue;
        svg::text_note t;
        t.at = {(a + b) / 2, 0.55};
        t.text = c.counts->rhp == 0 && c.counts->jw == 0 ? "stable"
                                                         : std::to_string(c.counts->rhp) + " RHP";
        t.anchor = "middle";
        t.size = 12;
        t.halo = true;
        t.info.role = "region_label";
        t.info.values = {{"rhp", static_cast<double>(c.counts->rhp)}, {"lower", a}, {"upper", b}};
        ch.notes.push_back(t);
    }
    system_facts sf;
    sf.label = "a(s)";
    sf.expression = core::to_text(r.polynomial.to_expr(r.variable));
    fig.systems.push_back(sf);
    return fig;
}

} // namespace sdomain::render::plot
