// The whole gain design of one mission: what `gaingen design` computes, reports and emits.
//
//   continuous plant      x' = A x + B u + G d,  y = C x          (mission::build_plant)
//   zero-order hold       x+ = A_d x + B_d u + G_d d               (control::c2d_zoh), sample time T
//   LQR, continuous       min ∫ x'Qx + u'Ru dt       -> K_c, P_c   (CARE)
//   LQR, discrete         min Σ x'Qx + u'Ru on (A_d, B_d) -> K_d, P_d   (DARE; what dlqr returns)
//   controller            the discrete gain the firmware flies: dlqr, or place(A_d, B_d, exp(s T)),
//                         or the discrete H∞ state feedback
//   observer model        z = [x; d], Phi = [[A_d, G_d], [0, I]], Gamma = [B_d; 0], C_z = [C, 0]
//                         (just A_d, B_d, C without disturbance states)
//   observer, current form   zbar = Phi z + Gamma u,  z+ = zbar + L (y - C_z zbar);
//                         error e+ = (I - L C_z) Phi e; L by pole placement on the dual pair
//                         (Phi', (C_z Phi)') or as the steady-state Kalman filter.
//   disturbance cancellation  u = -K x_hat - K_dist d_hat with K_dist = B_d^+ G_d: exact (K_dist = I)
//                         for the matched SRP (G = B); when G is not in the range of B the part
//                         (I - B_d B_d^+) G_d cannot be cancelled and is reported as `unmatched`.
//
// Throws mission::InputError for requests the mission states wrongly (pole counts), and InfeasibleDesign
// (a control::InfeasibleError naming the mission key whose request failed) when the design cannot be done.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "srpctl/control/errors.hpp"
#include "srpctl/mission/exit_status.hpp"
#include "srpctl/mission/mission.hpp"
#include "srpctl/mission/plant.hpp"
#include "srpctl/placement/place.hpp"

