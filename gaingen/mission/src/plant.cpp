#include "srpctl/mission/plant.hpp"

#include <cmath>
#include <stdexcept>

namespace srpctl::mission {
namespace {

LinearPlant second_order_plant(const Eigen::MatrixXd& stiffness, const Eigen::MatrixXd& damping = Eigen::MatrixXd()) {
  const Eigen::Index d = stiffness.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(d, d);
  LinearPlant plant;
  plant.A = Eigen::MatrixXd::Zero(2 * d, 2 * d);
  plant.A.topRightCorner(d, d) = identity;
  plant.A.bottomLeftCorner(d, d) = stiffness;
  if (damping.size() != 0) plant.A.bottomRightCorner(d, d) = damping;
  plant.B = Eigen::MatrixXd::Zero(2 * d, d);
  plant.B.bottomRows(d) = identity;
  plant.C = Eigen::MatrixXd::Zero(d, 2 * d);
  plant.C.leftCols(d) = identity;
  plant.G = plant.B;
  return plant;
}

}  // namespace

Eigen::MatrixXd gravity_gradient(double mu_m3_s2, const Eigen::VectorXd& r_m) {
  const double r = r_m.norm();
  if (!(mu_m3_s2 > 0.0) || !(r > 0.0) || !std::isfinite(r)) {
    throw std::invalid_argument("gravity_gradient: needs mu > 0 and a finite, nonzero position");
  }
  const Eigen::VectorXd r_hat = r_m / r;
  const Eigen::Index d = r_m.size();
  return mu_m3_s2 / (r * r * r) * (3.0 * r_hat * r_hat.transpose() - Eigen::MatrixXd::Identity(d, d));
}

// Clohessy & Wiltshire 1960 (plant.hpp): x'' = 3n^2 x + 2n y', y'' = -2n x', z'' = -n^2 z.
LinearPlant clohessy_wiltshire(double n, int dimension) {
  if (!(n > 0.0) || !std::isfinite(n) || (dimension != 2 && dimension != 3)) {
    throw std::invalid_argument("clohessy_wiltshire: needs a finite mean motion n > 0 and dimension 2 or 3");
  }
  Eigen::MatrixXd stiffness = Eigen::MatrixXd::Zero(dimension, dimension);
  Eigen::MatrixXd coriolis = Eigen::MatrixXd::Zero(dimension, dimension);
  stiffness(0, 0) = 3.0 * n * n;
  if (dimension == 3) stiffness(2, 2) = -n * n;
  coriolis(0, 1) = 2.0 * n;
  coriolis(1, 0) = -2.0 * n;
  return second_order_plant(stiffness, coriolis);
}

LinearPlant build_plant(const Mission& mission) {
  const double mu = mission.mission.mu_m3_s2;
  const Eigen::VectorXd& r0 = mission.scenario.meco_position_m;
  switch (mission.plant.model) {
    case PlantModel::paper: {
      const double r = r0.norm();
      const double omega_squared = mu / (r * r * r);
      return second_order_plant(omega_squared * Eigen::MatrixXd::Identity(r0.size(), r0.size()));
    }
    case PlantModel::gravity_gradient:
      return second_order_plant(gravity_gradient(mu, r0));
    case PlantModel::clohessy_wiltshire: {
      const double r = r0.norm();
      return clohessy_wiltshire(std::sqrt(mu / (r * r * r)), static_cast<int>(r0.size()));
    }
    case PlantModel::explicit_matrices:
      return LinearPlant{mission.plant.A, mission.plant.B, mission.plant.C, mission.plant.G};
  }
  throw std::logic_error("build_plant: unknown plant model");
}

Eigen::VectorXd paper_srp_acceleration_m_s2(double w_m_s2, double theta0_rad, Eigen::Index dimension) {
  Eigen::VectorXd a_m_s2 = Eigen::VectorXd::Zero(dimension);
  a_m_s2(0) = w_m_s2 * std::cos(theta0_rad) * std::cos(theta0_rad);
  a_m_s2(1) = w_m_s2 * std::sin(theta0_rad) * std::cos(theta0_rad);
  return a_m_s2;
}

}  // namespace srpctl::mission
