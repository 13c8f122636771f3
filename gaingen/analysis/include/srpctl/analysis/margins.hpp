// Stability margins of a loop broken at the plant input (state_space.hpp: u_out = -L u_in), and the
// singular values of its sensitivities.
//
// Loop-at-a-time margins (classical): channel i broken, every other channel closed,
//   l_i = e_i' (I + L E_i)^-1 L e_i,   E_i = I - e_i e_i'
// (for one input, l = L). At each phase crossover (l_i real and negative, including w = 0 and the Nyquist
// frequency of a discrete loop, where l_i is real) the gain can be multiplied by
// 1/|l_i| before the Nyquist plot passes -1: the upper gain margin is the smallest 1/|l_i| > 1, the lower
// one the largest 1/|l_i| < 1 (present when the open loop is unstable, as the paper's plant is). The
// phase margin is the smallest |180 deg + arg l_i| over the gain crossovers |l_i| = 1.
//
// Disk margins (Seiler, Packard & Gahinet, "An introduction to disk margins", IEEE CSM 40(5), 2020):
// the loop stays stable for every simultaneous complex perturbation of all channels in the disk
// D(alpha, sigma), alpha = 1 / max_w sigma_max(S + (sigma - 1)/2 I), S = (I + L)^-1:
//   sigma = 0   (balanced)       gains in [(2 - a)/(2 + a), (2 + a)/(2 - a)], phase +-2 atan(a/2);
//   sigma = 1   (alpha = 1/||S||_inf, the return-difference margin) gains in [1/(1 + a), 1/(1 - a)],
//                                 phase +-acos(1 - a^2/2).
// For continuous LQR with R = r I, Kalman's inequality sigma_min(I + L(jw)) >= 1 gives alpha >= 1 for
// sigma = 1: gain margin [1/2, inf) (-6 dB, +inf) and 60 deg phase, in every channel at once.
//
// Peaks and crossovers are found on a logarithmic grid (points_per_decade) and refined: crossovers by
// bisection on the sign change to 1e-12 relative in w, peaks by golden section between the grid
// neighbours. A crossover or peak narrower than the grid spacing can be missed; the default grid (200
// points per decade over the loop's dynamics, to the Nyquist frequency for discrete loops) resolves
// resonances with damping down to about 0.5 %. Grid points on a pole of L (an undamped open-loop mode)
// are left out.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "srpctl/analysis/frequency_response.hpp"
#include "srpctl/analysis/state_space.hpp"

namespace srpctl::analysis {

struct FrequencyGrid {
  double w_min_rad_s = 0.0;
  double w_max_rad_s = 0.0;
  int points_per_decade = 200;

  std::vector<double> points() const;  // logarithmic, both ends included
};

/// From 0.1 times the slowest nonzero |s| of the open- and closed-loop poles (1 rad/s when all are 0) to
/// 100 times the fastest, capped at the Nyquist frequency pi/T for a discrete loop. Poles below 1e-7 times
/// the fastest are integrators (s = 0, z = 1, up to rounding) and left out: the response there is infinite.
FrequencyGrid default_grid(const StateSpace& loop);

struct ChannelMargins {
  int channel = 0;
  std::optional<double> gain_margin_upper;  // factor > 1; absent: no phase crossover below -1 (infinite)
  std::optional<double> gain_margin_lower;  // factor < 1; absent: none (the gain may go to 0)
  std::optional<double> phase_margin_deg;   // absent: |l_i| never crosses 1
  std::optional<double> gain_crossover_rad_s;
  std::optional<double> phase_crossover_rad_s;  // of the upper gain margin
};

struct DiskMargin {
  double sigma = 0.0;                         // skew of the disk
  double alpha = 0.0;                         // size; 0 when the closed loop is unstable
  double gain_lower = 0.0, gain_upper = 0.0;  // gain factors tolerated (upper: +inf when alpha (1+sigma) >= 2)
  double phase_deg = 0.0;
  double peak_frequency_rad_s = 0.0;  // where the sensitivity peaks
};

struct SingularValueCurves {
  std::vector<double> w_rad_s;
  std::vector<Eigen::VectorXd> sensitivity;                // sigma_i(S(jw)), descending
  std::vector<Eigen::VectorXd> complementary_sensitivity;  // sigma_i(T(jw)), descending
};

/// A loop's response L at the points of a grid that are not poles of the loop: computed once, and shared
/// by the margins and curves below. control::InvalidInputError when fewer than two points remain.
struct LoopSamples {
  std::vector<double> w_rad_s;
  std::vector<Eigen::MatrixXcd> L;
};
LoopSamples sample(const FrequencyResponse& loop, const FrequencyGrid& grid);

/// The scalar loop of one channel with all others closed (header comment), from L at one point, or at w.
std::complex<double> channel_loop(const Eigen::MatrixXcd& L, int channel);
std::complex<double> channel_loop(const StateSpace& loop, int channel, double w_rad_s);

/// Classical margins of every channel: on the samples, refined with the loop's response between them.
std::vector<ChannelMargins> channel_margins(const FrequencyResponse& loop, const LoopSamples& samples);
std::vector<ChannelMargins> channel_margins(const StateSpace& loop, const FrequencyGrid& grid);

/// Multivariable disk margin of skew sigma (0: balanced, 1: return difference) over the samples.
/// Precondition: the closed loop (I + L) is stable; an unstable closed loop gives alpha = 0.
DiskMargin disk_margin(const FrequencyResponse& loop, double sigma, const LoopSamples& samples);
/// The disk margins of several skews over the same samples: each point's S = (I + L)^-1 formed once for all.
std::vector<DiskMargin> disk_margins(const FrequencyResponse& loop, const std::vector<double>& sigmas,
                                     const LoopSamples& samples);
DiskMargin disk_margin(const StateSpace& loop, double sigma, const FrequencyGrid& grid);

/// Gains and phase tolerated by a disk of size alpha and skew sigma (Seiler et al., eq. 13).
DiskMargin disk_from_alpha(double alpha, double sigma);

SingularValueCurves sensitivity_singular_values(const LoopSamples& samples);
SingularValueCurves sensitivity_singular_values(const StateSpace& loop, const FrequencyGrid& grid);

/// The state matrix of the loop closed with unit negative feedback (u_in = u_out):
/// A - B (I + D)^-1 C.
Eigen::MatrixXd closed_loop_matrix(const StateSpace& loop);

/// True when the loop closed with unit negative feedback (u_in = u_out) is stable.
bool closed_loop_stable(const StateSpace& loop);

}  // namespace srpctl::analysis
