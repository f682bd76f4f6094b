#include "core/abstract_function.h"

#include "core/context.h"
#include "core/errors.h"

#include <cctype>

namespace sdomain::core {

DECLARE_FUNCTION_3P(sdomain_abstract_fn)

namespace {

// d/dx of the n-th derivative at x is the (n+1)-th; the letter and the order are indices.
GiNaC::ex abstract_fn_deriv(const GiNaC::ex& letter, const GiNaC::ex& n, const GiNaC::ex& x,
                            unsigned param) {
    if (param == 2) return sdomain_abstract_fn(letter, n + 1, x).hold();
    (void)x;
    return 0;
}

} // namespace

REGISTER_FUNCTION(sdomain_abstract_fn, derivative_func(abstract_fn_deriv))

GiNaC::ex abstract_function(char letter, int order, const GiNaC::ex& x) {
    return sdomain_abstract_fn(GiNaC::numeric(static_cast<int>(letter)), GiNaC::numeric(order), x)
        .hold();
}

bool is_abstract_function(const GiNaC::ex& e, char* letter, int* order) {
    if (!GiNaC::is_a<GiNaC::function>(e) ||
        GiNaC::ex_to<GiNaC::function>(e).get_serial() != sdomain_abstract_fn_SERIAL::serial)
        return false;
    if (letter) *letter = static_cast<char>(GiNaC::ex_to<GiNaC::numeric>(e.op(0)).to_int());
    if (order) *order = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_int();
    return true;
}

bool has_abstract_function(const GiNaC::ex& e) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (is_abstract_function(*it)) return true;
    return false;
}

std::string abstract_letters(const GiNaC::ex& e) {
    std::string out;
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
        char c = 0;
        if (is_abstract_function(*it, &c) && out.find(c) == std::string::npos) out += c;
    }
    return out;
}

namespace {

// Capitals SymPy's sympify reads as something else (E = e, I = j, N(...) evaluates, O is
// the order symbol, Q the assumptions, S sympify itself), s and t, and u: u(t) is the unit
// step in the course (and in sdomain's LaTeX): no abstract function.
bool taken_letter(char c) {
    return std::string("EINOQSTUeinoqstu").find(c) != std::string::npos;
}

} // namespace

bool is_time_function_letter(const std::string& name) {
    return name.size() == 1 && std::islower(static_cast<unsigned char>(name[0])) &&
           !taken_letter(name[0]);
}

bool is_transform_letter(const std::string& name) {
    return name.size() == 1 && std::isupper(static_cast<unsigned char>(name[0])) &&
           !taken_letter(name[0]);
}

namespace {

std::string other_case(const std::string& letter) {
    char c = letter[0];
    return std::string(1, static_cast<char>(std::islower(static_cast<unsigned char>(c))
                                                ? std::toupper(static_cast<unsigned char>(c))
                                                : std::tolower(static_cast<unsigned char>(c))));
}

int int_order(const GiNaC::ex& n, int column) {
    if (!GiNaC::is_a<GiNaC::numeric>(n) || !GiNaC::ex_to<GiNaC::numeric>(n).is_nonneg_integer() ||
        GiNaC::ex_to<GiNaC::numeric>(n) > 100)
        throw input_error("Derivative(A(x), x, n): n must be an integer 0..100", column);
    return GiNaC::ex_to<GiNaC::numeric>(n).to_int();
}

} // namespace

bool abstract_function_reader::on_function(const std::string& name,
                                           const std::vector<GiNaC::ex>& args, int column,
                                           const context& ctx, GiNaC::ex& result) {
    if (name == "Derivative" && (args.size() == 2 || args.size() == 3) &&
        GiNaC::is_a<GiNaC::symbol>(args[1])) {
        int n = args.size() == 3 ? int_order(args[2], column) : 1;
        result = GiNaC::diff(args[0], GiNaC::ex_to<GiNaC::symbol>(args[1]), n);
        return true;
    }
    if (name == "Subs" && args.size() == 3 && GiNaC::is_a<GiNaC::symbol>(args[1])) {
        result = args[0].subs(args[1] == args[2]);
        return true;
    }
    bool time = is_time_function_letter(name), transform = is_transform_letter(name);
    if (name == "u" && args.size() == 1)
        throw input_error("u(t) is the unit step: write Heaviside(t - a); an abstract function "
                          "is another small letter, g(t)",
                          column);
    if (name.size() == 1 && taken_letter(name[0]) && name != "s" && name != "t" && args.size() == 1)
        throw input_error("'" + name + "' cannot name an abstract function: its transform " +
                              std::string(1, static_cast<char>(std::toupper(
                                                 static_cast<unsigned char>(name[0])))) +
                              " means something else to SymPy (E, I, N, O, Q, S are taken); use "
                              "another letter",
                          column);
    if (!time && !transform) return false;
    if (transform && time_only_)
        throw input_error("'" + name +
                              "' is a capital letter: it names a transform, a function of "
                              "s; an abstract function of t is a small letter (" +
                              other_case(name) + "(t))",
                          column);
    if (args.size() != 1)
        throw input_error("the abstract function " + name + " takes one argument, not " +
                              std::to_string(args.size()),
                          column);
    if (ctx.find(name) && ctx.is_parameter(*ctx.find(name)))
        throw input_error("'" + name + "' is used both as a parameter and as a function " + name +
                              "(...)",
                          column);
    if (time && ctx.find(other_case(name)) && ctx.is_parameter(*ctx.find(other_case(name))))
        throw input_error("'" + other_case(name) + "' names the transform of " + name +
                              "(t); it cannot also be a parameter",
                          column);
    if (letters_.find(name[0]) == std::string::npos) letters_ += name[0];
    result = abstract_function(name[0], 0, args[0]);
    return true;
}

void abstract_function_reader::on_name(const std::string& name, int column) const {
    if (name.size() != 1) return;
    if (letters_.find(name[0]) != std::string::npos)
        throw input_error("'" + name + "' is used both as a function " + name +
                              "(...) and as a parameter",
                          column);
    std::string other = other_case(name);
    if (is_transform_letter(name) && letters_.find(other[0]) != std::string::npos)
        throw input_error("'" + name + "' names the transform of " + other +
                              "(t); it cannot also be a parameter",
                          column);
}

} // namespace sdomain::core
