// The input of a root locus: an open loop G(s) that depends linearly on a gain K, brought
// to the characteristic equation A(s) + K*B(s) = 0 (A monic, A and B coprime over Q).
#pragma once

#include "core/qpoly.h"

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace sdomain::core {
class context;
}

namespace sdomain::locus {

struct loop_form {
    GiNaC::ex input; ///< G as parsed
    GiNaC::ex gain;  ///< the gain symbol K (a real parameter of the context)
    std::string gain_name;
    bool gain_in_input = true; ///< K occurs in G (else it multiplies the whole loop)
    /// G = K*B/A with A, B free of K; false when 1 + G = 0 only becomes A + K*B = 0
    /// after clearing denominators (e.g. K/(s*(s + K)) gives s^2 + K*(s + 1)).
    bool standard_form = true;
    core::qpoly A, B; ///< A monic; the closed-loop poles are the roots of A + K*B
    /// A common factor of the two sides (roots that are closed-loop poles for every K),
    /// divided out; 1 when there is none.
    core::qpoly fixed;
    std::vector<std::string> notes;

    /// The equivalent open loop K*B(s)/A(s) as an expression.
    GiNaC::ex loop_expr(const GiNaC::ex& s) const;
    /// A(s) + K*B(s).
    GiNaC::ex characteristic(const GiNaC::ex& s) const;
};

/// Largest order (degree of A + K*B) accepted.
constexpr int max_locus_order = 40;

/// Bring G to A + K*B = 0. `gain_name` names K. Throws input_error when G is not rational
/// in s, has parameters other than K, or makes no locus (zero loop, K cancels);
/// unsupported_error when K enters non-linearly, for a dead time, an improper loop
/// (more zeros than poles), irrational coefficients or an order above max_locus_order.
loop_form make_loop(const GiNaC::ex& g, core::context& ctx, const std::string& gain_name);

} // namespace sdomain::locus
