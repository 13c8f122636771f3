// The sample loop (simulate.hpp), generic over the controller so that run-time tables and the
// compiled-in q31 tables fly through the same code. Private to hostsim/sim.
#pragma once

#include <cmath>
#include <deque>
#include <limits>

#include "srpctl/firmware/controller.hpp"
#include "srpctl/hostsim/random.hpp"
#include "srpctl/hostsim/simulate.hpp"

namespace srpctl::hostsim::detail {

/// What the loop needs from a controller at each sample.
struct StepOutput {
  Eigen::VectorXd command;   // nu [SI]
  Eigen::VectorXd estimate;  // nz [SI]
  bool used = false;
  std::uint8_t rejection = 0;
  bool degraded = false;
  std::uint32_t saturated = 0;
  std::uint32_t status_word = 0;  // fw::status_word of the step (0 without firmware)
  fw::StepCounters counters{};    // the firmware's counters after the step
};

void prepare_trace(Trace& tr, const Scenario& s, Eigen::Index nz, Eigen::Index nd, Eigen::Index ny);

/// Scenario::sensor_faults at step k, applied to the measurement delivered to the firmware.
void apply_sensor_faults(const Scenario& s, long k, Eigen::VectorXd& y, bool& valid);

/// Scenario::record_firmware_io: the exact measurement, flag, command, status word and counters of a step.
void record_firmware_io(Trace& tr, const Eigen::VectorXd& y, bool valid, const StepOutput& so);

/// The loop. `step(y, valid) -> StepOutput`; `full_state`: y = x exactly (method lqr), else the sensor.
template <typename StepFn>
void fly(const Scenario& s, bool full_state, Eigen::Index nz, Eigen::Index nd, StepFn&& step, MethodResult& out,
         const Progress& progress) {
  const mission::Mission& m = *s.mission;
  const Eigen::Index ny = full_state ? s.n : s.ny;
  Trace& tr = out.trace;
  prepare_trace(tr, s, nz, nd, ny);
  tr.full_state = full_state;
  Random rng(m.sensors.seed);
  const double T = s.sample_time_s;
  const double q = m.sensors.quantization_m;
  std::deque<Eigen::VectorXd> pipeline;  // commands waiting for the thrusters (delay_samples)
  for (int i = 0; i < m.actuators.delay_samples; ++i) pipeline.push_back(Eigen::VectorXd::Zero(s.nu));
  Vector6d y6 = s.initial;
  const long N = s.samples;
  long next_report = 0;
  for (long k = 0; k <= N; ++k) {
    const double t = static_cast<double>(k) * T;
    const Eigen::VectorXd x = model_state(s, y6);
    // Measurement.
    Eigen::VectorXd y(ny);
    bool valid = true;
    if (full_state) {
      y = x;
    } else {
      const bool dropped = rng.uniform() < m.sensors.dropout_probability;
      Eigen::VectorXd noise(s.ny);
      for (Eigen::Index i = 0; i < s.ny; ++i) noise(i) = rng.normal() * m.sensors.position_noise_m(i);
      // What the sensor reports: the absolute position for physical plants (quantized there), C x else.
      Eigen::VectorXd reported = s.plant.C * x + m.sensors.bias_m + noise;
      if (q > 0.0) {
        Eigen::VectorXd offset = Eigen::VectorXd::Zero(s.ny);
        if (s.physical) offset = reference_at(s, t).r_N.head(s.ny);
        for (Eigen::Index i = 0; i < s.ny; ++i) reported(i) = q * std::round((reported(i) + offset(i)) / q) - offset(i);
      }
      y = reported;
      valid = !dropped;
    }
    if (!s.sensor_faults.empty()) apply_sensor_faults(s, k, y, valid);
    const StepOutput so = step(y, valid);
    if (s.record_firmware_io) record_firmware_io(tr, y, valid, so);
    // Thrusters: delay, then per-axis and norm saturation.
    pipeline.push_back(so.command);
    Eigen::VectorXd u = pipeline.front();
    pipeline.pop_front();
    if (m.actuators.max_acceleration_m_s2) u = u.cwiseMax(-*m.actuators.max_acceleration_m_s2).cwiseMin(*m.actuators.max_acceleration_m_s2);
    if (m.actuators.max_norm_m_s2 && u.norm() > *m.actuators.max_norm_m_s2) u *= *m.actuators.max_norm_m_s2 / u.norm();
    if (!s.thrust_map.isIdentity(0.0)) u = s.thrust_map.topLeftCorner(s.nu, s.nu) * u;
    if (k == N) u.setZero();
    // Record.
    tr.t.push_back(t);
    const Eigen::VectorXd e = s.plant.C * x;
    tr.e.insert(tr.e.end(), e.data(), e.data() + e.size());
    tr.u.insert(tr.u.end(), u.data(), u.data() + u.size());
    ++tr.rows;
    if (so.used) ++out.measurements_used;
    if (so.rejection != 0) ++out.rejected;
    if (so.saturated != 0) ++out.saturated_steps;
    if (s.record_full_trace) {  // the rest of the trace (scenario.hpp)
      tr.x.insert(tr.x.end(), x.data(), x.data() + x.size());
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
    y6 = advance(s, t, static_cast<double>(k + 1) * T, y6, u, &out.integrator);
    if (progress && k >= next_report) {
      progress(static_cast<double>(k) / static_cast<double>(N));
      next_report = k + std::max(1L, N / 100);
    }
  }
  if (progress) progress(1.0);
}

/// A firmware controller as a StepFn: SI in, SI out, the estimate converted with `estimate_unit`.
template <typename Controller, std::size_t NY, std::size_t NU, std::size_t N>
struct FirmwareStep {
  Controller controller;
  fw::Vec<double, N> estimate_unit;  // SI per stored unit of each estimate component

  StepOutput operator()(const Eigen::VectorXd& y, bool valid) {
    fw::Vec<double, NY> y_si{};
    for (std::size_t i = 0; i < NY; ++i) y_si[i] = y(static_cast<Eigen::Index>(i));
    fw::Vec<double, NU> u_si{};
    const fw::StepStatus st = controller.step_si(y_si, valid, u_si);
    StepOutput o;
    o.command.resize(NU);
    for (std::size_t j = 0; j < NU; ++j) o.command(static_cast<Eigen::Index>(j)) = u_si[j];
    o.estimate.resize(N);
    const auto& z = controller.estimate();
    for (std::size_t i = 0; i < N; ++i) o.estimate(static_cast<Eigen::Index>(i)) = fw::to_double(z[i]) * estimate_unit[i];
    o.used = st.measurement_used;
    o.rejection = static_cast<std::uint8_t>(st.rejection);
    o.degraded = st.degraded;
    o.saturated = static_cast<std::uint32_t>(st.saturated);
    o.status_word = fw::status_word(st);
    o.counters = controller.counters();
    return o;
  }
};

}  // namespace srpctl::hostsim::detail
