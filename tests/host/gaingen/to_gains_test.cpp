// to_gains builds, at run time, the very tables gaingen emits into gains.hpp from the same stored_tables:
// for every shipped mission and every emitted arithmetic the two agree bit for bit (srpctl_add_mission
// generated the headers from missions/*.toml); same_tables sees a change in any member.
#include "srpctl/gaingen/to_gains.hpp"

#include <array>
#include <catch2/catch.hpp>
#include <string>
#include <type_traits>

#include "srpctl/firmware/lanes.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/gaingen/stored_tables.hpp"
#include "srpctl/gains/explicit_example.hpp"
#include "srpctl/gains/leo_cubesat.hpp"
#include "srpctl/gains/paper.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

srpctl::mission::Arithmetic arithmetic(srpctl::fw::Arithmetic a) {
  return a == srpctl::fw::Arithmetic::kDouble  ? srpctl::mission::Arithmetic::float64
         : a == srpctl::fw::Arithmetic::kFloat ? srpctl::mission::Arithmetic::float32
                                               : srpctl::mission::Arithmetic::q31;
}

template <typename GainsT>
GainsT build(const srpctl::gaingen::Design& d, const srpctl::mission::Mission& m,
             const srpctl::gaingen::QuantizedDesign* q = nullptr) {
  constexpr srpctl::fw::Arithmetic a = srpctl::fw::arithmetic_of<typename GainsT::Fmt>();
  return srpctl::gaingen::to_gains<GainsT>(srpctl::gaingen::stored_tables(d, m, arithmetic(a), q));
}

template <typename GainsT>
void check_equal(const GainsT& runtime, const GainsT& emitted) {
  CHECK(srpctl::gaingen::same_tables(runtime, emitted));
}

template <typename Double, typename Float, typename Q31>
void check_mission(const char* file, const Double& k_double, const Float& k_float, const Q31& k_q31) {
  const auto m = srpctl::mission::load_mission(std::string(SRPCTL_SOURCE_DIR) + "/missions/" + file);
  const auto d = srpctl::gaingen::design(m);
  const auto q = srpctl::gaingen::quantize(d, m);
  check_equal(build<Double>(d, m), k_double);
  check_equal(build<Float>(d, m), k_float);
  check_equal(build<Q31>(d, m, &q), k_q31);
}

// The member count that guards to_gains against a changed fw::Gains counts whole members.
struct ThreeMembers {
  int a;
  std::array<std::array<double, 2>, 3> b;
  srpctl::fw::Q<30> c;
};
static_assert(srpctl::gaingen::detail::aggregate_fields<ThreeMembers>() == 3, "aggregate_fields counts members");
static_assert(
    srpctl::gaingen::detail::aggregate_fields<srpctl::fw::Gains<srpctl::fw::IeeeFormats<float>, 2, 1, 1, 1>>() ==
        srpctl::gaingen::detail::listed_fields<srpctl::fw::Gains<srpctl::fw::IeeeFormats<float>, 2, 1, 1, 1>>(),
    "fw::for_each_field lists every member");

}  // namespace

TEST_CASE("run-time tables equal the emitted gains.hpp of missions/paper.toml bit for bit", "[gains]") {
  namespace g = srpctl::gains::paper;
  check_mission("paper.toml", g::kDouble, g::kFloat, g::kQ31);
}

TEST_CASE("run-time tables equal the emitted gains.hpp of missions/leo-cubesat.toml bit for bit", "[gains]") {
  namespace g = srpctl::gains::leo_cubesat;
  check_mission("leo-cubesat.toml", g::kDouble, g::kFloat, g::kQ31);
}

TEST_CASE("run-time tables equal the emitted gains.hpp of missions/explicit-example.toml bit for bit", "[gains]") {
  namespace g = srpctl::gains::explicit_example;
  check_mission("explicit-example.toml", g::kDouble, g::kFloat, g::kQ31);
}

TEST_CASE("to_gains refuses tables of other dimensions or Q formats", "[gains]") {
  const auto m = srpctl::mission::load_mission(std::string(SRPCTL_SOURCE_DIR) + "/missions/paper.toml");
  const auto d = srpctl::gaingen::design(m);
  using Wrong = srpctl::fw::Gains<srpctl::fw::IeeeFormats<double>, 4, 0, 2, 2>;  // the design has 2 disturbance states
  CHECK_THROWS_AS(build<Wrong>(d, m), std::invalid_argument);
  const auto q = srpctl::gaingen::quantize(d, m);
  struct OtherFormats : srpctl::gains::paper::Q31Formats {
    using L = srpctl::fw::Q<
        srpctl::gains::paper::Q31Formats::L::kFracBits == 0 ? 1 : srpctl::gains::paper::Q31Formats::L::kFracBits - 1>;
  };
  using WrongQ = srpctl::fw::Gains<OtherFormats, 4, 2, 2, 2>;
  CHECK_THROWS_AS(build<WrongQ>(d, m, &q), std::invalid_argument);
  CHECK_THROWS_AS(build<WrongQ>(d, m, nullptr), std::invalid_argument);
}

