// Lambert's problem onboard: the velocities v1 at r1 and v2 at r2 of the two-body arc from r1 to r2 in a
// time of flight tof about a central mass μ, for retargeting in flight. The universal-variable formulation
// (Bate, Mueller & White, "Fundamentals of Astrodynamics", ch. 5.3; Vallado, "Fundamentals of Astrodynamics
// and Applications", 4th ed., Algorithm 58 LAMBERTU; Curtis, "Orbital Mechanics for Engineering Students",
// Algorithm 5.2), which needs only square roots and the Stumpff functions C(z), S(z): it reuses
// reference_arc.hpp's stumpff and detail::sqrt_positive (no library function at all, the same bits on every
// target: target.lambert_digest), no heap, no exceptions, a fixed iteration bound, a status for every input.
//
// Equations (Curtis 5.35-5.46; r1 = |r1|, r2 = |r2|, Δθ the transfer angle, z = ΔE² for an ellipse, with
// ΔE the change of eccentric anomaly; z < 0 a hyperbola, z = 0 the parabola):
//   A = ±√(r1 r2 (1 + cos Δθ)),     + for Δθ < 180° (the short way), − for the long way,
//       1 + cos Δθ = |r̂1 + r̂2|² / 2 (no cancellation near 180°, unlike 1 + r1·r2 / (r1 r2)),
//   y(z) = r1 + r2 + A (z S(z) − 1) / √C(z) = r1 + r2 − √2 A cos(√z/2) sgn(sin(√z/2))   (cosh for z < 0),
//   F(z) = (y/C)^{3/2} S + A √y − √μ tof = 0,   (√μ t(z) = (y/C)^{3/2} S + A √y)
//   F'(z) = (y/C)^{3/2} (S' − 3 S C' / (2C)) + (A/8) (3 S √y / C + A √(C/y)),      (y' = A √C / 4)
//     C' = (1 − z S − 2C) / (2z), S' = (C − 3S) / (2z); for |z| < 0.01 their series (no cancellation),
//   f = 1 − y / r1,  g = A √(y/μ),  ġ = 1 − y / r2,   v1 = (r2 − f r1) / g,   v2 = (ġ r2 − r1) / g.
// C, S and y are formed from the half angle (stumpff(z/4): C(z) = (1 − w S(w))²/2 with w = z/4, and the
// second form of y), so that they keep their relative accuracy near C's zeros z = (2πN)², where the
// multi-revolution roots of eccentric arcs lie (see lambert_point).
// Direction (as hostsim's astro::solve_lambert, hostsim/astro/include/srpctl/astro/lambert.hpp): a prograde
// transfer has its angular momentum along +z, so it takes the short way when (r1 × r2)·ẑ ≥ 0 (the short way
// also when it is exactly 0) and the long way otherwise; a retrograde transfer the other one.
//
// Roots. N = 0 (single revolution): t(z) increases from 0 (at y = 0, or as z → −∞) to ∞ at z = (2π)², so
// there is exactly one root for every tof > 0, in [kLambertLowestZ, (2π)²) unless tof is shorter than
// t(kLambertLowestZ): y(0) ≥ r1 + r2 − 2√(r1 r2) ≥ 0, y < 0 only below the root (there t is not defined, and
// the point counts as t < tof). N ≥ 1 complete revolutions: z in ((2πN)², (2π(N + 1))²), where
// y ≥ r1 + r2 − 2√(r1 r2) > 0 and t → ∞ at both ends, with one minimum t_min(N) between: first that minimum is
// found (F'(z) = 0 by the secant, bracketed), then if tof < t_min(N) the status is kNoSolution, else there is
// one root on each side:
//   branch kLow : z > z_min (where Izzo's x < x_min maps to: hostsim's branch "low"),
//   branch kHigh: z < z_min (hostsim's "high"); tests/host/firmware_lambert_test.cpp checks both.
// Each root by Newton's method on F safeguarded by bisection inside its bracket (Numerical Recipes' rtsafe,
// as reference_arc.hpp's Kepler solver, and LambertBracket): a step that leaves the bracket, does not halve
// the step before last, or follows a fast step that did not halve |F| (near y = 0, where F' grows without
// bound, Newton's steps shrink to nothing far from the root) is replaced by bisection, so the iteration cannot
// diverge or cross to the other branch. A root is accepted when F is zero to its own rounding (|F| ≤ 4ε of
// the sum of its terms' magnitudes, where they do not cancel by more than kLambertMaxCancellation: at large
// −z on the long way they cancel by far, F is noise and such a point only moves the bracket), or Newton's
// step is below 16ε max(|z|, 1) with |F| ≤ 1e-10 of its terms, or the bracket, both of its ends evaluated,
// has collapsed to 8ε max(|z|, 1). The minimum when its bracket has collapsed to 2e-10 z (a secant step
// shorter than 1e-10 z is lengthened to that, so that the bracket closes from both sides): it only separates
// the branches; t(z) − t_min is then ~1e-20 t, and a tof that close above t_min may be called kNoSolution.
//
// Worst-case time: at most max_iterations evaluations of F (each: one stumpff, see reference_arc.hpp, one
// sqrt_positive, seven divisions and some 40 multiplications and additions), all searches of one solve sharing
// the budget; kLambertMaxIterations (120) is what the tests, the digest and the bench use. Pure bisection
// would close the brackets in 66 (N = 0: [−1e5, (2π)²] to 8ε), 34 + 51 (N = 1) and 33 + 50 (N = 2)
// evaluations; the safeguarded steps need far fewer (measured below). The instructions of one solve on
// Cortex-M4F and M7 are counted by make bench (bench/firmware/count-lambert-instructions.sh) into
// docs/results.md and the README.
//
// Preconditions are checked, never assumed; a problem that cannot be solved is a status with zero
// velocities (never a NaN): kInvalidProblem for μ ≤ 0, any input not finite, |r1| or |r2| = 0 (or |r|²
// not representable), tof ≤ 0, revs outside [0, kLambertMaxRevolutions], a branch other than kNone for
// revs = 0 or kNone for revs ≥ 1; kDegenerateTransfer for |r̂1 × r̂2| < kLambertMinSinAngle (the transfer
// angle within 1e-6 rad of 0° or 180°: the plane, as in hostsim, is undefined); kNoSolution for tof below
// t_min(N); kNotConverged for the budget spent (a root below kLambertLowestZ, a hyperbola whose hyperbolic
// anomaly changes by more than 316, is never bracketed and ends so too), or a result the double cannot hold;
// kIllConditioned where y at the root is below 1/kLambertMaxYCancellation of its terms r1 + r2 and
// √2 A cos(√z/2): y, and with it v, would carry more than ~1e-12 of rounding (short-way transfers at about a
// hundred times the escape speed and beyond: 1e9 m in 1000 s is, 1e8 m in 1000 s is not).
//
// Accuracy against hostsim's astro::solve_lambert (Izzo's method, an independent formulation): |Δv| / |v| of
// v1 and v2; landing: (r1, v1) flown for tof by arc_state reaches r2 within that fraction of |r2|, and its
// velocity there is v2 to the first bound (tests/host/firmware_lambert_test.cpp enforces each bound;
// measured in brackets):
//   the shipped missions' arcs (leo-cubesat, paper, srp-drift-24h, leo-orbit-raise, read from missions/):
//     v within 5e-14 [4.3e-15], landing 5e-14 [4.7e-15], at most 8 evaluations [7];
//   multi-revolution N = 1, 2, both branches, prograde and retrograde (7000 km to 9000 km, 100°, tof 20000..
//     50000 s; 30 solutions): v within 5e-12 [5.3e-13], landing 5e-12 [7.0e-13], at most 24 evaluations [19];
//   random problems (seeded; |r| 6.6e6..4.2e7 m, any directions with |r̂1 × r̂2| ≥ 1e-3, tof 0.05..3
//     periods of the circle of |r1|, 30% retrograde; N = 0 and every feasible N ≤ 2 on both branches: 5590
//     solutions): v within 1e-10 [2.0e-11], landing 1e-10 [2.0e-11], at most 60 evaluations [48]; N one above
//     hostsim's largest feasible count is kNoSolution on all 2000;
//   1e-5 rad from 180°: v within 2e-10 [2.2e-11], landing 2e-10 [3.8e-11];
//   wide random problems (20000; |r| 1e3..1e12 m, tof 1e-3..1e9 s, N 0..4): never a NaN, a status or a
//     solution [7648 kOk, 6332 kNoSolution, 3662 kNotConverged, 2358 kIllConditioned]; where hostsim verifies
//     a solution too [5342], v1 within 1e-6 [1.5e-7; the largest differences all on arcs from about 1 km of
//     the centre out to 1e11 m and more, and where arc_state can fly them the firmware's lands on r2 within
//     2e-12 of |r2|, hostsim's within 4e-8]. Arcs that pass close to the centre are sensitive in themselves.
#pragma once

