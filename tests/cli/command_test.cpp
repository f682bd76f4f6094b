// cli::run in-process: what batch lines, the Python module and the fuzzers rely on.
#include "cli/command.h"
#include "core/deadline.h"
#include "core/limits.h"

#include <doctest/doctest.h>
#include <ginac/ginac.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

struct outcome {
    int status;
    std::string out, err;
};

outcome run(const std::vector<std::string>& argv) {
    std::ostringstream out, err;
    int status = sdomain::cli::run(argv, out, err);
    return {status, out.str(), err.str()};
}

bool same_limits(const sdomain::core::engine_limits& a, const sdomain::core::engine_limits& b) {
    return a.degree == b.degree && a.exponent == b.exponent && a.input_length == b.input_length &&
           a.nesting == b.nesting && a.number_bits == b.number_bits && a.parameters == b.parameters;
}

// Takes several seconds (mostly printing a large three-parameter Routh report).
const std::string slow_stability =
    "s^8 + 2*s^2 + (K4*s + K1)*(s^2+1^4 + 2*s^2 + (K2*s + K1)*(s^2+1))";

} // namespace

TEST_CASE("regression: a command leaves no process-wide state behind, also when it throws") {
    // issue 14, item 18: Digits was set and restored by hand, once inside a try whose catch
    // skipped the restore; batch lines and Python calls run many commands in one process.
    const long digits = GiNaC::Digits;
    const sdomain::core::engine_limits limits = sdomain::core::limits();
    const std::vector<std::vector<std::string>> commands = {
        {"tf", "(s+1"},                                          // bad input
        {"routh", "s^30+s+1", "--limit", "degree=10"},           // a limit raised and hit
        {"roots", "s^7+3*s+1", "--verify"},                      // raised precision
        {"ilaplace", "1/((s+1)*(s^3+s+1))", "--verify"},         // numeric poles, verified
        {"stability", "K/(s+1)", "--assume", "I>0"},             // a refused assumption
        {"stability", slow_stability, "--timeout", "0.05"},       // the deadline
        {"locus", "K/(s*(s+1)*(s+2))", "--verify", "--format", "json"},
    };
    for (const auto& argv : commands) {
        CAPTURE(argv[0]);
        CAPTURE(argv[1]);
        run(argv);
        CHECK(GiNaC::Digits == digits);
        CHECK(same_limits(sdomain::core::limits(), limits));
        CHECK_FALSE(sdomain::core::deadline_armed());
    }
    // JSON is still indented (batch workers switch to one-line JSON in their own process)
    outcome tf = run({"tf", "1/(s+1)", "--format", "json"});
    CHECK(tf.out.rfind("{\n  ", 0) == 0);
}

TEST_CASE("regression: --timeout in-process ends the command with status 3, not the process") {
    // issue 14, item 16: the SIGALRM handler called _exit(3) inside Python
    outcome r = run({"stability", slow_stability, "--timeout", "0.05"});
    CHECK(r.status == 3);
    CHECK(r.err.find("time limit exceeded") != std::string::npos);
    outcome after = run({"tf", "1/(s+1)", "--format", "json"});
    CHECK(after.status == 0);
}

TEST_CASE("deadline_scope: nested deadlines, the earlier one holds, each is restored") {
    using sdomain::core::deadline_scope;
    CHECK_FALSE(sdomain::core::deadline_armed());
    {
        deadline_scope outer(1000);
        CHECK(sdomain::core::deadline_armed());
        CHECK_NOTHROW(sdomain::core::check_deadline());
        {
            deadline_scope inner(1e-9); // already past
            CHECK_THROWS_AS(sdomain::core::check_deadline(), sdomain::core::time_limit_error);
        }
        CHECK_NOTHROW(sdomain::core::check_deadline());
        {
            deadline_scope none(0); // keeps the outer one
            CHECK(sdomain::core::deadline_armed());
        }
    }
    CHECK_FALSE(sdomain::core::deadline_armed());
    CHECK_NOTHROW(sdomain::core::check_deadline());
}
