// hostsim run's loop against identities and independent solutions: the chained Encke truth over 10
// orbits against Kepler, the paper model's closed loops against their analytic discrete steady states,
// and the observer-only method's divergence. Horizons are short (200 s of the paper's 4000 s).
#include "srpctl/hostsim/simulate.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "srpctl/astro/kepler.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/hostsim/random.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/mission/mission.hpp"
#include "srpctl/mission/plant.hpp"

namespace {

namespace hs = srpctl::hostsim;
namespace ms = srpctl::mission;

std::string shipped(const char* name) {
  return ms::read_mission_file(std::string(SRPCTL_SOURCE_DIR) + "/missions/" + name);
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// missions/paper.toml over the paper's 200 s run.
ms::Mission paper_200s() {
  return ms::parse_mission(replace(shipped("paper.toml"), "horizon = 4000.0", "horizon = 200.0"), "paper-200s.toml");
}

hs::MethodResult fly(const ms::Mission& m, hs::Method method, ms::Arithmetic a = ms::Arithmetic::float64) {
  const hs::Scenario s = hs::build_scenario(m);
  return hs::run_method(s, m, method, a);
}

Eigen::VectorXd last_state(const hs::Trace& tr) {
  return Eigen::Map<const Eigen::VectorXd>(tr.x.data() + (tr.rows - 1) * tr.n, tr.n);
}

}  // namespace

TEST_CASE("hostsim open loop over 10 orbits conserves energy and momentum to 1e-10 and lands on Kepler", "[hostsim]") {
  // 2D gravity-gradient truth (Encke about the Lambert arc), no SRP, 1 m/s injection error: the
  // sample-to-sample chain of hostsim's loop (10 s samples) over 10 periods of the perturbed orbit.
  const std::string text = R"(
[mission]
name = "ten-orbits"
[plant]
model = "gravity-gradient"
dimension = 2
[controller]
sample_time = 10.0
[observer]
poles = [-0.2, -0.21, -0.22, -0.23]
disturbance = false
[guidance]
target_position = [0.0, 7000.0e3]
time_of_flight = 1458.0
[scenario]
meco_position = [7000.0e3, 0.0]
injection_velocity_error = [1.0, -0.5]
horizon = 58320.0
relative_tolerance = 1e-13
absolute_tolerance = 1e-9
)";
  const ms::Mission m = ms::parse_mission(text, "ten-orbits.toml");
  const hs::Scenario s = hs::build_scenario(m);
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  srpctl::astro::CartesianState x0 = s.reference_t0;
  x0.v_N += Eigen::Vector3d(1.0, -0.5, 0.0);
  const double mu = s.mu;
  const double e0 = srpctl::astro::specific_energy(mu, x0);
  const double h0 = srpctl::astro::specific_angular_momentum(x0).norm();
  const double period = 2.0 * 3.14159265358979323846 * std::sqrt(std::pow(-mu / (2.0 * e0), 3) / mu);
  REQUIRE(static_cast<double>(s.samples) * s.sample_time_s >= 10.0 * period);
  double worst_e = 0.0, worst_h = 0.0;
  srpctl::astro::CartesianState x;
  for (long k = 0; k < r.trace.rows; ++k) {
    const double t = r.trace.t[static_cast<std::size_t>(k)];
    const srpctl::astro::CartesianState ref = hs::reference_at(s, t);
    const double* d = r.trace.x.data() + k * r.trace.n;
    x.r_N = ref.r_N + Eigen::Vector3d(d[0], d[1], 0.0);
    x.v_N = ref.v_N + Eigen::Vector3d(d[2], d[3], 0.0);
    worst_e = std::max(worst_e, std::abs((srpctl::astro::specific_energy(mu, x) - e0) / e0));
    worst_h = std::max(worst_h, std::abs(srpctl::astro::specific_angular_momentum(x).norm() - h0) / h0);
  }
  const srpctl::astro::CartesianState kepler = srpctl::astro::propagate_kepler(mu, x0, r.trace.t.back());
  const double position_error = (x.r_N - kepler.r_N).norm();
  CHECK(worst_e <= 1e-10);
  CHECK(worst_h <= 1e-10);
  // Bound: 10 um after 10 orbits (~16 h), the deviation from the arc having grown to 87 km (measured
  // 1.6e-6 m at rtol 1e-13).
  CHECK(position_error <= 1e-5);
  WARN("10 orbits through hostsim's loop: energy "
       << worst_e << ", momentum " << worst_h << ", |r - r_kepler| = " << position_error << " m, |delta| = "
       << Eigen::Vector2d(x.r_N.x() - hs::reference_at(s, r.trace.t.back()).r_N.x(),
                          x.r_N.y() - hs::reference_at(s, r.trace.t.back()).r_N.y())
              .norm()
       << " m");
}

