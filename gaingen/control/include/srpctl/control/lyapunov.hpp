#pragma once
// Lyapunov and Stein (discrete Lyapunov) equations for real A and symmetric C:
//   continuous:  A^T X + X A + C = 0      (unique iff lambda_i + lambda_j != 0 for all eigenvalues of A)
//   discrete:    A^T X A - X + C = 0      (unique iff lambda_i lambda_j != 1)
// Method: Bartels-Stewart (CACM 15(9), 1972) on the complex Schur form A = U T U^*: the transformed
// equation is solved column by column with triangular solves, X = Re(U Y U^*), symmetrized.
// Throws InfeasibleError when the equation is singular to working precision (|lambda_i + lambda_j| or
// |lambda_i lambda_j - 1| below 1e3 eps times the scale of A), InvalidInputError on bad shapes.
#include <Eigen/Dense>

namespace srpctl::control {

Eigen::MatrixXd solve_continuous_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);
Eigen::MatrixXd solve_discrete_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C);

}  // namespace srpctl::control
