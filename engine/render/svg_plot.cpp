#include "render/svg_plot.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <sstream>

namespace sdomain::render::svg {

namespace {

const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                         "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"};

// The placeholder for the document's id prefix (replaced by a hash of the document, so
// that several charts inline in one page - a Jupyter notebook - never share an id).
const char* const id_mark = "@ID@";

// Plot area inside the canvas.
struct frame {
    double left, top, right, bottom; // pixels
    double xmin, xmax, ymin, ymax;   // data
    bool logx = false;               // x drawn at log10(x) (x <= 0: not drawable, NaN)
    double px(double x) const {
        if (logx) {
            if (!(x > 0)) return std::numeric_limits<double>::quiet_NaN();
            return left + std::log10(x / xmin) / std::log10(xmax / xmin) * (right - left);
        }
        return left + (x - xmin) / (xmax - xmin) * (right - left);
    }
    double py(double y) const { return bottom - (y - ymin) / (ymax - ymin) * (bottom - top); }
};

double nice_number(double x, bool round) {
    double e = std::floor(std::log10(x)), f = x / std::pow(10.0, e), n;
    if (round)
        n = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
    else
        n = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
    return n * std::pow(10.0, e);
}

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&':
            o += "&amp;";
            break;
        case '<':
            o += "&lt;";
            break;
        case '>':
            o += "&gt;";
            break;
        case '"':
            o += "&quot;";
            break;
        default:
            o += c;
        }
    }
    return o;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    std::string s = b;
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s == "-0") s = "0";
    return s;
}

// Full precision for data-* attributes (read back by tests).
std::string exact_num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

// Characters of a UTF-8 string (code points).
double text_length(const std::string& s) {
    double n = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) n += 1;
    return n;
}

// A piece of marked-up text: level 0 normal, -1 subscript, +1 superscript.
struct text_piece {
    std::string text;
    int level = 0;
};

std::vector<text_piece> split_markup(const std::string& s, bool markup) {
    std::vector<text_piece> out(1);
    if (!markup) {
        out[0].text = s;
        return out;
    }
    for (size_t i = 0; i < s.size(); ++i) {
        if ((s[i] == '_' || s[i] == '^') && i + 1 < s.size() && s[i + 1] == '{') {
            size_t close = s.find('}', i + 2);
            if (close != std::string::npos) {
                out.push_back({s.substr(i + 2, close - i - 2), s[i] == '_' ? -1 : 1});
                out.push_back({});
                i = close;
                continue;
            }
        }
        out.back().text += s[i];
    }
    return out;
}

// Estimated width of text in pixels at font size fs (DejaVu Sans: about 0.6 em a
// character; sub/superscripts at 80%).
double text_width(const std::string& s, bool markup, double fs) {
    double w = 0;
    for (const auto& p : split_markup(s, markup))
        w += text_length(p.text) * 0.6 * fs * (p.level == 0 ? 1 : 0.8);
    return w;
}

// The SVG content of a text element (escaped, with tspans for the markup).
std::string text_body(const std::string& s, bool markup, double fs) {
    auto pieces = split_markup(s, markup);
    if (pieces.size() == 1) return esc(pieces[0].text);
    std::string o;
    double shift = 0;   // current baseline offset (pixels, down positive)
    double pending = 0; // spaces at the ends of pieces, as an offset (librsvg drops them)
    for (const auto& piece : pieces) {
        text_piece p = piece;
        double piece_fs = p.level == 0 ? fs : 0.8 * fs;
        while (!p.text.empty() && p.text.front() == ' ') {
            pending += 0.32 * piece_fs;
            p.text.erase(0, 1);
        }
        double trailing = 0;
        while (!p.text.empty() && p.text.back() == ' ') {
            trailing += 0.32 * piece_fs;
            p.text.pop_back();
        }
        if (p.text.empty()) {
            pending += trailing;
            continue;
        }
        double target = p.level < 0 ? 0.3 * fs : p.level > 0 ? -0.4 * fs : 0;
        o += "<tspan";
        if (pending > 0) o += " dx=\"" + num(pending) + "\"";
        pending = trailing;
        if (target != shift) o += " dy=\"" + num(target - shift) + "\"";
        if (p.level != 0) o += " font-size=\"" + num(0.8 * fs) + "\"";
        o += ">" + esc(p.text) + "</tspan>";
        shift = target;
    }
    return o;
}

void data_bounds(const chart& c, double& x0, double& x1, double& y0, double& y1) {
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -std::numeric_limits<double>::infinity();
    auto take = [&](point p) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
        if (c.x_log && !(p.x > 0)) return;
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    };
    for (const auto& cu : c.curves)
        for (auto p : cu.pts) take(p);
    for (const auto& m : c.markers) take(m.at);
    for (const auto& r : c.regions) {
        for (auto p : r.outline) take(p);
        for (const auto& part : r.parts)
            for (auto p : part) take(p);
    }
    for (const auto& l : c.lines)
        if (!l.infinite) {
            take(l.a);
            take(l.b);
        }
    if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
}

// The legend's entries in drawing order, with the colours the elements are drawn in.
struct legend_entry {
    std::string label, color, dash;
    enum { swatch_line, swatch_fill } kind = swatch_line;
};

struct colours {
    std::vector<std::string> region, curve;
};

