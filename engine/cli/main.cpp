// sdomain: the command-line front end. All the work happens in cli::run.
#include "cli/command.h"

#include <cstdlib>
#include <iostream>

#include <sys/resource.h>

#if defined(__SANITIZE_ADDRESS__)
#define SDOMAIN_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SDOMAIN_ASAN 1
#endif
#endif

namespace {
// Memory stays bounded on hostile input: the address space is capped (SDOMAIN_MEMORY_MB,
// default 8192; 0 = no cap), so a runaway expression ends in "out of memory" (exit 3)
// instead of taking the machine. Not under AddressSanitizer, which reserves far more.
void limit_memory() {
#ifndef SDOMAIN_ASAN
    long mb = 8192;
    if (const char* env = std::getenv("SDOMAIN_MEMORY_MB")) mb = std::strtol(env, nullptr, 10);
    if (mb <= 0) return;
    struct rlimit rl;
    rl.rlim_cur = rl.rlim_max = static_cast<rlim_t>(mb) * 1024 * 1024;
    ::setrlimit(RLIMIT_AS, &rl);
#endif
}
} // namespace

int main(int argc, char** argv) {
    std::ios::sync_with_stdio(false);
    limit_memory();
    sdomain::cli::enable_hard_time_limit();
    std::vector<std::string> args(argv + 1, argv + argc);
    int status = sdomain::cli::run(args, std::cout, std::cerr);
    std::cout.flush();
    return status;
}
