#include "srpctl/mission/plant.hpp"

#include <cmath>
#include <stdexcept>

namespace srpctl::mission {
namespace {

LinearPlant second_order_plant(const Eigen::MatrixXd& stiffness) {
  const Eigen::Index d = stiffness.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(d, d);
  LinearPlant plant;
  plant.A = Eigen::MatrixXd::Zero(2 * d, 2 * d);
  plant.A.topRightCorner(d, d) = identity;
  plant.A.bottomLeftCorner(d, d) = stiffness;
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
