#include "core/zero_test.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace sdomain::core {

namespace {

using u64 = std::uint64_t;
using u128 = unsigned __int128;

constexpr u64 prime = (u64{1} << 61) - 1; // Mersenne prime 2^61 - 1

u64 mul_mod(u64 a, u64 b) {
    u128 p = static_cast<u128>(a) * b;
    u64 lo = static_cast<u64>(p & prime), hi = static_cast<u64>(p >> 61);
    u64 r = lo + hi;
    return r >= prime ? r - prime : r;
}

u64 pow_mod(u64 a, u64 n) {
    u64 r = 1;
    while (n) {
        if (n & 1) r = mul_mod(r, a);
        a = mul_mod(a, a);
        n >>= 1;
    }
    return r;
}

u64 inverse(u64 a) {
    return pow_mod(a, prime - 2);
} // a != 0

// An integer's residue, from its decimal digits (CLN integers of any size).
u64 residue(const GiNaC::numeric& n) {
    GiNaC::numeric m = GiNaC::mod(n, GiNaC::numeric(static_cast<long>(prime)));
    return static_cast<u64>(m.to_long());
}

struct evaluator {
    u64 seed;

    // The value at this point, or nothing when a denominator vanishes or a node is not
    // a rational operation on symbols and rational numbers.
    std::optional<u64> eval(const GiNaC::ex& e) const {
        using namespace GiNaC;
        if (is_a<numeric>(e)) {
            const numeric& n = ex_to<numeric>(e);
            if (!n.is_rational()) return std::nullopt;
            u64 num = residue(n.numer()), den = residue(n.denom());
            if (den == 0) return std::nullopt;
            return mul_mod(num, inverse(den));
        }
        if (is_a<symbol>(e)) {
            u64 h = std::hash<std::string>{}(ex_to<symbol>(e).get_name()) ^ seed;
            h ^= h >> 33;
            h *= 0xff51afd7ed558ccdULL;
            h ^= h >> 33;
            return h % prime;
        }
        if (is_a<add>(e) || is_a<mul>(e)) {
            bool sum = is_a<add>(e);
            u64 acc = sum ? 0 : 1;
            for (size_t i = 0; i < e.nops(); ++i) {
                auto v = eval(e.op(i));
                if (!v) return std::nullopt;
                acc = sum ? (acc + *v) % prime : mul_mod(acc, *v);
            }
            return acc;
        }
        if (is_a<power>(e)) {
            const ex& x = e.op(1);
            if (!is_a<numeric>(x) || !ex_to<numeric>(x).is_integer()) return std::nullopt;
            auto b = eval(e.op(0));
            if (!b) return std::nullopt;
            numeric n = ex_to<numeric>(x);
            bool negative = n.is_negative();
            numeric k = GiNaC::abs(n);
            if (!k.is_pos_integer() && !k.is_zero()) return std::nullopt;
            if (k > numeric(1000000000)) return std::nullopt;
            u64 r = pow_mod(*b, static_cast<u64>(k.to_long()));
            if (negative) {
                if (r == 0) return std::nullopt;
                r = inverse(r);
            }
            return r;
        }
        return std::nullopt;
    }
};

} // namespace

bool provably_nonzero(const GiNaC::ex& e) {
    for (u64 seed : {0x9e3779b97f4a7c15ULL, 0x2545f4914f6cdd1dULL}) {
        auto v = evaluator{seed}.eval(e);
        if (v && *v != 0) return true;
    }
    return false;
}

} // namespace sdomain::core
