// Printing expressions. `to_text` gives the canonical text form: read back by sdomain's own
// parser and by SymPy's sympify (^ for powers, pi, I, Heaviside, DiracDelta(t, n)), with
// terms in the order a textbook writes them (descending powers of s; constants first in
// time functions). `to_latex` gives the same structure in LaTeX with the course's
// notation (omega_n, zeta, K_1, e^{-t}, u(t), delta(t)). Both wrap the base of a power
// whenever it is not a symbol, a positive integer or a function call, and print the root
// of an even power of a real expression as an absolute value: (b^2)^(1/2) is Abs(b)
// (SymPy's spelling; sdomain's parser reads abs and Abs).
#pragma once

#include <ginac/ginac.h>

#include <memory>
#include <string>
#include <vector>

namespace sdomain::core {

/// Plain text for LaTeX's \\text{...}: ^ _ & % # $ escaped.
std::string latex_text_escape(const std::string& t);

std::string to_text(const GiNaC::ex& e);

struct print_memo;
/// Several expressions printed exactly as to_text prints each, sharing what the printer
/// works out about their common sub-expressions (each sum's term order, each sort key):
/// for a result that prints a sum and then its terms one by one (ilaplace's f(t) and its
/// modes), which separate to_text calls would work out again each time.
class text_session {
public:
    text_session();
    ~text_session();
    text_session(const text_session&) = delete;
    text_session& operator=(const text_session&) = delete;
    std::string operator()(const GiNaC::ex& e);

private:
    std::shared_ptr<print_memo> memo_;
};
/// to_text for people to read (text reports, derivations): the imaginary unit is the
/// course's j (-1 + 2j, j*sqrt(3)); sdomain's parser reads it back, SymPy does not.
std::string to_display(const GiNaC::ex& e);
std::string to_latex(const GiNaC::ex& e);

/// The terms of a sum in the order to_text prints them (a non-sum is its one term): for
/// lists that follow a sum term by term (laplace's linearity table), which GiNaC's own
/// order would make vary with its hashes from run to run.
std::vector<GiNaC::ex> terms_in_print_order(const GiNaC::ex& e);

/// base^expo as written, GiNaC not asked to evaluate it (s^0, 2^2, (s + 1)^2 in a
/// derivation), the base wrapped by the printers' rule: a power, product, sum, negative
/// number or fraction as a base is parenthesised ((b^2)^(3/2); LaTeX
/// \left(b^{2}\right)^{\frac{3}{2}}, never a double superscript).
std::string power_text(const GiNaC::ex& base, const GiNaC::ex& expo);
std::string power_latex(const GiNaC::ex& base, const GiNaC::ex& expo);

/// num/den as written, without GiNaC's re-normalisation of the denominator
/// ((s + 3)/(s^2 + 3*s + 2), never 5/(5*s + 3) for 1/(s + 3/5)).
/// With `display`, written for people (to_display: the imaginary unit as j).
std::string fraction_text(const GiNaC::ex& num, const GiNaC::ex& den, bool display = false);
std::string fraction_latex(const GiNaC::ex& num, const GiNaC::ex& den);

/// LaTeX spelling of a symbol name: zeta -> \zeta, wn -> \omega_n, K1 -> K_{1}.
std::string latex_name(const std::string& name);

/// A double in the shortest form that reads back to the same value ("0.1", "1e-20").
std::string format_double(double x);
/// A double for reading with `digits` significant digits (printf %g: "140.296", "2.806e+10").
std::string format_significant(double x, int digits);
/// A double with at most `decimals` decimals, trailing zeros dropped ("144.7356", "90", "0").
std::string format_fixed(double x, int decimals);

} // namespace sdomain::core