TEST_CASE("paper model, constant SRP: observer-lqr-dob removes the bias (steady-state error below 1 cm)", "[hostsim]") {
  const ms::Mission m = paper_200s();
  const hs::MethodResult r = fly(m, hs::Method::observer_lqr_dob);
  CHECK(r.metrics.steady_state_error_m < 1e-2);
  // Stronger: the bias is removed to rounding (the 9.6 km/s injection transient is 4.6 km) and the
  // disturbance estimate equals the SRP acceleration of the mission (paper Section V). The rounding is that of
  // the raw position the firmware is given (guidance.hpp: it subtracts its own reference), an ulp of 1.9e-9 m at
  // the arc's 1e7 m: the bias within a few of them [1.4e-9 m], the estimate within 2e-9 m/s^2 [1.5e-9].
  CHECK(r.metrics.steady_state_error_m < 1e-8);
  const Eigen::VectorXd& w = m.srp->constant_acceleration_m_s2;
  const double* z = r.trace.z.data() + (r.trace.rows - 1) * r.trace.nz;
  CHECK(std::abs(z[4] - w(0)) <= 2e-9);
  CHECK(std::abs(z[5] - w(1)) <= 2e-9);
  REQUIRE(r.metrics.settling_time_s.has_value());
  CHECK(*r.metrics.settling_time_s < 20.0);
}

TEST_CASE("paper model, constant SRP: lqr and observer-lqr keep the analytic steady-state bias", "[hostsim]") {
  // Discrete steady states with the constant w (Ad, Bd, Gd, K, L of the design; firmware current form):
  //   A:  x = Ad x - Bd K x + Gd w
  //   C:  x = Ad x - Bd K z + Gd w,  z = (I - L C)(Ad z - Bd K z) + L C x
  // Neither has an integrator, so both keep a bias of order |w| / |s_c|^2; by the separation principle
  // C's loop has A's eigenvalues plus the observer's, but its bias adds the observer's steady estimation
  // error e = x - z (a constant disturbance is not in the observer's model): C's bias = A's + the
  // response of the regulator to K e. Measured in the 200 s paper run, to 1e-8 m.
  const ms::Mission m = paper_200s();
  const hs::MethodResult ra = fly(m, hs::Method::lqr);
  const hs::MethodResult rc = fly(m, hs::Method::observer_lqr);
  ms::Mission mc = m;
  mc.observer.disturbance = false;
  mc.observer.poles.resize(4);
  const srpctl::gaingen::Design d = srpctl::gaingen::design(mc);
  const Eigen::Vector2d w = m.srp->constant_acceleration_m_s2;
  const Eigen::MatrixXd I4 = Eigen::MatrixXd::Identity(4, 4);
  const Eigen::VectorXd xa = (I4 - d.Ad + d.Bd * d.K).partialPivLu().solve(d.Gd * w);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(8, 8);
  M.topLeftCorner(4, 4) = I4 - d.Ad;
  M.topRightCorner(4, 4) = d.Bd * d.K;
  M.bottomLeftCorner(4, 4) = -d.observer.L * d.plant.C;
  M.bottomRightCorner(4, 4) = I4 - (I4 - d.observer.L * d.plant.C) * (d.Ad - d.Bd * d.K);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(8);
  rhs.head(4) = d.Gd * w;
  const Eigen::VectorXd xc = M.partialPivLu().solve(rhs).head(4);
  const Eigen::VectorXd sim_a = last_state(ra.trace), sim_c = last_state(rc.trace);
  // To the rounding of the raw position the firmware is given (an ulp of 1.9e-9 m at 1e7 m; the test above).
  CHECK((sim_a - xa).norm() <= 1e-9 * xa.norm() + 1e-8);
  CHECK((sim_c - xc).norm() <= 1e-9 * xc.norm() + 1e-8);
  // Steady-state error (max |r| over the last 10 %) is the analytic bias, for both.
  CHECK(std::abs(ra.metrics.steady_state_error_m - xa.head(2).norm()) <= 1e-8);
  CHECK(std::abs(rc.metrics.steady_state_error_m - xc.head(2).norm()) <= 1e-8);
  // Both are of the same order (w / |s|^2 with |s| ~ 1/s): within a factor 4 of each other, and far
  // from the disturbance observer's zero.
  const double ratio = rc.metrics.steady_state_error_m / ra.metrics.steady_state_error_m;
  CHECK(ratio > 0.25);
  CHECK(ratio < 4.0);
  WARN("steady-state bias: lqr " << ra.metrics.steady_state_error_m << " m, observer-lqr "
                                 << rc.metrics.steady_state_error_m << " m (ratio " << ratio << ")");
}

