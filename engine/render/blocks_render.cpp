#include "render/blocks_render.h"

#include "blocks/show.h"
#include "core/expr_util.h"
#include "core/print.h"
#include "core/prose.h"
#include "render/json_support.h"
#include "render/report.h"

namespace sdomain::render {

using GiNaC::ex;
using namespace sdomain::blocks; // NOLINT: one writer, many blocks:: names

namespace {

std::string tf_text(const transfer& t) {
    std::string s = fraction_text_signed(t.num, t.den);
    if (!t.delay_factor.is_equal(1)) s = "(" + s + ")*" + core::to_text(t.delay_factor);
    return s;
}

std::string tf_latex(const transfer& t) {
    std::string s = fraction_latex_signed(t.num, t.den);
    if (!t.delay_factor.is_equal(1)) s += " " + core::to_latex(t.delay_factor);
    return s;
}

std::string name(const diagram& d, int i) {
    return d.signals[i].name;
}

json names(const diagram& d, const std::vector<int>& v) {
    json a = json::array();
    for (int i : v) a.push_back(name(d, i));
    return a;
}

linear_form superposition(const blocks_result& r, int o) {
    linear_form f;
    for (const auto& t : r.sol.tfs)
        if (t.output == o && !t.tf.is_zero()) f.push_back({t.input, t.tf});
    return f;
}

math_line ratio(const diagram& d, int o, int u) {
    math_line m;
    m.note(name(d, o) + "/" + name(d, u),
           "\\frac{" + signal_latex(d, o) + "}{" + signal_latex(d, u) + "}");
    return m;
}

// E \to U \to E for a loop (the start repeated), R \to E for a path.
math_line chain_line(const diagram& d, const chain& c, bool loop) {
    std::string l;
    for (size_t k = 0; k < c.signals.size(); ++k)
        l += (k ? " \\to " : "") + signal_latex(d, c.signals[k]);
    if (loop) l += " \\to " + signal_latex(d, c.signals.front());
    return text_line(chain_text(d, c, loop), l);
}

std::string loop_label(size_t l) {
    return "L" + std::to_string(l + 1);
}

json chain_json(const diagram& d, const chain& c, bool loop) {
    json j;
    j["signals"] = names(d, c.signals);
    j["path"] = chain_text(d, c, loop);
    put_expr(j, "gain", c.gain);
    return j;
}

} // namespace

std::string render_blocks(const blocks_result& r, const options& opt) {
    const diagram& d = r.d;
    if (opt.fmt == format::json) {
        json j;
        j["command"] = "blocks";
        j["kind"] = d.from_graph ? "signal_flow_graph" : "equations";
        j["signals"] = [&] {
            json a = json::array();
            for (const auto& s : d.signals) a.push_back(s.name);
            return a;
        }();
        j["inputs"] = names(d, d.inputs);
        j["outputs"] = names(d, d.outputs);
        json eqs = json::array();
        for (int i : d.order) {
            json e;
            e["signal"] = name(d, i);
            linear_form f = d.equation(i);
            e["rhs"] = form_text(f, d);
            e["rhs_latex"] = form_latex(f, d);
            e["line"] = d.signals[i].defined_at.line;
            eqs.push_back(e);
        }
        j["equations"] = eqs;
        json br = json::array();
        for (const auto& b : d.branches) {
            json e;
            e["from"] = name(d, b.from);
            e["to"] = name(d, b.to);
            put_expr(e, "gain", b.gain);
            br.push_back(e);
        }
        j["branches"] = br;
        json tfs = json::array();
        for (const auto& t : r.sol.tfs) {
            json e;
            e["output"] = name(d, t.output);
            e["input"] = name(d, t.input);
            e["tf"] = tf_text(t);
            e["tf_latex"] = tf_latex(t);
            put_expr(e, "numerator", t.num);
            put_expr(e, "denominator", t.den);
            if (!t.delay_factor.is_equal(1)) put_expr(e, "delay_factor", t.delay_factor);
            e["hidden_modes"] = hidden_modes_json(t.hidden_modes);
            tfs.push_back(e);
        }
        j["transfer_functions"] = tfs;
        if (r.characteristic.is_zero())
            j["characteristic"] = nullptr;
        else
            put_expr(j, "characteristic", r.characteristic);
        j["internally_stable"] =
            r.internally_stable ? json(*r.internally_stable) : json(nullptr);
        j["hidden_in_blocks"] = hidden_modes_json(r.hidden_in_blocks);
        json sup = json::array();
        for (int o : d.outputs) {
            json e;
            e["output"] = name(d, o);
            linear_form f = superposition(r, o);
            e["expression"] = form_text(f, d);
            e["expression_latex"] = form_latex(f, d);
            sup.push_back(e);
        }
        j["superposition"] = sup;
        j["cut_signals"] = names(d, r.sol.cut);
        json loops = json::array();
        for (size_t l = 0; l < r.loops.size(); ++l) {
            json e = chain_json(d, r.loops[l], true);
            e["name"] = loop_label(l);
            loops.push_back(e);
        }
        j["loops"] = loops;
        j["loops_complete"] = r.loops_complete;
        if (r.mason) {
            const mason_result& m = *r.mason;
            put_expr(j, "delta", m.delta);
            json nt = json::array();
            for (size_t k = 1; k < m.sets.size(); ++k)
                for (const auto& set : m.sets[k]) {
                    json e;
                    json ls = json::array();
                    ex g = 1;
                    for (int l : set) {
                        ls.push_back(loop_label(static_cast<size_t>(l)));
                        g *= m.loops[l].gain;
                    }
                    e["loops"] = ls;
                    put_expr(e, "gain", g);
                    nt.push_back(e);
                }
            j["non_touching"] = nt;
            json fp = json::array();
            for (const auto& p : m.pairs)
                for (const auto& mp : p.paths) {
                    json e = chain_json(d, mp.path, false);
                    e["input"] = name(d, p.input);
                    e["output"] = name(d, p.output);
                    put_expr(e, "delta_k", mp.cofactor);
                    json un = json::array();
                    for (int l : mp.untouched) un.push_back(loop_label(static_cast<size_t>(l)));
                    e["untouched_loops"] = un;
                    fp.push_back(e);
                }
            j["forward_paths"] = fp;
            json mt = json::array();
            for (const auto& p : m.pairs) {
                json e;
                e["output"] = name(d, p.output);
                e["input"] = name(d, p.input);
                put_expr(e, "numerator", p.numerator);
                put_expr(e, "tf", p.tf);
                mt.push_back(e);
            }
            j["mason"] = mt;
        }
        put_verification(j, r.check, opt.verify);
        j["notes"] = prose_list(r.notes);
        put_steps(j, r.steps, opt);
        return dump(j);
    }

    report rep;
    rep.title = d.from_graph ? "Signal-flow graph" : "Block diagram";
    std::vector<math_line> head;
    for (const auto& t : r.sol.tfs) {
        math_line m = ratio(d, t.output, t.input);
        show_fraction(m.eq(), t.num, t.den);
        if (!t.delay_factor.is_equal(1)) m.note("*", " ") << t.delay_factor;
        head.push_back(m);
    }
    rep.display(head);
    std::vector<field> f;
    auto list = [&](const std::vector<int>& v) {
        std::string p, l;
        for (size_t k = 0; k < v.size(); ++k) {
            p += (k ? ", " : "") + name(d, v[k]);
            l += (k ? ",\\ " : "") + signal_latex(d, v[k]);
        }
        return text_line(p.empty() ? "none" : p, l.empty() ? "\\text{none}" : l);
    };
    f.push_back({"inputs", list(d.inputs)});
    f.push_back({"outputs", list(d.outputs)});
    if (!r.sol.cut.empty()) f.push_back({"loops broken at", list(r.sol.cut)});
    if (r.mason) f.push_back({core::math("Delta", "\\Delta"), expr_line(r.mason->delta)});
    if (!r.characteristic.is_zero()) {
        math_line c;
        c << r.characteristic_shown;
        f.push_back({"characteristic", c});
        if (r.internally_stable)
            f.push_back({"internally stable",
                         text_line(*r.internally_stable
                                       ? "yes"
                                       : "no (a root of the characteristic polynomial in " +
                                             core::math("Re s >= 0", "\\operatorname{Re} s \\ge 0") + ")")});
    }
    if (opt.verify) f.push_back(verification_field(r.check));
    rep.fields(f);
    if (d.inputs.size() > 1) {
        rep.paragraph("Superposition:");
        std::vector<math_line> sup;
        for (int o : d.outputs) sup.push_back(equation_line(d, o, superposition(r, o)));
        rep.display(sup);
    }
    if (!r.loops.empty()) {
        table t;
        t.caption = "Loops";
        t.header = {"loop", "signals", "gain"};
        for (size_t l = 0; l < r.loops.size(); ++l)
            t.rows.push_back({text_line(loop_label(l), "L_{" + std::to_string(l + 1) + "}"),
                              chain_line(d, r.loops[l], true), expr_line(r.loops[l].gain)});
        rep.add_table(t);
    }
    if (r.mason) {
        table t;
        t.caption = "Forward paths (Mason)";
        t.header = {"from", "to", "path", core::math("P_k", "P_k"), core::math("Delta_k", "\\Delta_k")};
        for (const auto& p : r.mason->pairs)
            for (const auto& mp : p.paths)
                t.rows.push_back({text_line(name(d, p.input), signal_latex(d, p.input)),
                                  text_line(name(d, p.output), signal_latex(d, p.output)),
                                  chain_line(d, mp.path, false), expr_line(mp.path.gain),
                                  expr_line(mp.cofactor)});
        if (!t.rows.empty()) rep.add_table(t);
    }
    rep.notes = r.notes;
    rep.steps = &r.steps;
    return write(rep, opt);
}

} // namespace sdomain::render