colours assign_colours(const chart& c) {
    colours out;
    size_t k = 0;
    auto next = [&](const std::string& given) {
        return given.empty() ? std::string(palette[k++ % 10]) : given;
    };
    for (const auto& r : c.regions) out.region.push_back(next(r.color));
    for (const auto& cu : c.curves) out.curve.push_back(next(cu.color));
    return out;
}

std::vector<legend_entry> legend_entries(const chart& c, const colours& col) {
    std::vector<legend_entry> out;
    for (size_t i = 0; i < c.regions.size(); ++i)
        if (!c.regions[i].label.empty())
            out.push_back({c.regions[i].label, col.region[i], "", legend_entry::swatch_fill});
    for (const auto& l : c.lines)
        if (!l.label.empty()) out.push_back({l.label, l.color, l.dash, legend_entry::swatch_line});
    for (size_t i = 0; i < c.curves.size(); ++i)
        if (!c.curves[i].label.empty())
            out.push_back(
                {c.curves[i].label, col.curve[i], c.curves[i].dash, legend_entry::swatch_line});
    return out;
}

double legend_width(const chart& c, const std::vector<legend_entry>& entries) {
    double w = 0;
    for (const auto& e : entries) w = std::max(w, text_width(e.label, c.markup, 12));
    return w + 36;
}

double legend_height(const std::vector<legend_entry>& entries) {
    return 18.0 * static_cast<double>(entries.size()) + 6;
}

frame make_frame(const chart& c) {
    frame f;
    f.left = 70;
    f.right = c.width - 20;
    f.top = c.title.empty() ? 20 : 44;
    f.bottom = c.height - (c.x_tick_labels || !c.xlabel.empty() ? 52 : 12);
    f.logx = c.x_log;
    if (c.legend == legend_place::outside_right) {
        auto entries = legend_entries(c, assign_colours(c));
        if (!entries.empty()) f.right = c.width - 14 - legend_width(c, entries) - 10;
    }
    resolve_ranges(c, f.xmin, f.xmax, f.ymin, f.ymax);
    if (c.equal_aspect && !c.x_log) {
        // widen one range so that one unit is as long on both axes
        double sx = (f.right - f.left) / (f.xmax - f.xmin),
               sy = (f.bottom - f.top) / (f.ymax - f.ymin);
        if (sx > sy) {
            double w = (f.right - f.left) / sy, mid = (f.xmin + f.xmax) / 2;
            f.xmin = mid - w / 2;
            f.xmax = mid + w / 2;
        } else {
            double h = (f.bottom - f.top) / sx, mid = (f.ymin + f.ymax) / 2;
            f.ymin = mid - h / 2;
            f.ymax = mid + h / 2;
        }
    }
    return f;
}

// Clip the infinite line through a, b to the frame's data box (Liang-Barsky style).
bool clip_infinite(const frame& f, point a, point b, point& p, point& q) {
    double dx = b.x - a.x, dy = b.y - a.y;
    double t0 = -1e300, t1 = 1e300;
    auto edge = [&](double d, double lo, double hi, double base) {
        if (std::abs(d) < 1e-300) return base >= lo && base <= hi;
        double ta = (lo - base) / d, tb = (hi - base) / d;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        return t0 <= t1;
    };
    if (!edge(dx, f.xmin, f.xmax, a.x) || !edge(dy, f.ymin, f.ymax, a.y)) return false;
    p = {a.x + t0 * dx, a.y + t0 * dy};
    q = {a.x + t1 * dx, a.y + t1 * dy};
    return true;
}

struct box {
    double x0, y0, x1, y1;
    double overlap(const box& o) const {
        double w = std::min(x1, o.x1) - std::max(x0, o.x0),
               h = std::min(y1, o.y1) - std::max(y0, o.y0);
        return w > 0 && h > 0 ? w * h : 0;
    }
    bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
};

// Points of the drawn curves and guide lines in pixels (obstacles for labels and the legend).
std::vector<point> drawn_points(const chart& c, const frame& f) {
    std::vector<point> out;
    auto inside = [&](double x, double y) {
        return x >= f.left && x <= f.right && y >= f.top && y <= f.bottom;
    };
    auto add_segment = [&](point a, point b) {
        double len = std::hypot(b.x - a.x, b.y - a.y);
        int n = std::max(1, static_cast<int>(len / 4));
        for (int k = 0; k <= n; ++k) {
            double t = static_cast<double>(k) / n;
            double x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
            if (inside(x, y)) out.push_back({x, y});
        }
    };
    for (const auto& cu : c.curves) {
        point prev{};
        bool have = false;
        for (auto p : cu.pts) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
                have = false;
                continue;
            }
            point q{f.px(p.x), f.py(p.y)};
            if (have && std::abs(q.x) < 1e6 && std::abs(q.y) < 1e6 && std::abs(prev.x) < 1e6 &&
                std::abs(prev.y) < 1e6)
                add_segment(prev, q);
            prev = q;
            have = true;
        }
    }
    for (const auto& l : c.lines) {
        point p = l.a, q = l.b;
        if (l.infinite && !clip_infinite(f, l.a, l.b, p, q)) continue;
        add_segment({f.px(p.x), f.py(p.y)}, {f.px(q.x), f.py(q.y)});
    }
    return out;
}

