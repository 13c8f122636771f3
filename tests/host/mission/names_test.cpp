// The keyword tables (srpctl/mission/names.hpp): each keyword parses back to its enumerator, the lists
// and messages built from them, and the firmware's own spelling and numbering of the arithmetics (it
// cannot include the host's table) checked against the table at compile time.
#include "srpctl/mission/names.hpp"

#include <catch2/catch.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "srpctl/firmware/lanes.hpp"
#include "srpctl/link/messages.hpp"

namespace srpctl::mission {
namespace {

// fw::name and mission::to_string agree, and so do the numberings (lane indices, the HIL link's Arith).
template <fw::Arithmetic F, Arithmetic M>
constexpr bool same_arithmetic() {
  return std::string_view(fw::name(F)) == to_string(M) && static_cast<int>(F) == static_cast<int>(M);
}
static_assert(same_arithmetic<fw::Arithmetic::kDouble, Arithmetic::float64>());
static_assert(same_arithmetic<fw::Arithmetic::kFloat, Arithmetic::float32>());
static_assert(same_arithmetic<fw::Arithmetic::kQ31, Arithmetic::q31>());
static_assert(fw::kArithmeticCount == std::size(Keywords<Arithmetic>::kAll));
static_assert(static_cast<int>(link::Arith::kQ31) == static_cast<int>(Arithmetic::q31));

template <typename Enum>
void check_round_trip() {
  std::set<std::string_view> seen;
  for (const Keyword<Enum>& k : Keywords<Enum>::kAll) {
    INFO(Keywords<Enum>::kWhat << " " << k.text);
    CHECK(seen.insert(k.text).second);  // each spelled once
    CHECK(to_string(k.value) == k.text);
    CHECK(from_string<Enum>(k.text) == k.value);
  }
  CHECK(!from_string<Enum>("no such keyword"));
}

TEST_CASE("every keyword names one enumerator and back", "[mission]") {
  check_round_trip<PlantModel>();
  check_round_trip<ControllerDesign>();
  check_round_trip<ObserverDesign>();
  check_round_trip<SrpModel>();
  check_round_trip<ShadowModel>();
  check_round_trip<LambertBranch>();
  check_round_trip<Arithmetic>();
}

TEST_CASE("keyword lists and the unknown-keyword message", "[mission]") {
  CHECK(keyword_list<Arithmetic>("", " or ") == "double, float or q31");
  CHECK(keyword_list<SrpModel>("\"") == "\"constant\", \"cannonball\", \"flat-plate\"");
  CHECK(keyword_list<ObserverDesign>("\"", " or ") == "\"place\" or \"kalman\"");
  CHECK(unknown_keyword<Arithmetic>("f32") == "unknown arithmetic \"f32\"; expected double, float or q31");
}

TEST_CASE("parse_keyword refuses an unknown name instead of defaulting", "[mission]") {
  CHECK(parse_keyword<Arithmetic>("q31", "x") == Arithmetic::q31);
  try {
    (void)parse_keyword<Arithmetic>("quad", "campaign.json: arithmetic");
    FAIL("parsed");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()) ==
          "campaign.json: arithmetic: unknown arithmetic \"quad\"; expected double, float or q31");
  }
}

}  // namespace
}  // namespace srpctl::mission
