// Printing expressions. `to_text` gives the canonical text form: read back by sdomain's own
// parser and by SymPy's sympify (^ for powers, pi, I, Heaviside, DiracDelta(t, n)), with
// terms in the order a textbook writes them (descending powers of s; constants first in
// time functions). `to_latex` gives the same structure in LaTeX with the course's
// notation (omega_n, zeta, K_1, e^{-t}, u(t), delta(t)).
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace sdomain::core {

/// Plain text for LaTeX's \\text{...}: ^ _ & % # $ escaped.
std::string latex_text_escape(const std::string& t);

std::string to_text(const GiNaC::ex& e);
std::string to_latex(const GiNaC::ex& e);

/// num/den as written, without GiNaC's re-normalisation of the denominator
/// ((s + 3)/(s^2 + 3*s + 2), never 5/(5*s + 3) for 1/(s + 3/5)).
std::string fraction_text(const GiNaC::ex& num, const GiNaC::ex& den);
std::string fraction_latex(const GiNaC::ex& num, const GiNaC::ex& den);

/// LaTeX spelling of a symbol name: zeta -> \zeta, wn -> \omega_n, K1 -> K_{1}.
std::string latex_name(const std::string& name);

/// A double in the shortest form that reads back to the same value ("0.1", "1e-20").
std::string format_double(double x);

} // namespace sdomain::core
