#include "core/numeric_eval.h"

#include "core/expr_util.h"

#include <cmath>
#include <string>

namespace sdomain::core {

struct compiled_function::node {
    enum kind { constant, variable, sum, product, power, unary } k;
    double value = 0;
    double (*fn)(double) = nullptr;
    std::vector<int> args;
};

namespace {

using GiNaC::ex;
using node = compiled_function::node;

double heaviside(double x) {
    return x > 0 ? 1.0 : (x < 0 ? 0.0 : 0.5);
}

double (*unary_fn(const std::string& name))(double) {
    if (name == "exp") return [](double x) { return std::exp(x); };
    if (name == "log") return [](double x) { return std::log(x); };
    if (name == "sin") return [](double x) { return std::sin(x); };
    if (name == "cos") return [](double x) { return std::cos(x); };
    if (name == "tan") return [](double x) { return std::tan(x); };
    if (name == "sinh") return [](double x) { return std::sinh(x); };
    if (name == "cosh") return [](double x) { return std::cosh(x); };
    if (name == "tanh") return [](double x) { return std::tanh(x); };
    if (name == "abs") return [](double x) { return std::fabs(x); };
    if (name == "step") return heaviside;
    return nullptr;
}

// Appends e's node to `out` and returns its index, or -1 when e cannot be compiled.
int build(const ex& e, const ex& var, std::vector<node>& out) {
    if (!e.has(var)) {
        if (has_symbol(e)) return -1;
        ex v = GiNaC::evalf(e);
        if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
            return -1;
        out.push_back({node::constant, GiNaC::ex_to<GiNaC::numeric>(v).to_double(), nullptr, {}});
        return static_cast<int>(out.size()) - 1;
    }
    if (e.is_equal(var)) {
        out.push_back({node::variable, 0, nullptr, {}});
        return static_cast<int>(out.size()) - 1;
    }
    node n{node::constant, 0, nullptr, {}};
    if (GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e)) {
        n.k = GiNaC::is_a<GiNaC::add>(e) ? node::sum : node::product;
        for (size_t i = 0; i < e.nops(); ++i) {
            int a = build(e.op(i), var, out);
            if (a < 0) return -1;
            n.args.push_back(a);
        }
    } else if (GiNaC::is_a<GiNaC::power>(e)) {
        n.k = node::power;
        for (size_t i = 0; i < 2; ++i) {
            int a = build(e.op(i), var, out);
            if (a < 0) return -1;
            n.args.push_back(a);
        }
    } else if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
        n.k = node::unary;
        n.fn = unary_fn(GiNaC::ex_to<GiNaC::function>(e).get_name());
        if (!n.fn) return -1;
        int a = build(e.op(0), var, out);
        if (a < 0) return -1;
        n.args.push_back(a);
    } else {
        return -1;
    }
    out.push_back(std::move(n));
    return static_cast<int>(out.size()) - 1;
}

double eval(const std::vector<node>& nodes, int i, double x) {
    const node& n = nodes[static_cast<size_t>(i)];
    switch (n.k) {
    case node::constant:
        return n.value;
    case node::variable:
        return x;
    case node::sum: {
        double r = 0;
        for (int a : n.args) r += eval(nodes, a, x);
        return r;
    }
    case node::product: {
        double r = 1;
        for (int a : n.args) r *= eval(nodes, a, x);
        return r;
    }
    case node::power: {
        double b = eval(nodes, n.args[0], x), p = eval(nodes, n.args[1], x);
        if (p == std::floor(p) && std::fabs(p) < 64) {
            double r = 1, q = b;
            long k = static_cast<long>(std::fabs(p));
            while (k) {
                if (k & 1) r *= q;
                q *= q;
                k >>= 1;
            }
            return p < 0 ? 1 / r : r;
        }
        return std::pow(b, p);
    }
    case node::unary:
        return n.fn(eval(nodes, n.args[0], x));
    }
    return 0;
}

} // namespace

double compiled_function::operator()(double x) const {
    return eval(*nodes_, static_cast<int>(nodes_->size()) - 1, x);
}

std::optional<compiled_function> compile_function(const ex& e, const ex& var) {
    auto nodes = std::make_shared<std::vector<node>>();
    if (build(e, var, *nodes) < 0) return std::nullopt;
    compiled_function f;
    f.nodes_ = nodes;
    return f;
}

} // namespace sdomain::core
