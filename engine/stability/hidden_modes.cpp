#include "stability/hidden_modes.h"

#include "stability/root_count.h"
#include "stability/routh.h"

#include "core/context.h"
#include "core/errors.h"
#include "core/qpoly.h"
#include "core/sign.h"

#include <optional>

namespace sdomain::stability {

using GiNaC::ex;

namespace {

// Stable (every root in Re s < 0) or not, from the roots themselves when they are all
// known and free of parameters; nothing when some root or the sign of its real part is not.
std::optional<bool> decided_by_roots(const core::root_set& roots, const core::context& ctx) {
    if (!roots.complete || roots.roots.empty()) return std::nullopt;
    bool stable = true;
    for (const auto& r : roots.roots) {
        if (!ctx.parameters_in(r.value).empty()) return std::nullopt;
        core::sign re = core::sign_of(GiNaC::real_part(r.value), ctx);
        if (re == core::sign::negative) continue;
        if (re == core::sign::positive || re == core::sign::zero || re == core::sign::nonnegative)
            stable = false;
        else return std::nullopt;
    }
    return stable;
}

void classify(core::hidden_mode& m, const core::context& ctx) {
    const ex& s = ctx.s();
    core::poly f = core::poly::from_expr(m.c.factor, s);
    m.roots = core::find_roots(f, ctx);
    if (f.is_rational()) {
        m.stable = count_roots(core::qpoly::from_poly(f)).stable();
        return;
    }
    if (auto decided = decided_by_roots(m.roots, ctx)) {
        m.stable = *decided; // complex coefficients (s - I) with constant roots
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

bool has_complex_coefficients(const core::hidden_mode& m, const ex& s) {
    core::poly f = core::poly::from_expr(m.c.factor, s);
    for (int k = 0; k <= f.degree(); ++k)
        if (!GiNaC::expand(GiNaC::imag_part(f.coeff(k))).is_zero()) return true;
    return false;
}

ex unstable_part(const std::vector<core::hidden_mode>& modes) {
    ex p = 1;
    for (const auto& m : modes)
        if (!m.stable || !*m.stable) p *= GiNaC::pow(m.c.factor, m.c.multiplicity);
    return p;
}

} // namespace sdomain::stability
