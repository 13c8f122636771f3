// Frequency responses of one system at many points: H(p) = C (pI - A)^-1 B + D at p = jw (continuous)
// or p = exp(jwT) (discrete), by an LU with partial pivoting of pI - A per point.
//
// A point on a pole (pI - A singular) has no response. It is recognised by a pivot of the LU at most
// 1e-14 times the 1-norm of pI - A (|re| + |im| per entry, as LAPACK's izamax compares): a matrix
// singular to working precision. No condition number is estimated: it cost four more triangular solves
// per point, and the grids the margins use stay half a grid step off the poles (margins.hpp).
//
// Why not Laub's Hessenberg method (IEEE TAC 26(2), 1981: one reduction A = Q H Q', then an O(n^2)
// solve per point)? Its backward error is relative to the norm of the whole A, and the loops here are
// badly scaled: on the paper plant (w^2 = 1.1e-6 next to ones) in series with an LQR controller it
// lost five digits at 1e-4 rad/s (3e-10 relative to the LU's result; tests/host/analysis asks 1e-12), and
// Parlett-Reinsch balancing without LAPACK's permutation step diverges on these block-triangular
// loops. At the loops' sizes (n <= 12) the LU costs microseconds; what mattered was evaluating each grid
// point once (margins.hpp LoopSamples) instead of once per margin.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <optional>

#include "srpctl/analysis/state_space.hpp"

namespace srpctl::analysis {

class FrequencyResponse {
 public:
  /// Validates the system (validate).
  explicit FrequencyResponse(const StateSpace& system);

  /// H at w [rad/s] >= 0 (finite), or nothing when the point is a pole of the system.
  std::optional<Eigen::MatrixXcd> try_at(double w_rad_s) const;

  /// H at w [rad/s]; control::InvalidInputError when the point is a pole (the response is infinite).
  Eigen::MatrixXcd at(double w_rad_s) const;

  const StateSpace& system() const { return system_; }

 private:
  StateSpace system_;
  Eigen::MatrixXcd A_;  // -A: pI - A is A_ with p added on the diagonal
  Eigen::MatrixXcd B_;
  Eigen::MatrixXd C_;
  Eigen::MatrixXcd D_;
};

/// H(jw) or H(exp(jwT)) at one point: FrequencyResponse(system).at(w_rad_s).
Eigen::MatrixXcd frequency_response(const StateSpace& system, double w_rad_s);

}  // namespace srpctl::analysis
