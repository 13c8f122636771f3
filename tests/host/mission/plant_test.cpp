// The plant models against identities: the gravity gradient is the Jacobian of two-body gravity (checked
// by central differences), traceless in 3D, with eigenvalues 2 mu/r^3 and -mu/r^3; the planar model is the
// in-plane block of the 3D one; the matrices have the structure B = G = [0; I], C = [I 0]; the paper's constant SRP
// has magnitude w cos theta0 along theta0.
#include "srpctl/mission/plant.hpp"

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "srpctl/mission/mission.hpp"
#include "test_support.hpp"

namespace srpctl::mission::test {
namespace {

constexpr double kMu = 3.986004418e14;

Eigen::VectorXd two_body_acceleration(const Eigen::VectorXd& r) { return -kMu * r / std::pow(r.norm(), 3); }

// Central differences, step h = |r| eps^(1/3): truncation (h/r)^2 and rounding eps r/h are both ~4e-11
// relative to mu/r^3.
Eigen::MatrixXd finite_difference_jacobian(const Eigen::VectorXd& r) {
  const double h = r.norm() * std::cbrt(std::numeric_limits<double>::epsilon());
  Eigen::MatrixXd jacobian(r.size(), r.size());
  for (Eigen::Index j = 0; j < r.size(); ++j) {
    Eigen::VectorXd step = Eigen::VectorXd::Zero(r.size());
    step(j) = h;
    jacobian.col(j) = (two_body_acceleration(r + step) - two_body_acceleration(r - step)) / (2.0 * h);
  }
  return jacobian;
}

TEST_CASE("the gravity gradient is the Jacobian of two-body gravity (3D)", "[mission]") {
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(6878137.0, 0.0, 0.0), Eigen::Vector3d(4292.87e3, 8924.17e3, -1500e3),
                                   Eigen::Vector3d(-2.0e7, 3.0e7, 1.0e7)}) {
    const Eigen::MatrixXd analytic = gravity_gradient(kMu, r);
    const double scale = kMu / std::pow(r.norm(), 3);
    INFO("r = " << r.transpose());
    CHECK((analytic - finite_difference_jacobian(r)).cwiseAbs().maxCoeff() / scale < 1e-9);
  }
}

TEST_CASE("the gravity gradient is the Jacobian of two-body gravity (2D)", "[mission]") {
  const Eigen::Vector2d r(4292.87e3, 8924.17e3);
  const double scale = kMu / std::pow(r.norm(), 3);
  CHECK((gravity_gradient(kMu, r) - finite_difference_jacobian(r)).cwiseAbs().maxCoeff() / scale < 1e-9);
}

TEST_CASE("the 3D gravity gradient is traceless and symmetric", "[mission]") {
  const Eigen::Vector3d r(-2.0e6, 7.1e6, 3.3e6);
  const Eigen::MatrixXd g = gravity_gradient(kMu, r);
  const double scale = kMu / std::pow(r.norm(), 3);
  CHECK(std::abs(g.trace()) / scale < 1e-15 * 8);
  CHECK(g == g.transpose());
}

TEST_CASE("the gravity gradient has eigenvalues 2 mu/r^3 radially and -mu/r^3 across", "[mission]") {
  const Eigen::Vector3d r(3.0e6, -4.0e6, 5.0e6);
  const double scale = kMu / std::pow(r.norm(), 3);
  const Eigen::MatrixXd g = gravity_gradient(kMu, r);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(g);
  CHECK(eigen.eigenvalues()(0) / scale == Approx(-1.0).epsilon(1e-14));
  CHECK(eigen.eigenvalues()(1) / scale == Approx(-1.0).epsilon(1e-14));
  CHECK(eigen.eigenvalues()(2) / scale == Approx(2.0).epsilon(1e-14));
  // The radial direction is the eigenvector of 2 mu/r^3.
  CHECK(((g * r) - 2.0 * scale * r).norm() / (scale * r.norm()) < 1e-14);
}

TEST_CASE("the planar gravity gradient is the in-plane block of the 3D one", "[mission]") {
  const Eigen::Vector2d r2(4292.87e3, 8924.17e3);
  const Eigen::Vector3d r3(r2(0), r2(1), 0.0);
  CHECK((gravity_gradient(kMu, r2) - gravity_gradient(kMu, r3).topLeftCorner(2, 2)).cwiseAbs().maxCoeff() <=
        4 * std::numeric_limits<double>::epsilon() * kMu / std::pow(r2.norm(), 3));
}

TEST_CASE("the gravity gradient rejects the origin and a non-positive mu", "[mission]") {
  CHECK_THROWS_AS(gravity_gradient(kMu, Eigen::Vector2d::Zero()), std::invalid_argument);
  CHECK_THROWS_AS(gravity_gradient(0.0, Eigen::Vector2d(7e6, 0.0)), std::invalid_argument);
}

