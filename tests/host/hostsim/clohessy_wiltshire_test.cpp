// plant.model = "clohessy-wiltshire" and hostsim's Hill frame against independent references:
//  - the model's zero-order hold (control::c2d_zoh) against the closed-form Clohessy-Wiltshire state-transition
//    matrix (H. D. Curtis, Orbital Mechanics for Engineering Students, eq. 7.53; Vallado, Fundamentals of
//    Astrodynamics and Applications, 4th ed., section 6.8) and its integral, written out below;
//  - the linearization identity: a small deviation from a circular orbit, propagated by the nonlinear two-body
//    truth (astro::propagate_kepler) and rotated into the Hill frame by this file's own rotation, follows the
//    closed form with an error quadratic in the deviation (halving it divides the error by 4);
//  - the test mission tests/host/missions/cw-station-keeping.toml: its design, its open loop (hostsim's Encke
//    truth seen through hostsim's Hill frame) against the closed form, and its closed loop.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <string>

#include "srpctl/astro/kepler.hpp"
#include "srpctl/control/discretize.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/hostsim/output.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/mission.hpp"
#include "srpctl/mission/plant.hpp"

// A named namespace: the sanitized build compiles the test sources as one unity file.
namespace cw_test {
namespace {

namespace hs = srpctl::hostsim;
namespace ms = srpctl::mission;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix63d = Eigen::Matrix<double, 6, 3>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

constexpr double kMu = 3.986004418e14;

// theta - sin(theta) without the cancellation of the difference at small theta (its series below 0.1).
double theta_minus_sin(double th) {
  if (std::abs(th) >= 0.1) return th - std::sin(th);
  const double t2 = th * th;
  return th * t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0 * (1.0 - t2 / 110.0))));
}

// The Clohessy-Wiltshire state-transition matrix over t, state [x y z vx vy vz] (x radial, y along-track, z
// normal), Curtis eq. 7.53 (Vallado section 6.8), with theta = n t, c = cos theta, s = sin theta:
//   Phi_rr = [[4 - 3c, 0, 0], [6 (s - theta), 1, 0], [0, 0, c]]
//   Phi_rv = [[s/n, 2 (1 - c)/n, 0], [-2 (1 - c)/n, (4 s - 3 theta)/n, 0], [0, 0, s/n]]
//   Phi_vr = [[3 n s, 0, 0], [-6 n (1 - c), 0, 0], [0, 0, -n s]]
//   Phi_vv = [[c, 2 s, 0], [-2 s, 4 c - 3, 0], [0, 0, c]]
// (1 - c = 2 sin^2(theta/2), exact at small theta.)
Matrix6d cw_stm(double n, double t) {
  const double th = n * t, c = std::cos(th), s = std::sin(th);
  const double one_minus_c = 2.0 * std::sin(th / 2.0) * std::sin(th / 2.0);
  Matrix6d P = Matrix6d::Zero();
  P(0, 0) = 4.0 - 3.0 * c;
  P(1, 0) = -6.0 * theta_minus_sin(th);
  P(1, 1) = 1.0;
  P(2, 2) = c;
  P(0, 3) = s / n;
  P(0, 4) = 2.0 * one_minus_c / n;
  P(1, 3) = -2.0 * one_minus_c / n;
  P(1, 4) = (4.0 * s - 3.0 * th) / n;
  P(2, 5) = s / n;
  P(3, 0) = 3.0 * n * s;
  P(4, 0) = -6.0 * n * one_minus_c;
  P(5, 2) = -n * s;
  P(3, 3) = c;
  P(3, 4) = 2.0 * s;
  P(4, 3) = -2.0 * s;
  P(4, 4) = 4.0 * c - 3.0;
  P(5, 5) = c;
  return P;
}