TEST_CASE("paper model: the observer alone (no control) diverges as the paper says", "[hostsim]") {
  const ms::Mission m = paper_200s();
  const hs::MethodResult r = fly(m, hs::Method::observer);
  // No control: the 9.6 km/s injection error carries the spacecraft away from the arc, monotonically.
  CHECK(r.metrics.control_energy == 0.0);
  CHECK(!r.metrics.settling_time_s.has_value());
  CHECK(r.metrics.terminal_error_m == r.metrics.peak_error_m);
  CHECK(r.metrics.terminal_error_m > 1.5e6);
  // It flies exactly the open loop (the firmware commands zero).
  const hs::MethodResult open = fly(m, hs::Method::open_loop);
  CHECK(open.metrics.terminal_error_m == r.metrics.terminal_error_m);
}

TEST_CASE("the same mission flown twice gives identical traces", "[hostsim]") {
  const ms::Mission m =
      ms::parse_mission(replace(shipped("leo-cubesat.toml"), "horizon = 1800.0", "horizon = 120.0"), "leo-120s.toml");
  const hs::MethodResult a = fly(m, hs::Method::observer_lqr_dob, ms::Arithmetic::float32);
  const hs::MethodResult b = fly(m, hs::Method::observer_lqr_dob, ms::Arithmetic::float32);
  CHECK(a.trace.x == b.trace.x);
  CHECK(a.trace.u == b.trace.u);
  CHECK(std::memcmp(a.trace.y.data(), b.trace.y.data(), a.trace.y.size() * sizeof(double)) == 0);
  CHECK(a.measurements_used < static_cast<std::uint32_t>(a.trace.rows));  // dropouts happened
}

TEST_CASE("sensor: bias, quantization of the reported position and dropouts as the mission states", "[hostsim]") {
  const ms::Mission m = ms::parse_mission(
      replace(replace(shipped("paper.toml"), "horizon = 4000.0", "horizon = 200.0"), "position_noise = 0.0 ",
              "bias = [0.5, -0.25]\nquantization = 0.01\ndropout_probability = 0.2\nposition_noise = 0.0 "),
      "paper-sensor.toml");
  const hs::Scenario s = hs::build_scenario(m);
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  long dropped = 0;
  for (long k = 0; k < r.trace.rows; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    if (r.trace.valid[ku] == 0) {
      ++dropped;
      CHECK(std::isnan(r.trace.y[2 * ku]));
      continue;
    }
    const Eigen::Vector3d rho = hs::reference_at(s, r.trace.t[ku]).r_N;
    const double bias[] = {0.5, -0.25};
    for (std::size_t i = 0; i < 2; ++i) {
      // The sensor reports the absolute position rounded to 1 cm; the firmware gets it minus the arc.
      const double reported =
          0.01 * std::round((rho(static_cast<Eigen::Index>(i)) + r.trace.x[4 * ku + i] + bias[i]) / 0.01);
      CHECK(r.trace.y[2 * ku + i] == reported - rho(static_cast<Eigen::Index>(i)));
    }
  }
  const double n = static_cast<double>(r.trace.rows);
  const double fraction = static_cast<double>(dropped) / n;
  CHECK(std::abs(fraction - 0.2) <= 5.0 * std::sqrt(0.2 * 0.8 / n));  // 5 sigma of a binomial fraction
}

