// Differential correction of the guidance arc (differential_correction.hpp) on the leo-cubesat transfer
// (missions/leo-cubesat.toml: r1 = (6878137, 0, 0) m, 500 km, to (−2813918, 3899126, 4919472) m in 1800 s): with no
// force it is Lambert's solution (Izzo's, lambert.hpp) again; under J2 and under the 20 × 20 field, drag, Sun, Moon
// and SRP the corrected velocity's landing is checked by two independent propagations, a Cowell integration of the
// full state (integrate_dopri5, not the Encke deviation) and the Encke propagation at tighter tolerances; the sampled
// arc against separate propagations; the failures.
#include "srpctl/astro/differential_correction.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "force_model_util.hpp"
#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/lambert.hpp"
#include "test_util.hpp"

namespace srpctl::astro::differential_correction_test {

using Catch::Matchers::Contains;

// missions/leo-cubesat.toml's transfer and its μ (test::kMu, EGM96) for the Lambert guess; the force model's central
// GM is GGM03S's 3.986004415e14 with a gravity field (and by default without one).
const Eigen::Vector3d kR1(6878137.0, 0.0, 0.0);
const Eigen::Vector3d kR2(-2813918.0, 3899126.0, 4919472.0);
constexpr double kTof = 1800.0;

// The leo-cubesat spacecraft: 4 kg, 0.09 m², C_r = 1.3 (its [srp]); C_D = 2.2 on the same area.
ForceModel model_of(const std::string& list) {
  ForceModelConfig c;
  c.forces = parse_force_list(list);
  c.gravity_file = test::gravity_file();
  c.drag = DragBody{2.2, 0.09, 4.0};
  c.srp = CannonballSrp{1.3, 0.09, 4.0};
  return ForceModel(test::force_model_epoch0(), c);
}

Eigen::Vector3d lambert_v1(double mu) { return solve_lambert(mu, kR1, kR2, kTof)[0].v1; }

// An independent propagation: Cowell's formulation, the full state r̈ = −μr/r³ + a_p integrated by Dormand–Prince at
// rtol 1e-14 (atol 1e-14 m, 1e-17 m/s; steps ≤ 10 s), not the Encke deviation of propagate_force_model.
CartesianState cowell(const ForceModel& m, const CartesianState& x0, double t0, double t1) {
  const double mu = m.central_gm_m3_s2();
  const OdeRhs f = [&](double t, const Vector6d& y) {
    const CartesianState x{y.head<3>(), y.tail<3>()};
    Vector6d dy;
    dy << x.v_N, -mu * x.r_N / std::pow(x.r_N.norm(), 3) + m.acceleration_N(t, x);
    return dy;
  };
  Dopri5Options o;
  o.rtol = 1e-14;
  o.atol << Eigen::Vector3d::Constant(1e-14), Eigen::Vector3d::Constant(1e-17);
  o.max_step = 10.0;
  Vector6d y0;
  y0 << x0.r_N, x0.v_N;
  const Vector6d y = integrate_dopri5(f, t0, y0, t1, o);
  return CartesianState{y.head<3>(), y.tail<3>()};
}

// The corrections of the perturbed cases, once (each is 22 propagations).
const DifferentialCorrectionResult& corrected(const std::string& list) {
  static const DifferentialCorrectionResult j2 =
      correct_transfer_velocity(model_of("j2"), kR1, lambert_v1(test::kMu), kR2, 0.0, kTof);
  static const DifferentialCorrectionResult all =
      correct_transfer_velocity(model_of("field,drag,sun,moon,srp"), kR1, lambert_v1(test::kMu), kR2, 0.0, kTof);
  return list == "j2" ? j2 : all;
}

TEST_CASE("differential correction: with no force the solution is Lambert's velocity", "[differential_correction]") {
  const ForceModel m = model_of("");
  const Eigen::Vector3d v_lambert = lambert_v1(m.central_gm_m3_s2());
  // Lambert's own arc lands within the tolerance (measured 2.2e-9 m): no correction.
  const DifferentialCorrectionResult at_once = correct_transfer_velocity(m, kR1, v_lambert, kR2, 0.0, kTof);
  CHECK(at_once.iterations == 0);
  CHECK(at_once.propagations == 1);
  CHECK(at_once.v1_N == v_lambert);
  CHECK(at_once.miss_m <= 1e-6);
  CHECK(at_once.miss_m == at_once.open_loop_miss_m);
  // From a guess 0.62 m/s off (a 1.29 km miss) it returns to Lambert's velocity (measured: 2 iterations, 15
  // propagations, 8.4e-13 m/s from Izzo's solution, miss 1.3e-9 m: the rounding of r, whose ulp is 9.3e-10 m).
  const Eigen::Vector3d off(0.5, -0.3, 0.2);
  const DifferentialCorrectionResult back = correct_transfer_velocity(m, kR1, v_lambert + off, kR2, 0.0, kTof);
  CHECK(back.open_loop_miss_m > 100.0);
  CHECK(back.iterations >= 1);
  CHECK(back.iterations <= 3);
  CHECK(back.miss_m <= 1e-6);
  CHECK((back.v1_N - v_lambert).norm() <= 1e-9);
}

TEST_CASE("differential correction: the leo-cubesat arc under j2 and under every force lands on the target",
          "[differential_correction]") {
  for (const std::string list : {"j2", "field,drag,sun,moon,srp"}) {
    INFO(list);
    const ForceModel m = model_of(list);
    const DifferentialCorrectionResult& r = corrected(list);
    // The Kepler arc flown under J2 misses by kilometres (measured 16.01 km with j2, 16.04 km with every force).
    CHECK(r.open_loop_miss_m > 1e3);
    CHECK(r.open_loop_miss_m < 1e5);
    // Measured: 3 iterations, 22 propagations, miss 1.3e-9 m (j2) and 1.1e-9 m (every force), a 10.46 m/s correction.
    CHECK(r.iterations <= 4);
    CHECK(r.miss_m <= 1e-6);
    CHECK((r.arrival_N.r_N - kR2).norm() == r.miss_m);
    // Independent propagations of the returned v1: Cowell (measured 9.1e-8 m, 1.5e-7 m) and Encke at rtol 1e-13,
    // atol 1e-11 m, 1e-14 m/s, steps ≤ 0.2 % of the period (measured 1.4e-9 m, 2.1e-8 m).
    const CartesianState x0{kR1, r.v1_N};
    CHECK((cowell(m, x0, 0.0, kTof).r_N - kR2).norm() <= 1e-6);
    PropagationOptions tight;
    tight.integrator = encke_options(1e-13, 1e-11, 1e-14);
    tight.max_step_fraction_of_period = 0.002;
    CHECK((propagate_force_model(m, x0, 0.0, kTof, tight).r_N - kR2).norm() <= 1e-6);
  }
}

TEST_CASE("reference arc: the 1 s samples end at the target and agree with separate propagations",
          "[differential_correction]") {
  const ForceModel m = model_of("field,drag,sun,moon,srp");
  const CartesianState x0{kR1, corrected("all").v1_N};
  PropagationStats stats;
  const std::vector<CartesianState> arc = sample_reference_arc(m, x0, 0.0, 1.0, 1800, {}, &stats);
  REQUIRE(arc.size() == 1801);
  CHECK(arc.front().r_N == x0.r_N);
  CHECK(arc.front().v_N == x0.v_N);
  // 1800 calls of one step each (measured 12654 evaluations): the end within 8.1e-8 m of r2, the samples within
  // 8.1e-8 m and 4.1e-10 m/s of propagations from t0 straight to t_k (each call restarts the Encke reference:
  // rounding).
  CHECK(stats.steps >= 1800);
  CHECK((arc.back().r_N - kR2).norm() <= 1e-6);
  for (int k = 200; k <= 1800; k += 400) {
    INFO("k = " << k);
    const CartesianState straight = propagate_force_model(m, x0, 0.0, k);
    CHECK((arc[static_cast<std::size_t>(k)].r_N - straight.r_N).norm() <= 1e-6);
    CHECK((arc[static_cast<std::size_t>(k)].v_N - straight.v_N).norm() <= 1e-8);
  }
  // t0 ≠ 0 and no samples.
  CHECK(sample_reference_arc(m, x0, 100.0, 1.0, 0).size() == 1);
  CHECK_THROWS_WITH(sample_reference_arc(m, x0, 0.0, 0.0, 10), Contains("the sample time must be positive"));
  CHECK_THROWS_WITH(sample_reference_arc(m, x0, 0.0, 1.0, -1), Contains("the number of samples must be at least 0"));
}

TEST_CASE("differential correction: no convergence, a re-entry and bad input throw with a message",
          "[differential_correction]") {
  const ForceModel m = model_of("j2");
  const Eigen::Vector3d guess = lambert_v1(test::kMu);
  // One correction leaves metres to go (the quadratic term of a 10 m/s step; measured 16.2 m).
  DifferentialCorrectionOptions one;
  one.max_iterations = 1;
  try {
    correct_transfer_velocity(m, kR1, guess, kR2, 0.0, kTof, one);
    FAIL("expected DifferentialCorrectionError");
  } catch (const DifferentialCorrectionError& e) {
    CHECK_THAT(e.what(), Contains("differential correction: not converged after 1 iteration: miss"));
    CHECK(e.iterations() == 1);
    CHECK(std::isfinite(e.miss_m()));
    CHECK(e.miss_m() > 1e-6);
    CHECK(e.miss_m() < 1e3);
  }
  // A tolerance below the propagation's rounding: either the halvings never decrease the miss or the iterations run
  // out; the miss reached is reported, never a NaN (measured: no decrease in the 4th iteration, miss 1.3e-9 m).
  DifferentialCorrectionOptions below_rounding;
  below_rounding.miss_tolerance_m = 1e-15;
  below_rounding.max_iterations = 5;
  below_rounding.max_halvings = 3;
  try {
    correct_transfer_velocity(m, kR1, guess, kR2, 0.0, kTof, below_rounding);
    FAIL("expected DifferentialCorrectionError");
  } catch (const DifferentialCorrectionError& e) {
    CHECK_THAT(e.what(), Contains("differential correction: ") && Contains("tolerance 1e-15 m"));
    CHECK(e.miss_m() <= 1e-6);
  }
  // A target 3000 km from the centre: the Lambert arc (and every trial) dives below the surface.
  const Eigen::Vector3d inside(0.0, 3000e3, 0.0);
  CHECK_THROWS_AS(
      correct_transfer_velocity(m, kR1, solve_lambert(test::kMu, kR1, inside, kTof)[0].v1, inside, 0.0, kTof),
      ReentryError);
  CHECK_THROWS_WITH(correct_transfer_velocity(m, kR1, guess, kR2, 0.0, 0.0),
                    Contains("the time of flight must be positive"));
  CHECK_THROWS_WITH(correct_transfer_velocity(m, kR1, guess, Eigen::Vector3d(NAN, 0.0, 0.0), 0.0, kTof),
                    Contains("r1, v1 and r2 must be finite"));
  CHECK_THROWS_WITH(correct_transfer_velocity(m, kR1, Eigen::Vector3d::Zero(), kR2, 0.0, kTof),
                    Contains("the first guess of v1 must not be zero"));
  DifferentialCorrectionOptions bad;
  bad.max_iterations = 0;
  CHECK_THROWS_WITH(correct_transfer_velocity(m, kR1, guess, kR2, 0.0, kTof, bad),
                    Contains("max_iterations must be at least 1"));
}

}  // namespace srpctl::astro::differential_correction_test
