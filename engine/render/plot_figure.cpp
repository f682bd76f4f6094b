#include "render/plot_figure.h"

#include "render/json_support.h"
#include "render/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace sdomain::render::plot {

namespace {

json number_or_null(double v) {
    return std::isfinite(v) ? json(v) : json(nullptr);
}

void put_meta(json& o, const svg::meta& m) {
    if (!m.role.empty()) o["role"] = m.role;
    if (!m.name.empty()) o["name"] = m.name;
    for (const auto& [k, s] : m.exact) o[k] = s;
    for (const auto& [k, v] : m.values) o[k + "_value"] = number_or_null(v);
}

void put_facts(json& o, const std::vector<fact>& facts) {
    for (const auto& f : facts) {
        if (!f.text.empty()) o[f.key] = f.text;
        if (f.value) o[f.key + "_value"] = number_or_null(*f.value);
        if (f.text.empty() && !f.value) o[f.key] = nullptr;
    }
}

json point_json(svg::point p) {
    return json::array({number_or_null(p.x), number_or_null(p.y)});
}

json points_json(const std::vector<svg::point>& pts) {
    json a = json::array();
    for (auto p : pts) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            a.push_back(nullptr); // a break
        else
            a.push_back(point_json(p));
    }
    return a;
}

const char* shape_name(svg::marker::shape_t s) {
    switch (s) {
    case svg::marker::dot:
        return "dot";
    case svg::marker::cross:
        return "cross";
    case svg::marker::circle:
        return "circle";
    case svg::marker::square:
        return "square";
    case svg::marker::diamond:
        return "diamond";
    }
    return "dot";
}

void add_elements(const svg::chart& c, bool panels, json& curves, json& markers, json& lines,
                  json& regions, json& texts);

std::string to_json(const figure& f, const std::string& file) {
    const svg::chart& c = f.chart;
    json j;
    j["command"] = "plot";
    j["kind"] = f.kind;
    j["file"] = file.empty() ? json(nullptr) : json(file);
    j["title"] = svg::plain_text(c, c.title);
    j["xlabel"] = svg::plain_text(c, c.xlabel);
    j["ylabel"] = svg::plain_text(c, c.ylabel);
    svg::plot_area a = svg::area_of(c);
    j["x_range"] = {a.xmin, a.xmax};
    j["y_range"] = {a.ymin, a.ymax};
    j["width"] = c.width;
    j["height"] = c.height;
    json systems = json::array();
    for (const auto& s : f.systems) {
        json o;
        o["label"] = s.label;
        o["system"] = s.expression;
        put_facts(o, s.facts);
        systems.push_back(o);
    }
    j["systems"] = systems;
    put_facts(j, f.facts);
    std::vector<const svg::chart*> charts{&c};
    for (const auto& b : f.below) charts.push_back(&b);
    bool panels = charts.size() > 1;
    if (panels) {
        json ps = json::array();
        for (const svg::chart* pc : charts) {
            svg::plot_area pa = svg::area_of(*pc);
            json o;
            o["name"] = pc->panel;
            o["xlabel"] = svg::plain_text(*pc, pc->xlabel);
            o["ylabel"] = svg::plain_text(*pc, pc->ylabel);
            o["x_range"] = {pa.xmin, pa.xmax};
            o["y_range"] = {pa.ymin, pa.ymax};
            o["x_scale"] = pc->x_log ? "log" : "linear";
            ps.push_back(o);
        }
        j["panels"] = ps;
        j["height"] = c.height + [&] {
            double h = 0;
            for (const auto& b : f.below) h += b.height;
            return h;
        }();
    }
    j["x_scale"] = c.x_log ? "log" : "linear";
    // the elements of every panel, each with its panel's name when there are several
    json curves = json::array(), markers = json::array(), lines = json::array(),
         regions = json::array(), texts = json::array();
    for (const svg::chart* pc : charts)
        add_elements(*pc, panels, curves, markers, lines, regions, texts);
    j["curves"] = curves;
    j["markers"] = markers;
    j["lines"] = lines;
    j["regions"] = regions;
    j["texts"] = texts;
    if (!f.tables.empty()) {
        json data = json::array();
        for (const auto& t : f.tables) {
            json o;
            o["label"] = svg::plain_text(c, t.label);
            o["columns"] = t.columns;
            json rows = json::array();
            for (const auto& r : t.rows) {
                json row = json::array();
                for (double v : r) row.push_back(number_or_null(v));
                rows.push_back(row);
            }
            o["rows"] = rows;
            data.push_back(o);
        }
        j["data"] = data;
    }
    j["notes"] = f.notes;
    return dump(j);
}

