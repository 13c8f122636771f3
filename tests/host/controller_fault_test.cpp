// Measurements that lie, and limits: one test per failure mode of the firmware step.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "controller_fixture.hpp"

namespace {

using namespace srpctl::test;
using Double = IeeeFormats<double>;
constexpr std::int32_t kMinRaw() { return std::numeric_limits<std::int32_t>::min(); }
constexpr std::int32_t kMaxRaw() { return std::numeric_limits<std::int32_t>::max(); }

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
  require_propagated_only(run, Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0), true,
                          Rejection::kNotFinite);
  CHECK(run.fw.counters().not_finite == 1);
}

TEST_CASE("infinity in a measurement is rejected as not finite", "[controller][fault]") {
  Running<Double> run(50);
  require_propagated_only(run, Eigen::Vector2d(0.0, -std::numeric_limits<double>::infinity()), true,
                          Rejection::kNotFinite);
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
  const auto gains = make_gains<Double>(loop_design());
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
  const auto gains = make_gains<Double>(loop_design());
  auto fw = srpctl::fw::make_controller(gains);
  Vec<double, NU> u{};
  REQUIRE(fw.step_si(Vec<double, NY>{900.0, -900.0}, true, u).saturated == 0b11u);
  CHECK(u[0] == -0.02);
  CHECK(u[1] == 0.02);
  CHECK(fw.applied_command()[0] == -0.02);
  Eigen::VectorXd z(N);
  for (std::size_t i = 0; i < N; ++i) z(static_cast<Eigen::Index>(i)) = fw.estimate()[i];
  const Eigen::VectorXd predicted = loop_design().phi * z + loop_design().gamma * Eigen::Vector2d(-0.02, 0.02);
  const auto status = fw.step_si(Vec<double, NY>{0.0, 0.0}, false, u);  // propagate only
  CHECK(status.rejection == Rejection::kFlaggedInvalid);
  for (std::size_t i = 0; i < N; ++i)
    CHECK(fw.estimate()[i] == Approx(predicted(static_cast<Eigen::Index>(i))).epsilon(1e-13));
  CHECK(fw.counters().saturated_steps == 2);
}

TEST_CASE("fixed point: a measurement the format cannot represent is rejected, not saturated", "[controller][fault]") {
  const auto gains = make_gains<Q31Formats>(loop_design());
  auto fw = srpctl::fw::make_controller(gains);
  Vec<double, NU> u{};
  // Q<30> normalised by 2000 m holds |y| < 4000 m; 5000 m must not be clamped into a wrong value.
  const auto status = fw.step_si(Vec<double, NY>{5000.0, 0.0}, true, u);
  CHECK(status.rejection == Rejection::kOutOfRange);
  CHECK_FALSE(status.initialized);
  const auto nan_status = fw.step_si(Vec<double, NY>{std::numeric_limits<double>::quiet_NaN(), 0.0}, true, u);
  CHECK(nan_status.rejection == Rejection::kNotFinite);
}

// The norm limit (gains.hpp, norm_limit.hpp limit_norm): after the per-axis limits, a command longer
// than max_norm is scaled to it, the observer propagates with the limited command, the status says so.
template <typename Formats>
void check_norm_limit(double tolerance_m_s2) {
  constexpr double kLimit = 0.015;  // [m/s^2], below the 0.02 per-axis limits' diagonal 0.028
  const auto gains = make_gains<Formats>(loop_design(), 0.02, 500.0, kLimit);
  auto fw = srpctl::fw::make_controller(gains);
  Vec<double, NU> u{};
  // Far off the arc: both axes hit the per-axis limit, then the norm limit.
  REQUIRE(fw.step_si(Vec<double, NY>{900.0, -900.0}, true, u).measurement_used);
  const auto status = fw.step_si(Vec<double, NY>{900.0, -900.0}, true, u);
  CHECK(status.saturated == 0b11u);
  CHECK(status.norm_limited);
  CHECK_FALSE(status.nominal());
  CHECK(fw.counters().norm_limited_steps == 2);
  const double norm = std::hypot(u[0], u[1]);
  CHECK(norm <= kLimit + tolerance_m_s2);
  CHECK(norm >= kLimit - tolerance_m_s2);
  // The direction of the saturated command (-0.02, 0.02) is kept.
  CHECK(std::abs(u[0] + u[1]) <= 2 * tolerance_m_s2);
  // The observer propagates with the limited command: the next, invalid step predicts with it.
  Eigen::VectorXd z(N), ua(NU);
  const Ranges ranges;
  const bool q = srpctl::fw::is_q_v<typename Formats::State>;
  for (std::size_t i = 0; i < N; ++i)
    z(static_cast<Eigen::Index>(i)) =
        srpctl::fw::to_double(fw.estimate()[i]) * (q ? ranges.state(static_cast<Eigen::Index>(i)) : 1.0);
  for (std::size_t j = 0; j < NU; ++j) {
    ua(static_cast<Eigen::Index>(j)) =
        srpctl::fw::to_double(fw.applied_command()[j]) * (q ? ranges.command(static_cast<Eigen::Index>(j)) : 1.0);
    CHECK(ua(static_cast<Eigen::Index>(j)) == u[j]);
  }
  const Eigen::VectorXd predicted = loop_design().phi * z + loop_design().gamma * ua;
  REQUIRE(fw.step_si(Vec<double, NY>{0.0, 0.0}, false, u).rejection == Rejection::kFlaggedInvalid);
  for (std::size_t i = 0; i < N; ++i) {
    const double got = srpctl::fw::to_double(fw.estimate()[i]) * (q ? ranges.state(static_cast<Eigen::Index>(i)) : 1.0);
    const double scale = q ? ranges.state(static_cast<Eigen::Index>(i)) : 1.0;
    // q31: a few LSB of the state (2^-30 of its range); IEEE: a few roundings of the format.
    const double relative = std::is_same_v<typename Formats::State, float> ? 1e-6 : 1e-12;
    CHECK(std::abs(got - predicted(static_cast<Eigen::Index>(i))) <=
          (q ? 4e-9 * scale : relative * (1 + std::abs(got))));
  }
}

