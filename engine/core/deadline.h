// The command's time limit (--timeout) as a cooperative deadline: long loops call
// check_deadline(), which throws time_limit_error once the deadline has passed. The
// exception unwinds like any other engine error (exit status 3 in the CLI, an exception in
// Python), so an in-process caller keeps running. Only --timeout is wall-clock: budgets
// that change an answer are counted in operations or sizes, never in seconds.
#pragma once

#include <stdexcept>

namespace sdomain::core {

/// The time limit ran out: exit status 3 like a limit, but not an unsupported_error, so
/// that no fallback meant for "unsupported here" can swallow it.
class time_limit_error : public std::runtime_error {
public:
    time_limit_error();
};

/// Throws time_limit_error when the deadline in force has passed; cheap (one clock read).
void check_deadline();

/// True while a deadline is in force.
bool deadline_armed();

/// Sets a deadline `seconds` from now for the scope's lifetime (0 = none, which keeps an
/// outer deadline); the previous deadline is restored on exit, whatever the exit.
class deadline_scope {
public:
    explicit deadline_scope(double seconds);
    ~deadline_scope();
    deadline_scope(const deadline_scope&) = delete;
    deadline_scope& operator=(const deadline_scope&) = delete;

private:
    long long saved_;
};

} // namespace sdomain::core
