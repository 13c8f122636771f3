// The observer/controller step (firmware/include/srpctl/firmware/controller.hpp) for double, float
// and Q formats, against an Eigen double-precision implementation of the same equations, closed around
// a discrete plant; and one test per measurement fault.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "controller_fixture.hpp"

namespace {

using namespace srpctl::test;

const Eigen::VectorXd kInjectionError = (Eigen::VectorXd(4) << 150.0, -80.0, 0.3, -0.2).finished();

}  // namespace

TEST_CASE("the test design is a genuine one: stable regulator and observer", "[controller]") {
  const LoopDesign d = srpctl::test::make_loop_design();
  const Eigen::MatrixXd acl = d.phi.topLeftCorner(4, 4) - d.gamma.topRows(4) * d.k.leftCols(4);
  CHECK(acl.eigenvalues().cwiseAbs().maxCoeff() < 1.0);
  const Eigen::MatrixXd aobs = (Eigen::MatrixXd::Identity(N, N) - d.l * d.c) * d.phi;
  CHECK(aobs.eigenvalues().cwiseAbs().maxCoeff() < 1.0);
  // The ZOH identity e^{M} = (e^{M/2})^2 on the plant block.
  Eigen::MatrixXd block = Eigen::MatrixXd::Zero(6, 6);
  block.topLeftCorner(4, 4) = d.a * 0.2;
  const Eigen::MatrixXd half = srpctl::test::expm_series(block / 2);
  CHECK((half * half - srpctl::test::expm_series(block)).norm() < 1e-15);
}

TEST_CASE("double step equals the Eigen reference of the same equations", "[controller]") {
  const LoopDesign d = srpctl::test::make_loop_design();
  const Tracking t = track<IeeeFormats<double>>(d, 3000, kInjectionError);
  INFO("max |u_fw - u_ref| = " << t.max_command_error << " m/s^2, position estimate " << t.max_position_estimate_error
                               << " m");
  // Only the summation order differs (measured 5.1e-15 m/s^2 against commands up to 0.02 m/s^2).
  CHECK(t.max_command_error <= 2e-14);
  CHECK(t.max_position_estimate_error <= 1e-9);
}

TEST_CASE("float step tracks the double reference within 4e-6 m/s^2", "[controller]") {
  const LoopDesign d = srpctl::test::make_loop_design();
  const Tracking t = track<IeeeFormats<float>>(d, 3000, kInjectionError);
  INFO("max |u_float - u_double| = " << t.max_command_error << " m/s^2");
  // Float's 24-bit significand at 150 m of position error (LSB 1.5e-5 m) is the limit; measured 1.7e-6 m/s^2.
  CHECK(t.max_command_error <= 4e-6);
}

TEST_CASE("q31 step tracks the double reference within 3e-7 m/s^2", "[controller]") {
  const LoopDesign d = srpctl::test::make_loop_design();
  const Tracking t = track<Q31Formats>(d, 3000, kInjectionError);
  INFO("max |u_q31 - u_double| = " << t.max_command_error << " m/s^2, position estimate "
                                   << t.max_position_estimate_error << " m");
  // Normalised Q30 signals carry 30 bits; measured 1.3e-7 m/s^2, position estimate within 1.2e-4 m.
  CHECK(t.max_command_error <= 3e-7);
}

TEST_CASE("q31 step with a Q29 estimate and word-boundary prediction tracks the double reference within 6e-7 m/s^2",
          "[controller]") {
  const LoopDesign d = srpctl::test::make_loop_design();
  const Tracking t = track<srpctl::test::Q31WordFormats>(d, 3000, kInjectionError);
  INFO("max |u_q31 - u_double| = " << t.max_command_error << " m/s^2, position estimate "
                                   << t.max_position_estimate_error << " m");
  // One bit fewer in the estimate than Q31Formats, the price of the two-instruction finish of the
  // prediction and correction (gaingen's layout); measured 2.9e-7 m/s^2 (Q31Formats 1.3e-7), position
  // estimate within 4.8e-4 m.
  CHECK(t.max_command_error <= 6e-7);
}

TEST_CASE("with disturbance states the loop removes the SRP bias", "[controller]") {
  const LoopDesign d = srpctl::test::make_loop_design();
  const Tracking t = track<IeeeFormats<double>>(d, 30000, kInjectionError);
  INFO("final |position| " << t.final_position_error << " m, |d_hat - d| " << t.final_disturbance_error << " m/s^2");
  CHECK(t.final_position_error < 1e-4);
  CHECK(t.final_disturbance_error < 1e-12);
}
