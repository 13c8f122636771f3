#include "srpctl/control/format.hpp"

#include <cstdio>

namespace srpctl::control {

std::string format_complex(std::complex<double> z) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g%+.6gi", z.real(), z.imag());
  return buf;
}

std::string format_complex_list(const std::vector<std::complex<double>>& zs) {
  std::string out;
  for (const auto& z : zs) {
    if (!out.empty()) out += ", ";
    out += format_complex(z);
  }
  return out;
}

std::string format_sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

}  // namespace srpctl::control
