#include "core/parser.h"

#include "core/delta.h"
#include "core/errors.h"
#include "core/expr_util.h"
#include "core/limits.h"
#include "core/radicals.h"
#include "core/zero_test.h"

#include <cln/exception.h>

#include <cctype>
#include <map>
#include <sstream>

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

enum class tok { number, name, op, end };

struct token {
    tok kind;
    std::string text;
    int column;      // 1-based, in characters
    size_t byte = 0; // where it starts in the text (for quoting the input back)
};

std::string show(const token& t) {
    if (t.kind == tok::end) return "end of input";
    return "'" + t.text + "'";
}

// Split into tokens, counting columns in characters (UTF-8 aware).
std::vector<token> lex(const std::string& s, int offset) {
    std::vector<token> out;
    size_t i = 0;
    int col = offset + 1;
    auto advance = [&](size_t n) {
        for (size_t k = 0; k < n; ++k) {
            unsigned char c = static_cast<unsigned char>(s[i + k]);
            if ((c & 0xC0) != 0x80) ++col;
        }
        i += n;
    };
    while (i < s.size()) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            advance(1);
            continue;
        }
        int start = col;
        if (std::isdigit(c) || (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
            size_t j = i;
            while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
            if (j < s.size() && s[j] == '.') {
                ++j;
                while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
            }
            if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
                size_t k = j + 1;
                if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
                if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
                    while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
                    j = k;
                }
            }
            // engineering notation for imaginary numbers: 2j, 0.5j, 1e-3j (a j that ends the
            // number, not the start of a name such as 2jw)
            if (j < s.size() && s[j] == 'j' &&
                !(j + 1 < s.size() &&
                  (std::isalnum(static_cast<unsigned char>(s[j + 1])) || s[j + 1] == '_')))
                ++j;
            out.push_back({tok::number, s.substr(i, j - i), start, i});
            advance(j - i);
            continue;
        }
        if (std::isalpha(c) || c == '_') {
            size_t j = i;
            while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
            out.push_back({tok::name, s.substr(i, j - i), start, i});
            advance(j - i);
            continue;
        }
        if (c == '*' && i + 1 < s.size() && s[i + 1] == '*') {
            out.push_back({tok::op, "^", start, i});
            advance(2);
            continue;
        }
        if (std::string("+-*/^(),'").find(static_cast<char>(c)) != std::string::npos) {
            out.push_back({tok::op, std::string(1, static_cast<char>(c)), start, i});
            advance(1);
            continue;
        }
        if (c >= 0x80) {
            size_t n = (c >= 0xF0) ? 4 : (c >= 0xE0) ? 3 : (c >= 0xC0) ? 2 : 1;
            throw parse_error("unexpected character '" + s.substr(i, n) + "'", start);
        }
        if (c < 0x20 || c == 0x7f) throw parse_error("unexpected control character", start);
        throw parse_error(std::string("unexpected character '") + static_cast<char>(c) + "'", start);
    }
    out.push_back({tok::end, "", col, s.size()});
    return out;
}

// Exact value of a decimal literal: digits[.digits][e[+-]digits].
numeric decimal_value(const std::string& text, int column, bool& inexact_form) {
    std::string mant, expo;
    size_t e = text.find_first_of("eE");
    mant = text.substr(0, e);
    if (e != std::string::npos) expo = text.substr(e + 1);
    size_t dot = mant.find('.');
    std::string digits = mant;
    long scale = 0;
    if (dot != std::string::npos) {
        digits = mant.substr(0, dot) + mant.substr(dot + 1);
        scale = -static_cast<long>(mant.size() - dot - 1);
    }
    if (!expo.empty()) {
        if (expo.size() > 6) throw unsupported_error("number exponent too large in " + text, column);
        scale += std::stol(expo);
    }
    if (digits.size() > 5000) throw unsupported_error("number too long", column);
    if (scale > 10000 || scale < -10000)
        throw unsupported_error("number " + text + " is beyond the supported range (|exponent| <= 10000)", column);
    inexact_form = dot != std::string::npos || !expo.empty();
    while (digits.size() > 1 && digits[0] == '0') digits.erase(0, 1);
    numeric n(digits.c_str());
    return n * GiNaC::pow(numeric(10), numeric(scale));
}

bool depends_on(const ex& e, const ex& x) { return e.has(x); }

struct node {
    ex value;
    int column; // where the sub-expression starts
};

