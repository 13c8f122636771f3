// Modes of a closed loop: damping and natural frequency of each eigenvalue (the paper's Table 1), and how
// fast an observer's error decays.
//
// A continuous eigenvalue s has natural frequency w_n = |s| [rad/s] and damping zeta = -Re(s) / |s|
// (as MATLAB's damp: a pole at the origin has w_n = 0 and zeta = -1 by convention). A discrete eigenvalue z
// of a loop sampled at T is mapped to its equivalent s = ln(z) / T (principal branch: z on the negative real
// axis gives Im(s) = pi/T, the Nyquist frequency). z = 0, a deadbeat mode, has no finite s: it is reported
// with `deadbeat` set, damping 1 and s, w_n and the time constant 0.
#pragma once

#include <complex>
#include <vector>

namespace srpctl::analysis {

struct Mode {
  std::complex<double> eigenvalue;  // as given: s (continuous) or z (discrete)
  std::complex<double> s;           // the continuous equivalent [1/s]
  double natural_frequency_rad_s = 0.0;
  double damping = 0.0;
  double time_constant_s = 0.0;  // 1 / -Re(s) [s] for a decaying mode; 0 when Re(s) >= 0
  bool deadbeat = false;         // z = 0
};

std::vector<Mode> continuous_modes(const std::vector<std::complex<double>>& eigenvalues);
std::vector<Mode> discrete_modes(const std::vector<std::complex<double>>& eigenvalues, double sample_time_s);

/// Time for the slowest mode of a stable discrete error dynamics to decay by `factor` (e.g. 100 for 1 %):
/// T ln(factor) / -ln(max |z|). Precondition: max |z| < 1 (else control::InvalidInputError).
double decay_time_s(const std::vector<std::complex<double>>& discrete_eigenvalues, double sample_time_s, double factor);

}  // namespace srpctl::analysis
