// What the firmware's gain tables store of the observer model (firmware gains.hpp). The model's full
// matrices, N = n plant states + q disturbance states,
//   Phi - I = [[A_d - I, G_d], [0, 0]] (N x N),   Gamma = [B_d; 0] (N x m),   C_z = [C 0] (p x N)
// (design.cpp builds Phi and C_z so), have parts fixed by construction that the step never reads; the
// tables store the rest: the plant rows of Phi - I and Gamma and the plant columns of C_z. These
// functions take those parts for the one place that builds tables (
// stored_tables.cpp, the one mapping from a design to the stored tables), from double (SI) or raw Q
// matrices alike. Precondition, checked: the dropped part is exactly zero (either sign), since the step
// relies on it being so; otherwise std::invalid_argument names `what`, the first nonzero entry and
// what is expected (never drop nonzero data). A matrix too small for `n` is refused the same way.
#pragma once

#include <Eigen/Core>
#include <string>

namespace srpctl::gaingen {

/// The first n rows of Phi - I, [A_d - I, G_d] (n x N); its rows n.. must be zero.
Eigen::MatrixXd phi_minus_i_plant_rows(const Eigen::MatrixXd& phi_minus_i, Eigen::Index n, const std::string& what);

/// The first n rows of Gamma, B_d (n x m); its rows n.. must be zero.
Eigen::MatrixXd gamma_plant_rows(const Eigen::MatrixXd& gamma, Eigen::Index n, const std::string& what);

/// The first n columns of C_z, C (p x n); its columns n.. must be zero.
Eigen::MatrixXd c_plant_columns(const Eigen::MatrixXd& c, Eigen::Index n, const std::string& what);

}  // namespace srpctl::gaingen
