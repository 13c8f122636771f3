// How design.json writes numbers (internal to srpctl::gaingen): matrices as arrays of rows, vectors as
// arrays, complex numbers as [re, im], and quantities that may be infinite or absent as null; and the
// members of an object, key and value in one call.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "json_writer.hpp"
#include "srpctl/analysis/modes.hpp"

namespace srpctl::gaingen::json_matrix {

inline void rows(JsonWriter& w, const Eigen::MatrixXd& m) {
  w.begin_array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    w.begin_array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) w.number(m(r, c));
    w.end_array();
  }
  w.end_array();
}

inline void vec(JsonWriter& w, const Eigen::VectorXd& v) {
  w.begin_array();
  for (Eigen::Index i = 0; i < v.size(); ++i) w.number(v(i));
  w.end_array();
}

inline void pair(JsonWriter& w, std::complex<double> z) {
  w.begin_array();
  w.number(z.real());
  w.number(z.imag());
  w.end_array();
}

inline void pairs(JsonWriter& w, const std::vector<std::complex<double>>& zs) {
  w.begin_array();
  for (const auto& z : zs) pair(w, z);
  w.end_array();
}

// One member of an object: its key and its value.
inline void matrix(JsonWriter& w, const char* key, const Eigen::MatrixXd& m) {
  w.key(key);
  rows(w, m);
}
inline void vector(JsonWriter& w, const char* key, const Eigen::VectorXd& v) {
  w.key(key);
  vec(w, v);
}
inline void complex_list(JsonWriter& w, const char* key, const std::vector<std::complex<double>>& zs) {
  w.key(key);
  pairs(w, zs);
}
inline void number(JsonWriter& w, const char* key, double x) {
  w.key(key);
  w.number(x);
}
/// The number, or null when absent (JsonWriter::number writes infinities and NaN as null).
inline void optional_number(JsonWriter& w, const char* key, const std::optional<double>& x) {
  w.key(key);
  if (x) {
    w.number(*x);
  } else {
    w.null();
  }
}
/// A gain factor in dB; null when absent, for 0 (-inf dB) and for +inf.
inline void decibels(JsonWriter& w, const char* key, const std::optional<double>& factor) {
  w.key(key);
  if (factor && *factor > 0.0) {
    w.number(20.0 * std::log10(*factor));
  } else {
    w.null();
  }
}
inline void integer(JsonWriter& w, const char* key, std::int64_t i) {
  w.key(key);
  w.integer(i);
}
inline void text(JsonWriter& w, const char* key, std::string_view s) {
  w.key(key);
  w.string(s);
}
inline void boolean(JsonWriter& w, const char* key, bool b) {
  w.key(key);
  w.boolean(b);
}

/// A mode's eigenvalue (under `eigenvalue_key`), continuous equivalent s, natural frequency and damping.
inline void mode_members(JsonWriter& w, const analysis::Mode& m, const char* eigenvalue_key) {
  w.key(eigenvalue_key);
  pair(w, m.eigenvalue);
  w.key("s");
  pair(w, m.s);
  number(w, "natural_frequency_rad_s", m.natural_frequency_rad_s);
  number(w, "damping", m.damping);
}

}  // namespace srpctl::gaingen::json_matrix
