// Linear time-invariant systems for the loop analysis of a design: the loop broken at the plant input for
// state feedback and for observer-based feedback, disturbance step responses.
//
//   continuous (sample_time_s = 0):  x' = A x + B u,   y = C x + D u,   H(s) = C (sI - A)^-1 B + D
//   discrete   (sample_time_s = T):  x+ = A x + B u,   y = C x + D u,   H(z) = C (zI - A)^-1 B + D
// A frequency w [rad/s] is evaluated at s = jw or z = exp(jwT) (frequency_response.hpp).
//
// Loops are broken at the plant input (Doyle & Stein 1981): a signal u_in enters the plant, the controller
// answers u_out = -L u_in, so that closing the loop (u_in = u_out) is the feedback the firmware flies and
// S = (I + L)^-1, T = L (I + L)^-1 are the input sensitivity and complementary sensitivity.
//   state feedback          L(s) = K (sI - A)^-1 B
//   observer, continuous    controller x_hat' = (A - B K - L_o C) x_hat + L_o y,  u = -K x_hat
//   observer, current form  (the firmware's step, gains.hpp) z_k = (I - L_o C_z)(Phi z_{k-1} + Gamma u_{k-1})
//                           + L_o y_k, u_k = -K z_k; the observer propagates with the command the controller
//                           itself produced, so with F = (I - L_o C_z)(Phi - Gamma K):
//                           L(z) = K z (zI - F)^-1 L_o C (zI - A_d)^-1 B_d.
// The observer loop is not the state-feedback loop: Doyle (1978) showed the LQR margins do not survive an
// observer, which is why both are reported.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace srpctl::analysis {

struct StateSpace {
  Eigen::MatrixXd A, B, C, D;
  double sample_time_s = 0.0;  // 0: continuous

  bool discrete() const { return sample_time_s > 0.0; }
  Eigen::Index states() const { return A.rows(); }
  Eigen::Index inputs() const { return B.cols(); }
  Eigen::Index outputs() const { return C.rows(); }
};

/// Checks the shapes (A square, B, C, D conforming) and finiteness; throws control::InvalidInputError.
void validate(const StateSpace& system);

/// first, then second: y = second(first(u)). Both continuous or both discrete with one sample time.
StateSpace series(const StateSpace& first, const StateSpace& second);

/// The system with its output negated (-H).
StateSpace negated(StateSpace system);

/// L(s) = K (sI - A)^-1 B, or its discrete counterpart when sample_time_s > 0 (A, B then A_d, B_d).
StateSpace state_feedback_loop(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& K,
                               double sample_time_s = 0.0);

/// The continuous full-order observer-based loop, broken at the plant input (header comment).
StateSpace observer_feedback_loop(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                  const Eigen::MatrixXd& K, const Eigen::MatrixXd& L_observer);

/// The firmware's current-form observer with state feedback (gains.hpp), broken at the plant input.
/// (A_d, B_d, C) is the plant; (Phi, Gamma, C_z) the observer model (with disturbance states, if any),
/// L_observer its gain and K the gain on the whole observer state (K_augmented).
StateSpace current_observer_feedback_loop(const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd,
                                          const Eigen::MatrixXd& C, const Eigen::MatrixXd& Phi,
                                          const Eigen::MatrixXd& Gamma, const Eigen::MatrixXd& Cz,
                                          const Eigen::MatrixXd& L_observer, const Eigen::MatrixXd& K,
                                          double sample_time_s);

/// The closed loop from a disturbance d to the measured output y = C x, for a plant
/// x' = A x + B u + G d (or its discrete form) and a controller u = controller(y), given as a system from
/// y to u (for the loops above: the negated controller part).
StateSpace disturbance_closed_loop(const StateSpace& plant_from_u, const Eigen::MatrixXd& G,
                                   const StateSpace& controller_from_y);

/// The controller of observer_feedback_loop / current_observer_feedback_loop as a system from y to u.
StateSpace observer_controller(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                               const Eigen::MatrixXd& K, const Eigen::MatrixXd& L_observer);
StateSpace current_observer_controller(const Eigen::MatrixXd& Phi, const Eigen::MatrixXd& Gamma,
                                       const Eigen::MatrixXd& Cz, const Eigen::MatrixXd& L_observer,
                                       const Eigen::MatrixXd& K, double sample_time_s);

/// Steady-state gain H(0) (continuous: D - C A^-1 B) or H(1) (discrete: C (I - A)^-1 B + D).
/// Precondition: no eigenvalue at s = 0 / z = 1 (control::InvalidInputError).
Eigen::MatrixXd dc_gain(const StateSpace& system);

/// Response of a discrete system to a unit step on each input from rest: result[k](i, j) is output i at
/// sample k (k = 0 .. steps - 1) for a step on input j.
std::vector<Eigen::MatrixXd> step_response(const StateSpace& discrete_system, int steps);

}  // namespace srpctl::analysis
