#pragma once
// Algebraic Riccati equations and LQR.
//
// General continuous-time equation (LQR and H-infinity), M and Q symmetric, M possibly indefinite:
//   A^T X + X A - X M X + Q = 0,                  closed loop A - M X Hurwitz.
//   LQR:      M = B R^-1 B^T.
//   H-inf:    M = B R^-1 B^T - gamma^-2 G G^T      (A^T X + X A + X(gamma^-2 G G^T - B R^-1 B^T) X + Q = 0).
// CARE with cross term S (n x m), R symmetric positive definite:
//   A^T X + X A - (X B + S) R^-1 (B^T X + S^T) + Q = 0,   K = R^-1 (B^T X + S^T),  u = -K x.
// DARE with cross term S:
//   A^T X A - X - (A^T X B + S)(R + B^T X B)^-1 (B^T X A + S^T) + Q = 0,
//   K = (R + B^T X B)^-1 (B^T X A + S^T),  closed loop A - B K Schur stable.
// The cross term is removed first (A <- A - B R^-1 S^T, Q <- Q - S R^-1 S^T), which is exact.
//
// Method (continuous): the stable invariant subspace [U11; U21] of the Hamiltonian matrix
//   H = [[A, -M], [-Q, -A^T]],  X = U21 U11^-1  (Laub, IEEE TAC 24(6), 1979),
// after a symplectic diagonal balancing H <- T^-1 H T, T = diag(D, D^-1), D a power-of-two diagonal
// from Parlett-Reinsch balancing of |H| (as scipy's solve_continuous_are / Benner's symplectic
// balancing), i.e. the Riccati equation in the scaled state D^-1 x. The subspace comes from an ordered
// complex Schur form (schur.hpp). Discrete: the symplectic pencil
//   L = [[I, G], [0, A^T]],  N = [[A, 0], [-Q, I]],  G = B R^-1 B^T,   N v = lambda L v,
// is mapped by the Cayley transform H = (N + L)^-1 (N - L), lambda -> (lambda - 1)/(lambda + 1), which
// sends the open unit disc to the open left half plane and needs no inverse of A (A may be singular:
// DAREX examples). N + L is singular exactly when -1 is an eigenvalue of the pencil, i.e. when the
// pencil has an eigenvalue on the unit circle and no stabilizing solution exists. Either solution is
// then polished by Newton's method in correction form (Kleinman, IEEE TAC 13(1), 1968; Hewer, IEEE TAC
// 16(4), 1971): A_c^T dX + dX A_c = -Res(X), resp. A_c^T dX A_c - dX = -Res(X), X <- X + dX, for at most
// `max_newton_steps` steps and only while the residual falls.
//
// Checks after every solve (InfeasibleError with the reason and the numbers on failure):
//   relative residual  r = ||Res||_F / (||Q||_F + 2 ||A^T X||_F + ||X M X||_F)               (CARE)
//                      r = ||Res||_F / (||Q||_F + ||X||_F + ||A^T X A||_F
//                                       + ||A^T X B (R + B^T X B)^-1 B^T X A||_F)             (DARE)
//     (in the cross-term-free form) must be <= residual_tolerance;
//   symmetry of the subspace solution ||X - X^T||_F / ||X||_F <= symmetry_tolerance when it is returned
//     unrefined (X is returned symmetrized; a Newton iterate is certified by residual and stability:
//     CAREX 14, closed-loop |Re| = 5e-13, has an ill-conditioned subspace, asymmetry 6e-4, that two
//     Newton steps repair);
//   definiteness min eig(X) >= -psd_tolerance * ||X||_2 (unless require_psd is false; care/dare check
//     it only when Q - S R^-1 S^T >= 0, where theory gives X >= 0: with an indefinite Q, as in CAREX 4,
//     the stabilizing X may be indefinite);
//   closed-loop stability: max Re(lambda) < 0, resp. max |lambda| < 1.
// Before solving, care/dare check stabilizability of (A, B) (structure.hpp) and name the modes.
#include <Eigen/Dense>

#include "srpctl/control/structure.hpp"

namespace srpctl::control {

struct RiccatiOptions {
  double residual_tolerance = 1e-10;
  double symmetry_tolerance = 1e-6;
  double psd_tolerance = 1e-10;
  bool require_psd = true;  // false for H-infinity gamma iteration callers that test X >= 0 themselves
  bool balance = true;
  int max_newton_steps = 3;
  double rank_tolerance = kDefaultRankTolerance;  // stabilizability test
};

struct RiccatiSolution {
  Eigen::MatrixXd X;                         // stabilizing solution, symmetric
  Eigen::MatrixXd K;                         // state feedback u = -K x (0 x n for solve_care_general)
  Eigen::VectorXcd closed_loop_eigenvalues;  // of A - M X, resp. A - B K
  double relative_residual = 0.0;            // as defined above
  double subspace_asymmetry = 0.0;           // ||X - X^T||_F / ||X||_F before Newton and symmetrization
  int newton_steps = 0;                      // refinement steps taken
};

// A^T X + X A - X M X + Q = 0. No stabilizability pre-check (M may be indefinite); K is empty.
RiccatiSolution solve_care_general(const Eigen::MatrixXd& A, const Eigen::MatrixXd& M, const Eigen::MatrixXd& Q,
                                   const RiccatiOptions& options = {});

// A^T X A - X - A^T X B (R + B^T X B)^-1 B^T X A + Q = 0 with R symmetric and invertible but possibly
// indefinite (the discrete H-infinity game: B = [B_u, G], R = diag(R_u, -gamma^2 I); hinf.hpp), by the
// same Cayley-transformed pencil and Newton polish as dare. K = (R + B^T X B)^-1 B^T X A, A - B K Schur
// stable. No stabilizability pre-check; X >= 0 is checked only if options.require_psd.
RiccatiSolution solve_dare_general(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                   const Eigen::MatrixXd& R, const RiccatiOptions& options = {});

RiccatiSolution care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const RiccatiOptions& options = {});
RiccatiSolution care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const RiccatiOptions& options = {});

RiccatiSolution dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const RiccatiOptions& options = {});
RiccatiSolution dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& S, const RiccatiOptions& options = {});

// LQR for x' = A x + B u, cost integral(x^T Q x + u^T R u) dt (Octave/MATLAB `lqr`).
inline RiccatiSolution lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R, const RiccatiOptions& options = {}) {
  return care(A, B, Q, R, options);
}
// LQR for x[k+1] = Ad x[k] + Bd u[k], cost sum(x^T Q x + u^T R u) (Octave/MATLAB `dlqr`).
inline RiccatiSolution dlqr(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Q,
                            const Eigen::MatrixXd& R, const RiccatiOptions& options = {}) {
  return dare(Ad, Bd, Q, R, options);
}

// The relative residuals defined above, for any candidate X (used by the solver and by the tests).
double care_relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& M, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& X);
double dare_relative_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

}  // namespace srpctl::control
