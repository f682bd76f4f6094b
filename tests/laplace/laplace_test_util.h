// Helpers shared by the Laplace tests: parse in the right domain, compare exactly.
#pragma once

#include "core/assumptions.h"
#include "core/context.h"
#include "core/parser.h"
#include "support/expr.h"
#include "core/print.h"
#include "laplace/forward.h"

#include <ginac/ginac.h>

#include <string>

namespace lt {

using test_support::s_expr;

inline GiNaC::ex t_expr(const std::string& text, sdomain::core::context& ctx) {
    sdomain::core::parse_options o;
    o.where = sdomain::core::domain::t_domain;
    sdomain::laplace::add_time_function_hooks(o, ctx);
    return sdomain::core::parse(text, ctx, o).value;
}

using test_support::any_expr;

/// a - b normalises to 0
inline bool same(const GiNaC::ex& a, const GiNaC::ex& b) {
    return GiNaC::normal(a - b).is_zero();
}

/// equal as functions: at a few sample points of t (and parameters), 30 digits
inline bool same_values(const GiNaC::ex& a, const GiNaC::ex& b, const sdomain::core::context& ctx,
                        GiNaC::exmap values = {}) {
    long old = GiNaC::Digits;
    GiNaC::Digits = 30;
    bool ok = true;
    for (double tv : {0.3, 1.1, 2.7}) {
        values[ctx.t()] = GiNaC::numeric(tv);
        GiNaC::ex d = GiNaC::evalf((a - b).subs(values));
        GiNaC::ex m = GiNaC::evalf(GiNaC::abs(a.subs(values)) + 1);
        if (!GiNaC::is_a<GiNaC::numeric>(d) || !GiNaC::is_a<GiNaC::numeric>(m) ||
            GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(d)) >
                GiNaC::numeric(1, 1000000000000LL) * GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(m)))
            ok = false;
    }
    GiNaC::Digits = old;
    return ok;
}

} // namespace lt
