// The guidance arc onboard: the reference the flight software subtracts from its raw measurement, so that
// the firmware, not the host, knows where the spacecraft should be (the paper's Lambert guidance, section 2:
// the arc from MECO to the target that the observer/controller keeps the spacecraft on).
//
// The table (GuidanceTable, emitted by gaingen as the generated header's kGuidance) holds the arc as epochs
// every samples_per_epoch samples: the arc's state (r_N, v_N) at the epoch and a constant acceleration a_N.
// At sample k (t = k T) the reference is the two-body motion from the latest epoch i = ⌊k / E⌋ plus a_N:
//   τ = (k − i E) T,   ρ(k) = r(τ) + ½ a_N τ²,   v_ρ(k) = v(τ) + a_N τ,
// (r(τ), v(τ)) = arc_state (reference_arc.hpp: universal-variable Kepler, no library function, the same
// bits on every target). A two-body arc is one epoch with a_N = 0. An arc under other forces (guidance.reference
// = "corrected": the perturbed arc gaingen samples under the mission's forces) is one epoch per E samples,
// a_N chosen by gaingen so that each epoch's motion lands on the next epoch's position; gaingen picks E so
// that ρ(k) stays within its stated tolerance of the arc at every sample (gaingen/design/src/guidance_table.cpp).
//
// The measured deviation (measured_deviation): the firmware's measurement is the absolute position [m] in the
// inertial frame N (the first `dimension` components; for a full-state measurement, the position then the
// velocity [m/s]), and the deviation the observer sees is
//   frame kInertial:  δr = r_meas − ρ,  δv = v_meas − v_ρ;
//   frame kHill:      δr_H = R_HN (r_meas − ρ),  δv_H = R_HN (v_meas − v_ρ) − ω_H × δr_H,
// R_HN = [x̂ ŷ ẑ]ᵀ with x̂ = ρ̂, ẑ = ĥ = ρ × v_ρ / |ρ × v_ρ|, ŷ = ẑ × x̂, ω_H = (0, 0, |h| / |ρ|²): the
// Hill (LVLH) frame of the reference, the Clohessy–Wiltshire plant's frame (docs/design.md, "The Hill frame").
//
// Precondition checks, never assumptions: a sample beyond the arc (k > last_sample) is kTimeOutsideArc; the
// arc's own failures are arc_state's statuses (kInvalidArc, kNotConverged); a Hill frame of a reference
// without an orbital plane (ρ × v_ρ = 0) is kInvalidArc. Without a reference sample the deviation is zero and
// guided_step steps without the measurement (Rejection::kNoReference, counted in StepCounters::no_reference):
// the estimate propagates and the command is the controller's own, never a NaN.
//
// Retargeting (GuidanceTable::retarget, the mission's guidance.retarget_at): once, right after the step of sample
// k_r, the firmware solves Lambert's problem again (lambert.hpp) from where its estimate says the spacecraft is,
//   r̂ = ρ(k_r) + δr̂,  v̂ = v_ρ(k_r) + δv̂   (δr̂, δv̂ the plant states of the estimate, in SI),
// to the target at the arc's time of flight, and follows that arc from then on: the reference after k_r is the
// two-body arc through (r̂, v1), and the estimate is rebased onto it, δr̂ = 0, δv̂ = v̂ − v1 (the disturbance states and
// the last command kept), so the controller now flies the velocity change v1 − v̂ and nothing else. A Lambert solve
// that fails, an estimate not yet formed, a Hill-frame table (the command's frame would change) or a rebased estimate
// the arithmetic cannot hold keep the old arc; either outcome is counted (StepCounters::retargets,
// retarget_failures) and the last one kept in GuidanceState. reset() of the flight loop forgets the new arc.
//
// Cost: one arc_state per sample (the instructions per sample on Cortex-M4F and M7: docs/results.md) plus the
// frame's few dozen operations; the table is 72 B per epoch in flash.
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/lambert.hpp"
#include "srpctl/firmware/linalg.hpp"
#include "srpctl/firmware/reference_arc.hpp"
#include "srpctl/firmware/step_status.hpp"

