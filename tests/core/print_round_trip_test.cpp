// Property test for the printers (issue 14, item 1: b^2^(3/2) was printed for (b^2)^(3/2)).
//
// Seeded random expression trees -- powers of powers, rational and symbolic exponents,
// negative and fractional bases, products, quotients, functions -- are printed with the text
// printer and read back by sdomain's own parser; the reading must have the value of the
// original at random points. Their LaTeX must never hold a double superscript. With
// SDOMAIN_PRINT_CORPUS=FILE set, every printed tree is written to FILE with its point and
// value, for tests/core/print_round_trip_sympy.py, which reads the same texts with SymPy's
// sympify.
//
// Branch cuts: a non-integer power is only ever put on a base that is real at the sample
// points (the symbols a, b, c, t are real; only s is complex), so every base lies exactly on
// the real axis or off the cut, and GiNaC, SymPy and the parser all take the principal
// branch there (arg = pi for a negative base).
#include "core/context.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"

#include <cln/exception.h>
#include <cln/float.h>
#include <doctest/doctest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

using GiNaC::ex;
using GiNaC::numeric;
using sdomain::core::context;

namespace {

// What is known of a subtree's value at every sample point.
enum class kind { nonnegative, real, complex };

kind join(kind x, kind y) {
    if (x == kind::complex || y == kind::complex) return kind::complex;
    if (x == kind::real || y == kind::real) return kind::real;
    return kind::nonnegative;
}

struct tree {
    ex e;
    kind k;
};

class tree_generator {
public:
    tree_generator(context& ctx, unsigned seed)
        : rng_(seed), a_(ctx.parameter("a")), b_(ctx.parameter("b")), c_(ctx.parameter("c")),
          s_(ctx.s()), t_(ctx.t()) {}

    tree make(int depth) {
        if (depth == 0 || (depth < 4 && pick(0, 5) == 0))
            return leaf(); // the whole tree is never a leaf
        switch (pick(0, 13)) {
        case 0:
        case 1: {
            tree x = make(depth - 1), y = make(depth - 1);
            bool minus = pick(0, 1) == 1;
            return {minus ? x.e - y.e : x.e + y.e,
                    minus ? join(join(x.k, y.k), kind::real) : join(x.k, y.k)};
        }
        case 2: {
            tree x = make(depth - 1), y = make(depth - 1);
            return {x.e * y.e, join(x.k, y.k)};
        }
        case 3: {
            tree x = make(depth - 1), y = make(depth - 1);
            if (y.e.is_zero()) return x;
            return {x.e / y.e, join(x.k, y.k)};
        }
        case 4: {
            tree x = make(depth - 1);
            return {-x.e, join(x.k, kind::real)};
        }
        case 5: { // integer power
            tree x = make(depth - 1);
            int n = pick(-3, 4);
            if (n == 0 || n == 1) n = 2;
            if (x.e.is_zero() && n < 0) n = 2;
            kind k = x.k == kind::complex ? kind::complex : n % 2 == 0 ? kind::nonnegative : x.k;
            return {GiNaC::pow(x.e, n), k};
        }
        case 6:
        case 7: // rational power of a real base
            return rational_power(make(depth - 1));
        case 8: { // a power of a power: (x^m)^(p/q)
            tree x = make(depth > 1 ? depth - 2 : 0);
            static const int ms[] = {2, 3, 4, -2, 6};
            int m = ms[pick(0, 4)];
            if (x.e.is_zero()) x = leaf();
            tree inner{GiNaC::pow(x.e, m), x.k == kind::complex ? kind::complex
                                           : m % 2 == 0         ? kind::nonnegative
                                                                : x.k};
            return rational_power(inner);
        }
        case 9: { // a negative or fractional number as the base
            static const int nums[][2] = {{-2, 1}, {-8, 1}, {-1, 2}, {-3, 4},
                                          {1, 2},  {2, 3},  {-5, 3}, {9, 4}};
            const int* q = nums[pick(0, 7)];
            tree base{ex(numeric(q[0], q[1])), q[0] > 0 ? kind::nonnegative : kind::real};
            if (pick(0, 1) == 0) return rational_power(base);
            tree y = make(depth - 1); // (1/2)^t, (-2)^(...) only with integer exponents
            if (base.k == kind::nonnegative && y.k != kind::complex)
                return {GiNaC::pow(base.e, y.e), kind::nonnegative};
            return {GiNaC::pow(base.e, pick(2, 3)), kind::real};
        }
        case 10: { // a symbolic exponent on a non-negative base: (b^2)^a, (1/2)^t
            tree x = make(depth - 1), y = make(depth - 1);
            if (x.k != kind::nonnegative || y.k == kind::complex || x.e.is_zero())
                return {GiNaC::pow(x.e, 2),
                        x.k == kind::complex ? kind::complex : kind::nonnegative};
            return {GiNaC::pow(x.e, y.e), kind::nonnegative};
        }
        default:
            return function(make(depth - 1));
        }
    }

private:
    std::mt19937 rng_;
    ex a_, b_, c_, s_, t_;

