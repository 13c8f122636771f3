// Differential correction of a transfer arc under the composed force model (force_model.hpp), and that arc sampled
// at the firmware's sample times. SI units (m, s), frame N, time t in seconds of TT since the model's epoch0.
//
// The problem (a two-point boundary-value problem solved by simple shooting: Stoer & Bulirsch, "Introduction to
// Numerical Analysis", sec. 7.3; the sensitivity matrix of Montenbruck & Gill, "Satellite Orbits" (2000), ch. 7):
// find the initial velocity v1 such that the orbit through (r1, v1) at t0 reaches r2 at t0 + tof under
// −μr/r³ + a_p (propagate_force_model):
//   m(v1) = r(t0 + tof; r1, v1) − r2 = 0,      Newton:  S_k Δv_k = −m(v1_k),   v1_{k+1} = v1_k + λ_k Δv_k,
// S = ∂r(t0 + tof)/∂v1 (3 × 3, the position block of the state transition matrix's velocity columns). The first
// guess is the Keplerian Lambert velocity (lambert.hpp); its miss |m| flown under the full forces is the open-loop
// miss reported. For a LEO transfer of a third of an orbit J2 makes it kilometres; three Newton corrections bring it
// to nanometres (docs/force-models.md, "Differential correction of the guidance arc", gives the figures that
// tests/host/astro/differential_correction_test.cpp measures).
//
// The sensitivity: central differences, one propagation per ± perturbation of each velocity component,
//   S e_j = (r(v1 + h e_j) − r(v1 − h e_j)) / (2h),   h = fd_step_fraction · |v1|,
// chosen over the variational equations because (1) it is exact for whatever the model holds (the drag's velocity
// dependence, the conical shadow, the Harris–Priester bulge, the 20 × 20 field) with no second set of partials to
// derive and keep in step with force_model.cpp, and (2) it reuses the one propagation routine,
// propagate_force_model, where the variational equations would need an integration of their own (the state with
// its 18 partials ∂x/∂v1, each model's ∂a/∂r and ∂a/∂v). The cost is six more propagations per iteration. The step:
// central differences leave a truncation error of O((h/v)²) relative (the arc bends on the scale of the speed v itself;
// measured on the leo-cubesat arc under field,drag,sun,moon,srp: 1.1e-6 at h = 1e-3 |v|, 1.1e-4 at 1e-2) plus the
// propagation's noise ε (rounding, a few 1e-9 m, and the tolerance-controlled step sequence, which moves with v1) over
// 2h|S| (|S| ≈ tof): 1.1e-7 relative at h = 1e-9 |v|. The default h = 1e-5 |v| (0.08 m/s in LEO) leaves both near
// 1e-10. A Jacobian error only slows Newton (linear rate of its relative size); it cannot move the solution:
// convergence is judged on the miss, propagated at the caller's options.
//
// Safeguards: the step λΔv is limited to max_correction_fraction · |v1 guess| (so a bad guess or an ill-conditioned
// S cannot throw the orbit away in one step), and halved (at most max_halvings times) until the miss decreases.
// The iteration stops when |m| ≤ miss_tolerance_m (1e-6 m by default: the Encke propagation at its default
// tolerances repeats itself to rounding, a few 1e-9 m on a 7000 km orbit, so the tolerance is reachable; it is not
// the accuracy of the truth, which is the integrator's, measured in the test against a Cowell integration).
// Failures throw DifferentialCorrectionError (an AstroError) saying the iterations done and the miss reached:
// max_iterations corrections without meeting the tolerance, a correction whose halvings never decrease the miss
// (the tolerance below the propagation's rounding, or no solution near the guess), or a singular S (reciprocal
// condition number below 1e-12: a transfer of 180° or of whole revolutions, where r2 does not fix the plane).
// ReentryError (an orbit of some trial reaching the surface or the atmosphere's floor) and the propagation's
// AstroError pass through. Nothing returned holds a NaN.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "srpctl/astro/force_model.hpp"
#include "srpctl/astro/state.hpp"

namespace srpctl::astro {

struct DifferentialCorrectionOptions {
  double miss_tolerance_m = 1e-6;        // converged when |r(t0 + tof) − r2| ≤ this [m]
  int max_iterations = 10;               // Newton corrections at most (≥ 1)
  double fd_step_fraction = 1e-5;        // h = fraction · |v1| [m/s] for the central differences
  double max_correction_fraction = 0.1;  // |λΔv| ≤ fraction · |v1 guess| per iteration
  int max_halvings = 10;                 // halvings of a correction that does not decrease the miss
  PropagationOptions propagation;        // every propagation, the trials and the sensitivity's
};

struct DifferentialCorrectionResult {
  Eigen::Vector3d v1_N = Eigen::Vector3d::Zero();  // the corrected initial velocity [m/s]
  CartesianState arrival_N;                        // its state at t0 + tof (r within miss_m of r2)
  int iterations = 0;                              // Newton corrections applied (0: the guess met the tolerance)
  double miss_m = 0.0;                             // |r(t0 + tof) − r2| of v1_N [m]
  double open_loop_miss_m = 0.0;                   // the same of the first guess (the Kepler arc under the forces)
  int propagations = 0;                            // propagate_force_model calls, every trial and difference
};

// The correction did not converge: the reason, the corrections done and the miss of the best velocity found.
class DifferentialCorrectionError : public AstroError {
 public:
  DifferentialCorrectionError(const std::string& reason, int iterations, double miss_m)
      : AstroError(reason), iterations_(iterations), miss_m_(miss_m) {}
  int iterations() const { return iterations_; }
  double miss_m() const { return miss_m_; }  // [m]

 private:
  int iterations_;
  double miss_m_;
};

// v1 with propagate_force_model(model, {r1_N, v1}, t0_s, t0_s + tof_s) landing within options.miss_tolerance_m of
// r2_N, by Newton from v1_guess_N (above). Preconditions, else AstroError naming the argument: every vector and t0_s
// finite, tof_s > 0 and finite, |v1_guess_N| > 0; options: miss_tolerance_m > 0, max_iterations ≥ 1,
// fd_step_fraction and max_correction_fraction in (0, 1), max_halvings ≥ 0. Throws DifferentialCorrectionError,
// ReentryError and the propagation's AstroError as above.
DifferentialCorrectionResult correct_transfer_velocity(const ForceModel& model, const Eigen::Vector3d& r1_N,
                                                       const Eigen::Vector3d& v1_guess_N, const Eigen::Vector3d& r2_N,
                                                       double t0_s, double tof_s,
                                                       const DifferentialCorrectionOptions& options = {});

// The reference arc at the sample times: the states at t_k = t0_s + k · sample_time_s, k = 0..samples (samples + 1
// states, the first x_t0), from one propagation continued sample by sample (each propagate_force_model call starts
// from the previous sample's state; t_k is computed as t0 + k T, not accumulated). It agrees with a propagation from
// t0 straight to t_k to the integrator's accuracy, not bit for bit (each call restarts the Encke reference; measured
// in differential_correction_test.cpp). Preconditions, else AstroError: t0_s finite, sample_time_s > 0 and finite,
// samples ≥ 0. Throws ReentryError (model) and AstroError (integrator); stats, if given, sums every call's.
std::vector<CartesianState> sample_reference_arc(const ForceModel& model, const CartesianState& x_t0, double t0_s,
                                                 double sample_time_s, int samples,
                                                 const PropagationOptions& options = {},
                                                 PropagationStats* stats = nullptr);

}  // namespace srpctl::astro
