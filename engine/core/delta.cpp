#include "core/delta.h"

#include "core/expr_util.h"

namespace GiNaC {

static ex dirac_delta_eval(const ex& x, const ex& n) {
    // Zero away from the origin; kept symbolic otherwise.
    if (is_exactly_a<numeric>(x) && !ex_to<numeric>(x).is_zero()) return 0;
    return DiracDelta(x, n).hold();
}

static ex dirac_delta_deriv(const ex& x, const ex& n, unsigned param) {
    if (param == 0) return DiracDelta(x, n + 1);
    return 0; // the order is an index, not a variable
}

static void dirac_delta_print_latex(const ex& x, const ex& n, const print_context& c) {
    c.s << "\\delta";
    if (!n.is_zero()) {
        if (n.is_equal(1)) c.s << "'";
        else if (n.is_equal(2)) c.s << "''";
        else c.s << "^{(" << n << ")}";
    }
    c.s << "(";
    x.print(c);
    c.s << ")";
}

REGISTER_FUNCTION(DiracDelta, eval_func(dirac_delta_eval)
                                  .derivative_func(dirac_delta_deriv)
                                  .print_func<print_latex>(dirac_delta_print_latex))

} // namespace GiNaC

namespace sdomain::core {

GiNaC::ex dirac_delta(const GiNaC::ex& x, int n) { return GiNaC::DiracDelta(x, n); }

bool is_dirac_delta(const GiNaC::ex& e, int* order) {
    if (!is_function(e, "DiracDelta")) return false;
    if (order) *order = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int();
    return true;
}

bool is_heaviside(const GiNaC::ex& e) { return is_function(e, "step"); }

} // namespace sdomain::core