    int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

    tree leaf() {
        switch (pick(0, 11)) {
        case 0:
        case 1:
            return {a_, kind::real};
        case 2:
        case 3:
            return {b_, kind::real};
        case 4:
            return {c_, kind::real};
        case 5:
            return {t_, kind::real};
        case 6:
            return {s_, kind::complex};
        case 7:
            return {pick(1, 5), kind::nonnegative};
        case 8:
            return {-pick(1, 4), kind::real};
        case 9: {
            numeric q(pick(-7, 7) | 1, pick(2, 5));
            return {q, q.is_negative() ? kind::real : kind::nonnegative};
        }
        case 10:
            return {GiNaC::Pi, kind::nonnegative};
        default:
            return {GiNaC::I * pick(1, 3), kind::complex};
        }
    }

    tree rational_power(const tree& x) {
        if (x.k == kind::complex || x.e.is_zero()) return {GiNaC::pow(x.e, 2), x.k};
        int q = pick(2, 5), p = pick(-7, 7);
        if (p == 0 || p % q == 0) p = 1;
        return {GiNaC::pow(x.e, numeric(p, q)),
                x.k == kind::nonnegative ? kind::nonnegative : kind::complex};
    }

    tree function(const tree& x) {
        bool real = x.k != kind::complex;
        switch (pick(0, 10)) {
        case 0:
            return {GiNaC::sin(x.e), x.k == kind::complex ? kind::complex : kind::real};
        case 1:
            return {GiNaC::cos(x.e), x.k == kind::complex ? kind::complex : kind::real};
        case 2:
            return {GiNaC::exp(x.e), real ? kind::nonnegative : kind::complex};
        case 3:
            return {GiNaC::sinh(x.e), real ? kind::real : kind::complex};
        case 4:
            return {GiNaC::cosh(x.e), real ? kind::nonnegative : kind::complex};
        case 5: // (abs of a complex value becomes conjugate(...) and atan2(...) in GiNaC)
            if (real) return {GiNaC::abs(x.e), kind::nonnegative};
            return {GiNaC::sinh(x.e), kind::complex};
        case 6: // sqrt and log have a cut: real arguments only
            if (real)
                return {GiNaC::sqrt(x.e),
                        x.k == kind::nonnegative ? kind::nonnegative : kind::complex};
            return {GiNaC::exp(x.e), kind::complex};
        case 7:
            if (real && !x.e.is_zero())
                return {GiNaC::log(x.e), x.k == kind::nonnegative ? kind::real : kind::complex};
            return {GiNaC::cos(x.e), x.k};
        case 8:
            if (real) return {GiNaC::atan(x.e), kind::real};
            return {GiNaC::sin(x.e), kind::complex};
        case 9:
            if (real) return {GiNaC::step(x.e), kind::nonnegative};
            return {GiNaC::cosh(x.e), kind::complex};
        default:
            return {GiNaC::pow(x.e, 2), x.k == kind::complex ? kind::complex : kind::nonnegative};
        }
    }
};

// Sample values n/8 (exact in binary floating point): real symbols in +-[3/8, 17/8], s off
// the real axis. `shown` lists them as decimals (name=value;...;s=re,im).
GiNaC::exmap sample(std::mt19937& rng, const context& ctx, std::string& shown) {
    auto r = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    auto eighths = [&](int lo, int hi, bool either_sign) {
        return numeric(r(lo, hi) * (either_sign && r(0, 1) ? -1 : 1), 8);
    };
    auto dec = [](const numeric& v) { return sdomain::core::format_double(v.to_double()); };
    GiNaC::exmap m;
    std::ostringstream os;
    for (const auto& p : ctx.parameters()) {
        numeric v = eighths(3, 17, true);
        m[p] = v;
        os << p << "=" << dec(v) << ";";
    }
    numeric tv = eighths(3, 17, true), re = eighths(-9, 9, false), im = eighths(3, 17, true);
    m[ctx.t()] = tv;
    m[ctx.s()] = re + GiNaC::I * im;
    os << "t=" << dec(tv) << ";s=" << dec(re) << "," << dec(im);
    shown = os.str();
    return m;
}

// Digits for one evaluation (GiNaC's precision is process-wide state: restored after).
struct digits_scope {
    long saved = GiNaC::Digits;
    explicit digits_scope(long d) { GiNaC::Digits = d; }
    ~digits_scope() { GiNaC::Digits = saved; }
};

// e at a point in floats of `digits` digits (exact powers of the rational sample values can
// be huge); nothing where it is not defined (a pole) or not a modest number.
std::optional<std::complex<double>> evaluate(const ex& e, const GiNaC::exmap& at, long digits) {
    digits_scope d(digits);
    GiNaC::exmap floats;
    for (const auto& [x, v] : at) floats[x] = GiNaC::evalf(v);
    ex v;
    try {
        v = GiNaC::evalf(e.subs(floats));
    } catch (const GiNaC::pole_error&) {
        return std::nullopt;
    } catch (const std::overflow_error&) { // GiNaC's division by zero
        return std::nullopt;
    } catch (const cln::floating_point_exception&) { // over- or underflow: not a modest number
        return std::nullopt;
    } catch (const cln::division_by_0_exception&) {
        return std::nullopt;
    }
    if (!GiNaC::is_a<numeric>(v)) return std::nullopt;
    const numeric& n = GiNaC::ex_to<numeric>(v);
    if (GiNaC::abs(n) > 1000000) return std::nullopt;
    return std::complex<double>(n.real().to_double(), n.imag().to_double());
}

bool close(std::complex<double> x, std::complex<double> y, double tol = 1e-9) {
    return std::abs(x - y) <= tol * std::max(1.0, std::abs(x));
}

// Every function and power inside e is a modest number at the point: cosh(cosh(b^10)) is
// beyond any float format (CLN answers 1 for it).
bool modest_inside(const ex& e, const GiNaC::exmap& at) {
    for (size_t i = 0; i < e.nops(); ++i)
        if (!modest_inside(e.op(i), at)) return false;
    if (!GiNaC::is_a<GiNaC::function>(e) && !GiNaC::is_a<GiNaC::power>(e)) return true;
    auto v = evaluate(e, at, 17);
    return v && std::abs(*v) < 1e12;
}

// The value of the tree at a point where it is well conditioned: at 17 and at 40 digits the
// same to 1e-12 (cos(9^(pi^2)) or sinh(sin(28*I)) lose the digits SymPy keeps).
std::optional<std::complex<double>> value_at(const ex& e, const GiNaC::exmap& at) {
    if (!modest_inside(e, at)) return std::nullopt;
    auto lo = evaluate(e, at, 17), hi = evaluate(e, at, 40);
    if (!lo || !hi || !close(*hi, *lo, 1e-12)) return std::nullopt;
    return hi;
}

// A superscript group ^{...} directly followed by another ^: the double superscript that
// LaTeX refuses (b^{2}^{\frac{3}{2}}).
bool has_double_superscript(const std::string& tex) {
    for (size_t i = 0; i + 1 < tex.size(); ++i) {
        if (tex[i] != '^') continue;
        size_t j = i + 1;
        if (tex[j] == '{') {
            int depth = 0;
            for (; j < tex.size(); ++j) {
                if (tex[j] == '{')
                    ++depth;
                else if (tex[j] == '}' && --depth == 0)
                    break;
            }
        }
        if (j + 1 < tex.size() && tex[j + 1] == '^') return true;
    }
    return false;
}

} // namespace