// Its zero-order-hold input matrix, the velocity columns of Phi integrated over [0, T] (term by term):
//   int Phi_rv = [[(1 - c)/n^2, 2 (theta - s)/n^2, 0], [-2 (theta - s)/n^2, 4 (1 - c)/n^2 - 3 T^2 / 2, 0],
//                 [0, 0, (1 - c)/n^2]]
//   int Phi_vv = [[s/n, 2 (1 - c)/n, 0], [-2 (1 - c)/n, 4 s/n - 3 T, 0], [0, 0, s/n]]
Matrix63d cw_input(double n, double T) {
  const double th = n * T, s = std::sin(th);
  const double one_minus_c = 2.0 * std::sin(th / 2.0) * std::sin(th / 2.0);
  const double n2 = n * n;
  Matrix63d G = Matrix63d::Zero();
  G(0, 0) = one_minus_c / n2;
  G(0, 1) = 2.0 * theta_minus_sin(th) / n2;
  G(1, 0) = -G(0, 1);
  G(1, 1) = 4.0 * one_minus_c / n2 - 1.5 * T * T;
  G(2, 2) = one_minus_c / n2;
  G(3, 0) = s / n;
  G(3, 1) = 2.0 * one_minus_c / n;
  G(4, 0) = -G(3, 1);
  G(4, 1) = 4.0 * s / n - 3.0 * T;
  G(5, 2) = s / n;
  return G;
}

// The in-plane rows/columns {x, y, vx, vy} of a 3D state matrix (or rows of an input matrix, columns {x, y}).
Eigen::MatrixXd in_plane(const Eigen::MatrixXd& M, bool square) {
  const int idx[] = {0, 1, 3, 4};
  const Eigen::Index cols = square ? 4 : 2;
  Eigen::MatrixXd out(4, cols);
  for (int i = 0; i < 4; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) out(i, j) = M(idx[i], square ? idx[j] : j);
  return out;
}

// Velocities in units of n * length and accelerations in n^2 * length, so that every entry is a function of
// theta alone and one relative error is meaningful across the blocks: S = diag(1, .., 1/n, ..).
Eigen::MatrixXd scale_rows(const Eigen::MatrixXd& M, double n) {
  Eigen::MatrixXd out = M;
  out.bottomRows(M.rows() / 2) /= n;
  return out;
}
double relative_difference(const Eigen::MatrixXd& ours, const Eigen::MatrixXd& reference) {
  return (ours - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

// This file's own Hill frame of a reference state: rows x_hat = r_hat, y_hat = h_hat x r_hat, z_hat = h_hat, and
// the frame rate |h| / |r|^2 about z_hat.
struct Frame {
  Eigen::Matrix3d R;
  double w;
};
Frame frame_of(const srpctl::astro::CartesianState& ref) {
  const Eigen::Vector3d h = ref.r_N.cross(ref.v_N);
  Frame f;
  f.R.row(0) = ref.r_N.normalized();
  f.R.row(2) = h.normalized();
  f.R.row(1) = h.normalized().cross(ref.r_N.normalized());
  f.w = h.norm() / ref.r_N.squaredNorm();
  return f;
}
// [dr_H; dv_H] of an inertial deviation: dv_H = R dv_N - w_H x dr_H, w_H = (0, 0, w).
Vector6d to_hill(const Frame& f, const Eigen::Vector3d& dr_N, const Eigen::Vector3d& dv_N) {
  const Eigen::Vector3d r = f.R * dr_N;
  const Eigen::Vector3d v = f.R * dv_N - Eigen::Vector3d(0.0, 0.0, f.w).cross(r);
  Vector6d out;
  out << r, v;
  return out;
}
void from_hill(const Frame& f, const Vector6d& x_H, Eigen::Vector3d& dr_N, Eigen::Vector3d& dv_N) {
  const Eigen::Vector3d r = x_H.head<3>();
  dr_N = f.R.transpose() * r;
  dv_N = f.R.transpose() * (x_H.tail<3>() + Eigen::Vector3d(0.0, 0.0, f.w).cross(r));
}

// A circular orbit of radius a, inclination i and node raan, at the node at t = 0.
srpctl::astro::CartesianState circular(double a, double i, double raan) {
  srpctl::astro::CartesianState x;
  x.r_N = a * Eigen::Vector3d(std::cos(raan), std::sin(raan), 0.0);
  x.v_N =
      std::sqrt(kMu / a) * Eigen::Vector3d(-std::sin(raan) * std::cos(i), std::cos(raan) * std::cos(i), std::sin(i));
  return x;
}

std::string mission_text() {
  return ms::read_mission_file(std::string(SRPCTL_SOURCE_DIR) + "/tests/host/missions/cw-station-keeping.toml");
}
std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}
// The test mission without its [srp] section (the orbit stays circular, the truth purely two-body).
std::string without_srp(const std::string& text) {
  const auto begin = text.find("[srp]");
  const auto end = text.find("[guidance]");
  REQUIRE(begin != std::string::npos);
  REQUIRE(end > begin);
  std::string out = text;
  return out.erase(begin, end - begin);
}

// Largest |x_k - Phi(t_k) x_0| over the trace, position in m and velocity scaled by 1/n to m; and |x| at its
// largest.
struct OpenLoopError {
  double error = 0.0, largest = 0.0;
};
OpenLoopError against_closed_form(const hs::Trace& tr, int d, double n) {
  OpenLoopError out;
  Vector6d x0 = Vector6d::Zero();
  for (int i = 0; i < d; ++i) {
    x0(i) = tr.x[static_cast<std::size_t>(i)];
    x0(3 + i) = tr.x[static_cast<std::size_t>(d + i)];
  }
  for (long k = 0; k < tr.rows; ++k) {
    const Vector6d cw = cw_stm(n, tr.t[static_cast<std::size_t>(k)]) * x0;
    for (int i = 0; i < d; ++i) {
      const double* x = tr.x.data() + k * tr.n;
      out.error = std::max({out.error, std::abs(x[i] - cw(i)), std::abs(x[d + i] - cw(3 + i)) / n});
      out.largest = std::max({out.largest, std::abs(x[i]), std::abs(x[d + i]) / n});
    }
  }
  return out;
}

}  // namespace

