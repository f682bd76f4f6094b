// The documented limits of the engine. Input beyond them is refused with exit status 3
// and a message naming the limit, instead of running for ever or exhausting memory.
#pragma once

#include <cstddef>

namespace sdomain::core {

/// Largest degree in s of any polynomial the engine works with.
constexpr int max_degree = 200;
/// Largest integer exponent the parser accepts (x^1000).
constexpr int max_exponent = 1000;
/// Exact numbers in the input (after powers are computed) have at most this many bits.
constexpr long max_number_bits = 1000000;
/// Longest input accepted (characters).
constexpr std::size_t max_input_length = 100000;
/// Deepest bracket nesting the parser accepts.
constexpr int max_nesting = 200;

} // namespace sdomain::core
