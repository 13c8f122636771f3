// Internal: robust eigenstructure assignment on a controllable pair (KNV 1985, Tits & Yang 1996).
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <utility>
#include <vector>

#include "srpctl/placement/place.hpp"

namespace srpctl::placement::detail {

// Numerical rank as numpy.linalg.matrix_rank: singular values above max(rows, cols)·ε·σ_max.
int numerical_rank(const Eigen::MatrixXd& M);

// The Tits–Yang sweep (YT p. 1442, steps 1.a–3.b): 0-based column pairs (i, j) for n_real real poles in
// columns 0…n_real−1 followed by conjugate pairs in columns (n_real + 2k, n_real + 2k + 1); (0, 0) means a
// KNV0 rank-one update of the lone real column.
std::vector<std::pair<int, int>> tits_yang_update_order(int n_real, int n);

struct Assignment {
  Eigen::MatrixXd K;   // m×n with eig(A − B K) = poles
  Eigen::MatrixXcd X;  // unit-column eigenvectors, column j for poles[j]
  int iterations = 0;
  bool converged = true;
};

// Preconditions (checked by the caller): (A, B) controllable; poles ordered as reals first, then pairs
// (λ with Im λ > 0, then λ̄); n_real real poles; no pole repeated more than rank(B) times; for KNV0 all
// poles real. Throws PlacementError if the eigenvector matrix found is numerically singular.
Assignment assign_eigenstructure(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const std::vector<std::complex<double>>& poles, int n_real,
                                 const PlaceOptions& options);

}  // namespace srpctl::placement::detail
