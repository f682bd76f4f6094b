#include "core/errors.h"
#include "laplace/forward.h"
#include "laplace/rule_match.h"
#include "laplace/rules.h"
#include "laplace_test_util.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

using namespace sdomain;
using GiNaC::ex;

namespace {

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool has_rule(const laplace::rule_set& rs, const std::string& name) {
    return std::any_of(rs.records.begin(), rs.records.end(),
                       [&](const laplace::rule_record& r) { return r.name == name; });
}

bool used(const laplace::forward_result& r, const std::string& name) {
    return std::find(r.rules_used.begin(), r.rules_used.end(), name) != r.rules_used.end();
}

} // namespace

TEST_CASE("laplace: the embedded rules are rules/laplace.txt and hold every pair and property") {
    std::string file = read_file(std::string(SDOMAIN_SOURCE_DIR) + "/rules/laplace.txt");
    REQUIRE(!file.empty());
    CHECK(std::string(laplace::builtin_rules_text()) == file);
    const auto& rs = laplace::builtin_rules();
    for (const char* name : {"unit impulse",
                             "derivative of the impulse",
                             "unit step",
                             "delayed step",
                             "power of t",
                             "exponential",
                             "power of t times exponential",
                             "sine",
                             "cosine",
                             "hyperbolic sine",
                             "hyperbolic cosine",
                             "damped sine",
                             "damped cosine",
                             "rectangular pulse",
                             "linearity",
                             "frequency shift",
                             "time delay",
                             "multiplication by a power of t",
                             "derivative",
                             "integral",
                             "time scaling"})
        CHECK_MESSAGE(has_rule(rs, name), name);
    for (const char* name :
         {"power reduction of the sine", "power reduction of the cosine",
          "power reduction of the hyperbolic sine", "power reduction of the hyperbolic cosine",
          "product of two sines", "product of two cosines", "product of a sine and a cosine",
          "product of a hyperbolic sine and a hyperbolic cosine"})
        CHECK_MESSAGE(has_rule(rs, name), name);
    for (const auto& r : rs.records) {
        CHECK_MESSAGE(!r.latex.empty(), r.name);
        CHECK_MESSAGE(!r.time.empty(), r.name);
        if (r.kind == laplace::rule_record::identity)
            CHECK_MESSAGE(!r.equals.empty(), r.name);
        else
            CHECK_MESSAGE(!r.s.empty(), r.name);
    }
    core::context ctx;
    laplace::compiled_rules c = laplace::compile_rules(rs, ctx);
    CHECK(c.pairs.size() + c.properties.size() + c.identities.size() == rs.records.size());
    CHECK(c.identities.size() >= 8);
    CHECK(c.property("derivative") != nullptr);
}

TEST_CASE("laplace: a pair added to a copy of the rules file is used, no C++ change") {
    // a copy of the shipped file on disk, with two pairs appended
    std::string original = read_file(std::string(SDOMAIN_SOURCE_DIR) + "/rules/laplace.txt");
    std::string path = "laplace_rules_copy_test.txt";
    {
        std::ofstream out(path);
        out << original << "\n"
            << "pair: inverse square root\n"
               "time: t^(-1/2)\n"
               "s: sqrt(pi/s)\n"
               "latex: \\mathcal{L}\\left[t^{-1/2}\\right] = \\sqrt{\\pi/s}\n"
               "\n"
               "pair: sinc\n"
               "time: sin(t)/t\n"
               "s: atan(1/s)\n"
               "latex: \\mathcal{L}\\left[\\frac{\\sin t}{t}\\right] = \\arctan\\frac{1}{s}\n";
    }
    laplace::rule_set extended = laplace::parse_rules(read_file(path), path);
    CHECK(extended.records.size() == laplace::builtin_rules().records.size() + 2);

    core::context ctx;
    ex f = lt::t_expr("t^(-1/2)", ctx);
    // the shipped rules have no pair for it
    CHECK_THROWS_AS(laplace::laplace_transform(f, ctx), unsupported_error);
    laplace::forward_result r = laplace::laplace_transform(f, ctx, extended);
    REQUIRE(r.has_result);
    CHECK(lt::same(r.result, GiNaC::sqrt(GiNaC::Pi / ctx.s())));
    CHECK(used(r, "inverse square root"));

    // combined with the shipped properties: frequency shift and time scaling
    laplace::forward_result shifted =
        laplace::laplace_transform(lt::t_expr("exp(-2*t)/sqrt(t)", ctx), ctx, extended);
    CHECK(lt::same(shifted.result, GiNaC::sqrt(GiNaC::Pi / (ctx.s() + 2))));
    CHECK(used(shifted, "frequency shift"));
    laplace::forward_result scaled =
        laplace::laplace_transform(lt::t_expr("sin(3*t)/t", ctx), ctx, extended);
    CHECK(lt::same_values(GiNaC::atan(3 / ctx.s()), scaled.result, ctx, {{ctx.s(), 2}}));
    CHECK(used(scaled, "time scaling"));
    CHECK(used(scaled, "sinc"));
    laplace::forward_result both =
        laplace::laplace_transform(lt::t_expr("exp(-t)*sin(t)/t", ctx), ctx, extended);
    CHECK(lt::same(both.result, GiNaC::atan(1 / (ctx.s() + 1))));
    std::remove(path.c_str());
}

