// sdomain hurwitz COEFFS: the fast exact stability check of a numeric polynomial given by
// its integer coefficients (for large batches of numeric checks; `routh` gives the table).
#include "cli/common.h"
#include "core/errors.h"
#include "render/hurwitz_render.h"
#include "stability/fast_count.h"

#include <cctype>

namespace sdomain::cli {
namespace {

int run_hurwitz(invocation& inv) {
    std::vector<std::int64_t> c;
    int column = 0;
    if (!stability::parse_coefficients(inv.args[0], c, column)) {
        const std::string& a = inv.args[0];
        size_t i = column > 0 ? static_cast<size_t>(column - 1) : 0, n = 0;
        if (i < a.size() && (a[i] == '-' || a[i] == '+')) ++i;
        while (i + n < a.size() && std::isdigit(static_cast<unsigned char>(a[i + n]))) ++n;
        if (n > 18)
            throw unsupported_error("a coefficient with more than 18 digits; hurwitz works in "
                                    "64-bit integers (use `routh` for numbers of any size)",
                                    column);
        throw input_error("expected integer coefficients, highest power first (e.g. \"1 3 3 1\")", column);
    }
    if (c.size() > 101) throw unsupported_error("degree over the limit of 100 for hurwitz");
    bool nonzero = false;
    for (auto v : c) nonzero = nonzero || v != 0;
    if (!nonzero) throw input_error("the zero polynomial has no root counts");
    stability::fast_counts r = stability::count_roots_fast(c);
    return emit(inv, render::render_hurwitz(c, r, inv.out));
}

const bool registered = register_command({
    "hurwitz",
    "fast exact stability check of integer coefficients (highest power first)",
    "hurwitz \"a0 a1 ... an\"",
    "The Routh array in 64-bit integers decides regular cases; special cases and overflows\n"
    "go to the exact counter (gcd(p(s), p(-s)) and a Sturm chain), so the counts are always\n"
    "exact. Meant for batches: {\"command\": \"hurwitz\", \"args\": [\"1 8 28 56 70 56 28 8 1\"]}.\n"
    "The JSON is one line. Use `routh` for the table and parameters.",
    {},
    1,
    1,
    run_hurwitz,
});

} // namespace
} // namespace sdomain::cli
