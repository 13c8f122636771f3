// Shared by the firmware step tests: tables from the test design (loop_design.hpp) for any arithmetic,
// the Eigen double-precision reference of the same equations, and the discrete plant.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "loop_design.hpp"
#include "srpctl/firmware/controller.hpp"

namespace srpctl::test {
using srpctl::fw::Gains;
using srpctl::fw::IeeeFormats;
using srpctl::fw::ObserverController;
using srpctl::fw::Q;
using srpctl::fw::Rejection;
using srpctl::fw::Vec;

constexpr std::size_t NX = 4, ND = 2, NU = 2, NY = 2, N = NX + ND;

// Ranges the fixed-point signals are normalised by (S = diag(ranges)).
struct Ranges {
  Eigen::VectorXd state = (Eigen::VectorXd(6) << 2000.0, 2000.0, 20.0, 20.0, 1e-2, 1e-2).finished();
  Eigen::VectorXd measurement = Eigen::Vector2d(2000.0, 2000.0);
  Eigen::VectorXd command = Eigen::Vector2d(0.05, 0.05);
};

// A q31 arithmetic for this design: normalised signals with one bit of headroom (|s| < 2), and
// coefficient formats picked for the largest scaled entry of each matrix (checked in make_gains).
struct Q31Formats {
  using State = Q<30>;
  using Measurement = Q<30>;
  using Command = Q<30>;
  using PhiMinusI = Q<31>;
  using Gamma = Q<31>;
  using C = Q<30>;
  using L = Q<28>;
  using K = Q<28>;
  using Init = Q<30>;
  using NormWeight = Q<30>;
};

// gaingen's layout (quantize.hpp): the estimate in Q29, the prediction's coefficients at the word
// boundary (Phi - I in Q32, Gamma in Q31: result shift 32, the value term out of the int64 sum); the
// other formats as Q31Formats.
struct Q31WordFormats : Q31Formats {
  using State = Q<29>;
  using PhiMinusI = Q<32>;
};

template <typename T, std::size_t R, std::size_t C>
void fill(srpctl::fw::Mat<T, R, C>& out, const Eigen::MatrixXd& m) {
  REQUIRE(m.rows() == static_cast<Eigen::Index>(R));
  REQUIRE(m.cols() == static_cast<Eigen::Index>(C));
  for (std::size_t r = 0; r < R; ++r)
    for (std::size_t c = 0; c < C; ++c) {
      const double v = m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
      if constexpr (srpctl::fw::is_q_v<T>) REQUIRE(T::fits(v));
      out[r][c] = srpctl::fw::from_double<T>(v);
    }
}

template <typename Formats>
Gains<Formats, NX, ND, NU, NY> make_gains(const LoopDesign& d, double u_limit = 0.02, double gate_m = 500.0,
                                          double norm_limit_si = 0.0) {
  const bool q = srpctl::fw::is_q_v<typename Formats::State>;
  const Ranges ranges;
  const Eigen::MatrixXd s = q ? Eigen::MatrixXd(ranges.state.asDiagonal()) : Eigen::MatrixXd::Identity(N, N);
  const Eigen::MatrixXd sy = q ? Eigen::MatrixXd(ranges.measurement.asDiagonal()) : Eigen::MatrixXd::Identity(NY, NY);
  const Eigen::MatrixXd su = q ? Eigen::MatrixXd(ranges.command.asDiagonal()) : Eigen::MatrixXd::Identity(NU, NU);
  Gains<Formats, NX, ND, NU, NY> g{};
  // The stored parts (gains.hpp): the plant rows of Phi - I and Gamma, the plant columns of C; C and K negated.
  fill(g.phi_minus_i, (s.inverse() * (d.phi - Eigen::MatrixXd::Identity(N, N)) * s).topRows(NX));
  fill(g.gamma, (s.inverse() * d.gamma * su).topRows(NX));
  fill(g.minus_c, -(sy.inverse() * d.c * s).leftCols(NX));
  fill(g.l, s.inverse() * d.l * sy);
  fill(g.minus_k, -(su.inverse() * d.k * s));
  fill(g.init, s.inverse() * d.init * sy);
  for (std::size_t j = 0; j < NU; ++j) {
    const double unit = su(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j));
    g.u_min[j] = srpctl::fw::from_double<typename Formats::Command>(-u_limit / unit);
    g.u_max[j] = srpctl::fw::from_double<typename Formats::Command>(u_limit / unit);
    g.command_unit[j] = unit;
  }
  for (std::size_t i = 0; i < NY; ++i) {
    const double unit = sy(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
    g.y_min[i] = srpctl::fw::from_double<typename Formats::Measurement>(-1000.0 / unit);
    g.y_max[i] = srpctl::fw::from_double<typename Formats::Measurement>(1000.0 / unit);
    g.innovation_gate[i] = srpctl::fw::from_double<typename Formats::Measurement>(gate_m / unit);
    g.measurement_scale[i] = 1.0 / unit;
  }
  g.degraded_after = 5;
  // The norm limit: none unless asked (norm_limit_si > 0). W = diag(S_u / max S_u) for Q, I for IEEE.
  g.norm_limited = norm_limit_si > 0.0;
  const double s_ref = su.diagonal().maxCoeff();
  g.max_norm = srpctl::fw::from_double<typename Formats::Command>(g.norm_limited ? norm_limit_si / s_ref : 0.0);
  for (std::size_t j = 0; j < NU; ++j)
    g.norm_weight[j] = srpctl::fw::from_double<typename Formats::NormWeight>(
        su(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) / s_ref);
  return g;
}

// The same equations in Eigen double precision: the reference the firmware is held to.
struct ReferenceStep {
  const LoopDesign& d;
  double u_limit;
  Eigen::VectorXd z = Eigen::VectorXd::Zero(N);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(NU);
  bool initialized = false;
  Eigen::VectorXd step(const Eigen::VectorXd& y) {
    if (!initialized) {
      z = d.init * y;
      initialized = true;
    } else {
      const Eigen::VectorXd zbar = d.phi * z + d.gamma * u;
      z = zbar + d.l * (y - d.c * zbar);
    }
    u = (-d.k * z).cwiseMax(-u_limit).cwiseMin(u_limit);
    return u;
  }
};

// Truth: the discrete plant with a constant SRP acceleration entering like the command.
struct Plant {
  const LoopDesign& d;
  Eigen::VectorXd x;
  Eigen::Vector2d srp_mps2 =
      Eigen::Vector2d(1e-6 * std::cos(0.043) * std::cos(0.043), 1e-6 * std::sin(0.043) * std::cos(0.043));
  void advance(const Eigen::VectorXd& u) {
    const Eigen::VectorXd z = (Eigen::VectorXd(N) << x, srp_mps2).finished();
    x = (d.phi * z + d.gamma * u).head(NX);
  }
  Eigen::VectorXd measure() const { return x.head(2); }
};

// A controller that has seen `steps` good measurements of a plant starting off the arc.
template <typename Formats>
struct Running {
  Gains<Formats, NX, ND, NU, NY> gains = make_gains<Formats>(loop_design());
  ObserverController<Formats, NX, ND, NU, NY> fw{gains};
  Plant plant{loop_design(), (Eigen::VectorXd(4) << 100.0, 50.0, 0.1, 0.0).finished()};
  Vec<double, NU> u{};

