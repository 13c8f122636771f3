// How design.json writes numbers (internal to srpctl::gaingen): matrices as arrays of rows, vectors as
// arrays, complex numbers as [re, im], and quantities that may be infinite or absent as null.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <nlohmann/json.hpp>
#include <optional>
#include <utility>
#include <vector>

namespace srpctl::gaingen::json_matrix {

inline nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    out.push_back(std::move(row));
  }
  return out;
}

inline nlohmann::json vec(const Eigen::VectorXd& v) {
  nlohmann::json out = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

inline nlohmann::json pair(std::complex<double> z) { return nlohmann::json::array({z.real(), z.imag()}); }

inline nlohmann::json pairs(const std::vector<std::complex<double>>& zs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& z : zs) out.push_back(pair(z));
  return out;
}

/// A finite number, or null (JSON has no infinity or NaN).
inline nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }
inline nlohmann::json optional_number(const std::optional<double>& x) {
  return x ? finite_or_null(*x) : nlohmann::json();
}

/// A gain factor in dB; null for 0 (-inf dB) and +inf.
inline nlohmann::json decibels(double factor) {
  return factor > 0.0 ? finite_or_null(20.0 * std::log10(factor)) : nlohmann::json();
}

}  // namespace srpctl::gaingen::json_matrix
