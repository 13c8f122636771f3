// Two-body (Kepler) propagation with universal variables, valid for every conic.
//
// Follows Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed., Algorithm 8 (KEPLER)
// and Curtis, "Orbital Mechanics for Engineering Students", ch. 3.7: the universal anomaly χ solves
//   F(χ) = (r0·v0/√μ) χ² c2(ψ) + (1 − α r0) χ³ c3(ψ) + r0 χ − √μ Δt = 0,   ψ = α χ²,  α = 1/a = 2/r0 − v0²/μ,
// then the Lagrange coefficients f, g, ḟ, ġ map (r0, v0) to (r, v).
// F'(χ) = r(χ) > 0, so F is strictly increasing and its root is unique; it is found by Newton's method
// safeguarded by bisection inside a bracket (the root always lies in it, so the iteration cannot diverge).
// For ellipses Δt is first reduced modulo the period, so χ stays within one revolution (Δχ = 2π√a).
// Exit criterion: |Δχ| ≤ 4 ε_machine·|χ| or the bracket has collapsed to 4 ulp; at most 200 steps.
// Accuracy: ~1e-15 relative, degraded by the conditioning of r = f r0 + g v0, i.e. by a factor
// (|f| r0 + |g| v0)/r: for near-rectilinear hyperbolic swing-bys (periapsis ≪ r0) r0 and v0 are almost
// parallel and the sum cancels (measured: 1e-9 relative for periapsis 600 m from the centre at
// 40× circular speed). Such arcs are ill-conditioned for any propagator; every other test case is 1e-12.
#pragma once

#include "srpctl/astro/state.hpp"

namespace srpctl::astro {

// Stumpff functions c2(ψ) = (1 − cos√ψ)/ψ and c3(ψ) = (√ψ − sin√ψ)/√ψ³ (hyperbolic forms for ψ < 0),
// evaluated without cancellation: c2 as 2 sin²(√ψ/2)/ψ (or 2 sinh²(√−ψ/2)/(−ψ)), c3 by its Taylor
// series Σ (−ψ)^k/(2k+3)! for |ψ| < 4. Relative accuracy a few ulp for |ψ| ≤ 700.
double stumpff_c2(double psi);
double stumpff_c3(double psi);

// The state at t0 + dt of the two-body orbit through x0 at t0. dt may be negative (backward).
// Preconditions: mu > 0, |r0| > 0, all inputs finite. Throws AstroError with the reason otherwise, or if
// the orbit reaches the centre (rectilinear collision) or the result is not finite.
CartesianState propagate_kepler(double mu, const CartesianState& x0, double dt);

}  // namespace srpctl::astro
