#pragma once
// Ordered Schur form M = U T U^* of a real (or complex) square matrix, T upper triangular, U unitary,
// with the eigenvalues for which `select` is true moved to the leading diagonal positions, so that
// the first k columns of U span the invariant subspace of those eigenvalues.
//
// Method: Eigen::ComplexSchur, then reordering by swapping adjacent diagonal entries with one Givens
// rotation each (as LAPACK ZTREXC/ZTRSEN; Bai & Demmel, Linear Algebra Appl. 186, 1993, is the
// real-arithmetic variant with 2x2 blocks, which complex arithmetic does not need). Each swap is an
// exact unitary similarity, so the reordering is backward stable. For a real matrix and a selection
// closed under complex conjugation, the selected subspace is real: U(:, 0:k) spans it in complex
// coordinates, and products such as U21 U11^{-1} are real up to rounding.
#include <Eigen/Dense>
#include <complex>
#include <functional>

namespace srpctl::control {

struct OrderedSchur {
  Eigen::MatrixXcd U;  // unitary
  Eigen::MatrixXcd T;  // upper triangular, diagonal = eigenvalues, selected ones first
  Eigen::Index selected = 0;
};

OrderedSchur ordered_schur(const Eigen::MatrixXd& M, const std::function<bool(std::complex<double>)>& select);

}  // namespace srpctl::control
