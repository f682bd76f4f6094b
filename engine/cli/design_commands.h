// The sub-commands of `design` (one file each): zn, lead, lag, pid. The `design` command in
// cmd_design.cpp reads the first argument and hands the invocation over.
#pragma once

#include "cli/command.h"
#include "core/context.h"

#include <ginac/ginac.h>

#include <initializer_list>
#include <string>

namespace sdomain::cli {

/// `design zn G`: Ziegler–Nichols from the exact critical gain (cmd_design_zn.cpp).
int run_design_zn(invocation& inv);
/// `design lead G --zeta Z --wn W | --at S0 [--zero z]` (cmd_design_compensator.cpp).
int run_design_lead(invocation& inv);
/// `design lag G --ess-ramp E ...` (cmd_design_compensator.cpp).
int run_design_lag(invocation& inv);
/// `design pid G --kd D | --ki I`: the PID stabilising set (cmd_design_pid.cpp).
int run_design_pid(invocation& inv);

/// A spec's number from option `opt` (--mp, --ts, ...): a rational constant, decimals read
/// exactly; --mp also as "10%" (a fraction without %: 0.1, below 1). Shared with plot step.
GiNaC::numeric spec_number(const invocation& inv, const std::string& opt, core::context& ctx);

/// Refuse (input error) any option of `design` that `form` (e.g. "design zn") does not take.
void design_only(const invocation& inv, std::initializer_list<const char*> allowed,
                 const std::string& form);

} // namespace sdomain::cli
