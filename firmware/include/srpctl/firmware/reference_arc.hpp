// The reference arc onboard: the position and velocity on the two-body guidance arc at time t after its
// initial state, by universal-variable Kepler propagation (Vallado, "Fundamentals of Astrodynamics and
// Applications", 4th ed., Algorithm 8 KEPLER; Curtis, "Orbital Mechanics for Engineering Students",
// ch. 3.7, Algorithms 3.3 and 3.4; Battin, "An Introduction to the Mathematics and Methods of
// Astrodynamics", ch. 4.5, for the Stumpff functions' double-angle relations). The same equations as
// hostsim's propagate_kepler (hostsim/astro/include/srpctl/astro/kepler.hpp), written for the firmware:
// no heap, no exceptions, no library function at all (the square root too is computed here, from IEEE
// +, / only: detail::sqrt_positive), so the same bits on every target (target.reference_arc_digest); a
// fixed iteration bound; a status for every input.
//
// Equations (α = 1/a = 2/r0 − v0²/μ, σ0 = r0·v0/√μ, z = α χ²):
//   F(χ) = σ0 χ² C(z) + (1 − α r0) χ³ S(z) + r0 χ − √μ t = 0,   F'(χ) = r(χ)
//        = χ² C(z) + σ0 χ (1 − z S(z)) + r0 (1 − z C(z)) > 0,
//   Δr = r(t) − r0 = (f − 1) r0 + g v0,        f − 1 = −χ² C / r0,        g = t − χ³ S / √μ,
//   Δv = v(t) − v0 = ḟ r0 + (ġ − 1) v0,        ḟ = √μ χ (z S − 1) / (r r0), ġ − 1 = −χ² C / r.
// The deviation (Δr, Δv) is formed directly from f − 1 and ġ − 1, never as a difference of two states, so
// its error is relative to |Δr| and not to |r|: that is what keeps float at metre level when t is short
// (arc_deviation from a recent epoch of the arc; the accuracy below).
//
// The root: F is strictly increasing (F' = r > 0) and F(0) = −√μ t. Since r ≥ r_p, the periapsis radius
// p / (1 + e), p = |r0 × v0|² / μ, the root lies in [0, √μ t / r_p] for every conic; it is found by Newton's
// method safeguarded by bisection inside that bracket (Numerical Recipes' rtsafe): a Newton step that
// leaves the bracket, or does not halve the step before last, is replaced by bisection, so every iteration
// shrinks the bracket and the iteration cannot diverge. Stop when |Δχ| ≤ 4 ε |χ| (ε of T), or |F| is within
// 4 ε of the sum of its terms' magnitudes (zero to its own rounding), or the
// bracket has collapsed to 4 ε; otherwise, after max_iterations, the status is kNotConverged.
//
// Worst-case time: at most max_iterations evaluations of F (each one stumpff, below: at most
// kStumpffMaxHalvings quarterings, kStumpffTerms<T> series terms and as many doublings, plus 20
// multiplications, additions and one division), then the f and g functions. kArcMaxIterations (40) is
// what the tests and the digest use (below, the iterations the tests needed). The instructions of one sample
// on Cortex-M4F (double in software) and Cortex-M7, a double arc_state at 900 s of leo-cubesat's arc (3
// iterations) and a float arc_deviation 10 s after an epoch, are counted exactly by make bench
// (bench/firmware/count-arc-instructions.sh) into docs/results.md and the README.
//
// Preconditions are checked, never assumed; a sample that cannot be given is a status with zero outputs
// (never a NaN): kInvalidArc for μ ≤ 0 or not finite, a state not finite, r0 = 0 (the centre), a
// rectilinear arc (r0 × v0 = 0, which this bracket does not cover) or a duration < 0 or not finite;
// kTimeOutsideArc for t not in [0, duration] (NaN included); kNotConverged for the iteration bound reached,
// r(χ) ≤ 0 by rounding (near the centre of a near-rectilinear arc) or a result the type cannot hold. An
// overflowing F (a strong hyperbola's large χ) is not an error: χ lies beyond the root, so it bisects.
//
// Accuracy against hostsim's propagate_kepler, sampled every 10 s (tests/host/reference_arc_test.cpp
// enforces each bound; measured in brackets):
//   double, from the arc's start: position within 5e-8 m on leo-cubesat's arc (0..1800 s) [2.0e-8] and
//     the paper's (0..4000 s) [4.0e-8], 5e-7 m out to 4e7 m on an e = 0.7 ellipse and to 1.2e8 m on an
//     e = 1.5 hyperbola (0..20000 s) [3.2e-7, 2.6e-7: 1e-14 of |r|]; velocity within 2e-11 m/s [1.8e-11].
//   float, from the arc's start: not metre level; 20 m on LEO [8.3], 50 m on the paper's arc [29],
//     300 m on the ellipse and the hyperbola [171, 112]; velocity within 0.02 m/s [0.010].
//   float, from the latest of epochs 60 s apart (each epoch's state computed in double and held in
//     float, as a table of epochs would hold it), its state as epoch + deviation added in float: within
//     1 m on LEO [0.46] and the paper's arc [0.94], where a float position's own rounding (its ulp is
//     1 m at 1.6e7 m) is most of it; 2 ulp of |r| beyond (8 m at 4e7 m [3.9], 16 m at 1.2e8 m [9.4]);
//     velocity within 1e-3 m/s [6.2e-4]. The deviation alone, against the exact propagation of the same
//     float epoch: within 0.05 m [0.037] and 5e-4 m/s [3.8e-4] on all four.
// Newton iterations: at most 12 on these arcs [3 LEO, 6 paper, 8 ellipse, 11 hyperbola] in double.
// Random arcs (3000 of them: |r0| 1e6..2e9 m, speeds up to twice the escape speed, t up to 1e5 s): every
// double sample given within kArcMaxIterations [the most 37, on strong hyperbolas whose first guess
// overflows], within 2e-12 of |r0| + t |v0| + |r| of hostsim's; 2990 of the float ones at least [2998;
// the other two kNotConverged, r ≤ 0 in float near the centre of near-rectilinear ellipses]; no NaN.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "srpctl/firmware/ieee_bits.hpp"
#include "srpctl/firmware/linalg.hpp"
#include "srpctl/firmware/norm_limit.hpp"

