// The shipped missions load, validate, and carry the numbers their comments state, in SI units.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "srpctl/mission/mission.hpp"
#include "srpctl/mission/plant.hpp"

namespace srpctl::mission::test {
namespace {

#include "../../reference/mission/shipped_mission_numbers.inc"

const std::filesystem::path kMissions = SRPCTL_MISSIONS_DIR;

TEST_CASE("paper.toml loads and is the paper's Section V scenario in SI units", "[mission]") {
  const Mission m = load_mission(kMissions / "paper.toml");
  CHECK(m.mission.name == "paper");
  CHECK(m.plant.model == PlantModel::paper);
  CHECK(m.dimensions.states == 4);
  CHECK(m.dimensions.inputs == 2);
  CHECK(m.dimensions.outputs == 2);
  CHECK(m.dimensions.disturbances == 2);
  CHECK(m.controller.sample_time_s == 0.1);
  CHECK(m.scenario.horizon_s == 4000.0);
  CHECK(m.guidance->time_of_flight_s == 4000.0);
  CHECK(m.observer.disturbance);
  CHECK(m.observer.poles.size() == 6);
  // km in the paper, m here: |MECO| = |(4292.87, 8924.17)| km.
  CHECK(m.scenario.meco_position_m.norm() == Approx(kPaperMecoRadius_m).epsilon(1e-15));
  CHECK(m.scenario.meco_position_m(0) == 4292.87e3);
  CHECK(*m.scenario.meco_velocity_m_s == (Eigen::VectorXd(2) << 7800.0, 0.0).finished());
  // w = 1e-9 km/s^2 = 1e-6 m/s^2 at theta0 = 0.043 rad.
  REQUIRE(m.srp.has_value());
  CHECK(m.srp->model == SrpModel::constant);
  CHECK(*m.srp->constant_magnitude_m_s2 * 1e-3 == Approx(1e-9).epsilon(1e-15));
  CHECK(m.srp->constant_acceleration_m_s2.norm() == Approx(1e-6 * std::cos(0.043)).epsilon(1e-15));
  CHECK(m.srp->shadow == ShadowModel::none);
  // docs/design.md 6.2: omega^2 = mu / r0^3 ~ 4.1e-7 s^-2, not 0.004865.
  const LinearPlant plant = build_plant(m);
  CHECK(plant.A(2, 0) == Approx(kPaperOmegaSquared_s2).epsilon(1e-14));
  CHECK(plant.A(2, 0) == Approx(4.1e-7).epsilon(0.01));
  CHECK_FALSE(m.actuators.max_acceleration_m_s2.has_value());  // docs/design.md 6.6: no saturation
  REQUIRE(m.firmware.state_error_range.has_value());
}

TEST_CASE("leo-cubesat.toml loads: 500 km LEO, cannonball SRP, bounded thrust", "[mission]") {
  const Mission m = load_mission(kMissions / "leo-cubesat.toml");
  CHECK(m.plant.model == PlantModel::gravity_gradient);
  CHECK(m.dimensions.states == 6);
  CHECK(m.dimensions.disturbances == 3);
  CHECK(m.observer.poles.size() == 9);
  const double earth_radius_m = 6378137.0;  // WGS-84 equatorial
  CHECK(m.scenario.meco_position_m.norm() - earth_radius_m == 500e3);
  // The target is 1 km above the circular orbit, n * tof along it, on a 51.6 deg plane (rounded to 1 m).
  const Eigen::VectorXd& target = m.guidance->target_position_m;
  CHECK(std::abs(target.norm() - (m.scenario.meco_position_m.norm() + 1000.0)) < 1.0);
  const double angle =
      std::acos(target.dot(m.scenario.meco_position_m) / (target.norm() * m.scenario.meco_position_m.norm()));
  CHECK(angle == Approx(kLeoTransferAngle_rad).epsilon(1e-6));
  CHECK(std::atan2(target(2), target(1)) * 180.0 / std::acos(-1.0) == Approx(51.6).epsilon(1e-6));
  // SRP: A/m = 0.0225 m^2/kg, Cr A/m Phi/c ~ 1.3e-7 m/s^2.
  REQUIRE(m.srp.has_value());
  CHECK(m.srp->model == SrpModel::cannonball);
  CHECK(m.srp->area_m2 / m.srp->mass_kg == Approx(0.0225).epsilon(1e-15));
  const double speed_of_light_m_s = 299792458.0;
  CHECK(m.srp->cr * m.srp->area_m2 / m.srp->mass_kg * m.srp->solar_flux_W_m2 / speed_of_light_m_s ==
        Approx(kLeoSrpAcceleration_m_s2).epsilon(1e-14));
  CHECK(m.srp->shadow == ShadowModel::cylindrical);
  CHECK(*m.actuators.max_acceleration_m_s2 == Eigen::VectorXd::Constant(3, 1e-3));
  CHECK(m.scenario.injection_position_error_m.cwiseAbs().maxCoeff() <= 10.0);    // metres
  CHECK(m.scenario.injection_velocity_error_m_s.cwiseAbs().maxCoeff() <= 0.05);  // cm/s
  CHECK_FALSE(m.scenario.meco_velocity_m_s.has_value());
  CHECK(m.montecarlo.runs == 200);
  // The innovation gate is wide against the noise (it gates outliers, not noise).
  CHECK(*m.firmware.innovation_gate_m > 10.0 * m.sensors.position_noise_m.maxCoeff());
}

TEST_CASE("leo-orbit-raise.toml loads: 420 to 430 km at 97.4 deg under the full force model", "[mission]") {
  const Mission m = load_mission(kMissions / "leo-orbit-raise.toml");
  CHECK(m.plant.model == PlantModel::gravity_gradient);
  CHECK(m.plant.dimension == 3);
  REQUIRE(m.forces.has_value());
  CHECK(m.forces->models ==
        std::vector<ForceName>{ForceName::field, ForceName::drag, ForceName::sun, ForceName::moon, ForceName::srp});
  CHECK(m.forces->degree == 20);
  CHECK(m.forces->order == 20);
  CHECK(m.forces->mass_kg == m.srp->mass_kg);
  CHECK(m.srp->shadow == ShadowModel::conical);
  CHECK(m.guidance->reference == GuidanceReference::corrected);
  CHECK(m.guidance->retrograde);  // i > 90 deg: the orbit turns clockwise about +z
  const double earth_radius_m = 6378137.0;
  CHECK(m.scenario.meco_position_m.norm() - earth_radius_m == Approx(420e3).margin(1e-6));
  CHECK(m.guidance->target_position_m.norm() - earth_radius_m == Approx(430e3).margin(1e-6));
  // The orbit normal of MECO and target (the motion goes 154.7 deg from one to the other): inclination 97.4 deg.
  const Eigen::Vector3d r1 = m.scenario.meco_position_m, r2 = m.guidance->target_position_m;
  const Eigen::Vector3d h = r1.cross(r2).normalized();
  CHECK(std::acos(h.z()) * 180.0 / std::acos(-1.0) == Approx(97.4).epsilon(1e-12));
  CHECK(*m.mission.epoch_utc == "2026-06-21T06:00:00Z");
  CHECK(m.montecarlo.drag_coefficient_sigma > 0.0);
}

TEST_CASE("explicit-example.toml loads: explicit matrices, G = B, Kalman observer", "[mission]") {
  const Mission m = load_mission(kMissions / "explicit-example.toml");
  CHECK(m.plant.model == PlantModel::explicit_matrices);
  CHECK(m.dimensions.states == 2);
  CHECK(m.dimensions.inputs == 1);
  CHECK(m.dimensions.outputs == 1);
  CHECK(m.dimensions.disturbances == 1);
  CHECK(m.plant.G == m.plant.B);
  CHECK_FALSE(m.guidance.has_value());
  CHECK(m.observer.design == ObserverDesign::kalman);
  REQUIRE(m.kalman.has_value());
  // Its measurement noise covariance is the sensor noise variance it says it is.
  CHECK(m.kalman->measurement_noise(0, 0) ==
        Approx(m.sensors.position_noise_m(0) * m.sensors.position_noise_m(0)).epsilon(1e-15));
  const LinearPlant plant = build_plant(m);
  CHECK(plant.A == m.plant.A);
  CHECK(plant.G == m.plant.B);
}

TEST_CASE("every shipped mission loads", "[mission]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kMissions)) {
    if (entry.path().extension() != ".toml") continue;
    INFO(entry.path());
    const Mission m = load_mission(entry.path());
    CHECK_FALSE(m.mission.name.empty());
    CHECK(m.mission.name + ".toml" == entry.path().filename().string());
    ++count;
  }
  CHECK(count >= 3);
}

}  // namespace
}  // namespace srpctl::mission::test
