#include "render/plot_util.h"

#include "core/print.h"
#include "core/refusals.h"

#include <algorithm>
#include <cctype>
#include <map>

#include <cmath>

namespace sdomain::render::plot {

std::complex<double> complex_value(const GiNaC::ex& e) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::optional<GiNaC::numeric> z = core::numeric_value(e);
    if (!z) return {nan, nan};
    return {GiNaC::real(*z).to_double(), GiNaC::imag(*z).to_double()};
}

view_box view_box::grown(double frac) const {
    double dx = frac * width(), dy = frac * height();
    return {xmin - dx, xmax + dx, ymin - dy, ymax + dy};
}

namespace {

// Liang-Barsky: the part [t0, t1] of a -> b inside the box; false when none.
bool clip_segment(svg::point a, svg::point b, const view_box& box, double& t0, double& t1) {
    t0 = 0;
    t1 = 1;
    double dx = b.x - a.x, dy = b.y - a.y;
    auto edge = [&](double p, double q) {
        if (p == 0) return q >= 0;
        double r = q / p;
        if (p < 0) {
            if (r > t1) return false;
            if (r > t0) t0 = r;
        } else {
            if (r < t0) return false;
            if (r < t1) t1 = r;
        }
        return true;
    };
    return edge(-dx, a.x - box.xmin) && edge(dx, box.xmax - a.x) && edge(-dy, a.y - box.ymin) &&
           edge(dy, box.ymax - a.y);
}

bool finite(svg::point p) {
    return std::isfinite(p.x) && std::isfinite(p.y);
}

} // namespace

std::vector<svg::point> clip_polyline(const std::vector<svg::point>& pts, const view_box& box) {
    std::vector<svg::point> out;
    bool open = false; // the last point written continues the current part
    auto brk = [&] {
        if (open) out.push_back(gap());
        open = false;
    };
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        svg::point a = pts[i], b = pts[i + 1];
        if (!finite(a) || !finite(b)) {
            brk();
            continue;
        }
        double t0, t1;
        if (!clip_segment(a, b, box, t0, t1)) {
            brk();
            continue;
        }
        svg::point p{a.x + t0 * (b.x - a.x), a.y + t0 * (b.y - a.y)};
        svg::point q{a.x + t1 * (b.x - a.x), a.y + t1 * (b.y - a.y)};
        if (!open || t0 > 0) {
            brk();
            out.push_back(p);
        }
        out.push_back(q);
        open = t1 >= 1;
        if (!open) out.push_back(gap());
    }
    if (pts.size() == 1 && finite(pts[0]) && box.contains(pts[0])) out.push_back(pts[0]);
    while (!out.empty() && !finite(out.back())) out.pop_back();
    return out;
}

} // namespace sdomain::render::plot

