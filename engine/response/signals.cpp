#include "response/signals.h"

#include "core/delta.h"
#include "core/errors.h"
#include "core/parser.h"
#include "core/print.h"
#include "laplace/forward.h"

#include <algorithm>
#include <cctype>

namespace sdomain::response {

using GiNaC::ex;

namespace {

std::string trimmed(const std::string& s) {
    size_t a = 0, b = s.size();
    while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
    while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
    return s.substr(a, b - a);
}

bool named_signal(const std::string& name, const ex& t, ex& r) {
    if (name == "step")
        r = GiNaC::step(t);
    else if (name == "impulse")
        r = core::dirac_delta(t);
    else if (name == "ramp")
        r = t;
    else if (name == "parabola")
        r = GiNaC::pow(t, 2) / 2;
    else
        return false;
    return true;
}

} // namespace

input_signal read_input(const std::string& text, core::context& ctx, int column_offset) {
    input_signal in;
    in.text = text;
    const ex& t = ctx.t();
    const ex& s = ctx.s();
    std::string name = trimmed(text);
    ex r;
    if (named_signal(name, t, r)) {
        in.name = name;
        in.standard = true;
        in.r_t = name == "step" ? ex(1) : r;
        in.R_s = name == "step"      ? 1 / s
                 : name == "impulse" ? ex(1)
                 : name == "ramp"    ? GiNaC::pow(s, -2)
                                     : GiNaC::pow(s, -3);
        return in;
    }
    in.name = "expression";
    core::parse_options opt;
    opt.where = core::domain::t_domain;
    opt.column_offset = column_offset;
    opt.on_name = [&](const std::string& n, int, ex& result) { return named_signal(n, t, result); };
    opt.on_function = [&](const std::string& n, const std::vector<ex>& args, int, ex& result) {
        return laplace::time_function_hook(n, args, ctx, result);
    };
    ex value = core::parse(text, ctx, opt).value;
    if (!value.has(t)) {
        // a name that is not a signal became a parameter: say which
        for (const auto& p : ctx.parameters_in(value)) {
            std::string pn = core::to_text(p);
            size_t at = text.find(pn);
            throw input_error("unknown input '" + pn +
                                  "': use step, impulse, ramp, parabola or an expression in t "
                                  "(e.g. 2*t, sin(3*t), 1 - exp(-t))",
                              column_offset + static_cast<int>(at == std::string::npos ? 0 : at) +
                                  1);
        }
        throw input_error("the input '" + name +
                              "' is not a function of t: use step, impulse, ramp, parabola or an "
                              "expression in t (a constant A is A*step)",
                          column_offset + 1);
    }
    in.r_t = value;
    laplace::forward_result f =
        laplace::laplace_transform(value, ctx, laplace::builtin_rules(), false);
    if (!f.has_result)
        throw unsupported_error("the transform of the input " + core::to_text(value) +
                                " depends on the parameters (" + f.cases.front().condition +
                                " or not); add --assume");
    in.R_s = f.combined;
    return in;
}

} // namespace sdomain::response
