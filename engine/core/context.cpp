#include "core/context.h"

#include "core/errors.h"
#include "core/limits.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace sdomain::core {

namespace {
const std::set<std::string>& reserved_names() {
    static const std::set<std::string> names = {
        "s",    "t",    "I",     "j",    "pi",   "oo",    "exp",       "sin",        "cos",
        "tan",  "sinh", "cosh",  "tanh", "sqrt",  "acos",      "asin",       "atan",
        "log",  "ln",   "abs",   "Abs",  "Heaviside", "DiracDelta", "feedback", "series",
        "parallel", "diff"};
    return names;
}
} // namespace

context::context() : s_("s"), t_("t") {
    by_name_.emplace("s", s_);
    by_name_.emplace("t", t_);
}

bool context::is_reserved(const std::string& name) { return reserved_names().count(name) > 0; }

GiNaC::ex context::parameter(const std::string& name, int column) {
    auto it = by_name_.find(name);
    if (it != by_name_.end()) {
        if (name == "s" || name == "t")
            throw input_error("'" + name + "' is reserved and cannot be a parameter", column);
        return it->second;
    }
    if (is_reserved(name))
        throw input_error("'" + name + "' is reserved and cannot be a parameter", column);
    static const std::set<std::string> not_numbers = {"nan", "NaN", "NAN", "inf", "Inf",
                                                      "INF", "infinity", "Infinity"};
    if (not_numbers.count(name))
        throw input_error("'" + name + "' is not a value: sdomain computes with exact numbers and "
                          "parameters", column);
    bool ident = !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
    for (char ch : name)
        ident = ident && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_');
    if (!ident) throw input_error("'" + name + "' is not a name (a letter, then letters, digits or _)", column);
    if (static_cast<int>(params_.size()) >= limits().parameters)
        throw unsupported_error("more than " + std::to_string(limits().parameters) + " parameters" +
                                    raise_hint("parameters"),
                                column);
    GiNaC::ex sym = GiNaC::realsymbol(name);
    by_name_.emplace(name, sym);
    params_.push_back(sym);
    return sym;
}


std::optional<GiNaC::ex> context::find(const std::string& name) const {
    auto it = by_name_.find(name);
    if (it == by_name_.end()) return std::nullopt;
    return it->second;
}

bool context::is_parameter(const GiNaC::ex& e) const {
    return std::any_of(params_.begin(), params_.end(),
                       [&](const GiNaC::ex& p) { return p.is_equal(e); });
}

std::vector<GiNaC::ex> context::parameters_in(const GiNaC::ex& e) const {
    std::vector<GiNaC::ex> out;
    for (const auto& p : params_)
        if (e.has(p)) out.push_back(p);
    std::sort(out.begin(), out.end(), [](const GiNaC::ex& a, const GiNaC::ex& b) {
        return natural_less(GiNaC::ex_to<GiNaC::symbol>(a).get_name(),
                            GiNaC::ex_to<GiNaC::symbol>(b).get_name());
    });
    return out;
}

void context::add_assumption(assumption a) {
    // A bound on a single parameter: c*p + d REL 0 with numbers c != 0, d.
    const GiNaC::ex& e = a.expr;
    for (const auto& p : params_) {
        if (!e.has(p)) continue;
        GiNaC::ex c = e.coeff(p, 1), d = e.coeff(p, 0);
        if (e.degree(p) != 1 || !GiNaC::is_a<GiNaC::numeric>(c) ||
            !GiNaC::is_a<GiNaC::numeric>(d) || !GiNaC::ex_to<GiNaC::numeric>(c).is_real() ||
            !GiNaC::ex_to<GiNaC::numeric>(d).is_real())
            break;
        GiNaC::numeric cn = GiNaC::ex_to<GiNaC::numeric>(c), dn = GiNaC::ex_to<GiNaC::numeric>(d);
        GiNaC::numeric at = -dn / cn; // p REL' at
        relation r = a.rel;
        if (cn.is_negative()) {
            switch (r) {
            case relation::lt: r = relation::gt; break;
            case relation::le: r = relation::ge; break;
            case relation::gt: r = relation::lt; break;
            case relation::ge: r = relation::le; break;
            default: break;
            }
        }
        bounds& b = bounds_[GiNaC::ex_to<GiNaC::symbol>(p).get_name()];
        auto raise_lower = [&](const GiNaC::numeric& v, bool open) {
            if (!b.lower || v > *b.lower || (v == *b.lower && open)) {
                b.lower = v;
                b.lower_open = open;
            }
        };
        auto lower_upper = [&](const GiNaC::numeric& v, bool open) {
            if (!b.upper || v < *b.upper || (v == *b.upper && open)) {
                b.upper = v;
                b.upper_open = open;
            }
        };
        switch (r) {
        case relation::gt: raise_lower(at, true); break;
        case relation::ge: raise_lower(at, false); break;
        case relation::lt: lower_upper(at, true); break;
        case relation::le: lower_upper(at, false); break;
        case relation::eq:
            raise_lower(at, false);
            lower_upper(at, false);
            break;
        case relation::ne:
            if (at.is_zero()) b.nonzero = true;
            break;
        }
        if (b.lower && b.upper &&
            (*b.lower > *b.upper || (*b.lower == *b.upper && (b.lower_open || b.upper_open))))
            throw input_error("contradictory assumptions on " +
                              GiNaC::ex_to<GiNaC::symbol>(p).get_name() + ": '" + a.text + "'");
        break;
    }
    assumptions_.push_back(std::move(a));
}

bounds context::bounds_of(const GiNaC::ex& param) const {
    if (!GiNaC::is_a<GiNaC::symbol>(param)) return {};
    auto it = bounds_.find(GiNaC::ex_to<GiNaC::symbol>(param).get_name());
    if (it == bounds_.end()) return {};
    bounds b = it->second;
    if ((b.lower && (*b.lower > 0 || (b.lower->is_zero() && b.lower_open))) ||
        (b.upper && (*b.upper < 0 || (b.upper->is_zero() && b.upper_open))))
        b.nonzero = true;
    return b;
}

std::optional<GiNaC::ex> irrational_parameter_part(const GiNaC::ex& e, const context& ctx) {
    if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e) ||
        GiNaC::is_a<GiNaC::constant>(e))
        return std::nullopt;
    auto has_parameter = [&](const GiNaC::ex& x) { return !ctx.parameters_in(x).empty(); };
    if (GiNaC::is_a<GiNaC::power>(e)) {
        const GiNaC::ex &b = e.op(0), &x = e.op(1);
        bool integer =
            GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_integer();
        if (has_parameter(x) || (!integer && has_parameter(b))) return e;
        return irrational_parameter_part(b, ctx);
    }
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        for (size_t i = 0; i < e.nops(); ++i)
            if (auto p = irrational_parameter_part(e.op(i), ctx)) return p;
        return std::nullopt;
    }
    if (has_parameter(e)) return e; // a function of a parameter
    return std::nullopt;
}

bool natural_less(const std::string& a, const std::string& b) {
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) &&
            std::isdigit(static_cast<unsigned char>(b[j]))) {
            size_t i2 = i, j2 = j;
            while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
            while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
            std::string na = a.substr(i, i2 - i), nb = b.substr(j, j2 - j);
            while (na.size() > 1 && na[0] == '0') na.erase(0, 1);
            while (nb.size() > 1 && nb[0] == '0') nb.erase(0, 1);
            if (na.size() != nb.size()) return na.size() < nb.size();
            if (na != nb) return na < nb;
            i = i2;
            j = j2;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

} // namespace sdomain::core
