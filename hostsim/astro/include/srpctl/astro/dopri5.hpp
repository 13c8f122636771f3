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
