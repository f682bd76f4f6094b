#include "blocks/solve.h"

#include "blocks/loops.h"
#include "blocks/show.h"
#include "core/refusals.h"
#include "core/context.h"
#include "core/errors.h"
#include "core/poly.h"
#include "core/print.h"
#include "core/prose.h"
#include "core/transfer_function.h"

#include <algorithm>
#include <climits>
#include <functional>
#include <random>
#include <stdexcept>

namespace sdomain::blocks {

using core::math_line;
using GiNaC::ex;

namespace {

// Add coeff*signal, simplifying a coefficient only when two contributions meet.
void merge(linear_form& f, int signal, const ex& coeff) {
    if (coeff.is_zero()) return;
    for (size_t k = 0; k < f.size(); ++k)
        if (f[k].signal == signal) {
            ex c = GiNaC::normal(f[k].coeff + coeff);
            if (c.is_zero())
                f.erase(f.begin() + static_cast<long>(k));
            else
                f[k].coeff = c;
            return;
        }
    f.push_back({signal, coeff});
}

// Add coeff*signal without simplifying (a sum to be normal()ed once at the end).
void merge_raw(linear_form& f, int signal, const ex& coeff) {
    for (auto& t : f)
        if (t.signal == signal) {
            t.coeff += coeff;
            return;
        }
    f.push_back({signal, coeff});
}

// f with `signal` replaced by `def`.
linear_form substitute(const linear_form& f, int signal, const linear_form& def) {
    linear_form out;
    for (const auto& t : f) {
        if (t.signal == signal)
            for (const auto& u : def) merge(out, u.signal, t.coeff * u.coeff);
        else
            merge(out, t.signal, t.coeff);
    }
    return out;
}

ex coefficient(const linear_form& f, int signal) {
    for (const auto& t : f)
        if (t.signal == signal) return t.coeff;
    return 0;
}

std::string names(const diagram& d, const std::vector<int>& v) {
    std::string s;
    for (size_t k = 0; k < v.size(); ++k)
        s += (k ? (k + 1 == v.size() ? " and " : ", ") : "") + d.signals[v[k]].name;
    return s;
}

// A signal's name in prose: typeset (E_1 for E1) in LaTeX and Markdown.
std::string sig(const diagram& d, int i) {
    return core::math(d.signals[i].name, signal_latex(d, i));
}

std::string prose_names(const diagram& d, const std::vector<int>& v) {
    std::string s;
    for (size_t k = 0; k < v.size(); ++k)
        s += (k ? (k + 1 == v.size() ? " and " : ", ") : "") + sig(d, v[k]);
    return s;
}

// The signals at which every loop is broken (a feedback vertex set, greedily small).
std::vector<int> choose_cut(const diagram& d) {
    const int n = static_cast<int>(d.signals.size());
    std::vector<int> pos(n, INT_MAX);
    for (size_t k = 0; k < d.order.size(); ++k) pos[d.order[k]] = static_cast<int>(k);
    bool complete = true;
    std::vector<chain> loops = find_loops(d, false, &complete);
    std::vector<int> cut;
    if (complete) {
        std::vector<bool> alive(loops.size(), true);
        size_t left = loops.size();
        while (left > 0) {
            std::vector<int> count(n, 0);
            for (size_t l = 0; l < loops.size(); ++l)
                if (alive[l])
                    for (int s : loops[l].signals) ++count[s];
            int best = -1;
            for (int i = 0; i < n; ++i)
                if (count[i] > 0 && (best < 0 || count[i] > count[best] ||
                                     (count[i] == count[best] && pos[i] < pos[best])))
                    best = i;
            cut.push_back(best);
            for (size_t l = 0; l < loops.size(); ++l)
                if (alive[l] && std::find(loops[l].signals.begin(), loops[l].signals.end(), best) !=
                                    loops[l].signals.end()) {
                    alive[l] = false;
                    --left;
                }
        }
    } else {
        // Too many loops to count: cut the signal with the most in*out branches of each
        // strongly connected part until none is left.
        std::vector<bool> is_cut(n, false);
        while (true) {
            diagram sub;
            sub.signals = d.signals;
            for (const auto& b : d.branches)
                if (!is_cut[b.from] && !is_cut[b.to]) sub.branches.push_back(b);
            int nc = 0;
            std::vector<int> comp = strong_components(sub, &nc);
            std::vector<int> size(nc, 0);
            std::vector<bool> cyclic(nc, false);
            for (int i = 0; i < n; ++i) ++size[comp[i]];
            for (const auto& b : sub.branches)
                if (b.from == b.to) cyclic[comp[b.from]] = true;
            for (int c = 0; c < nc; ++c)
                if (size[c] > 1) cyclic[c] = true;
            bool any = false;
            for (int c = 0; c < nc; ++c) {
                if (!cyclic[c]) continue;
                any = true;
                int best = -1;
                long best_score = -1;
                for (int i = 0; i < n; ++i) {
                    if (comp[i] != c) continue;
                    long in = 0, out = 0;
                    bool self = false;
                    for (const auto& b : sub.branches) {
                        if (b.to == i && comp[b.from] == c) ++in;
                        if (b.from == i && comp[b.to] == c) ++out;
                        if (b.from == i && b.to == i) self = true;
                    }
                    long score = self ? LONG_MAX : in * out;
                    if (score > best_score || (score == best_score && pos[i] < pos[best])) {
                        best = i;
                        best_score = score;
                    }
                }
                is_cut[best] = true;
                cut.push_back(best);
            }
            if (!any) break;
        }
    }
    std::sort(cut.begin(), cut.end(), [&](int a, int b) { return pos[a] < pos[b]; });
    return cut;
}

// ---- fraction-free arithmetic --------------------------------------------------------------

// a/b for polynomials where b divides a exactly (Bareiss' divisions, cofactors).
ex exact_div(const ex& a, const ex& b) {
    ex ae = GiNaC::expand(a);
    if (b.is_equal(1) || ae.is_zero()) return ae;
    ex q;
    if (GiNaC::divide(ae, GiNaC::expand(b), q, true)) return q;
    throw std::logic_error("blocks: a fraction-free division was not exact");
}

// True when a and b (expanded polynomials) surely have no common factor: for each
// variable v in both, specialise the others to integers where lc_v(a) does not vanish and
// take the univariate gcd. A common factor G of positive degree in v keeps that degree
// (lc_v(G) divides lc_v(a)) and divides both specialisations; so a gcd free of v for every
// v proves G constant. A nonconstant specialised gcd only means "not proved": the caller
// then computes the gcd.
bool surely_coprime(const ex& a, const ex& b, const std::vector<ex>& vars) {
    if (GiNaC::is_a<GiNaC::numeric>(a) || GiNaC::is_a<GiNaC::numeric>(b)) return true;
    std::mt19937 rng(97);
    std::uniform_int_distribution<int> pick(-60, 60);
    for (const auto& v : vars) {
        if (!a.has(v) || !b.has(v)) continue;
        bool decided = false;
        for (int attempt = 0; attempt < 4 && !decided; ++attempt) {
            GiNaC::exmap pt;
            for (const auto& w : vars)
                if (!w.is_equal(v)) pt[w] = pick(rng);
            if (a.lcoeff(v).subs(pt).is_zero()) continue;
            ex g = GiNaC::gcd(GiNaC::expand(a.subs(pt)), GiNaC::expand(b.subs(pt)));
            if (g.has(v)) return false;
            decided = true;
        }
        if (!decided) return false;
    }
    return true;
}

// False when f surely does not divide p (a failed GiNaC::divide is slow): for f linear in
// some variable v, f = a*v + b, f | p needs p(v = -b/a) = 0, tested at a random point.
bool may_divide(const ex& f, const ex& p, const std::vector<ex>& vars) {
    static std::mt19937 rng(31);
    std::uniform_int_distribution<int> pick(-97, 97);
    for (const auto& v : vars) {
        if (!f.has(v) || f.degree(v) != 1) continue;
        ex a = f.coeff(v, 1), b = f.coeff(v, 0);
        GiNaC::exmap pt;
        for (const auto& w : vars)
            if (!w.is_equal(v)) pt[w] = pick(rng);
        ex an = a.subs(pt);
        if (an.is_zero()) continue;
        pt[v] = -b.subs(pt) / an;
        return p.subs(pt).is_zero();
    }
    return true;
}

// The irreducible factors (over Q) of a small polynomial, added to `out` once each.
void add_factors(const ex& p, std::vector<ex>& out) {
    ex f = GiNaC::factor(GiNaC::expand(p));
    std::vector<ex> parts;
    if (GiNaC::is_a<GiNaC::mul>(f))
        for (const auto& x : f) parts.push_back(x);
    else
        parts.push_back(f);
    for (ex x : parts) {
        if (GiNaC::is_a<GiNaC::power>(x)) x = x.op(0);
        if (GiNaC::is_a<GiNaC::numeric>(x)) continue;
        x = GiNaC::expand(x);
        bool known = false;
        for (const auto& y : out)
            if (GiNaC::expand(x - y).is_zero() || GiNaC::expand(x + y).is_zero()) known = true;
        if (!known) out.push_back(x);
    }
}

// n/d with their common factor cancelled. `likely` are factors the construction may have
// put into both (the denominators cleared from the rows): divided out first, cheaply.
void cancel(ex& n, ex& d, const std::vector<ex>& vars, const std::vector<ex>& likely = {}) {
    if (n.is_zero()) {
        d = 1;
        return;
    }
    for (const auto& f : likely) {
        ex qn, qd;
        while (may_divide(f, n, vars) && may_divide(f, d, vars) && GiNaC::divide(n, f, qn, false) &&
               GiNaC::divide(d, f, qd, false)) {
            n = qn;
            d = qd;
        }
    }
    if (surely_coprime(n, d, vars)) return;
    ex g = GiNaC::gcd(n, d);
    if (GiNaC::is_a<GiNaC::numeric>(g)) return;
    n = exact_div(n, g);
    d = exact_div(d, g);
}

bool numeric_coefficients(const ex& p, const ex& s) {
    for (int k = p.ldegree(s); k <= p.degree(s); ++k)
        if (!GiNaC::is_a<GiNaC::numeric>(p.coeff(s, k))) return false;
    return true;
}

// The control convention for a denominator: numeric ones monic (s^2 + 2*s + 10); otherwise
// the constant term (every symbol 0) positive, 1 + G*H rather than -1 - G*H, failing that
// a numeric leading coefficient positive.
void settle_sign(ex& num, ex& den, const core::context& ctx) {
    const ex& s = ctx.s();
    if (!den.is_polynomial(s) || !num.is_polynomial(s)) return;
    ex lc = den.lcoeff(s);
    if (numeric_coefficients(den, s)) {
        num = GiNaC::expand(num / lc);
        den = GiNaC::expand(den / lc);
        return;
    }
    GiNaC::exmap zero;
    for (const auto& p : ctx.parameters())
        if (den.has(p)) zero[p] = 0;
    zero[s] = 0;
    ex c0 = den.subs(zero);
    bool flip = false;
    if (GiNaC::is_a<GiNaC::numeric>(c0) && !c0.is_zero())
        flip = GiNaC::ex_to<GiNaC::numeric>(c0).is_negative();
    else if (GiNaC::is_a<GiNaC::numeric>(lc))
        flip = GiNaC::ex_to<GiNaC::numeric>(lc).is_negative();
    if (flip) {
        num = GiNaC::expand(-num);
        den = GiNaC::expand(-den);
    }
}

class solver {
public:
    solver(const diagram& d, const core::context& ctx, core::derivation* steps)
        : d_(d), ctx_(ctx), steps_(steps), n_(static_cast<int>(d.signals.size())) {}

