// The sample loop (simulate.hpp), generic over the controller (the loaded firmware step, or none for
// open-loop). Private to hostsim/sim.
// No heap in the loop: the vectors have hostsim's largest sizes as a fixed capacity (6 states, 3 inputs,
// 6 measured outputs, 9 estimate components) and the run's sizes at run time; the truth state is the
// padded 6-vector of scenario.hpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "srpctl/firmware/controller.hpp"
#include "srpctl/hostsim/random.hpp"
#include "srpctl/hostsim/simulate.hpp"

namespace srpctl::hostsim::detail {

template <int Capacity>
using BoundedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, Capacity, 1>;
using MeasurementVector = BoundedVector<6>;  // ny entries (the full state n for method lqr)
using CommandVector = BoundedVector<3>;      // nu entries
using EstimateVector = BoundedVector<9>;     // nz entries

/// What the loop needs from a controller at each sample.
struct StepOutput {
  CommandVector command;    // nu [SI]
  EstimateVector estimate;  // nz [SI]
  bool used = false;
  std::uint8_t rejection = 0;
  bool degraded = false;
  std::uint32_t saturated = 0;
  std::uint32_t status_word = 0;  // fw::status_word of the step (0 without firmware)
  fw::StepCounters counters{};    // the firmware's counters after the step
};

void prepare_trace(Trace& tr, const Scenario& s, Eigen::Index nz, Eigen::Index nd, Eigen::Index ny);

/// |v| of the first n entries, summed in index order (as a dynamic Eigen vector of n entries does).
inline double norm_of(const Eigen::Vector3d& v, Eigen::Index n) {
  double s2 = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) s2 += v(j) * v(j);
  return std::sqrt(s2);
}

/// Scenario::sensor_faults at step k, applied to the measured deviation (physical plants: from the guidance arc)
/// before the firmware is given it.
void apply_sensor_faults(const Scenario& s, long k, MeasurementVector& y, bool& valid);

/// The raw measurement a physical plant's sensor gives for the deviation measurement y (ny entries, the model
/// frame: δr, and δv for a full-state measurement), at sample k: the guidance arc's absolute position (and velocity) in
/// frame N (`rho`, guidance_at) plus y, y rotated out of the Hill frame first (`frame`, clohessy-wiltshire;
/// inertial_deviation).
MeasurementVector raw_measurement(const Scenario& s, const astro::CartesianState& rho, const HillFrame& frame,
                                  const MeasurementVector& y, bool full_state);

/// Scenario::record_firmware_io: the exact measurement, flag, command, status word and counters of a step.
void record_firmware_io(Trace& tr, const MeasurementVector& y, bool valid, const StepOutput& so);

