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
#include <vector>

#include "srpctl/analysis/state_space.hpp"

namespace srpctl::analysis {

class FrequencyResponse {
 public:
  /// Validates the system (validate).
  explicit FrequencyResponse(const StateSpace& system);

  /// The response of series(first, second), negated when `negate` (state_space.hpp: the observer loops
  /// are negated(series(plant, controller))), as the product second(p) first(p) of the parts' responses:
  /// two LUs of n1 and n2 states instead of one of n1 + n2 (the observer-with-disturbance loop of the
  /// paper mission: 4 + 6, a third of the work). A point is a pole when it is a pole of either part.
  static FrequencyResponse of_series(const StateSpace& first, const StateSpace& second, bool negate);

  /// H at w [rad/s] >= 0 (finite), or nothing when the point is a pole of the system.
  std::optional<Eigen::MatrixXcd> try_at(double w_rad_s) const;

  /// H at w [rad/s]; control::InvalidInputError when the point is a pole (the response is infinite).
  Eigen::MatrixXcd at(double w_rad_s) const;

  /// The system whose response this is (for of_series: the joined, possibly negated, system).
  const StateSpace& system() const { return system_; }

 private:
  struct Factor {
    explicit Factor(const StateSpace& s);
    std::optional<Eigen::MatrixXcd> at(std::complex<double> point) const;
    Eigen::MatrixXcd minus_A;  // pI - A is minus_A with p added on the diagonal
    Eigen::MatrixXcd B;
    Eigen::MatrixXd C;
    Eigen::MatrixXcd D;
    Eigen::VectorXd off_diagonal_abs1;  // per column of A: the sum of |a_rc| over r != c
  };
  StateSpace system_;
  std::vector<Factor> factors_;  // H = factors_[k-1] ... factors_[0], negated when negated_
  bool negated_ = false;
};

/// H(jw) or H(exp(jwT)) at one point: FrequencyResponse(system).at(w_rad_s).
Eigen::MatrixXcd frequency_response(const StateSpace& system, double w_rad_s);

}  // namespace srpctl::analysis
