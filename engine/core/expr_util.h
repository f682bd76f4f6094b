// Small structural questions about GiNaC expressions, asked all over the engine.
#pragma once

#include "core/deadline.h"
#include "core/limits.h"
#include "core/refusals.h"

#include <ginac/ginac.h>

#include <optional>

#include <algorithm>
#include <utility>
#include <vector>

namespace sdomain::core {

/// e is a call of the GiNaC function `name` ("exp", "sin", "step", "DiracDelta", ...).
inline bool is_function(const GiNaC::ex& e, const char* name) {
    return GiNaC::is_a<GiNaC::function>(e) && GiNaC::ex_to<GiNaC::function>(e).get_name() == name;
}

/// e contains some symbol (is not a constant like 2, sqrt(3) or pi).
inline bool has_symbol(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_symbol(e.op(i))) return true;
    return false;
}

/// The factors of a product with their exponents: e = prod g^k over `out` (integer powers
/// split, everything else a factor of its own), each exponent times k.
inline void product_parts(const GiNaC::ex& e, int k, std::vector<std::pair<GiNaC::ex, int>>& out) {
    if (GiNaC::is_a<GiNaC::mul>(e)) {
        for (const auto& f : e) product_parts(f, k, out);
    } else if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_integer()) {
        product_parts(e.op(0), k * GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int(), out);
    } else {
        out.emplace_back(e, k);
    }
}

/// e is a polynomial with rational coefficients in its symbols (no sqrt(2), pi, floats,
/// functions or non-integer powers): what GiNaC's gcd, content and factor accept (some of
/// them crash rather than throw on anything else: content of sqrt(2)*x^2 + sqrt(2)*y).
inline bool is_rational_polynomial(const GiNaC::ex& e) {
    if (GiNaC::is_a<GiNaC::symbol>(e)) return true;
    if (GiNaC::is_a<GiNaC::numeric>(e)) return GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        for (const auto& x : e)
            if (!is_rational_polynomial(x)) return false;
        return true;
    }
    if (GiNaC::is_a<GiNaC::power>(e))
        return GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
               GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_nonneg_integer() &&
               is_rational_polynomial(e.op(0));
    return false;
}

/// e is a rational number.
inline bool is_rational_number(const GiNaC::ex& e) {
    return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
}

/// The total degree of an expanded polynomial in `vars` (largest sum of exponents of a term).
inline int total_degree(const GiNaC::ex& expanded, const GiNaC::lst& vars) {
    auto term_degree = [&](const GiNaC::ex& t) {
        int d = 0;
        for (const auto& v : vars) d += t.degree(v);
        return d;
    };
    if (!GiNaC::is_a<GiNaC::add>(expanded)) return term_degree(expanded);
    int best = 0;
    for (const auto& t : expanded) best = std::max(best, term_degree(t));
    return best;
}

/// Multivariate factoring is costly and its cost is erratic (GiNaC: a^322*b + 1 takes
/// minutes, (a+b+...+f)^6 with 924 terms more than 6 s, a^40 - b^40 more than 6 s), and so is
/// univariate factoring beyond the degree limit (96*x^300 - 50: 4.6 s, Hensel lifting; a
/// parameter's power is not held to that limit): true for one symbol up to the degree limit
/// (200 unless raised: 0.6 s at worst), or up to 8 symbols with total degree at most 24 and
/// at most 400 terms.
inline bool factoring_is_cheap(const GiNaC::ex& p) {
    GiNaC::exset syms;
    for (GiNaC::const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) syms.insert(*it);
    if (syms.empty()) return true;
    if (syms.size() == 1) {
        const GiNaC::ex& x = *syms.begin();
        return !p.is_polynomial(x) || GiNaC::expand(p).degree(x) <= limits().degree;
    }
    if (syms.size() > 8) return false;
    for (const auto& x : syms)
        if (!p.is_polynomial(x)) return false;
    GiNaC::ex x = GiNaC::expand(p);
    size_t terms = GiNaC::is_a<GiNaC::add>(x) ? x.nops() : 1;
    if (terms > 400) return false;
    GiNaC::lst vars;
    for (const auto& v : syms) vars.append(v);
    return total_degree(x, vars) <= 24;
}

/// GiNaC::factor, or e itself when GiNaC cannot factor it (coefficients such as pi) or
/// factoring would be too costly (see factoring_is_cheap).
/// Each factor of a product expanded: GiNaC's factor() may return an irreducible factor
/// unexpanded (C*(L*s^2 + R*s) + 1 or C*L*s^2 + C*R*s + 1, by its hash order, which varies
/// from run to run); expanded, equal factorisations print alike.
inline GiNaC::ex expand_each_factor(const GiNaC::ex& f) {
    if (GiNaC::is_a<GiNaC::mul>(f)) {
        GiNaC::exvector v;
        for (const auto& x : f) v.push_back(expand_each_factor(x));
        return GiNaC::mul(v);
    }
    if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)))
        return GiNaC::pow(GiNaC::expand(f.op(0)), f.op(1));
    return GiNaC::expand(f);
}

/// The one symbol of e, if it has exactly one.
inline std::optional<GiNaC::ex> single_symbol(const GiNaC::ex& e) {
    std::optional<GiNaC::ex> x;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) {
            if (x && !x->is_equal(*it)) return std::nullopt;
            x = *it;
        }
    return x;
}

/// A univariate polynomial of high degree: its square-free decomposition (Yun, one gcd:
/// cheap), each part factored where factoring is cheap. (s + 1)^250 is (s + 1)^250, not a
/// degree-250 polynomial handed to a numeric root finder.
inline GiNaC::ex factor_square_free_parts(const GiNaC::ex& e, const GiNaC::ex& x) {
    GiNaC::ex q = GiNaC::sqrfree(GiNaC::expand(e), GiNaC::lst{x});
    auto part = [](const GiNaC::ex& f) -> GiNaC::ex {
        bool power = GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1));
        GiNaC::ex b = power ? f.op(0) : f;
        if (factoring_is_cheap(b)) b = GiNaC::factor(b);
        return power ? GiNaC::pow(b, f.op(1)) : b;
    };
    if (!GiNaC::is_a<GiNaC::mul>(q)) return part(q);
    GiNaC::exvector v;
    for (const auto& f : q) v.push_back(part(f));
    return GiNaC::mul(v);
}

inline GiNaC::ex factor_or_self(const GiNaC::ex& e) {
    check_deadline();
    if (factoring_is_cheap(e))
        return over_rationals_or([&] { return expand_each_factor(GiNaC::factor(e)); },
                                 [&] { return e; });
    auto x = single_symbol(e);
    if (!x || !e.is_polynomial(*x)) return e;
    return over_rationals_or([&] { return expand_each_factor(factor_square_free_parts(e, *x)); },
                             [&] { return e; });
}

/// GiNaC::gcd, or 1 when GiNaC cannot compute it (coefficients such as pi).
inline GiNaC::ex gcd_or_one(const GiNaC::ex& a, const GiNaC::ex& b) {
    return over_rationals_or([&] { return GiNaC::gcd(a, b); }, [] { return GiNaC::ex(1); });
}

} // namespace sdomain::core
