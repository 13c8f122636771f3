#include "srpctl/control/discretize.hpp"

#include <cmath>

#include "srpctl/control/errors.hpp"
#include "srpctl/control/expm.hpp"

namespace srpctl::control {

DiscreteModel c2d_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double sample_time_s) {
  return c2d_zoh(A, B, Eigen::MatrixXd(A.rows(), 0), sample_time_s);
}

DiscreteModel c2d_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& G,
                      double sample_time_s) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n) throw InvalidInputError("c2d_zoh: A is not square");
  if (B.rows() != n) throw InvalidInputError("c2d_zoh: B must have as many rows as A");
  if (G.rows() != n) throw InvalidInputError("c2d_zoh: G must have as many rows as A");
  if (!(sample_time_s > 0.0) || !std::isfinite(sample_time_s))
    throw InvalidInputError("c2d_zoh: sample time must be positive and finite");
  const Eigen::Index m = B.cols();
  const Eigen::Index q = G.cols();
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(n + m + q, n + m + q);
  block.topLeftCorner(n, n) = A * sample_time_s;
  block.block(0, n, n, m) = B * sample_time_s;
  block.block(0, n + m, n, q) = G * sample_time_s;
  const Eigen::MatrixXd E = expm(block);
  return DiscreteModel{E.topLeftCorner(n, n), E.block(0, n, n, m), E.block(0, n + m, n, q), sample_time_s};
}

}  // namespace srpctl::control
