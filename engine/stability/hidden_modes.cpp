#include "stability/hidden_modes.h"

#include "stability/root_count.h"
#include "stability/routh.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/qpoly.h"

namespace sdomain::stability {

using GiNaC::ex;

namespace {

void classify(core::hidden_mode& m, const core::context& ctx) {
    const ex& s = ctx.s();
    core::poly f = core::poly::from_expr(m.c.factor, s);
    m.roots = core::find_roots(f, ctx);
    if (f.is_rational()) {
        m.stable = count_roots(core::qpoly::from_poly(f)).stable();
        return;
    }
    try {
        routh_options opt;
        opt.steps = false;
        routh_result r = analyze_routh(m.c.factor, ctx, opt);
        m.stable = r.stable;
        if (!r.stable)
            for (const auto& c : r.conditions.conditions) m.stable_if.push_back(c.text);
    } catch (const unsupported_error&) {
        // complex coefficients or over a degree limit: left open
    }
}

} // namespace

std::vector<core::hidden_mode> classify_hidden_modes(const std::vector<core::cancellation>& cs,
                                                     const core::context& ctx) {
    std::vector<core::hidden_mode> out;
    for (const auto& c : cs) {
        core::hidden_mode m;
        m.c = c;
        classify(m, ctx);
        out.push_back(m);
    }
    return out;
}

ex unstable_part(const std::vector<core::hidden_mode>& modes) {
    ex p = 1;
    for (const auto& m : modes)
        if (!m.stable || !*m.stable) p *= GiNaC::pow(m.c.factor, m.c.multiplicity);
    return p;
}

} // namespace sdomain::stability
