// GiNaC::Digits (the precision of evalf) is process-wide state: every change goes through
// this guard, which raises it for a scope and restores it on every exit, exceptions
// included, so no command leaks its precision into the next (batch lines, Python calls).
#pragma once

#include <ginac/numeric.h>

#include <algorithm>

namespace sdomain::core {

class digits_guard {
public:
    /// At least `digits` decimal digits inside the scope (never lowers an outer setting).
    explicit digits_guard(long digits) : saved_(GiNaC::Digits) {
        GiNaC::Digits = std::max<long>(digits, saved_);
    }
    ~digits_guard() { GiNaC::Digits = saved_; }
    digits_guard(const digits_guard&) = delete;
    digits_guard& operator=(const digits_guard&) = delete;

private:
    long saved_;
};

} // namespace sdomain::core
