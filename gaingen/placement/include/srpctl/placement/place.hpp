// Robust multi-input pole placement by eigenstructure assignment.
//
// Problem. Given a real pair (A, B), A ∈ ℝⁿˣⁿ, B ∈ ℝⁿˣᵐ, and n requested poles λ₁…λₙ (continuous- or
// discrete-time alike: the caller maps them, e.g. z = exp(s·T)), find a real K ∈ ℝᵐˣⁿ with
//
//     (A − B K) xⱼ = λⱼ xⱼ,   j = 1…n,   X = [x₁ … xₙ] nonsingular, ‖xⱼ‖₂ = 1,
//
// i.e. A − B K = X Λ X⁻¹ is diagonalizable with the requested spectrum. Of all such K (for m > 1 there are
// many) choose the one whose eigenvector matrix X is best conditioned.
//
// Method (Kautsky, Nichols & Van Dooren, "Robust pole assignment in linear state feedback",
// Int. J. Control 41(5):1129–1155, 1985, §2–§4; the structure of scipy.signal.place_poles):
//   B = U₀ Z with [U₀ U₁] orthogonal and Z of full row rank r = rank(B) (from an SVD of B; rank(B)
//   counts the singular values above max(n, m)·ε·σ_max, as numpy.linalg.matrix_rank).
//   xⱼ is an admissible closed-loop eigenvector iff U₁ᵀ(A − λⱼ I) xⱼ = 0, i.e. xⱼ ∈ Sⱼ, an r-dimensional
//   subspace (for every λⱼ that is not an uncontrollable eigenvalue). Given X with xⱼ ∈ Sⱼ,
//   K = Z⁺ U₀ᵀ (A − X Λ X⁻¹) solves the problem exactly.
//   X is then improved by maximizing |det X| over unit columns xⱼ ∈ Sⱼ, sweep after sweep: with unit
//   columns |det X| ≤ 1, with equality iff X is unitary (κ₂ = 1), so |det X| is KNV's tractable proxy
//   for a small κ₂(X):
//   - Tits & Yang, "Globally convergent algorithms for robust pole assignment by state feedback",
//     IEEE TAC 41(10):1432–1452, 1996 (Method::tits_yang, the default): rank-two updates of a pair of
//     columns at a time, each the exact maximizer of |det X| over that pair (a top singular pair for two
//     real poles, a top eigenvector of a Hermitian form for a complex-conjugate pair), the pairs in the
//     order of YT p. 1442; |det X| never decreases;
//   - KNV method 0 (Method::kautsky_nichols_van_dooren_0): rank-one updates, xⱼ ← the projection onto Sⱼ
//     of the normal to the other columns. Real poles only.
//   Sweeps stop when |det X| changes by less than `relative_tolerance` (relative) between two sweeps, or
//   after `max_sweeps` (then `converged` is false; the placement is still exact, only less robust; a
//   negative tolerance runs all `max_sweeps`).
//   A complex pair λ, λ̄ is carried in real arithmetic as the two columns Re x, Im x with x ∈ S(λ).
//   Special cases: r = n (X = I, K = B⁺(A − Λᵣ), Λᵣ real block-diagonal), r = 1 (single input: every Sⱼ is
//   one-dimensional, so X and K are unique and computed in the same framework, not by Ackermann's
//   ill-conditioned formula).
//
// Uncontrollable modes. (A, B) is first reduced to the controllability staircase form
// Tᵀ A T = [A_c A₁₂; 0 A_u], Tᵀ B = [B_c; 0] (T orthogonal; Van Dooren 1981, the form of SLICOT AB01ND).
// No K moves an eigenvalue of A_u. If every uncontrollable eigenvalue μ is among the requested poles (to
// within √ε·max(|μ|, ‖A‖_F)), the rest are placed on (A_c, B_c) and K = [K_c 0] Tᵀ, and X is then taken
// from an eigendecomposition of A − BK (the fixed modes are not optimized); otherwise PlacementError names
// the mode that would have to move.
//
// Preconditions (each violation throws PlacementError with the reason):
//   A square, B with n rows and m ≥ 1 columns, n ≥ 1, all entries finite; exactly n poles, finite;
//   complex poles in exact conjugate pairs (same multiplicity); no pole requested more than rank(B) times
//   (a diagonalizable A − BK has at most rank(B) independent eigenvectors per eigenvalue); every
//   uncontrollable eigenvalue among the requested poles; Method::kautsky_nichols_van_dooren_0 with real poles.
//
// Postcondition, checked: the eigenvalues of A − BK (computed independently, by Eigen's real Schur-based
// EigenSolver) match the requested poles to `max_relative_pole_error`; if not, PlacementError.
//
// Condition number. κ₂(X) = σ_max(X)/σ_min(X) of the closed-loop eigenvector matrix with unit-norm columns
// (complex columns x, x̄ for a conjugate pair). It measures robustness: by Bauer–Fike every eigenvalue of
// A − BK + E lies within κ₂(X)·‖E‖₂ of a requested pole, and the individual pole sensitivities are
// bounded by κ₂(X). κ₂ = 1 is the best possible (normal closed loop).
//
// Measured (tests/host/placement, against scipy 1.10.1 place_poles 'YT'): on 100 random systems (n = 4…8,
// m = 2…3) the largest relative pole error is 2.8e-11 (scipy's gains: 1.2e-7) and κ₂(X) is within
// 0.86…1.13 of scipy's; on the paper's observer pair both give κ₂ = 60.97.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <stdexcept>
#include <vector>