class parser {
public:
    parser(const std::string& text, context& ctx, const parse_options& opt)
        : text_(text), toks_(lex(text, opt.column_offset)), ctx_(ctx), opt_(opt) {}

    parsed run() {
        if (toks_.front().kind == tok::end) throw parse_error("empty expression", opt_.column_offset + 1);
        node n = expression();
        const token& t = peek();
        if (t.kind != tok::end) {
            if (t.text == ")") throw parse_error("unmatched ')'", t.column);
            if (t.kind == tok::name || t.kind == tok::number || t.text == "(")
                throw parse_error("missing operator before " + show(t), t.column);
            throw parse_error("unexpected " + show(t), t.column);
        }
        parsed out;
        out.value = n.value;
        out.notes = notes_;
        out.cancellations = cancellations_;
        out.cancellations_complete = cancellations_complete_;
        return out;
    }

private:
    const std::string& text_;
    std::vector<token> toks_;
    size_t pos_ = 0;
    context& ctx_;
    const parse_options& opt_;
    std::vector<std::string> notes_;
    std::vector<cancellation> cancellations_;
    bool cancellations_complete_ = true;
    int cancellation_checks_ = 0;
    int depth_ = 0;

    // With track_cancellations: run `find` (one of the cancelled_in_* of cancellation.h)
    // for an operation whose operands contain s (every one, or with `any` at least one),
    // within the size budget.
    template <class F> void track(const std::vector<ex>& operands, bool any, F find) {
        if (!opt_.track_cancellations) return;
        const ex& s = ctx_.s();
        bool all = true, some = false;
        for (const auto& e : operands) {
            all = all && e.has(s);
            some = some || e.has(s);
        }
        if (any ? !some : !all) return;
        bool small = ++cancellation_checks_ <= max_cancellation_checks;
        for (const auto& e : operands)
            small = small && node_count(e, max_cancellation_operand) <= max_cancellation_operand;
        if (!small) {
            cancellations_complete_ = false;
            return;
        }
        auto found = find();
        cancellations_.insert(cancellations_.end(), found.begin(), found.end());
    }

    static long node_count(const ex& e, long limit) {
        long n = 1;
        for (size_t i = 0; i < e.nops() && n <= limit; ++i) n += node_count(e.op(i), limit - n);
        return n;
    }

    const token& peek() const { return toks_[pos_]; }
    const token& next() { return toks_[pos_++]; }
    bool accept(const char* op) {
        if (peek().kind == tok::op && peek().text == op) {
            ++pos_;
            return true;
        }
        return false;
    }

    struct depth_guard {
        int& d;
        depth_guard(int& dd, int column) : d(dd) {
            if (++d > limits().nesting)
                throw unsupported_error("expression nested too deeply (the limit is " + std::to_string(limits().nesting) + ")" + raise_hint("nesting"),
                                        column);
        }
        ~depth_guard() { --d; }
    };

    node expression() {
        depth_guard g(depth_, peek().column);
        node left = term();
        while (peek().kind == tok::op && (peek().text == "+" || peek().text == "-")) {
            bool plus = next().text == "+";
            node right = term();
            left.value = plus ? left.value + right.value : left.value - right.value;
        }
        return left;
    }

    node term() {
        node left = unary();
        while (peek().kind == tok::op && (peek().text == "*" || peek().text == "/")) {
            const token& op = next();
            node right = unary();
            bool divide = op.text == "/";
            if (divide) check_nonzero_divisor(right.value, op.column);
            track({left.value, right.value}, false, [&] {
                return cancelled_in_product(left.value, right.value, divide, ctx_.s(), op.column);
            });
            if (!divide) {
                left.value = left.value * right.value;
            } else {
                left.value = safely([&] { return left.value / right.value; }, op.column);
            }
        }
        return left;
    }

    template <class F>
    ex safely(F f, int column) {
        try {
            return f();
        } catch (const GiNaC::pole_error&) {
            throw input_error("division by zero", column);
        } catch (const std::overflow_error&) {
            throw input_error("division by zero", column);
        } catch (const cln::division_by_0_exception&) {
            throw input_error("division by zero", column);
        } catch (const std::domain_error& e) {
            throw input_error(std::string("undefined: ") + e.what(), column);
        }
    }

