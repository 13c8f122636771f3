// gains_from_design builds, at run time, the very tables gaingen emits into gains.hpp: for every shipped
// mission and every emitted arithmetic the two agree bit for bit (build/generated/<name>/ holds the
// headers srpctl_add_gains generated from missions/*.toml).
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <string>
#include <type_traits>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/gains/explicit_example.hpp"
#include "srpctl/gains/leo_cubesat.hpp"
#include "srpctl/gains/paper.hpp"
#include "srpctl/hostsim/gains_from_design.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

template <typename A>
bool bits_equal(const A& a, const A& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;  // std::array of scalars: no padding inside
}

template <typename GainsT>
void check_equal(const GainsT& runtime, const GainsT& emitted) {
  CHECK(bits_equal(runtime.phi_minus_i, emitted.phi_minus_i));
  CHECK(bits_equal(runtime.gamma, emitted.gamma));
  CHECK(bits_equal(runtime.minus_c, emitted.minus_c));
  CHECK(bits_equal(runtime.l, emitted.l));
  CHECK(bits_equal(runtime.minus_k, emitted.minus_k));
  CHECK(bits_equal(runtime.init, emitted.init));
  CHECK(bits_equal(runtime.u_min, emitted.u_min));
  CHECK(bits_equal(runtime.u_max, emitted.u_max));
  CHECK(bits_equal(runtime.y_min, emitted.y_min));
  CHECK(bits_equal(runtime.y_max, emitted.y_max));
  CHECK(bits_equal(runtime.innovation_gate, emitted.innovation_gate));
  CHECK(runtime.degraded_after == emitted.degraded_after);
  CHECK(bits_equal(runtime.measurement_scale, emitted.measurement_scale));
  CHECK(bits_equal(runtime.command_unit, emitted.command_unit));
  CHECK(runtime.norm_limited == emitted.norm_limited);
  CHECK(bits_equal(runtime.max_norm, emitted.max_norm));
  CHECK(bits_equal(runtime.norm_weight, emitted.norm_weight));
}

template <typename GainsT>
GainsT build(const srpctl::gaingen::Design& d, const srpctl::mission::Mission& m,
             const srpctl::gaingen::QuantizedDesign* q = nullptr) {
  using F = typename GainsT::Fmt;
  return srpctl::hostsim::gains_from_design<F, GainsT::kPlantStates, GainsT::kDisturbanceStates, GainsT::kInputs,
                                            GainsT::kOutputs>(d, m, q);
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

// The member count that guards gains_from_design against a changed fw::Gains counts whole members.
struct ThreeMembers {
  int a;
  std::array<std::array<double, 2>, 3> b;
  srpctl::fw::Q<30> c;
};
static_assert(srpctl::hostsim::detail::aggregate_fields<ThreeMembers>() == 3, "aggregate_fields counts members");
static_assert(srpctl::hostsim::detail::aggregate_fields<srpctl::fw::Gains<srpctl::fw::IeeeFormats<float>, 2, 1, 1, 1>>() == 17,
              "fw::Gains has 17 members");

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

TEST_CASE("gains_from_design refuses tables of other dimensions or Q formats", "[gains]") {
  const auto m = srpctl::mission::load_mission(std::string(SRPCTL_SOURCE_DIR) + "/missions/paper.toml");
  const auto d = srpctl::gaingen::design(m);
  using Wrong = srpctl::fw::Gains<srpctl::fw::IeeeFormats<double>, 4, 0, 2, 2>;  // the design has 2 disturbance states
  CHECK_THROWS_AS(build<Wrong>(d, m), std::invalid_argument);
  const auto q = srpctl::gaingen::quantize(d, m);
  struct OtherFormats : srpctl::gains::paper::Q31Formats {
    using L = srpctl::fw::Q<srpctl::gains::paper::Q31Formats::L::kFracBits == 0 ? 1 : srpctl::gains::paper::Q31Formats::L::kFracBits - 1>;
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

TEST_CASE("gains_from_design refuses a design whose Phi - I has a nonzero disturbance row", "[gains]") {
  PaperDesign p;
  p.d.observer.A(PaperDesign::n, 1) = 0.25;
  CHECK_THROWS_AS(build<PaperDouble>(p.d, p.m), std::invalid_argument);
  CHECK_THROWS_WITH(build<PaperDouble>(p.d, p.m), Contains("gains_from_design: observer.A - I: entry (4, 1) is 0.25;") &&
                                                      Contains("expected Phi - I with zero disturbance rows"));
}

TEST_CASE("gains_from_design refuses a design whose C has a nonzero disturbance column", "[gains]") {
  PaperDesign p;
  p.d.observer.C(0, PaperDesign::n + 1) = -2.0;
  CHECK_THROWS_WITH(build<PaperDouble>(p.d, p.m), Contains("gains_from_design: observer.C: entry (0, 5) is -2;") &&
                                                      Contains("expected C with zero disturbance columns"));
}

TEST_CASE("gains_from_design refuses quantized Phi - I with a nonzero disturbance row", "[gains]") {
  PaperDesign p;
  p.q.phi_minus_i.raw(PaperDesign::n + 1, 0) = 1.0;
  CHECK_THROWS_WITH(build<PaperQ31>(p.d, p.m, &p.q),
                    Contains("gains_from_design: quantized phi_minus_i: entry (5, 0) is 1;"));
}

TEST_CASE("gains_from_design refuses quantized Gamma with a nonzero disturbance row", "[gains]") {
  PaperDesign p;
  p.q.gamma.raw(PaperDesign::n, 0) = -1.0;
  CHECK_THROWS_WITH(build<PaperQ31>(p.d, p.m, &p.q), Contains("gains_from_design: quantized gamma: entry (4, 0) is -1;") &&
                                                         Contains("expected Gamma with zero disturbance rows"));
}

TEST_CASE("gains_from_design refuses quantized C with a nonzero disturbance column", "[gains]") {
  PaperDesign p;
  p.q.c.raw(1, PaperDesign::n) = 1.0;
  CHECK_THROWS_WITH(build<PaperQ31>(p.d, p.m, &p.q), Contains("gains_from_design: quantized c: entry (1, 4) is 1;"));
}
