// Lambert's problem by Izzo's method (Celest. Mech. Dyn. Astron. 121, 2015). Structure follows the
// author's reference implementation (pykep, lambert_problem.cpp), with a tighter exit criterion on
// the time residual and bracketed (safeguarded) iterations.
#include "srpctl/astro/lambert.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>

#include "srpctl/astro/kepler.hpp"

namespace srpctl::astro {
namespace {

constexpr double kTimeTolerance = 1e-13;  // relative |T(x) − T| at which a root is accepted
constexpr int kMaxIterations = 50;
constexpr double kMaxRevolutionsRepresentable = 1e7;
// Every returned arc is propagated (Kepler) for tof and must land on r2 to this relative distance.
// Well-conditioned arcs land to ~1e-11; near-collision swing-bys (periapsis < 1e-3 |r|) to ~1e-9.
constexpr double kLandingCheck = 1e-6;

// The non-dimensional problem (Izzo §2) and what is needed to map its solutions back to velocities.
struct Geometry {
  double lambda = 0.0;      // λ ∈ (−1, 1), sign by orientation
  double T = 0.0;           // non-dimensional time of flight
  double time_scale = 0.0;  // T = time_scale · tof
  double gamma = 0.0;       // √(μ s / 2)
  double rho = 0.0;         // (|r1| − |r2|)/c
  double sigma = 0.0;       // √(1 − ρ²)
  double r1n = 0.0;
  double r2n = 0.0;
  Eigen::Vector3d ir1, ir2, it1, it2;  // radial and transverse unit vectors at both ends
};

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

Geometry make_geometry(double mu, const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double tof, bool retrograde) {
  if (!std::isfinite(mu) || !std::isfinite(tof) || !r1.allFinite() || !r2.allFinite())
    throw LambertError("lambert: inputs must be finite (mu, r1, r2, tof)");
  if (!(mu > 0.0)) throw LambertError("lambert: mu must be positive, got " + num(mu));
  if (!(tof > 0.0)) throw LambertError("lambert: time of flight must be positive, got " + num(tof));
  Geometry g;
  g.r1n = r1.norm();
  g.r2n = r2.norm();
  if (!(g.r1n > 0.0) || !(g.r2n > 0.0)) throw LambertError("lambert: |r1| and |r2| must be positive");
  g.ir1 = r1 / g.r1n;
  g.ir2 = r2 / g.r2n;
  const Eigen::Vector3d h = g.ir1.cross(g.ir2);  // |h| = sin Δθ
  if (h.norm() < std::sin(kLambertMinPlaneAngle)) {
    const bool near_zero = g.ir1.dot(g.ir2) > 0.0;
    throw LambertError(std::string("lambert: the transfer angle is within ") + num(kLambertMinPlaneAngle) + " rad of " +
                       (near_zero ? "0" : "180") + " degrees: the transfer plane is undefined");
  }
  const double c = (r2 - r1).norm();
  const double s = 0.5 * (g.r1n + g.r2n + c);
  const Eigen::Vector3d ih = h.normalized();
  // λ = √(r1 r2) cos(Δθ/2)/s with |r̂1 + r̂2| = 2 cos(Δθ/2): no cancellation near 180°, unlike √(1 − c/s).
  double lambda = std::sqrt(g.r1n * g.r2n) * (g.ir1 + g.ir2).norm() / (2.0 * s);
  lambda = std::min(lambda, 1.0);
  if (ih.z() < 0.0) {  // the short way is retrograde: the prograde arc goes the long way
    lambda = -lambda;
    g.it1 = g.ir1.cross(ih);
    g.it2 = g.ir2.cross(ih);
  } else {
    g.it1 = ih.cross(g.ir1);
    g.it2 = ih.cross(g.ir2);
  }
  if (retrograde) {
    lambda = -lambda;
    g.it1 = -g.it1;
    g.it2 = -g.it2;
  }
  g.lambda = lambda;
  g.time_scale = std::sqrt(2.0 * mu / (s * s * s));
  g.T = g.time_scale * tof;
  g.gamma = std::sqrt(mu * s / 2.0);
  g.rho = (g.r1n - g.r2n) / c;
  g.sigma = std::sqrt(std::max(0.0, 1.0 - g.rho * g.rho));
  return g;
}

// Battin's hypergeometric function ₂F₁(3, 1; 5/2; z) by its series (Izzo 2015), z small here.
double hypergeometric_f(double z) {
  double sum = 1.0;
  double term = 1.0;
  for (int j = 0; j < 200; ++j) {
    const double jd = static_cast<double>(j);
    term *= (3.0 + jd) * (1.0 + jd) / (2.5 + jd) * z / (jd + 1.0);
    sum += term;
    if (std::abs(term) <= 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

// T(x) for N revolutions.
double x_to_tof(double lambda, double x, int n_revs) {
  const double n = static_cast<double>(n_revs);
  const double dist = std::abs(x - 1.0);
  if (dist < 0.2 && dist > 0.01) {  // Lagrange's equation
    const double a = 1.0 / (1.0 - x * x);
    if (a > 0.0) {
      const double alfa = 2.0 * std::acos(x);
      double beta = 2.0 * std::asin(std::sqrt(lambda * lambda / a));
      if (lambda < 0.0) beta = -beta;
      return a * std::sqrt(a) * ((alfa - std::sin(alfa)) - (beta - std::sin(beta)) + 2.0 * M_PI * n) / 2.0;
    }
    const double alfa = 2.0 * std::acosh(x);
    double beta = 2.0 * std::asinh(std::sqrt(-lambda * lambda / a));
    if (lambda < 0.0) beta = -beta;
    return -a * std::sqrt(-a) * ((beta - std::sinh(beta)) - (alfa - std::sinh(alfa))) / 2.0;
  }
  const double k = lambda * lambda;
  const double e = x * x - 1.0;
  const double rho = std::abs(e);
  const double z = std::sqrt(1.0 + k * e);
  if (dist < 0.01) {  // Battin's series near the parabola
    const double eta = z - lambda * x;
    const double s1 = 0.5 * (1.0 - lambda - x * eta);
    const double q = 4.0 / 3.0 * hypergeometric_f(s1);
    return (eta * eta * eta * q + 4.0 * lambda * eta) / 2.0 + n * M_PI / std::pow(rho, 1.5);
  }
  // Lancaster's form
  const double y = std::sqrt(rho);
  const double g = x * z - lambda * e;
  double d = 0.0;
  if (e < 0.0) {
    d = n * M_PI + std::acos(g);
  } else {
    const double f = y * (z - lambda * x);
    d = std::log(f + g);
  }
  return (x - lambda * z - d / y) / e;
}

struct Derivatives {
  double d1, d2, d3;  // dT/dx, d²T/dx², d³T/dx³ (Izzo 2015)
};

Derivatives tof_derivatives(double lambda, double x, double tof) {
  const double l2 = lambda * lambda;
  const double l3 = l2 * lambda;
  const double umx2 = 1.0 - x * x;
  const double y = std::sqrt(1.0 - l2 * umx2);
  const double y2 = y * y;
  const double y3 = y2 * y;
  Derivatives d{};
  d.d1 = 1.0 / umx2 * (3.0 * tof * x - 2.0 + 2.0 * l3 * x / y);
  d.d2 = 1.0 / umx2 * (3.0 * tof + 5.0 * x * d.d1 + 2.0 * (1.0 - l2) * l3 / y3);
  d.d3 = 1.0 / umx2 * (7.0 * x * d.d2 + 8.0 * d.d1 - 6.0 * (1.0 - l2) * l2 * l3 * x / y3 / y2);
  return d;
}

struct MinimumTime {
  double x;
  double T;
};

// x_min(N), T_min(N) by Halley's method on dT/dx = 0 from x = 0 (Izzo 2015); T(x) is convex on (−1, 1).
MinimumTime minimum_time(double lambda, int n_revs) {
  double x = 0.0;
  double t = x_to_tof(lambda, x, n_revs);
  for (int it = 0; it < kMaxIterations; ++it) {
    const Derivatives d = tof_derivatives(lambda, x, t);
    if (d.d1 == 0.0) return {x, t};
    const double next = x - d.d1 * d.d2 / (d.d2 * d.d2 - d.d1 * d.d3 / 2.0);
    if (!std::isfinite(next) || !(next > -1.0 && next < 1.0))
      throw LambertError("lambert: the minimum-time iteration left (-1, 1) for N = " + std::to_string(n_revs));
    const double step = std::abs(next - x);
    x = next;
    t = x_to_tof(lambda, x, n_revs);
    if (step < 1e-13) return {x, t};
  }
  throw LambertError("lambert: the minimum-time iteration did not converge for N = " + std::to_string(n_revs));
}

// Largest feasible N (Izzo 2015: N ≤ floor(T/π); only that top count needs the T_min check since
// T_min(N − 1) ≤ T00 + (N − 1)π ≤ Nπ ≤ T).
int max_revolutions(const Geometry& g) {
  const double upper = std::floor(g.T / M_PI);
  if (upper > kMaxRevolutionsRepresentable)
    throw LambertError("lambert: the time of flight spans more than " + num(kMaxRevolutionsRepresentable) +
                       " revolutions");
  int n = static_cast<int>(upper);
  if (n > 0 && minimum_time(g.lambda, n).T > g.T) --n;
  return n;
}

struct Root {
  double x;
  int iterations;
};

// Householder's method on T(x) = T inside the bracket (lo, hi) where T(x) is monotone
// (decreasing if `decreasing`), bisecting whenever a step leaves the bracket.
Root householder(const Geometry& g, double x0, int n_revs, double lo, double hi, bool decreasing) {
  double x = (x0 > lo && x0 < hi) ? x0 : (std::isfinite(hi) ? 0.5 * (lo + hi) : lo + 1.0);
  for (int it = 0; it <= kMaxIterations; ++it) {
    const double t = x_to_tof(g.lambda, x, n_revs);
    const double delta = t - g.T;
    if (std::abs(delta) <= kTimeTolerance * g.T) return {x, it};
    if ((delta > 0.0) == decreasing) {
      lo = x;
    } else {
      hi = x;
    }
    if (std::isfinite(hi) &&
        (hi - lo) <= 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(lo), std::abs(hi))) {
      if (std::abs(delta) <= 1e-10 * g.T) return {x, it};
      break;
    }
    const Derivatives d = tof_derivatives(g.lambda, x, t);
    const double d1sq = d.d1 * d.d1;
    double next = x - delta * (d1sq - delta * d.d2 / 2.0) / (d.d1 * (d1sq - delta * d.d2) + d.d3 * delta * delta / 6.0);
    if (!(next > lo && next < hi)) next = std::isfinite(hi) ? 0.5 * (lo + hi) : lo + 2.0 * (std::abs(lo) + 1.0);
    x = next;
  }
  throw LambertError("lambert: Householder iteration did not converge (N = " + std::to_string(n_revs) +
                     ", lambda = " + num(g.lambda) + ", T = " + num(g.T) + ")");
}

LambertSolution make_solution(const Geometry& g, const Root& root, int n_revs, LambertBranch branch) {
  const double x = root.x;
  const double y = std::sqrt(1.0 - g.lambda * g.lambda * (1.0 - x * x));
  // Izzo Algorithm 1, last step: radial and transverse velocity components at both ends.
  const double vr1 = g.gamma * ((g.lambda * y - x) - g.rho * (g.lambda * y + x)) / g.r1n;
  const double vr2 = -g.gamma * ((g.lambda * y - x) + g.rho * (g.lambda * y + x)) / g.r2n;
  const double vt = g.gamma * g.sigma * (y + g.lambda * x);
  LambertSolution s;
  s.revs = n_revs;
  s.branch = branch;
  s.v1 = vr1 * g.ir1 + (vt / g.r1n) * g.it1;
  s.v2 = vr2 * g.ir2 + (vt / g.r2n) * g.it2;
  s.iterations = root.iterations;
  s.x = x;
  if (!s.v1.allFinite() || !s.v2.allFinite()) throw LambertError("lambert: the solution velocity is not finite");
  return s;
}

}  // namespace

const char* to_string(LambertBranch branch) {
  switch (branch) {
    case LambertBranch::low:
      return "low";
    case LambertBranch::high:
      return "high";
    case LambertBranch::none:
      break;
  }
  return "none";
}

int lambert_max_revolutions(double mu, const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double tof,
                            bool retrograde) {
  return max_revolutions(make_geometry(mu, r1, r2, tof, retrograde));
}

std::vector<LambertSolution> solve_lambert(double mu, const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double tof,
                                           int max_revs, bool retrograde) {
  if (max_revs < 0) throw LambertError("lambert: the revolution count must be >= 0, got " + std::to_string(max_revs));
  const Geometry g = make_geometry(mu, r1, r2, tof, retrograde);
  if (max_revs > 0) {
    const int feasible = max_revolutions(g);
    if (max_revs > feasible) {
      const double t_min = minimum_time(g.lambda, feasible + 1).T / g.time_scale;
      throw LambertError("lambert: no " + std::to_string(feasible + 1) + "-revolution solution: the time of flight " +
                         num(tof) + " is below that count's minimum " + num(t_min) + "; at most " +
                         std::to_string(feasible) + " revolution(s) are feasible");
    }
  }
  std::vector<LambertSolution> solutions;
  solutions.reserve(static_cast<std::size_t>(2 * max_revs + 1));

  // N = 0: Izzo's starting guess from T00 (x = 0) and T1 (parabola, x = 1).
  const double l = g.lambda;
  const double t00 = std::acos(l) + l * std::sqrt(1.0 - l * l);
  const double t1 = 2.0 / 3.0 * (1.0 - l * l * l);
  double x0 = 0.0;
  if (g.T >= t00) {
    x0 = -(g.T - t00) / (g.T - t00 + 4.0);
  } else if (g.T <= t1) {
    x0 = t1 * (t1 - g.T) / (2.0 / 5.0 * (1.0 - l * l * l * l * l) * g.T) + 1.0;
  } else {
    x0 = std::pow(g.T / t00, 0.69314718055994531 / std::log(t1 / t00)) - 1.0;
  }
  solutions.push_back(make_solution(g, householder(g, x0, 0, -1.0, std::numeric_limits<double>::infinity(), true), 0,
                                    LambertBranch::none));

  for (int n = 1; n <= max_revs; ++n) {
    const MinimumTime tmin = minimum_time(l, n);
    const double nd = static_cast<double>(n);
    // Izzo's starting guesses for the two branches.
    double tmp = std::pow((nd * M_PI + M_PI) / (8.0 * g.T), 2.0 / 3.0);
    const double x0_low = (tmp - 1.0) / (tmp + 1.0);
    tmp = std::pow(8.0 * g.T / (nd * M_PI), 2.0 / 3.0);
    const double x0_high = (tmp - 1.0) / (tmp + 1.0);
    solutions.push_back(make_solution(g, householder(g, x0_low, n, -1.0, tmin.x, true), n, LambertBranch::low));
    solutions.push_back(make_solution(g, householder(g, x0_high, n, tmin.x, 1.0, false), n, LambertBranch::high));
  }
  // Never return a wrong arc silently: check that each one reaches r2.
  for (const LambertSolution& s : solutions) {
    double miss = 0.0;
    try {
      miss = (propagate_kepler(mu, {r1, s.v1}, tof).r_N - r2).norm() / g.r2n;
    } catch (const AstroError& e) {
      throw LambertError(std::string("lambert: the solution cannot be verified: ") + e.what());
    }
    if (!(miss <= kLandingCheck))
      throw LambertError("lambert: the " + std::to_string(s.revs) + "-revolution " + to_string(s.branch) +
                         " solution misses r2 by " + num(miss) + " relative (ill-conditioned geometry)");
  }
  return solutions;
}

}  // namespace srpctl::astro
