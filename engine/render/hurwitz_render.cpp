#include "render/hurwitz_render.h"

#include "render/report.h"

#include "core/prose.h"

#include <charconv>

namespace sdomain::render {

std::string hurwitz_json(int degree, const stability::fast_counts& r) {
    const auto& c = r.counts;
    std::string s;
    s.reserve(160);
    auto num = [&](int v) {
        char buf[16];
        auto res = std::to_chars(buf, buf + sizeof buf, v);
        s.append(buf, res.ptr);
    };
    s += "{\"command\":\"hurwitz\",\"degree\":";
    num(degree);
    s += c.stable() ? ",\"stable\":true" : ",\"stable\":false";
    s += ",\"roots\":{\"rhp\":";
    num(c.rhp);
    s += ",\"lhp\":";
    num(c.lhp);
    s += ",\"jw\":";
    num(c.jw);
    s += ",\"origin\":";
    num(c.origin);
    s += r.regular ? "},\"method\":\"routh-integer\",\"sign_changes\":" : "},\"method\":\"exact-split\"";
    if (r.regular) num(r.sign_changes);
    s += "}";
    return s;
}

std::string render_hurwitz(const std::vector<std::int64_t>& coeffs, const stability::fast_counts& r,
                           const options& opt) {
    size_t first = 0;
    while (first < coeffs.size() && coeffs[first] == 0) ++first;
    int degree = static_cast<int>(coeffs.size() - first) - 1;
    if (opt.fmt == format::json) return hurwitz_json(degree, r) + "\n";
    report rep;
    rep.title = "Hurwitz stability";
    std::string list;
    for (size_t i = first; i < coeffs.size(); ++i) list += (i > first ? " " : "") + std::to_string(coeffs[i]);
    const auto& c = r.counts;
    // Words and counts are text; the one piece of mathematics is marked (core/prose.h).
    const std::string split = "exact split " +
                              core::math("gcd(A(s), A(-s))", "\\gcd(A(s), A(-s))") +
                              " and a Sturm chain";
    rep.fields({{"coefficients", text_line(list)},
                {"degree", text_line(std::to_string(degree))},
                {"stable", text_line(c.stable() ? "yes (every root in the open left half-plane)" : "no")},
                {"right half-plane", text_line(std::to_string(c.rhp))},
                {"left half-plane", text_line(std::to_string(c.lhp))},
                {"imaginary axis", text_line(std::to_string(c.jw) + (c.origin ? " (" + std::to_string(c.origin) + " at 0)" : ""))},
                {"method", text_line(r.regular ? "Routh array in integers (no special case)" : split)}});
    return write(rep, opt);
}

} // namespace sdomain::render