#include <cstdint>
#include <limits>

#include "srpctl/firmware/linalg.hpp"
#include "srpctl/firmware/reference_arc.hpp"

namespace srpctl::fw {

/// Why a Lambert solution was or was not given (solve_lambert).
enum class LambertStatus : std::uint8_t {
  kOk = 0,
  kInvalidProblem = 1,      // μ ≤ 0, an input not finite, |r| = 0, tof ≤ 0, bad revs or branch
  kDegenerateTransfer = 2,  // the transfer angle within kLambertMinSinAngle of 0° or 180°
  kNoSolution = 3,          // tof below the N-revolution minimum time
  kNotConverged = 4,        // the iteration bound reached, or a result not finite
  kIllConditioned = 5,      // y cancels to below kLambertMaxYCancellation of its terms: v would be noise
};

/// Which of the two N-revolution solutions (N ≥ 1), named as hostsim's astro::LambertBranch: kLow has the
/// larger z (longer change of anomaly), kHigh the smaller. kNone for N = 0.
enum class LambertBranch : std::uint8_t { kNone = 0, kLow = 1, kHigh = 2 };

/// The problem: from r1_N to r2_N [m] in tof_s [s] about mu [m^3/s^2], revs complete revolutions.
struct LambertProblem {
  double mu{};  // [m^3/s^2]
  Vec<double, 3> r1_N{};
  Vec<double, 3> r2_N{};
  double tof_s{};
  int revs = 0;
  LambertBranch branch = LambertBranch::kNone;
  bool retrograde = false;
};

/// The solution: the status, the evaluations of F taken, the velocities (zero unless kOk).
struct LambertSolution {
  LambertStatus status = LambertStatus::kInvalidProblem;
  int iterations = 0;
  Vec<double, 3> v1_N{};  // at r1 [m/s]
  Vec<double, 3> v2_N{};  // at r2 [m/s]
};

/// The evaluation budget the tests, the digest and the bench use (see "Worst-case time" above).
inline constexpr int kLambertMaxIterations = 120;

/// The most complete revolutions accepted (z up to (2π·101)² ≈ 4e5, well inside stumpff's range; the tests
/// and the accuracy above go to N = 2).
inline constexpr int kLambertMaxRevolutions = 100;

/// |r̂1 × r̂2| below this is a degenerate transfer (hostsim: sin(kLambertMinPlaneAngle), 1e-6 rad).
inline constexpr double kLambertMinSinAngle = 1e-6;

/// y's terms (r1 + r2 and √2 A cos(√z/2)) at most this much larger than y at the root, else kIllConditioned:
/// y's relative error, and so v's, is a few ε times that ratio (1e-12 at the limit).
inline constexpr double kLambertMaxYCancellation = 1e4;

/// The lower end of the N = 0 bracket: z = −1e5, a change of hyperbolic anomaly of 316 (cosh 158 ≈ 1e68 in
/// the terms of F: far from overflow, and far beyond any transfer flown).
inline constexpr double kLambertLowestZ = -1e5;

namespace detail {

inline constexpr double kLambertPi = 3.14159265358979323846;
inline constexpr double kLambertSqrt2 = 1.41421356237309504880;
inline constexpr double kLambertInvSqrt2 = 0.70710678118654752440;
inline constexpr double kLambertLooseTol = 1e-10;  // |F| / its scale at which a Newton step of 16ε ends
inline constexpr double kLambertTol = 4.0 * std::numeric_limits<double>::epsilon();
inline constexpr double kLambertMinimumTol = 1e-10;     // relative z of the N-revolution minimum
inline constexpr double kLambertMaxCancellation = 1e3;  // F's terms at most this much larger than |F| + √μ tof

struct LambertGeometry {
  double r1 = 0;   // |r1| [m]
  double r2 = 0;   // |r2| [m]
  double a = 0;    // A [m]
  double tau = 0;  // √μ tof [m^{3/2}]
};

// F and F' at one z, or finite = false where they are not defined (C ≤ 0 at the ends of an interval,
// y ≤ 0, an overflow): the caller knows on which side of the root or the minimum such a point lies.
struct LambertPoint {
  bool finite = false;
  double z = 0;
  double y = 0;
  double sqrt_y = 0;
  double f = 0;        // F(z) [m^{3/2}]
  double f_scale = 0;  // the sum of its terms' magnitudes (its rounding is a few ε of it)
  double y_scale = 0;  // the same of y's: y's relative rounding is a few ε of y_scale / y
  double df = 0;       // F'(z)
};

inline LambertPoint lambert_point(const LambertGeometry& g, double z) {
  LambertPoint p{};
  p.z = z;
  // The half angle, w = z/4 (x = √z): cos(x/2) = 1 − w C(w), sin(x/2)/(x/2) = 1 − w S(w) (cosh, sinh for z < 0),
  // and from them C(z) = (1 − w S(w))² / 2, √C(z) = |1 − w S(w)| / √2, S(z) = (S + C − w S C)(w) / 4 and
  //   (z S(z) − 1) / √C(z) = −√2 cos(x/2) sgn(sin(x/2)):
  // near C's zeros (z = (2πN)², where t → ∞ and the N-revolution roots may lie close) C and y so keep
  // their relative accuracy, where C(z) from stumpff(z) carries an absolute error and (zS − 1)/√C loses
  // 2e-13 of r1 + r2 to y (measured: the landing 1e-9 instead of 1e-12 on near-parabolic multi-revolution arcs).
  const double w = 0.25 * z;
  const Stumpff<double> h = stumpff(w);
  const double cos_half = 1.0 - w * h.c;
  const double sin_half = 1.0 - w * h.s;  // sin(x/2) / (x/2)
  const double c = 0.5 * sin_half * sin_half;
  const double s = 0.25 * (h.s + h.c - w * h.s * h.c);
  if (!(c > 0.0) || !is_finite_ieee(c) || !is_finite_ieee(s) || !is_finite_ieee(cos_half)) return p;
  const double sqrt_c = abs_ieee(sin_half) * kLambertInvSqrt2;
  const double y = g.r1 + g.r2 - kLambertSqrt2 * g.a * (sin_half < 0.0 ? -cos_half : cos_half);
  if (!(y > 0.0) || !is_finite_ieee(y)) return p;
  p.y_scale = g.r1 + g.r2 + abs_ieee(kLambertSqrt2 * g.a * cos_half);
  const double sqrt_y = sqrt_positive(y);
  const double u32 = y * sqrt_y / (c * sqrt_c);  // (y/C)^{3/2}
  const double term_s = u32 * s;
  const double term_a = g.a * sqrt_y;
  double dc = 0;
  double ds = 0;
  if (abs_ieee(z) < 0.01) {  // the series of C' and S' (their closed forms cancel near 0)
    dc = -1.0 / 24.0 + z * (2.0 / 720.0 - z * (3.0 / 40320.0));
    ds = -1.0 / 120.0 + z * (2.0 / 5040.0 - z * (3.0 / 362880.0));
  } else {
    dc = (1.0 - z * s - 2.0 * c) / (2.0 * z);
    ds = (c - 3.0 * s) / (2.0 * z);
  }
  const double d1 = u32 * (ds - 1.5 * s * dc / c);
  const double d2 = 0.125 * g.a * (3.0 * s * sqrt_y / c + g.a * sqrt_c / sqrt_y);
  p.f = term_s + term_a - g.tau;
  p.f_scale = term_s + abs_ieee(term_a) + g.tau;
  p.df = d1 + d2;
  p.finite = is_finite_ieee(p.f) && is_finite_ieee(p.df) && is_finite_ieee(p.f_scale);
  p.y = y;
  p.sqrt_y = sqrt_y;
  return p;
}

// The bracket of a search and the safeguard of its steps (rtsafe, with two additions): `lo` and `hi` are the
// bounds, *_seen whether each was evaluated (only then has the bracket collapsed onto a root rather than onto
// one of its bounds). A fast step (Newton's or the secant's) is taken if it lies inside, at most halves the
// step before last, and the step before it reduced |value| at least by half (else F' is far from its local
// value, as near y = 0 where it grows without bound and Newton's steps shrink to nothing far from the root);
// a fast step shorter than `delta` is lengthened to `delta` (so that a root approached from one side is
// bracketed from the other, and the bracket collapses); otherwise bisection.
struct LambertBracket {
  double lo = 0;
  double hi = 0;
  bool lo_seen = false;
  bool hi_seen = false;
  double step = 0;
  double step_old = 0;
  bool last_fast = false;
  double last_abs = 0;  // |value| at the point the last fast step started from

