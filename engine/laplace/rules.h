// The Laplace transform pairs and properties as data records (rules/laplace.txt, embedded at
// build time): what each record says, and the loader. The matcher (rule_match.h) compiles
// the records into patterns; forward.h applies them.
#pragma once

#include <string>
#include <vector>

namespace sdomain::laplace {

struct rule_record {
    /// pair: f(t) <-> F(s); property: a theorem; identity: a time-domain equality that
    /// rewrites a product the pairs do not cover into a sum of simpler terms (power
    /// reduction, product to sum).
    enum kind_t { pair, property, identity };
    kind_t kind = pair;
    std::string name;
    /// Properties: the operation the engine performs: "linearity", "factor" (a factor of
    /// the time function shifts or scales it: frequency shift, multiplication by t^n,
    /// time delay, time scaling), "derivative", "integral", "definition" (L[f(t)] = F(s) of
    /// an abstract function, core/abstract_function.h).
    std::string property_kind;
    std::string time;   ///< time-domain pattern (text)
    std::string s;      ///< s-domain form (text); pairs and properties
    std::string equals; ///< identities: the equal time function (text)
    std::vector<std::string> vars;
    std::vector<std::string> conditions;
    std::string latex;
    int line = 0; ///< line of the record in its file
};

struct rule_set {
    std::string source; ///< file name (for messages)
    std::vector<rule_record> records;
};

/// Parse a rules file. Throws input_error naming the source and line of a bad record.
rule_set parse_rules(const std::string& text, const std::string& source = "rules");

/// The rules compiled into the binary (rules/laplace.txt).
const rule_set& builtin_rules();
/// Their text, as embedded.
const char* builtin_rules_text();

} // namespace sdomain::laplace