TEST_CASE("clohessy-wiltshire: the zero-order hold equals the closed-form CW transition (Curtis eq. 7.53)", "[cw]") {
  double worst_phi = 0.0, worst_gamma = 0.0;
  // LEO (500 km), GEO and a fast 1e-2 rad/s; theta = n T from 7e-6 to 6 rad.
  for (const double n : {1.1067834463349404e-3, 7.2921159e-5, 1.0e-2}) {
    for (const double T : {0.1, 1.0, 10.0, 600.0}) {
      for (const int d : {3, 2}) {
        const ms::LinearPlant p = ms::clohessy_wiltshire(n, d);
        const srpctl::control::DiscreteModel zoh = srpctl::control::c2d_zoh(p.A, p.B, T);
        Eigen::MatrixXd phi = cw_stm(n, T), gamma = cw_input(n, T);
        if (d == 2) {
          phi = in_plane(phi, true);
          gamma = in_plane(gamma, false);
        }
        // Phi scaled as S Phi S^-1, Gamma as n^2 S Gamma.
        Eigen::MatrixXd phi_ours = scale_rows(zoh.A, n), phi_ref = scale_rows(phi, n);
        phi_ours.rightCols(d) *= n;
        phi_ref.rightCols(d) *= n;
        const double e_phi = relative_difference(phi_ours, phi_ref);
        const double e_gamma = relative_difference(n * n * scale_rows(zoh.B, n), n * n * scale_rows(gamma, n));
        INFO("n = " << n << ", T = " << T << ", dimension " << d);
        CHECK(e_phi <= 1e-12);
        CHECK(e_gamma <= 1e-12);
        worst_phi = std::max(worst_phi, e_phi);
        worst_gamma = std::max(worst_gamma, e_gamma);
      }
    }
  }
  // Measured 2.8e-15 (Phi) and 2.1e-15 (Gamma), GCC 12 -O3; the bound is 1e-12.
  WARN("CW zero-order hold against the closed form: Phi " << worst_phi << ", Gamma " << worst_gamma);
}

