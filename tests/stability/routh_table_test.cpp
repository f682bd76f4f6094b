// The Routh array in the textbook form, with its special cases (course examples).
#include "stability/routh_table.h"

#include "core/context.h"
#include "core/parser.h"

#include "stability/root_count.h"

#include <doctest/doctest.h>

#include <random>

using namespace sdomain;
using GiNaC::ex;

namespace {

core::poly parse_poly(const std::string& text, core::context& ctx) {
    core::parse_options o;
    o.where = core::domain::s_domain;
    return core::poly::from_expr(core::parse(text, ctx, o).value, ctx.s());
}

ex parse_value(const std::string& text, core::context& ctx) {
    core::parse_options o;
    o.where = core::domain::constants;
    return core::parse(text, ctx, o).value;
}

bool same(const ex& a, const ex& b) {
    return GiNaC::normal(a - b).is_zero();
}

// rows[i] == want[i], entry by entry (with "epsilon" for the Routh epsilon)
void check_rows(const stability::routh_table& t, const std::vector<std::vector<std::string>>& want,
                core::context& ctx) {
    REQUIRE(t.rows.size() == want.size());
    GiNaC::exmap eps{{stability::epsilon_symbol(), GiNaC::symbol("e_tmp")}};
    for (size_t i = 0; i < want.size(); ++i) {
        INFO("row " << i);
        REQUIRE(t.rows[i].entries.size() == want[i].size());
        for (size_t j = 0; j < want[i].size(); ++j) {
            std::string w = want[i][j];
            ex got = t.rows[i].entries[j];
            if (w == "epsilon") {
                CHECK(got.is_equal(stability::epsilon_symbol()));
                continue;
            }
            CHECK(same(got, parse_value(w, ctx)));
        }
    }
}

} // namespace

TEST_CASE("stability: Routh array of the course's examples") {
    SUBCASE("regular, two sign changes: s^3 - s^2 + s + 1") {
        core::context ctx;
        auto t = stability::build_routh_table(parse_poly("s^3 - s^2 + s + 1", ctx), ctx);
        check_rows(t, {{"1", "1"}, {"-1", "1"}, {"2"}, {"1"}}, ctx);
        REQUIRE(t.sign_changes);
        CHECK(*t.sign_changes == 2);
        CHECK(t.special.empty());
    }
    SUBCASE("zero first element, imaginary pair: s^3 + 2s^2 + s + 2") {
        core::context ctx;
        auto t = stability::build_routh_table(parse_poly("s^3+2*s^2+s+2", ctx), ctx);
        check_rows(t, {{"1", "1"}, {"2", "2"}, {"epsilon"}, {"2"}}, ctx);
        REQUIRE(t.special.size() == 1);
        CHECK(t.special[0].kind == stability::special_kind::zero_first_element);
        CHECK(t.special[0].power == 1);
        CHECK(t.special[0].sign_above == 1);
        CHECK(t.special[0].sign_below == 1); // same signs: a pair of imaginary roots
        CHECK(*t.sign_changes == 0);
    }
    SUBCASE("zero first element, right half-plane: s^3 - 3s + 2 = (s-1)^2 (s+2)") {
        core::context ctx;
        auto t = stability::build_routh_table(parse_poly("s^3-3*s+2", ctx), ctx);
        REQUIRE(t.rows.size() == 4);
        CHECK(t.rows[1].kind == stability::row_kind::epsilon);
        const ex& e = stability::epsilon_symbol();
        // s^1: -3 - 2/epsilon, as epsilon -> 0+ like -2/epsilon
        CHECK(GiNaC::normal(t.rows[2].entries[0] - (-3 - 2 / e)).is_zero());
        CHECK(t.first_column[2].sign == core::sign::negative);
        CHECK(t.first_column[2].epsilon_order == -1);
        CHECK(same(t.first_column[2].sign_expr, -2));
        CHECK(t.special[0].sign_above == 1);
        CHECK(t.special[0].sign_below == -1);
        CHECK(*t.sign_changes == 2);
    }
    SUBCASE("zero row: s^5 + 2s^4 + 24s^3 + 48s^2 - 25s - 50") {
        core::context ctx;
        auto t =
            stability::build_routh_table(parse_poly("s^5+2*s^4+24*s^3+48*s^2-25*s-50", ctx), ctx);
        check_rows(t,
                   {{"1", "24", "-25"},
                    {"2", "48", "-50"},
                    {"8", "96"},
                    {"24", "-50"},
                    {"338/3"},
                    {"-50"}},
                   ctx);
        REQUIRE(t.special.size() == 1);
        const auto& sc = t.special[0];
        CHECK(sc.kind == stability::special_kind::zero_row);
        CHECK(sc.power == 3);
        const ex& s = ctx.s();
        CHECK(same(sc.auxiliary, 2 * GiNaC::pow(s, 4) + 48 * GiNaC::pow(s, 2) - 50));
        CHECK(same(sc.auxiliary_derivative, 8 * GiNaC::pow(s, 3) + 96 * s));
        REQUIRE(sc.auxiliary_solved);
        // roots +-1 and +-5j
        auto roots = sc.auxiliary_roots.values_with_multiplicity();
        REQUIRE(roots.size() == 4);
        int found = 0;
        for (const ex& want : std::vector<ex>{1, -1, 5 * GiNaC::I, -5 * GiNaC::I})
            for (const ex& r : roots) found += same(r, want);
        CHECK(found == 4);
        CHECK(*t.sign_changes == 1);
    }
    SUBCASE("two gains: s^4 + 2s^2 + (K2 s + K1)(s^2 + 1), the course's table") {
        core::context ctx;
        auto t =
            stability::build_routh_table(parse_poly("s^4 + 2*s^2 + (K2*s + K1)*(s^2+1)", ctx), ctx);
        check_rows(t,
                   {{"1", "2 + K1", "K1"}, {"K2", "K2"}, {"1 + K1", "K1"}, {"K2/(1 + K1)"}, {"K1"}},
                   ctx);
        CHECK(!t.sign_changes); // open
    }
    SUBCASE("a zero row with a parameter and several special cases in one table") {
        core::context ctx;
        // (s^2 + K)(s^2 + 1)(s + 1): a zero row at s^3, then an epsilon at s^1
        auto t = stability::build_routh_table(parse_poly("(s^2+K)*(s^2+1)*(s+1)", ctx), ctx);
        REQUIRE(t.special.size() >= 1);
        CHECK(t.special[0].kind == stability::special_kind::zero_row);
        CHECK(t.special[0].power == 3);
        const ex& s = ctx.s();
        ex k = *ctx.find("K");
        CHECK(same(t.special[0].auxiliary, GiNaC::pow(s, 4) + (1 + k) * GiNaC::pow(s, 2) + k));
        // the roots of the auxiliary polynomial with a parameter: +-j, +-sqrt(-K)
        CHECK(t.special[0].auxiliary_solved);
        CHECK(t.special[0].auxiliary_roots.values_with_multiplicity().size() == 4);
    }
    SUBCASE("an even polynomial: the second row is already zero") {
        core::context ctx;
        auto t = stability::build_routh_table(parse_poly("s^4+5*s^2+4", ctx), ctx);
        REQUIRE(!t.special.empty());
        CHECK(t.special[0].kind == stability::special_kind::zero_row);
        CHECK(t.special[0].power == 3);
        check_rows(t, {{"1", "5", "4"}, {"4", "10"}, {"5/2", "4"}, {"18/5"}, {"4"}}, ctx);
    }
    SUBCASE("entry names follow the course: a0 a2 / a1 a3 / b1 b2 / c1") {
        core::context ctx;
        auto t = stability::build_routh_table(parse_poly("s^4+2*s^3+3*s^2+4*s+5", ctx), ctx);
        CHECK(t.rows[0].names == std::vector<std::string>{"a0", "a2", "a4"});
        CHECK(t.rows[1].names == std::vector<std::string>{"a1", "a3"});
        CHECK(t.rows[2].names == std::vector<std::string>{"b1", "b2"});
        CHECK(t.rows[3].names == std::vector<std::string>{"c1"});
        // b1 = (a1 a2 - a0 a3)/a1 = (2*3 - 1*4)/2 = 1
        CHECK(same(t.rows[2].entries[0], 1));
        CHECK(same(t.rows[2].entries[1], 5));
        CHECK(same(t.rows[3].entries[0], -6)); // c1 = (b1 a3 - a1 b2)/b1 = (4 - 10)/1
    }
}

