// Universal-variable Kepler propagation (Vallado Algorithm 8; Curtis Algorithm 3.4 and 3.5).
#include "srpctl/astro/kepler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace srpctl::astro {

double specific_energy(double mu, const CartesianState& x) { return 0.5 * x.v_N.squaredNorm() - mu / x.r_N.norm(); }

Eigen::Vector3d specific_angular_momentum(const CartesianState& x) { return x.r_N.cross(x.v_N); }

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// Σ_k (−ψ)^k / (2k + first)! for |ψ| < 4: terms fall below 1e-17 of the sum within 14 terms.
double stumpff_series(double psi, int first) {
  double term = 1.0;
  for (int i = 2; i <= first; ++i) term /= static_cast<double>(i);
  double sum = term;
  for (int k = 0; k < 30; ++k) {
    const double n = static_cast<double>(2 * k + first);
    term *= -psi / ((n + 1.0) * (n + 2.0));
    sum += term;
    if (std::abs(term) < 1e-18 * std::abs(sum)) break;
  }
  return sum;
}

bool all_finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

double stumpff_c2(double psi) {
  if (std::abs(psi) < 4.0) return stumpff_series(psi, 2);
  if (psi > 0.0) {
    const double s = std::sin(0.5 * std::sqrt(psi));
    return 2.0 * s * s / psi;
  }
  const double s = std::sinh(0.5 * std::sqrt(-psi));
  return 2.0 * s * s / (-psi);
}

double stumpff_c3(double psi) {
  if (std::abs(psi) < 4.0) return stumpff_series(psi, 3);
  if (psi > 0.0) {
    const double q = std::sqrt(psi);
    return (q - std::sin(q)) / (psi * q);
  }
  const double q = std::sqrt(-psi);
  return (std::sinh(q) - q) / (-psi * q);
}

CartesianState propagate_kepler(double mu, const CartesianState& x0, double dt) {
  if (!(mu > 0.0) || !std::isfinite(mu))
    throw AstroError("propagate_kepler: mu must be positive and finite, got " + std::to_string(mu));
  if (!all_finite(x0.r_N) || !all_finite(x0.v_N) || !std::isfinite(dt))
    throw AstroError("propagate_kepler: the initial state and dt must be finite");
  const double r0 = x0.r_N.norm();
  if (!(r0 > 0.0))
    throw AstroError("propagate_kepler: |r0| must be positive (the orbit's origin is the attracting centre)");
  if (dt == 0.0) return x0;

  const double sqrt_mu = std::sqrt(mu);
  const double sigma0 = x0.r_N.dot(x0.v_N) / sqrt_mu;         // r0·v0/√μ
  const double alpha = 2.0 / r0 - x0.v_N.squaredNorm() / mu;  // 1/a

  // Bracket [lo, hi] of the root and a starting point. F(0) = −√μ dt.
  double dt_eff = dt;
  double lo = 0.0;
  double hi = 0.0;
  double chi = 0.0;
  // Ellipse: reduce dt modulo the period so that χ stays within one revolution, χ ∈ [0, 2π/√α).
  // The threshold α·r0 > 1e-9 keeps the period finite and representable; flatter conics use the
  // expanding bracket below, which is valid for every conic.
  if (alpha * r0 > 1e-9) {
    const double period = 2.0 * M_PI / (sqrt_mu * alpha * std::sqrt(alpha));
    dt_eff = std::fmod(dt, period);
    if (dt_eff == 0.0) return x0;  // whole revolutions
    const double chi_rev = 2.0 * M_PI / std::sqrt(alpha);
    if (dt_eff >= 0.0) {
      hi = chi_rev;
    } else {
      lo = -chi_rev;
    }
    chi = sqrt_mu * alpha * dt_eff;  // Vallado's elliptic guess
  } else {
    chi = sqrt_mu * dt / r0;
    double edge = chi;
    for (int i = 0;; ++i) {
      const double psi = alpha * edge * edge;
      const double f = sigma0 * edge * edge * stumpff_c2(psi) +
                       (1.0 - alpha * r0) * edge * edge * edge * stumpff_c3(psi) + r0 * edge - sqrt_mu * dt;
      if (i > 200)
        throw AstroError("propagate_kepler: cannot bracket the universal anomaly (dt too large for this conic)");
      // F is increasing; an overflowing F (sinh of a huge √−ψ) lies beyond the root as well.
      if (!std::isfinite(f) || (dt > 0.0 && f >= 0.0) || (dt < 0.0 && f <= 0.0)) break;
      edge *= 2.0;
    }
    if (dt > 0.0) {
      hi = edge;
    } else {
      lo = edge;
    }
  }
  if (!(chi > lo && chi < hi)) chi = 0.5 * (lo + hi);

  // Safeguarded Newton (Numerical Recipes' rtsafe): F is increasing (F' = r > 0), so every evaluation
  // shrinks the bracket; a Newton step that leaves it, or that does not halve the previous step
  // (slow progress on the exponential branch of a hyperbola), is replaced by bisection.
  double c2 = 0.0;
  double c3 = 0.0;
  double psi = 0.0;
  double r = r0;
  double step_old = hi - lo;
  double step = step_old;
  bool converged = false;
  for (int iter = 0; iter < 200; ++iter) {
    psi = alpha * chi * chi;
    c2 = stumpff_c2(psi);
    c3 = stumpff_c3(psi);
    const double chi2 = chi * chi;
    r = chi2 * c2 + sigma0 * chi * (1.0 - psi * c3) + r0 * (1.0 - psi * c2);
    const double f = sigma0 * chi2 * c2 + (1.0 - alpha * r0) * chi2 * chi * c3 + r0 * chi - sqrt_mu * dt_eff;
    const bool finite = std::isfinite(f) && std::isfinite(r);
    // An overflowing F lies beyond the root, on the side of dt.
    if (finite ? f < 0.0 : dt_eff < 0.0) {
      lo = chi;
    } else {
      hi = chi;
    }
    if (finite && f == 0.0) {
      converged = true;
      break;
    }
    double next = finite ? chi - f / r : lo - 1.0;
    if (!(next > lo && next < hi) || std::abs(next - chi) > 0.5 * std::abs(step_old)) next = 0.5 * (lo + hi);
    step_old = step;
    step = next - chi;
    const bool collapsed = (hi - lo) <= 4.0 * kEps * std::max(std::abs(lo), std::abs(hi));
    if (finite && (std::abs(step) <= 4.0 * kEps * std::abs(chi) || collapsed)) {
      converged = true;
      break;
    }
    chi = next;
  }
  if (!converged) throw AstroError("propagate_kepler: the universal-anomaly iteration did not converge in 200 steps");
  if (!(r > 0.0))
    throw AstroError("propagate_kepler: the trajectory reaches the attracting centre (rectilinear orbit)");

  const double chi2 = chi * chi;
  const double f = 1.0 - chi2 * c2 / r0;
  const double g = dt_eff - chi2 * chi * c3 / sqrt_mu;
  const double fdot = sqrt_mu / (r * r0) * chi * (psi * c3 - 1.0);
  const double gdot = 1.0 - chi2 * c2 / r;
  CartesianState x;
  x.r_N = f * x0.r_N + g * x0.v_N;
  x.v_N = fdot * x0.r_N + gdot * x0.v_N;
  if (!all_finite(x.r_N) || !all_finite(x.v_N))
    throw AstroError("propagate_kepler: the propagated state is not finite");
  return x;
}

}  // namespace srpctl::astro
