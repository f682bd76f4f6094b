#include "blocks/show.h"

#include "core/print.h"

namespace sdomain::blocks {

using GiNaC::ex;
using GiNaC::is_a;

bool prints_negative(const ex& c) {
    if (is_a<GiNaC::numeric>(c)) {
        const GiNaC::numeric& n = GiNaC::ex_to<GiNaC::numeric>(c);
        return n.is_real() && n.is_negative();
    }
    // a product's sign is the printer's: it gathers the signs of the sums inside it
    // (-G/(-1 - G*H) prints as G/(1 + G*H))
    if (is_a<GiNaC::mul>(c)) return core::to_text(c).rfind('-', 0) == 0;
    if (is_a<GiNaC::add>(c)) {
        for (const auto& t : c)
            if (!prints_negative(t)) return false;
        return true; // -G1 - H2 prints as -(G1 + H2)
    }
    return false;
}

namespace {

bool has_negative_constant(const ex& sum) {
    for (const auto& t : sum)
        if (is_a<GiNaC::numeric>(t)) return GiNaC::ex_to<GiNaC::numeric>(t).is_negative();
    return false;
}

bool all_negative(const ex& sum) {
    for (const auto& t : sum)
        if (!prints_negative(t)) return false;
    return true;
}

// How many sums in a printed product open with a minus: "(-1 - H2)".
size_t negative_sums(const std::string& t) {
    size_t n = 0;
    for (size_t at = t.find("(-"); at != std::string::npos; at = t.find("(-", at + 1)) ++n;
    return n;
}

} // namespace

// The printer moves a product's minus into a sum (G1*G2*(-1 - H2)/(1 - G1*G2*H1), GiNaC
// keeping the denominator's sign); when the negation prints without that, it reads better.
bool negative_inside(const ex& c) {
    if (!is_a<GiNaC::mul>(c)) return false;
    std::string a = core::to_text(c), b = core::to_text(-c);
    return !b.empty() && b[0] != '-' && negative_sums(b) < negative_sums(a);
}


ex tidy_sign(const ex& c) {
    if (!is_a<GiNaC::mul>(c) && !is_a<GiNaC::power>(c)) return c;
    std::vector<ex> factors;
    if (is_a<GiNaC::mul>(c))
        for (const auto& f : c) factors.push_back(f);
    else
        factors.push_back(c);
    bool flip = false, changed = false;
    for (auto& f : factors) {
        if (is_a<GiNaC::add>(f) && all_negative(f)) { // (-1 - H2) -> -(1 + H2)
            f = GiNaC::expand(-f);
            flip = !flip;
            changed = true;
        } else if (is_a<GiNaC::power>(f) && is_a<GiNaC::add>(f.op(0)) &&
                   is_a<GiNaC::numeric>(f.op(1)) &&
                   GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_integer() &&
                   GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative() &&
                   has_negative_constant(f.op(0))) { // 1/(-1 + G*H) -> -1/(1 - G*H)
            GiNaC::numeric k = GiNaC::ex_to<GiNaC::numeric>(f.op(1));
            f = GiNaC::pow(GiNaC::expand(-f.op(0)), k);
            if (k.is_odd()) flip = !flip;
            changed = true;
        }
    }
    if (!changed) return c;
    ex out = flip ? ex(-1) : ex(1);
    for (const auto& f : factors) out *= f;
    return out;
}

core::math_line& show_fraction(core::math_line& m, const ex& num, const ex& den) {
    if (prints_negative(num) && !den.is_equal(1)) return m.note("-", "-").frac(-num, den);
    return m.frac(num, den);
}

std::string fraction_text_signed(const ex& num, const ex& den) {
    if (prints_negative(num) && !den.is_equal(1)) return "-" + core::fraction_text(-num, den);
    return core::fraction_text(num, den);
}

std::string fraction_latex_signed(const ex& num, const ex& den) {
    if (prints_negative(num) && !den.is_equal(1)) return "-" + core::fraction_latex(-num, den);
    return core::fraction_latex(num, den);
}

std::vector<shown_term> shown(const linear_form& f) {
    std::vector<shown_term> v;
    for (const auto& t : f) v.push_back({t.coeff, t.signal, nullptr});
    return v;
}

std::string signal_latex(const diagram& d, int i) {
    return core::latex_name(d.signals[i].name);
}

namespace {

struct texts {
    std::string plain, latex;
};

texts form_texts(const std::vector<shown_term>& terms, const diagram& d);

// One term with its sign: " - G*H*F" (or "-G*H*F" first).
texts term_texts(const shown_term& t, const diagram& d, bool first) {
    ex c = t.coeff;
    // A one-term group merges into the coefficient: -H*(G*F) is -G*H*F.
    int sig = t.signal;
    const linear_form* group = t.group;
    if (group && group->size() == 1) {
        c = c * group->front().coeff;
        sig = group->front().signal;
        group = nullptr;
    }
    c = tidy_sign(c);
    bool neg = prints_negative(c) || negative_inside(c);
    if (neg) c = -c;
    texts out;
    out.plain = first ? (neg ? "-" : "") : (neg ? " - " : " + ");
    out.latex = out.plain;
    texts body;
    if (group) {
        texts inner = form_texts(shown(*group), d);
        body.plain = "(" + inner.plain + ")";
        body.latex = "\\left(" + inner.latex + "\\right)";
    } else {
        body.plain = d.signals[sig].name;
        body.latex = signal_latex(d, sig);
    }
    if (!c.is_equal(1)) {
        std::string cp = core::to_text(c), cl = core::to_latex(c);
        if (is_a<GiNaC::add>(c)) {
            cp = "(" + cp + ")";
            cl = "\\left(" + cl + "\\right)";
        }
        body.plain = cp + "*" + body.plain;
        body.latex = cl + " \\, " + body.latex;
    }
    out.plain += body.plain;
    out.latex += body.latex;
    return out;
}

texts form_texts(const std::vector<shown_term>& terms, const diagram& d) {
    texts out;
    if (terms.empty()) return {"0", "0"};
    bool first = true;
    for (const auto& t : terms) {
        texts x = term_texts(t, d, first);
        first = false;
        out.plain += x.plain;
        out.latex += x.latex;
    }
    return out;
}

} // namespace

core::math_line& show_form(core::math_line& m, const std::vector<shown_term>& terms,
                           const diagram& d) {
    texts t = form_texts(terms, d);
    return m.note(t.plain, t.latex);
}

core::math_line equation_line(const diagram& d, int lhs, const std::vector<shown_term>& terms) {
    core::math_line m;
    m.note(d.signals[lhs].name, signal_latex(d, lhs)).eq();
    return show_form(m, terms, d);
}

core::math_line equation_line(const diagram& d, int lhs, const linear_form& f) {
    return equation_line(d, lhs, shown(f));
}

std::string form_text(const linear_form& f, const diagram& d) {
    return form_texts(shown(f), d).plain;
}
std::string form_latex(const linear_form& f, const diagram& d) {
    return form_texts(shown(f), d).latex;
}

} // namespace sdomain::blocks