TEST_CASE("stability: epsilon limits") {
    const ex& e = stability::epsilon_symbol();
    ex coeff;
    int order = 0;
    stability::epsilon_limit(GiNaC::normal((3 * e - 2) / e), coeff, order);
    CHECK(order == -1);
    CHECK(GiNaC::normal(coeff + 2).is_zero());
    stability::epsilon_limit(GiNaC::normal(e * e + 3 * e), coeff, order);
    CHECK(order == 1);
    CHECK(GiNaC::normal(coeff - 3).is_zero());
    stability::epsilon_limit(ex(7), coeff, order);
    CHECK(order == 0);
    CHECK(coeff.is_equal(7));
}

TEST_CASE("stability: the array's sign changes equal the verified count without axis roots") {
    // Routh's theorem (regular arrays) and the epsilon method when no root lies on the
    // imaginary axis: checked against the exact counter on random integer polynomials.
    std::mt19937 rng(31337);
    int regular = 0, epsilon = 0;
    for (int t = 0; t < 2500; ++t) {
        int n = 2 + static_cast<int>(rng() % 7);
        std::vector<ex> c;
        for (int k = 0; k <= n; ++k)
            c.push_back(rng() % 3 == 0 ? 0 : static_cast<int>(rng() % 7) - 3);
        if (c[0].is_zero()) c[0] = 1;
        if (c[n].is_zero()) c[n] = -1;
        core::context ctx;
        core::poly p(c);
        auto t0 = stability::build_routh_table(p, ctx);
        auto counts = stability::count_roots(core::qpoly::from_poly(p));
        bool zero_row = false, eps = false;
        for (const auto& sc : t0.special)
            (sc.kind == stability::special_kind::zero_row ? zero_row : eps) = true;
        if (zero_row || counts.jw > 0) continue;
        REQUIRE(t0.sign_changes);
        CHECK(*t0.sign_changes == counts.rhp);
        (eps ? epsilon : regular) += 1;
    }
    CHECK(regular > 800);
    CHECK(epsilon > 800);
}