  // After an evaluation at z (value `abs_value` = |F| or |F'|, if `finite`), the next point.
  double next(double z, bool finite, double abs_value, double candidate, double delta) {
    const bool progress = !last_fast || (finite && abs_value <= 0.5 * last_abs);
    double to = candidate;
    bool fast = finite && progress && to > lo && to < hi && abs_ieee(to - z) <= 0.5 * abs_ieee(step_old);
    if (fast && abs_ieee(to - z) < delta) {
      to = to > z ? z + delta : z - delta;
      fast = to > lo && to < hi;
    }
    if (!fast) to = 0.5 * (lo + hi);
    last_fast = fast;
    last_abs = abs_value;
    step_old = step;
    step = to - z;
    return to;
  }
  // Both ends evaluated and within delta: `p`, the latest finite point, is the answer if it lies between.
  bool collapsed(double delta, const LambertPoint& p) const {
    return lo_seen && hi_seen && hi - lo <= delta && p.finite && p.z >= lo && p.z <= hi;
  }
};

inline LambertBracket make_bracket(double lo, double hi) {
  LambertBracket b{};
  b.lo = lo;
  b.hi = hi;
  b.step = hi - lo;
  b.step_old = hi - lo;
  return b;
}

// The root of F in b, from z, where t increases with z if `increasing` (else decreases). Returns the
// accepted point (finite) or a point with finite = false (the budget spent).
inline LambertPoint lambert_root(const LambertGeometry& g, LambertBracket b, double z, bool increasing,
                                 int max_iterations, int& iterations) {
  LambertPoint last{};
  while (iterations < max_iterations) {
    ++iterations;
    const LambertPoint p = lambert_point(g, z);
    // F is known if its terms do not cancel by more than kLambertMaxCancellation: they do, by far, for a
    // long-way hyperbola at large −z (where t → 0 but the terms grow like cosh √−z), and there F's rounding
    // is larger than √μ tof itself.
    const bool known = p.finite && p.f_scale <= kLambertMaxCancellation * (abs_ieee(p.f) + g.tau);
    // Not known: for N = 0, y ≤ 0, an overflow or that cancellation below z = 0 (t < tof), C → 0 towards
    // (2π)² (t > tof); for N ≥ 1, C → 0 at either end, where t → ∞. Such a point moves the bracket but does
    // not count as seen: the bracket does not collapse onto it.
    bool t_above = z > 0.0;
    double candidate = z;
    if (known) {
      if (abs_ieee(p.f) <= kLambertTol * p.f_scale) return p;
      t_above = p.f > 0.0;
      if (p.df != 0.0) candidate = z - p.f / p.df;
      // At F's rounding (a few ε of its terms where C is small): Newton's step is as small as the noise.
      const double noise_step = 4.0 * kLambertTol * (abs_ieee(z) > 1.0 ? abs_ieee(z) : 1.0);
      if (abs_ieee(candidate - z) <= noise_step && abs_ieee(p.f) <= kLambertLooseTol * p.f_scale) return p;
      last = p;
    }
    if (t_above == increasing) {
      b.hi = z;
      b.hi_seen = b.hi_seen || known;
    } else {
      b.lo = z;
      b.lo_seen = b.lo_seen || known;
    }
    const double delta = kLambertTol * (abs_ieee(z) > 1.0 ? abs_ieee(z) : 1.0);
    if (b.collapsed(2.0 * delta, last)) return last;
    z = b.next(z, known && p.df != 0.0, abs_ieee(p.f), candidate, delta);
  }
  return LambertPoint{};
}

// The minimum of t(z) on the N-revolution interval (lo, hi): F'(z) = 0 by the secant safeguarded by
// bisection. Returns the point (finite) or a point with finite = false (the budget spent).
inline LambertPoint lambert_minimum(const LambertGeometry& g, double lo, double hi, int max_iterations,
                                    int& iterations) {
  LambertBracket b = make_bracket(lo, hi);
  const double middle = 0.5 * (lo + hi);
  double z = middle;
  LambertPoint last{};
  LambertPoint prev{};
  while (iterations < max_iterations) {
    ++iterations;
    const LambertPoint p = lambert_point(g, z);
    bool rising = z > middle;  // not finite: C → 0 at an end, where t falls (lo) or rises (hi) from ∞
    double candidate = z;
    if (p.finite) {
      rising = p.df > 0.0;
      if (prev.finite && p.df != prev.df) candidate = z - p.df * (z - prev.z) / (p.df - prev.df);
      last = p;
    }
    const bool secant = p.finite && prev.finite && p.df != prev.df;
    prev = p;
    if (rising) {
      b.hi = z;
      b.hi_seen = b.hi_seen || p.finite;
    } else {
      b.lo = z;
      b.lo_seen = b.lo_seen || p.finite;
    }
    const double delta = kLambertMinimumTol * z;
    if (b.collapsed(2.0 * delta, last)) return last;
    z = b.next(z, secant, abs_ieee(p.df), candidate, delta);
  }
  return LambertPoint{};
}

}  // namespace detail

/// The Lambert arc of the problem (equations above). max_iterations ≥ 1 bounds the evaluations of F of
/// the whole solve (kLambertMaxIterations unless a test forces a failure).
[[nodiscard]] inline LambertSolution solve_lambert(const LambertProblem& pb,
                                                   int max_iterations = kLambertMaxIterations) {
  using detail::abs_ieee;
  using detail::dot3;
  using detail::is_finite_ieee;
  using detail::sqrt_positive;
  LambertSolution out{};
  bool finite = is_finite_ieee(pb.mu) && is_finite_ieee(pb.tof_s);
  for (std::size_t i = 0; i < 3; ++i) finite = finite && is_finite_ieee(pb.r1_N[i]) && is_finite_ieee(pb.r2_N[i]);
  if (!finite || !(pb.mu > 0.0) || !(pb.tof_s > 0.0)) return out;  // kInvalidProblem
  if (pb.revs < 0 || pb.revs > kLambertMaxRevolutions) return out;
  if ((pb.revs == 0) != (pb.branch == LambertBranch::kNone)) return out;
  const double r1_sq = dot3(pb.r1_N, pb.r1_N);
  const double r2_sq = dot3(pb.r2_N, pb.r2_N);
  if (!(r1_sq > 0.0) || !(r2_sq > 0.0) || !is_finite_ieee(r1_sq) || !is_finite_ieee(r2_sq)) return out;

  detail::LambertGeometry g{};
  g.r1 = sqrt_positive(r1_sq);
  g.r2 = sqrt_positive(r2_sq);
  Vec<double, 3> u1{};
  Vec<double, 3> u2{};
  Vec<double, 3> sum{};
  for (std::size_t i = 0; i < 3; ++i) {
    u1[i] = pb.r1_N[i] / g.r1;
    u2[i] = pb.r2_N[i] / g.r2;
    sum[i] = u1[i] + u2[i];
  }
  const Vec<double, 3> h{u1[1] * u2[2] - u1[2] * u2[1], u1[2] * u2[0] - u1[0] * u2[2], u1[0] * u2[1] - u1[1] * u2[0]};
  if (!(dot3(h, h) >= kLambertMinSinAngle * kLambertMinSinAngle)) {
    out.status = LambertStatus::kDegenerateTransfer;
    return out;
  }
  const bool short_way = (h[2] >= 0.0) != pb.retrograde;
  const double a_abs = sqrt_positive(0.5 * g.r1 * g.r2 * dot3(sum, sum));  // √(r1 r2 (1 + cos Δθ))
  g.a = short_way ? a_abs : -a_abs;
  const double sqrt_mu = sqrt_positive(pb.mu);
  g.tau = sqrt_mu * pb.tof_s;
  out.status = LambertStatus::kNotConverged;
  if (!is_finite_ieee(g.tau) || !is_finite_ieee(g.r1 * g.r2) || max_iterations < 1) return out;

  int iterations = 0;
  detail::LambertPoint root{};
  if (pb.revs == 0) {
    const double hi = 4.0 * detail::kLambertPi * detail::kLambertPi;
    root = detail::lambert_root(g, detail::make_bracket(kLambertLowestZ, hi), 0.0, true, max_iterations, iterations);
  } else {
    const double n = static_cast<double>(pb.revs);
    const double lo = 4.0 * detail::kLambertPi * detail::kLambertPi * n * n;
    const double hi = 4.0 * detail::kLambertPi * detail::kLambertPi * (n + 1.0) * (n + 1.0);
    const detail::LambertPoint m = detail::lambert_minimum(g, lo, hi, max_iterations, iterations);
    out.iterations = iterations;
    if (!m.finite) return out;
    if (m.f > 0.0) {
      out.status = LambertStatus::kNoSolution;
      return out;
    }
    if (m.f == 0.0) {
      root = m;
    } else if (pb.branch == LambertBranch::kLow) {
      detail::LambertBracket b = detail::make_bracket(m.z, hi);
      b.lo_seen = true;
      root = detail::lambert_root(g, b, 0.5 * (m.z + hi), true, max_iterations, iterations);
    } else {
      detail::LambertBracket b = detail::make_bracket(lo, m.z);
      b.hi_seen = true;  // t decreases with z here: z_min, where t < tof, is the bracket's upper end
      root = detail::lambert_root(g, b, 0.5 * (lo + m.z), false, max_iterations, iterations);
    }
  }
  out.iterations = iterations;
  if (!root.finite) return out;
  if (root.y * kLambertMaxYCancellation < root.y_scale) {
    out.status = LambertStatus::kIllConditioned;
    return out;
  }

  const double f = 1.0 - root.y / g.r1;
  const double gg = g.a * root.sqrt_y / sqrt_mu;
  const double gdot = 1.0 - root.y / g.r2;
  Vec<double, 3> v1{};
  Vec<double, 3> v2{};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    v1[i] = (pb.r2_N[i] - f * pb.r1_N[i]) / gg;
    v2[i] = (gdot * pb.r2_N[i] - pb.r1_N[i]) / gg;
    ok = ok && is_finite_ieee(v1[i]) && is_finite_ieee(v2[i]);
  }
  if (!ok) return out;
  out.status = LambertStatus::kOk;
  out.v1_N = v1;
  out.v2_N = v2;
  return out;
}

}  // namespace srpctl::fw
