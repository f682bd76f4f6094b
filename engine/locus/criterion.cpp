#include "locus/criterion.h"

#include "core/digits.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/numeric_roots.h"
#include "core/print.h"
#include "core/radicals.h"

#include <cmath>

namespace sdomain::locus {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

using core::digits_guard;

numeric eval_numeric(const core::qpoly& p, const numeric& x) {
    numeric v = 0;
    const auto& c = p.coeffs();
    for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * x + *it;
    return v;
}

} // namespace

point_test test_point(const ex& s0, const core::qpoly& A, const core::qpoly& B,
                      const std::vector<algebraic_point>& poles,
                      const std::vector<algebraic_point>& zeros, int sign) {
    point_test r;
    r.s0 = s0;
    digits_guard guard(50);
    ex f = GiNaC::evalf(s0);
    if (!is_a<numeric>(f)) throw input_error("--at: " + core::to_text(s0) + " is not a number");
    numeric sn = ex_to<numeric>(f);
    r.s0_value = core::to_complex(sn);

    for (int pass = 0; pass < 2; ++pass)
        for (const auto& p : pass == 0 ? zeros : poles) {
            angle_term t;
            t.from = p.value;
            t.is_zero = pass == 0;
            t.multiplicity = p.multiplicity;
            t.vector = r.s0_value - p.approx;
            t.angle = degrees_of(t.vector);
            r.terms.push_back(t);
            r.lengths.push_back(std::abs(t.vector));
        }

    auto classify = [&](int sgn) {
        r.kind = sgn > 0 ? point_kind::locus : point_kind::complementary;
        r.on_locus = sgn == sign;
    };
    quad q;
    r.exact = to_quad(s0, q);
    if (r.exact) {
        quad a = eval(A, q), b = eval(B, q);
        if (a.is_zero()) {
            r.at_pole = true;
        } else if (b.is_zero()) {
            r.at_zero = true;
        } else {
            r.angle = arg_degrees(b / a, &r.angle_value);
            quad K = -a / b;
            if (K.is_real()) {
                int sgn = K.sign();
                r.K = K.to_ex();
                r.K_value = K.approx().real();
                r.K_magnitude = sgn > 0 ? K.to_ex() : (-K).to_ex();
                classify(sgn);
            } else {
                r.kind = point_kind::off;
                r.K_magnitude = core::sqrt_simplified(K.norm());
            }
            r.K_magnitude_value = std::abs(K.approx());
        }
    } else {
        numeric a = eval_numeric(A, sn), b = eval_numeric(B, sn);
        numeric tiny = GiNaC::pow(numeric(10), numeric(-40));
        auto size = [&](const core::qpoly& p) { // sum |c_i| |s0|^i
            numeric as = GiNaC::abs(sn), pw = 1, sum = 0;
            for (const auto& c : p.coeffs()) {
                sum += GiNaC::abs(c) * pw;
                pw *= as;
            }
            return sum;
        };
        if (GiNaC::abs(a) <= tiny * size(A)) {
            r.at_pole = true;
        } else if (GiNaC::abs(b) <= tiny * size(B)) {
            r.at_zero = true;
        } else {
            numeric w = b / a, K = -a / b;
            r.angle_value = degrees_of(core::to_complex(w));
            r.angle = numeric(r.angle_value);
            r.K_magnitude_value = GiNaC::abs(K).to_double();
            r.K_magnitude = numeric(r.K_magnitude_value);
            if (GiNaC::abs(K.imag()) <= tiny * GiNaC::abs(K)) {
                r.K_value = K.real().to_double();
                r.K = numeric(r.K_value);
                classify(K.real().is_positive() ? 1 : -1);
            } else {
                r.kind = point_kind::off;
            }
        }
    }
    if (r.at_pole) {
        r.kind = point_kind::pole;
        r.on_locus = true;
        r.K = 0;
        r.K_magnitude = 0;
    }
    if (r.at_zero) r.on_locus = true; // the end of a branch (K -> oo)
    return r;
}

} // namespace sdomain::locus