TEST_CASE("sensor noise has the stated standard deviation and every method sees the same sequence", "[hostsim]") {
  const ms::Mission m = ms::parse_mission(replace(replace(shipped("paper.toml"), "horizon = 4000.0", "horizon = 200.0"),
                                                  "position_noise = 0.0 ", "position_noise = [2.0, 0.5] "),
                                          "paper-noise.toml");
  const hs::Scenario s = hs::build_scenario(m);
  const hs::MethodResult a = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  const hs::MethodResult b = hs::run_method(s, m, hs::Method::observer_lqr_dob, ms::Arithmetic::float64);
  const double sigma[] = {2.0, 0.5};
  const double n = static_cast<double>(a.trace.rows);
  for (std::size_t i = 0; i < 2; ++i) {
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(a.trace.rows); ++k) {
      const double noise_a = a.trace.y[2 * k + i] - a.trace.x[4 * k + i];
      const double noise_b = b.trace.y[2 * k + i] - b.trace.x[4 * k + i];
      CHECK(std::abs(noise_a - noise_b) <=
            1e-15 * (10.0 + std::abs(a.trace.x[4 * k + i]) + std::abs(b.trace.x[4 * k + i])));
      sum += noise_a;
      sum2 += noise_a * noise_a;
    }
    const double sd = std::sqrt(sum2 / n - (sum / n) * (sum / n));
    CHECK(std::abs(sum / n) <= 5.0 * sigma[i] / std::sqrt(n));
    CHECK(std::abs(sd / sigma[i] - 1.0) <= 5.0 / std::sqrt(2.0 * n));
  }
}

TEST_CASE("thrusters apply the command one sample late, saturated per axis and in norm", "[hostsim]") {
  const ms::Mission m =
      ms::parse_mission(replace(shipped("leo-cubesat.toml"), "horizon = 1800.0", "horizon = 300.0"), "leo-300s.toml");
  const hs::Scenario s = hs::build_scenario(m);
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::observer_lqr_dob, ms::Arithmetic::float64);
  const double limit = 1.0e-3;  // max_acceleration and max_norm of the mission
  int limited = 0;
  for (std::size_t k = 0; k + 1 < static_cast<std::size_t>(r.trace.rows); ++k) {
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    if (k >= 1) {
      for (Eigen::Index j = 0; j < 3; ++j)
        expected(j) = std::clamp(r.trace.command[3 * (k - 1) + static_cast<std::size_t>(j)], -limit, limit);
      if (expected.norm() > limit) {
        expected *= limit / expected.norm();
        ++limited;
      }
    }
    const Eigen::Vector3d applied(r.trace.u[3 * k], r.trace.u[3 * k + 1], r.trace.u[3 * k + 2]);
    CHECK((applied - expected).norm() <= 1e-18);
    CHECK(applied.norm() <= limit * (1.0 + 1e-15));
  }
  CHECK(limited > 0);  // the norm limit acts in this run
}

TEST_CASE("metrics: eqs. 23-25, settling and steady state on traces with known values", "[hostsim]") {
  // e(t) = t on t_k = k h, u = (3, 4) held: terminal = T, rms^2 = (1/T) sum h (t_{k-1}^2 + t_k^2) / 2
  // = T^2 / 3 + h^2 / 6 (the trapezoidal rule's exact value for t^2), energy = 25 T.
  const double h = 0.5;
  const long n = 40;
  hs::Trace tr;
  tr.n = 1;
  tr.ny = 1;
  tr.nu = 2;
  tr.rows = n + 1;
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * h;
    tr.t.push_back(t);
    tr.x.push_back(t);
    tr.e.push_back(t);
    tr.u.push_back(k == n ? 0.0 : 3.0);
    tr.u.push_back(k == n ? 0.0 : 4.0);
  }
  const double T = h * static_cast<double>(n);
  hs::Metrics m = hs::compute_metrics(tr, h);
  CHECK(m.terminal_error_m == T);
  CHECK(m.rms_error_m == Approx(std::sqrt(T * T / 3.0 + h * h / 6.0)).epsilon(1e-15));
  CHECK(m.control_energy == Approx(25.0 * T).epsilon(1e-15));
  CHECK(m.steady_state_error_m == T);     // growing: the last 10 % holds the maximum
  CHECK(!m.settling_time_s.has_value());  // it ends at its peak
  // e_k = exp(-k / 10): within 2 % of the peak (e_0 = 1) from k = ceil(10 ln 50) = 40 on.
  for (long k = 0; k <= n; ++k) tr.e[static_cast<std::size_t>(k)] = std::exp(-static_cast<double>(k) / 10.0);
  m = hs::compute_metrics(tr, h);
  REQUIRE(m.settling_time_s.has_value());
  CHECK(*m.settling_time_s == 40 * h);
  CHECK(m.steady_state_error_m ==
        Approx(std::exp(-(n - 3) / 10.0)).epsilon(1e-15));  // max over the last 4 of 41 samples
}

