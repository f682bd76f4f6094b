// Uses the installed C++ API: a transfer function's poles, the stable gain range of a
// loop, and the result written as JSON by the library's own renderer.
#include <sdomain/sdomain.h>

#include <iostream>

int main() {
    using namespace sdomain;
    core::context ctx;
    core::parse_options opt;
    opt.rational_in_s = true;
    GiNaC::ex g = core::parse("(s+3)/((s+1)*(s+2))", ctx, opt).value;
    core::tf_result r = core::analyze_tf(g, ctx);
    std::cout << "poles:";
    for (const auto& p : r.poles.values_with_multiplicity()) std::cout << " " << core::to_text(p);
    std::cout << "\ndc_gain: " << core::to_text(r.dc_gain) << "\n";

    // For which K is K/(s(s+1)(s+2)) stable in a unity-feedback loop?
    core::context c2;
    GiNaC::ex loop = core::parse("K/(s*(s+1)*(s+2))", c2, opt).value;
    stability::routh_result st = stability::analyze_stability(loop, 1, false, c2);
    for (const auto& iv : st.ranges)
        std::cout << "stable for " << (iv.lower ? iv.lower->text : "-oo") << " < K < "
                  << (iv.upper ? iv.upper->text : "oo") << "\n";

    render::options o;
    o.fmt = render::format::json;
    std::string json = render::render_tf(r, o);
    std::cout << (json.find("\"type\": 0") != std::string::npos ? "json: ok" : "json: wrong") << "\n";
    return 0;
}