TEST_CASE("clohessy-wiltshire: build_plant is the CW model at n = sqrt(mu / |MECO position|^3)", "[cw]") {
  const ms::Mission m = ms::parse_mission(mission_text(), "cw-station-keeping.toml");
  REQUIRE(m.plant.model == ms::PlantModel::clohessy_wiltshire);
  REQUIRE(m.plant.dimension == 3);
  const ms::LinearPlant p = ms::build_plant(m);
  const double r0 = m.scenario.meco_position_m.norm();
  const double n = std::sqrt(m.mission.mu_m3_s2 / (r0 * r0 * r0));
  CHECK(std::abs(n - 1.1067834463349404e-3) <= 1e-15);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(6, 6);
  A.topRightCorner(3, 3).setIdentity();
  A(3, 0) = 3.0 * n * n;
  A(5, 2) = -n * n;
  A(3, 4) = 2.0 * n;
  A(4, 3) = -2.0 * n;
  CHECK(p.A == A);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(6, 3);
  B.bottomRows(3).setIdentity();
  CHECK(p.B == B);
  CHECK(p.G == B);
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(3, 6);
  C.leftCols(3).setIdentity();
  CHECK(p.C == C);
  CHECK_THROWS_AS(ms::clohessy_wiltshire(0.0, 3), std::invalid_argument);
  CHECK_THROWS_AS(ms::clohessy_wiltshire(1e-3, 4), std::invalid_argument);
}

