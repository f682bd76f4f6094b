// Signal equations written for the derivation the way the course writes them:
// E = R - H*Y, terms in the order written, a substituted signal in parentheses
// (E = R - G*H*(D + U)). Only formatting; the algebra is done elsewhere.
#pragma once

#include "blocks/diagram.h"
#include "core/derivation.h"

#include <string>
#include <vector>

namespace sdomain::blocks {

/// A displayed term: coeff * signal, or coeff * (group) for a substituted signal.
struct shown_term {
    GiNaC::ex coeff;
    int signal = 0;
    const linear_form* group = nullptr; ///< when set: shown as coeff*(group)
};

std::vector<shown_term> shown(const linear_form& f);

/// Append sum of terms ("0" when empty) to a math line.
core::math_line& show_form(core::math_line& m, const std::vector<shown_term>& terms,
                           const diagram& d);
/// "X = form".
core::math_line equation_line(const diagram& d, int lhs, const linear_form& f);
core::math_line equation_line(const diagram& d, int lhs, const std::vector<shown_term>& terms);
/// Plain text of a linear form (for JSON: "C*G/(C*G*H + 1)*R + G/(C*G*H + 1)*D").
std::string form_text(const linear_form& f, const diagram& d);
std::string form_latex(const linear_form& f, const diagram& d);
/// The signal's name in LaTeX (E_i for Ei).
std::string signal_latex(const diagram& d, int i);

/// A coefficient that prints with a leading minus (-H, -G/(1 + G*H), -2).
bool prints_negative(const GiNaC::ex& c);

/// The same product with the signs the course writes: a denominator's constant term
/// positive (-G1*G2/(1 - G2*H1), never G1*G2/(-1 + G2*H1)) and a sum of negative terms as
/// a minus (-G3*(1 + H2), never G3*(-1 - H2)). Only the form changes, never the value.
GiNaC::ex tidy_sign(const GiNaC::ex& c);

/// A product that reads better with its minus in front: -G1*G2*(1 + H2)/(1 - G1*G2*H1)
/// rather than the printer's G1*G2*(-1 - H2)/(1 - G1*G2*H1).
bool negative_inside(const GiNaC::ex& c);

/// num/den with a leading minus taken out of the numerator: -G*H/(1 + C*G*H), never
/// (-G*H)/(1 + C*G*H).
core::math_line& show_fraction(core::math_line& m, const GiNaC::ex& num, const GiNaC::ex& den);
std::string fraction_text_signed(const GiNaC::ex& num, const GiNaC::ex& den);
std::string fraction_latex_signed(const GiNaC::ex& num, const GiNaC::ex& den);

} // namespace sdomain::blocks
