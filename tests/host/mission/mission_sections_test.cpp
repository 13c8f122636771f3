// The sections beyond the contract ([srp], [scenario], [sensors], [actuators], [firmware], [kalman],
// [montecarlo]): defaults, derived values, and one TEST_CASE per rejected input.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "srpctl/mission/mission.hpp"
#include "test_support.hpp"

namespace srpctl::mission::test {
namespace {

TEST_CASE("defaults of a minimal mission", "[mission]") {
  const Mission m = load_text(M);
  CHECK(m.mission.mu_m3_s2 == 3.986004418e14);
  CHECK(m.plant.model == PlantModel::gravity_gradient);
  CHECK(m.plant.dimension == 2);
  CHECK(m.controller.design == ControllerDesign::lqr);
  CHECK(m.controller.Q == Eigen::MatrixXd::Identity(4, 4));
  CHECK(m.controller.R == Eigen::MatrixXd::Identity(2, 2));
  CHECK(m.controller.gamma_backoff == 1.1);
  CHECK(m.observer.design == ObserverDesign::place);
  CHECK(m.observer.disturbance);
  CHECK(m.observer.poles.size() == 6);
  CHECK_FALSE(m.srp.has_value());
  CHECK_FALSE(m.kalman.has_value());
  CHECK(m.guidance->revolutions == 0);
  CHECK_FALSE(m.guidance->retrograde);
  CHECK(m.scenario.horizon_s == 3000.0);  // the time of flight
  CHECK_FALSE(m.scenario.meco_velocity_m_s.has_value());
  CHECK(m.scenario.injection_position_error_m == Eigen::VectorXd::Zero(2));
  CHECK(m.sensors.position_noise_m == Eigen::VectorXd::Zero(2));
  CHECK_FALSE(m.actuators.max_acceleration_m_s2.has_value());
  CHECK(m.firmware.arithmetics == std::vector<Arithmetic>{Arithmetic::float64, Arithmetic::float32});
  CHECK(m.montecarlo.runs == 100);
}

TEST_CASE("integers are accepted where reals are expected", "[mission]") {
  const Mission m = load_text(replace(M, "time_of_flight = 3000.0", "time_of_flight = 3000"));
  CHECK(m.guidance->time_of_flight_s == 3000.0);
}

TEST_CASE("a full matrix is read row by row", "[mission]") {
  const Mission m = load_text(replace(M, "sample_time = 0.1", "sample_time = 0.1\nR = [[2.0, 0.5], [0.5, 1.0]]"));
  CHECK(m.controller.R(0, 0) == 2.0);
  CHECK(m.controller.R(0, 1) == 0.5);
  CHECK(m.controller.R(1, 0) == 0.5);
  CHECK(m.controller.R(1, 1) == 1.0);
}

TEST_CASE("complex poles in conjugate pairs are accepted, in any order", "[mission]") {
  const Mission m = load_text(replace(M, "poles = [-1.0, -1.1, -1.2,", "poles = [[-1.0, 0.5], -1.1, [-1.0, -0.5],"));
  REQUIRE(m.observer.poles.size() == 6);
  CHECK(m.observer.poles[0] == std::complex<double>(-1.0, 0.5));
  CHECK(m.observer.poles[2] == std::complex<double>(-1.0, -0.5));
}

TEST_CASE("without disturbance states the observer takes one pole per plant state", "[mission]") {
  const Mission m = load_text(replace(M, "poles = [-1.0, -1.1, -1.2, -1.3, -1.4, -1.5]",
                                      "poles = [-1.0, -1.1, -1.2, -1.3]\ndisturbance = false"));
  CHECK(m.observer.poles.size() == 4);
}

// ---- [srp] ----

TEST_CASE("constant SRP from magnitude and incidence follows the paper's Section V", "[mission]") {
  const Mission m = load_text(M + "\n[srp]\nmodel = \"constant\"\nacceleration = 1e-6\nincidence = 0.043\n");
  REQUIRE(m.srp.has_value());
  const double c = std::cos(0.043);
  const double s = std::sin(0.043);
  CHECK(m.srp->constant_acceleration_m_s2(0) == Approx(1e-6 * c * c).epsilon(1e-15));
  CHECK(m.srp->constant_acceleration_m_s2(1) == Approx(1e-6 * s * c).epsilon(1e-15));
  CHECK(m.srp->sun_direction == Eigen::VectorXd::Unit(2, 0));
}

TEST_CASE("the sun direction is normalized", "[mission]") {
  const Mission m = load_text(M + "\n[srp]\nmodel = \"constant\"\nacceleration = 0.0\nsun_direction = [3.0, 4.0]\n");
  CHECK(m.srp->sun_direction(0) == Approx(0.6).epsilon(1e-15));
  CHECK(m.srp->sun_direction(1) == Approx(0.8).epsilon(1e-15));
}

TEST_CASE("SRP without a model is rejected at the [srp] header", "[mission]") {
  const std::string text = M + "\n[srp]\nacceleration = 1e-6\n";
  expect_error(text, at(text, "[srp]"), "srp.model");
}

TEST_CASE("an SRP parameter the chosen model does not use is rejected", "[mission]") {
  const std::string text = M + "\n[srp]\nmodel = \"constant\"\nacceleration = 1e-6\narea = 1.0\n";
  const std::string reason = expect_error(text, after(text, "area = "), "srp.area");
  CHECK(reason.find("not used by model = \"constant\"") != std::string::npos);
}

TEST_CASE("constant SRP given both as magnitude and as vector is rejected", "[mission]") {
  const std::string text =
      M + "\n[srp]\nmodel = \"constant\"\nacceleration = 1e-6\nacceleration_vector = [1e-6, 0.0]\n";
  expect_error(text, at(text, "[1e-6, 0.0]"), "srp.acceleration_vector");
}

TEST_CASE("an incidence of 90 degrees or more is rejected", "[mission]") {
  const std::string text =
      M + "\n[srp]\nmodel = \"flat-plate\"\narea = 1.0\nmass = 10.0\nreflectivity = 0.3\nincidence = 1.6\n";
  expect_error(text, after(text, "incidence = "), "srp.incidence");
}

TEST_CASE("a reflectivity above 1 is rejected", "[mission]") {
  const std::string text = M + "\n[srp]\nmodel = \"flat-plate\"\narea = 1.0\nmass = 10.0\nreflectivity = 1.3\n";
  expect_error(text, after(text, "reflectivity = "), "srp.reflectivity");
}

TEST_CASE("specular plus diffuse reflectivity above 1 is rejected", "[mission]") {
  const std::string text =
      M + "\n[srp]\nmodel = \"flat-plate\"\narea = 1.0\nmass = 10.0\nreflectivity = 0.7\ndiffuse = 0.4\n";
  expect_error(text, after(text, "diffuse = "), "srp.diffuse");
}

TEST_CASE("a flat plate loads its optics and incidence", "[mission]") {
  const Mission m = load_text(M +
                              "\n[srp]\nmodel = \"flat-plate\"\narea = 1.0\nmass = 10.0\nreflectivity = 0.6\n"
                              "diffuse = 0.2\nincidence = 0.3\nshadow = \"cylindrical\"\n");
  CHECK(m.srp->model == SrpModel::flat_plate);
  CHECK(m.srp->reflectivity == 0.6);
  CHECK(m.srp->diffuse == 0.2);
  CHECK(m.srp->incidence_rad == 0.3);
  CHECK(m.srp->solar_flux_W_m2 == 1361.0);
  CHECK(m.srp->shadow == ShadowModel::cylindrical);
}

TEST_CASE("an unknown shadow model is rejected", "[mission]") {
  const std::string text = M + "\n[srp]\nmodel = \"constant\"\nacceleration = 1e-6\nshadow = \"conical\"\n";
  expect_error(text, at(text, "\"conical\""), "srp.shadow");
}

TEST_CASE("a zero sun direction is rejected", "[mission]") {
  const std::string text = M + "\n[srp]\nmodel = \"constant\"\nacceleration = 1e-6\nsun_direction = [0.0, 0.0]\n";
  expect_error(text, at(text, "[0.0, 0.0]\n"), "srp.sun_direction");
}

// ---- [scenario] ----

TEST_CASE("an injection error with the wrong number of axes is rejected", "[mission]") {
  const std::string text = replace(M, "meco_position", "injection_velocity_error = [0.01]\nmeco_position");
  expect_error(text, at(text, "[0.01]"), "scenario.injection_velocity_error");
}

TEST_CASE("an explicit initial state with a physical plant is rejected", "[mission]") {
  const std::string text = replace(M, "meco_position", "initial_state = [0.0, 0.0, 0.0, 0.0]\nmeco_position");
  expect_error(text, at(text, "[0.0, 0.0, 0.0, 0.0]"), "scenario.initial_state");
}

TEST_CASE("a zero relative tolerance is rejected", "[mission]") {
  const std::string text = replace(M, "meco_position", "relative_tolerance = 0.0\nmeco_position");
  expect_error(text, after(text, "relative_tolerance = "), "scenario.relative_tolerance");
}

TEST_CASE("a negative absolute tolerance is rejected", "[mission]") {
  const std::string text = replace(M, "meco_position", "absolute_tolerance = -1e-9\nmeco_position");
  expect_error(text, at(text, "-1e-9"), "scenario.absolute_tolerance");
}

// ---- [sensors] ----

TEST_CASE("a scalar sensor noise applies to every axis", "[mission]") {
  const Mission m = load_text(M + "\n[sensors]\nposition_noise = 2.0\nbias = [0.5, -0.5]\n");
  CHECK(m.sensors.position_noise_m == Eigen::VectorXd::Constant(2, 2.0));
  CHECK(m.sensors.bias_m(1) == -0.5);
}

TEST_CASE("a negative sensor noise is rejected", "[mission]") {
  const std::string text = M + "\n[sensors]\nposition_noise = [1.0, -1.0]\n";
  const std::string reason = expect_error(text, at(text, "-1.0]\n"), "sensors.position_noise");  // at the entry
  CHECK(reason.find("entry 2") != std::string::npos);
}

TEST_CASE("a dropout probability of 1 is rejected", "[mission]") {
  const std::string text = M + "\n[sensors]\ndropout_probability = 1.0\n";
  expect_error(text, after(text, "dropout_probability = "), "sensors.dropout_probability");
}

TEST_CASE("a negative seed is rejected", "[mission]") {
  const std::string text = M + "\n[sensors]\nseed = -3\n";
  expect_error(text, at(text, "-3"), "sensors.seed");
}

// ---- [actuators] ----

TEST_CASE("a zero acceleration limit is rejected", "[mission]") {
  const std::string text = M + "\n[actuators]\nmax_acceleration = 0.0\n";
  expect_error(text, after(text, "max_acceleration = "), "actuators.max_acceleration");
}

TEST_CASE("a negative actuator delay is rejected", "[mission]") {
  const std::string text = M + "\n[actuators]\ndelay_samples = -1\n";
  expect_error(text, after(text, "delay_samples = "), "actuators.delay_samples");
}

// ---- [firmware] ----

TEST_CASE("q31 without declared signal ranges is rejected", "[mission]") {
  const std::string text = M + "\n[firmware]\narithmetics = [\"q31\"]\n";
  expect_error(text, at(text, "[firmware]"), "firmware.position_error_range");
}

TEST_CASE("declared ranges make the per-signal vectors", "[mission]") {
  const Mission m = load_text(M +
                              "\n[firmware]\narithmetics = [\"q31\"]\nposition_error_range = 100.0\n"
                              "velocity_error_range = [1.0, 2.0]\ncommand_range = 0.05\ndisturbance_range = 1e-5\n");
  REQUIRE(m.firmware.state_error_range.has_value());
  CHECK(*m.firmware.state_error_range == (Eigen::VectorXd(4) << 100.0, 100.0, 1.0, 2.0).finished());
  CHECK(*m.firmware.output_error_range == Eigen::VectorXd::Constant(2, 100.0));
  CHECK(*m.firmware.command_range == Eigen::VectorXd::Constant(2, 0.05));
  // double, the reference design, is emitted although only q31 is asked for.
  CHECK(m.firmware.arithmetics == std::vector<Arithmetic>{Arithmetic::float64, Arithmetic::q31});
}

TEST_CASE("a position range without a velocity range is rejected", "[mission]") {
  const std::string text = M + "\n[firmware]\nposition_error_range = 100.0\n";
  expect_error(text, at(text, "[firmware]"), "firmware.velocity_error_range");
}

TEST_CASE("an unknown arithmetic is rejected at the entry", "[mission]") {
  const std::string text = M + "\n[firmware]\narithmetics = [\"double\", \"q15\"]\n";
  expect_error(text, at(text, "\"q15\""), "firmware.arithmetics");
}

TEST_CASE("an arithmetic listed twice is rejected", "[mission]") {
  const std::string text = M + "\n[firmware]\narithmetics = [\"float\", \"double\", \"float\"]\n";
  expect_error(text, at(text, "\"float\"]"), "firmware.arithmetics");
}

TEST_CASE("a negative innovation gate is rejected", "[mission]") {
  const std::string text = M + "\n[firmware]\ninnovation_gate = -5.0\n";
  expect_error(text, at(text, "-5.0"), "firmware.innovation_gate");
}

TEST_CASE("a rejection limit without a gate is rejected", "[mission]") {
  const std::string text = M + "\n[firmware]\nmax_consecutive_rejections = 3\n";
  expect_error(text, after(text, "max_consecutive_rejections = "), "firmware.max_consecutive_rejections");
}

// ---- [kalman] ----

const std::string kKalmanObserver = "[observer]\ndesign = \"kalman\"\n";

TEST_CASE("a Kalman observer without [kalman] is rejected", "[mission]") {
  const std::string text = replace(M, "[observer]\n", kKalmanObserver);
  expect_error(text, "1:1", "kalman");
}

TEST_CASE("a Kalman measurement noise that is not positive definite is rejected", "[mission]") {
  const std::string text = replace(M, "[observer]\n", kKalmanObserver) +
                           "\n[kalman]\nprocess_noise = [1e-12, 1e-12]\nmeasurement_noise = [1.0, "
                           "0.0]\ndisturbance_noise = [1e-18, 1e-18]\n";
  expect_error(text, at(text, "[1.0, 0.0]"), "kalman.measurement_noise");
}

TEST_CASE("a Kalman observer with disturbance states needs their noise", "[mission]") {
  const std::string text = replace(M, "[observer]\n", kKalmanObserver) +
                           "\n[kalman]\nprocess_noise = [1e-12, 1e-12]\nmeasurement_noise = [1.0, 1.0]\n";
  expect_error(text, at(text, "[kalman]"), "kalman.disturbance_noise");
}

TEST_CASE("a Kalman observer loads its noise covariances", "[mission]") {
  const Mission m = load_text(
      replace(replace(M, "poles = [-1.0, -1.1, -1.2, -1.3, -1.4, -1.5]\n", ""), "[observer]\n", kKalmanObserver) +
      "\n[kalman]\nprocess_noise = [1e-12, 1e-12]\nmeasurement_noise = [4.0, 4.0]\ndisturbance_noise = [1e-18, "
      "1e-18]\n");
  REQUIRE(m.kalman.has_value());
  CHECK(m.kalman->measurement_noise == 4.0 * Eigen::MatrixXd::Identity(2, 2));
  CHECK(m.observer.poles.empty());
}

// ---- [montecarlo] ----

TEST_CASE("zero Monte Carlo runs are rejected", "[mission]") {
  const std::string text = M + "\n[montecarlo]\nruns = 0\n";
  expect_error(text, after(text, "runs = "), "montecarlo.runs");
}

TEST_CASE("a negative dispersion is rejected", "[mission]") {
  const std::string text = M + "\n[montecarlo]\nthrust_scale_sigma = -0.1\n";
  expect_error(text, after(text, "thrust_scale_sigma = "), "montecarlo.thrust_scale_sigma");
}

TEST_CASE("SRP dispersions without [srp] are rejected", "[mission]") {
  const std::string text = M + "\n[montecarlo]\nsrp_area_sigma = 0.1\n";
  expect_error(text, after(text, "srp_area_sigma = "), "montecarlo.srp_area_sigma");
}

TEST_CASE("parse_mission names the file it was given in errors", "[mission]") {
  try {
    parse_mission("[mission]\nname = 5\n", "virtual.toml");
    FAIL("expected InputError");
  } catch (const InputError& error) {
    CHECK(std::string(error.what()) == "virtual.toml:2:8: error: mission.name: is an integer; expected a string");
  }
}

}  // namespace
}  // namespace srpctl::mission::test

namespace srpctl::mission::test {
namespace {

TEST_CASE("read_mission_file returns exactly the bytes that are parsed", "[mission]") {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "m.toml";
  const std::string text = kMinimalMission + "# trailing comment without newline";
  write_text(file, text);
  const std::string bytes = read_mission_file(file);
  CHECK(bytes == text);
  CHECK(parse_mission(bytes, file).mission.name == load_mission(file).mission.name);
}

}  // namespace
}  // namespace srpctl::mission::test
