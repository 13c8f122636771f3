#pragma once
// Helpers shared by the control tests.
#include <Eigen/Dense>
#include <vector>

namespace srpctl::control::test {

// A row-major list of numbers (as the generated .inc files print them) as an rows x cols matrix.
inline Eigen::MatrixXd from_rows(const std::vector<double>& v, Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) M(i, j) = v[static_cast<std::size_t>(i * cols + j)];
  return M;
}

// ||X - Y||_F / ||Y||_F (absolute when Y = 0).
inline double rel_diff(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  const double d = (X - Y).norm();
  const double s = Y.norm();
  return s > 0.0 ? d / s : d;
}

// The paper's orbit (docs/design.md 6): mu [m^3/s^2], MECO position r0 [m], w^2 = mu / r0^3 [1/s^2].
inline constexpr double kMu_m3_s2 = 3.986004418e14;
inline double paper_w2_1_s2() {
  const double r0_m = Eigen::Vector2d(4292.8714e3, 8924.1676e3).norm();
  return kMu_m3_s2 / (r0_m * r0_m * r0_m);
}

}  // namespace srpctl::control::test