    solution run() {
        eq_.resize(n_);
        defined_.assign(n_, false);
        for (int i : d_.order) {
            eq_[i] = d_.equation(i);
            defined_[i] = true;
        }
        show_ = steps_ && n_ <= 40;
        solution sol;
        sol.cut = choose_cut(d_);
        is_cut_.assign(n_, false);
        for (int c : sol.cut) is_cut_[c] = true;
        order_non_cut();
        reduce();
        if (numeric_in_s()) {
            fraction_free(sol);
            if (steps_) equations_step();
            if (show_) {
                display_ = true;
                solve_cut(sol.cut);
            }
        } else {
            // dead times or radicals in the blocks: simplify entry by entry
            display_ = show_;
            if (steps_) equations_step();
            solve_cut(sol.cut);
            sol.determinant = determinant_; // not simplified (only blocks' hidden modes need it)
            back_substitute(sol);
            for (int o : d_.outputs)
                for (int u : d_.inputs) {
                    transfer t = make_transfer(coefficient(sol.of[o], u), ctx_, true);
                    t.output = o;
                    t.input = u;
                    sol.tfs.push_back(t);
                }
        }
        if (steps_) {
            if (show_) output_steps(sol);
            superposition_step(sol);
        }
        return sol;
    }

private:
    const diagram& d_;
    const core::context& ctx_;
    core::derivation* steps_;
    int n_;
    bool show_ = false;    ///< write the course-style elimination (small diagrams with steps)
    bool display_ = false; ///< solve_cut writes its steps
    std::vector<linear_form> eq_, red_, cut_sol_;
    std::vector<bool> defined_, is_cut_;
    std::vector<int> topo_, topo_index_;
    ex determinant_ = 1; ///< solve_cut: the product of its pivots (det of the cut system)

