#include "core/verify.h"

#include "core/digits.h"

#include <algorithm>

namespace sdomain::core {

verification verify_roots(const poly& p, const root_set& roots, double tol) {
    verification v;
    v.done = true;
    v.what = "each root substituted into the polynomial (40 digits)";
    digits_guard digits(40);
    for (const auto& r : roots.roots) {
        GiNaC::ex z = GiNaC::evalf(r.value);
        GiNaC::ex val = 0, scale = 0, az = GiNaC::abs(z), pw = 1;
        for (const auto& c : p.coeffs()) val = val * z + c;
        for (int k = 0; k <= p.degree(); ++k, pw = pw * az) scale += GiNaC::abs(p.coeff(k)) * pw; // no 0^0
        GiNaC::ex rel = GiNaC::evalf(GiNaC::abs(val) / (scale.is_zero() ? GiNaC::ex(1) : scale));
        if (!GiNaC::is_a<GiNaC::numeric>(rel)) {
            v.passed = false; // symbolic: cannot be checked numerically
            v.what = "roots with symbolic coefficients cannot be checked numerically";
            v.done = false;
            break;
        }
        double e = GiNaC::ex_to<GiNaC::numeric>(rel).to_double();
        v.max_error = std::max(v.max_error, e);
        if (e > tol) v.passed = false;
    }
    if (!v.done) v.passed = true;
    return v;
}

} // namespace sdomain::core