/// The loop. `step(y, deviation, valid) -> StepOutput`: y the MeasurementVector given to the firmware (raw_measurement
/// for a physical plant), `deviation` the same measurement as the deviation from the guidance arc in the model frame;
/// `full_state`: y = x exactly (method lqr), else the sensor. Sets out.trace (when s.record_trace), out.metrics and the
/// counters.
template <typename StepFn>
void fly(const Scenario& s, bool full_state, Eigen::Index nz, Eigen::Index nd, StepFn&& step, MethodResult& out,
         const Progress& progress) {
  const mission::Mission& m = *s.mission;
  const Eigen::Index ny = full_state ? s.n : s.ny;
  Trace& tr = out.trace;
  prepare_trace(tr, s, nz, nd, ny);
  tr.full_state = full_state;
  const double T = s.sample_time_s;
  const double q = m.sensors.quantization_m;
  const long N = s.samples;
  MetricsAccumulator metrics(N + 1, T);
  Random rng(m.sensors.seed);
  // The sensor's random numbers change a reading only with noise or dropouts; without both none is drawn
  // (the paper's sensor: the same readings, 15 % of a Monte Carlo run saved).
  const bool draws =
      !full_state && (m.sensors.dropout_probability > 0.0 || (m.sensors.position_noise_m.array() != 0.0).any());
  const bool mapped = !s.thrust_map.isIdentity(0.0);
  // The thrusters' delay line: delay_samples commands, zeros first; `oldest` is the next to apply.
  std::vector<Eigen::Vector3d> pipeline(static_cast<std::size_t>(m.actuators.delay_samples), Eigen::Vector3d::Zero());
  std::size_t oldest = 0;
  Vector6d y6 = s.initial;
  // Physical Encke truths: the true position's miss of guidance.target_position at the time of flight (a sample).
  const long landing_k =
      s.truth == TruthModel::encke && m.guidance ? std::lround(m.guidance->time_of_flight_s / T) : -1;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  if (landing_k >= 0) target.head(s.dimension) = m.guidance->target_position_m;
  long next_report = 0;
  for (long k = 0; k <= N; ++k) {
    const double t = static_cast<double>(k) * T;
    // The guidance arc at t (physical plants): the sensor's raw measurement, the Hill frame, the quantization.
    const astro::CartesianState rho = s.physical ? guidance_at(s, k) : astro::CartesianState{};
    const HillFrame frame = s.hill ? hill_frame(rho) : HillFrame{};
    const Vector6d y_guided = tracking_deviation(s, k, y6);  // from the arc the controller follows
    const Vector6d x = s.hill ? hill_state(s, frame, y_guided) : model_state(s, y_guided);
    const Vector6d e = s.C6 * x;  // tracking error C x (ny entries)
    // Measurement.
    MeasurementVector y = MeasurementVector::Zero(ny);  // (zeroed: GCC cannot see that ny entries are set)
    bool valid = true;
    if (full_state) {
      y = x.head(ny);
    } else {
      bool dropped = false;
      Vector6d noise = Vector6d::Zero();
      if (draws) {
        dropped = rng.uniform() < m.sensors.dropout_probability;
        for (Eigen::Index i = 0; i < s.ny; ++i) noise(i) = rng.normal() * m.sensors.position_noise_m(i);
      }
      // What the sensor reports: the absolute position for physical plants (quantized there), C x else.
      for (Eigen::Index i = 0; i < s.ny; ++i)
        y(i) = draws ? e(i) + m.sensors.bias_m(i) + noise(i) : e(i) + m.sensors.bias_m(i);
      if (q > 0.0) {
        Eigen::Vector3d offset = Eigen::Vector3d::Zero();
        if (s.hill) {
          offset.x() = frame.radius_m;  // the absolute position in the Hill frame: (|ρ|, 0, 0) + δr_H
        } else if (s.physical) {
          offset = rho.r_N;
        }
        for (Eigen::Index i = 0; i < s.ny; ++i) y(i) = q * std::round((y(i) + offset(i)) / q) - offset(i);
      }
      valid = !dropped;
    }
    if (!s.sensor_faults.empty()) apply_sensor_faults(s, k, y, valid);
    // Physical plants: the firmware is given the raw measurement and subtracts its own reference (guidance.hpp).
    const MeasurementVector delivered = s.physical ? raw_measurement(s, rho, frame, y, full_state) : y;
    const bool given =
        valid && !(static_cast<std::size_t>(k) < s.withheld.size() && s.withheld[static_cast<std::size_t>(k)]);
    const StepOutput so = step(delivered, y, given);
    if (s.record_firmware_io) record_firmware_io(tr, delivered, given, so);
    // Thrusters: delay, then per-axis and norm saturation, then the thrust map.
    Eigen::Vector3d u = Eigen::Vector3d::Zero();
    u.head(s.nu) = so.command;
    if (!pipeline.empty()) {
      std::swap(u, pipeline[oldest]);
      oldest = (oldest + 1) % pipeline.size();
    }
    if (m.actuators.max_acceleration_m_s2) {
      const Eigen::VectorXd& limit = *m.actuators.max_acceleration_m_s2;
      for (Eigen::Index j = 0; j < s.nu; ++j) u(j) = std::min(std::max(u(j), -limit(j)), limit(j));
    }
    if (m.actuators.max_norm_m_s2 && norm_of(u, s.nu) > *m.actuators.max_norm_m_s2)
      u *= *m.actuators.max_norm_m_s2 / norm_of(u, s.nu);
    if (mapped) {  // a block diagonal map (scenario.hpp): the padding stays zero
      u = (s.thrust_map * u).eval();
      u.tail(3 - s.nu).setZero();
    }
    if (k == N) u.setZero();
    if (k == landing_k) out.landing_miss_m = (reference_at(s, t).r_N + y6.head<3>() - target).norm();
    // Record.
    metrics.add(t, e.data(), static_cast<std::size_t>(s.ny), u.data(), static_cast<std::size_t>(s.nu));
    if (so.used) ++out.measurements_used;
    if (so.rejection != 0) ++out.rejected;
    if (so.saturated != 0) ++out.saturated_steps;
    if (s.record_trace && (k % s.trace_every == 0 || k == N)) {  // scenario.hpp
      tr.t.push_back(t);
      tr.e.insert(tr.e.end(), e.data(), e.data() + s.ny);
      tr.u.insert(tr.u.end(), u.data(), u.data() + s.nu);
      ++tr.rows;
      tr.x.insert(tr.x.end(), x.data(), x.data() + s.n);
      tr.z.insert(tr.z.end(), so.estimate.data(), so.estimate.data() + so.estimate.size());
      tr.command.insert(tr.command.end(), so.command.data(), so.command.data() + so.command.size());
      for (Eigen::Index i = 0; i < ny; ++i) tr.y.push_back(valid ? y(i) : std::numeric_limits<double>::quiet_NaN());
      tr.valid.push_back(valid ? 1 : 0);
      tr.used.push_back(so.used ? 1 : 0);
      tr.rejection.push_back(so.rejection);
      tr.degraded.push_back(so.degraded ? 1 : 0);
      tr.saturated.push_back(so.saturated);
    }
    if (k == N) break;
    // The truth is inertial: a Hill-frame command is rotated, u_N = R_HNᵀ u_H (held over the sample).
    y6 = advance_sample(s, k, y6, s.hill ? Eigen::Vector3d(frame.R_HN.transpose() * u) : u, &out.integrator);
    if (progress && k >= next_report) {
      progress(static_cast<double>(k) / static_cast<double>(N));
      next_report = k + std::max(1L, N / 100);
    }
  }
  out.samples = N + 1;
  out.metrics = metrics.result();
  if (progress) progress(1.0);
}

}  // namespace srpctl::hostsim::detail