    bool eliminable(int j) const { return defined_[j] && !is_cut_[j]; }

    std::vector<ex> variables() const {
        std::vector<ex> v = {ctx_.s()};
        for (const auto& p : ctx_.parameters()) v.push_back(p);
        return v;
    }

    // Every gain a rational function of s alone with rational coefficients (numeric blocks,
    // no parameter, no dead time): then the fraction-free elimination is fastest, its
    // polynomials being univariate. With symbolic blocks GiNaC::normal per entry keeps the
    // loop structure's factors (1 + G1*H1)(1 + G2*H2)... and wins.
    bool numeric_in_s() const {
        for (const auto& b : d_.branches) {
            for (const auto& p : ctx_.parameters())
                if (b.gain.has(p)) return false;
            ex nd = GiNaC::numer_denom(GiNaC::normal(b.gain));
            if (!nd.op(0).is_polynomial(ctx_.s()) || !nd.op(1).is_polynomial(ctx_.s()))
                return false;
        }
        return true;
    }

    // The exact solve without simplifying entry by entry: the cut signals' equations
    // cleared of denominators row by row, Bareiss' fraction-free elimination (E. H. Bareiss,
    // Math. Comp. 22, 1968) and back substitution, so that every cut signal is N/D with
    // polynomials and one common D; the other signals follow from their reduced forms.
    // One cancellation (gcd, skipped when coprimality is proved) per transfer function.
    void fraction_free(solution& sol) {
        const std::vector<int>& cut = sol.cut;
        const size_t k = cut.size(), m = d_.inputs.size();
        const std::vector<ex> vars = variables();
        std::vector<std::vector<ex>> N(k, std::vector<ex>(m, 0));
        ex D = 1;
        std::vector<ex> cleared; // the factors of the denominators cleared from the rows
        ex row_scales = 1;       // the product of the rows' denominators L
        if (k > 0) {
            std::vector<std::vector<ex>> P(k, std::vector<ex>(k + m, 0));
            for (size_t r = 0; r < k; ++r) {
                linear_form row = reduced(eq_[cut[r]]);
                std::vector<ex> e(k + m);
                for (size_t j = 0; j < k; ++j)
                    e[j] = GiNaC::normal((r == j ? ex(1) : ex(0)) - coefficient(row, cut[j]));
                for (size_t u = 0; u < m; ++u) e[k + u] = coefficient(row, d_.inputs[u]);
                ex L = 1;
                std::vector<ex> num(k + m), den(k + m);
                for (size_t j = 0; j < k + m; ++j) {
                    ex nd = GiNaC::numer_denom(e[j]);
                    num[j] = GiNaC::expand(nd.op(0));
                    den[j] = GiNaC::expand(nd.op(1));
                    L = GiNaC::lcm(L, den[j]);
                }
                for (size_t j = 0; j < k + m; ++j)
                    P[r][j] = GiNaC::expand(num[j] * exact_div(L, den[j]));
                add_factors(L, cleared);
                row_scales *= L;
            }
            ex prev = 1;
            for (size_t c = 0; c < k; ++c) {
                size_t p = c;
                while (p < k && P[p][c].is_zero()) ++p;
                if (p == k) {
                    std::vector<int> open(cut.begin() + static_cast<long>(c), cut.end());
                    throw_singular(d_, open);
                }
                std::swap(P[c], P[p]);
                for (size_t i = c + 1; i < k; ++i) {
                    for (size_t j = c + 1; j < k + m; ++j)
                        P[i][j] = exact_div(P[c][c] * P[i][j] - P[i][c] * P[c][j], prev);
                    P[i][c] = 0;
                }
                prev = P[c][c];
            }
            D = P[k - 1][k - 1];
            sol.determinant = D / row_scales; // Bareiss: det P = D (up to sign); not simplified
            for (size_t u = 0; u < m; ++u)
                for (size_t r = k; r-- > 0;) {
                    ex acc = P[r][k + u] * D;
                    for (size_t j = r + 1; j < k; ++j) acc -= P[r][j] * N[j][u];
                    N[r][u] = exact_div(acc, P[r][r]);
                }
        }
        // Every signal in terms of the inputs (unsimplified but exact), for the checks.
        sol.of.assign(n_, {});
        for (int u : d_.inputs) sol.of[u] = {{u, 1}};
        std::vector<int> pos(n_, -1);
        for (size_t r = 0; r < k; ++r) pos[cut[r]] = static_cast<int>(r);
        // x_i = V / (L_i * D) for input u, V a polynomial: L_i clears the denominators of the
        // signal's reduced form (over the cut signals and the inputs).
        std::vector<ex> Li(n_, 1);
        std::vector<std::vector<ex>> scaled(n_); // L_i * coefficient, per term of red_[i]
        for (int i : d_.order) {
            if (pos[i] >= 0) continue;
            ex L = 1;
            for (const auto& t : red_[i]) L = GiNaC::lcm(L, GiNaC::expand(GiNaC::denom(t.coeff)));
            Li[i] = L;
            for (const auto& t : red_[i]) {
                ex nd = GiNaC::numer_denom(t.coeff);
                scaled[i].push_back(GiNaC::expand(nd.op(0) * exact_div(L, nd.op(1))));
            }
        }
        auto numerator = [&](int i, size_t u) -> ex {
            if (pos[i] >= 0) return N[pos[i]][u];
            ex v = 0;
            for (size_t q = 0; q < red_[i].size(); ++q) {
                int j = red_[i][q].signal;
                if (j == d_.inputs[u])
                    v += scaled[i][q] * D;
                else if (pos[j] >= 0)
                    v += scaled[i][q] * N[pos[j]][u];
            }
            return GiNaC::expand(v);
        };
        for (int i : d_.order)
            for (size_t u = 0; u < m; ++u) {
                ex v = numerator(i, u);
                if (!v.is_zero()) sol.of[i].push_back({d_.inputs[u], v / (Li[i] * D)});
            }
        for (int o : d_.outputs)
            for (size_t u = 0; u < m; ++u) {
                transfer t;
                t.output = o;
                t.input = d_.inputs[u];
                ex n = numerator(o, u), den = GiNaC::expand(Li[o] * D);
                std::vector<ex> likely = cleared;
                if (pos[o] < 0) add_factors(Li[o], likely);
                cancel(n, den, vars, likely);
                if (n.is_zero()) den = 1;
                settle_sign(n, den, ctx_);
                t.num = n;
                t.den = den;
                t.tf = n / den;
                sol.tfs.push_back(t);
            }
    }