// The tables store only the plant rows of Phi - I and Gamma and the plant columns of C (firmware
// gains.hpp): a design whose dropped parts are not zero is refused before anything is dropped, one test
// per matrix and source. gaingen::design builds the structure, so these are the paper's design with one
// entry changed, as a bug would change it.
namespace {

using Catch::Matchers::Contains;
using PaperDouble = std::remove_const_t<decltype(srpctl::gains::paper::kDouble)>;
using PaperQ31 = std::remove_const_t<decltype(srpctl::gains::paper::kQ31)>;

struct PaperDesign {
  srpctl::mission::Mission m = srpctl::mission::load_mission(std::string(SRPCTL_SOURCE_DIR) + "/missions/paper.toml");
  srpctl::gaingen::Design d = srpctl::gaingen::design(m);
  srpctl::gaingen::QuantizedDesign q = srpctl::gaingen::quantize(d, m);
  static constexpr Eigen::Index n = srpctl::gains::paper::kPlantStates;
};

}  // namespace

TEST_CASE("to_gains refuses a design whose Phi - I has a nonzero disturbance row", "[gains]") {
  PaperDesign p;
  p.d.observer.A(PaperDesign::n, 1) = 0.25;
  CHECK_THROWS_AS(build<PaperDouble>(p.d, p.m), std::invalid_argument);
  CHECK_THROWS_WITH(build<PaperDouble>(p.d, p.m), Contains("gains.hpp: observer.A - I: entry (4, 1) is 0.25;") &&
                                                      Contains("expected Phi - I with zero disturbance rows"));
}

TEST_CASE("to_gains refuses a design whose C has a nonzero disturbance column", "[gains]") {
  PaperDesign p;
  p.d.observer.C(0, PaperDesign::n + 1) = -2.0;
  CHECK_THROWS_WITH(build<PaperDouble>(p.d, p.m), Contains("gains.hpp: observer.C: entry (0, 5) is -2;") &&
                                                      Contains("expected C with zero disturbance columns"));
}

TEST_CASE("to_gains refuses quantized Phi - I with a nonzero disturbance row", "[gains]") {
  PaperDesign p;
  p.q.phi_minus_i.raw(PaperDesign::n + 1, 0) = 1.0;
  CHECK_THROWS_WITH(build<PaperQ31>(p.d, p.m, &p.q), Contains("gains.hpp: quantized phi_minus_i: entry (5, 0) is 1;"));
}

TEST_CASE("to_gains refuses quantized Gamma with a nonzero disturbance row", "[gains]") {
  PaperDesign p;
  p.q.gamma.raw(PaperDesign::n, 0) = -1.0;
  CHECK_THROWS_WITH(build<PaperQ31>(p.d, p.m, &p.q), Contains("gains.hpp: quantized gamma: entry (4, 0) is -1;") &&
                                                         Contains("expected Gamma with zero disturbance rows"));
}

TEST_CASE("to_gains refuses quantized C with a nonzero disturbance column", "[gains]") {
  PaperDesign p;
  p.q.c.raw(1, PaperDesign::n) = 1.0;
  CHECK_THROWS_WITH(build<PaperQ31>(p.d, p.m, &p.q), Contains("gains.hpp: quantized c: entry (1, 4) is 1;"));
}

TEST_CASE("same_tables sees a change in any one member", "[gains]") {
  using G = std::remove_const_t<decltype(srpctl::gains::paper::kQ31)>;
  const G& emitted = srpctl::gains::paper::kQ31;
  std::size_t members = 0;
  for (std::size_t changed = 0;; ++changed) {
    G g = emitted;
    std::size_t i = 0;
    bool done = true;
    srpctl::fw::for_each_field(
        [&](const char* name, auto& member) {
          using T = std::decay_t<decltype(member)>;
          if (i++ != changed) return;
          done = false;
          INFO(name);
          if constexpr (std::is_same_v<T, bool>) {
            member = !member;
          } else if constexpr (std::is_same_v<T, std::uint32_t>) {
            member += 1;
          } else if constexpr (srpctl::fw::is_q_v<T>) {
            member = T::from_raw(member.raw() ^ 1);
          } else if constexpr (std::is_same_v<T, srpctl::fw::Vec<double, std::tuple_size_v<T>>>) {
            member[0] = -member[0] - 1.0;
          } else if constexpr (srpctl::fw::is_q_v<std::decay_t<decltype(member[0])>>) {
            member[0] = std::decay_t<decltype(member[0])>::from_raw(member[0].raw() ^ 1);
          } else {
            member[0][0] = std::decay_t<decltype(member[0][0])>::from_raw(member[0][0].raw() ^ 1);
          }
        },
        g);
    if (done) break;
    CHECK_FALSE(srpctl::gaingen::same_tables(g, emitted));
    ++members;
  }
  CHECK(members == srpctl::gaingen::detail::aggregate_fields<G>());
  CHECK(srpctl::gaingen::same_tables(emitted, emitted));
}