TEST_CASE("clohessy-wiltshire: hostsim's Hill transform is this file's rotation, and inverts", "[cw]") {
  const srpctl::astro::CartesianState ref =
      srpctl::astro::propagate_kepler(kMu, circular(6878137.0, 0.9006, 0.5236), 1234.0);
  const Frame f = frame_of(ref);
  const hs::HillFrame h = hs::hill_frame(ref);
  CHECK((h.R_HN - f.R).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK(std::abs(h.rate_rad_s - f.w) <= 1e-15 * f.w);
  hs::Scenario s;
  s.dimension = 3;
  const Eigen::Vector3d dr_N(12.0, -7.0, 3.0), dv_N(0.01, 0.02, -0.03);
  Vector6d y;
  y << dr_N, dv_N;
  const Vector6d ours = hs::hill_state(s, h, y);
  const Vector6d theirs = to_hill(f, dr_N, dv_N);
  CHECK((ours - theirs).cwiseAbs().maxCoeff() <= 1e-14);
  CHECK((hs::inertial_deviation(h, ours.head<3>(), ours.tail<3>()) - y).cwiseAbs().maxCoeff() <= 1e-14);
}

TEST_CASE("clohessy-wiltshire: the nonlinear two-body deviation follows CW to second order in the deviation", "[cw]") {
  // About a circular 500 km orbit (51.6 deg, node 30 deg), over a quarter of an orbit: the error of the closed
  // form against Kepler propagation of reference + deviation, rotated into the Hill frame, is O(|delta|^2 / r).
  const double a = 6878137.0;
  const double n = std::sqrt(kMu / (a * a * a));
  const double period = 2.0 * 3.14159265358979323846 / n;
  const srpctl::astro::CartesianState ref0 = circular(a, 51.6 * 3.14159265358979323846 / 180.0, 0.5235987755982988);
  Vector6d unit;
  unit << 100.0, -80.0, 60.0, 0.08, -0.12, 0.05;  // m, m/s
  const auto worst_error = [&](double scale) {
    const Vector6d x0 = scale * unit;
    srpctl::astro::CartesianState true0 = ref0;
    Eigen::Vector3d dr, dv;
    from_hill(frame_of(ref0), x0, dr, dv);
    true0.r_N += dr;
    true0.v_N += dv;
    double worst = 0.0;
    for (int k = 1; k <= 20; ++k) {
      const double t = 0.25 * period * k / 20.0;
      const srpctl::astro::CartesianState ref = srpctl::astro::propagate_kepler(kMu, ref0, t);
      const srpctl::astro::CartesianState x = srpctl::astro::propagate_kepler(kMu, true0, t);
      const Vector6d hill = to_hill(frame_of(ref), x.r_N - ref.r_N, x.v_N - ref.v_N);
      const Vector6d e = hill - cw_stm(n, t) * x0;
      worst = std::max({worst, e.head<3>().cwiseAbs().maxCoeff(), e.tail<3>().cwiseAbs().maxCoeff() / n});
    }
    return worst;
  };
  const double e1 = worst_error(1.0), e2 = worst_error(0.5), e4 = worst_error(0.25);
  // Quadratic: each halving divides the error by 4 (measured 4.00 and 4.00; 2 would be a first-order error,
  // a wrong frame or rate). The full-size error, of a deviation of 141 m and 0.15 m/s at t = 0, is 2.3 cm
  // (measured 0.0229 m, then 5.7e-3 and 1.4e-3 m).
  CHECK(e1 / e2 >= 3.8);
  CHECK(e1 / e2 <= 4.2);
  CHECK(e2 / e4 >= 3.8);
  CHECK(e2 / e4 <= 4.2);
  CHECK(e1 <= 0.05);
  WARN("CW against two-body truth, quarter orbit: error "
       << e1 << ", " << e2 << ", " << e4 << " m for deviations 1, 1/2, 1/4; ratios " << e1 / e2 << ", " << e2 / e4);
}

TEST_CASE("cw-station-keeping: gaingen designs it and the closed loop is stable", "[cw]") {
  const ms::Mission m = ms::parse_mission(mission_text(), "cw-station-keeping.toml");
  const srpctl::gaingen::Design d = srpctl::gaingen::design(m);
  CHECK(d.plant.A.rows() == 6);
  CHECK(d.observer.disturbance);
  for (const std::complex<double>& s : d.lqr_continuous.eigenvalues) CHECK(s.real() < 0.0);
  const double rho_controller = srpctl::gaingen::spectral_radius(d.controller_eigenvalues);
  const double rho_observer = srpctl::gaingen::spectral_radius(d.observer.eigenvalues);
  CHECK(rho_controller < 1.0);
  CHECK(rho_observer < 1.0);
  CHECK(d.loop_spectral_radius < 1.0);
  WARN("cw-station-keeping: spectral radii controller " << rho_controller << ", observer " << rho_observer << ", loop "
                                                        << d.loop_spectral_radius);
}

TEST_CASE("cw-station-keeping: the open loop on the circular arc follows the CW closed form", "[cw]") {
  // No SRP: hostsim's Encke truth about the circular arc, seen through its Hill frame, against Phi(t) x(0);
  // the difference is the nonlinearity, so halving the injection errors divides it by 4.
  const std::string text = without_srp(mission_text());
  const ms::Mission m = ms::parse_mission(text, "cw-open-loop.toml");
  const hs::Scenario s = hs::build_scenario(m);
  REQUIRE(s.hill);
  REQUIRE(s.srp.kind == srpctl::astro::SrpKind::none);
  const double r0 = m.scenario.meco_position_m.norm();
  const double n = std::sqrt(m.mission.mu_m3_s2 / (r0 * r0 * r0));
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  // The first row is the injection error itself, in the Hill frame (the velocity also carries the MECO
  // elements' circular velocity minus the Lambert arc's, rounding: measured 1.8e-12 m/s).
  double worst_v0 = 0.0;
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(r.trace.x[static_cast<std::size_t>(i)] - m.scenario.injection_position_error_m(i)) <= 1e-12);
    worst_v0 = std::max(
        worst_v0, std::abs(r.trace.x[static_cast<std::size_t>(3 + i)] - m.scenario.injection_velocity_error_m_s(i)));
  }
  CHECK(worst_v0 <= 1e-9);
  const OpenLoopError full = against_closed_form(r.trace, 3, n);

  const std::string half_text = replace(replace(text, "[50.0, -30.0, 20.0]", "[25.0, -15.0, 10.0]"),
                                        "[0.05, -0.02, 0.03]", "[0.025, -0.01, 0.015]");
  const ms::Mission half = ms::parse_mission(half_text, "cw-open-loop-half.toml");
  const hs::Scenario sh = hs::build_scenario(half);
  const hs::MethodResult rh = hs::run_method(sh, half, hs::Method::open_loop, ms::Arithmetic::float64);
  const OpenLoopError halved = against_closed_form(rh.trace, 3, n);
  // Over 3000 s (0.53 orbit) the deviation grows to 1.1 km; the closed form holds to its nonlinear error
  // (measured 0.065 m of |x| = 1066 m, and 0.016 m at half the injection errors: ratio 4.000), bounded by
  // 3 |x|^2 / r0 (0.5 m).
  CHECK(full.error <= 3.0 * full.largest * full.largest / r0);
  CHECK(full.error / halved.error >= 3.8);
  CHECK(full.error / halved.error <= 4.2);
  WARN("cw-station-keeping open loop: x(0) velocity off the injection error by " << worst_v0 << " m/s");
  WARN("cw-station-keeping open loop: |x - Phi x0| " << full.error << " m of |x| " << full.largest << " m; halved "
                                                     << halved.error << " m; ratio " << full.error / halved.error);
  // The CSV: Hill-frame columns under the usual names, and no ref_* columns.
  const std::string csv = hs::trace_csv(s, r);
  const std::string header = csv.substr(0, csv.find('\n'));
  CHECK(header.rfind("t_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,", 0) == 0);
  CHECK(header.find("ref_") == std::string::npos);
  CHECK(hs::reference_track(s, r.trace.t).t_s.empty());
}

