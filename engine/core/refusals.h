// The exceptions the engine expects from GiNaC and CLN -- and only those. A fallback that
// catches std::exception would turn bad_alloc, a limit, the time limit or one of the
// engine's own logic errors into a weaker answer ("unknown", "not factored", "skipped");
// these two catch exactly what they mean and let everything else through.
#pragma once

#include "core/errors.h"

#include <cln/exception.h>
#include <ginac/numeric.h>

#include <optional>
#include <stdexcept>

namespace sdomain::core {

/// f(), or otherwise() when GiNaC refuses because a coefficient is not a rational number:
/// its polynomial algorithms (gcd, factor, quo, rem, sqrfree, resultant over non-rational
/// coefficients such as pi or 1.5) throw std::invalid_argument. The engine's own
/// input_error (also an invalid_argument) passes through.
template <class F, class G>
auto over_rationals_or(F&& f, G&& otherwise) -> decltype(f()) {
    try {
        return f();
    } catch (const input_error&) {
        throw;
    } catch (const std::invalid_argument&) {
        return otherwise();
    }
}

/// f(), or otherwise() when a value is undefined: evaluation at a pole (GiNaC::pole_error,
/// a std::domain_error: log(0), 1/0), GiNaC's exact division by zero (std::overflow_error
/// from numeric::div, e.g. in normal()), or a floating-point overflow, underflow or NaN in
/// CLN (cln::runtime_exception, division by zero included).
template <class F, class G>
auto defined_or(F&& f, G&& otherwise) -> decltype(f()) {
    try {
        return f();
    } catch (const std::domain_error&) {
        return otherwise();
    } catch (const std::overflow_error&) {
        return otherwise();
    } catch (const cln::runtime_exception&) {
        return otherwise();
    }
}

/// f(), or otherwise() when f's conversion to polynomials over Q refuses: qpoly::from_expr
/// and poly::from_expr throw input_error for a coefficient beyond Q or a negative power,
/// GiNaC std::invalid_argument, and normal() a division by zero (see defined_or). For code
/// that parses nothing, so an input_error here can only mean "not over Q"; the time limit,
/// the size limits (unsupported_error) and bad_alloc pass through.
template <class F, class G>
auto rational_or(F&& f, G&& otherwise) -> decltype(f()) {
    try {
        return defined_or(f, otherwise);
    } catch (const std::invalid_argument&) {
        return otherwise();
    }
}

/// The value of a constant expression as a GiNaC number (to the current Digits), or nothing
/// when it has none: a symbol is left, or the value is undefined (see defined_or).
inline std::optional<GiNaC::numeric> numeric_value(const GiNaC::ex& e) {
    return defined_or(
        [&]() -> std::optional<GiNaC::numeric> {
            GiNaC::ex v = GiNaC::evalf(e);
            if (!GiNaC::is_a<GiNaC::numeric>(v)) return std::nullopt;
            return GiNaC::ex_to<GiNaC::numeric>(v);
        },
        []() -> std::optional<GiNaC::numeric> { return std::nullopt; });
}

} // namespace sdomain::core
