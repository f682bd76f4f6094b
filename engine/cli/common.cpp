#include "cli/common.h"

#include "core/assumptions.h"
#include "core/errors.h"

#include <cctype>

#include <ostream>
#include <stdexcept>

namespace sdomain::cli {

GiNaC::ex parse_argument(const std::string& text, core::context& ctx,
                         const core::parse_options& opt, std::vector<std::string>* notes,
                         const std::string& what, std::vector<core::cancellation>* cancellations) {
    try {
        core::parse_options o = opt;
        o.track_cancellations = cancellations != nullptr;
        core::parsed p = core::parse(text, ctx, o);
        if (notes) notes->insert(notes->end(), p.notes.begin(), p.notes.end());
        if (cancellations) {
            cancellations->insert(cancellations->end(), p.cancellations.begin(),
                                  p.cancellations.end());
            if (!p.cancellations_complete && notes)
                notes->push_back((what.empty() ? std::string() : what + ": ") +
                                 "the expression is too large to check every product for "
                                 "pole-zero cancellations (hidden modes)");
        }
        return p.value;
    } catch (const parse_error& e) {
        if (what.empty()) throw;
        throw parse_error(what + ": " + e.what(), e.column());
    } catch (const input_error& e) {
        if (what.empty()) throw;
        throw input_error(what + ": " + e.what(), e.column());
    }
}

namespace {
// An assumption that is a bare name (or ends in one, "0<K" is whole but "K" is not) is
// what the shell leaves of an unquoted --assume K>0: it took "> 0" as a redirect into a
// file named 0.
std::string redirect_hint(const std::string& a) {
    bool bare = !a.empty() && a.find_first_of("<>=!") == std::string::npos;
    for (char c : a) bare = bare && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!bare) return "";
    return " (did the shell take > as a redirect? quote it: --assume \"" + a + ">0\")";
}
} // namespace

void apply_assumptions(const invocation& inv, core::context& ctx) {
    for (const auto& a : inv.assumptions) {
        try {
            core::add_assumption(ctx, a);
        } catch (const input_error& e) {
            throw input_error(std::string("--assume ") + a + ": " + e.what() + redirect_hint(a),
                              e.column());
        }
    }
}

response::input_signal read_input_option(const std::string& text, core::context& ctx) {
    try {
        return response::read_input(text, ctx);
    } catch (const parse_error& e) {
        throw parse_error(std::string("--input: ") + e.what(), e.column());
    } catch (const input_error& e) {
        throw input_error(std::string("--input: ") + e.what(), e.column());
    }
}

core::parse_options transfer_function_options() {
    core::parse_options opt;
    opt.where = core::domain::s_domain;
    opt.rational_in_s = true;
    opt.allow_delay = true;
    return opt;
}

void reserve_routh_epsilon(core::parse_options& opt) {
    opt.on_name = [](const std::string& name, int column, GiNaC::ex&) -> bool {
        if (name == "epsilon")
            throw input_error("'epsilon' is reserved for the epsilon of the Routh array", column);
        return false;
    };
}

int emit(const invocation& inv, const std::string& text, const core::verification& check) {
    *inv.os << text;
    if (inv.verify && check.done && !check.passed)
        throw std::logic_error("--verify failed: " + check.what + " (largest error " +
                               std::to_string(check.max_error) + ")");
    return 0;
}

} // namespace sdomain::cli

namespace sdomain::cli {

void substitute_values(core::context& ctx,
                       const std::vector<std::pair<std::string, std::string>>& values,
                       std::vector<GiNaC::ex*> es, const std::string& what) {
    GiNaC::exmap subs;
    for (const auto& [name, value] : values) {
        if (name == "s") throw input_error(what + ": s is the Laplace variable, not a parameter");
        auto sym = ctx.find(name);
        bool occurs = false;
        if (sym)
            for (GiNaC::ex* e : es) occurs = occurs || e->has(*sym);
        if (!sym || !occurs)
            throw input_error(what + ": the parameter '" + name + "' does not occur in the system");
        core::parse_options po;
        po.where = core::domain::constants;
        subs[*sym] = parse_argument(value, ctx, po, nullptr, what);
    }
    if (subs.empty()) return;
    for (GiNaC::ex* e : es) *e = e->subs(subs);
}

void apply_subs(const invocation& inv, core::context& ctx, std::vector<GiNaC::ex*> es) {
    std::vector<std::pair<std::string, std::string>> values;
    for (const auto& text : inv.all("subs")) {
        auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0)
            throw input_error("--subs: NAME=VALUE expected, not '" + text + "'");
        std::string name = text.substr(0, eq);
        name.erase(0, name.find_first_not_of(" \t"));
        name.erase(name.find_last_not_of(" \t") + 1);
        values.emplace_back(name, text.substr(eq + 1));
    }
    substitute_values(ctx, values, std::move(es), "--subs");
}

void read_open_loop(invocation& inv, core::context& ctx, GiNaC::ex& g, GiNaC::ex& h,
                    std::vector<std::string>& notes, const std::string& sampled) {
    g = parse_argument(inv.args[0], ctx, transfer_function_options(), &notes);
    h = 1;
    if (inv.has("H"))
        h = parse_argument(inv.value("H"), ctx, transfer_function_options(), &notes, "--H");
    apply_subs(inv, ctx, {&g, &h});
    apply_assumptions(inv, ctx);
    if (inv.out.fmt == render::format::csv)
        throw input_error(inv.command->name + " has no sampled data: use " + sampled +
                          " --format csv");
}

} // namespace sdomain::cli