void check_second_order_structure(const LinearPlant& plant, Eigen::Index d) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(d, d);
  CHECK(plant.A.rows() == 2 * d);
  CHECK(plant.A.topLeftCorner(d, d).isZero(0.0));
  CHECK(plant.A.topRightCorner(d, d) == I);
  CHECK(plant.A.bottomRightCorner(d, d).isZero(0.0));
  CHECK(plant.B.topRows(d).isZero(0.0));
  CHECK(plant.B.bottomRows(d) == I);
  CHECK(plant.C.leftCols(d) == I);
  CHECK(plant.C.rightCols(d).isZero(0.0));
  CHECK(plant.G == plant.B);
}

TEST_CASE("the paper model has +omega^2 on both position axes, omega^2 = mu/r0^3", "[mission]") {
  const Mission m = load_text(kMinimalMission + "\n[plant]\nmodel = \"paper\"\n");
  const LinearPlant plant = build_plant(m);
  check_second_order_structure(plant, 2);
  const double r0 = 7.0e6;
  const double omega_squared = kMu / (r0 * r0 * r0);
  CHECK(plant.A(2, 0) == Approx(omega_squared).epsilon(1e-15));
  CHECK(plant.A(3, 1) == plant.A(2, 0));
  CHECK(plant.A(2, 1) == 0.0);
  CHECK(plant.A(3, 0) == 0.0);
}

TEST_CASE("the gravity-gradient model is +2 omega^2 radial, -omega^2 along-track", "[mission]") {
  // MECO on the x axis: radial = x, along-track = y.
  const Mission m = load_text(kMinimalMission);
  const LinearPlant plant = build_plant(m);
  check_second_order_structure(plant, 2);
  const double omega_squared = kMu / std::pow(7.0e6, 3);
  CHECK(plant.A(2, 0) == Approx(2.0 * omega_squared).epsilon(1e-15));
  CHECK(plant.A(3, 1) == Approx(-omega_squared).epsilon(1e-15));
  CHECK(plant.A(2, 1) == 0.0);
}

TEST_CASE("the 3D gravity-gradient model uses the 3D MECO position", "[mission]") {
  const Mission m = load_mission(std::filesystem::path(SRPCTL_MISSIONS_DIR) / "leo-cubesat.toml");
  const LinearPlant plant = build_plant(m);
  check_second_order_structure(plant, 3);
  CHECK(plant.A.bottomLeftCorner(3, 3) == gravity_gradient(m.mission.mu_m3_s2, m.scenario.meco_position_m));
  CHECK(std::abs(plant.A.bottomLeftCorner(3, 3).trace()) < 1e-20);
}

TEST_CASE("the explicit model is the file's matrices, G defaulting to B", "[mission]") {
  const std::string text = R"([mission]
name = "e"
[plant]
model = "explicit"
A = [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, -2.0, -3.0]]
B = [[0.0], [0.0], [1.0]]
C = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
G = [[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]
[controller]
sample_time = 0.5
[observer]
poles = [-1.0, -2.0, -3.0, -4.0, -5.0]
[scenario]
horizon = 10.0
)";
  const Mission m = load_text(text);
  CHECK(m.dimensions.states == 3);
  CHECK(m.dimensions.inputs == 1);
  CHECK(m.dimensions.outputs == 2);
  CHECK(m.dimensions.disturbances == 2);
  const LinearPlant plant = build_plant(m);
  CHECK(plant.A(2, 2) == -3.0);
  CHECK(plant.C.rows() == 2);
  CHECK(plant.G.cols() == 2);
  const Mission without_g =
      load_text(replace(replace(text, "G = [[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]]\n", ""), "-4.0, -5.0", "-4.0"));
  CHECK(build_plant(without_g).G == build_plant(without_g).B);
}

TEST_CASE("the paper's constant SRP: a = w cos theta0 along the incidence direction, in the orbit plane", "[mission]") {
  const double w = 1e-6, theta = 0.043;
  const Eigen::VectorXd a = paper_srp_acceleration_m_s2(w, theta, 3);
  REQUIRE(a.size() == 3);
  CHECK(a.norm() == Approx(w * std::cos(theta)).epsilon(1e-14));
  CHECK(std::atan2(a(1), a(0)) == Approx(theta).epsilon(1e-14));
  CHECK(a(2) == 0.0);
  CHECK(paper_srp_acceleration_m_s2(w, 0.0, 2) == Eigen::Vector2d(w, 0.0));
}

}  // namespace
}  // namespace srpctl::mission::test
