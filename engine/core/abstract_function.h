// Abstract functions for the Laplace theorems: f(t) is an unspecified function of time and
// F(s) its transform (the capital letter), so that L[f''] = s^2 F(s) - s f(0) - f'(0) can be
// stated for f itself, as the course does.
//
// The rule (README, `sdomain laplace --help`): a single lower-case letter called with one
// argument, f(t), f(t - T), f(2*t), is an abstract function of time; the same letter upper
// case, F, is its transform, a function of s. Neither letter may be used as a parameter in
// the same input. Not s and t, nor e, i, n, o, q (their capitals E, I, N, O, Q, and S, mean
// something else to SymPy), nor u: u(t) is the unit step as the course writes it. An abstract
// function is a GiNaC function abstract_fn(letter, n, x): the n-th derivative of the letter's
// function at x, so that GiNaC's diff and subs work on it.
//
// Printed forms (read back by sdomain's parser and, as written, by SymPy's sympify):
//   f(t), F(s + a), Derivative(F(s), s), Derivative(f(t), t, 2),
//   Subs(Derivative(f(t), t), t, 0)            -- f'(0), SymPy's own spelling
// and in LaTeX as the course writes them: f(t), F(s + a), \frac{dF(s)}{ds}, f''(t), f'(0).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::core {

class context;

/// The n-th derivative of the abstract function `letter` at x.
GiNaC::ex abstract_function(char letter, int order, const GiNaC::ex& x);

/// e is an abstract function; its letter and derivative order.
bool is_abstract_function(const GiNaC::ex& e, char* letter = nullptr, int* order = nullptr);

/// e contains an abstract function.
bool has_abstract_function(const GiNaC::ex& e);

/// The letters of the abstract functions in e, in the order of first occurrence (each once).
std::string abstract_letters(const GiNaC::ex& e);

/// The letter names an abstract function of time (a-z but e, i, n, o, q, s, t, u).
bool is_time_function_letter(const std::string& name);
/// The letter names a transform (A-Z but E, I, N, O, Q, S, T, U).
bool is_transform_letter(const std::string& name);

/// Parse hooks for abstract functions: f(x) and F(x) for the letters above,
/// Derivative(A(x), x[, n]) and Subs(E, x, v). Keeps the letters it has met, so that the
/// same letter as a parameter is refused (as a function, its capital too): call on_name
/// for every identifier. Throws input_error with the column.
class abstract_function_reader {
public:
    /// `time_only`: only lower-case letters (a time function); capitals are an error.
    explicit abstract_function_reader(bool time_only = false) : time_only_(time_only) {}
    bool on_function(const std::string& name, const std::vector<GiNaC::ex>& args, int column,
                     const context& ctx, GiNaC::ex& result);
    /// Refuses a parameter named like a function met before (f, or F beside f(t)).
    void on_name(const std::string& name, int column) const;

private:
    bool time_only_;
    std::string letters_; ///< every letter used as a function (both cases)
};

} // namespace sdomain::core
