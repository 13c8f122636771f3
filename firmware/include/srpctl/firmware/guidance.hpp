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
// Cost: one arc_state per sample (the instructions per sample on Cortex-M4F and M7: docs/results.md) plus the
// frame's few dozen operations; the table is 72 B per epoch in flash.
#pragma once

#include <cstddef>
#include <cstdint>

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

/// The deviation of the measurement from the reference at sample k, in the table's frame (equations above).
/// NY = dimension (position) or 2·dimension (position, then velocity), else kInvalidArc. `y` is zero unless kOk.
template <std::size_t NY, std::size_t Epochs>
[[nodiscard]] ArcStatus measured_deviation(const GuidanceTable<Epochs>& g, std::uint32_t k,
                                           const Vec<double, NY>& measured, Vec<double, NY>& y) {
  y = Vec<double, NY>{};
  const std::size_t d = g.dimension;
  if (!(d == 2 || d == 3) || !(NY == d || NY == 2 * d)) return ArcStatus::kInvalidArc;
  const ArcSample<double> ref = reference_at(g, k);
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

/// The flight loop's step: the raw measurement in, the reference subtracted onboard (measured_deviation),
/// then the observer/controller step (ObserverController::step_si). Without a reference sample the step runs
/// without the measurement (Rejection::kNoReference). `reference`, when given, receives the arc's status.
template <typename Controller, std::size_t NY, std::size_t NU, std::size_t Epochs>
[[nodiscard]] StepStatus guided_step(Controller& controller, const GuidanceTable<Epochs>& g, std::uint32_t k,
                                     const Vec<double, NY>& measured, bool valid, Vec<double, NU>& u_si,
                                     ArcStatus* reference = nullptr) {
  Vec<double, NY> y{};
  const ArcStatus s = measured_deviation(g, k, measured, y);
  if (reference != nullptr) *reference = s;
  if (s != ArcStatus::kOk) return controller.step_without_measurement(Rejection::kNoReference, u_si);
  return controller.step_si(y, valid, u_si);
}

}  // namespace srpctl::fw