  explicit Running(int steps) {
    for (int k = 0; k < steps; ++k) REQUIRE(step_with(plant.measure()).measurement_used);
  }
  srpctl::fw::StepStatus step_with(const Eigen::VectorXd& y, bool valid = true) {
    const auto status = fw.step_si(Vec<double, NY>{y(0), y(1)}, valid, u);
    plant.advance(Eigen::Vector2d(u[0], u[1]));
    return status;
  }
  // What the estimate becomes when the step only propagates: zbar = Phi z + Gamma u_applied.
  Eigen::VectorXd prediction() const {
    Eigen::VectorXd z(N), ua(NU);
    for (std::size_t i = 0; i < N; ++i) z(static_cast<Eigen::Index>(i)) = fw.estimate()[i];
    for (std::size_t j = 0; j < NU; ++j) ua(static_cast<Eigen::Index>(j)) = fw.applied_command()[j];
    return loop_design().phi * z + loop_design().gamma * ua;
  }
  Eigen::VectorXd estimate() const {
    Eigen::VectorXd z(N);
    for (std::size_t i = 0; i < N; ++i) z(static_cast<Eigen::Index>(i)) = fw.estimate()[i];
    return z;
  }
};

struct Tracking {
  double max_command_error = 0;            // [m/s^2]
  double max_position_estimate_error = 0;  // [m]
  double final_position_error = 0;         // [m]
  double final_disturbance_error = 0;      // [m/s^2]
};

// Runs the firmware step (arithmetic of Formats) and the reference side by side, each closing its own
// loop around an identical plant, and reports how far the firmware strays from the reference.
template <typename Formats>
Tracking track(const LoopDesign& d, int steps, const Eigen::VectorXd& x0) {
  const auto gains = make_gains<Formats>(d);
  auto fw = srpctl::fw::make_controller(gains);
  ReferenceStep ref{d, 0.02};
  Plant plant_fw{d, x0};
  Plant plant_ref{d, x0};
  Tracking t;
  for (int k = 0; k < steps; ++k) {
    const Eigen::VectorXd y = plant_fw.measure();
    Vec<double, NY> y_si{y(0), y(1)};
    Vec<double, NU> u_si{};
    const auto status = fw.step_si(y_si, true, u_si);
    REQUIRE(status.measurement_used);
    const Eigen::VectorXd u_ref = ref.step(plant_ref.measure());
    const Eigen::Vector2d u_fw(u_si[0], u_si[1]);
    t.max_command_error = std::max(t.max_command_error, (u_fw - u_ref).cwiseAbs().maxCoeff());
    const Ranges ranges;
    const bool q = srpctl::fw::is_q_v<typename Formats::State>;
    // Fixed-size: GCC 12 reports a false -Warray-bounds on dynamic Eigen temporaries here.
    Eigen::Matrix<double, N, 1> z;
    for (std::size_t i = 0; i < N; ++i)
      z(static_cast<Eigen::Index>(i)) =
          srpctl::fw::to_double(fw.estimate()[i]) * (q ? ranges.state(static_cast<Eigen::Index>(i)) : 1.0);
    const Eigen::Vector2d position_error = z.head<2>() - ref.z.head<2>();
    t.max_position_estimate_error = std::max(t.max_position_estimate_error, position_error.cwiseAbs().maxCoeff());
    plant_fw.advance(u_fw);
    plant_ref.advance(u_ref);
    t.final_position_error = plant_fw.x.head(2).norm();
    const Eigen::Vector2d disturbance_error = z.tail<2>() - Eigen::Vector2d(plant_fw.srp_mps2);
    t.final_disturbance_error = disturbance_error.norm();
  }
  return t;
}

}  // namespace srpctl::test