TEST_CASE("the norm limit scales the command and the observer propagates with it, double", "[controller][fault]") {
  check_norm_limit<Double>(1e-17);
}
TEST_CASE("the norm limit scales the command and the observer propagates with it, float", "[controller][fault]") {
  check_norm_limit<IeeeFormats<float>>(4e-9);
}
TEST_CASE("the norm limit scales the command and the observer propagates with it, q31", "[controller][fault]") {
  check_norm_limit<Q31Formats>(1e-10);  // LSB of the stored command: 0.05 / 2^30 = 4.7e-11 m/s^2
}

TEST_CASE("without a norm limit the per-axis limits alone apply", "[controller][fault]") {
  const auto gains = make_gains<Double>(loop_design());
  REQUIRE_FALSE(gains.norm_limited);
  auto fw = srpctl::fw::make_controller(gains);
  Vec<double, NU> u{};
  const auto status = fw.step_si(Vec<double, NY>{900.0, -900.0}, true, u);
  CHECK_FALSE(status.norm_limited);
  CHECK(std::hypot(u[0], u[1]) == std::hypot(0.02, 0.02));
}

// Fixed point at the ends: the most negative and largest commands, the smallest and largest limits,
// unequal weights. The limited weighted norm never exceeds the limit by more than one LSB, and the
// scaled command keeps the signs and the ratio to one LSB per axis (reference: long double).
TEST_CASE("fixed point norm limit at the boundaries: no overflow, never longer than the limit", "[controller][fault]") {
  auto g = make_gains<Q31Formats>(loop_design());
  g.norm_limited = true;
  const std::int32_t ends[] = {kMinRaw(), -kMaxRaw(), -1, 0, 1, 3, kMaxRaw() / 3, kMaxRaw()};
  const std::int32_t limits[] = {1, 2, 1000, 1 << 30, kMaxRaw()};
  const std::int32_t weights[] = {1 << 30, (1 << 30) / 7, 1};
  for (const std::int32_t w0 : weights) {
    g.norm_weight = {Q<30>::from_raw(1 << 30), Q<30>::from_raw(w0)};
    for (const std::int32_t limit : limits) {
      g.max_norm = Q<30>::from_raw(limit);
      REQUIRE(srpctl::fw::check_tables(g));
      for (const std::int32_t a : ends)
        for (const std::int32_t b : ends) {
          Vec<Q<30>, NU> u{Q<30>::from_raw(a), Q<30>::from_raw(b)};
          const bool limited = srpctl::fw::limit_norm(g, u);
          const long double wa = static_cast<long double>(a);
          const long double wb = static_cast<long double>(b) * w0 / (1 << 30);
          const long double before = std::sqrt(wa * wa + wb * wb);
          INFO("u = (" << a << ", " << b << "), limit " << limit << ", weight " << w0);
          // The test is on v_j = round(w_j u_j): within 0.5 LSB each, so 0.75 LSB of the norm for 2 axes.
          if (before > static_cast<long double>(limit) + 0.75L) CHECK(limited);
          if (before < static_cast<long double>(limit) - 0.75L) CHECK_FALSE(limited);
          const long double ua = u[0].raw();
          const long double ub = static_cast<long double>(u[1].raw()) * w0 / (1 << 30);
          const long double after = std::sqrt(ua * ua + ub * ub);
          if (limited) {
            CHECK(after <= limit + 1.0L);
            CHECK(after >= limit - 3.0L);
            CHECK(std::abs(ua - wa * limit / before) <= 2.0L);
            CHECK((u[0].raw() == 0 || (u[0].raw() < 0) == (a < 0)));
            CHECK((u[1].raw() == 0 || (u[1].raw() < 0) == (b < 0)));
          } else {
            CHECK(u[0].raw() == a);
            CHECK(u[1].raw() == b);
          }
        }
    }
  }
}

TEST_CASE("tables that break the int64 headroom or the limits are refused", "[controller][fault]") {
  using Ctl = ObserverController<Q31Formats, NX, ND, NU, NY>;
  auto g = make_gains<Q31Formats>(loop_design());
  REQUIRE(srpctl::fw::check_tables(g));
  // Prediction row 0 at F = 61, result shift 31: sum |raw| of Phi - I and Gamma may reach 2^31 - 1.
  auto at_bound = g;
  for (auto& v : at_bound.phi_minus_i[0]) v = Q<31>{};
  for (auto& v : at_bound.gamma[0]) v = Q<31>{};
  at_bound.phi_minus_i[0][0] = Q<31>::from_raw(kMaxRaw());
  CHECK(srpctl::fw::check_tables(at_bound));
  auto beyond = at_bound;
  beyond.gamma[0][1] = Q<31>::from_raw(-1);
  CHECK_FALSE(srpctl::fw::check_tables(beyond));
  auto nan_weight = make_gains<Double>(loop_design(), 0.02, 500.0, 0.015);
  REQUIRE(srpctl::fw::check_tables(nan_weight));
  nan_weight.norm_weight[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(srpctl::fw::check_tables(nan_weight));
  Ctl fw(beyond);
  Vec<double, NU> u{1.0, 1.0};
  const auto status = fw.step_si(Vec<double, NY>{10.0, 10.0}, true, u);
  CHECK(status.tables_rejected);
  CHECK_FALSE(status.initialized);
  CHECK(u == Vec<double, NU>{0.0, 0.0});
}