namespace {

// The largest |x_k - want(t_k)| / max|want(t_k)| over the open loop's trace (the exact step) and over the
// Dormand-Prince path of the same truth (advance_sample with exact_step off), k = 0 .. N.
template <typename Want>
std::pair<double, double> open_loop_errors(const ms::Mission& m, Want want) {
  const hs::Scenario s = hs::build_scenario(m);
  REQUIRE(s.exact_step);
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  REQUIRE(r.trace.rows == s.samples + 1);
  CHECK(r.integrator.evaluations == 0);  // nothing integrated
  hs::Scenario integrated = s;
  integrated.exact_step = false;
  const auto n = static_cast<Eigen::Index>(s.n);
  double worst_exact = 0.0, worst_dopri = 0.0;
  hs::Vector6d y = s.initial;
  for (long k = 0; k < r.trace.rows; ++k) {
    const Eigen::VectorXd w = want(r.trace.t[static_cast<std::size_t>(k)]);
    const Eigen::Map<const Eigen::VectorXd> got(r.trace.x.data() + n * k, n);
    const double scale = w.cwiseAbs().maxCoeff();
    worst_exact = std::max(worst_exact, (got - w).cwiseAbs().maxCoeff() / scale);
    worst_dopri = std::max(worst_dopri, (y.head(n) - w).cwiseAbs().maxCoeff() / scale);
    if (k + 1 < r.trace.rows) y = hs::advance_sample(integrated, k, y, Eigen::Vector3d::Zero());
  }
  return {worst_exact, worst_dopri};
}

}  // namespace

TEST_CASE(
    "linear truth: the exact zero-order-hold step lands on the closed-form solutions of the paper and explicit plants",
    "[hostsim]") {
  SECTION("paper saddle over 4000 s") {
    // The paper's A decouples into x'' = w2 x + a per axis (a = the constant SRP, no command in the open
    // loop): x(t) = cosh(wt) x0 + sinh(wt)/w v0 + (cosh(wt) - 1)/w2 a, v(t) = w sinh(wt) x0 + cosh(wt) v0 +
    // sinh(wt)/w a, independent of the matrix exponential. 40 000 chained exact steps: 8.2e-15 of |x|
    // (rounding; Dormand-Prince at rtol 1e-8: 9.4e-15).
    const ms::Mission m = ms::load_mission(SRPCTL_SOURCE_DIR "/missions/paper.toml");
    const ms::LinearPlant p = ms::build_plant(m);
    const double w2 = p.A(2, 0);
    REQUIRE(p.A(3, 1) == w2);
    REQUIRE(p.A.topRightCorner(2, 2) == Eigen::Matrix2d::Identity());
    REQUIRE(p.A.topLeftCorner(2, 2).isZero(0.0));
    REQUIRE(p.A.bottomRightCorner(2, 2).isZero(0.0));
    REQUIRE((p.A(2, 1) == 0.0 && p.A(3, 0) == 0.0));
    const double w = std::sqrt(w2);
    const hs::Scenario s = hs::build_scenario(m);
    const Eigen::Vector2d a = s.srp.constant_N.head<2>();
    const Eigen::Vector2d r0 = s.initial.head<2>(), v0 = s.initial.segment<2>(2);
    const auto [exact, dopri] = open_loop_errors(m, [&](double t) {
      Eigen::VectorXd x(4);
      const double c = std::cosh(w * t), sh = std::sinh(w * t);
      x << c * r0 + sh / w * v0 + (c - 1.0) / w2 * a, w * sh * r0 + c * v0 + sh / w * a;
      return x;
    });
    CHECK(exact <= 1e-13);
    CHECK(dopri <= 1e-10);
  }
  SECTION("explicit damped oscillator over 30 s") {
    // missions/explicit-example.toml: x'' + 0.2 x' + x = w, w = 0.01, x(0) = 1, x'(0) = 0:
    // x = w + e^{-0.1 t} ((x0 - w) cos(bt) + (v0 + 0.1 (x0 - w)) / b sin(bt)), b = sqrt(0.99).
    // Exact step: 6.3e-15 of |x| (rounding); Dormand-Prince at the mission's default rtol 1e-8: 4.0e-9.
    const ms::Mission m = ms::load_mission(SRPCTL_SOURCE_DIR "/missions/explicit-example.toml");
    const ms::LinearPlant p = ms::build_plant(m);
    REQUIRE(p.A(1, 0) == -1.0);
    REQUIRE(p.A(1, 1) == -0.2);
    const double wd = m.srp->constant_acceleration_m_s2(0), x0 = 1.0, v0 = 0.0, b = std::sqrt(0.99);
    const auto [exact, dopri] = open_loop_errors(m, [&](double t) {
      const double c = std::cos(b * t), sn = std::sin(b * t), e = std::exp(-0.1 * t);
      const double p1 = x0 - wd, p2 = (v0 + 0.1 * p1) / b;
      Eigen::VectorXd x(2);
      x << wd + e * (p1 * c + p2 * sn), e * (-0.1 * (p1 * c + p2 * sn) + b * (-p1 * sn + p2 * c));
      return x;
    });
    CHECK(exact <= 1e-14);
    CHECK(dopri <= 1e-8);
    CHECK(exact < 1e-3 * dopri);
  }
}

