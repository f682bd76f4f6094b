#include "core/deadline.h"

#include <chrono>

namespace sdomain::core {

namespace {
using clock = std::chrono::steady_clock;
constexpr long long none = 0;
long long deadline_ns = none; // steady-clock nanoseconds; one engine per process

long long now_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now().time_since_epoch()).count();
}
} // namespace

time_limit_error::time_limit_error()
    : std::runtime_error("time limit exceeded (raise it with --timeout SECONDS, 0 for none)") {}

void check_deadline() {
    if (deadline_ns != none && now_ns() >= deadline_ns) throw time_limit_error();
}

bool deadline_armed() { return deadline_ns != none; }

deadline_scope::deadline_scope(double seconds) : saved_(deadline_ns) {
    if (seconds <= 0) return;
    long long end = now_ns() + static_cast<long long>(seconds * 1e9);
    if (deadline_ns == none || end < deadline_ns) deadline_ns = end;
}

deadline_scope::~deadline_scope() { deadline_ns = saved_; }

} // namespace sdomain::core
