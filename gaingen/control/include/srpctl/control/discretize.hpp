#pragma once
// Zero-order-hold discretization of x' = A x + B u (+ G w), inputs held constant over each sample:
//   x[k+1] = A_d x[k] + B_d u[k] (+ G_d w[k]),
//   A_d = e^{A T},  B_d = (integral_0^T e^{A s} ds) B,  G_d = (integral_0^T e^{A s} ds) G,
// all read off one exponential of the block matrix (Van Loan, IEEE TAC 23(3), 1978):
//   exp([[A, B, G], [0, 0, 0], [0, 0, 0]] T) = [[A_d, B_d, G_d], [0, I, 0], [0, 0, I]].
// Preconditions: A n x n, B and G with n rows, T > 0 and finite [s]; InvalidInputError otherwise.
#include <Eigen/Dense>

namespace srpctl::control {

struct DiscreteModel {
  Eigen::MatrixXd A;     // A_d, n x n
  Eigen::MatrixXd B;     // B_d, n x m
  Eigen::MatrixXd G;     // G_d, n x q (n x 0 when no disturbance input was given)
  double sample_time_s;  // T [s]
};

DiscreteModel c2d_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double sample_time_s);
DiscreteModel c2d_zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& G,
                      double sample_time_s);

}  // namespace srpctl::control
