#include "blocks/diagram.h"

namespace sdomain::blocks {

using GiNaC::ex;

int diagram::find(const std::string& name) const {
    for (size_t i = 0; i < signals.size(); ++i)
        if (signals[i].name == name) return static_cast<int>(i);
    return -1;
}

linear_form diagram::equation(int i) const {
    linear_form f;
    for (const auto& b : branches)
        if (b.to == i) add_term(f, b.from, b.gain);
    return f;
}

std::vector<int> diagram::into(int i) const {
    std::vector<int> v;
    for (size_t k = 0; k < branches.size(); ++k)
        if (branches[k].to == i) v.push_back(static_cast<int>(k));
    return v;
}

std::vector<int> diagram::out_of(int i) const {
    std::vector<int> v;
    for (size_t k = 0; k < branches.size(); ++k)
        if (branches[k].from == i) v.push_back(static_cast<int>(k));
    return v;
}

void add_term(linear_form& f, int signal, const ex& coeff) {
    if (coeff.is_zero()) return;
    for (auto& t : f)
        if (t.signal == signal) {
            t.coeff = t.coeff + coeff;
            return;
        }
    f.push_back({signal, coeff});
}

linear_form normalized(const linear_form& f) {
    linear_form out;
    for (const auto& t : f) {
        ex c = GiNaC::normal(t.coeff);
        if (!c.is_zero()) out.push_back({t.signal, c});
    }
    return out;
}

ex to_expr(const linear_form& f, const diagram& d) {
    ex e = 0;
    for (const auto& t : f) e += t.coeff * d.signals[t.signal].sym;
    return e;
}

} // namespace sdomain::blocks
