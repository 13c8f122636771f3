// Perturbed two-body motion in Encke form: integrate the deviation δ from a reference Kepler arc.
//
// With the reference ρ(t) (Kepler arc through `reference` at t0) and the true position r = ρ + δ,
//   δ̈ = −(μ/ρ³) (δ − f(q) r) + a_p(t, r, ṙ),   q = δ·(2ρ + δ)/ρ²  (so r² = ρ²(1 + q)),
//   f(q) = 1 − (1 + q)^(−3/2) = q (3 + 3q + q²) / ((1 + s) s),  s = (1 + q)^(3/2),
// the last form being Battin's cancellation-free evaluation (R. H. Battin, "An Introduction to the
// Mathematics and Methods of Astrodynamics", rev. ed., AIAA 1999, on Encke's method; q here is
// defined with the reference ρ as base). δ is millions of times smaller than r, so the integrator's relative tolerance
// acts on the perturbation itself: a 1e-6 m/s² push over 200 s (δ ≈ 2 cm) is resolved to nanometres
// (tests/host/astro/encke_test.cpp). ρ(t) comes from propagate_kepler at each stage time.
// Integration: integrate_dopri5 on y = [δr; δv], ending exactly at t1.
#pragma once

#include <functional>

#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/state.hpp"

namespace srpctl::astro {

// Perturbing (non-central-gravity) acceleration a_p(t, x) [m/s²] at the true state x (frame N).
// A control input held over the interval is added by the caller's closure (constant over [t0, t1]).
using PerturbingAcceleration = std::function<Eigen::Vector3d(double t, const CartesianState& x_N)>;

// Tolerances in the caller's units: rtol on every component, atol on δr [m] and on δv [m/s].
// The defaults (SI) resolve the deviation to ~1e-9 m.
Dopri5Options encke_options(double rtol = 1e-10, double atol_position = 1e-9, double atol_velocity = 1e-12);

struct EnckeResult {
  CartesianState state_N;      // true state ρ + δ at t1
  CartesianState reference_N;  // reference Kepler arc at t1
  CartesianState deviation_N;  // δ at t1
  Dopri5Stats stats;
};

// Integrate from t0 to t1 the deviation `deviation_t0` (at t0) from the Kepler arc that passes through
// `reference` at time `reference_epoch`. Keeping one reference over many samples (reference_epoch
// fixed) carries δ without re-rounding the absolute state each sample; see propagate_perturbed for
// the rectified alternative. If options.initial_step is 0, the first trial step is min(|t1 − t0|,
// reference period/100) (Hairer's estimate degenerates for δ = 0); error control then adapts it.
// Preconditions: as propagate_kepler and integrate_dopri5; a_p must return finite values.
EnckeResult integrate_encke(double mu, const CartesianState& reference, double reference_epoch,
                            const CartesianState& deviation_t0, double t0, double t1, const PerturbingAcceleration& a_p,
                            const Dopri5Options& options);

// The true state at t1 from x_t0 at t0, with the osculating orbit of x_t0 as reference (δ(t0) = 0, i.e.
// rectified at every call: call it once per firmware sample with the control held in a_p).
CartesianState propagate_perturbed(double mu, const CartesianState& x_t0, double t0, double t1,
                                   const PerturbingAcceleration& a_p, const Dopri5Options& options,
                                   Dopri5Stats* stats = nullptr);

// Battin's f(q) = 1 − (1 + q)^(−3/2) without cancellation; q > −1.
double encke_f(double q);

}  // namespace srpctl::astro
