// The loops of a design, analysed (issue 7): for each way the gains can fly, the closed-loop modes, the
// loop broken at the plant input with its classical and disk margins, Nyquist and singular-value data, and
// the response of the measured position to a unit step of the disturbance (the paper's figure 11).
//
//   <c>-continuous     state feedback K_c on the continuous plant (A, B): for LQR the textbook case with
//                      Kalman's guaranteed margins (-6 dB .. +inf, 60 deg);
//   <c>                the discrete state feedback flown, on (A_d, B_d), full state measured;
//   observer-<c>       the firmware's current-form observer of the n plant states with the same K
//                      (method C of the paper);
//   observer-<c>-dob   the same with the disturbance states, cancelling the estimated disturbance;
//   hinf(-continuous)  the H-infinity state feedback, when the design computed it;
// where <c> is the controller design ("lqr" or "place"). Doyle (1978): the observer loops have no
// guaranteed margins, which is why they are reported next to the state-feedback ones.
//
// The disturbance step: d = unit step through G (G_d), x(0) = 0, the estimate starting at 0; the response
// of y = C x for every disturbance input, over steps_for(...) samples, and its DC gain when finite.
#pragma once

#include <Eigen/Dense>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "srpctl/analysis/margins.hpp"
#include "srpctl/analysis/modes.hpp"
#include "srpctl/gaingen/design.hpp"

namespace srpctl::gaingen {

struct LoopReport {
  std::string method;
  bool discrete = false;
  double sample_time_s = 0.0;         // discrete loops
  std::vector<analysis::Mode> modes;  // of the closed loop
  std::vector<analysis::ChannelMargins> channels;
  analysis::DiskMargin balanced, return_difference;  // skew 0 and skew 1
  // Data for plots, on a grid of `data_points_per_decade`:
  std::vector<double> w_rad_s;
  std::vector<std::vector<std::complex<double>>> nyquist;  // per channel: l_i(jw) (margins.hpp)
  analysis::SingularValueCurves sigma;
  // Discrete loops: y (outputs x disturbance inputs) at each sample of the disturbance step.
  std::vector<Eigen::MatrixXd> disturbance_step;
  std::optional<Eigen::MatrixXd> dc_gain;  // absent when the loop has a pole at z = 1
};

inline constexpr int kDataPointsPerDecade = 40;

/// Analyses every loop the design flies. `without_disturbance` is the same mission designed without
/// disturbance states (for observer-<c>); pass nullopt when `flown` has none (it then is that loop).
std::vector<LoopReport> loop_reports(const Design& flown, const std::optional<Design>& without_disturbance);

/// The mission as designed without disturbance states: observer.disturbance = false, only the n plant
/// poles kept, no disturbance noise. The observer-<c> loop and hostsim's observer-lqr method fly it.
mission::Mission without_disturbance_states(const mission::Mission& mission);

}  // namespace srpctl::gaingen