TEST_CASE("cw-station-keeping: the planar model's open loop follows the in-plane closed form", "[cw]") {
  const std::string text = R"(
[mission]
name = "cw-planar"
[plant]
model = "clohessy-wiltshire"
dimension = 2
[controller]
sample_time = 10.0
[observer]
poles = [-0.02, -0.021, -0.022, -0.023]
disturbance = false
[guidance]
time_of_flight = 1800.0
retrograde = true
target_elements = { a = 6878137.0, e = 0.0, i = 180.0, raan = 0.0, argp = 0.0, nu = 114.14523655788503 }
[scenario]
meco_elements = { a = 6878137.0, e = 0.0, i = 180.0, raan = 0.0, argp = 0.0, nu = 30.0 }
injection_position_error = [40.0, 25.0]
injection_velocity_error = [-0.03, 0.02]
horizon = 2000.0
relative_tolerance = 1e-12
absolute_tolerance = 1e-9
)";
  // Retrograde (i = 180: h along -z), so the Hill frame's z is -z and its y axis the other way round.
  const ms::Mission m =
      ms::parse_mission(replace(text, "nu = 114.14523655788503", "nu = 144.14523655788503"), "cw-planar.toml");
  const hs::Scenario s = hs::build_scenario(m);
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  const double r0 = m.scenario.meco_position_m.norm();
  const double n = std::sqrt(m.mission.mu_m3_s2 / (r0 * r0 * r0));
  CHECK(std::abs(r.trace.x[0] - 40.0) <= 1e-12);
  CHECK(std::abs(r.trace.x[1] - 25.0) <= 1e-12);
  const OpenLoopError e = against_closed_form(r.trace, 2, n);
  CHECK(e.error <= 3.0 * e.largest * e.largest / r0);
  WARN("planar, retrograde CW open loop: |x - Phi x0| " << e.error << " m of |x| " << e.largest << " m");
}

TEST_CASE("cw-station-keeping: the closed loop holds the slot against SRP with bounded thrust", "[cw]") {
  const ms::Mission m = ms::parse_mission(mission_text(), "cw-station-keeping.toml");
  const hs::Scenario s = hs::build_scenario(m);
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::observer_lqr_dob, ms::Arithmetic::float64);
  const double injection = m.scenario.injection_position_error_m.norm();  // 61.6 m
  // Terminal Hill-frame position error, the 1 m noise filtered: measured 0.115 m (steady state, the largest
  // over the last 300 s, 0.45 m); bound a tenth of the injection.
  CHECK(r.metrics.terminal_error_m <= 0.1 * injection);
  CHECK(r.metrics.steady_state_error_m <= 0.1 * injection);
  CHECK(r.saturated_steps > 0);  // the 1e-3 m/s^2 thrust limit acts in the first samples
  // The sensor rounds the absolute Hill-frame position (|rho|, 0, 0) + dr_H to 1 cm.
  const double q = m.sensors.quantization_m;
  for (long k = 0; k < r.trace.rows; k += 97) {
    const double* y = r.trace.y.data() + k * r.trace.ny;
    const double absolute[] = {y[0] + hs::reference_at(s, r.trace.t[static_cast<std::size_t>(k)]).r_N.norm(), y[1],
                               y[2]};
    for (const double v : absolute) CHECK(std::abs(v / q - std::round(v / q)) <= 1e-5);
  }
  WARN("cw-station-keeping closed loop: terminal " << r.metrics.terminal_error_m << " m, steady state "
                                                   << r.metrics.steady_state_error_m << " m, of an injection of "
                                                   << injection << " m; saturated steps " << r.saturated_steps);
}

}  // namespace cw_test
