// Parsing helpers shared by the unit tests: an expression in s (rational, delays allowed)
// and one in any domain, with the engine's own parser.
#pragma once

#include "core/context.h"
#include "core/parser.h"

#include <ginac/ginac.h>

#include <string>

namespace test_support {

inline GiNaC::ex s_expr(const std::string& text, sdomain::core::context& ctx) {
    sdomain::core::parse_options o;
    o.where = sdomain::core::domain::s_domain;
    o.rational_in_s = true;
    o.allow_delay = true;
    return sdomain::core::parse(text, ctx, o).value;
}

inline GiNaC::ex constants_expr(const std::string& text, sdomain::core::context& ctx) {
    sdomain::core::parse_options o;
    o.where = sdomain::core::domain::constants;
    return sdomain::core::parse(text, ctx, o).value;
}

inline GiNaC::ex any_expr(const std::string& text, sdomain::core::context& ctx) {
    return sdomain::core::parse(text, ctx).value;
}

} // namespace test_support
