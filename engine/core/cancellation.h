// Pole-zero cancellations met while a transfer function is built from parts (a product, a
// quotient, feedback(G, H), parallel(...)): a common factor in s of a numerator and a
// denominator that the normal form removes. The mode it stands for stays in the system:
// the interconnection's characteristic polynomial keeps the factor, so a cancelled factor
// with a root in Re s >= 0 makes the loop internally unstable whatever the reduced transfer
// function says (Ogata, Modern Control Engineering, the remark on pole-zero cancellation;
// Doyle-Francis-Tannenbaum, Feedback Control Theory, §3.2 internal stability).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::core {

/// One irreducible factor (over Q(parameters)) in s that cancelled.
struct cancellation {
    GiNaC::ex factor; ///< in s, primitive, positive leading coefficient where numeric
    int multiplicity = 1;
    std::string where; ///< "between K*(s - 1) and (s - 1)*(s + 2)", "in feedback(G, H)"
    int column = 0;    ///< where in the input the operation was written (0: unknown)
};

/// What forming a*b (divide: a/b) cancels: gcd(num a, den b) and gcd(den a, num b), for
/// a/b gcd(num a, num b) and gcd(den a, den b); only factors that contain s.
std::vector<cancellation> cancelled_in_product(const GiNaC::ex& a, const GiNaC::ex& b, bool divide,
                                               const GiNaC::ex& s, int column);

/// What closing the loop feedback(G, H, sign) cancels: gcd(N_G D_H, D_G D_H - sign N_G N_H).
std::vector<cancellation> cancelled_in_feedback(const GiNaC::ex& g, const GiNaC::ex& h, int sign,
                                                const GiNaC::ex& s, int column);

/// What parallel(G1, ..., Gk) cancels: prod D_i over the denominator of the sum (the modes
/// of the parts that the sum no longer shows).
std::vector<cancellation> cancelled_in_sum(const std::vector<GiNaC::ex>& terms, const GiNaC::ex& s,
                                           int column);

/// The product of the cancelled factors (with multiplicity), 1 when there is none.
GiNaC::ex cancelled_product(const std::vector<cancellation>& cs);

} // namespace sdomain::core