    // Non-cut signals ordered so that each comes after the signals its equation uses.
    void order_non_cut() {
        std::vector<int> state(n_, 0);
        topo_index_.assign(n_, -1);
        std::function<void(int)> visit = [&](int i) {
            state[i] = 1;
            for (const auto& t : eq_[i])
                if (eliminable(t.signal) && state[t.signal] == 0) visit(t.signal);
            state[i] = 2;
            topo_index_[i] = static_cast<int>(topo_.size());
            topo_.push_back(i);
        };
        for (int i : d_.order)
            if (eliminable(i) && state[i] == 0) visit(i);
    }

    // Every signal's equation in terms of the cut signals and the inputs only.
    linear_form reduced(const linear_form& f) const {
        linear_form r;
        for (const auto& t : f) {
            if (!eliminable(t.signal))
                merge_raw(r, t.signal, t.coeff);
            else
                for (const auto& u : red_[t.signal]) merge_raw(r, u.signal, t.coeff * u.coeff);
        }
        return normalized(r);
    }

    // f with x replaced by def, each coefficient simplified once.
    static linear_form substituted(const linear_form& f, int x, const linear_form& def) {
        linear_form r;
        for (const auto& t : f) {
            if (t.signal != x)
                merge_raw(r, t.signal, t.coeff);
            else
                for (const auto& u : def) merge_raw(r, u.signal, t.coeff * u.coeff);
        }
        return normalized(r);
    }

