// The design model's nominal run (srpctl/gaingen/design_model_run.hpp) against an independent Python
// implementation of the same discrete loop (tests/reference/gaingen/design_model_run.py, its numbers in
// design_model_run.inc), gaingen's design of missions/explicit-example.toml against that script's scipy design,
// the inputs the run takes from the shipped physical missions (tests/reference/mission/shipped_mission_numbers.py)
// and the range checks. `gaingen check`'s report of it: gaingen.cli.range_check.* (range_check_test.cmake).
#include "srpctl/gaingen/design_model_run.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

struct PeakRef {
  double value;
  long sample;
};

struct ReferenceLoop {
  const char* name;
  int n, m, p, q, nz;
  std::vector<double> Ad, Bd, Gd, C, phi, gamma, cz, L, K, init, x0, d;
  bool has_u_max;
  std::vector<double> u_max;
  bool has_max_norm;
  double max_norm;
  double T;
  long N;
  std::vector<PeakRef> estimate, output, command, disturbance;
};

#include "../../reference/gaingen/design_model_run.inc"
#include "../../reference/mission/shipped_mission_numbers.inc"

namespace gg = srpctl::gaingen;
namespace ms = srpctl::mission;

Eigen::MatrixXd matrix(const std::vector<double>& v, int rows, int cols) {
  REQUIRE(v.size() == static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  Eigen::MatrixXd out(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) out(r, c) = v[static_cast<std::size_t>(r * cols + c)];
  return out;
}

Eigen::VectorXd vector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

gg::DesignLoop loop_of(const ReferenceLoop& r) {
  gg::DesignLoop l;
  l.Ad = matrix(r.Ad, r.n, r.n);
  l.Bd = matrix(r.Bd, r.n, r.m);
  l.Gd = matrix(r.Gd, r.n, r.q);
  l.C = matrix(r.C, r.p, r.n);
  l.phi = matrix(r.phi, r.nz, r.nz);
  l.gamma = matrix(r.gamma, r.nz, r.m);
  l.cz = matrix(r.cz, r.p, r.nz);
  l.L = matrix(r.L, r.nz, r.p);
  l.K = matrix(r.K, r.m, r.nz);
  l.init = matrix(r.init, r.nz, r.p);
  l.x0 = vector(r.x0);
  l.d = vector(r.d);
  if (r.has_u_max) l.u_max = vector(r.u_max);
  if (r.has_max_norm) l.max_norm = r.max_norm;
  l.sample_time_s = r.T;
  l.samples = r.N;
  return l;
}

// Largest relative difference of the peaks' values; counts the peaks whose sample differs.
struct Comparison {
  double worst_relative = 0.0;
  int sample_mismatches = 0;
};

void compare(const std::vector<gg::SignalPeak>& ours, const std::vector<PeakRef>& ref, double T, Comparison& c) {
  REQUIRE(ours.size() == ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double scale = std::max(std::fabs(ref[i].value), 1e-300);
    c.worst_relative = std::max(c.worst_relative, std::fabs(ours[i].value - ref[i].value) / scale);
    if (ours[i].sample != ref[i].sample) ++c.sample_mismatches;
    CHECK(ours[i].t_s == static_cast<double>(ours[i].sample) * T);
  }
}

Comparison compare(const gg::LoopPeaks& ours, const ReferenceLoop& ref) {
  Comparison c;
  CHECK(ours.finite);
  compare(ours.estimate, ref.estimate, ref.T, c);
  compare(ours.output, ref.output, ref.T, c);
  compare(ours.command, ref.command, ref.T, c);
  compare(ours.disturbance, ref.disturbance, ref.T, c);
  return c;
}

const ReferenceLoop& reference(const std::string& name) {
  for (const ReferenceLoop& r : kReferenceLoops)
    if (name == r.name) return r;
  FAIL("no reference loop " << name);
  return kReferenceLoops[0];
}

double relative(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& ref) {
  return (ours - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

ms::Mission mission(const std::string& file, const std::vector<std::string>& overrides = {}) {
  const std::string path = std::string(SRPCTL_MISSIONS_DIR) + "/" + file;
  return ms::parse_mission(ms::read_mission_file(path), path, overrides);
}

}  // namespace

TEST_CASE("the loop flown on the reference's matrices gives the reference's maxima", "[design_model_run]") {
  for (const ReferenceLoop& r : kReferenceLoops) {
    INFO(r.name);
    const Comparison c = compare(gg::simulate_loop(loop_of(r)), r);
    CHECK(c.worst_relative <= 1e-12);  // measured 0 on all three (the same operations in the same order)
    CHECK(c.sample_mismatches == 0);
  }
}

TEST_CASE("gaingen's design of explicit-example is the reference's, and so is its run", "[design_model_run]") {
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"explicit_example", {}},
      {"explicit_example_limited", {"actuators.max_acceleration=0.8", "actuators.max_norm=0.7"}}};
  for (const auto& [name, overrides] : cases) {
    INFO(name);
    const ReferenceLoop& r = reference(name);
    const ms::Mission m = mission("explicit-example.toml", overrides);
    const gg::Design d = gg::design(m);
    const gg::DesignModelRun run = gg::design_model_run(d, m);
    const gg::DesignLoop ref = loop_of(r);
    // scipy's expm and solve_discrete_are against gaingen's c2d_zoh, dlqr and Kalman filter.
    CHECK(relative(run.loop.Ad, ref.Ad) <= 1e-14);        // measured 2.2e-16
    CHECK(relative(run.loop.Bd, ref.Bd) <= 1e-14);        // measured 1.4e-16
    CHECK(relative(run.loop.phi, ref.phi) <= 1e-14);      // measured 2.2e-16
    CHECK(relative(run.loop.gamma, ref.gamma) <= 1e-14);  // measured 1.4e-16
    CHECK(relative(run.loop.K, ref.K) <= 1e-11);          // measured 5.2e-15
    CHECK(relative(run.loop.L, ref.L) <= 1e-11);          // measured 3.8e-14
    CHECK(relative(run.loop.init, ref.init) == 0.0);
    CHECK(relative(run.loop.cz, ref.cz) == 0.0);
    CHECK((run.loop.x0 - ref.x0).norm() == 0.0);
    CHECK((run.loop.d - ref.d).norm() == 0.0);
    CHECK(run.loop.samples == r.N);
    CHECK(run.loop.u_max.has_value() == r.has_u_max);
    CHECK(run.loop.max_norm.has_value() == r.has_max_norm);
    CHECK(!run.meco_velocity_omitted);
    const Comparison c = compare(run.peaks, r);
    CHECK(c.worst_relative <= 1e-10);  // measured 4.9e-15 and 4.2e-15: the designs' differences, through the loop
    CHECK(c.sample_mismatches == 0);
  }
}

