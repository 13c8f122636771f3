// JsonWriter (gaingen/design/src/json_writer.hpp) against nlohmann::json::dump(2), the format design.json
// had when it was built as an nlohmann tree: the same bytes for the same value.
#include "json_writer.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

using nlohmann::json;
using srpctl::gaingen::JsonWriter;

std::string dumped(const json& j) { return j.dump(2) + "\n"; }

}  // namespace

TEST_CASE("JsonWriter: members written in any order come out in key order, as nlohmann's map holds them",
          "[json_writer]") {
  JsonWriter w;
  w.begin_object();
  w.key("zeta");
  w.integer(1);
  w.key("alpha");
  w.begin_object();
  w.key("b");
  w.boolean(true);
  w.key("B");  // upper case sorts first (byte order)
  w.null();
  w.key("a");
  w.begin_array();
  w.end_array();
  w.end_object();
  w.key("mid");
  w.begin_array();
  w.begin_object();
  w.end_object();
  w.number(0.5);
  w.string("x");
  w.end_array();
  w.end_object();
  const json expected = {
      {"zeta", 1}, {"alpha", {{"b", true}, {"B", nullptr}, {"a", json::array()}}}, {"mid", {json::object(), 0.5, "x"}}};
  CHECK(w.finish() == dumped(expected));
}

TEST_CASE("JsonWriter: doubles print as nlohmann prints them, non-finite ones as null", "[json_writer]") {
  const double specials[] = {0.0,
                             -0.0,
                             1.0,
                             -1.0,
                             0.1,
                             1e-5,
                             1e-300,
                             1e300,
                             1e16,
                             1e15,
                             123456789012345678.0,
                             5e-324,
                             -2.2250738585072014e-308,
                             std::numeric_limits<double>::max(),
                             1.0 / 3.0,
                             2.5e-7,
                             100.0,
                             1e21,
                             1e22};
  JsonWriter w;
  json expected = json::array();
  w.begin_array();
  for (const double x : specials) {
    w.number(x);
    expected.push_back(x);
  }
  // Random bit patterns: every exponent and mantissa, not only round decimals.
  std::mt19937_64 rng(20261217);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof x);
    if (!std::isfinite(x)) continue;
    w.number(x);
    expected.push_back(x);
  }
  w.number(std::numeric_limits<double>::quiet_NaN());
  w.number(std::numeric_limits<double>::infinity());
  w.number(-std::numeric_limits<double>::infinity());
  for (int k = 0; k < 3; ++k) expected.push_back(nullptr);
  w.integer(-9223372036854775807 - 1);
  w.integer(42);
  expected.push_back(std::numeric_limits<std::int64_t>::min());
  expected.push_back(42);
  w.end_array();
  CHECK(w.finish() == dumped(expected));
}

TEST_CASE("JsonWriter: strings are escaped as nlohmann escapes them; text that is not UTF-8 is refused",
          "[json_writer]") {
  const std::string text = std::string("quote \" backslash \\ tab \t newline \n cr \r bs \b ff \f nul ") +
                           std::string(1, '\0') +
                           " unit \x1f del \x7f e-acute \xc3\xa9 euro \xe2\x82\xac g-clef "
                           "\xf0\x9d\x84\x9e slash /";
  JsonWriter w;
  w.string(text);
  CHECK(w.finish() == dumped(json(text)));
  for (const char* bad : {"\xff", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82", "a\x80"}) {
    JsonWriter v;
    CHECK_THROWS_AS(v.string(bad), std::invalid_argument);
    CHECK_THROWS_AS(json(std::string(bad)).dump(), json::type_error);  // nlohmann refuses it too
  }
}

TEST_CASE("JsonWriter: misuse is an internal error", "[json_writer]") {
  {
    JsonWriter w;
    w.begin_object();
    w.key("a");
    w.integer(1);
    w.key("a");
    w.integer(2);
    CHECK_THROWS_AS(w.end_object(), std::logic_error);  // the key twice
  }
  {
    JsonWriter w;
    w.begin_object();
    CHECK_THROWS_AS(w.integer(1), std::logic_error);  // a value without its key
  }
  {
    JsonWriter w;
    w.begin_array();
    CHECK_THROWS_AS(w.key("a"), std::logic_error);
    CHECK_THROWS_AS(w.finish(), std::logic_error);  // unclosed
  }
  {
    JsonWriter w;
    w.integer(1);
    CHECK_THROWS_AS(w.integer(2), std::logic_error);  // a second document
  }
}

TEST_CASE("JsonWriter streamed: the chunks make the same text, each settled before it is passed on", "[json_writer]") {
  // An in-order top level over an array of objects whose members arrive out of order, as design.json's
  // loops do, and a sorted object last: written held whole and streamed in 64-byte chunks.
  const auto write = [](JsonWriter& w) {
    w.begin_object(JsonWriter::Keys::in_order);
    w.key("a_loops");
    w.begin_array();
    for (int i = 0; i < 40; ++i) {
      w.begin_object();
      w.key("z");
      w.number(0.1 * i);
      w.key("m");
      w.begin_array();
      for (int k = 0; k < 5; ++k) w.integer(i * k);
      w.end_array();
      w.key("b");
      w.string("loop " + std::to_string(i));
      w.end_object();
    }
    w.end_array();
    w.key("b_summary");
    w.begin_object();
    w.key("y");
    w.boolean(false);
    w.key("x");
    w.null();
    w.end_object();
    w.end_object();
  };
  json expected = json::object();
  for (int i = 0; i < 40; ++i)
    expected["a_loops"].push_back(
        {{"z", 0.1 * i}, {"m", {0, i, 2 * i, 3 * i, 4 * i}}, {"b", "loop " + std::to_string(i)}});
  expected["b_summary"] = {{"y", false}, {"x", nullptr}};

  JsonWriter whole;
  write(whole);
  const std::string held = whole.finish();
  CHECK(held == dumped(expected));

  std::vector<std::string> chunks;
  JsonWriter streamed([&chunks](std::string_view c) { chunks.emplace_back(c); }, 64);
  write(streamed);
  CHECK(streamed.finish().empty());
  std::string joined;
  for (const std::string& c : chunks) joined += c;
  CHECK(joined == held);
  REQUIRE(chunks.size() > 10);  // passed on loop by loop, not at the end
  for (std::size_t i = 0; i + 1 < chunks.size(); ++i) CHECK(chunks[i].size() >= 64);
}

TEST_CASE("JsonWriter: an in-order object takes its keys in increasing byte order only", "[json_writer]") {
  JsonWriter w;
  w.begin_object(JsonWriter::Keys::in_order);
  w.key("b");
  w.integer(1);
  CHECK_THROWS_AS(w.key("a"), std::logic_error);  // before "b"
  CHECK_THROWS_AS(w.key("b"), std::logic_error);  // twice
  w.key("c");
  w.integer(2);
  w.end_object();
  CHECK(w.finish() == dumped({{"b", 1}, {"c", 2}}));
}

TEST_CASE("design.json of the paper mission is what nlohmann's dump(2) makes of it", "[json_writer]") {
  std::ifstream in(SRPCTL_PAPER_DESIGN_JSON, std::ios::binary);
  REQUIRE(in);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string written = text.str();
  REQUIRE(written.size() > 100000);  // the analysis' curves are in it
  CHECK(dumped(json::parse(written)) == written);
}