    void reduce() {
        red_.assign(n_, {});
        for (int i : topo_) red_[i] = reduced(eq_[i]);
    }

    // E = R - H*Y = R - G*H*F = R - G*H*(D + U) = R - G*H*D - C*G*H*E: substitute the most
    // downstream eliminable signal first, so that each is substituted once.
    std::vector<math_line> chain_lines(int x) const {
        std::vector<math_line> out;
        linear_form form = eq_[x];
        out.push_back(equation_line(d_, x, form));
        bool paren = false;
        for (int guard = 0; guard <= n_; ++guard) {
            int pick = -1;
            for (const auto& t : form)
                if (eliminable(t.signal) && (pick < 0 || topo_index_[t.signal] > topo_index_[pick]))
                    pick = t.signal;
            if (pick < 0) break;
            std::vector<shown_term> sh = shown(form);
            for (auto& st : sh)
                if (st.signal == pick) st.group = &eq_[pick];
            out.push_back(equation_line(d_, x, sh));
            paren = eq_[pick].size() > 1;
            form = substitute(form, pick, eq_[pick]);
        }
        if (paren) out.push_back(equation_line(d_, x, form));
        return out;
    }

    void equations_step() {
        std::vector<int> ins = d_.inputs;
        core::step& st = steps_->add(
            "Signal equations",
            "One equation per signal: each is a sum of blocks times signals. The inputs are " +
                prose_names(d_, ins) + "; every other signal is unknown.");
        for (int i : d_.order) st.math.push_back(equation_line(d_, i, eq_[i]));
    }