    void check_nonzero_divisor(const ex& d, int column) {
        if (d.is_zero()) throw input_error("division by zero", column);
        if (is_a<numeric>(d)) return;
        if (provably_nonzero(d)) return; // cheap and certain; normal() can be very costly
        // normal() meets a division by zero inside the divisor as a pole_error (a
        // domain_error) or, from CLN, as an arithmetic exception
        ex n = safely([&] { return GiNaC::normal(d); }, column);
        if (n.is_zero()) throw input_error("division by zero (the divisor simplifies to 0)", column);
    }

    node unary() {
        const token& t = peek();
        if (t.kind == tok::op && (t.text == "-" || t.text == "+")) {
            next();
            node n = unary();
            if (t.text == "-") n.value = -n.value;
            n.column = t.column;
            return n;
        }
        return power();
    }

    node power() {
        node base = postfix();
        if (peek().kind == tok::op && peek().text == "^") {
            const token& op = next();
            if (peek().kind == tok::op && peek().text == "^")
                throw parse_error("unexpected '^'", peek().column);
            node expo = unary(); // right associative: a^b^c = a^(b^c); 2^-1 allowed
            check_power(base.value, expo.value, op.column);
            base.value = safely([&] { return GiNaC::pow(base.value, expo.value); }, op.column);
            // (x^a)^b becomes x^(a*b): the limit holds for the combined exponent too
            if (is_a<GiNaC::power>(base.value) && is_a<numeric>(base.value.op(1)) &&
                GiNaC::abs(ex_to<numeric>(base.value.op(1))) > limits().exponent)
                throw unsupported_error("exponent " + number_text(ex_to<numeric>(base.value.op(1))) +
                                            " (a power of a power) is over the limit " +
                                            std::to_string(limits().exponent) + raise_hint("exponent"),
                                        op.column);
        }
        return base;
    }

    static std::string number_text(const numeric& n) {
        std::ostringstream o;
        o << n;
        return o.str();
    }

    // How deeply powers with non-numeric exponents nest in e: a^b is 1, a^(b^c) 2.
    static int exponent_tower(const ex& e) {
        int below = 0;
        for (size_t i = 0; i < e.nops(); ++i) below = std::max(below, exponent_tower(e.op(i)));
        bool symbolic = is_a<GiNaC::power>(e) && !is_a<numeric>(e.op(1));
        return below + (symbolic ? 1 : 0);
    }

    void check_power(const ex& b, const ex& x, int column) {
        // GiNaC's normal() (the divisor check, every rational simplification) takes time
        // exponential in the height of a tower s^(-s^(-s^...)): 25 s at height 10. No
        // course expression has more than two levels; beyond six is refused.
        if (!is_a<numeric>(x) && std::max(exponent_tower(b), exponent_tower(x)) + 1 > max_exponent_tower)
            throw unsupported_error("powers with symbolic exponents nested more than " +
                                        std::to_string(max_exponent_tower) + " deep (a^(b^(c^...)))",
                                    column);
        if (is_a<numeric>(x)) {
            const numeric& n = ex_to<numeric>(x);
            if (n.is_rational() && GiNaC::abs(n) > limits().exponent)
                throw unsupported_error("exponent " + number_text(n) +
                                            " is over the limit " + std::to_string(limits().exponent) + raise_hint("exponent"),
                                        column);
            if (!n.is_integer() && n.is_rational() && n.denom() > limits().exponent)
                throw unsupported_error("exponent denominator over the limit " + std::to_string(limits().exponent) + raise_hint("exponent"), column);
        }
        if (is_rational_number(b) && is_a<numeric>(x) && ex_to<numeric>(x).is_rational()) {
            // (also rational exponents: GiNaC computes the integer part of the power exactly)
            // exact powers of numbers: bound the size of the result before computing it
            const numeric& q = ex_to<numeric>(b);
            numeric bits = numeric(q.numer().int_length() + q.denom().int_length()) *
                           GiNaC::abs(ex_to<numeric>(x));
            if (bits > limits().number_bits)
                throw unsupported_error("the number would have about " + number_text(bits) +
                                            " bits, over the limit of " +
                                            std::to_string(limits().number_bits) + raise_hint("number_bits"),
                                        column);
        }
        if (b.is_zero() && is_a<numeric>(x) && ex_to<numeric>(x).is_negative())
            throw input_error("division by zero (0 to a negative power)", column);
        if (b.is_zero() && x.is_zero()) throw input_error("0^0 is undefined", column);
        if (opt_.rational_in_s) {
            const ex& s = ctx_.s();
            if (depends_on(x, s))
                throw input_error("not a rational function of s: s in an exponent", column);
            if (depends_on(b, s) && !(is_a<numeric>(x) && ex_to<numeric>(x).is_integer()))
                throw input_error("not a rational function of s: non-integer power of an "
                                  "expression in s",
                                  column);
            // Parameters must enter rationally too: the Routh, partial-fraction and
            // condition algorithms take degrees and gcds in them.
            if (opt_.rational_parameters && has_symbol(x))
                throw unsupported_error("a parameter in an exponent; parameters must enter "
                                        "rationally (name the power as a new parameter)",
                                        column);
            if (opt_.rational_parameters && has_symbol(b) &&
                !(is_a<numeric>(x) && ex_to<numeric>(x).is_integer()))
                throw unsupported_error("a non-integer power of a parameter; parameters must "
                                        "enter rationally (name the power as a new parameter)",
                                        column);
        }
    }