// The legend's box in pixels (x0 < 0 when there is no legend).
box legend_box(const chart& c, const frame& f, const std::vector<legend_entry>& entries,
               const std::vector<point>& drawn) {
    if (entries.empty()) return {-1, -1, -1, -1};
    double w = legend_width(c, entries), h = legend_height(entries);
    auto corner = [&](legend_place p) -> box {
        switch (p) {
        case legend_place::top_left:
            return {f.left + 8, f.top + 8, f.left + 8 + w, f.top + 8 + h};
        case legend_place::bottom_right:
            return {f.right - 8 - w, f.bottom - 8 - h, f.right - 8, f.bottom - 8};
        case legend_place::bottom_left:
            return {f.left + 8, f.bottom - 8 - h, f.left + 8 + w, f.bottom - 8};
        case legend_place::outside_right:
            return {c.width - 14 - w, f.top, c.width - 14, f.top + h};
        default:
            return {f.right - 8 - w, f.top + 8, f.right - 8, f.top + 8 + h};
        }
    };
    if (c.legend != legend_place::automatic) return corner(c.legend);
    box best = corner(legend_place::top_right);
    double best_score = std::numeric_limits<double>::infinity();
    for (legend_place p : {legend_place::top_right, legend_place::top_left,
                           legend_place::bottom_right, legend_place::bottom_left}) {
        box b = corner(p);
        double score = 0;
        for (const auto& q : drawn) score += b.contains(q.x, q.y) ? 1 : 0;
        for (const auto& m : c.markers)
            if (std::isfinite(m.at.x) && std::isfinite(m.at.y) &&
                b.contains(f.px(m.at.x), f.py(m.at.y)))
                score += 20;
        if (score < best_score) {
            best_score = score;
            best = b;
        }
    }
    return best;
}

std::string attributes(const meta& m) {
    std::string o;
    if (!m.role.empty()) o += " data-role=\"" + esc(m.role) + "\"";
    if (!m.name.empty()) o += " data-name=\"" + esc(m.name) + "\"";
    return o;
}

// Label placement on a frame (shared by place_marker_labels and to_svg).
std::vector<placed_label> place_labels(const chart& c, const frame& f, const box& legend,
                                       const std::vector<point>& drawn) {
    const double fs = 11;
    std::vector<placed_label> out(c.markers.size());
    std::vector<box> taken;
    if (legend.x0 >= 0) taken.push_back(legend);
    for (const auto& n : c.notes) {
        if (!std::isfinite(n.at.x) || !std::isfinite(n.at.y)) continue;
        double x = f.px(n.at.x), y = f.py(n.at.y), w = text_width(n.text, c.markup, n.size);
        double x0 = n.anchor == "middle" ? x - w / 2 : n.anchor == "end" ? x - w : x;
        taken.push_back({x0, y - 0.8 * n.size, x0 + w, y + 0.25 * n.size});
    }
    std::vector<box> symbols;
    for (const auto& m : c.markers) {
        if (!std::isfinite(m.at.x) || !std::isfinite(m.at.y)) continue;
        double x = f.px(m.at.x), y = f.py(m.at.y), r = m.size + 1;
        symbols.push_back({x - r, y - r, x + r, y + r});
    }
    for (size_t i = 0; i < c.markers.size(); ++i) {
        const marker& m = c.markers[i];
        placed_label& pl = out[i];
        if (m.label.empty() || !std::isfinite(m.at.x) || !std::isfinite(m.at.y)) continue;
        double x = f.px(m.at.x), y = f.py(m.at.y), r = m.size;
        double w = text_width(m.label, c.markup, fs), asc = 0.8 * fs, desc = 0.25 * fs;
        auto make = [&](double dx, double dy, const char* anchor) {
            placed_label p;
            p.x = x + dx;
            p.y = y + dy;
            p.anchor = anchor;
            double x0 = p.anchor == "middle" ? p.x - w / 2 : p.anchor == "end" ? p.x - w : p.x;
            p.box_x0 = x0;
            p.box_x1 = x0 + w;
            p.box_y0 = p.y - asc;
            p.box_y1 = p.y + desc;
            return p;
        };
        if (!c.place_labels) {
            pl = make(r + 3, -r - 2, "start");
            continue;
        }
        std::vector<placed_label> cand;
        for (double ring : {1.0, 2.2, 3.6}) {
            double d = (r + 3) * ring, e = (r + 2) * ring;
            cand.push_back(make(d, -e, "start"));
            cand.push_back(make(d, e + asc, "start"));
            cand.push_back(make(-d, -e, "end"));
            cand.push_back(make(-d, e + asc, "end"));
            cand.push_back(make(d + 1, asc / 2 - 1, "start"));
            cand.push_back(make(-d - 1, asc / 2 - 1, "end"));
            cand.push_back(make(0, -e - 2, "middle"));
            cand.push_back(make(0, e + asc + 2, "middle"));
        }
        double best = std::numeric_limits<double>::infinity();
        for (size_t k = 0; k < cand.size(); ++k) {
            const placed_label& p = cand[k];
            box b{p.box_x0 - 1, p.box_y0 - 1, p.box_x1 + 1, p.box_y1 + 1};
            double score = 0.01 * static_cast<double>(k);
            if (b.x0 < f.left || b.x1 > f.right || b.y0 < f.top || b.y1 > f.bottom) score += 1000;
            if (b.x0 < 0 || b.x1 > c.width || b.y0 < 0 || b.y1 > c.height) score += 100000;
            for (const auto& t : taken) score += 10 * t.overlap(b);
            for (size_t s = 0; s < symbols.size(); ++s) score += 5 * symbols[s].overlap(b);
            for (const auto& q : drawn) score += b.contains(q.x, q.y) ? 6 : 0;
            if (score < best) {
                best = score;
                pl = p;
            }
        }
        taken.push_back({pl.box_x0, pl.box_y0, pl.box_x1, pl.box_y1});
    }
    return out;
}