    // Gauss-Jordan on the cut signals' equations x = A*x + B*u, diagonal pivots 1 - a_kk.
    void solve_cut(const std::vector<int>& cut) {
        const size_t k = cut.size();
        cut_sol_.assign(n_, {});
        determinant_ = 1;
        if (k == 0) return;
        std::vector<linear_form> row(k);
        for (size_t r = 0; r < k; ++r) row[r] = reduced(eq_[cut[r]]);
        if (display_) {
            std::string text =
                k == 1 ? "Every loop of the diagram passes through " + sig(d_, cut[0]) +
                             ". Substitute the other signals' equations into the equation of " +
                             sig(d_, cut[0]) + " until only it and the inputs remain."
                       : "Every loop of the diagram passes through one of " +
                             prose_names(d_, cut) +
                             ". Substitute the other signals' equations into theirs until only "
                             "these and the "
                             "inputs remain.";
            core::step& st = steps_->add(
                "Eliminate the signals around the loop" + std::string(k > 1 ? "s" : ""), text);
            for (int c : cut) {
                if (show_) {
                    auto lines = chain_lines(c);
                    st.math.insert(st.math.end(), lines.begin(), lines.end());
                } else {
                    st.math.push_back(equation_line(d_, c, eq_[c]));
                }
                size_t r = static_cast<size_t>(std::find(cut.begin(), cut.end(), c) - cut.begin());
                if (!show_) st.math.push_back(equation_line(d_, c, row[r]));
            }
        }
        std::vector<bool> solved(k, false);
        core::step* st =
            display_
                ? &steps_->add(k == 1 ? "Solve for " + sig(d_, cut[0])
                                      : "Solve for " + prose_names(d_, cut),
                               k == 1 ? "Collect the terms in " + sig(d_, cut[0]) +
                                            " on the left and divide by their coefficient."
                                      : "Solve one signal at a time and substitute it into the "
                                        "other equations (Gauss-Jordan elimination).")
                : nullptr;
        for (size_t done = 0; done < k; ++done) {
            size_t r = k;
            ex pivot;
            for (size_t q = 0; q < k; ++q) {
                if (solved[q]) continue;
                ex p = GiNaC::normal(1 - coefficient(row[q], cut[q]));
                if (!p.is_zero()) {
                    r = q;
                    pivot = p;
                    break;
                }
            }
            if (r == k) {
                general_pivot(cut, row, solved, st);
                break;
            }
            determinant_ *= pivot;
            const int x = cut[r];
            linear_form rest;
            for (const auto& t : row[r])
                if (t.signal != x) rest.push_back(t);
            linear_form s;
            for (const auto& t : rest) s.push_back({t.signal, GiNaC::normal(t.coeff / pivot)});
            if (st) {
                if (!pivot.is_equal(1)) {
                    math_line m;
                    linear_form lhs = {{x, pivot}};
                    show_form(m, shown(lhs), d_).eq();
                    show_form(m, shown(rest), d_);
                    st->math.push_back(m);
                }
                st->math.push_back(equation_line(d_, x, s));
            }
            row[r] = s;
            solved[r] = true;
            for (size_t q = 0; q < k; ++q) {
                if (q == r || coefficient(row[q], x).is_zero()) continue;
                row[q] = substituted(row[q], x, s);
                if (st && !solved[q]) st->math.push_back(equation_line(d_, cut[q], row[q]));
            }
        }
        for (size_t r = 0; r < k; ++r) cut_sol_[cut[r]] = row[r];
        if (st && k > 1)
            for (size_t r = 0; r < k; ++r) st->math.push_back(equation_line(d_, cut[r], row[r]));
    }

