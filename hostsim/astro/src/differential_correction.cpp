// Single shooting on the transfer velocity and the sampled reference arc (see differential_correction.hpp).
#include "srpctl/astro/differential_correction.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

namespace srpctl::astro {

namespace {

void check_argument(bool ok, const std::string& what) {
  if (!ok) throw AstroError("differential correction: " + what);
}

// The smallest reciprocal condition number of S accepted (σ_min/σ_max).
constexpr double kMinReciprocalCondition = 1e-12;

std::string not_converged(const std::string& why, int iterations, double miss_m, double tolerance_m) {
  std::ostringstream os;
  os << "differential correction: " << why << " after " << iterations
     << (iterations == 1 ? " iteration" : " iterations") << ": miss " << miss_m << " m, tolerance " << tolerance_m
     << " m";
  return os.str();
}

}  // namespace

DifferentialCorrectionResult correct_transfer_velocity(const ForceModel& model, const Eigen::Vector3d& r1_N,
                                                       const Eigen::Vector3d& v1_guess_N, const Eigen::Vector3d& r2_N,
                                                       double t0_s, double tof_s,
                                                       const DifferentialCorrectionOptions& options) {
  check_argument(r1_N.allFinite() && v1_guess_N.allFinite() && r2_N.allFinite(), "r1, v1 and r2 must be finite");
  check_argument(std::isfinite(t0_s), "t0 must be finite");
  check_argument(std::isfinite(tof_s) && tof_s > 0.0, "the time of flight must be positive and finite");
  check_argument(v1_guess_N.norm() > 0.0, "the first guess of v1 must not be zero");
  check_argument(std::isfinite(options.miss_tolerance_m) && options.miss_tolerance_m > 0.0,
                 "miss_tolerance_m must be positive");
  check_argument(options.max_iterations >= 1, "max_iterations must be at least 1");
  check_argument(options.fd_step_fraction > 0.0 && options.fd_step_fraction < 1.0,
                 "fd_step_fraction must be in (0, 1)");
  check_argument(options.max_correction_fraction > 0.0 && options.max_correction_fraction < 1.0,
                 "max_correction_fraction must be in (0, 1)");
  check_argument(options.max_halvings >= 0, "max_halvings must be at least 0");

  DifferentialCorrectionResult out;
  const double t1 = t0_s + tof_s;
  const auto fly = [&](const Eigen::Vector3d& v1) {
    ++out.propagations;
    return propagate_force_model(model, CartesianState{r1_N, v1}, t0_s, t1, options.propagation);
  };
  const double max_correction_m_s = options.max_correction_fraction * v1_guess_N.norm();
  const double tolerance = options.miss_tolerance_m;

  Eigen::Vector3d v1 = v1_guess_N;
  CartesianState arrival = fly(v1);
  Eigen::Vector3d miss = arrival.r_N - r2_N;
  out.open_loop_miss_m = miss.norm();
  int iterations = 0;
  while (miss.norm() > tolerance) {
    if (iterations == options.max_iterations)
      throw DifferentialCorrectionError(not_converged("not converged", iterations, miss.norm(), tolerance), iterations,
                                        miss.norm());
    // S = ∂r(t1)/∂v1 by central differences.
    const double h = options.fd_step_fraction * v1.norm();
    Eigen::Matrix3d S;
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d dv = h * Eigen::Vector3d::Unit(j);
      S.col(j) = (fly(v1 + dv).r_N - fly(v1 - dv).r_N) / (2.0 * h);
    }
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d sigma = svd.singularValues();
    if (!(sigma(2) >= kMinReciprocalCondition * sigma(0))) {
      std::ostringstream os;
      os << "the sensitivity dr(tf)/dv1 is singular (reciprocal condition " << sigma(2) / sigma(0)
         << "; a transfer of 180 degrees or of whole revolutions?)";
      throw DifferentialCorrectionError(not_converged(os.str(), iterations, miss.norm(), tolerance), iterations,
                                        miss.norm());
    }
    Eigen::Vector3d step = -svd.solve(miss);
    if (step.norm() > max_correction_m_s) step *= max_correction_m_s / step.norm();
    // Halve the step until the miss decreases.
    bool decreased = false;
    for (int halving = 0; halving <= options.max_halvings; ++halving) {
      const Eigen::Vector3d trial_v1 = v1 + step;
      const CartesianState trial = fly(trial_v1);
      const Eigen::Vector3d trial_miss = trial.r_N - r2_N;
      if (trial_miss.norm() < miss.norm()) {
        v1 = trial_v1;
        arrival = trial;
        miss = trial_miss;
        decreased = true;
        break;
      }
      step *= 0.5;
    }
    ++iterations;
    if (!decreased) {
      std::ostringstream os;
      os << "no correction decreased the miss (" << options.max_halvings
         << " halvings; a tolerance below the propagation's rounding, or no solution near the guess)";
      throw DifferentialCorrectionError(not_converged(os.str(), iterations, miss.norm(), tolerance), iterations,
                                        miss.norm());
    }
  }
  out.v1_N = v1;
  out.arrival_N = arrival;
  out.iterations = iterations;
  out.miss_m = miss.norm();
  return out;
}

std::vector<CartesianState> sample_reference_arc(const ForceModel& model, const CartesianState& x_t0, double t0_s,
                                                 double sample_time_s, int samples, const PropagationOptions& options,
                                                 PropagationStats* stats) {
  if (!std::isfinite(t0_s)) throw AstroError("reference arc: t0 must be finite");
  if (!(std::isfinite(sample_time_s) && sample_time_s > 0.0))
    throw AstroError("reference arc: the sample time must be positive and finite");
  if (samples < 0) throw AstroError("reference arc: the number of samples must be at least 0");
  std::vector<CartesianState> out;
  out.reserve(static_cast<std::size_t>(samples) + 1);
  out.push_back(x_t0);
  PropagationStats sum;
  double t = t0_s;
  for (int k = 1; k <= samples; ++k) {
    const double t_next = t0_s + k * sample_time_s;
    PropagationStats s;
    out.push_back(propagate_force_model(model, out.back(), t, t_next, options, &s));
    sum.steps += s.steps;
    sum.rejected += s.rejected;
    sum.evaluations += s.evaluations;
    sum.segments += s.segments;
    t = t_next;
  }
  if (stats != nullptr) *stats = sum;
  return out;
}

}  // namespace srpctl::astro
