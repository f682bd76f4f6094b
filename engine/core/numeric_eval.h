// Expressions in one real variable compiled to a small tree evaluated in double precision,
// for self-checks that need many samples (numeric Laplace integrals): one GiNaC evalf per
// constant sub-expression at compile time, none per sample.
#pragma once

#include <ginac/ginac.h>

#include <memory>
#include <optional>
#include <vector>

namespace sdomain::core {

class compiled_function {
public:
    double operator()(double x) const;

    struct node;

private:
    std::shared_ptr<const std::vector<node>> nodes_;
    friend std::optional<compiled_function> compile_function(const GiNaC::ex&, const GiNaC::ex&);
};

/// e as a function of var: sums, products, powers, exp, log, sin, cos, tan, sinh, cosh,
/// tanh, abs and step (Heaviside, 1/2 at 0); every other symbol must be absent. Nothing
/// when e holds anything else (e.g. DiracDelta) or a constant is not real.
std::optional<compiled_function> compile_function(const GiNaC::ex& e, const GiNaC::ex& var);

} // namespace sdomain::core
