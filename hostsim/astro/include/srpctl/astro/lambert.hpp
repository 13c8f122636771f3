// Lambert's problem: the conic arcs from r1 to r2 in a time of flight tof about a central mass μ.
//
// Method: D. Izzo, "Revisiting Lambert's problem", Celest. Mech. Dyn. Astron. 121:1–15 (2015).
// Non-dimensional geometry λ² = 1 − c/s (c = |r2 − r1|, s = (|r1| + |r2| + c)/2), time T = √(2μ/s³)·tof,
// and the unknown x (x² = 1 − a_m/a; −1 < x < 1 ellipse, x = 1 parabola, x > 1 hyperbola) with
// y = √(1 − λ²(1 − x²)). T(x) is evaluated by Lancaster's form for |x − 1| ≥ 0.2, Lagrange's equation
// for 0.01 ≤ |x − 1| < 0.2 and Battin's hypergeometric series within |x − 1| < 0.01 (as Izzo 2015).
// For N revolutions T(x) has a minimum T_min(N) at x_min(N) (Halley's method on dT/dx = 0, as Izzo
// proposes): N-revolution solutions exist iff T ≥ T_min(N), two of them,
//   branch "low"  : x < x_min(N)  (left of the minimum-time solution),
//   branch "high" : x > x_min(N)  (right of it).
// Each root is found by Householder's third-order iteration from Izzo's starting guesses (his paper
// and pykep's lambert_problem.cpp), safeguarded: a step that leaves the root's bracket (−1, ∞) for
// N = 0, (−1, x_min) or (x_min, 1) for the two N > 0 branches is replaced by bisection, so the iteration cannot cross
// to the other branch. Exit criterion: |T(x) − T| ≤ 1e-13·T (the arc then reaches r2 at tof·(1 ± 1e-13)), or the
// bracket has collapsed to 4 ulp with |T(x) − T| ≤ 1e-10·T; at most 50 iterations, else LambertError. Every solution is
// then propagated (propagate_kepler) for tof and must land within 1e-6·|r2| of r2, else LambertError: measured landing
// is ~1e-11 relative, ~1e-9 for near-collision swing-bys.
//
// Orientation: with r̂1 × r̂2 = ĥ sinΔθ, a prograde transfer has its angular momentum along +z
// (h·ẑ ≥ 0; in 2D, counter-clockwise); retrograde the opposite. For (r1 × r2)·ẑ = 0 exactly (the transfer
// plane contains the z axis) the short-way arc is taken as prograde. Planar problems are 3D with z = 0.
// Units: any consistent set (m, s, m³/s²; km, s, km³/s²; or canonical μ = 1).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products on Vector3d
#include <stdexcept>
#include <string>
#include <vector>

namespace srpctl::astro {

// Invalid or infeasible Lambert problem, with the reason.
class LambertError : public std::runtime_error {
 public:
  explicit LambertError(const std::string& reason) : std::runtime_error(reason) {}
};

enum class LambertBranch { none, low, high };  // none: single revolution (N = 0)

struct LambertSolution {
  int revs = 0;                                  // complete revolutions N
  LambertBranch branch = LambertBranch::none;    // low/high for N > 0 (see above)
  Eigen::Vector3d v1 = Eigen::Vector3d::Zero();  // velocity at r1 [units of r/t]
  Eigen::Vector3d v2 = Eigen::Vector3d::Zero();  // velocity at r2
  int iterations = 0;                            // Householder iterations used
  double x = 0.0;                                // Izzo's variable of the solution
};

// Smallest angle between r1 and r2 (and between r1 and −r2) that defines a transfer plane [rad].
// Closer to 0° or 180° the plane is undefined and solve_lambert throws.
inline constexpr double kLambertMinPlaneAngle = 1e-6;

// All solutions with 0..max_revs revolutions: [N = 0, then for N = 1..max_revs: low, high].
// Throws LambertError if mu ≤ 0, tof ≤ 0, |r1| or |r2| is 0, any input is not finite, the transfer
// angle is within kLambertMinPlaneAngle of 0° or 180°, max_revs < 0, or max_revs exceeds the largest
// revolution count feasible for this tof (the message gives that count), or an iteration or the
// landing check fails.
std::vector<LambertSolution> solve_lambert(double mu, const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double tof,
                                           int max_revs = 0, bool retrograde = false);

// The largest N for which solve_lambert(…, N, …) has solutions (0 if only the single-revolution one).
// Same preconditions and errors as solve_lambert (apart from the revolution count).
int lambert_max_revolutions(double mu, const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double tof,
                            bool retrograde = false);

const char* to_string(LambertBranch branch);  // "none", "low", "high"

}  // namespace srpctl::astro