namespace sdomain::render::plot {

std::string name_markup(const std::string& name) {
    static const std::map<std::string, std::string> greek = {
        {"zeta", "ζ"},     {"wn", "ω_{n}"},   {"omega_n", "ω_{n}"}, {"wd", "ω_{d}"},
        {"omega_d", "ω_{d}"}, {"omega", "ω"}, {"w", "ω"},           {"sigma", "σ"},
        {"tau", "τ"},      {"alpha", "α"},    {"beta", "β"},        {"gamma", "γ"},
        {"delta", "δ"},    {"theta", "θ"},    {"phi", "φ"},         {"lambda", "λ"},
        {"mu", "μ"},       {"pi", "π"},       {"I", "j"},           {"epsilon", "ε"}};
    auto it = greek.find(name);
    if (it != greek.end()) return it->second;
    // K1 -> K_{1}, T_2 -> T_{2}, Kp stays Kp
    size_t u = name.find('_');
    if (u != std::string::npos && u > 0 && u + 1 < name.size())
        return name_markup(name.substr(0, u)) + "_{" + name.substr(u + 1) + "}";
    size_t d = name.find_first_of("0123456789");
    if (d != std::string::npos && d > 0 && name.find_first_not_of("0123456789", d) == std::string::npos)
        return name_markup(name.substr(0, d)) + "_{" + name.substr(d) + "}";
    return name;
}

namespace {

struct title_token {
    enum kind_t { number, name, op, space } kind;
    std::string text;
};

std::vector<title_token> title_tokens(const std::string& s) {
    std::vector<title_token> out;
    size_t i = 0;
    while (i < s.size()) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        size_t j = i + 1;
        title_token::kind_t k = title_token::op;
        if (c == ' ') {
            while (j < s.size() && s[j] == ' ') ++j;
            k = title_token::space;
        } else if (std::isdigit(c) || c == '.') {
            while (j < s.size() && (std::isdigit(static_cast<unsigned char>(s[j])) || s[j] == '.')) ++j;
            k = title_token::number;
        } else if (std::isalpha(c) || c == '_') {
            while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
            k = title_token::name;
        } else if (c >= 0x80) {
            while (j < s.size() && (static_cast<unsigned char>(s[j]) & 0xC0) == 0x80) ++j;
            k = title_token::name;
        }
        out.push_back({k, s.substr(i, j - i)});
        i = j;
    }
    return out;
}

// A subscript cannot sit inside a superscript: ω_{n} -> ωn there.
std::string without_subscripts(const std::string& e) {
    std::string plain;
    for (size_t k = 0; k < e.size(); ++k) {
        if (e[k] == '_' && k + 1 < e.size() && e[k + 1] == '{') {
            ++k;
            continue;
        }
        if (e[k] == '}') continue;
        plain += e[k];
    }
    return plain;
}

// The text of a superscript: a token, or a parenthesised group without its parentheses.
std::string exponent_at(const std::vector<title_token>& t, size_t& i) {
    if (i >= t.size()) return "";
    if (t[i].text != "(") {
        std::string e = t[i].kind == title_token::name ? name_markup(t[i].text) : t[i].text;
        ++i;
        return without_subscripts(e);
    }
    int depth = 0;
    std::string e;
    for (++i; i < t.size(); ++i) {
        if (t[i].text == "(") ++depth;
        if (t[i].text == ")" && depth-- == 0) {
            ++i;
            break;
        }
        if (t[i].text == "*") continue;
        e += t[i].kind == title_token::name ? name_markup(t[i].text) : t[i].text;
    }
    return without_subscripts(e);
}

// The course's order in a product of simple factors: numbers, then parameters (ζ before
// ω_n: 2ζω_n s), then s and t: 2*s*wn*zeta -> 2*zeta*wn*s. A factor is a name or number
// with perhaps ^ and a name or number; a product with anything else is left as it is.
int factor_rank(const std::string& atom, title_token::kind_t kind) {
    if (kind == title_token::number) return 0;
    if (atom == "zeta") return 1;
    if (atom == "wn" || atom == "omega_n" || atom == "omega" || atom == "w") return 3;
    if (atom == "s" || atom == "t") return 4;
    return 2;
}

// A parenthesised factor: after the parameters when it is free of s ((2 + K1)s^2), after s
// when it holds s (s(s + 1)(s + 2), K(s + 2)).
int group_rank(const std::vector<title_token>& t, size_t open, size_t close) {
    for (size_t k = open; k < close; ++k)
        if (t[k].kind == title_token::name && (t[k].text == "s" || t[k].text == "t")) return 5;
    return 3;
}

void course_order_products(std::vector<title_token>& t) {
    auto simple = [&](size_t i, size_t& end) {
        if (i < t.size() && t[i].text == "(") { // a group, perhaps to a power
            int depth = 0;
            size_t k = i;
            for (; k < t.size(); ++k) {
                if (t[k].text == "(") ++depth;
                if (t[k].text == ")" && --depth == 0) break;
            }
            if (k >= t.size()) return false;
            end = k + 1;
            if (end + 1 < t.size() && t[end].text == "^" &&
                (t[end + 1].kind == title_token::name || t[end + 1].kind == title_token::number))
                end += 2;
            return true;
        }
        if (i >= t.size() || (t[i].kind != title_token::name && t[i].kind != title_token::number))
            return false;
        if (i + 1 < t.size() && t[i + 1].text == "(") return false; // a function call
        end = i + 1;
        if (end + 1 < t.size() && t[end].text == "^" &&
            (t[end + 1].kind == title_token::name || t[end + 1].kind == title_token::number))
            end += 2;
        return true;
    };
    for (size_t i = 0; i < t.size(); ++i) {
        // a product starts after an operator, a space or the beginning (not after ^ or /)
        if (i > 0 && (t[i - 1].text == "^" || t[i - 1].text == "/" ||
                      t[i - 1].kind == title_token::name || t[i - 1].kind == title_token::number))
            continue;
        std::vector<std::pair<size_t, size_t>> factors;
        size_t at = i, end = 0;
        while (simple(at, end)) {
            factors.push_back({at, end});
            if (end < t.size() && t[end].text == "*") {
                at = end + 1;
                continue;
            }
            break;
        }
        if (factors.size() < 2) continue;
        size_t last = factors.back().second;
        // the product must end there (not continue as *(...) or /x)
        if (last < t.size() && (t[last].text == "*" || t[last].text == "(")) continue;
        std::vector<std::pair<int, std::vector<title_token>>> parts;
        for (auto [a, b] : factors) {
            int rank = t[a].text == "(" ? group_rank(t, a, b) : factor_rank(t[a].text, t[a].kind);
            parts.push_back({rank, std::vector<title_token>(t.begin() + a, t.begin() + b)});
        }
        std::stable_sort(parts.begin(), parts.end(),
                         [](const auto& x, const auto& y) { return x.first < y.first; });
        std::vector<title_token> joined;
        for (size_t k = 0; k < parts.size(); ++k) {
            if (k) joined.push_back({title_token::op, "*"});
            joined.insert(joined.end(), parts[k].second.begin(), parts[k].second.end());
        }
        t.erase(t.begin() + i, t.begin() + last);
        t.insert(t.begin() + i, joined.begin(), joined.end());
        i += joined.size() - 1;
    }
}

} // namespace

std::string math_markup(const std::string& text) {
    std::vector<title_token> t = title_tokens(text);
    course_order_products(t);
    std::string out;
    for (size_t i = 0; i < t.size();) {
        const title_token& k = t[i];
        if (k.kind == title_token::name) {
            if (k.text == "sqrt" && i + 1 < t.size() && t[i + 1].text == "(") {
                out += "√";
                ++i;
                continue;
            }
            out += name_markup(k.text);
            ++i;
            continue;
        }
        if (k.text == "^") {
            ++i;
            out += "^{" + exponent_at(t, i) + "}";
            continue;
        }
        if (k.text == "*") {
            // juxtaposition, except between two numbers (2·3) and before a number (s·2)
            // and after a fraction 1/2*s (1/2·s: juxtaposed it would read 1/(2s))
            const title_token* next = i + 1 < t.size() ? &t[i + 1] : nullptr;
            bool number_next = next && next->kind == title_token::number;
            bool after_fraction = i >= 2 && t[i - 1].kind == title_token::number && t[i - 2].text == "/";
            out += number_next || after_fraction ? "·" : "";
            ++i;
            continue;
        }
        out += k.text;
        ++i;
    }
    return out;
}

std::string math_markup(const GiNaC::ex& e) { return math_markup(core::to_display(e)); }

} // namespace sdomain::render::plot
