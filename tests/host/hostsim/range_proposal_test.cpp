// hostsim ranges' arithmetic (srpctl/hostsim/range_proposal.hpp): the round-up to two significant digits
// (expected texts written by hand) and the fold of per-run maxima (a strictly larger value wins, so the first
// run reaching a maximum keeps it whatever the order of equal ones).
#include "srpctl/hostsim/range_proposal.hpp"

#include <catch2/catch.hpp>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace hs = srpctl::hostsim;

TEST_CASE("round_up_2_significant rounds up to two significant digits") {
  CHECK(hs::round_up_2_significant(1.0) == "1.0");
  CHECK(hs::round_up_2_significant(1.01) == "1.1");
  CHECK(hs::round_up_2_significant(0.999) == "1.0");
  CHECK(hs::round_up_2_significant(9.91) == "10.0");
  CHECK(hs::round_up_2_significant(99.1) == "100.0");
  CHECK(hs::round_up_2_significant(123.0) == "130.0");
  CHECK(hs::round_up_2_significant(0.13) == "0.13");
  CHECK(hs::round_up_2_significant(0.0013) == "0.0013");
  CHECK(hs::round_up_2_significant(1.3e-3 * (1.0 + 1e-15)) == "0.0014");
  CHECK(hs::round_up_2_significant(6.5e-4 * 2.0) == "0.0013");
  CHECK(hs::round_up_2_significant(1.23e-4) == "1.3e-4");
  CHECK(hs::round_up_2_significant(1.0e-7) == "1.0e-7");
  CHECK(hs::round_up_2_significant(120000.0) == "120000.0");
  CHECK(hs::round_up_2_significant(1.2345e10) == "1.3e10");
  for (const double v : {3.0e-9, 0.07, 0.7000000001, 5.55, 42.0, 7.77e7, 1.0 / 3.0}) {
    const std::string t = hs::round_up_2_significant(v);
    const double r = std::strtod(t.c_str(), nullptr);
    CHECK(r >= v);
    CHECK(r <= v * 1.1);
  }
  CHECK_THROWS_AS(hs::round_up_2_significant(0.0), std::invalid_argument);
  CHECK_THROWS_AS(hs::round_up_2_significant(-1.0), std::invalid_argument);
}

TEST_CASE("fold_maxima keeps the first run that reaches each maximum") {
  hs::SignalMaxima a, b, c;
  a.command = {{1.0, -1, 5.0}, {2.0, -1, 6.0}};
  b.command = {{3.0, 0, 1.0}, {2.0, 0, 1.0}};
  c.command = {{3.0, 1, 0.5}, {1.0, 1, 0.5}};
  c.finite = false;
  hs::fold_maxima(a, b);
  hs::fold_maxima(a, c);
  CHECK(a.command[0].value == 3.0);
  CHECK(a.command[0].run == 0);
  CHECK(a.command[0].t_s == 1.0);
  CHECK(a.command[1].run == -1);
  CHECK(a.command[1].t_s == 6.0);
  CHECK_FALSE(a.finite);
}
