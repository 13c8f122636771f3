// Adaptive Dormand–Prince 5(4) integration of y' = f(t, y), y ∈ R⁶, over [t0, t1], ending exactly at t1.
//
// Method: J. R. Dormand, P. J. Prince, "A family of embedded Runge–Kutta formulae", J. Comput. Appl.
// Math. 6 (1980); coefficients, error norm, step-size control and initial step as in Hairer, Nørsett,
// Wanner, "Solving ODEs I", 2nd ed., §II.4 and the DOPRI5 code (the method of MATLAB's ode45):
//   err = sqrt( (1/6) Σ_i ( e_i / (atol_i + rtol · max(|y_i|, |y_new_i|)) )² ),  e = y5 − y4,
//   accept iff err ≤ 1;  h_new = h · min(5, max(0.2, 0.9 · err^(−1/5)))  (no growth right after a reject).
// The 5th-order solution is propagated (local extrapolation); FSAL reuses the last stage.
// The last step is shortened to land on t1 exactly (t = t1 is assigned, not accumulated), so
// consecutive calls chain on the firmware sample boundaries without drift. t1 < t0 integrates backward.
// The embedded-error test is per component: atol is a vector, so position and velocity (or their
// Encke deviations) each get a tolerance in their own unit.
//
// Why this one and not Boost.Odeint's runge_kutta_dopri5 (the same tableau; tests/host/astro/dopri5_test.cpp
// keeps it as the independent reference), measured by bench/astro/dopri5_bench.cpp (make bench) against
// odeint's make_controlled(abs, rel) + integrate_adaptive (Boost 1.74), same f, same first step:
//   - Work at equal final error against Kepler (two-body Cowell, 3 periods of a 7000 km LEO, the paper's MECO
//     orbit and an e = 0.71 orbit, tol 1e-8, 1e-10, 1e-12): odeint needs 6–15 % more evaluations of f when
//     matched to this one's error, 3–14 % when this one is matched to odeint's. The surplus is mostly rejected
//     steps (1.5–4.8 × as many; odeint grows the step again right after a rejection, this one does not); its
//     accepted steps are 0–4 % more, except 10 % and 7 % at 1e-8 on the MECO and e = 0.71 orbits.
//   - hostsim's use (Encke deviation, one call per 0.1 s or 10 s sample, paper.toml's and srp-drift-24h.toml's
//     tolerances): the same work, one step and 7 evaluations per sample for both, results equal to 4e-9 m.
//   - Expressible: odeint's default error checker takes one scalar abs and rel (max norm, scale abs +
//     rel·(|y| + h·|f|)), so no separate atol in m and m/s (encke_options); integrate_adaptive has no step
//     limit (a singular f runs on), accepts a step with a non-finite f and reports no rejections. A wrapper
//     would need its own error checker, step loop and checks, i.e. most of this file.
//   - Time (CPU time on a loaded 2-core machine, 3 runs × 5 repetitions, cv ≤ 5 % on Cowell, ≤ 9 % on Encke):
//     odeint's steps cost less: on the cheap two-body f it takes 3 % more to 17 % less time in spite of the
//     extra evaluations; on the Encke f (a Kepler solve per evaluation) the two are within ±6 %, the sign
//     changing from run to run.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>

namespace srpctl::astro {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using OdeRhs = std::function<Vector6d(double t, const Vector6d& y)>;

struct Dopri5Options {
  double rtol = 1e-10;                                        // relative tolerance (all components)
  Vector6d atol = Vector6d::Constant(1e-12);                  // absolute tolerance per component
  double initial_step = 0.0;                                  // |h0|; 0 selects Hairer's estimate
  double max_step = std::numeric_limits<double>::infinity();  // |h| ≤ max_step
  int max_steps = 1000000;                                    // accepted + rejected steps before failing
};

struct Dopri5Stats {
  int accepted = 0;
  int rejected = 0;
  int evaluations = 0;  // calls of f
};

// y(t1) of the solution through (t0, y0). Throws AstroError if a tolerance is not positive and finite,
// the step size underflows (|h| < 1e-14·|t|), max_steps is exceeded, or f returns non-finite values.
Vector6d integrate_dopri5(const OdeRhs& f, double t0, const Vector6d& y0, double t1, const Dopri5Options& options,
                          Dopri5Stats* stats = nullptr);

}  // namespace srpctl::astro