TEST_CASE("the shipped physical missions' runs start from their injection errors, pushed by the SRP at MECO",
          "[design_model_run]") {
  {
    const ms::Mission m = mission("leo-cubesat.toml");
    const gg::DesignModelRun run = gg::design_model_run(gg::design(m), m);
    Eigen::VectorXd x0(6);
    x0 << 5.0, -3.0, 2.0, 0.02, -0.01, 0.015;  // leo-cubesat.toml's injection errors
    CHECK((run.loop.x0 - x0).norm() == 0.0);
    CHECK(!run.meco_velocity_omitted);
    // Cannonball, away from the Sun (+x), MECO on +x is lit.
    CHECK(std::fabs(run.loop.d(0) + kLeoSrpAcceleration_m_s2) <= 1e-15 * kLeoSrpAcceleration_m_s2);
    CHECK(run.loop.d(1) == 0.0);
    CHECK(run.loop.d(2) == 0.0);
    CHECK(run.loop.samples == 1800);
    CHECK(run.loop.u_max.has_value());
    CHECK(run.loop.max_norm.has_value());
    CHECK(run.peaks.finite);
    // The estimate's disturbance transient: the observer starts with the velocity unknown (Init y).
    CHECK(run.peaks.disturbance[0].value > 1e-5);
  }
  {
    const ms::Mission m = mission("paper.toml");
    const gg::DesignModelRun run = gg::design_model_run(gg::design(m), m);
    CHECK(run.meco_velocity_omitted);   // the paper's MECO velocity is 9.6 km/s off the arc: left out
    CHECK(run.loop.x0.norm() == 0.0);   // no injection errors
    const double w = 1e-6, th = 0.043;  // paper.toml's constant SRP
    CHECK(std::fabs(run.loop.d(0) - w * std::cos(th) * std::cos(th)) <= 1e-21);
    CHECK(std::fabs(run.loop.d(1) - w * std::sin(th) * std::cos(th)) <= 1e-21);
    CHECK(run.loop.samples == 40000);
  }
}

TEST_CASE("check_ranges: one line per axis of each range key, holding or not", "[design_model_run]") {
  const ms::Mission m = mission("leo-cubesat.toml", {"firmware.disturbance_range=1e-5"});
  const gg::DesignModelRun run = gg::design_model_run(gg::design(m), m);
  const std::vector<gg::RangeCheck> checks = gg::check_ranges(run, m);
  REQUIRE(checks.size() == 12);
  const char* keys[] = {"position_error_range", "velocity_error_range", "command_range", "disturbance_range"};
  const char* axes[] = {"x", "y", "z", "vx", "vy", "vz", "x", "y", "z", "x", "y", "z"};
  for (std::size_t i = 0; i < checks.size(); ++i) {
    CHECK(checks[i].key == keys[i / 3]);
    CHECK(checks[i].axis == axes[i]);
    REQUIRE(checks[i].declared);
  }
  for (std::size_t i = 9; i < 12; ++i) {
    CHECK(*checks[i].declared == 1e-5);
    CHECK(checks[i].reached.value == run.peaks.disturbance[i - 9].value);
    CHECK(!checks[i].holds());
  }
  // The position range bounds the estimate and the measurement: the larger is reported.
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(checks[i].reached.value == std::max(run.peaks.estimate[i].value, run.peaks.output[i].value));
  }
  // The command never exceeds the thrusters' limits.
  for (std::size_t i = 6; i < 9; ++i) CHECK(checks[i].reached.value <= 1e-3);

  ms::Mission bare = mission("explicit-example.toml");
  bare.firmware = ms::FirmwareSection{};  // no ranges declared
  const gg::DesignModelRun bare_run = gg::design_model_run(gg::design(bare), bare);
  for (const gg::RangeCheck& c : gg::check_ranges(bare_run, bare)) {
    CHECK(!c.declared);
    CHECK(!c.holds());
  }
}
