#pragma once
// H-infinity state feedback (the paper's section IV; docs/design.md 2.3), continuous and discrete time.
//
// Continuous plant x' = A x + B u + G w, performance output z = [Q^1/2 x; R^1/2 u] (the paper's eq. 18
// writes the sum Q^1/2 x + R^1/2 u; stacked as docs/design.md 2.3 says, so that ||z||^2 = x'Qx + u'Ru), state
// feedback u = -K x. ||T_zw||_inf < gamma is achievable by state feedback iff the game Riccati equation
//   A^T X + X A + X (gamma^-2 G G^T - B R^-1 B^T) X + Q = 0                        (H-CARE)
// has a stabilizing solution (A - (B R^-1 B^T - gamma^-2 G G^T) X Hurwitz) with X >= 0, i.e. iff the
// Hamiltonian [[A, -M], [-Q, -A^T]], M = B R^-1 B^T - gamma^-2 G G^T, has no eigenvalues on the imaginary
// axis, its stable invariant subspace is a graph (U11 invertible) and X = U21 U11^-1 >= 0; then
// K = R^-1 B^T X (Doyle, Glover, Khargonekar, Francis, IEEE TAC 34(8), 1989, the full-information case
// of Theorem 3; Zhou, Doyle, Glover, Robust and Optimal Control, 1996, Thm 16.9). Solved by
// riccati.hpp's solve_care_general (M indefinite, require_psd = false; X >= 0 tested here).
//
// Discrete counterpart (what the firmware flies): x+ = A_d x + B_d u + G_d w, the full-information game
// sum(x^T Q x + u^T R u - gamma^2 w^T w) with both players feeding back x_k:
//   X = A_d^T X A_d - A_d^T X Bt (Rt + Bt^T X Bt)^-1 Bt^T X A_d + Q,   Bt = [B_d, G_d],
//   Rt = diag(R, -gamma^2 I)                                                         (H-DARE)
// with a stabilizing X >= 0 (A_d - Bt Kt Schur stable, Kt = (Rt + Bt^T X Bt)^-1 Bt^T X A_d) and
// gamma^2 I - G_d^T X G_d > 0 (the worst disturbance is a maximum, not a saddle); the control is the
// first m rows of Kt, u = -K x, equal to (R + B_d^T Xh B_d)^-1 B_d^T Xh A_d with
// Xh = X + X G_d (gamma^2 I - G_d^T X G_d)^-1 G_d^T X (Basar & Bernhard, H-infinity Optimal Control and
// Related Minimax Design Problems, 2nd ed. 1995, Thm 3.1). Solved by solve_dare_general.
// A_d - B_d K (what is flown, with w = 0) is checked Schur stable as well, A - B K Hurwitz in continuous time.
//
// gamma_min: feasibility is monotone in gamma (feasible at gamma => feasible above it), so it is bracketed
// and bisected. Start at gamma_0 = sqrt(||G G^T||_2 / ||B R^-1 B^T||_2) (where the two terms of M
// balance; = sqrt(r) for G = B, R = r I, which is gamma_min itself when A is not Hurwitz); double until
// feasible (gamma_hi), halve until infeasible (gamma_lo), at most max_doublings / max_halvings times; then
// bisect geometrically, gamma = sqrt(gamma_lo gamma_hi), until gamma_hi / gamma_lo <= 1 + tolerance.
// gamma_min is reported as gamma_hi: feasible, and within the relative tolerance above the infimum
// (up to the numerical feasibility test, which near the boundary errs on the infeasible side: a
// residual or symmetry check that fails counts as infeasible). Before bracketing, gamma = infinity (the
// LQR equation, M = B R^-1 B^T) must be feasible, else no gamma is.
//
// Errors: InvalidInputError for shapes, non-finite entries, R not positive definite, G = 0 (no
// disturbance channel: the problem is LQR); InfeasibleError, with the reason, when no gamma is attainable
// (unstabilizable plant, imaginary-axis modes unobservable through Q, no feasible gamma below
// 2^max_doublings gamma_0), when gamma_min is indistinguishable from 0 (still feasible at
// 2^-max_halvings gamma_0: e.g. a stable plant with Q = 0, where u = 0 gives z = 0), and when the
// requested gamma is not feasible.
#include <Eigen/Dense>
#include <string>

#include "srpctl/control/riccati.hpp"

namespace srpctl::control {

struct HinfOptions {
  double relative_tolerance = 1e-6;  // of the gamma_min bisection (docs/design.md 2.3 asks for 1e-4 or better)
  int max_doublings = 128;           // of gamma_0 before "no gamma is attainable"
  // Of gamma_0 before "gamma_min indistinguishable from 0". Below 2^-20 gamma_0 ~ 1e-6 gamma_0 the
  // gamma^-2 G G^T term outweighs B R^-1 B^T by 1e12 and ||H|| grows like gamma^-2: at 2^-25 gamma_0 the
  // imaginary-axis test (|Re lambda| > 10 eps ||H||_F, riccati.cpp) already fails for a stable plant with
  // Q = 0, whose X = 0 is feasible at every gamma.
  int max_halvings = 20;
  RiccatiOptions riccati;  // require_psd is ignored: X >= 0 is part of the feasibility test
};

// The game at one gamma. Continuous: X of H-CARE, K = R^-1 B^T X, closed loop A - B K. Discrete: X of
// H-DARE, K the control rows of Kt, closed loop A_d - B_d K.
struct HinfSolution {
  double gamma = 0.0;
  Eigen::MatrixXd X;
  Eigen::MatrixXd K;
  Eigen::VectorXcd closed_loop_eigenvalues;       // with the flown K and w = 0
  Eigen::VectorXcd game_closed_loop_eigenvalues;  // with the worst-case disturbance as well (A - M X, A_d - Bt Kt)
  double relative_residual = 0.0;                 // riccati.hpp's definition
  // Discrete only: lambda_min(gamma^2 I - G_d^T X G_d) / gamma^2, > 0 (1 in continuous time).
  double worst_case_margin = 1.0;
};

struct GammaSearch {
  double gamma_min = 0.0;         // feasible
  double gamma_infeasible = 0.0;  // the largest gamma found infeasible, gamma_min / gamma_infeasible <= 1 + tol
  int bracket_steps = 0;          // feasibility tests spent bracketing
  int bisection_steps = 0;        // feasibility tests spent bisecting
};

// The game at a given gamma > 0; InfeasibleError with the reason if gamma is not attainable.
HinfSolution hinf_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& G,
                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, double gamma,
                       const HinfOptions& options = {});
HinfSolution hinf_dare(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Gd,
                       const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, double gamma,
                       const HinfOptions& options = {});

// The feasibility tests of the bisection (hinf_care / hinf_dare succeed); `why`, if given, receives the
// reason for an infeasible gamma.
bool hinf_care_feasible(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& G,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, double gamma,
                        const HinfOptions& options = {}, std::string* why = nullptr);
bool hinf_dare_feasible(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Gd,
                        const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R, double gamma,
                        const HinfOptions& options = {}, std::string* why = nullptr);

GammaSearch hinf_gamma_min_continuous(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& G,
                                      const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                      const HinfOptions& options = {});
GammaSearch hinf_gamma_min_discrete(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Gd,
                                    const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
                                    const HinfOptions& options = {});

}  // namespace srpctl::control
