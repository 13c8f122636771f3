// Measurements that lie, and limits: one test per failure mode of the firmware step.
#include <catch2/catch.hpp>

#include <limits>

#include "controller_fixture.hpp"

namespace {

using namespace srpctl::test;
using Double = IeeeFormats<double>;

const LoopDesign& design() {
  static const LoopDesign d = make_loop_design();
  return d;
}

// A controller that has seen `steps` good measurements of a plant starting off the arc.
template <typename Formats>
struct Running {
  Gains<Formats, NX, ND, NU, NY> gains = make_gains<Formats>(design());
  ObserverController<Formats, NX, ND, NU, NY> fw{gains};
  Plant plant{design(), (Eigen::VectorXd(4) << 100.0, 50.0, 0.1, 0.0).finished()};
  Vec<double, NU> u{};

  explicit Running(int steps) {
    for (int k = 0; k < steps; ++k) REQUIRE(step_with(plant.measure()).measurement_used);
  }
  srpctl::fw::StepStatus step_with(const Eigen::VectorXd& y, bool valid = true) {
    const auto status = fw.step_si(Vec<double, NY>{y(0), y(1)}, valid, u);
    plant.advance(Eigen::Vector2d(u[0], u[1]));
    return status;
  }
  // What the estimate becomes when the step only propagates: zbar = Phi z + Gamma u_applied.
  Eigen::VectorXd prediction() const {
    Eigen::VectorXd z(N), ua(NU);
    for (std::size_t i = 0; i < N; ++i) z(static_cast<Eigen::Index>(i)) = fw.estimate()[i];
    for (std::size_t j = 0; j < NU; ++j) ua(static_cast<Eigen::Index>(j)) = fw.applied_command()[j];
    return design().phi * z + design().gamma * ua;
  }
  Eigen::VectorXd estimate() const {
    Eigen::VectorXd z(N);
    for (std::size_t i = 0; i < N; ++i) z(static_cast<Eigen::Index>(i)) = fw.estimate()[i];
    return z;
  }
};

void require_propagated_only(Running<Double>& run, const Eigen::VectorXd& y, bool valid, Rejection expected) {
  const Eigen::VectorXd predicted = run.prediction();
  const auto before = run.fw.counters();
  const auto status = run.step_with(y, valid);
  CHECK(status.initialized);
  CHECK_FALSE(status.measurement_used);
  CHECK(status.rejection == expected);
  CHECK_FALSE(status.nominal());
  CHECK((run.estimate() - predicted).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + predicted.cwiseAbs().maxCoeff()));
  CHECK(run.fw.counters().steps == before.steps + 1);
  CHECK(run.fw.counters().measurements_used == before.measurements_used);
  CHECK(run.fw.counters().consecutive_rejections == before.consecutive_rejections + 1);
}

}  // namespace

TEST_CASE("a measurement flagged invalid is not used and the estimate propagates", "[controller][fault]") {
  Running<Double> run(50);
  require_propagated_only(run, run.plant.measure(), false, Rejection::kFlaggedInvalid);
  CHECK(run.fw.counters().flagged_invalid == 1);
}

TEST_CASE("NaN in a measurement is rejected as not finite", "[controller][fault]") {
  Running<Double> run(50);
  require_propagated_only(run, Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0), true, Rejection::kNotFinite);
  CHECK(run.fw.counters().not_finite == 1);
}

TEST_CASE("infinity in a measurement is rejected as not finite", "[controller][fault]") {
  Running<Double> run(50);
  require_propagated_only(run, Eigen::Vector2d(0.0, -std::numeric_limits<double>::infinity()), true, Rejection::kNotFinite);
  CHECK(run.fw.counters().not_finite == 1);
}

TEST_CASE("a measurement outside the declared range is rejected", "[controller][fault]") {
  Running<Double> run(50);
  require_propagated_only(run, Eigen::Vector2d(1000.5, 0.0), true, Rejection::kOutOfRange);
  CHECK(run.fw.counters().out_of_range == 1);
}

TEST_CASE("an outlier beyond the innovation gate is rejected", "[controller][fault]") {
  Running<Double> run(300);
  const Eigen::VectorXd y = run.plant.measure() + Eigen::Vector2d(0.0, 600.0);  // gate 500 m
  require_propagated_only(run, y, true, Rejection::kInnovationGate);
  CHECK(run.fw.counters().innovation_gate == 1);
}