void add_elements(const svg::chart& c, bool panels, json& curves, json& markers, json& lines,
                  json& regions, json& texts) {
    auto tag = [&](json& o) {
        if (panels) o["panel"] = c.panel;
    };
    for (const auto& cu : c.curves) {
        json o;
        put_meta(o, cu.info);
        tag(o);
        o["label"] = svg::plain_text(c, cu.label);
        o["points"] = points_json(cu.pts);
        curves.push_back(o);
    }
    for (const auto& m : c.markers) {
        json o;
        put_meta(o, m.info);
        tag(o);
        o["label"] = svg::plain_text(c, m.label);
        o["shape"] = shape_name(m.shape);
        o["x"] = number_or_null(m.at.x);
        o["y"] = number_or_null(m.at.y);
        markers.push_back(o);
    }
    for (const auto& l : c.lines) {
        json o;
        put_meta(o, l.info);
        tag(o);
        o["label"] = svg::plain_text(c, l.label);
        o["from"] = point_json(l.a);
        o["to"] = point_json(l.b);
        o["infinite"] = l.infinite;
        lines.push_back(o);
    }
    for (const auto& r : c.regions) {
        json o;
        put_meta(o, r.info);
        tag(o);
        o["label"] = svg::plain_text(c, r.label);
        json parts = json::array();
        if (!r.outline.empty()) parts.push_back(points_json(r.outline));
        for (const auto& p : r.parts) parts.push_back(points_json(p));
        o["polygons"] = parts;
        regions.push_back(o);
    }
    for (const auto& n : c.notes) {
        json o;
        put_meta(o, n.info);
        tag(o);
        o["text"] = svg::plain_text(c, n.text);
        o["at"] = point_json(n.at);
        texts.push_back(o);
    }
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string o = "\"";
    for (char ch : s) o += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return o + "\"";
}

std::string csv_num(double v) {
    if (!std::isfinite(v)) return "";
    char b[40];
    std::snprintf(b, sizeof b, "%.12g", v);
    return b;
}

// The sampled data: one row per sample, the system's label first.
std::string tables_csv(const figure& f) {
    std::ostringstream o;
    o << "system";
    for (const auto& col : f.tables[0].columns) o << "," << col;
    o << "\n";
    for (const auto& t : f.tables)
        for (const auto& r : t.rows) {
            o << csv_field(svg::plain_text(f.chart, t.label));
            for (double v : r) o << "," << csv_num(v);
            o << "\n";
        }
    return o.str();
}

std::string to_csv(const figure& f) {
    if (!f.tables.empty()) return tables_csv(f);
    const svg::chart& c = f.chart;
    std::ostringstream o;
    o << "element,index,segment,role,name,label,x,y\n";
    auto row = [&](const char* el, size_t i, int seg, const svg::meta& m, const std::string& label,
                   svg::point p) {
        o << el << "," << i << "," << seg << "," << csv_field(m.role) << "," << csv_field(m.name)
          << "," << csv_field(svg::plain_text(c, label)) << "," << csv_num(p.x) << ","
          << csv_num(p.y) << "\n";
    };
    for (size_t i = 0; i < c.curves.size(); ++i) {
        int seg = 0;
        for (auto p : c.curves[i].pts) {
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
                ++seg;
                continue;
            }
            row("curve", i, seg, c.curves[i].info, c.curves[i].label, p);
        }
    }
    for (size_t i = 0; i < c.markers.size(); ++i)
        row("marker", i, 0, c.markers[i].info, c.markers[i].label, c.markers[i].at);
    for (size_t i = 0; i < c.lines.size(); ++i) {
        row("line", i, 0, c.lines[i].info, c.lines[i].label, c.lines[i].a);
        row("line", i, 0, c.lines[i].info, c.lines[i].label, c.lines[i].b);
    }
    for (size_t i = 0; i < c.regions.size(); ++i) {
        int seg = 0;
        for (auto p : c.regions[i].outline)
            row("region", i, seg, c.regions[i].info, c.regions[i].label, p);
        for (const auto& part : c.regions[i].parts) {
            ++seg;
            for (auto p : part) row("region", i, seg, c.regions[i].info, c.regions[i].label, p);
        }
    }
    return o.str();
}

