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

bool nonnegative_sign(sign sg) { return sg == sign::positive || sg == sign::nonnegative || sg == sign::zero; }
bool nonpositive_sign(sign sg) { return sg == sign::negative || sg == sign::nonpositive; }

// The sign of x as far as GiNaC's flags or the assumptions of ctx tell it.
sign known_sign(const ex& x, const context* ctx) {
    if (x.info(GiNaC::info_flags::nonnegative)) return sign::nonnegative;
    if ((-x).info(GiNaC::info_flags::nonnegative)) return sign::nonpositive;
    return ctx ? sign_of(x, *ctx) : sign::unknown;
}

// |x| for a real x whose sign is sg: x, -x, or abs(x) with the numeric factor outside.
std::optional<ex> abs_with_sign(const ex& x, sign sg) {
    if (nonnegative_sign(sg)) return x;
    if (nonpositive_sign(sg)) return -x;
    if (!x.info(GiNaC::info_flags::real)) return std::nullopt;
    if (GiNaC::is_a<GiNaC::mul>(x) && GiNaC::is_a<numeric>(x.op(x.nops() - 1))) {
        const numeric& c = GiNaC::ex_to<numeric>(x.op(x.nops() - 1)); // GiNaC keeps it last
        return GiNaC::abs(c) * GiNaC::abs(x / c);
    }
    return GiNaC::abs(x);
}

// f^q with f's even power (or a power of a non-negative f) out of the root, if it applies.
std::optional<ex> power_out_of_root(const ex& f, const numeric& q, const context* ctx) {
    if (!GiNaC::is_a<GiNaC::power>(f) || !GiNaC::is_a<numeric>(f.op(1))) return std::nullopt;
    const ex& x = f.op(0);
    const numeric& m = GiNaC::ex_to<numeric>(f.op(1));
    if (!m.is_real()) return std::nullopt;
    sign sg = known_sign(x, ctx);
    if (nonnegative_sign(sg)) return GiNaC::pow(x, m * q); // (x^m)^q = x^(m q) for x >= 0
    if (!m.is_even()) return std::nullopt;
    if (auto a = abs_with_sign(x, sg)) return GiNaC::pow(*a, m * q); // x^m = |x|^m
    return std::nullopt;
}

} // namespace

std::optional<ex> real_abs(const ex& x, const context* ctx) {
    if (!x.info(GiNaC::info_flags::real)) return std::nullopt;
    return abs_with_sign(x, known_sign(x, ctx));
}

ex even_root_simplified(const ex& pw, const context* ctx) {
    if (!GiNaC::is_a<GiNaC::power>(pw) || !GiNaC::is_a<numeric>(pw.op(1))) return pw;
    const numeric& q = GiNaC::ex_to<numeric>(pw.op(1));
    if (!q.is_rational() || q.is_integer()) return pw;
    const ex& base = pw.op(0);
    if (!GiNaC::is_a<GiNaC::mul>(base)) return power_out_of_root(base, q, ctx).value_or(pw);
    // (A*B)^q = A^q * B^q for A >= 0: each even power comes out on its own
    ex outside = 1, inside = 1;
    bool any = false;
    for (const auto& f : base) {
        if (auto o = power_out_of_root(f, q, ctx)) {
            outside *= *o;
            any = true;
        } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(1)) &&
                   GiNaC::ex_to<numeric>(f.op(1)).is_negative()) {
            // GiNaC would turn the rest (x^(-1))^q into x^(-q), which is another number for
            // a negative x (arg(1/x) = pi, not -pi): leave such a root whole
            return pw;
        } else {
            inside *= f;
        }
    }
    return any ? outside * GiNaC::pow(inside, q) : pw;
}

ex even_roots_simplified(const ex& e, const context* ctx) {
    struct bottom_up : GiNaC::map_function {
        const context* ctx;
        explicit bottom_up(const context* c) : ctx(c) {}
        ex operator()(const ex& x) override { return even_root_simplified(x.map(*this), ctx); }
    } f(ctx);
    return f(e);
}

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
            // sqrt(f^2) = |f|: f or -f when the sign is known, abs(f) for a real f
            sign sg = up_to_sign ? sign::positive : sign_of(f, ctx);
            if (auto a = abs_with_sign(f, sg)) outside *= GiNaC::pow(*a, half);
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
