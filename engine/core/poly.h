// A polynomial in s whose coefficients are expressions in the parameters: dense, highest
// power first, as in a Routh table (a0 s^n + a1 s^(n-1) + ... + an).
#pragma once

#include <ginac/ginac.h>

#include <vector>

namespace sdomain::core {

class poly {
public:
    poly() = default; ///< the zero polynomial
    /// Coefficients highest power first; leading zeros are dropped.
    explicit poly(std::vector<GiNaC::ex> high_first);
    /// From an expression that is a polynomial in x (throws input_error otherwise).
    static poly from_expr(const GiNaC::ex& e, const GiNaC::ex& x);

    int degree() const { return static_cast<int>(c_.size()) - 1; } ///< -1 for zero
    bool is_zero() const { return c_.empty(); }
    /// Highest power first.
    const std::vector<GiNaC::ex>& coeffs() const { return c_; }
    /// Coefficient of x^power (0 outside the range).
    GiNaC::ex coeff(int power) const;
    GiNaC::ex leading() const { return c_.empty() ? GiNaC::ex(0) : c_.front(); }
    GiNaC::ex trailing() const { return c_.empty() ? GiNaC::ex(0) : c_.back(); }
    /// True when every coefficient is a rational number.
    bool is_rational() const;
    /// True when some coefficient depends on a symbol.
    bool has_symbols() const;

    GiNaC::ex to_expr(const GiNaC::ex& x) const;
    GiNaC::ex eval(const GiNaC::ex& x) const; ///< Horner
    poly derivative() const;
    /// p(x + a) with coefficients expanded.
    poly shifted(const GiNaC::ex& a) const;
    /// Lowest power with a non-zero coefficient (multiplicity of the root 0).
    int zero_root_multiplicity() const;

    poly operator+(const poly& o) const;
    poly operator-(const poly& o) const;
    poly operator*(const poly& o) const;
    poly operator*(const GiNaC::ex& k) const;

private:
    std::vector<GiNaC::ex> c_;
};

} // namespace sdomain::core
