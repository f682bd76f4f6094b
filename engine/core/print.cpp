#include "core/print.h"

#include "core/abstract_function.h"
#include "core/context.h"
#include "core/deadline.h"
#include "core/delta.h"
#include "core/expr_util.h"
#include "core/radicals.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

namespace sdomain::core {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

std::string format_double(double x) {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "oo" : "-oo";
    if (x == 0) return "0";
    char buf[40];
    for (int prec = 15; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    return buf;
}

std::string format_significant(double x, int digits) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return buf;
}

std::string format_fixed(double x, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
    std::string s = buf;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

namespace {

// text: the canonical form (I, read back by SymPy); display: the same for people to read
// (the course's j for the imaginary unit, 2j); latex: typeset.
enum class style { text, display, latex };

// Precedence of the context a sub-expression is printed in: a term of a sum, a factor of a
// product, the divisor after '/' (sums, products and signs need parentheses), the base of a
// power (everything but a symbol, a positive integer or a function call needs them).
enum prec { in_sum = 0, in_product = 1, in_quotient = 2, in_power = 3 };

bool is_named(const ex& e, const char* name) {
    return is_a<GiNaC::symbol>(e) && ex_to<GiNaC::symbol>(e).get_name() == name;
}

// The symbol of that name in e, held as an ex: e.op(i) of a sum or a product can be a
// temporary (GiNaC recombines coefficient pairs), so a pointer into it could dangle, and a
// copy as GiNaC::symbol would slice the parser's realsymbol (which then equals nothing).
std::optional<ex> find_symbol(const ex& e, const char* name) {
    if (is_named(e, name)) return e;
    for (size_t i = 0; i < e.nops(); ++i)
        if (auto p = find_symbol(e.op(i), name)) return p;
    return std::nullopt;
}

// Degree of a term in the symbol, counting only integer powers in products.
int term_degree(const ex& term, const std::optional<ex>& x) {
    if (!x) return 0;
    if (term.is_equal(*x)) return 1;
    if (term.is_polynomial(*x)) return term.degree(*x); // (s + 3)^2 has degree 2
    if (is_a<GiNaC::power>(term) && term.op(0).is_equal(*x) && is_a<numeric>(term.op(1)) &&
        ex_to<numeric>(term.op(1)).is_integer())
        return ex_to<numeric>(term.op(1)).to_int();
    if (is_a<GiNaC::mul>(term)) {
        int d = 0;
        for (size_t i = 0; i < term.nops(); ++i) d += term_degree(term.op(i), x);
        return d;
    }
    return 0;
}

int symbol_count(const ex& e) {
    if (is_a<GiNaC::symbol>(e)) return 1;
    int n = 0;
    for (size_t i = 0; i < e.nops(); ++i) n += symbol_count(e.op(i));
    return n;
}

// The one symbol of a sum in which every term is a number times an integer power of it
// (K^2 - 4*K + 4), if the sum is such a polynomial.
std::optional<ex> sole_parameter_of_polynomial(const ex& e) {
    std::optional<ex> sym;
    for (const auto& term : e) {
        ex rest = term;
        if (is_a<GiNaC::mul>(term)) {
            rest = 1;
            for (const auto& f : term)
                if (!is_a<numeric>(f)) rest *= f;
        }
        if (is_a<numeric>(rest)) continue;
        ex b = is_a<GiNaC::power>(rest) ? rest.op(0) : rest;
        if (is_a<GiNaC::power>(rest) && !(is_a<numeric>(rest.op(1)) && ex_to<numeric>(rest.op(1)).is_pos_integer()))
            return std::nullopt;
        if (!is_a<GiNaC::symbol>(b)) return std::nullopt;
        if (sym && !sym->is_equal(b)) return std::nullopt;
        sym = b;
    }
    return sym;
}

bool has_imaginary(const ex& e) {
    if (is_a<numeric>(e)) return !ex_to<numeric>(e).is_real();
    for (size_t i = 0; i < e.nops(); ++i)
        if (has_imaginary(e.op(i))) return true;
    return false;
}

// The numeric c of a factor exp(c*t) in a term (0 when there is none or c is symbolic).
double decay_rate(const ex& term, const std::optional<ex>& t) {
    if (!t) return 0;
    if (is_function(term, "exp")) {
        ex c = term.op(0).coeff(*t, 1);
        if (is_a<numeric>(c) && ex_to<numeric>(c).is_real() && term.op(0).is_polynomial(*t))
            return ex_to<numeric>(c).to_double();
        return 0;
    }
    if (is_a<GiNaC::mul>(term))
        for (const auto& f : term)
            if (double r = decay_rate(f, t); r != 0) return r;
    return 0;
}

// Highest derivative order of a DiracDelta in e (-1 for none).
int delta_order(const ex& e) {
    int n = -1;
    if (is_dirac_delta(e, &n)) return n;
    for (size_t i = 0; i < e.nops(); ++i) n = std::max(n, delta_order(e.op(i)));
    return n;
}

// n as a real number when its imaginary part is an exact 0: GiNaC's exact powers of
// complex numbers ((2*I)^2) can leave -4 stored as a complex number, printed -4 + 0*I.
numeric canonical(const numeric& n) {
    if (n.is_real() || !n.imag().is_zero() || !n.imag().is_rational()) return n;
    return n.real();
}

// A numeric coefficient and the rest of a product.
void split_coefficient(const ex& e, numeric& coeff, ex& rest) {
    if (is_a<numeric>(e)) {
        coeff = canonical(ex_to<numeric>(e));
        rest = 1;
        return;
    }
    if (is_a<GiNaC::mul>(e)) {
        const ex& last = e.op(e.nops() - 1); // GiNaC keeps the overall coefficient last
        if (is_a<numeric>(last)) {
            coeff = canonical(ex_to<numeric>(last));
            // the other factors as they stand (evaluated, distinct bases, coefficient 1):
            // e / last would evaluate the product again (a quarter of a big print's time)
            if (e.nops() == 2) {
                rest = e.op(0);
            } else {
                GiNaC::exvector factors(e.begin(), std::prev(e.end()));
                rest = GiNaC::dynallocate<GiNaC::mul>(factors).setflag(GiNaC::status_flags::evaluated);
            }
            return;
        }
    }
    coeff = 1;
    rest = e;
}

// A power with a negative exponent, which the printers write as 1/x^r.
bool is_reciprocal(const ex& f) {
    if (!is_a<GiNaC::power>(f) || !is_a<numeric>(f.op(1)) || !ex_to<numeric>(f.op(1)).is_negative())
        return false;
    // ... but not (x^(-1))^(-4/5): written 1/(1/x)^(4/5) it would be read back (GiNaC's
    // (x^(-1))^(4/5) = x^(-4/5)) as x^(4/5), another number for a negative x; it is
    // written as it is, (1/x)^(-4/5)
    const ex& b = f.op(0);
    return !(is_a<GiNaC::power>(b) && is_a<numeric>(b.op(1)) && ex_to<numeric>(b.op(1)).is_negative());
}

// 1/f for a reciprocal f = x^(-r): x^r as written (GiNaC not asked to evaluate it).
ex reciprocal(const ex& f) {
    ex r = -f.op(1);
    if (r.is_equal(1)) return f.op(0);
    return GiNaC::power(f.op(0), r).hold();
}

} // namespace

// What one top-level print has worked out about its sums, shared by the nested printers
// that compute sort keys (each sum's term order, each sub-expression's key text), and by
// the prints of one text_session.
struct print_memo {
    std::map<ex, std::vector<ex>, GiNaC::ex_is_less> terms;
    /// Does the sum lead with a minus sign, judged before the cosmetic reordering of
    /// ordered_terms (so that a sum and its negation never both lead positive)?
    std::map<ex, bool, GiNaC::ex_is_less> leads_negative;
    std::map<ex, std::string, GiNaC::ex_is_less> key_text;
};

namespace {

class printer {
public:
    explicit printer(style st, std::shared_ptr<print_memo> memo = nullptr)
        : st_(st), memo_(memo ? std::move(memo) : std::make_shared<print_memo>()) {}

    std::string run(const ex& e) {
        std::ostringstream os;
        print(e, os, in_sum);
        return os.str();
    }

    std::vector<ex> terms_of(const ex& sum) {
        if (!is_a<GiNaC::add>(sum)) return {sum};
        return ordered_terms(sum);
    }

    std::string run_power(const ex& base, const ex& expo) {
        std::ostringstream os;
        print_power(base, expo, os, in_sum);
        return os.str();
    }

private:
    style st_;
    std::shared_ptr<print_memo> memo_;
    bool latex() const { return st_ == style::latex; }
    const char* unit() const { return st_ == style::text ? "I" : "j"; }

    // The text form of e, as a sort key (memoised: keys are asked for again and again).
    const std::string& key_text(const ex& e) {
        auto it = memo_->key_text.find(e);
        if (it == memo_->key_text.end())
            it = memo_->key_text.emplace(e, printer(style::text, memo_).run(e)).first;
        return it->second;
    }

    // --- numbers -------------------------------------------------------------------
    // An integer as its digits: machine-sized ones directly (GiNaC's operator<< sets up a
    // print context for each number, a tenth of a big print's time), others through CLN.
    struct digits {
        const numeric& n;
        friend std::ostream& operator<<(std::ostream& os, const digits& d) {
            if (d.n.is_integer() && d.n.int_length() < 62) return os << d.n.to_long();
            return os << d.n;
        }
    };

    void print_real(const numeric& n, std::ostream& os, int p) {
        if (n.is_integer()) {
            if (n.is_negative() && p > in_sum) os << (latex() ? "\\left(" : "(") << digits{n} << (latex() ? "\\right)" : ")");
            else os << digits{n};
        } else if (n.is_rational()) {
            bool neg = n.is_negative();
            numeric a = GiNaC::abs(n.numer()), b = n.denom();
            if (latex()) {
                // (1/2)^t: a fraction as a base is wrapped too
                if ((neg && p > in_sum) || p >= in_power)
                    os << "\\left(" << (neg ? "-" : "") << "\\frac{" << digits{a} << "}{" << digits{b} << "}\\right)";
                else os << (neg ? "-" : "") << "\\frac{" << digits{a} << "}{" << digits{b} << "}";
            } else {
                bool paren = p >= in_product && (neg || p >= in_quotient);
                if (paren) os << "(";
                os << (neg ? "-" : "") << digits{a} << "/" << digits{b};
                if (paren) os << ")";
            }
        } else {
            double d = n.to_double();
            bool paren = d < 0 && p > in_sum;
            if (paren) os << (latex() ? "\\left(" : "(");
            os << format_double(d);
            if (paren) os << (latex() ? "\\right)" : ")");
        }
    }

    void print_numeric(const numeric& z, std::ostream& os, int p) {
        numeric n = canonical(z);
        if (n.is_real()) {
            print_real(n, os, p);
            return;
        }
        numeric re = n.real(), im = n.imag();
        const char* i_name = unit();
        auto imag_part = [&](const numeric& v, std::ostream& o) {
            // v*I with v > 0 (2j in display and LaTeX, as engineers write it)
            if (v == 1) o << i_name;
            else {
                print_real(v, o, in_product);
                o << (st_ == style::text ? "*" : v.is_integer() ? "" : " ") << i_name;
            }
        };
        if (re.is_zero()) {
            bool paren = p >= in_quotient || (im.is_negative() && p > in_sum);
            if (paren) os << (latex() ? "\\left(" : "(");
            if (im.is_negative()) os << "-";
            imag_part(GiNaC::abs(im), os);
            if (paren) os << (latex() ? "\\right)" : ")");
            return;
        }
        bool paren = p > in_sum;
        if (paren) os << (latex() ? "\\left(" : "(");
        print_real(re, os, in_sum);
        os << (im.is_negative() ? " - " : " + ");
        imag_part(GiNaC::abs(im), os);
        if (paren) os << (latex() ? "\\right)" : ")");
    }

    // --- sums ----------------------------------------------------------------------
    // Moves that make a sum read as the course writes it, without changing which sign it
    // leads with for the canonical-sign rule: a negative constant after a positive term in
    // a parameter (zeta^2 - 1, K - 1; but -1 + sqrt(3)/3), and a one-parameter binomial
    // whose highest term is negative led by its positive term (1 - zeta^2, 2*omega - omega^3).
    template <class Keyed>
    void reorder_for_reading(Keyed& keyed, bool numbers_last, bool one_parameter) {
        if (keyed.size() < 2) return;
        if (!numbers_last && keyed.front().first.number && negative_term(keyed.front().second)) {
            bool positive_parametric = false;
            for (const auto& kv : keyed)
                positive_parametric = positive_parametric || (!kv.first.number && kv.first.nsym > 0 && !negative_term(kv.second));
            if (positive_parametric) std::rotate(keyed.begin(), keyed.begin() + 1, keyed.end());
        }
        if (one_parameter && keyed.size() == 2 && negative_term(keyed.front().second) && !negative_term(keyed.back().second))
            std::swap(keyed.front(), keyed.back());
    }

    const std::vector<ex>& ordered_terms(const ex& e) {
        auto memo = memo_->terms.find(e);
        if (memo != memo_->terms.end()) return memo->second;
        check_deadline(); // printing a huge result can take long
        std::vector<ex> terms(e.begin(), e.end());
        const std::optional<ex> s = find_symbol(e, "s"), t = find_symbol(e, "t");
        // a polynomial of degree >= 2 in one parameter and numbers only (no s, no t) is
        // written in descending powers of it too: K^2 - 4*K + 4
        std::optional<ex> p = (s || t) ? std::nullopt : sole_parameter_of_polynomial(e);
        if (p && e.degree(*p) < 2) p.reset(); // 1 + K, 1 - H stay as they are
        struct key {
            int sdeg, tdeg, number, nsym, imag, delta;
            double rate;
            ex text; ///< the sign-stripped term: its text breaks ties (printed only then)
        };
        std::vector<std::pair<key, ex>> keyed;
        for (const auto& term : terms) {
            key k;
            k.sdeg = p ? term_degree(term, p) : term_degree(term, s);
            k.tdeg = term_degree(term, t);
            k.number = is_a<numeric>(term) ? 1 : 0;
            k.nsym = symbol_count(term);
            k.imag = has_imaginary(term) ? 1 : 0;
            k.delta = delta_order(term);
            k.rate = decay_rate(term, t);
            numeric c;
            ex rest;
            split_coefficient(term, c, rest);
            // the key is the term without its sign, whichever sign GiNaC keeps inside it
            k.text = negative_term(rest) ? ex(-rest) : rest;
            keyed.emplace_back(k, term);
        }
        // Polynomials in s or t list their constant last (s^2 + 3*s + 2, t - 2); other
        // sums list it first (1 - exp(-t)).
        bool numbers_last = false;
        for (const auto& kv : keyed) numbers_last = numbers_last || kv.first.sdeg != 0 || kv.first.tdeg != 0;
        std::stable_sort(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
            const key &x = a.first, &y = b.first;
            if (x.sdeg != y.sdeg) return x.sdeg > y.sdeg;
            if (x.delta != y.delta) return x.delta > y.delta;
            if (x.imag != y.imag) return x.imag < y.imag;
            if (x.number != y.number) return numbers_last ? x.number < y.number : x.number > y.number;
            if (x.tdeg != y.tdeg) return x.tdeg > y.tdeg;
            if (x.rate != y.rate) return x.rate > y.rate; // slowest exponential first
            if (x.nsym != y.nsym) return x.nsym < y.nsym;
            return natural_less(key_text(x.text), key_text(y.text));
        });
        // The sign the sum leads with is judged on this order, before the cosmetic moves
        // below, so that a sum and its negation never both lead positive.
        memo_->leads_negative[e] = !keyed.empty() && negative_term(keyed.front().second);
        reorder_for_reading(keyed, numbers_last, p.has_value());
        std::vector<ex> out;
        for (auto& kv : keyed) out.push_back(kv.second);
        return memo_->terms.emplace(e, std::move(out)).first->second;
    }

    // --- canonical signs -------------------------------------------------------------
    // GiNaC keeps either sign of a sum -- s/(s^2 - w^2) or -s/(-s^2 + w^2) -- by a hash
    // order that follows symbol creation and the address-space layout, so the same value
    // could print differently from run to run. Every sum in a product is printed leading
    // with a positive term and the signs are gathered in front: equal values print alike.

    // The sum with every term negated (no expansion of the terms themselves).
    static ex negated_sum(const ex& sum) {
        GiNaC::exvector v;
        for (const auto& t : sum) v.push_back(-t);
        return GiNaC::add(v);
    }

    // Does the sum read with a minus sign first (its first term in print order negative)?
    // Does the sum read with a minus sign first? (see print_memo::leads_negative)
    bool leads_negative(const ex& sum) {
        ordered_terms(sum);
        return memo_->leads_negative[sum];
    }

    // A factor that is a sum, or a sum to an integer power, turned to lead positive;
    // returns whether that changed the sign of the factor.
    bool make_leading_positive(ex& f) {
        ex base = f, k = 1;
        if (is_a<GiNaC::power>(f)) {
            if (!is_a<numeric>(f.op(1)) || !ex_to<numeric>(f.op(1)).is_integer()) return false;
            base = f.op(0);
            k = f.op(1);
        }
        if (!is_a<GiNaC::add>(base) || !leads_negative(base)) return false;
        f = k.is_equal(1) ? negated_sum(base) : held_power(negated_sum(base), k);
        return ex_to<numeric>(k).is_odd();
    }

    // b^k as it stands: GiNaC's own evaluation would move the sign of an odd power of a
    // sum back out by its hash order ((1 - pi)^3 -> -(-1 + pi)^3).
    static ex held_power(const ex& b, const ex& k) {
        return GiNaC::dynallocate<GiNaC::power>(b, k).setflag(GiNaC::status_flags::evaluated);
    }

    // Is the term printed with a leading minus sign (its coefficient's sign, flipped once
    // for each sum factor of odd power that leads negative)?
    bool negative_term(const ex& term) {
        numeric c;
        ex rest;
        split_coefficient(term, c, rest);
        bool neg = c.is_real() ? c.is_negative() : c.real().is_zero() && c.imag().is_negative();
        auto flip = [&](const ex& f) {
            ex g = f;
            if (make_leading_positive(g)) neg = !neg;
        };
        if (is_a<GiNaC::mul>(rest))
            for (const auto& f : rest) flip(f);
        else
            flip(rest);
        return neg;
    }

    void print_add(const ex& e, std::ostream& os, int p) {
        bool paren = p > in_sum;
        if (paren) os << (latex() ? "\\left(" : "(");
        bool first = true;
        for (const auto& term : ordered_terms(e)) {
            if (first) {
                print(term, os, in_sum);
                first = false;
                continue;
            }
            if (negative_term(term)) {
                os << " - ";
                print(-term, os, in_sum);
            } else {
                os << " + ";
                print(term, os, in_sum);
            }
        }
        if (paren) os << (latex() ? "\\right)" : ")");
    }

    // --- products ------------------------------------------------------------------
    // The symbol a factor is a power (or |.|) of, if any.
    static std::optional<ex> factor_symbol(const ex& f) {
        ex b = is_a<GiNaC::power>(f) ? f.op(0) : f;
        if (is_function(b, "abs")) b = b.op(0); // |K| sits where K would
        if (is_a<GiNaC::symbol>(b)) return b;
        return std::nullopt;
    }

    // Numbers first, then the parameters and the sums of parameters, then the variable s or
    // t, then sums in s or t, exponentials and the rest: 2 zeta wn s, (F + K Kh) s,
    // K (s + 1), L C s^2 -- the course's coefficient before the power of s.
    static int factor_rank(const ex& f) {
        ex b = is_a<GiNaC::power>(f) ? f.op(0) : f;
        if (is_function(b, "abs")) b = b.op(0);
        if (is_a<numeric>(b) || is_a<GiNaC::constant>(b)) return 0; // sqrt(2), pi
        if (is_a<GiNaC::symbol>(b)) {
            const std::string& n = ex_to<GiNaC::symbol>(b).get_name();
            return n == "s" || n == "t" ? 3 : 1;
        }
        if (is_a<GiNaC::add>(b)) return find_symbol(b, "s") || find_symbol(b, "t") ? 4 : 2;
        if (is_function(b, "exp")) return 5;
        return 6;
    }

    // Among parameters: zeta before the frequencies (2 zeta wn s), then by name (K1 before
    // K2 before K10), except that the circuit's L and R stand before C as the course writes
    // them (L C s^2 + R C s + 1).
    static int parameter_group(const std::string& n) {
        if (n == "zeta") return 0;
        if (n == "wn" || n == "wd" || n == "w" || n == "omega" || n.rfind("omega_", 0) == 0) return 1;
        return 2;
    }

    static bool parameter_before(const ex& a, const ex& b) {
        const std::string &na = ex_to<GiNaC::symbol>(a).get_name(), &nb = ex_to<GiNaC::symbol>(b).get_name();
        int ga = parameter_group(na), gb = parameter_group(nb);
        if (ga != gb) return ga < gb;
        auto circuit = [](const std::string& n) { return n == "L" ? 0 : n == "R" ? 1 : n == "C" ? 2 : -1; };
        if (circuit(na) >= 0 && circuit(nb) >= 0) return circuit(na) < circuit(nb);
        return natural_less(na, nb);
    }

    struct factor_key {
        int rank;
        std::optional<ex> sym;
    };

    std::vector<ex> ordered_factors(std::vector<ex> fs) {
        if (fs.size() < 2) return fs;
        // cheap keys per factor; the printed form (the expensive part) only breaks ties
        std::vector<std::pair<factor_key, ex>> keyed;
        for (const auto& f : fs) keyed.push_back({{factor_rank(f), factor_symbol(f)}, f});
        std::stable_sort(keyed.begin(), keyed.end(), [this](const auto& a, const auto& b) {
            const factor_key &x = a.first, &y = b.first;
            if (x.rank != y.rank) return x.rank < y.rank;
            if (x.rank == 1 && x.sym && y.sym && !x.sym->is_equal(*y.sym)) return parameter_before(*x.sym, *y.sym);
            return natural_less(key_text(a.second), key_text(b.second)); // printed only on a tie
        });
        for (size_t i = 0; i < fs.size(); ++i) fs[i] = keyed[i].second;
        return fs;
    }

    void print_factor_list(const std::vector<ex>& fs, std::ostream& os) {
        bool first = true;
        for (const auto& f : ordered_factors(fs)) {
            if (!first) os << (latex() ? " " : "*");
            print(f, os, in_product);
            first = false;
        }
    }

    void print_mul(const ex& e, std::ostream& os, int p) {
        numeric c;
        ex rest;
        split_coefficient(e, c, rest);
        std::vector<ex> num, den;
        auto classify = [&](const ex& f) {
            if (is_reciprocal(f)) den.push_back(reciprocal(f));
            else num.push_back(f);
        };
        auto take = [&](const ex& f) {
            // sqrt(a^2*b) is |a|*sqrt(b): its factors join this product
            ex g = even_root_simplified(f);
            if (is_a<GiNaC::mul>(g) && !g.is_equal(f))
                for (const auto& h : g) classify(h);
            else
                classify(g);
        };
        if (is_a<GiNaC::mul>(rest))
            for (const auto& f : rest) take(f);
        else
            take(rest);

        // Complex or float coefficients stay a factor of their own.
        bool neg = false;
        numeric a = 1, b = 1;
        if (c.is_rational()) {
            neg = c.is_negative();
            a = GiNaC::abs(c.numer());
            b = c.denom();
        } else if (c.is_real()) {
            neg = c.is_negative();
            a = GiNaC::abs(c); // a float: printed by print_real below
        } else if (c.real().is_zero() && c.imag().is_rational()) {
            neg = c.imag().is_negative();
            a = GiNaC::abs(c.imag().numer());
            b = c.imag().denom();
            num.insert(num.begin(), GiNaC::I); // printed as the factor I
        } else {
            // (a + b*I)*rest: print as a*rest + b*I*rest
            bool paren = p > in_sum;
            if (paren) os << (latex() ? "\\left(" : "(");
            ex re = c.real() * rest, im = c.imag() * GiNaC::I * rest;
            print(re, os, in_sum);
            os << (c.imag().is_negative() ? " - " : " + ");
            print(c.imag().is_negative() ? ex(-im) : im, os, in_sum);
            if (paren) os << (latex() ? "\\right)" : ")");
            return;
        }
        // Canonical signs (see make_leading_positive), then a minus sign in front of the
        // only sum of the numerator goes into it: -(1 - exp(-a*s))/s reads (-1 + exp(-a*s))/s,
        // and -(-1 + exp(-a*s))/s reads (1 - exp(-a*s))/s.
        for (auto& f : num)
            if (make_leading_positive(f)) neg = !neg;
        for (auto& f : den)
            if (make_leading_positive(f)) neg = !neg;
        if (neg) {
            int sums = 0;
            size_t at = 0;
            for (size_t i = 0; i < num.size(); ++i)
                if (is_a<GiNaC::add>(num[i])) ++sums, at = i;
            if (sums == 1) {
                num[at] = negated_sum(num[at]);
                neg = false;
            }
        }
        // a product as a divisor or as the base of a power is wrapped whole: 1/(2*b), (a*b)^(1/3)
        bool paren = (neg && p > in_sum) || p >= in_quotient;
        if (paren) os << (latex() ? "\\left(" : "(");
        if (neg) os << "-";
        // Put I first among the factors.
        std::vector<ex> numf;
        bool has_i = false;
        for (const auto& f : num) {
            if (f.is_equal(GiNaC::I)) has_i = true;
            else numf.push_back(f);
        }
        numf = ordered_factors(numf);
        den = ordered_factors(den); // GiNaC's own order depends on symbol creation order
        if (latex()) print_mul_latex(a, b, has_i, numf, den, os);
        else print_mul_text(a, b, has_i, numf, den, os);
        if (paren) os << (latex() ? "\\right)" : ")");
    }

    void print_mul_text(const numeric& a, const numeric& b, bool has_i, const std::vector<ex>& numf,
                        const std::vector<ex>& den, std::ostream& os) {
        bool wrote = false;
        auto sep = [&]() {
            if (wrote) os << "*";
            wrote = true;
        };
        // A rational times radicals or constants reads best as sqrt(3)/3, 2*sqrt(3)/9, pi/2.
        // ... and so does a rational times a monomial in the parameters: K/2, 3*K^2/4.
        bool constants_only = !numf.empty() && std::all_of(numf.begin(), numf.end(), [](const ex& f) {
            // (not s or t: 2/3*s and 3/5*t stay as the coefficient of a power)
            auto parameter = [](const ex& x) {
                const ex& y = is_function(x, "abs") ? x.op(0) : x; // Abs(K)/2 like K/2
                return is_a<GiNaC::symbol>(y) && !is_named(y, "s") && !is_named(y, "t");
            };
            return is_a<GiNaC::constant>(f) || parameter(f) ||
                   (is_a<GiNaC::power>(f) && (is_a<numeric>(f.op(0)) || is_a<GiNaC::constant>(f.op(0)) ||
                                              f.op(1).is_equal(numeric(1, 2)) ||
                                              (parameter(f.op(0)) && is_a<numeric>(f.op(1)))));
        });
        if (den.empty() && b != 1 && constants_only) {
            if (a != 1) {
                sep();
                print_real(a, os, in_sum);
            }
            if (has_i) {
                sep();
                os << unit();
            }
            for (const auto& f : numf) {
                sep();
                print(f, os, in_product);
            }
            os << "/" << b;
            return;
        }
        if (den.empty()) {
            if (a != 1 || b != 1) {
                sep();
                print_real(a, os, in_sum);
                if (b != 1) os << "/" << b;
            }
        } else if (a != 1) {
            sep();
            print_real(a, os, in_sum);
        }
        if (has_i) {
            sep();
            os << unit();
        }
        for (const auto& f : numf) {
            sep();
            print(f, os, in_product);
        }
        if (!wrote) os << "1";
        if (!den.empty()) {
            std::vector<ex> d = den;
            if (b != 1) d.insert(d.begin(), b);
            os << "/";
            if (d.size() == 1) {
                print(d[0], os, in_quotient);
            } else {
                os << "(";
                bool first = true;
                for (const auto& f : ordered_factors(d)) {
                    if (!first) os << "*";
                    print(f, os, in_product);
                    first = false;
                }
                os << ")";
            }
        }
    }

    void print_mul_latex(const numeric& a, const numeric& b, bool has_i,
                         const std::vector<ex>& numf, const std::vector<ex>& den,
                         std::ostream& os) {
        std::ostringstream top, bottom;
        bool wrote = false;
        if (a != 1 || (numf.empty() && !has_i)) {
            print_real(a, top, in_sum);
            wrote = true;
        }
        if (has_i) {
            top << (wrote ? " " : "") << "j";
            wrote = true;
        }
        bool lone = !den.empty() && numf.size() == 1 && !wrote;
        for (const auto& f : numf) {
            if (wrote) top << (is_a<numeric>(f) ? " \\cdot " : " ");
            print(f, top, lone ? in_sum : in_product);
            wrote = true;
        }
        std::vector<ex> d = den;
        if (b != 1) d.insert(d.begin(), b);
        if (d.empty()) {
            os << top.str();
            return;
        }
        bool firstd = true;
        for (const auto& f : d) {
            if (!firstd) bottom << " ";
            print(f, bottom, d.size() > 1 ? in_product : in_sum);
            firstd = false;
        }
        os << "\\frac{" << top.str() << "}{" << bottom.str() << "}";
    }

    // --- powers --------------------------------------------------------------------
    // base^expo as written (GiNaC is not asked to evaluate it). The base is printed in the
    // power-base context, so a power, a product, a sum, a negative number or a fraction as a
    // base is wrapped: (b^2)^(3/2), never b^2^(3/2), which reads back as b^(2^(3/2)); in
    // LaTeX \left(b^{2}\right)^{\frac{3}{2}}, never the double superscript b^{2}^{...}.
    void print_power(const ex& base, const ex& expo, std::ostream& os, int p) {
        if (expo.is_equal(numeric(1, 2))) {
            os << (latex() ? "\\sqrt{" : "sqrt(");
            print(base, os, in_sum);
            os << (latex() ? "}" : ")");
            return;
        }
        bool paren = p >= in_power; // a power as the base of a power
        if (paren) os << (latex() ? "\\left(" : "(");
        if (is_function(base, "exp") && latex()) {
            // e^{x} as a base: (e^x)^n
            os << "\\left(";
            print(base, os, in_sum);
            os << "\\right)";
        } else {
            print(base, os, in_power);
        }
        if (latex()) {
            os << "^{";
            print(expo, os, in_sum);
            os << "}";
        } else {
            os << "^";
            bool simple = (is_a<numeric>(expo) && ex_to<numeric>(expo).is_nonneg_integer()) ||
                          is_a<GiNaC::symbol>(expo);
            if (simple) print(expo, os, in_power);
            else {
                os << "(";
                print(expo, os, in_sum);
                os << ")";
            }
        }
        if (paren) os << (latex() ? "\\right)" : ")");
    }

    void print_power(const ex& e, std::ostream& os, int p) {
        // The last guard for roots of even powers: (b^2)^(3/2) of a real b is |b|^3
        // (core::even_root_simplified; the engine should not have built it).
        ex g = even_root_simplified(e);
        if (!g.is_equal(e)) {
            print(g, os, p);
            return;
        }
        const ex& expo = e.op(1);
        // A sum to an integer power alone (a term of a sum, a whole result) leads positive
        // too: (s - a)^2 + 4*b^2 and -1/(a - b), whichever sign GiNaC kept in the sum.
        if (is_a<GiNaC::add>(e.op(0)) && is_a<numeric>(expo) && ex_to<numeric>(expo).is_integer()) {
            ex f = e;
            bool flipped = make_leading_positive(f);
            if (!f.is_equal(e) || flipped) {
                bool paren = flipped && p > in_sum;
                if (paren) os << (latex() ? "\\left(" : "(");
                if (flipped) os << "-";
                print_signless_power(f, os, flipped ? in_product : p);
                if (paren) os << (latex() ? "\\right)" : ")");
                return;
            }
        }
        print_signless_power(e, os, p);
    }

    // A power whose base needs no sign change: b^k, or 1/x^n as a one-factor quotient.
    void print_signless_power(const ex& e, std::ostream& os, int p) {
        const ex& expo = e.op(1);
        if (!is_reciprocal(e)) {
            print_power(e.op(0), expo, os, p);
            return;
        }
        // 1/x^n: print as a one-factor product with a denominator.
        ex d = reciprocal(e);
        bool paren = p >= in_quotient;
        if (paren) os << (latex() ? "\\left(" : "(");
        if (latex()) {
            os << "\\frac{1}{";
            print(d, os, in_sum);
            os << "}";
        } else {
            os << "1/";
            print(d, os, in_quotient);
        }
        if (paren) os << (latex() ? "\\right)" : ")");
    }

    // An abstract function (core/abstract_function.h): f(t), F(s + a); its derivatives
    // as SymPy spells them (Derivative(F(s), s), Subs(Derivative(f(t), t), t, 0)) in text,
    // as the course does in LaTeX (dF(s)/ds, f'(0), f^{(4)}(t)).
    void print_abstract(char letter, int order, const ex& at, std::ostream& os) {
        std::string L(1, letter),
            var = std::islower(static_cast<unsigned char>(letter)) ? "t" : "s";
        bool at_var = is_a<GiNaC::symbol>(at) && ex_to<GiNaC::symbol>(at).get_name() == var;
        auto argument = [&] {
            os << (latex() ? "\\left(" : "(");
            print(at, os, in_sum);
            os << (latex() ? "\\right)" : ")");
        };
        if (order == 0) {
            os << L;
            argument();
            return;
        }
        if (!latex()) {
            if (!at_var) os << "Subs(";
            os << "Derivative(" << L << "(" << var << "), " << var;
            if (order > 1) os << ", " << order;
            os << ")";
            if (!at_var) {
                os << ", " << var << ", ";
                print(at, os, in_sum);
                os << ")";
            }
            return;
        }
        if (var == "s" && at_var) {
            std::string d = order == 1 ? "d" : "d^{" + std::to_string(order) + "}";
            std::string ds = order == 1 ? "ds" : "ds^{" + std::to_string(order) + "}";
            os << "\\frac{" << d << L << "(s)}{" << ds << "}";
            return;
        }
        os << L;
        if (order <= 3)
            os << std::string(order, '\'');
        else
            os << "^{(" << order << ")}";
        argument();
    }

    // --- functions -----------------------------------------------------------------
    void print_function(const ex& e, std::ostream& os) {
        const auto& f = ex_to<GiNaC::function>(e);
        std::string name = f.get_name();
        int order = 0;
        char letter = 0;
        if (is_abstract_function(e, &letter, &order)) {
            print_abstract(letter, order, e.op(2), os);
            return;
        }
        if (is_dirac_delta(e, &order)) {
            if (latex()) {
                os << "\\delta";
                if (order == 1) os << "'";
                else if (order == 2) os << "''";
                else if (order > 2) os << "^{(" << order << ")}";
                os << "\\left(";
                print(e.op(0), os, in_sum);
                os << "\\right)";
            } else {
                os << "DiracDelta(";
                print(e.op(0), os, in_sum);
                if (order != 0) os << ", " << order;
                os << ")";
            }
            return;
        }
        std::vector<ex> args(e.begin(), e.end());
        if (name == "abs" && is_a<GiNaC::add>(args[0])) {
            // |b - a|, not |-a + b|: the sign inside that reads first
            if (leads_negative(args[0])) args[0] = negated_sum(args[0]);
        }
        if (latex()) {
            if (name == "exp") {
                os << "e^{";
                print(args[0], os, in_sum);
                os << "}";
                return;
            }
            if (name == "step") {
                os << "u\\left(";
                print(args[0], os, in_sum);
                os << "\\right)";
                return;
            }
            if (name == "abs") {
                os << "\\left|";
                print(args[0], os, in_sum);
                os << "\\right|";
                return;
            }
            static const std::map<std::string, std::string> known = {
                {"sin", "\\sin"},   {"cos", "\\cos"},   {"tan", "\\tan"},       {"sinh", "\\sinh"},
                {"cosh", "\\cosh"}, {"tanh", "\\tanh"}, {"acos", "\\arccos"},   {"asin", "\\arcsin"},
                {"atan", "\\arctan"}, {"log", "\\ln"}};
            auto it = known.find(name);
            os << (it != known.end() ? it->second : "\\operatorname{" + name + "}") << "\\left(";
        } else {
            if (name == "step") name = "Heaviside";
            else if (name == "abs") name = "Abs";
            os << name << "(";
        }
        for (size_t i = 0; i < args.size(); ++i) {
            if (i) os << ", ";
            print(args[i], os, in_sum);
        }
        os << (latex() ? "\\right)" : ")");
    }

    // --- dispatch ------------------------------------------------------------------
    void print(const ex& e, std::ostream& os, int p) {
        if (is_a<numeric>(e)) {
            print_numeric(ex_to<numeric>(e), os, p);
        } else if (is_a<GiNaC::symbol>(e)) {
            const std::string& n = ex_to<GiNaC::symbol>(e).get_name();
            os << (latex() ? latex_name(n) : n);
        } else if (is_a<GiNaC::constant>(e)) {
            if (e.is_equal(GiNaC::Pi)) os << (latex() ? "\\pi" : "pi");
            else os << e;
        } else if (is_a<GiNaC::add>(e)) {
            print_add(e, os, p);
        } else if (is_a<GiNaC::mul>(e)) {
            print_mul(e, os, p);
        } else if (is_a<GiNaC::power>(e)) {
            print_power(e, os, p);
        } else if (is_a<GiNaC::function>(e)) {
            print_function(e, os);
        } else if (is_a<GiNaC::relational>(e)) {
            const auto& r = ex_to<GiNaC::relational>(e);
            print(r.lhs(), os, in_sum);
            static const char* text_ops[] = {" == ", " != ", " < ", " <= ", " > ", " >= "};
            static const char* latex_ops[] = {" = ", " \\neq ", " < ", " \\leq ", " > ", " \\geq "};
            int k = r.info(GiNaC::info_flags::relation_equal)           ? 0
                    : r.info(GiNaC::info_flags::relation_not_equal)     ? 1
                    : r.info(GiNaC::info_flags::relation_less)          ? 2
                    : r.info(GiNaC::info_flags::relation_less_or_equal) ? 3
                    : r.info(GiNaC::info_flags::relation_greater)       ? 4
                                                                        : 5;
            os << (latex() ? latex_ops[k] : text_ops[k]);
            print(r.rhs(), os, in_sum);
        } else {
            if (latex()) e.print(GiNaC::print_latex(os));
            else os << e;
        }
    }
};

} // namespace

std::string to_text(const ex& e) { return printer(style::text).run(e); }

text_session::text_session() : memo_(std::make_shared<print_memo>()) {}
text_session::~text_session() = default;
std::string text_session::operator()(const ex& e) { return printer(style::text, memo_).run(e); }
std::string to_display(const ex& e) { return printer(style::display).run(e); }
std::string to_latex(const ex& e) { return printer(style::latex).run(e); }
std::vector<ex> terms_in_print_order(const ex& e) { return printer(style::text).terms_of(e); }
std::string power_text(const ex& base, const ex& expo) { return printer(style::text).run_power(base, expo); }
std::string power_latex(const ex& base, const ex& expo) { return printer(style::latex).run_power(base, expo); }

// Does the text hold `c` outside every pair of parentheses?
static bool has_top_level(const std::string& t, char c) {
    int depth = 0;
    for (char x : t) {
        if (x == '(') ++depth;
        else if (x == ')') --depth;
        else if (x == c && depth == 0) return true;
    }
    return false;
}

std::string fraction_text(const ex& num, const ex& den, bool display) {
    auto text = [display](const ex& e) { return display ? to_display(e) : to_text(e); };
    if (den.is_equal(1)) return text(num);
    // decided on the printed form, not on GiNaC's structure: the same coefficient may be
    // held as (a - b)^(-1) or as a product, and must print alike
    auto wrap = [&text](const ex& e, bool strict) {
        std::string t = text(e);
        bool plain_top = t[0] != '-' && !has_top_level(t, '/') && !has_top_level(t, '+') && !has_top_level(t, ' ');
        bool simple = is_a<GiNaC::symbol>(e) || (is_a<numeric>(e) && ex_to<numeric>(e).is_pos_integer()) ||
                      (!strict && (is_a<GiNaC::power>(e) || is_a<GiNaC::function>(e) || is_a<GiNaC::mul>(e)) && plain_top) ||
                      // a divisor: a power or a call binds tighter than / ((s + 1)^2, exp(s))
                      (strict && (is_a<GiNaC::power>(e) || is_a<GiNaC::function>(e)) && plain_top && !has_top_level(t, '*'));
        return simple ? t : "(" + t + ")";
    };
    return wrap(num, false) + "/" + wrap(den, true);
}

std::string fraction_latex(const ex& num, const ex& den) {
    if (den.is_equal(1)) return to_latex(num);
    return "\\frac{" + to_latex(num) + "}{" + to_latex(den) + "}";
}

std::string latex_name(const std::string& name) {
    // x', x'': the name typeset, its primes as primes
    if (size_t q = name.find('\''); q != std::string::npos && q > 0 && name.find_first_not_of('\'', q) == std::string::npos)
        return latex_name(name.substr(0, q)) + name.substr(q);
    static const char* greek[] = {"alpha", "beta",  "gamma",   "delta", "epsilon", "zeta",
                                  "eta",   "theta", "iota",    "kappa", "lambda",  "mu",
                                  "nu",    "xi",    "rho",     "sigma", "tau",     "upsilon",
                                  "phi",   "chi",   "psi",     "omega", "Gamma",   "Delta",
                                  "Theta", "Lambda", "Xi",     "Sigma", "Phi",     "Psi",
                                  "Omega", "varepsilon"};
    auto greek_of = [&](const std::string& n) -> std::string {
        if (n == "epsilon") return "\\varepsilon"; // the course's epsilon, as in its prose
        for (const char* g : greek)
            if (n == g) return std::string("\\") + g;
        return "";
    };
    if (auto g = greek_of(name); !g.empty()) return g;
    // Split a subscript: trailing digits (K1, T12), or w<sub> (wn, wd, w0).
    size_t split = name.size();
    while (split > 0 && std::isdigit(static_cast<unsigned char>(name[split - 1]))) --split;
    std::string head = name.substr(0, split), sub = name.substr(split);
    if (sub.empty() && name.size() >= 2 && name[0] == 'w' && name.size() <= 3) {
        head = "w";
        sub = name.substr(1);
    } else if (sub.empty() && name.size() == 2 && std::isupper(static_cast<unsigned char>(name[0])) &&
               std::islower(static_cast<unsigned char>(name[1]))) {
        head = name.substr(0, 1); // Kp -> K_p
        sub = name.substr(1);
    } else if (sub.empty()) {
        // zeta1-like names were handled by the digit split; a plain word stays upright.
        if (name.size() == 1) return name;
        if (auto g = greek_of(name); !g.empty()) return g;
        size_t us = name.find('_');
        if (us != std::string::npos && us > 0)
            return latex_name(name.substr(0, us)) + "_{" + name.substr(us + 1) + "}";
        return "\\mathrm{" + name + "}";
    }
    std::string h = head == "w" ? "\\omega" : greek_of(head);
    if (h.empty()) h = head.size() == 1 ? head : "\\mathrm{" + head + "}";
    if (head.empty()) return name;
    return h + "_{" + sub + "}";
}

std::string latex_text_escape(const std::string& t) {
    std::string out;
    for (char c : t) {
        if (c == '^')
            out += "\\^{}";
        else if (c == '_' || c == '&' || c == '%' || c == '#' || c == '$')
            out += std::string("\\") + c;
        else
            out += c;
    }
    return out;
}

} // namespace sdomain::core
