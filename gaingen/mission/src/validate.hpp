// Range and shape checks of values read from a mission file (toml_section.hpp). Each takes the Section and
// key for the message, and the Value for the position: on failure it throws InputError at the offending
// value (or list entry) saying what it is and what is expected; on success it returns the value where
// there is one to return. Internal to srpctl::mission.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "toml_section.hpp"

namespace srpctl::mission {

// v > 0 (`what` names the quantity with its unit: "a sample time [s]").
double positive(const Section& s, std::string_view key, const Value<double>& v, const std::string& what);
// v >= 0.
double nonnegative(const Section& s, std::string_view key, const Value<double>& v, const std::string& what);
// low <= v <= high, or low <= v < high when !high_inclusive.
double in_range(const Section& s, std::string_view key, const Value<double>& v, double low, double high,
                bool high_inclusive, const std::string& what);
// Every entry > 0 (>= 0 with allow_zero), reported at the entry.
Eigen::VectorXd positive_entries(const Section& s, std::string_view key, const Value<Eigen::VectorXd>& v,
                                 const std::string& what, bool allow_zero);
// low <= v <= high.
std::int64_t integer_in(const Section& s, std::string_view key, const Value<std::int64_t>& v, std::int64_t low,
                        std::int64_t high, const std::string& what);
// An integer seed in [0, INT64_MAX] (TOML has no larger integers), `fallback` when the key is absent.
std::uint64_t seed_value(const Section& s, std::string_view key, std::uint64_t fallback);

// The matrix is rows x cols (`why`: what the sizes follow from).
void check_shape(const Section& s, std::string_view key, const Value<Eigen::MatrixXd>& v, Eigen::Index rows,
                 Eigen::Index cols, const std::string& why);

// Symmetric (exactly: a file states both triangles with the same literals) and positive semidefinite, or
// definite when `definite`. The eigenvalues of a symmetric M are computed with an error of about
// n eps ||M||_2, so lambda_min >= -n eps ||M|| counts as semidefinite and lambda_min > n eps ||M|| as definite.
void check_symmetric_definite(const Section& s, std::string_view key, const Value<Eigen::MatrixXd>& v, bool definite);

// Exactly `count` continuous-time poles (`why`: what the count follows from), each with Re < 0 (the open
// left half plane), the complex ones in conjugate pairs (the same literals).
void check_poles(const Section& s, std::string_view key, const Value<std::vector<std::complex<double>>>& v,
                 std::size_t count, const std::string& why);

}  // namespace srpctl::mission