    // Every remaining diagonal pivot is 0: solve the rest by general elimination.
    void general_pivot(const std::vector<int>& cut, std::vector<linear_form>& row,
                       std::vector<bool>& solved, core::step* st) {
        std::vector<size_t> open;
        for (size_t q = 0; q < cut.size(); ++q)
            if (!solved[q]) open.push_back(q);
        const size_t m = open.size();
        GiNaC::matrix M(static_cast<unsigned>(m), static_cast<unsigned>(m));
        for (size_t i = 0; i < m; ++i)
            for (size_t j = 0; j < m; ++j)
                M(i, j) = (i == j ? ex(1) : ex(0)) - coefficient(row[open[i]], cut[open[j]]);
        std::vector<int> open_signals;
        for (size_t q : open) open_signals.push_back(cut[q]);
        ex det = GiNaC::normal(M.determinant());
        if (det.is_zero()) throw_singular(d_, open_signals);
        determinant_ *= det;
        GiNaC::matrix Minv = M.inverse();
        // x_open = Minv * (input part of each open row)
        std::vector<linear_form> sol(m);
        for (size_t i = 0; i < m; ++i) {
            linear_form f;
            for (size_t j = 0; j < m; ++j)
                for (const auto& t : row[open[j]])
                    if (std::find(open_signals.begin(), open_signals.end(), t.signal) ==
                        open_signals.end())
                        merge_raw(f, t.signal, Minv(i, j) * t.coeff);
            sol[i] = normalized(f);
        }
        if (st)
            st->text += " The remaining equations have no signal to solve for on its own (each "
                        "1 minus its loop gain is 0); they are solved together.";
        for (size_t i = 0; i < m; ++i) {
            row[open[i]] = sol[i];
            solved[open[i]] = true;
        }
        for (size_t q = 0; q < cut.size(); ++q)
            for (size_t i = 0; i < m; ++i)
                if (!coefficient(row[q], open_signals[i]).is_zero())
                    row[q] = substituted(row[q], open_signals[i], sol[i]);
    }

    void back_substitute(solution& sol) {
        sol.of.assign(n_, {});
        for (int u : d_.inputs) sol.of[u] = {{u, 1}};
        for (int c : sol.cut) sol.of[c] = cut_sol_[c];
        for (int i : topo_) {
            linear_form f;
            for (const auto& t : red_[i]) {
                if (is_cut_[t.signal])
                    for (const auto& v : cut_sol_[t.signal])
                        merge_raw(f, v.signal, t.coeff * v.coeff);
                else
                    merge_raw(f, t.signal, t.coeff);
            }
            sol.of[i] = normalized(f);
        }
    }

    linear_form tf_form(const solution& sol, int o) const {
        linear_form f;
        for (const auto& t : sol.tfs)
            if (t.output == o && !t.tf.is_zero()) f.push_back({t.input, t.tf});
        return f;
    }

    void output_steps(const solution& sol) {
        for (int o : d_.outputs) {
            if (is_cut_[o]) continue;
            core::step& st = steps_->add(
                "Substitute back: " + sig(d_, o),
                sol.cut.empty()
                    ? "Substitute the equations of the signals it depends on."
                    : "Substitute the equations down to " + prose_names(d_, sol.cut) +
                          " and the inputs, then the solution for " + prose_names(d_, sol.cut) +
                          ".");
            if (show_) {
                auto lines = chain_lines(o);
                st.math.insert(st.math.end(), lines.begin(), lines.end());
            } else {
                st.math.push_back(equation_line(d_, o, eq_[o]));
            }
            bool has_cut = false;
            std::vector<shown_term> sh = shown(red_[o]);
            for (auto& t : sh)
                if (is_cut_[t.signal]) {
                    t.group = &cut_sol_[t.signal];
                    has_cut = true;
                }
            core::math_line last = equation_line(d_, o, tf_form(sol, o));
            if (has_cut) {
                core::math_line with = equation_line(d_, o, sh);
                if (with.pieces.back().plain != last.pieces.back().plain) st.math.push_back(with);
            }
            st.math.push_back(last);
        }
    }