TEST_CASE("consecutive rejections degrade the loop and good data recovers it", "[controller][fault]") {
  Running<Double> run(50);
  for (std::uint32_t k = 1; k <= 7; ++k) {
    const auto status = run.step_with(run.plant.measure(), false);
    CHECK(status.degraded == (k >= run.gains.degraded_after));
  }
  CHECK(run.fw.counters().degraded_entries == 1);
  const auto good = run.step_with(run.plant.measure());
  CHECK(good.measurement_used);
  CHECK_FALSE(good.degraded);
  CHECK(run.fw.counters().consecutive_rejections == 0);
}

TEST_CASE("initialisation waits for the first valid measurement and commands zero until then", "[controller][fault]") {
  const auto gains = make_gains<Double>(design());
  auto fw = srpctl::fw::make_controller(gains);
  Vec<double, NU> u{1.0, 1.0};
  auto status = fw.step_si(Vec<double, NY>{std::numeric_limits<double>::quiet_NaN(), 0.0}, true, u);
  CHECK_FALSE(status.initialized);
  CHECK(u == Vec<double, NU>{0.0, 0.0});
  status = fw.step_si(Vec<double, NY>{120.0, -40.0}, true, u);
  CHECK(status.initialized);
  CHECK(status.measurement_used);
  CHECK(fw.estimate()[0] == 120.0);
  CHECK(fw.estimate()[1] == -40.0);
  CHECK(fw.estimate()[2] == 0.0);
}

TEST_CASE("reset forgets the estimate and the next valid measurement initialises again", "[controller][fault]") {
  Running<Double> run(50);
  run.fw.reset();
  CHECK_FALSE(run.fw.initialized());
  CHECK(run.fw.counters().resets == 1);
  const Eigen::VectorXd y = run.plant.measure();
  const auto status = run.step_with(y);
  CHECK(status.initialized);
  CHECK(run.fw.estimate()[0] == y(0));
}

TEST_CASE("saturated commands are what the observer propagates with", "[controller][fault]") {
  // A far injection error drives the command into its 0.02 m/s^2 limit.
  const auto gains = make_gains<Double>(design());
  auto fw = srpctl::fw::make_controller(gains);
  Vec<double, NU> u{};
  REQUIRE(fw.step_si(Vec<double, NY>{900.0, -900.0}, true, u).saturated == 0b11u);
  CHECK(u[0] == -0.02);
  CHECK(u[1] == 0.02);
  CHECK(fw.applied_command()[0] == -0.02);
  Eigen::VectorXd z(N);
  for (std::size_t i = 0; i < N; ++i) z(static_cast<Eigen::Index>(i)) = fw.estimate()[i];
  const Eigen::VectorXd predicted = design().phi * z + design().gamma * Eigen::Vector2d(-0.02, 0.02);
  const auto status = fw.step_si(Vec<double, NY>{0.0, 0.0}, false, u);  // propagate only
  CHECK(status.rejection == Rejection::kFlaggedInvalid);
  for (std::size_t i = 0; i < N; ++i) CHECK(fw.estimate()[i] == Approx(predicted(static_cast<Eigen::Index>(i))).epsilon(1e-13));
  CHECK(fw.counters().saturated_steps == 2);
}

TEST_CASE("fixed point: a measurement the format cannot represent is rejected, not saturated", "[controller][fault]") {
  const auto gains = make_gains<Q31Formats>(design());
  auto fw = srpctl::fw::make_controller(gains);
  Vec<double, NU> u{};
  // Q<30> normalised by 2000 m holds |y| < 4000 m; 5000 m must not be clamped into a wrong value.
  const auto status = fw.step_si(Vec<double, NY>{5000.0, 0.0}, true, u);
  CHECK(status.rejection == Rejection::kOutOfRange);
  CHECK_FALSE(status.initialized);
  const auto nan_status = fw.step_si(Vec<double, NY>{std::numeric_limits<double>::quiet_NaN(), 0.0}, true, u);
  CHECK(nan_status.rejection == Rejection::kNotFinite);
}