// Arrow heads along a curve drawn as runs of pixel points, at fractions of its drawn
// length (the gaps between runs do not count).
void draw_arrows(std::ostringstream& o, const std::vector<std::vector<point>>& runs,
                 const std::vector<double>& at, const std::string& col, double width) {
    std::vector<double> run_len;
    double total = 0;
    for (const auto& r : runs) {
        double l = 0;
        for (size_t i = 1; i < r.size(); ++i)
            l += std::hypot(r[i].x - r[i - 1].x, r[i].y - r[i - 1].y);
        run_len.push_back(l);
        total += l;
    }
    if (!(total > 0)) return;
    double len = 6 + 2 * width, half = 2.5 + width;
    for (double frac : at) {
        if (!(frac > 0 && frac < 1)) continue;
        double target = frac * total;
        size_t k = 0;
        while (k + 1 < runs.size() && target > run_len[k]) target -= run_len[k++];
        const auto& px = runs[k];
        if (px.size() < 2) continue;
        std::vector<double> cum(px.size(), 0);
        for (size_t i = 1; i < px.size(); ++i)
            cum[i] = cum[i - 1] + std::hypot(px[i].x - px[i - 1].x, px[i].y - px[i - 1].y);
        size_t i = 1;
        while (i + 1 < px.size() && cum[i] < target) ++i;
        // direction over a few pixels around the point (robust on fine polylines)
        size_t a = i - 1, b = i;
        while (a > 0 && cum[i] - cum[a] < 6) --a;
        while (b + 1 < px.size() && cum[b] - cum[i - 1] < 6) ++b;
        double dx = px[b].x - px[a].x, dy = px[b].y - px[a].y, d = std::hypot(dx, dy);
        if (!(d > 0)) continue;
        dx /= d;
        dy /= d;
        double seg = cum[i] - cum[i - 1], t = seg > 0 ? (target - cum[i - 1]) / seg : 0;
        t = std::min(1.0, std::max(0.0, t));
        double x = px[i - 1].x + t * (px[i].x - px[i - 1].x),
               y = px[i - 1].y + t * (px[i].y - px[i - 1].y);
        double tx = x + dx * len / 2, ty = y + dy * len / 2, bx = x - dx * len / 2,
               by = y - dy * len / 2;
        o << "<path class=\"arrow\" d=\"M" << num(tx) << "," << num(ty) << " L"
          << num(bx - dy * half) << "," << num(by + dx * half) << " L" << num(bx + dy * half) << ","
          << num(by - dx * half) << " z\" fill=\"" << col << "\"/>\n";
    }
}

uint64_t fnv1a(const std::string& s) {
    uint64_t h = 1469598103934665603ULL;
    for (unsigned char ch : s) {
        h ^= ch;
        h *= 1099511628211ULL;
    }
    return h;
}

} // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
    std::vector<double> out;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
    double range = nice_number(hi - lo, false);
    double step = nice_number(range / std::max(1, target - 1), true);
    double first = std::ceil(lo / step - 1e-9) * step;
    for (double v = first; v <= hi + step * 1e-9; v += step)
        out.push_back(std::abs(v) < step * 1e-9 ? 0 : v);
    return out;
}

std::string tick_label(double v, double step) {
    int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    char b[40];
    if (std::abs(v) >= 1e6 || (std::abs(v) < 1e-4 && v != 0))
        std::snprintf(b, sizeof b, "%.3g", v);
    else
        std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    if (s == "-0" || s == "-0.0" || s == "-0.00") s = "0";
    return s;
}

namespace {

// The label of the decade 10^k: decimals near 1, a power beyond.
std::string decade_label(int k) {
    if (k >= 0 && k <= 3) return std::string("1") + std::string(static_cast<size_t>(k), '0');
    if (k < 0 && k >= -3) return "0." + std::string(static_cast<size_t>(-k - 1), '0') + "1";
    return "10^{" + std::to_string(k) + "}";
}

// m × 10^k as a label (m = 2 or 5, for ranges shorter than two decades).
std::string minor_label(int m, int k) {
    if (k >= 0 && k <= 3) return std::to_string(m) + std::string(static_cast<size_t>(k), '0');
    if (k < 0 && k >= -3)
        return "0." + std::string(static_cast<size_t>(-k - 1), '0') + std::to_string(m);
    return std::to_string(m) + "·10^{" + std::to_string(k) + "}";
}

} // namespace