    void superposition_step(const solution& sol) {
        bool several = d_.inputs.size() > 1;
        core::step& st =
            steps_->add(several ? "Superposition" : "Transfer functions",
                        several ? "The system is linear: each output is the sum of the inputs' "
                                  "contributions. Setting all "
                                  "inputs but one to zero gives each transfer function."
                                : "Each output divided by the input.");
        for (int o : d_.outputs) {
            if (several) st.math.push_back(equation_line(d_, o, tf_form(sol, o)));
            for (const auto& t : sol.tfs) {
                if (t.output != o) continue;
                math_line m;
                m.note(d_.signals[o].name + "/" + d_.signals[t.input].name,
                       "\\frac{" + signal_latex(d_, o) + "}{" + signal_latex(d_, t.input) + "}")
                    .eq();
                show_fraction(m, t.num, t.den);
                if (!t.delay_factor.is_equal(1)) m.note("*", " ") << t.delay_factor;
                if (several) {
                    std::string zero, zl;
                    for (int u : d_.inputs)
                        if (u != t.input) {
                            zero += (zero.empty() ? "" : ", ") + d_.signals[u].name + " = 0";
                            zl += (zl.empty() ? "" : ",\\ ") + signal_latex(d_, u) + " = 0";
                        }
                    m.note("   (" + zero + ")", "\\quad (" + zl + ")");
                }
                st.math.push_back(m);
            }
        }
    }
};

} // namespace

solution solve(const diagram& d, const core::context& ctx, core::derivation* steps) {
    solver s(d, ctx, steps);
    return s.run();
}

namespace {

bool has_exp_of_s(const ex& e, const ex& s) {
    if (GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == "exp" &&
        e.has(s))
        return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_exp_of_s(e.op(i), s)) return true;
    return false;
}

} // namespace

// GiNaC::normal already cancels common factors over Q(parameters, s); what is left is the
// control convention for the denominator. (core::make_rational_function does the same
// but also decides signs under assumptions and reports the cancelled factor, which costs
// a multivariate gcd and interval arithmetic per transfer function: too slow for the
// 2^n-term denominators of n nested loops, and blocks has no assumptions to use.)
transfer make_transfer(const ex& coeff, const core::context& ctx, bool simplified) {
    transfer t;
    const ex& s = ctx.s();
    ex e = simplified ? coeff : GiNaC::normal(coeff);
    if (has_exp_of_s(e, s)) {
        core::rational_or(
            [&] {
                core::rational_function rf = core::make_rational_function(e, ctx);
                t.num = rf.num.to_expr(s);
                t.den = rf.den.to_expr(s);
                if (!rf.delay.is_zero()) t.delay_factor = GiNaC::exp(-rf.delay * s);
            },
            [&] {
                // a loop around a dead time: not one delay times a rational function
                ex nd = GiNaC::numer_denom(e);
                t.num = nd.op(0);
                t.den = nd.op(1);
            });
        t.tf = t.num / t.den * t.delay_factor;
        return t;
    }
    ex nd = GiNaC::numer_denom(e);
    t.num = GiNaC::expand(nd.op(0));
    t.den = GiNaC::expand(nd.op(1));
    settle_sign(t.num, t.den, ctx);
    t.num = collected_in_s(t.num, s);
    t.den = collected_in_s(t.den, s);
    t.tf = t.num / t.den;
    return t;
}

ex collected_in_s(const ex& p, const ex& s) {
    ex e = GiNaC::expand(p);
    if (!e.has(s) || !e.is_polynomial(s)) return e;
    return core::poly::from_expr(e, s).to_expr(s);
}

void throw_singular(const diagram& d, const std::vector<int>& signals) {
    std::vector<int> comp = strong_components(d);
    std::vector<bool> within(d.signals.size(), false);
    for (size_t i = 0; i < d.signals.size(); ++i)
        for (int s : signals)
            if (comp[i] == comp[s]) within[i] = true;
    bool complete = true;
    std::vector<chain> loops = find_loops(d, false, &complete, &within);
    std::string msg;
    if (loops.size() == 1) {
        msg = "the algebraic loop " + chain_text(d, loops[0], true) + " has loop gain " +
              core::to_text(GiNaC::normal(loops[0].gain)) +
              ": 1 - (loop gain) = 0, so the signal equations are singular (" + names(d, signals) +
              (signals.size() == 1 ? " is" : " are") + " not determined)";
    } else {
        msg = "the algebraic loops ";
        for (size_t k = 0; k < loops.size() && k < 6; ++k)
            msg += (k ? ", " : "") + chain_text(d, loops[k], true) + " (gain " +
                   core::to_text(GiNaC::normal(loops[k].gain)) + ")";
        if (loops.size() > 6) msg += " and " + std::to_string(loops.size() - 6) + " more";
        msg += " make the signal equations singular (the determinant 1 - (sum of loop gains) + ... "
               "is 0; " +
               names(d, signals) + (signals.size() == 1 ? " is" : " are") + " not determined)";
    }
    throw unsupported_error(msg);
}

} // namespace sdomain::blocks