namespace srpctl::fw {

/// Why a reference-arc sample was or was not given (arc_deviation, arc_state).
enum class ArcStatus : std::uint8_t {
  kOk = 0,
  kInvalidArc = 1,      // μ ≤ 0, a non-finite state, r0 = 0, r0 × v0 = 0, or a bad duration
  kTimeOutsideArc = 2,  // t outside [0, duration], or not finite
  kNotConverged = 3,    // the iteration bound was reached, r ≤ 0 by rounding, or the result is not finite
};

/// A position [m] and velocity [m/s] in the inertial frame N (or a deviation of them).
template <typename T>
struct ArcState {
  Vec<T, 3> r_N{};
  Vec<T, 3> v_N{};
};

/// The guidance arc: the two-body orbit through x0 at t = 0, flown for duration_s.
template <typename T>
struct ReferenceArc {
  T mu{};  // gravitational parameter [m^3/s^2]
  ArcState<T> x0{};
  T duration_s{};  // [s]
};

/// One sample: the status, the Newton iterations taken, and the state (zero unless kOk).
template <typename T>
struct ArcSample {
  ArcStatus status = ArcStatus::kInvalidArc;
  int iterations = 0;
  ArcState<T> x{};
};

/// The Newton iteration bound the tests and the digests use (see "Worst-case time" above).
inline constexpr int kArcMaxIterations = 40;

/// The most quarterings of z in stumpff: |z| ≤ 0.1·4^24 ≈ 2.8e13 is reduced to the series' range.
inline constexpr int kStumpffMaxHalvings = 24;

/// The series terms of stumpff at |z| ≤ 0.1: the first left out is below 2^-60 (double) or 2^-30
/// (float) of the sum.
template <typename T>
inline constexpr int kStumpffTerms = sizeof(T) >= 8 ? 8 : 5;

/// C(z) and S(z) (stumpff).
template <typename T>
struct Stumpff {
  T c{};
  T s{};
};

namespace detail {

template <typename T>
constexpr bool is_finite_ieee(T x) {
  return x - x == T{0};  // false for ±∞ and NaN
}

template <typename T>
constexpr T abs_ieee(T x) {
  return x < T{0} ? -x : x;
}

template <typename T>
constexpr T dot3(const Vec<T, 3>& a, const Vec<T, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// 1/n! rounded once to double, then (for float) to float: the same constant on every target.
template <typename T>
constexpr T inverse_factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= static_cast<double>(i);  // exact up to 18!
  return static_cast<T>(1.0 / f);
}

// √x for finite x > 0 with only IEEE +, / and exact scalings by powers of two (no library call, the
// same bits on every target): x = y·4^k with y in [1, 4) (the exponent read from the bits; a subnormal x
// first scaled by 2^54), √x = sqrt_1_to_4(y)·2^k (norm_limit.hpp: within about 1 ulp). Other x: 0.
template <typename T>
T sqrt_positive(T x) {
  using Bits = IeeeBits<T>;
  constexpr int kMantissa = std::numeric_limits<T>::digits - 1;
  constexpr int kBias = std::numeric_limits<T>::max_exponent - 1;
  constexpr Bits kExponentMask = (Bits{1} << (8 * sizeof(T) - 1 - kMantissa)) - 1;
  const auto power_of_2 = [](int e) {  // 2^e for a normal exponent e
    return ieee_value<T>(static_cast<Bits>(static_cast<Bits>(e + kBias) << kMantissa));
  };
  if (!(x > T{0}) || !is_finite_ieee(x)) return T{0};
  int half_shift = 0;  // √ of the 2^54 scaling
  if (x < std::numeric_limits<T>::min()) {
    x = x * power_of_2(54);
    half_shift = 27;
  }
  const Bits b = ieee_bits(x);
  const int m = static_cast<int>((b >> kMantissa) & kExponentMask) - kBias;
  const int k = (m >= 0 ? m : m - 1) / 2;  // ⌊m / 2⌋
  const T y = x * power_of_2(-2 * k);      // in [1, 4), exact
  return sqrt_1_to_4(y) * power_of_2(k - half_shift);
}

}  // namespace detail

/// The Stumpff functions C(z) = (1 − cos √z)/z, S(z) = (√z − sin √z)/√z³ (z > 0; the hyperbolic
/// forms (cosh √−z − 1)/(−z), (sinh √−z − √−z)/√−z³ for z < 0; C(0) = 1/2, S(0) = 1/6), without any
/// library function: z is divided by 4 until |z| ≤ 0.1 (exact: a power of two), the series
/// C = Σ (−z)^k/(2k+2)!, S = Σ (−z)^k/(2k+3)! is summed by Horner's rule, and each quartering is undone by
/// the double-angle relations (x = √z: cos 2x = 2 cos² x − 1, sin 2x = 2 sin x cos x, with cos x = 1 − zC,
/// sin x / x = 1 − zS)
///   C(4z) = C (2 − z C) / 2,   S(4z) = (S + C − z S C) / 4,
/// which are algebraic in z and so hold on both branches (for z < 0 every term is positive: no
/// cancellation). Accuracy against the 160-digit series of tests/reference/firmware/make_stumpff_reference.py
/// (the bounds the tests enforce, measured in brackets): in double, C and S within 2e-15 relative for
/// −50 ≤ z ≤ 30 [1.7e-15, 8 ulp] and 2e-14 for −1e4 ≤ z < −50 and 30 < z ≤ 40 [1.2e-14]; near C's zeros
/// (z = (2πn)², n ≤ 3) C's error is absolute, 2e-17 [1.4e-17]; in float, 1e-6 relative on −50 ≤ z ≤ 30
/// [8.4e-7, 7 ulp]. |z| > 0.1·4^kStumpffMaxHalvings is not reduced fully and loses accuracy; large negative
/// z overflows to +∞ (float beyond z ≈ −7800, double beyond z ≈ −5e5), which arc_deviation reports.
template <typename T>
constexpr Stumpff<T> stumpff(T z) {
  int quarterings = 0;
  while (quarterings < kStumpffMaxHalvings && detail::abs_ieee(z) > T(0.1)) {
    z = z * T(0.25);
    ++quarterings;
  }
  constexpr int n = kStumpffTerms<T>;
  T c = detail::inverse_factorial<T>(2 * n);
  T s = detail::inverse_factorial<T>(2 * n + 1);
  for (int k = n - 2; k >= 0; --k) {
    c = detail::inverse_factorial<T>(2 * k + 2) - z * c;
    s = detail::inverse_factorial<T>(2 * k + 3) - z * s;
  }
  for (; quarterings > 0; --quarterings) {
    const T zc = z * c;
    const T s4 = (s + c - zc * s) * T(0.25);
    c = c * (T{2} - zc) * T(0.5);
    s = s4;
    z = z * T{4};
  }
  return {c, s};
}

/// The deviation from the arc's initial state, (r(t) − r0, v(t) − v0), at t [s] after it (equations
/// above). For float, give it a recent epoch of the arc as arc.x0 (t short), and add the epoch's state
/// where the absolute state is needed: the deviation keeps the error relative to the distance flown.
/// max_iterations ≥ 1 bounds the Newton iterations (kArcMaxIterations unless a test forces a failure).
template <typename T>
[[nodiscard]] ArcSample<T> arc_deviation(const ReferenceArc<T>& arc, T t_s, int max_iterations = kArcMaxIterations) {
  static_assert(std::numeric_limits<T>::is_iec559, "arc_deviation: float or double (IEEE 754)");
  using detail::abs_ieee;
  using detail::dot3;
  using detail::is_finite_ieee;
  ArcSample<T> out{};
  const Vec<T, 3>& r0_N = arc.x0.r_N;
  const Vec<T, 3>& v0_N = arc.x0.v_N;
  bool finite = is_finite_ieee(arc.mu) && is_finite_ieee(arc.duration_s);
  for (std::size_t i = 0; i < 3; ++i) finite = finite && is_finite_ieee(r0_N[i]) && is_finite_ieee(v0_N[i]);
  if (!finite || !(arc.mu > T{0}) || !(arc.duration_s >= T{0})) return out;  // kInvalidArc
  const T r0_sq = dot3(r0_N, r0_N);
  const Vec<T, 3> h_N{r0_N[1] * v0_N[2] - r0_N[2] * v0_N[1], r0_N[2] * v0_N[0] - r0_N[0] * v0_N[2],
                      r0_N[0] * v0_N[1] - r0_N[1] * v0_N[0]};
  const T h_sq = dot3(h_N, h_N);
  if (!(r0_sq > T{0}) || !(h_sq > T{0}) || !is_finite_ieee(r0_sq) || !is_finite_ieee(h_sq)) return out;
  if (!(t_s >= T{0} && t_s <= arc.duration_s)) {
    out.status = ArcStatus::kTimeOutsideArc;
    return out;
  }
  out.status = ArcStatus::kNotConverged;
  if (t_s == T{0}) {
    out.status = ArcStatus::kOk;
    return out;
  }

  const T r0 = detail::sqrt_positive(r0_sq);
  const T sqrt_mu = detail::sqrt_positive(arc.mu);
  const T sigma0 = dot3(r0_N, v0_N) / sqrt_mu;
  const T alpha = T{2} / r0 - dot3(v0_N, v0_N) / arc.mu;
  const T p = h_sq / arc.mu;  // semi-latus rectum [m]
  constexpr T kTol = T{4} * std::numeric_limits<T>::epsilon();
  // e² = 1 − p/a carries an absolute rounding error of a few ε (p α is near 1 for a near-circular arc),
  // so √(e² + 2 kTol) bounds e from above by up to 2√ε too much, and r_p below is a lower bound of the
  // periapsis radius despite the rounding (a bound from the rounded e would cut off the root).
  const T e_sq = T{1} - p * alpha + T{2} * kTol;
  const T e_hi = e_sq > T{0} ? detail::sqrt_positive(e_sq) : T{0};
  const T r_p = p / (T{1} + e_hi) * (T{1} - kTol);  // at most the periapsis radius [m]: r ≥ r_p
  const T tau = sqrt_mu * t_s;                      // √μ t
  const T one_minus_alpha_r0 = T{1} - alpha * r0;
  T lo = T{0};
  T hi = tau / r_p * (T{1} + kTol);
  if (!is_finite_ieee(hi)) return out;
  T chi = tau / r0;  // exact for a circle
  if (!(chi > lo && chi < hi)) chi = T(0.5) * (lo + hi);

  Stumpff<T> cs{};
  T z = T{0};
  T r = r0;
  T step_old = hi - lo;
  T step = step_old;
  bool converged = false;
  int iter = 0;
  while (iter < max_iterations) {
    ++iter;
    const T chi2 = chi * chi;
    z = alpha * chi2;
    cs = stumpff(z);
    r = chi2 * cs.c + sigma0 * chi * (T{1} - z * cs.s) + r0 * (T{1} - z * cs.c);
    const T term1 = sigma0 * chi2 * cs.c;
    const T term2 = one_minus_alpha_r0 * chi2 * chi * cs.s;
    const T f = term1 + term2 + r0 * chi - tau;
    if (!is_finite_ieee(f) || !is_finite_ieee(r)) {
      // Overflow (cosh of a large √−z on a hyperbola): χ lies beyond the root, where F is large and
      // positive (below the root r and so every term of F stay within r's range); bisect towards lo.
      hi = chi;
      step_old = step;
      step = T(0.5) * (lo + hi) - chi;
      chi = chi + step;
      continue;
    }
    if (!(r > T{0})) break;  // kNotConverged (r > 0 in exact arithmetic)
    // F is zero within its own rounding: a further step would only move χ by that noise.
    if (abs_ieee(f) <= kTol * (abs_ieee(term1) + abs_ieee(term2) + r0 * chi + tau)) {
      converged = true;
      break;
    }
    if (f < T{0}) {
      lo = chi;
    } else {
      hi = chi;
    }
    T next = chi - f / r;
    if (!(next > lo && next < hi) || abs_ieee(next - chi) > T(0.5) * abs_ieee(step_old)) next = T(0.5) * (lo + hi);
    step_old = step;
    step = next - chi;
    const T width = hi - lo;
    if (abs_ieee(step) <= kTol * abs_ieee(chi) || width <= kTol * hi) {
      converged = true;
      break;
    }
    chi = next;
  }
  out.iterations = iter;
  if (!converged) return out;

  const T chi2 = chi * chi;
  const T f_minus_1 = -chi2 * cs.c / r0;
  const T g = t_s - chi2 * chi * cs.s / sqrt_mu;
  const T fdot = sqrt_mu * chi * (z * cs.s - T{1}) / (r * r0);
  const T gdot_minus_1 = -chi2 * cs.c / r;
  ArcState<T> d{};
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    d.r_N[i] = f_minus_1 * r0_N[i] + g * v0_N[i];
    d.v_N[i] = fdot * r0_N[i] + gdot_minus_1 * v0_N[i];
    ok = ok && is_finite_ieee(d.r_N[i]) && is_finite_ieee(d.v_N[i]);
  }
  if (!ok) return out;
  out.status = ArcStatus::kOk;
  out.x = d;
  return out;
}

/// The state on the arc, (r(t), v(t)) = x0 + arc_deviation(arc, t): in double, for any t of the arc.
/// Same statuses; zero state unless kOk.
template <typename T>
[[nodiscard]] ArcSample<T> arc_state(const ReferenceArc<T>& arc, T t_s, int max_iterations = kArcMaxIterations) {
  ArcSample<T> s = arc_deviation(arc, t_s, max_iterations);
  if (s.status != ArcStatus::kOk) return s;
  for (std::size_t i = 0; i < 3; ++i) {
    s.x.r_N[i] = arc.x0.r_N[i] + s.x.r_N[i];
    s.x.v_N[i] = arc.x0.v_N[i] + s.x.v_N[i];
  }
  return s;
}

}  // namespace srpctl::fw