std::vector<log_tick> log_ticks(double lo, double hi) {
    std::vector<log_tick> out;
    if (!(lo > 0) || !(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
    const double eps = 1e-9;
    int k0 = static_cast<int>(std::floor(std::log10(lo) + eps)),
        k1 = static_cast<int>(std::ceil(std::log10(hi) - eps));
    int decades = k1 - k0;
    int every = decades > 30 ? 5 : decades > 12 ? 2 : 1;
    bool label_minor = std::log10(hi / lo) < 2 - eps;
    for (int k = k0; k <= k1; ++k) {
        double base = std::pow(10.0, k);
        for (int m = 1; m <= 9; ++m) {
            double v = m * base;
            if (v < lo * (1 - eps) || v > hi * (1 + eps)) continue;
            log_tick t;
            t.value = v;
            t.major = m == 1;
            if (t.major && k % every == 0) t.label = decade_label(k);
            if (!t.major && label_minor && (m == 2 || m == 5)) t.label = minor_label(m, k);
            if (!t.major && decades > 12) continue; // minor ticks would merge
            out.push_back(t);
        }
    }
    return out;
}

void resolve_ranges(const chart& c, double& xmin, double& xmax, double& ymin, double& ymax) {
    double x0, x1, y0, y1;
    data_bounds(c, x0, x1, y0, y1);
    auto pad = [](double& a, double& b, double frac) {
        if (b - a < 1e-12) {
            double m = std::max(1.0, std::abs(a)) * 0.5;
            a -= m;
            b += m;
            return;
        }
        double d = (b - a) * frac;
        a -= d;
        b += d;
    };
    if (c.xmin < c.xmax && (!c.x_log || c.xmin > 0))
        xmin = c.xmin, xmax = c.xmax;
    else if (c.x_log) {
        // the data's decades (a single value: the decade either side)
        xmin = x0 > 0 ? x0 : 0.1;
        xmax = x1 > xmin ? x1 : xmin;
        if (xmax < xmin * 1.0001) {
            xmin /= 10;
            xmax *= 10;
        }
    } else {
        xmin = x0, xmax = x1;
        pad(xmin, xmax, 0.0);
    }
    if (c.ymin < c.ymax)
        ymin = c.ymin, ymax = c.ymax;
    else {
        ymin = y0, ymax = y1;
        pad(ymin, ymax, 0.06);
    }
}

point to_pixel(const chart& c, point p) {
    frame f = make_frame(c);
    return {f.px(p.x), f.py(p.y)};
}

plot_area area_of(const chart& c) {
    frame f = make_frame(c);
    return {f.left, f.top, f.right, f.bottom, f.xmin, f.xmax, f.ymin, f.ymax};
}

std::string plain_text(const chart& c, const std::string& s) {
    // subscripts run on (t_{r} -> tr, ω_{n} -> ωn); superscripts keep their ^ (s^{2} -> s^2,
    // e^{-σt} -> e^(-σt)) so that a power does not read as a product
    std::string o;
    bool after_subscript = false;
    for (const auto& p : split_markup(s, c.markup)) {
        // ω_{n}s -> "ωn s", K_{2}s^{3} -> "K2 s^3": a subscript does not run into a name
        unsigned char first = p.text.empty() ? 0 : static_cast<unsigned char>(p.text[0]);
        if (after_subscript && p.level == 0 && (std::isalpha(first) || first >= 0x80)) o += ' ';
        after_subscript = p.level < 0;
        if (p.level <= 0) {
            o += p.text;
            continue;
        }
        bool one = text_length(p.text) == 1 ||
                   p.text.find_first_not_of("0123456789") == std::string::npos;
        o += one ? "^" + p.text : "^(" + p.text + ")";
    }
    return o;
}

std::vector<placed_label> place_marker_labels(const chart& c) {
    frame f = make_frame(c);
    colours col = assign_colours(c);
    auto entries = legend_entries(c, col);
    auto drawn = drawn_points(c, f);
    return place_labels(c, f, legend_box(c, f, entries, drawn), drawn);
}

namespace {

// A tick of the horizontal axis as drawn: its value, its label (markup; empty: none) and
// whether its grid line is a major one.
struct x_tick {
    double value;
    std::string label;
    bool major;
};

// The multiples of `step` in [lo, hi] (at most 40 of them; beyond: nice ticks).
std::vector<double> step_ticks(double lo, double hi, double step) {
    if (!(hi > lo) || (hi - lo) / step > 40) return nice_ticks(lo, hi, 6);
    std::vector<double> out;
    for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + step * 1e-9; k += 1)
        out.push_back(k == 0 ? 0 : k * step);
    return out;
}

std::vector<x_tick> x_ticks(const chart& c, const frame& f) {
    std::vector<x_tick> out;
    if (c.x_log) {
        for (const auto& t : log_ticks(f.xmin, f.xmax)) out.push_back({t.value, t.label, t.major});
    } else {
        auto xt =
            c.x_step > 0 ? step_ticks(f.xmin, f.xmax, c.x_step) : nice_ticks(f.xmin, f.xmax, 8);
        double step = xt.size() > 1 ? xt[1] - xt[0] : 1;
        for (double x : xt) out.push_back({x, tick_label(x, step), true});
    }
    if (!c.x_tick_labels)
        for (auto& t : out) t.label.clear();
    return out;
}

// The SVG elements of one chart (its ids prefixed with `id`) and its defs.
struct chart_parts {
    std::string defs, body;
};

chart_parts draw_chart(const chart& c, const std::string& id) {
    frame f = make_frame(c);
    colours col = assign_colours(c);
    auto entries = legend_entries(c, col);
    auto drawn = drawn_points(c, f);
    box lbox = legend_box(c, f, entries, drawn);
    auto labels = place_labels(c, f, lbox, drawn);
    std::ostringstream o;
    if (!c.title.empty()) {
        // a long G(s) in the title is set smaller rather than cut off at the edges
        double fs = 15, w = text_width(c.title, c.markup, fs), room = c.width - 16;
        if (w > room) fs = std::max(7.0, fs * room / w);
        o << "<text class=\"title\" x=\"" << num(c.width / 2)
          << "\" y=\"24\" text-anchor=\"middle\" font-size=\"" << num(fs) << "\">"
          << text_body(c.title, c.markup, fs) << "</text>\n";
    }

    // grid and ticks
    auto xt = x_ticks(c, f);
    auto yt = c.y_step > 0 ? step_ticks(f.ymin, f.ymax, c.y_step) : nice_ticks(f.ymin, f.ymax, 6);
    if (!c.y_ticks) yt.clear();
    double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    o << "<g class=\"grid\" stroke=\"#e3e3e3\" stroke-width=\"1\">\n";
    if (c.grid) {
        for (const auto& t : xt)
            o << "<line x1=\"" << num(f.px(t.value)) << "\" y1=\"" << num(f.top) << "\" x2=\""
              << num(f.px(t.value)) << "\" y2=\"" << num(f.bottom) << "\""
              << (t.major ? "" : " stroke=\"#f0f0f0\"") << "/>\n";
        for (double y : yt)
            o << "<line x1=\"" << num(f.left) << "\" y1=\"" << num(f.py(y)) << "\" x2=\""
              << num(f.right) << "\" y2=\"" << num(f.py(y)) << "\"/>\n";
    }
    o << "</g>\n";
    o << "<g clip-path=\"url(#" << id << "plot)\">\n";
    for (size_t i = 0; i < c.regions.size(); ++i) {
        const auto& r = c.regions[i];
        if (r.parts.empty()) {
            o << "<polygon class=\"region\"" << attributes(r.info) << " points=\"";
            for (auto p : r.outline) o << num(f.px(p.x)) << "," << num(f.py(p.y)) << " ";
            o << "\"";
        } else {
            o << "<path class=\"region\"" << attributes(r.info) << " d=\"";
            auto poly = [&](const std::vector<point>& pts) {
                for (size_t k = 0; k < pts.size(); ++k)
                    o << (k == 0 ? "M" : "L") << num(f.px(pts[k].x)) << "," << num(f.py(pts[k].y))
                      << " ";
                if (!pts.empty()) o << "Z ";
            };
            poly(r.outline);
            for (const auto& part : r.parts) poly(part);
            o << "\" fill-rule=\"nonzero\"";
        }
        o << " fill=\"" << col.region[i] << "\" fill-opacity=\"" << num(r.opacity) << "\"";
        if (r.stroke.empty())
            o << " stroke=\"none\"";
        else
            o << " stroke=\"" << r.stroke << "\" stroke-width=\"1\"";
        o << "/>\n";
    }
    o << "</g>\n";
    // zero axes inside the range
    o << "<g class=\"axes\" stroke=\"#555\" stroke-width=\"1\">\n";
    if (f.ymin < 0 && f.ymax > 0)
        o << "<line x1=\"" << num(f.left) << "\" y1=\"" << num(f.py(0)) << "\" x2=\""
          << num(f.right) << "\" y2=\"" << num(f.py(0)) << "\"/>\n";
    if (f.xmin < 0 && f.xmax > 0)
        o << "<line x1=\"" << num(f.px(0)) << "\" y1=\"" << num(f.top) << "\" x2=\"" << num(f.px(0))
          << "\" y2=\"" << num(f.bottom) << "\"/>\n";
    o << "<rect class=\"frame\" x=\"" << num(f.left) << "\" y=\"" << num(f.top) << "\" width=\""
      << num(f.right - f.left) << "\" height=\"" << num(f.bottom - f.top)
      << "\" fill=\"none\" data-xmin=\"" << exact_num(f.xmin) << "\" data-xmax=\""
      << exact_num(f.xmax) << "\" data-ymin=\"" << exact_num(f.ymin) << "\" data-ymax=\""
      << exact_num(f.ymax) << "\"" << (c.x_log ? " data-xscale=\"log\"" : "") << "/>\n";
    if (c.x_log)
        for (const auto& t : xt) // tick marks inside the frame's lower edge
            o << "<line class=\"tick\" x1=\"" << num(f.px(t.value)) << "\" y1=\"" << num(f.bottom)
              << "\" x2=\"" << num(f.px(t.value)) << "\" y2=\"" << num(f.bottom - (t.major ? 6 : 3))
              << "\"/>\n";
    o << "</g>\n";
    o << "<g class=\"ticks\" fill=\"#333\">\n";
    for (const auto& t : xt)
        if (!t.label.empty())
            o << "<text x=\"" << num(f.px(t.value)) << "\" y=\"" << num(f.bottom + 16)
              << "\" text-anchor=\"middle\">" << text_body(t.label, c.x_log, 12) << "</text>\n";
    for (double y : yt)
        o << "<text x=\"" << num(f.left - 6) << "\" y=\"" << num(f.py(y) + 4)
          << "\" text-anchor=\"end\">" << tick_label(y, ystep) << "</text>\n";
    o << "</g>\n";
    if (!c.xlabel.empty())
        o << "<text class=\"xlabel\" x=\"" << num((f.left + f.right) / 2) << "\" y=\""
          << num(c.height - 14) << "\" text-anchor=\"middle\">" << text_body(c.xlabel, c.markup, 12)
          << "</text>\n";
    if (!c.ylabel.empty())
        o << "<text class=\"ylabel\" transform=\"translate(16," << num((f.top + f.bottom) / 2)
          << ") rotate(-90)\" text-anchor=\"middle\">" << text_body(c.ylabel, c.markup, 12)
          << "</text>\n";

    o << "<g clip-path=\"url(#" << id << "plot)\">\n";
    for (const auto& l : c.lines) {
        point p = l.a, q = l.b;
        if (l.infinite && !clip_infinite(f, l.a, l.b, p, q)) continue;
        o << "<line class=\"guide\"" << attributes(l.info) << " x1=\"" << num(f.px(p.x))
          << "\" y1=\"" << num(f.py(p.y)) << "\" x2=\"" << num(f.px(q.x)) << "\" y2=\""
          << num(f.py(q.y)) << "\" stroke=\"" << l.color << "\" stroke-width=\"" << num(l.width)
          << "\"";
        if (!l.dash.empty()) o << " stroke-dasharray=\"" << l.dash << "\"";
        o << "/>\n";
    }
    for (size_t i = 0; i < c.curves.size(); ++i) {
        const auto& cu = c.curves[i];
        // split at non-finite points
        std::vector<std::vector<point>> runs(1);
        for (auto p : cu.pts) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || (c.x_log && !(p.x > 0))) {
                if (!runs.back().empty()) runs.emplace_back();
                continue;
            }
            runs.back().push_back(p);
        }
        std::vector<std::vector<point>> run_px;
        for (size_t k = 0; k < runs.size(); ++k) {
            if (runs[k].size() < 2) continue;
            o << "<polyline class=\"curve\"" << attributes(cu.info) << " fill=\"none\" stroke=\""
              << col.curve[i] << "\" stroke-width=\"" << num(cu.width)
              << "\" stroke-linejoin=\"round\"";
            if (!cu.dash.empty()) o << " stroke-dasharray=\"" << cu.dash << "\"";
            if (cu.arrow && k + 1 == runs.size()) o << " marker-end=\"url(#" << id << "arrow)\"";
            o << " points=\"";
            for (auto p : runs[k]) o << num(f.px(p.x)) << "," << num(f.py(p.y)) << " ";
            o << "\"/>\n";
            run_px.emplace_back();
            for (auto p : runs[k]) run_px.back().push_back({f.px(p.x), f.py(p.y)});
        }
        if (!cu.arrows_at.empty()) draw_arrows(o, run_px, cu.arrows_at, col.curve[i], cu.width);
    }
    o << "</g>\n<g class=\"markers\">\n";
    for (size_t i = 0; i < c.markers.size(); ++i) {
        const marker& m = c.markers[i];
        if (!std::isfinite(m.at.x) || !std::isfinite(m.at.y)) continue;
        double x = f.px(m.at.x), y = f.py(m.at.y), r = m.size;
        std::string mc = m.color.empty() ? "#222" : m.color;
        std::string data = attributes(m.info) + " data-x=\"" + exact_num(m.at.x) + "\" data-y=\"" +
                           exact_num(m.at.y) + "\"";
        switch (m.shape) {
        case marker::dot:
            o << "<circle class=\"marker\"" << data << " cx=\"" << num(x) << "\" cy=\"" << num(y)
              << "\" r=\"" << num(r * 0.7) << "\" fill=\"" << mc << "\"/>\n";
            break;
        case marker::circle:
            o << "<circle class=\"marker\"" << data << " cx=\"" << num(x) << "\" cy=\"" << num(y)
              << "\" r=\"" << num(r) << "\" fill=\"white\" stroke=\"" << mc
              << "\" stroke-width=\"1.8\"/>\n";
            break;
        case marker::cross:
            o << "<path class=\"marker\"" << data << " d=\"M" << num(x - r) << "," << num(y - r)
              << " L" << num(x + r) << "," << num(y + r) << " M" << num(x - r) << "," << num(y + r)
              << " L" << num(x + r) << "," << num(y - r) << "\" stroke=\"" << mc
              << "\" stroke-width=\"2\"/>\n";
            break;
        case marker::square:
            o << "<rect class=\"marker\"" << data << " x=\"" << num(x - r) << "\" y=\""
              << num(y - r) << "\" width=\"" << num(2 * r) << "\" height=\"" << num(2 * r)
              << "\" fill=\"" << mc << "\"/>\n";
            break;
        case marker::diamond:
            o << "<path class=\"marker\"" << data << " d=\"M" << num(x) << "," << num(y - r) << " L"
              << num(x + r) << "," << num(y) << " L" << num(x) << "," << num(y + r) << " L"
              << num(x - r) << "," << num(y) << " z\" fill=\"" << mc << "\"/>\n";
            break;
        }
    }
    for (size_t i = 0; i < c.markers.size(); ++i) {
        const marker& m = c.markers[i];
        if (m.label.empty() || !std::isfinite(m.at.x) || !std::isfinite(m.at.y)) continue;
        const placed_label& pl = labels[i];
        std::string mc = m.color.empty() ? "#222" : m.color;
        std::string pos = " x=\"" + num(pl.x) + "\" y=\"" + num(pl.y) + "\"";
        if (pl.anchor != "start") pos += " text-anchor=\"" + pl.anchor + "\"";
        std::string body = text_body(m.label, c.markup, 11);
        if (c.place_labels)
            o << "<text" << pos
              << " fill=\"white\" stroke=\"white\" stroke-width=\"3\" stroke-linejoin=\"round\" "
                 "font-size=\"11\">"
              << body << "</text>\n";
        o << "<text class=\"marker-label\"" << attributes(m.info) << pos << " fill=\"" << mc
          << "\" font-size=\"11\">" << body << "</text>\n";
    }
    o << "</g>\n";
    for (const auto& n : c.notes) {
        if (!std::isfinite(n.at.x) || !std::isfinite(n.at.y)) continue;
        std::string pos = " x=\"" + num(f.px(n.at.x)) + "\" y=\"" + num(f.py(n.at.y)) +
                          "\" text-anchor=\"" + n.anchor + "\" font-size=\"" + num(n.size) + "\"";
        std::string body = text_body(n.text, c.markup, n.size);
        if (n.halo) {
            // a pale box behind the text, so that lines under it do not strike it through
            double w = text_width(n.text, c.markup, n.size) + 6, h = 1.25 * n.size;
            double x0 = f.px(n.at.x) - (n.anchor == "middle" ? w / 2
                                        : n.anchor == "end"  ? w - 3
                                                             : 3);
            o << "<rect x=\"" << num(x0) << "\" y=\"" << num(f.py(n.at.y) - 0.95 * n.size)
              << "\" width=\"" << num(w) << "\" height=\"" << num(h)
              << "\" rx=\"3\" fill=\"white\" fill-opacity=\"0.8\"/>\n";
        }
        o << "<text class=\"note\"" << attributes(n.info) << pos << " fill=\"" << n.color << "\">"
          << body << "</text>\n";
    }
    if (!entries.empty()) {
        double x = lbox.x0, y = lbox.y0;
        o << "<g class=\"legend\"><rect x=\"" << num(x) << "\" y=\"" << num(y) << "\" width=\""
          << num(lbox.x1 - lbox.x0) << "\" height=\"" << num(lbox.y1 - lbox.y0)
          << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#ccc\"/>\n";
        for (size_t i = 0; i < entries.size(); ++i) {
            double yy = y + 15 + 18.0 * static_cast<double>(i);
            const auto& e = entries[i];
            if (e.kind == legend_entry::swatch_fill)
                o << "<rect x=\"" << num(x + 6) << "\" y=\"" << num(yy - 10)
                  << "\" width=\"18\" height=\"11\" fill=\"" << e.color
                  << "\" fill-opacity=\"0.45\" stroke=\"" << e.color << "\"/>";
            else {
                o << "<line x1=\"" << num(x + 6) << "\" y1=\"" << num(yy - 4) << "\" x2=\""
                  << num(x + 24) << "\" y2=\"" << num(yy - 4) << "\" stroke=\"" << e.color
                  << "\" stroke-width=\"3\"";
                if (!e.dash.empty()) o << " stroke-dasharray=\"" << e.dash << "\"";
                o << "/>";
            }
            o << "<text x=\"" << num(x + 30) << "\" y=\"" << num(yy) << "\">"
              << text_body(e.label, c.markup, 12) << "</text>\n";
        }
        o << "</g>\n";
    }
    chart_parts out;
    out.body = o.str();
    std::ostringstream head;
    head << "<clipPath id=\"" << id << "plot\"><rect x=\"" << num(f.left) << "\" y=\"" << num(f.top)
         << "\" width=\"" << num(f.right - f.left) << "\" height=\"" << num(f.bottom - f.top)
         << "\"/></clipPath>"
         << "<marker id=\"" << id
         << "arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" "
            "markerHeight=\"7\" "
            "orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" "
            "fill=\"context-stroke\"/></marker>";
    out.defs = head.str();
    return out;
}