math_line fact_line(const fact& f) {
    std::string t = f.text;
    // the approximation as on the picture's labels: 4 significant digits (~ 1.414)
    if (f.value && (t.empty() || t != short_number(*f.value, 4)))
        t += (t.empty() ? "" : "  (~ ") + short_number(*f.value, 4) + (t.empty() ? "" : ")");
    return text_line(t);
}

std::string to_report(const figure& f, const options& opt, const std::string& file) {
    const svg::chart& c = f.chart;
    report r;
    r.title = "plot " + f.kind + (c.title.empty() ? "" : ": " + svg::plain_text(c, c.title));
    std::vector<field> head;
    head.push_back(
        {"picture",
         text_line(file.empty() ? "(not written: give -o FILE.svg or FILE.png)" : file)});
    for (const auto& x : f.facts) head.push_back({x.key, fact_line(x)});
    r.fields(head);
    for (const auto& s : f.systems) {
        std::vector<field> items;
        items.push_back({"system", text_line(s.expression)});
        for (const auto& x : s.facts) items.push_back({x.key, fact_line(x)});
        r.paragraph(s.label);
        r.fields(items);
    }
    std::vector<field> marks;
    std::vector<const svg::chart*> charts{&c};
    for (const auto& b : f.below) charts.push_back(&b);
    for (const svg::chart* pc : charts)
        for (const auto& m : pc->markers)
            if (!m.label.empty())
                marks.push_back({m.info.name.empty() ? m.info.role : m.info.name,
                                 text_line(svg::plain_text(*pc, m.label))});
    if (!marks.empty()) {
        r.paragraph("Marked:");
        r.fields(marks);
    }
    r.notes = f.notes;
    return write(r, opt);
}

} // namespace

std::string short_number(double v, int digits) {
    if (!std::isfinite(v)) return v > 0 ? "oo" : v < 0 ? "-oo" : "nan";
    if (std::abs(v) < 1e-12) return "0";
    char b[48];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    std::string s = b;
    if (s.find('e') == std::string::npos && s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

std::string short_complex(double re, double im, int digits) {
    double scale = std::max(std::abs(re), std::abs(im));
    if (std::abs(im) <= 1e-12 * std::max(1.0, scale)) return short_number(re, digits);
    std::string ims = short_number(std::abs(im), digits) + "j";
    if (std::abs(re) <= 1e-12 * std::max(1.0, scale)) return (im < 0 ? "-" : "") + ims;
    return short_number(re, digits) + (im < 0 ? " - " : " + ") + ims;
}

std::string figure_svg(const figure& f) {
    if (f.below.empty()) return svg::to_svg(f.chart);
    std::vector<svg::chart> panels{f.chart};
    panels.insert(panels.end(), f.below.begin(), f.below.end());
    return svg::to_svg(panels);
}

double figure_width(const figure& f) {
    double w = f.chart.width;
    for (const auto& b : f.below) w = std::max(w, b.width);
    return w;
}

std::string render_figure(const figure& f, const options& opt, const std::string& file) {
    if (opt.fmt == format::json) return to_json(f, file);
    if (opt.fmt == format::csv) return to_csv(f);
    return to_report(f, opt, file);
}

} // namespace sdomain::render::plot
