#include "core/derivation.h"

#include "core/print.h"

namespace sdomain::core {

math_line& math_line::frac(const GiNaC::ex& num, const GiNaC::ex& den) {
    return note(fraction_text(num, den), fraction_latex(num, den));
}

} // namespace sdomain::core