std::string svg_head(double width, double height) {
    std::ostringstream head;
    head << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\""
         << num(height) << "\" viewBox=\"0 0 " << num(width) << " " << num(height)
         << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
    head << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    return head.str();
}

// The document with its id placeholder replaced by a prefix from its hash.
std::string with_ids(const std::string& doc) {
    char prefix[24];
    std::snprintf(prefix, sizeof prefix, "sd%08llx-",
                  static_cast<unsigned long long>(fnv1a(doc) & 0xffffffffULL));
    std::string out;
    out.reserve(doc.size() + 64);
    size_t pos = 0, m;
    const size_t mark_len = std::char_traits<char>::length(id_mark);
    while ((m = doc.find(id_mark, pos)) != std::string::npos) {
        out.append(doc, pos, m - pos);
        out += prefix;
        pos = m + mark_len;
    }
    out.append(doc, pos, std::string::npos);
    return out;
}

} // namespace

std::string to_svg(const chart& c) {
    chart_parts p = draw_chart(c, id_mark);
    return with_ids(svg_head(c.width, c.height) + "<defs>" + p.defs + "</defs>\n" + p.body +
                    "</svg>\n");
}

std::string to_svg(const std::vector<chart>& panels) {
    if (panels.size() == 1) return to_svg(panels[0]);
    double width = 0, height = 0;
    for (const auto& c : panels) width = std::max(width, c.width);
    std::string defs, body;
    for (size_t k = 0; k < panels.size(); ++k) {
        const chart& c = panels[k];
        chart_parts p = draw_chart(c, std::string(id_mark) + "p" + std::to_string(k) + "-");
        defs += p.defs;
        body += "<g class=\"panel\"" +
                (c.panel.empty() ? std::string() : " data-panel=\"" + esc(c.panel) + "\"") +
                " transform=\"translate(0," + num(height) + ")\">\n" + p.body + "</g>\n";
        height += c.height;
    }
    return with_ids(svg_head(width, height) + "<defs>" + defs + "</defs>\n" + body + "</svg>\n");
}

} // namespace sdomain::render::svg
