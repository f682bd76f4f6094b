// Where L0(jω) meets the real axis, exactly: the roots ω >= 0 of I(ω) (I(ω)/ω is a
// polynomial in ω²) at which L0 is finite and not zero, each with the value R/M there and
// the direction in which Im L0 passes through zero (DESIGN.md §6). Values are real algebraic
// numbers: radicals when ω² has degree <= 2 over Q, otherwise "the root of P in (a, b)" with
// the value to 30 digits.
#pragma once

#include "core/qpoly.h"
#include "frequency/open_loop.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::frequency {

/// A real algebraic number with what is known of it.
struct algebraic_value {
    GiNaC::ex exact; ///< radicals (valid when has_exact)
    bool has_exact = false;
    core::qpoly polynomial; ///< a polynomial over Q it is a root of (when !has_exact)
    std::string variable;   ///< the name of polynomial's variable ("omega^2", "x")
    double value = 0;
    std::string digits; ///< the value to 30 significant digits
    /// The exact form if there is one, else the decimal (15 digits).
    GiNaC::ex best() const;
    /// For people: the exact form, or the decimal to 10 digits.
    GiNaC::ex shown() const;
};

/// The rational a decimal string stands for ("1.25", "-3.5e-7").
GiNaC::numeric rational_of_decimal(const std::string& digits);

/// A float rounded to 10 significant digits for people (anything else as it is).
GiNaC::ex shown_number(const GiNaC::ex& e);

/// The frequency ω = √u of a root u >= 0 of a polynomial in u = ω² (u refined as needed).
algebraic_value frequency_from_square(core::real_root u);

/// Evaluate the rational function p(u)/q(u) (polynomials in u = ω²) at the root u exactly:
/// radicals when u is one, else the value to 30 digits (and a polynomial the value is a root
/// of, by a resultant, when its degree stays small).
algebraic_value value_at_square(const core::qpoly& p, const core::qpoly& q, core::real_root u);

struct axis_crossing {
    core::real_root u;     ///< ω² (u = 0 for ω = 0)
    algebraic_value omega; ///< ω >= 0
    algebraic_value value; ///< L0(jω), real, non-zero
    /// How Im L0(jω) changes as ω increases through the crossing: +1 from negative to
    /// positive, −1 the other way, 0 touching (a root of even multiplicity).
    int direction = 0;
};

/// Every crossing with ω >= 0 (ω = 0 when L0(0) is finite and non-zero), increasing in ω.
/// I ≡ 0 (L0(jω) real for every ω) is unsupported (exit 3).
std::vector<axis_crossing> real_axis_crossings(const axis_split& split);

/// Sign of the polynomial p(ω) (even or odd) just above (side = +1) or below (−1) the
/// frequency ω = √u, u a real algebraic number >= 0 (any polynomial's root). The Sturm chain
/// of p is built once for many questions.
class sign_near {
public:
    explicit sign_near(const core::qpoly& p);
    int beside(const core::real_root& u, int side) const;

private:
    bool odd_ = false;
    core::qpoly pt_;                         ///< p = ω^k p̃(ω²)
    mutable core::qpoly sqf_;                ///< p̃'s square-free part, on first use
    mutable std::vector<core::qpoly> chain_; ///< its Sturm chain, on first use
    mutable bool ready_ = false;
};

/// The roots u > 0 of p, increasing (Descartes' rule, core/descartes.h).
std::vector<core::real_root> positive_roots(const core::qpoly& p);

/// One question of sign_near.
int sign_beside(const core::qpoly& p, const core::real_root& u, int side);

} // namespace sdomain::frequency