TEST_CASE("core: printed random trees read back as the same function (nested powers, issue 14)") {
    const int wanted = 5000;
    std::mt19937 point_rng(20240614);
    const char* corpus_path = std::getenv("SDOMAIN_PRINT_CORPUS");
    std::ofstream corpus;
    if (corpus_path) corpus.open(corpus_path);
    int checked = 0, tries = 0, failures = 0, latex_failures = 0, over_limit = 0;
    for (unsigned seed = 1; checked < wanted && tries < 3 * wanted; ++seed, ++tries) {
        context ctx;
        tree_generator gen(ctx, seed);
        ex e = gen.make(4).e;
        std::string text = sdomain::core::to_text(e);
        std::string tex = sdomain::core::to_latex(e);
        if (has_double_superscript(tex)) {
            if (++latex_failures <= 10)
                FAIL_CHECK("double superscript in " << tex << " (text " << text << ")");
        }
        ex back;
        try {
            back = sdomain::core::parse(text, ctx).value;
        } catch (const sdomain::input_error& err) {
            if (++failures <= 10)
                FAIL_CHECK("the parser cannot read " << text << ": " << std::string(err.what()));
            continue;
        } catch (const sdomain::unsupported_error& err) {
            // over an input limit (an exponent denominator over 1000 after GiNaC merged
            // nested roots): refused with exit 3 by design, not a misreading
            MESSAGE("over a limit: " << text << ": " << std::string(err.what()));
            ++over_limit;
            continue;
        }
        bool counted = false;
        for (int k = 0; k < 3; ++k) {
            std::string shown;
            GiNaC::exmap at = sample(point_rng, ctx, shown);
            auto want = value_at(e, at);
            if (!want) continue;
            auto got = evaluate(back, at, 40);
            if (!(got && close(*want, *got)) && ++failures <= 10)
                FAIL_CHECK(text << " reads back as " << back << ", not " << e << " (at " << shown
                                << ": " << got.value_or(NAN) << " vs " << *want << ")");
            if (!counted && corpus)
                corpus << text << "\t" << shown << "\t"
                       << sdomain::core::format_double(want->real()) << "\t"
                       << sdomain::core::format_double(want->imag()) << "\n";
            counted = true;
        }
        if (counted) ++checked;
    }
    INFO(failures << " wrong readings, " << latex_failures << " double superscripts");
    CHECK(failures == 0);
    CHECK(latex_failures == 0);
    CHECK(over_limit < wanted / 100);
    CHECK(checked == wanted);
}
