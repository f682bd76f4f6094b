// Solving the signal equations exactly, the way the course eliminates signals:
// break every loop at a few signals (the course's E, the actuating error), substitute the
// other signals' equations into theirs until only they and the inputs remain
// (E = R - H*Y = R - G*H*F = R - G*H*(D + U) = R - G*H*D - C*G*H*E), solve those few
// equations, and substitute back (Y = G*D + C*G*E = ...). The result is every signal as a
// linear combination of the inputs (superposition), each coefficient a transfer function
// with common factors cancelled.
//
// The loops are broken at a feedback vertex set chosen greedily (the signal on the most
// loops first, ties by equation order); the non-cut signals then form an acyclic system
// solved by substitution, and the cut system by Gauss-Jordan elimination with diagonal
// pivots (1 - loop gain), general pivoting as a fallback. A singular system (an algebraic
// loop with 1 - loop gain = 0) is an unsupported_error that names the loops.
#pragma once

#include "blocks/diagram.h"
#include "core/derivation.h"
#include "core/transfer_function.h"

#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::blocks {

/// One transfer function output/input, simplified: tf = num/den * delay_factor.
struct transfer {
    int output = 0, input = 0;
    GiNaC::ex tf, num, den;
    GiNaC::ex delay_factor = 1;
    /// Modes of the diagram this transfer function does not show (blocks.h: the factors of
    /// the characteristic polynomial missing from `den`).
    std::vector<core::hidden_mode> hidden_modes;
};

struct solution {
    std::vector<linear_form> of; ///< every signal in terms of the inputs (an input: itself)
    std::vector<int> cut;        ///< the signals the loops were broken at
    std::vector<transfer> tfs;   ///< every output, every input (outputs in order)
    /// det(I - A) of the signal equations x = A x + B u, up to its sign: the determinant of
    /// the cut signals' system (the other signals form an acyclic, unit-triangular part),
    /// Mason's Delta for a signal-flow graph. Not simplified.
    GiNaC::ex determinant = 1;
};

/// Solve; with `steps`, write the elimination into it.
solution solve(const diagram& d, const core::context& ctx, core::derivation* steps = nullptr);

/// A coefficient as a transfer function: normal form, numerator/denominator in s with the
/// denominator's constant term positive when that is a number (1 + G*H, not -1 - G*H).
/// `simplified`: coeff is already GiNaC::normal()ed.
transfer make_transfer(const GiNaC::ex& coeff, const core::context& ctx, bool simplified = false);

/// A polynomial collected in powers of s, as tf prints it: J*s^2 + s*(F + K*Kh) + K, never
/// J*s^2 + F*s + K*Kh*s + K (expanded when it is not a polynomial in s).
GiNaC::ex collected_in_s(const GiNaC::ex& p, const GiNaC::ex& s);

/// Throws the unsupported_error for a singular system, naming the loops through
/// `signals` (their strongly connected parts).
[[noreturn]] void throw_singular(const diagram& d, const std::vector<int>& signals);

} // namespace sdomain::blocks