TEST_CASE("metrics accumulated row by row equal their definitions with ties, plateaus and NaN rows", "[hostsim]") {
  // The definitions written out on the stored errors (the rule compute_metrics had before it streamed).
  const auto settling = [](const std::vector<double>& err, const std::vector<double>& t) -> std::optional<double> {
    double peak = err[0];
    for (const double v : err)
      if (peak < v) peak = v;
    const double band = 0.02 * peak;
    if (!(err.back() <= band)) return std::nullopt;
    std::size_t k = err.size();
    while (k > 0 && err[k - 1] <= band) --k;
    return t[k];
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::vector<double>> cases = {
      {1.0, 0.5, 0.01, 0.01, 0.005},               // settles at the plateau
      {0.1, 1.0, 0.5, 0.019, 0.021, 0.019, 0.01},  // leaves the band once more
      {0.5, 0.5, 1.0, 1.0, 0.02, 0.02},            // ties at the peak, ends exactly on the band
      {1.0, 0.3, nan, 0.2, 0.001, 0.001},          // a NaN row inside the transient
      {1.0, 0.001, nan, 0.001},                    // a NaN row after settling: not settled before it
      {nan, 0.1, 0.0},                             // NaN first: the peak is NaN, nothing settles
      {0.0, 0.0, 0.0},                             // all zero: settled from the start
      {1.0, 2.0, 4.0, 8.0},                        // growing
      {3.0},                                       // one row
  };
  for (const auto& err : cases) {
    std::vector<double> t;
    for (std::size_t k = 0; k < err.size(); ++k) t.push_back(0.25 * static_cast<double>(k) + 1.0);
    hs::MetricsAccumulator acc(static_cast<long>(err.size()), 0.25);
    const double u[1] = {0.0};
    for (std::size_t k = 0; k < err.size(); ++k) acc.add(t[k], &err[k], 1, u, 1);
    const hs::Metrics m = acc.result();
    const std::optional<double> want = settling(err, t);
    INFO("case of " << err.size() << " rows starting " << err[0]);
    REQUIRE(m.settling_time_s.has_value() == want.has_value());
    if (want) CHECK(*m.settling_time_s == *want);
  }
  // Random rows (noise on a decaying transient, sometimes settling): the same rule on 2000 sequences.
  std::uint64_t state = 7;
  const auto next = [&state]() { return static_cast<double>(hs::splitmix64(state) >> 11) * 0x1.0p-53; };
  for (int c = 0; c < 2000; ++c) {
    const std::size_t n = 2 + static_cast<std::size_t>(next() * 60.0);
    const double noise = next() * 0.05, decay = next();
    std::vector<double> err, t;
    for (std::size_t k = 0; k < n; ++k) {
      err.push_back(std::exp(-decay * static_cast<double>(k)) + noise * next());
      t.push_back(static_cast<double>(k));
    }
    hs::MetricsAccumulator acc(static_cast<long>(n), 1.0);
    const double u[1] = {0.0};
    for (std::size_t k = 0; k < n; ++k) acc.add(t[k], &err[k], 1, u, 1);
    const std::optional<double> got = acc.result().settling_time_s, want = settling(err, t);
    REQUIRE(got.has_value() == want.has_value());
    if (want) REQUIRE(*got == *want);
  }
}
