// Small numeric helpers of the frequency area.
#pragma once

#include <ginac/ginac.h>

#include <cmath>

namespace sdomain::frequency {

inline constexpr double pi = 3.14159265358979323846;

/// The real part of e as a double (NaN when e does not evaluate to a number).
inline double real_double(const GiNaC::ex& e) {
    GiNaC::ex v = GiNaC::evalf(e);
    return GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).real().to_double()
                                          : std::nan("");
}

} // namespace sdomain::frequency