#include "srpctl/control/structure.hpp"

namespace srpctl::placement {

// A pole placement request that cannot be met, or was met less accurately than promised.
class PlacementError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Method {
  tits_yang,                    // YT rank-two updates; real and complex poles (default)
  kautsky_nichols_van_dooren_0  // KNV method 0 rank-one updates; real poles only
};

struct PlaceOptions {
  Method method = Method::tits_yang;
  int max_sweeps = 30;                    // sweeps over all columns of X (scipy: maxiter = 30)
  double relative_tolerance = 1e-3;       // stop when |Δ|det X|| / |det X| < this (scipy: rtol = 1e-3)
  double max_relative_pole_error = 1e-6;  // reject the result above this (see PlaceResult)
};

struct PlaceResult {
  Eigen::MatrixXd K;  // m×n gain [input units / state units]: eig(A − B K) = requested_poles
  // Requested poles in the order used: real ones ascending, then conjugate pairs (Im > 0 first).
  std::vector<std::complex<double>> requested_poles;
  // Eigenvalues of A − BK, computed independently, matched one-to-one to requested_poles.
  std::vector<std::complex<double>> computed_poles;
  // n×n eigenvector matrix of A − BK, unit columns, column j for requested_poles[j].
  Eigen::MatrixXcd X;
  double condition_number = 0.0;  // κ₂(X)
  // max_j |computed_j − requested_j| / |requested_j|; for a requested pole at 0 the denominator is
  // max_k |requested_k| (1 if all poles are 0).
  double max_relative_pole_error = 0.0;
  int iterations = 0;              // sweeps performed (0: nothing to optimize, r = 1 or r = n)
  bool converged = true;           // |det X| settled within relative_tolerance before max_sweeps
  int controllable_dimension = 0;  // n_c of the staircase form (n when (A, B) is controllable)
};

// Computes K with eig(A − B K) = poles (see the file comment for the method, preconditions and checks).
PlaceResult place(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const std::vector<std::complex<double>>& poles,
                  const PlaceOptions& options = {});

// The controllability staircase of srpctl::control (Van Dooren 1981), with place()'s rank decision:
// singular values <= n eps ||[A B]||_F count as zero.
using control::ControllabilityStaircase;
ControllabilityStaircase controllability_staircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B);

}  // namespace srpctl::placement
