// Small structural questions about GiNaC expressions, asked all over the engine.
#pragma once

#include <ginac/ginac.h>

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

/// e is a rational number.
inline bool is_rational_number(const GiNaC::ex& e) {
    return GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_rational();
}

/// Multivariate factoring is costly at high degree (a^322*b + 1 takes minutes in GiNaC):
/// true for one symbol, or up to 8 symbols each of degree at most 40.
inline bool factoring_is_cheap(const GiNaC::ex& p) {
    GiNaC::exset syms;
    for (GiNaC::const_preorder_iterator it = p.preorder_begin(); it != p.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it)) syms.insert(*it);
    if (syms.size() <= 1) return true;
    if (syms.size() > 8) return false;
    for (const auto& x : syms)
        if (!p.is_polynomial(x) || p.degree(x) > 40 || p.ldegree(x) < -40) return false;
    return true;
}

/// GiNaC::factor, or e itself when GiNaC cannot factor it (coefficients such as pi) or
/// factoring would be too costly (see factoring_is_cheap).
inline GiNaC::ex factor_or_self(const GiNaC::ex& e) {
    if (!factoring_is_cheap(e)) return e;
    try {
        return GiNaC::factor(e);
    } catch (const std::exception&) {
        return e;
    }
}

/// GiNaC::gcd, or 1 when GiNaC cannot compute it (coefficients such as pi).
inline GiNaC::ex gcd_or_one(const GiNaC::ex& a, const GiNaC::ex& b) {
    try {
        return GiNaC::gcd(a, b);
    } catch (const std::exception&) {
        return 1;
    }
}

} // namespace sdomain::core
