// The input signal of a time response: the course's test signals by name (unit step,
// impulse, ramp t, parabola t^2/2) or any expression in t, with its transform R(s).
#pragma once

#include "core/context.h"

#include <ginac/ginac.h>

#include <string>

namespace sdomain::response {

struct input_signal {
    std::string name;      ///< "step", "impulse", "ramp", "parabola" or "expression"
    std::string text;      ///< as given
    GiNaC::ex r_t;         ///< r(t) for t >= 0
    GiNaC::ex R_s;         ///< R(s)
    bool standard = false; ///< one of the four test signals
};

/// Read `text` (a signal name, or an expression in t where step, impulse, ramp and
/// parabola also stand for those signals: "3*step", "ramp + 2"). Throws input_error
/// (column within `text` + column_offset) for an expression that is not a function of t or
/// does not parse, unsupported_error when no transform rule covers it.
input_signal read_input(const std::string& text, core::context& ctx, int column_offset = 0);

} // namespace sdomain::response
