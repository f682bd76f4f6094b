#include "core/radicals.h"

#include "core/context.h"
#include "core/refusals.h"
#include "core/sign.h"

#include <cln/integer.h>

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// n = a^2 * c with c free of square factors below the trial bound (and not a square).
void split_square(const numeric& n, numeric& a, numeric& c) {
    a = 1;
    c = n;
    if (n.is_zero()) return;
    for (long p = 2; p <= 10000; p += (p == 2 ? 1 : 2)) {
        numeric pp = numeric(p) * numeric(p);
        if (pp > c) break;
        while (GiNaC::mod(c, pp).is_zero()) {
            c = c / pp;
            a = a * numeric(p);
        }
    }
    numeric r = GiNaC::isqrt(c);
    if (r * r == c) {
        a = a * r;
        c = 1;
    }
}

} // namespace

ex sqrt_simplified(const numeric& q) {
    if (!q.is_rational()) return GiNaC::sqrt(ex(q));
    if (q.is_zero()) return 0;
    bool neg = q.is_negative();
    numeric v = GiNaC::abs(q);
    // sqrt(p/q) = sqrt(p*q)/q
    numeric num = v.numer() * v.denom(), den = v.denom();
    numeric a, c;
    split_square(num, a, c);
    ex r = (a / den) * (c == 1 ? ex(1) : GiNaC::sqrt(ex(c)));
    return neg ? GiNaC::I * r : r;
}

ex sqrt_simplified(const ex& e, const context& ctx, bool up_to_sign) {
    if (GiNaC::is_a<numeric>(e)) return sqrt_simplified(GiNaC::ex_to<numeric>(e));
    ex nd = GiNaC::numer_denom(GiNaC::normal(e));
    ex num = nd.op(0), den = nd.op(1);
    // GiNaC factors over Q only: coefficients such as pi stay unfactored
    num = over_rationals_or([&] { return GiNaC::factor(num); }, [&] { return num; });
    den = over_rationals_or([&] { return GiNaC::factor(den); }, [&] { return den; });
    // sqrt(num/den) = sqrt(num*den)/den pulls everything into one radicand.
    ex rad = num * den;
    ex outside = 1 / den;
    if (!up_to_sign && sign_of(den, ctx) == sign::negative) outside = -outside;
    ex inside = 1;
    numeric coeff = 1;
    auto take = [&](const ex& f, long k) {
        if (GiNaC::is_a<numeric>(f)) {
            coeff *= GiNaC::pow(GiNaC::ex_to<numeric>(f), numeric(k));
            return;
        }
        long half = k / 2;
        if (half > 0) {
            sign sg = up_to_sign ? sign::positive : sign_of(f, ctx);
            if (sg == sign::positive || sg == sign::nonnegative) outside *= GiNaC::pow(f, half);
            else if (sg == sign::negative || sg == sign::nonpositive) outside *= GiNaC::pow(-f, half);
            else inside *= GiNaC::pow(f, 2 * half);
        }
        if (k % 2) inside *= f;
    };
    auto walk = [&](const ex& x) {
        if (GiNaC::is_a<GiNaC::power>(x) && GiNaC::is_a<numeric>(x.op(1)) &&
            GiNaC::ex_to<numeric>(x.op(1)).is_pos_integer())
            take(x.op(0), GiNaC::ex_to<numeric>(x.op(1)).to_long());
        else
            take(x, 1);
    };
    if (GiNaC::is_a<GiNaC::mul>(rad))
        for (const auto& f : rad) walk(f);
    else
        walk(rad);
    // The sign of what is left inside decides a factor I; the radicand is then made
    // positive (sqrt(1-zeta^2), not sqrt(-(zeta^2-1))).
    sign si = sign_of(coeff * inside, ctx);
    bool neg = si == sign::negative || si == sign::nonpositive;
    if (neg) outside *= GiNaC::I;
    bool flip = coeff.is_negative() != neg; // radicand |coeff| * inside * (-1)^flip
    coeff = GiNaC::abs(coeff);
    if (flip) inside = -inside;
    ex c = sqrt_simplified(coeff);
    ex rest = GiNaC::expand(inside);
    if (rest.is_equal(1)) return outside * c;
    return outside * c * GiNaC::sqrt(rest);
}

} // namespace sdomain::core
