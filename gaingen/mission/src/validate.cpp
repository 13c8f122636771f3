#include "validate.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace srpctl::mission {

double positive(const Section& s, std::string_view key, const Value<double>& v, const std::string& what) {
  if (!(v.value > 0.0)) s.fail(key, v, "is " + format_number(v.value) + "; expected " + what + " > 0");
  return v.value;
}
double nonnegative(const Section& s, std::string_view key, const Value<double>& v, const std::string& what) {
  if (!(v.value >= 0.0)) s.fail(key, v, "is " + format_number(v.value) + "; expected " + what + " >= 0");
  return v.value;
}
double in_range(const Section& s, std::string_view key, const Value<double>& v, double low, double high,
                bool high_inclusive, const std::string& what) {
  if (!(v.value >= low && (high_inclusive ? v.value <= high : v.value < high))) {
    s.fail(key, v,
           "is " + format_number(v.value) + "; expected " + what + " in [" + format_number(low) + ", " +
               format_number(high) + (high_inclusive ? "]" : ")"));
  }
  return v.value;
}
Eigen::VectorXd positive_entries(const Section& s, std::string_view key, const Value<Eigen::VectorXd>& v,
                                 const std::string& what, bool allow_zero) {
  for (Eigen::Index i = 0; i < v.value.size(); ++i) {
    if (!(v.value(i) > 0.0 || (allow_zero && v.value(i) == 0.0))) {
      s.fail(key, v.position(static_cast<std::size_t>(i)),
             "entry " + std::to_string(i + 1) + " is " + format_number(v.value(i)) + "; expected " + what +
                 (allow_zero ? " >= 0" : " > 0"));
    }
  }
  return v.value;
}
std::int64_t integer_in(const Section& s, std::string_view key, const Value<std::int64_t>& v, std::int64_t low,
                        std::int64_t high, const std::string& what) {
  if (v.value < low || v.value > high) {
    s.fail(key, v,
           "is " + std::to_string(v.value) + "; expected " + what + " in [" + std::to_string(low) + ", " +
               std::to_string(high) + "]");
  }
  return v.value;
}
std::uint64_t seed_value(const Section& s, std::string_view key, std::uint64_t fallback) {
  const auto v = s.integer(key);
  if (!v) return fallback;
  return static_cast<std::uint64_t>(integer_in(s, key, *v, 0, std::numeric_limits<std::int64_t>::max(), "a seed"));
}

void check_shape(const Section& s, std::string_view key, const Value<Eigen::MatrixXd>& v, Eigen::Index rows,
                 Eigen::Index cols, const std::string& why) {
  if (v.value.rows() != rows || v.value.cols() != cols) {
    s.fail(key, v,
           "is " + std::to_string(v.value.rows()) + "x" + std::to_string(v.value.cols()) + "; expected " +
               std::to_string(rows) + "x" + std::to_string(cols) + " (" + why + ")");
  }
}

void check_symmetric_definite(const Section& s, std::string_view key, const Value<Eigen::MatrixXd>& v, bool definite) {
  const Eigen::MatrixXd& m = v.value;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < m.cols(); ++j) {
      if (m(i, j) != m(j, i)) {
        s.fail(key, v,
               "is not symmetric: entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ") is " +
                   format_number(m(i, j)) + " but (" + std::to_string(j + 1) + ", " + std::to_string(i + 1) + ") is " +
                   format_number(m(j, i)) + "; expected a symmetric matrix");
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();  // ascending
  const double tolerance =
      static_cast<double>(m.rows()) * std::numeric_limits<double>::epsilon() * lambda.cwiseAbs().maxCoeff();
  if (definite ? !(lambda(0) > tolerance) : !(lambda(0) >= -tolerance)) {
    s.fail(key, v,
           "has smallest eigenvalue " + format_number(lambda(0), 6) + "; expected a symmetric positive " +
               (definite ? "definite" : "semidefinite") + " matrix");
  }
}

void check_poles(const Section& s, std::string_view key, const Value<std::vector<std::complex<double>>>& v,
                 std::size_t count, const std::string& why) {
  const auto& poles = v.value;
  if (poles.size() != count) {
    s.fail(key, v,
           "has " + std::to_string(poles.size()) + " poles; expected " + std::to_string(count) + " (" + why + ")");
  }
  for (std::size_t i = 0; i < poles.size(); ++i) {
    if (!(poles[i].real() < 0.0)) {
      s.fail(key, v.position(i),
             "pole " + std::to_string(i + 1) + " has real part " + format_number(poles[i].real()) +
                 "; expected continuous-time poles in the open left half plane (re < 0)");
    }
  }
  // (re, |im|) -> count(im > 0) - count(im < 0); a pair is matched when its count returns to zero.
  std::map<std::pair<double, double>, int> balance;
  for (const auto& pole : poles) {
    if (pole.imag() != 0.0) balance[{pole.real(), std::abs(pole.imag())}] += pole.imag() > 0.0 ? 1 : -1;
  }
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const int surplus = poles[i].imag() == 0.0 ? 0 : balance[{poles[i].real(), std::abs(poles[i].imag())}];
    if (surplus != 0 && (surplus > 0) == (poles[i].imag() > 0.0)) {
      s.fail(key, v.position(i),
             "pole " + std::to_string(i + 1) + " [" + format_number(poles[i].real()) + ", " +
                 format_number(poles[i].imag()) + "] has no conjugate [" + format_number(poles[i].real()) + ", " +
                 format_number(-poles[i].imag()) + "]; expected complex poles in conjugate pairs");
    }
  }
}

}  // namespace srpctl::mission