TEST_CASE("laplace: a bad rules file names the line") {
    auto message = [](const std::string& text) {
        try {
            core::context ctx;
            laplace::compile_rules(laplace::parse_rules(text, "my.rules"), ctx);
        } catch (const input_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message("pair: a\ntime: t\n") == "my.rules: line 1: the record 'a' has no s: line");
    CHECK(message("\n\npair: a\ntime: t\ns: 1/s^2\ncolour: red\n")
              .find("line 6: unknown key 'colour'") != std::string::npos);
    CHECK(message("time: t\n").find("line 1: 'time:' outside a record") != std::string::npos);
    CHECK(message("property: p\nkind: magic\n").find("line 2: unknown property kind") !=
          std::string::npos);
    CHECK(
        message("identity: i\ntime: sin(t)^2\n").find("line 1: the identity 'i' has no equals:") !=
        std::string::npos);
    CHECK(message("identity: i\ntime: sin(t)^2\nequals: 1\ns: 1/s\n").find("it has no s: line") !=
          std::string::npos);
    CHECK(message("pair: a\ntime: t\ns: 1/s^2\nequals: t\n").find("only an identity") !=
          std::string::npos);
    CHECK(message("identity: i\ntime: sin(t) + cos(t)\nequals: 1\n").find("one product") !=
          std::string::npos);
    std::string undeclared = message("pair: a\ntime: exp(-b*t)\ns: 1/(s+b)\n");
    CHECK(undeclared.find("line 1") != std::string::npos);
    CHECK(undeclared.find("'b' is not a declared variable") != std::string::npos);
}

TEST_CASE("laplace: the matcher solves the pattern variables from the canonical form") {
    core::context ctx;
    laplace::compiled_rules c = laplace::compile_rules(laplace::builtin_rules(), ctx);
    auto find = [&](const std::string& name) -> const laplace::compiled_rule& {
        for (const auto& r : c.pairs)
            if (r.record->name == name) return r;
        throw std::logic_error("no rule " + name);
    };
    const auto& damped = find("damped sine");
    laplace::canon_outcome co = laplace::canonicalise(lt::t_expr("sin(5*t)*exp(-3*t)", ctx), ctx);
    REQUIRE(co.status == laplace::canon_outcome::ok);
    GiNaC::exmap b;
    REQUIRE(laplace::match_term(damped, damped.pattern[0], co.term, ctx, b));
    CHECK(b[damped.vars[0]] == 3); // a
    CHECK(b[damped.vars[1]] == 5); // w
    // exp(2)*exp(-3t): the constant part is a coefficient; Heaviside(2*t) is 1 for t > 0
    co = laplace::canonicalise(lt::t_expr("exp(2-3*t)*Heaviside(2*t)", ctx), ctx);
    REQUIRE(co.status == laplace::canon_outcome::ok);
    CHECK(co.term.coeff == GiNaC::exp(ex(2)));
    REQUIRE(co.term.factors.size() == 1);
    CHECK(co.term.factors[0].kind == laplace::tfactor::exponential);
    // t^n needs n >= 1 integer: t^(1/2) is no power-of-t pair
    const auto& pw = find("power of t");
    co = laplace::canonicalise(lt::t_expr("sqrt(t)", ctx), ctx);
    REQUIRE(co.status == laplace::canon_outcome::ok);
    b.clear();
    CHECK_FALSE(laplace::match_term(pw, pw.pattern[0], co.term, ctx, b));
    // a pairing whose conditions fail gives way to the next one: cos(t)*cos(4*t)^2 against
    // the power reduction cos(w*t + p)^n, n >= 2, binds the squared factor
    const laplace::compiled_rule* red = nullptr;
    for (const auto& r : c.identities)
        if (r.record->name == "power reduction of the cosine") red = &r;
    REQUIRE(red);
    co = laplace::canonicalise(lt::t_expr("cos(t)*cos(4*t)^2", ctx), ctx);
    REQUIRE(co.status == laplace::canon_outcome::ok);
    b.clear();
    std::vector<laplace::tfactor> rest;
    REQUIRE(laplace::match_term(*red, red->pattern[0], co.term, ctx, b, &rest));
    CHECK(b[red->vars[0]] == 4);
    CHECK(b[red->vars[2]] == 2);
    REQUIRE(rest.size() == 1);
    CHECK(rest[0].k == 1);
    // a shift of unknown sign asks for cases
    co = laplace::canonicalise(lt::t_expr("Heaviside(t-c)", ctx), ctx);
    CHECK(co.status == laplace::canon_outcome::branch);
    // log(t) has no canonical factor
    co = laplace::canonicalise(lt::t_expr("t*log(t)", ctx), ctx);
    CHECK(co.status == laplace::canon_outcome::no_rule);
    CHECK(co.offending == GiNaC::log(ctx.t()));
}
