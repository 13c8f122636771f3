// The committed fault trace (tests/target/traces/faults.trace, docs/trace-format.md), which every target
// replays bit-identically (target.replay.*, compare-digests.sh), through the firmware step of the test
// design in each arithmetic, against the Eigen double-precision reference of the same equations with
// its own fault decisions: the statuses agree step for step and the commands stay within the stated
// bounds (double 2e-14, float 4e-6, q31 3e-7 m/s^2).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "controller_fixture.hpp"

namespace {

using namespace srpctl::test;

struct TraceStep {
  bool valid;
  Vec<double, NY> y;
};

std::vector<TraceStep> read_trace() {
  std::ifstream in(SRPCTL_FAULT_TRACE);
  REQUIRE(in.good());
  std::vector<TraceStep> steps;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      REQUIRE(line == "srpctl-trace 1");
      header = true;
      continue;
    }
    std::istringstream fields(line);
    std::string tag, valid, y0, y1;
    fields >> tag >> valid >> y0 >> y1;
    REQUIRE(tag == "m");
    TraceStep s{valid == "1", {}};
    const std::string hex[NY] = {y0, y1};
    for (std::size_t i = 0; i < NY; ++i) {
      REQUIRE(hex[i].size() == 16);
      const std::uint64_t bits = std::stoull(hex[i], nullptr, 16);
      std::memcpy(&s.y[i], &bits, sizeof bits);
    }
    steps.push_back(s);
  }
  return steps;
}

// The reference with the fault rules of docs/firmware.md, in double: flag, finiteness, range +-1000 m,
// innovation gate 500 m; a rejected measurement propagates only.
struct FaultReference {
  const LoopDesign& d;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(N);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(NU);
  bool initialized = false;
  Rejection step(const TraceStep& s) {
    Rejection r = s.valid ? Rejection::kNone : Rejection::kFlaggedInvalid;
    const Eigen::Vector2d y(s.y[0], s.y[1]);
    if (r == Rejection::kNone && !y.allFinite()) r = Rejection::kNotFinite;
    if (r == Rejection::kNone && y.cwiseAbs().maxCoeff() > 1000.0) r = Rejection::kOutOfRange;
    if (!initialized) {
      if (r == Rejection::kNone) {
        z = d.init * y;
        initialized = true;
      }
    } else {
      const Eigen::VectorXd zbar = d.phi * z + d.gamma * u;
      z = zbar;
      if (r == Rejection::kNone) {
        const Eigen::VectorXd e = y - d.c * zbar;
        if (e.cwiseAbs().maxCoeff() > 500.0)
          r = Rejection::kInnovationGate;
        else
          z = zbar + d.l * e;
      }
    }
    u = initialized ? Eigen::VectorXd((-d.k * z).cwiseMax(-0.02).cwiseMin(0.02)) : Eigen::VectorXd::Zero(NU);
    return r;
  }
};

template <typename Formats>
double replay_against_reference(Rejection* first_mismatch) {
  const std::vector<TraceStep> trace = read_trace();
  REQUIRE(trace.size() == 600);
  const LoopDesign& d = []() -> const LoopDesign& {
    static const LoopDesign design = make_loop_design();
    return design;
  }();
  const auto gains = make_gains<Formats>(d);
  auto fw = srpctl::fw::make_controller(gains);
  FaultReference ref{d};
  double worst = 0.0;
  std::uint32_t rejected = 0;
  *first_mismatch = Rejection::kNone;
  for (const TraceStep& s : trace) {
    Vec<double, NU> u{};
    const auto status = fw.step_si(s.y, s.valid, u);
    const Rejection expected = ref.step(s);
    if (status.rejection != expected && *first_mismatch == Rejection::kNone) *first_mismatch = expected;
    CHECK(status.rejection == expected);
    if (expected != Rejection::kNone) ++rejected;
    for (std::size_t j = 0; j < NU; ++j) worst = std::max(worst, std::abs(u[j] - ref.u(static_cast<Eigen::Index>(j))));
  }
  CHECK(rejected == fw.counters().steps - fw.counters().measurements_used);
  CHECK(fw.counters().not_finite == 4);
  CHECK(fw.counters().flagged_invalid == 17);
  CHECK(fw.counters().degraded_entries == 2);  // the dropout burst and the burst out of range
  return worst;
}

}  // namespace

TEST_CASE("the fault trace: double step equals the Eigen reference within 2e-14 m/s^2", "[controller][replay]") {
  Rejection mismatch;
  const double worst = replay_against_reference<IeeeFormats<double>>(&mismatch);
  INFO("max |u - u_ref| = " << worst << " m/s^2");
  CHECK(worst <= 2e-14);
}

TEST_CASE("the fault trace: float step tracks the Eigen reference within 4e-6 m/s^2", "[controller][replay]") {
  Rejection mismatch;
  const double worst = replay_against_reference<IeeeFormats<float>>(&mismatch);
  INFO("max |u - u_ref| = " << worst << " m/s^2");
  CHECK(worst <= 4e-6);
}

TEST_CASE("the fault trace: q31 step tracks the Eigen reference within 3e-7 m/s^2", "[controller][replay]") {
  Rejection mismatch;
  const double worst = replay_against_reference<Q31Formats>(&mismatch);
  INFO("max |u - u_ref| = " << worst << " m/s^2");
  CHECK(worst <= 3e-7);
}
