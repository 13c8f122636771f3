#pragma once
// Human-readable numbers for error messages ("0.3+0i", "1.2e-03").
#include <complex>
#include <string>
#include <vector>

namespace srpctl::control {

// A complex number as "re+imi" / "re-imi" with 6 significant digits, e.g. "0.3+0i".
std::string format_complex(std::complex<double> z);

// A list of complex numbers, comma separated.
std::string format_complex_list(const std::vector<std::complex<double>>& zs);

// A real number with 3 significant digits in scientific notation, e.g. "1.23e-03".
std::string format_sci(double x);

}  // namespace srpctl::control