namespace srpctl::fw {

/// The frame of the deviation the controller works in (the plant model's).
enum class GuidanceFrame : std::uint8_t {
  kInertial = 0,  // δr = r − ρ in N (gravity-gradient and the paper's plant)
  kHill = 1,      // δr_H in the reference's Hill frame (clohessy-wiltshire)
};

/// One epoch of the arc: its state [m, m/s] in N, and the acceleration [m/s^2] added to the two-body motion
/// until the next epoch.
struct GuidanceEpoch {
  Vec<double, 3> r_N{};
  Vec<double, 3> v_N{};
  Vec<double, 3> a_N{};
};

/// Lambert again onboard, once (see above). at_sample = 0: never.
struct GuidanceRetarget {
  std::uint32_t at_sample = 0;    // k_r ≥ 1
  double time_of_flight_s = 0.0;  // the target's time after MECO [s]
  Vec<double, 3> target_r_N{};    // [m]
  int revolutions = 0;            // complete revolutions of the new arc
  LambertBranch branch = LambertBranch::kNone;
  bool retrograde = false;
};

/// The arc the firmware follows (see above). Epochs ≥ 1.
template <std::size_t Epochs>
struct GuidanceTable {
  double mu_m3_s2{};                  // the two-body motion's gravitational parameter [m^3/s^2]
  double sample_time_s{};             // T [s]
  std::uint32_t samples_per_epoch{};  // E ≥ 1
  std::uint32_t last_sample{};        // the arc's samples are k = 0 .. last_sample
  std::uint32_t dimension{};          // 2 (planar, z = 0) or 3
  GuidanceFrame frame = GuidanceFrame::kInertial;
  GuidanceEpoch epochs[Epochs]{};
  GuidanceRetarget retarget{};
};

/// What the guidance keeps between samples: the arc it follows since a retargeting, and how the last one went.
struct GuidanceState {
  bool retargeted = false;
  std::uint32_t from_sample = 0;               // k_r of the new arc
  ReferenceArc<double> arc{};                  // its state at k_r, flown for the rest of the table's samples
  Vec<double, 3> delta_v_N{};                  // v1 − v̂ [m/s]: the velocity change the retargeting asked for
  LambertStatus lambert = LambertStatus::kOk;  // of the last attempt
};

/// The reference at sample k: ρ(k), v_ρ(k) (equations above). Zero state unless kOk.
template <std::size_t Epochs>
[[nodiscard]] ArcSample<double> reference_at(const GuidanceTable<Epochs>& g, std::uint32_t k) {
  static_assert(Epochs >= 1, "GuidanceTable: at least one epoch");
  ArcSample<double> out{};
  if (g.samples_per_epoch == 0) return out;  // kInvalidArc
  if (k > g.last_sample) {
    out.status = ArcStatus::kTimeOutsideArc;
    return out;
  }
  std::uint32_t i = k / g.samples_per_epoch;
  if (i >= Epochs) i = static_cast<std::uint32_t>(Epochs - 1);
  const GuidanceEpoch& e = g.epochs[i];
  const double tau = static_cast<double>(k - i * g.samples_per_epoch) * g.sample_time_s;
  ReferenceArc<double> arc{};
  arc.mu = g.mu_m3_s2;
  arc.x0.r_N = e.r_N;
  arc.x0.v_N = e.v_N;
  arc.duration_s = tau;
  out = arc_state(arc, tau);
  if (out.status != ArcStatus::kOk) return out;
  const double half_tau_sq = 0.5 * tau * tau;
  for (std::size_t j = 0; j < 3; ++j) {
    out.x.r_N[j] = out.x.r_N[j] + half_tau_sq * e.a_N[j];
    out.x.v_N[j] = out.x.v_N[j] + tau * e.a_N[j];
  }
  return out;
}

/// The reference the flight loop follows at sample k: the table's, or after a retargeting the new arc's.
template <std::size_t Epochs>
[[nodiscard]] ArcSample<double> reference_at(const GuidanceTable<Epochs>& g, const GuidanceState& state,
                                             std::uint32_t k) {
  if (!state.retargeted || k < state.from_sample) return reference_at(g, k);
  if (k > g.last_sample) {
    ArcSample<double> out{};
    out.status = ArcStatus::kTimeOutsideArc;
    return out;
  }
  return arc_state(state.arc, static_cast<double>(k - state.from_sample) * g.sample_time_s);
}

/// The deviation of the measurement from the reference at sample k, in the table's frame (equations above).
/// NY = dimension (position) or 2·dimension (position, then velocity), else kInvalidArc. `y` is zero unless kOk.
template <std::size_t NY, std::size_t Epochs>
[[nodiscard]] ArcStatus measured_deviation(const GuidanceTable<Epochs>& g, const GuidanceState& state, std::uint32_t k,
                                           const Vec<double, NY>& measured, Vec<double, NY>& y) {
  y = Vec<double, NY>{};
  const std::size_t d = g.dimension;
  if (!(d == 2 || d == 3) || !(NY == d || NY == 2 * d)) return ArcStatus::kInvalidArc;
  const ArcSample<double> ref = reference_at(g, state, k);
  if (ref.status != ArcStatus::kOk) return ref.status;
  const bool velocity = NY == 2 * d;
  Vec<double, 3> dr{};
  Vec<double, 3> dv{};
  for (std::size_t j = 0; j < d; ++j) {
    dr[j] = measured[j] - ref.x.r_N[j];
    if (velocity) dv[j] = measured[d + j] - ref.x.v_N[j];
  }
  if (g.frame == GuidanceFrame::kHill) {
    const Vec<double, 3>& r = ref.x.r_N;
    const Vec<double, 3>& v = ref.x.v_N;
    const Vec<double, 3> h{r[1] * v[2] - r[2] * v[1], r[2] * v[0] - r[0] * v[2], r[0] * v[1] - r[1] * v[0]};
    const double r_sq = detail::dot3(r, r);
    const double h_sq = detail::dot3(h, h);
    if (!(r_sq > 0.0) || !(h_sq > 0.0)) return ArcStatus::kInvalidArc;
    const double r_norm = detail::sqrt_positive(r_sq);
    const double h_norm = detail::sqrt_positive(h_sq);
    Vec<double, 3> x_hat{};
    Vec<double, 3> z_hat{};
    for (std::size_t j = 0; j < 3; ++j) {
      x_hat[j] = r[j] / r_norm;
      z_hat[j] = h[j] / h_norm;
    }
    const Vec<double, 3> y_hat{z_hat[1] * x_hat[2] - z_hat[2] * x_hat[1], z_hat[2] * x_hat[0] - z_hat[0] * x_hat[2],
                               z_hat[0] * x_hat[1] - z_hat[1] * x_hat[0]};
    const Vec<double, 3> dr_H{detail::dot3(x_hat, dr), detail::dot3(y_hat, dr), detail::dot3(z_hat, dr)};
    Vec<double, 3> dv_H{detail::dot3(x_hat, dv), detail::dot3(y_hat, dv), detail::dot3(z_hat, dv)};
    const double w = h_norm / r_sq;   // ω_H [rad/s]
    dv_H[0] = dv_H[0] + w * dr_H[1];  // − ω_H × δr_H = (+w δy, −w δx, 0)
    dv_H[1] = dv_H[1] - w * dr_H[0];
    dr = dr_H;
    dv = dv_H;
  }
  for (std::size_t j = 0; j < d; ++j) {
    y[j] = dr[j];
    if (velocity) y[d + j] = dv[j];
  }
  return ArcStatus::kOk;
}

namespace detail {

// The retargeting at the table's sample (see above), after that sample's step. Returns whether it replaced the arc.
template <typename Controller, std::size_t Epochs>
bool retarget(Controller& controller, const GuidanceTable<Epochs>& g, GuidanceState& state,
              const Vec<double, Controller::N>& estimate_unit, std::uint32_t k) {
  using State = typename Controller::State;
  constexpr std::size_t NX = Controller::GainsType::kPlantStates;
  const std::size_t d = g.dimension;
  state.lambert = LambertStatus::kInvalidProblem;
  const ArcSample<double> ref = reference_at(g, state, k);
  if (ref.status != ArcStatus::kOk || !controller.initialized() || g.frame != GuidanceFrame::kInertial ||
      !(d == 2 || d == 3) || NX < 2 * d)
    return false;
  const auto& z = controller.estimate();
  LambertProblem pb{};
  pb.mu = g.mu_m3_s2;
  Vec<double, 3> v_hat{};
  for (std::size_t j = 0; j < 3; ++j) {
    pb.r1_N[j] = ref.x.r_N[j];
    v_hat[j] = ref.x.v_N[j];
  }
  for (std::size_t j = 0; j < d; ++j) {
    pb.r1_N[j] = pb.r1_N[j] + to_double(z[j]) * estimate_unit[j];
    v_hat[j] = v_hat[j] + to_double(z[d + j]) * estimate_unit[d + j];
  }
  pb.r2_N = g.retarget.target_r_N;
  pb.tof_s = g.retarget.time_of_flight_s - static_cast<double>(k) * g.sample_time_s;
  pb.revs = g.retarget.revolutions;
  pb.branch = g.retarget.branch;
  pb.retrograde = g.retarget.retrograde;
  const LambertSolution sol = solve_lambert(pb);
  state.lambert = sol.status;
  if (sol.status != LambertStatus::kOk) return false;
  // The estimate rebased onto the new arc: no position deviation, the velocity deviation v̂ − v1.
  Vec<State, NX> x{};
  for (std::size_t i = 0; i < NX; ++i) x[i] = z[i];
  for (std::size_t j = 0; j < d; ++j) {
    const double dv = (v_hat[j] - sol.v1_N[j]) / estimate_unit[d + j];
    if constexpr (is_q_v<State>) {
      if (!State::fits(dv)) return false;
    }
    x[j] = State{};
    x[d + j] = from_double<State>(dv);
  }
  controller.rebase_plant_estimate(x);
  state.retargeted = true;
  state.from_sample = k;
  state.arc.mu = g.mu_m3_s2;
  state.arc.x0.r_N = pb.r1_N;
  state.arc.x0.v_N = sol.v1_N;
  state.arc.duration_s = static_cast<double>(g.last_sample - k) * g.sample_time_s;
  for (std::size_t j = 0; j < 3; ++j) state.delta_v_N[j] = sol.v1_N[j] - v_hat[j];
  return true;
}

}  // namespace detail

/// The flight loop's step: the raw measurement in, the reference subtracted onboard (measured_deviation),
/// then the observer/controller step (ObserverController::step_si); at the table's retarget sample, after the step,
/// the retargeting (see above). Without a reference sample the step runs without the measurement
/// (Rejection::kNoReference). `estimate_unit`: SI per stored unit of each estimate component (the generated
/// header's kEstimateUnits of the lane). `reference`, when given, receives the arc's status.
template <typename Controller, std::size_t NY, std::size_t NU, std::size_t Epochs>
[[nodiscard]] StepStatus guided_step(Controller& controller, const GuidanceTable<Epochs>& g, GuidanceState& state,
                                     const Vec<double, Controller::N>& estimate_unit, std::uint32_t k,
                                     const Vec<double, NY>& measured, bool valid, Vec<double, NU>& u_si,
                                     ArcStatus* reference = nullptr) {
  Vec<double, NY> y{};
  const ArcStatus s = measured_deviation(g, state, k, measured, y);
  if (reference != nullptr) *reference = s;
  const StepStatus status = s == ArcStatus::kOk ? controller.step_si(y, valid, u_si)
                                                : controller.step_without_measurement(Rejection::kNoReference, u_si);
  if (g.retarget.at_sample != 0 && k == g.retarget.at_sample && !state.retargeted) {
    StepCounters c = controller.counters();
    if (detail::retarget(controller, g, state, estimate_unit, k)) {
      ++c.retargets;
    } else {
      ++c.retarget_failures;
    }
    controller.resume_counters(c);
  }
  return status;
}

}  // namespace srpctl::fw