    node postfix() {
        node n = primary();
        if (peek().kind == tok::op && peek().text == "'") {
            // primes after a name: derivatives (ODE input)
            throw parse_error("unexpected \"'\" (derivatives are written x', x'' only in "
                              "differential equations)",
                              peek().column);
        }
        return n;
    }

    std::vector<node> arguments(const token& name) {
        std::vector<node> args;
        // '(' already consumed
        if (accept(")")) return args;
        while (true) {
            args.push_back(expression());
            if (accept(",")) continue;
            if (accept(")")) break;
            const token& t = peek();
            if (t.kind == tok::end)
                throw parse_error("missing ')' to close " + name.text + "(", name.column);
            if (t.kind != tok::op || t.text == "(")
                throw parse_error("missing operator before " + show(t) + " (write * for a product)",
                                  t.column);
            throw parse_error("expected ',' or ')' but found " + show(t), t.column);
        }
        return args;
    }

    void arity(const token& name, const std::vector<node>& args, size_t lo, size_t hi) {
        if (args.size() < lo || args.size() > hi) {
            std::string want = lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi);
            if (hi > 100) want = "at least " + std::to_string(lo);
            throw input_error(name.text + " takes " + want + " argument" + (hi == 1 ? "" : "s") + ", not " +
                                  std::to_string(args.size()),
                              name.column);
        }
    }

    // `parens` is the argument list as typed, "(s+1)": quoted back when the name is not a
    // function (s(s+1) is meant as s*(s+1)).
    ex call(const token& name, std::vector<node> args, const std::string& parens) {
        const std::string& f = name.text;
        static const std::map<std::string, ex (*)(const ex&)> unary_fns = {
            {"exp", [](const ex& x) -> ex { return GiNaC::exp(x); }},
            {"sin", [](const ex& x) -> ex { return GiNaC::sin(x); }},
            {"cos", [](const ex& x) -> ex { return GiNaC::cos(x); }},
            {"tan", [](const ex& x) -> ex { return GiNaC::tan(x); }},
            {"sinh", [](const ex& x) -> ex { return GiNaC::sinh(x); }},
            {"cosh", [](const ex& x) -> ex { return GiNaC::cosh(x); }},
            {"tanh", [](const ex& x) -> ex { return GiNaC::tanh(x); }},
            {"acos", [](const ex& x) -> ex { return GiNaC::acos(x); }},
            {"asin", [](const ex& x) -> ex { return GiNaC::asin(x); }},
            {"atan", [](const ex& x) -> ex { return GiNaC::atan(x); }},
            {"log", [](const ex& x) -> ex { return GiNaC::log(x); }},
            {"ln", [](const ex& x) -> ex { return GiNaC::log(x); }},
            {"abs", [](const ex& x) -> ex { return GiNaC::abs(x); }},
            {"Abs", [](const ex& x) -> ex { return GiNaC::abs(x); }},
            {"Heaviside", [](const ex& x) -> ex { return GiNaC::step(x); }},
        };
        const ex& s = ctx_.s();
        auto it = unary_fns.find(f);
        if (it != unary_fns.end()) {
            arity(name, args, 1, 1);
            const ex& x = args[0].value;
            if (opt_.rational_in_s && depends_on(x, s)) {
                bool delay_ok = f == "exp" && opt_.allow_delay && x.is_polynomial(s) &&
                                GiNaC::expand(x).degree(s) == 1 && GiNaC::expand(x).coeff(s, 0).is_zero();
                if (!delay_ok)
                    throw input_error("not a rational function of s: " + f + "(...) of s" +
                                          (f == "exp" ? " (only delays exp(-T*s) are allowed)" : ""),
                                      name.column);
            }
            if (opt_.rational_in_s && opt_.rational_parameters && !depends_on(x, s) && has_symbol(x))
                throw unsupported_error(f + "(...) of a parameter; parameters must enter "
                                        "rationally (name it as a new parameter)",
                                        name.column);
            if ((f == "log" || f == "ln") && x.is_zero()) throw input_error("log(0) is undefined", name.column);
            return safely([&] { return it->second(x); }, name.column);
        }
        if (f == "sqrt") {
            arity(name, args, 1, 1);
            const ex& x = args[0].value;
            if (opt_.rational_in_s && depends_on(x, s))
                throw input_error("not a rational function of s: sqrt of an expression in s", name.column);
            if (opt_.rational_in_s && opt_.rational_parameters && has_symbol(x))
                throw unsupported_error("sqrt of a parameter; parameters must enter rationally "
                                        "(name it as a new parameter)",
                                        name.column);
            if (is_a<numeric>(x)) return sqrt_simplified(ex_to<numeric>(x));
            return GiNaC::sqrt(x);
        }
        if (f == "DiracDelta") {
            arity(name, args, 1, 2);
            int order = 0;
            if (args.size() == 2) {
                const ex& n = args[1].value;
                if (!is_a<numeric>(n) || !ex_to<numeric>(n).is_nonneg_integer() || ex_to<numeric>(n) > 100)
                    throw input_error("the derivative order of DiracDelta must be an integer 0..100",
                                      args[1].column);
                order = ex_to<numeric>(n).to_int();
            }
            return dirac_delta(args[0].value, order);
        }
        if (f == "feedback" || f == "series" || f == "parallel") {
            if (!opt_.allow_tf_ops)
                throw input_error(f + "(...) is not allowed here", name.column);
            if (f == "feedback") {
                arity(name, args, 1, 3);
                ex G = args[0].value, H = args.size() > 1 ? args[1].value : ex(1);
                int sgn = -1;
                if (args.size() == 3) {
                    const ex& k = args[2].value;
                    if (k.is_equal(1)) sgn = 1;
                    else if (k.is_equal(-1)) sgn = -1;
                    else
                        throw input_error("the feedback sign must be +1 (positive) or -1 (negative)",
                                          args[2].column);
                }
                ex den = GiNaC::normal(1 - sgn * G * H);
                if (den.is_zero()) throw input_error("feedback loop with 1 - sign*G*H = 0", name.column);
                track({G, H}, true, [&] { return cancelled_in_feedback(G, H, sgn, ctx_.s(), name.column); });
                return GiNaC::normal(G / den);
            }
            arity(name, args, 1, 1000);
            ex r = f == "series" ? ex(1) : ex(0);
            std::vector<ex> parts;
            for (const auto& a : args) {
                if (f == "series")
                    track({r, a.value}, false, [&] {
                        return cancelled_in_product(r, a.value, false, ctx_.s(), name.column);
                    });
                r = f == "series" ? r * a.value : r + a.value;
                parts.push_back(a.value);
            }
            if (f == "parallel" && parts.size() > 1)
                track(parts, true, [&] { return cancelled_in_sum(parts, ctx_.s(), name.column); });
            return GiNaC::normal(r);
        }
        std::vector<ex> vals;
        for (const auto& a : args) vals.push_back(a.value);
        ex result;
        if (opt_.on_function && opt_.on_function(f, vals, name.column, result)) return result;
        throw parse_error(unknown_function_message(f, parens), name.column);
    }

    // "unknown function 'foo'", with the product spelled out where the name is a variable
    // or a parameter written before a parenthesis: s(s+1) -> s*(s+1).
    std::string unknown_function_message(const std::string& f, const std::string& parens) const {
        std::string product = f + "*" + (parens.size() <= 40 ? parens : std::string("(...)"));
        bool variable = f == "s" || f == "t" || f == "j" || f == "I" || f == "pi";
        if (variable) return "'" + f + "' is not a function: for a product write " + product;
        // a parameter's name: one letter, perhaps with an index (K, T1, K_2), or one in use
        bool short_name = std::isalpha(static_cast<unsigned char>(f[0])) &&
                          f.find_first_not_of("0123456789_", 1) == std::string::npos;
        if (!context::is_reserved(f) && (short_name || ctx_.find(f)))
            return "unknown function '" + f + "' (for a product write " + product + ")";
        return "unknown function '" + f + "'";
    }

    ex identifier(const token& t) {
        const std::string& n = t.text;
        if (opt_.on_name_sees_constants && opt_.on_name && (n == "I" || n == "j" || n == "pi")) {
            ex named;
            if (opt_.on_name(n, t.column, named)) return named;
        }
        // the imaginary unit: I (SymPy's spelling) or j (the course's)
        if (n == "I" || n == "j") return GiNaC::I;
        if (n == "pi") return GiNaC::Pi;
        if (n == "oo") throw input_error("infinity (oo) is not a value", t.column);
        if (n == "s") {
            if (opt_.where == domain::t_domain)
                throw input_error("s is the Laplace variable; it cannot appear in a function of t", t.column);
            if (opt_.where == domain::constants)
                throw input_error("s cannot appear here (a value free of s and t is expected)", t.column);
            return ctx_.s();
        }
        if (n == "t") {
            if (opt_.where == domain::s_domain)
                throw input_error("t cannot appear in a function of s", t.column);
            if (opt_.where == domain::constants)
                throw input_error("t cannot appear here (a value free of s and t is expected)", t.column);
            return ctx_.t();
        }
        ex result;
        if (opt_.on_name && opt_.on_name(n, t.column, result)) return result;
        if (context::is_reserved(n))
            throw parse_error("'" + n + "' is a function: write " + n + "(...)", t.column);
        return ctx_.parameter(n, t.column);
    }

    node primary() {
        const token& t = next();
        switch (t.kind) {
        case tok::number: {
            bool imaginary = t.text.back() == 'j'; // 2j, 0.5j: the imaginary unit j
            std::string digits = imaginary ? t.text.substr(0, t.text.size() - 1) : t.text;
            bool inexact = false;
            numeric v = decimal_value(digits, t.column, inexact);
            if (inexact && !(v.is_integer() && digits.find('.') == std::string::npos)) {
                std::ostringstream os;
                os << v;
                if (os.str() != digits) notes_.push_back(digits + " read as the exact " + os.str());
            }
            if (peek().kind == tok::name)
                throw parse_error("missing operator between " + t.text + " and " + peek().text +
                                      " (write " + t.text + "*" + peek().text + ")",
                                  peek().column);
            if (imaginary) return {ex(v) * GiNaC::I, t.column};
            return {v, t.column};
        }
        case tok::name: {
            if (peek().kind == tok::op && peek().text == "(") {
                const token& open = next();
                std::vector<node> args = arguments(t);
                const token& close = toks_[pos_ - 1];
                std::string inside = text_.substr(open.byte, close.byte + 1 - open.byte);
                return {call(t, std::move(args), inside), t.column};
            }
            if (peek().kind == tok::op && peek().text == "'") {
                int primes = 0, col = peek().column;
                while (accept("'")) ++primes;
                if (!opt_.on_primes)
                    throw parse_error("unexpected \"'\" (derivatives x', x'' are only written in "
                                      "differential equations)",
                                      col);
                return {opt_.on_primes(t.text, primes, t.column), t.column};
            }
            return {identifier(t), t.column};
        }
        case tok::op:
            if (t.text == "(") {
                node inner = expression();
                if (!accept(")")) {
                    const token& u = peek();
                    if (u.kind == tok::end) throw parse_error("missing ')' for the '(' here", t.column);
                    if (u.kind != tok::op || u.text == "(")
                        throw parse_error("missing operator before " + show(u) + " (write * for a product)",
                                          u.column);
                    throw parse_error("expected ')' but found " + show(u), u.column);
                }
                inner.column = t.column;
                return inner;
            }
            if (t.text == ")") throw parse_error("unmatched ')'", t.column);
            throw parse_error("unexpected " + show(t), t.column);
        case tok::end:
            throw parse_error("unexpected end of input", t.column);
        }
        throw parse_error("unexpected " + show(t), t.column);
    }
};

} // namespace

parsed parse(const std::string& text, context& ctx, const parse_options& options) {
    if (text.size() > limits().input_length)
        throw unsupported_error("input longer than " + std::to_string(limits().input_length) + " characters" + raise_hint("input"));
    parser p(text, ctx, options);
    return p.run();
}

} // namespace sdomain::core
