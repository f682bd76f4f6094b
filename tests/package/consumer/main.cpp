// Uses the installed C++ API: parse a transfer function, analyse it, print its poles,
// and write the result as JSON with the library's own renderer.
#include <sdomain/sdomain.h>

#include <iostream>

int main() {
    sdomain::core::context ctx;
    sdomain::core::parse_options opt;
    opt.rational_in_s = true;
    GiNaC::ex g = sdomain::core::parse("(s+3)/((s+1)*(s+2))", ctx, opt).value;
    sdomain::core::tf_result r = sdomain::core::analyze_tf(g, ctx);
    std::cout << "poles:";
    for (const auto& p : r.poles.values_with_multiplicity()) std::cout << " " << sdomain::core::to_text(p);
    std::cout << "\ndc_gain: " << sdomain::core::to_text(r.dc_gain) << "\n";
    sdomain::render::options o;
    o.fmt = sdomain::render::format::json;
    std::string json = sdomain::render::render_tf(r, o);
    std::cout << (json.find("\"type\": 0") != std::string::npos ? "json: ok" : "json: wrong") << "\n";
    return 0;
}
