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
        // the course's example: the computed s^1 entry is 0 -> epsilon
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
    SUBCASE("zero_row_with_one_entry: 2s^2 - 24 (issue 14, item 8)") {
        // the s^1 row is [0]: A(s) = 2s^2 - 24, dA/ds = 4s, first column 2, 4, -24
        core::context ctx;
        auto t = stability::build_routh_table(parse_poly("2*s^2-24", ctx), ctx);
        check_rows(t, {{"2", "-24"}, {"4"}, {"-24"}}, ctx);
        REQUIRE(t.special.size() == 1);
        CHECK(t.special[0].kind == stability::special_kind::zero_row);
        CHECK(t.special[0].power == 1);
        CHECK(same(t.special[0].auxiliary_derivative, 4 * ctx.s()));
        REQUIRE(t.sign_changes);
        CHECK(*t.sign_changes == 1);
    }
    SUBCASE("an even polynomial of degree 2: its one-entry second row is a zero row") {
        core::context ctx;
        auto t = stability::build_routh_table(parse_poly("s^2+4", ctx), ctx);
        check_rows(t, {{"1", "4"}, {"2"}, {"4"}}, ctx);
        REQUIRE(t.special.size() == 1);
        CHECK(t.special[0].kind == stability::special_kind::zero_row);
        CHECK(t.special[0].auxiliary_roots.values_with_multiplicity().size() == 2); // +-2j
        CHECK(*t.sign_changes == 0);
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

TEST_CASE("routh_table_truncation_is_counted_in_sizes (issue 14, item 17)") {
    // The array stops by the size of its entries, never by a clock: the same input stops
    // at the same row on any machine, loaded or not. A small budget pins the behaviour.
    core::context ctx;
    auto p = parse_poly("(s^3-3*s+2)^6", ctx); // epsilon entries that grow
    auto full = stability::build_routh_table(p, ctx);
    CHECK(!full.truncated);
    CHECK(full.rows.size() == 19);
    stability::routh_table_limits small;
    small.table = 400;
    auto a = stability::build_routh_table(p, ctx, true, small);
    auto b = stability::build_routh_table(p, ctx, true, small);
    REQUIRE(a.truncated);
    CHECK(a.truncated_by_total);
    CHECK(a.truncated_at == b.truncated_at);
    CHECK(a.rows.size() == b.rows.size());
    CHECK(a.rows.back().power == a.truncated_at);
    CHECK(!a.sign_changes); // a truncated array counts nothing
    long total = 0;
    for (const auto& row : a.rows)
        for (const auto& e : row.entries) total += stability::entry_size(e, 1L << 40);
    CHECK(total > small.table);
    stability::routh_table_limits entry;
    entry.entry = 30;
    auto c = stability::build_routh_table(p, ctx, true, entry);
    REQUIRE(c.truncated);
    CHECK(!c.truncated_by_total);
    // entry_size: one node per 64 bits of a number (a rational with huge parts costs more)
    CHECK(stability::entry_size(GiNaC::numeric(7), 100) == 1);
    GiNaC::numeric big = GiNaC::numeric(2).power(640);
    CHECK(stability::entry_size(big, 1000) == 11);
    CHECK(stability::entry_size(GiNaC::pow(ctx.s(), 2) + 1, 100) == 5);
}
