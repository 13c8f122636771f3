#include "srpctl/analysis/modes.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "srpctl/control/errors.hpp"

namespace srpctl::analysis {
namespace {

Mode mode_of(std::complex<double> eigenvalue, std::complex<double> s) {
  Mode m;
  m.eigenvalue = eigenvalue;
  m.s = s;
  m.natural_frequency_rad_s = std::abs(s);
  m.damping = m.natural_frequency_rad_s > 0.0 ? -s.real() / m.natural_frequency_rad_s : -1.0;
  m.time_constant_s = s.real() < 0.0 ? -1.0 / s.real() : 0.0;
  return m;
}

}  // namespace

std::vector<Mode> continuous_modes(const std::vector<std::complex<double>>& eigenvalues) {
  std::vector<Mode> out;
  for (const auto& s : eigenvalues) out.push_back(mode_of(s, s));
  return out;
}

std::vector<Mode> discrete_modes(const std::vector<std::complex<double>>& eigenvalues, double sample_time_s) {
  if (!(sample_time_s > 0.0) || !std::isfinite(sample_time_s))
    throw control::InvalidInputError("analysis: discrete modes need a sample time > 0");
  std::vector<Mode> out;
  for (const auto& z : eigenvalues) {
    if (z == 0.0) {
      Mode m;
      m.eigenvalue = z;
      m.damping = 1.0;
      m.deadbeat = true;
      out.push_back(m);
      continue;
    }
    out.push_back(mode_of(z, std::log(z) / sample_time_s));
  }
  return out;
}

double decay_time_s(const std::vector<std::complex<double>>& eigenvalues, double sample_time_s, double factor) {
  double rho = 0.0;
  for (const auto& z : eigenvalues) rho = std::max(rho, std::abs(z));
  if (!(rho < 1.0) || !(factor > 1.0) || !(sample_time_s > 0.0))
    throw control::InvalidInputError("analysis: decay_time needs stable discrete eigenvalues (max |z| = " +
                                     std::to_string(rho) + "), a factor > 1 and a sample time > 0");
  if (rho == 0.0) return sample_time_s;  // deadbeat: gone after one sample
  return sample_time_s * std::log(factor) / -std::log(rho);
}

}  // namespace srpctl::analysis