namespace srpctl::gaingen {

// A design step failed for a valid mission. key() is the mission key whose request it concerns
// (`plant.B`, `controller.poles`, `controller.gamma_backoff`, ...), so that the CLI can point at it
// (mission::locate_key); what() is the reason.
class InfeasibleDesign : public control::InfeasibleError {
 public:
  InfeasibleDesign(std::string key, const std::string& reason)
      : control::InfeasibleError(reason), key_(std::move(key)) {}
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

// Runs f(); a control::InfeasibleError or placement::PlacementError escaping it becomes an InfeasibleDesign
// naming `key` (an InfeasibleDesign from a nested step keeps its own key).
template <typename F>
decltype(auto) attributed(const std::string& key, F&& f) {
  try {
    return f();
  } catch (const InfeasibleDesign&) {
    throw;
  } catch (const control::InfeasibleError& e) {
    throw InfeasibleDesign(key, e.what());
  } catch (const placement::PlacementError& e) {
    throw InfeasibleDesign(key, e.what());
  }
}

// How the CLIs report a design that does not exist (a control::InfeasibleError, InfeasibleDesign among them,
// or a placement::PlacementError): exit status 3, `FILE: error: design infeasible: WHAT`.
inline bool is_design_failure(const std::exception& e) {
  return mission::is_a<control::InfeasibleError>(e) || mission::is_a<placement::PlacementError>(e);
}
inline mission::ErrorKind design_infeasible(std::string_view file) {
  return {is_design_failure, mission::ExitStatus::infeasible, mission::error_prefix(file, "design infeasible: ")};
}

// How the CLIs report input that the mission's checks let through but the design numerics refuse (a
// control::InvalidInputError, e.g. exp(A T) overflowing): exit status 2, `FILE: error: WHAT`.
inline mission::ErrorKind design_bad_input(std::string_view file) {
  return {mission::is_a<control::InvalidInputError>, mission::ExitStatus::bad_input, mission::error_prefix(file)};
}

using ComplexList = std::vector<std::complex<double>>;

struct RankReport {
  Eigen::Index states = 0;
  Eigen::Index controllability = 0;
  Eigen::Index observability = 0;
  Eigen::Index augmented_states = 0;  // with disturbance states (= states without them)
  Eigen::Index augmented_observability = 0;
  ComplexList uncontrollable_modes;
  ComplexList unobservable_modes;
  ComplexList augmented_unobservable_modes;
};

struct LqrReport {
  Eigen::MatrixXd K, P;
  ComplexList eigenvalues;  // closed loop A - B K (continuous) or A_d - B_d K (discrete)
  double residual = 0.0;    // relative Riccati residual
};

// H-infinity state feedback (control/hinf.hpp): z = [Q^1/2 x; R^1/2 u], w through G.
struct HinfReport {
  // Continuous time (design.json hinf.*): gamma_min by bisection, the design at gamma = backoff gamma_min.
  double gamma_min = 0.0;
  double gamma = 0.0;
  Eigen::MatrixXd K;  // continuous-time state feedback at gamma, R^-1 B^T X
  Eigen::MatrixXd X;
  ComplexList eigenvalues;  // A - B K
  double residual = 0.0;
  int bracket_steps = 0;
  int bisection_steps = 0;
  // The discrete counterpart flown by the firmware (hinf.discrete.*): the full-information game on
  // (A_d, B_d, G_d) with the same Q, R, at the continuous design gamma when that is attainable in
  // discrete time, else at backoff * discrete gamma_min (gamma_discrete_source says which).
  double gamma_min_discrete = 0.0;
  double gamma_discrete = 0.0;
  std::string gamma_discrete_source;  // "continuous" | "discrete-gamma-min"
  std::string gamma_discrete_note;    // why the continuous gamma was not used (empty otherwise)
  Eigen::MatrixXd K_discrete;
  Eigen::MatrixXd X_discrete;
  ComplexList eigenvalues_discrete;  // A_d - B_d K_discrete
  double residual_discrete = 0.0;
  double worst_case_margin_discrete = 0.0;  // lambda_min(gamma^2 I - G_d^T X G_d) / gamma^2
  int bracket_steps_discrete = 0;
  int bisection_steps_discrete = 0;
};

struct ObserverReport {
  std::string form = "current";
  Eigen::MatrixXd A, C, L;                      // Phi, C_z and the current-form gain
  ComplexList eigenvalues;                      // of (I - L C_z) Phi
  std::optional<double> eigenvector_condition;  // pole placement only
  bool disturbance = false;
};

struct Design {
  mission::LinearPlant plant;
  double sample_time_s = 0.0;
  Eigen::MatrixXd Ad, Bd, Gd;
  RankReport rank;
  LqrReport lqr_continuous, lqr_discrete;
  std::optional<HinfReport> hinf;
  std::string controller_design;                           // "lqr" | "place" | "hinf"
  Eigen::MatrixXd K;                                       // the discrete gain flown, m x n
  ComplexList controller_eigenvalues;                      // of A_d - B_d K
  std::optional<double> controller_eigenvector_condition;  // place only
  ObserverReport observer;
  Eigen::MatrixXd K_disturbance;       // m x q, the cancellation gain (0 columns without disturbance states)
  double unmatched_disturbance = 0.0;  // ||(I - B_d B_d^+) G_d||_F / ||G_d||_F
  Eigen::MatrixXd K_augmented;         // [K, K_disturbance]: u = -K_augmented z
  Eigen::MatrixXd init;                // z0 = init y: least squares C^+ on the plant part, 0 elsewhere
  ComplexList loop_eigenvalues;        // the whole discrete loop: plant + observer (separation)
  double loop_spectral_radius = 0.0;
};

/// Designs every gain the mission asks for. Preconditions: a mission that passed mission::parse_mission.
Design design(const mission::Mission& mission);

/// design(mission) for a mission that differs from the one `controller` was designed for only in its
/// [observer] and [kalman] sections (as without_disturbance_states makes it): the plant, the structure
/// and the controller, which depend on neither, are taken from `controller` instead of designed again.
Design redesign_observer(const Design& controller, const mission::Mission& mission);

/// Spectral radius of a list of discrete eigenvalues.
double spectral_radius(const ComplexList& eigenvalues);

}  // namespace srpctl::gaingen
