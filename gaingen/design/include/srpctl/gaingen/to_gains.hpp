// fw::Gains at run time from stored_tables (stored_tables.hpp), and table equality: both member by member
// through fw::for_each_field, the one list of fw::Gains' members, whose completeness is checked here at
// compile time (a member added to fw::Gains and not to that list does not compile). The tables equal the
// constexpr aggregates gaingen emits into gains.hpp bit for bit (tests/host/gaingen/to_gains_test.cpp).
// Throws std::invalid_argument when a field's name, shape or Q format differs from the table type's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "srpctl/firmware/gains.hpp"
#include "srpctl/firmware/scalar.hpp"
#include "srpctl/gaingen/stored_tables.hpp"

namespace srpctl::gaingen {

namespace detail {

// The number of members of an aggregate: the most AnyField initializers T{...} accepts (each converts to
// any member type, so it initializes one whole member).
struct AnyField {
  template <typename T>
  constexpr operator T() const noexcept {
    return T{};
  }
};
// Fewer initializers than members is the question asked here, which Clang's -Wmissing-field-initializers
// would flag.
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wmissing-field-initializers"
#endif
template <typename T, typename... A>
constexpr auto can_brace_init(int) -> decltype(T{std::declval<A>()...}, true) {
  return true;
}
#if defined(__clang__)
#pragma clang diagnostic pop
#endif
template <typename T, typename... A>
constexpr bool can_brace_init(...) {
  return false;
}
template <typename T, typename... A>
constexpr std::size_t aggregate_fields() {
  if constexpr (can_brace_init<T, A..., AnyField>(0)) {
    return aggregate_fields<T, A..., AnyField>();
  } else {
    return sizeof...(A);
  }
}

template <typename G>
constexpr std::size_t listed_fields() {
  G g{};
  std::size_t n = 0;
  fw::for_each_field([&n](const char*, auto&) { ++n; }, g);
  return n;
}

template <typename T>
T value_of(double v, int frac_bits, const std::string& name) {
  if constexpr (fw::is_q_v<T>) {
    if (frac_bits != T::kFracBits)
      throw std::invalid_argument("to_gains: " + name + " is Q" + std::to_string(frac_bits) + " in the design, Q" +
                                  std::to_string(T::kFracBits) + " in the table type");
    return T::from_raw(static_cast<std::int32_t>(v));
  } else {
    return static_cast<T>(v);  // float lanes: the double rounded to nearest, as the emitted "%af" literal
  }
}

template <typename T, std::size_t R, std::size_t C>
void assign(fw::Mat<T, R, C>& out, const StoredField& f) {
  if (f.value.rows() != static_cast<Eigen::Index>(R) || f.value.cols() != static_cast<Eigen::Index>(C))
    throw std::invalid_argument("to_gains: " + f.name + " is " + std::to_string(f.value.rows()) + "x" +
                                std::to_string(f.value.cols()) + ", the table " + std::to_string(R) + "x" +
                                std::to_string(C));
  for (std::size_t r = 0; r < R; ++r)
    for (std::size_t c = 0; c < C; ++c)
      out[r][c] = value_of<T>(f.value(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)), f.frac_bits, f.name);
}
template <typename T, std::size_t N>
void assign(fw::Vec<T, N>& out, const StoredField& f) {
  if (f.value.rows() != static_cast<Eigen::Index>(N) || f.value.cols() != 1)
    throw std::invalid_argument("to_gains: " + f.name + " has " + std::to_string(f.value.size()) +
                                " entries, the table " + std::to_string(N));
  for (std::size_t i = 0; i < N; ++i)
    out[i] = value_of<T>(f.value(static_cast<Eigen::Index>(i), 0), f.frac_bits, f.name);
}
inline void assign(bool& out, const StoredField& f) { out = f.value(0, 0) != 0.0; }
inline void assign(std::uint32_t& out, const StoredField& f) { out = static_cast<std::uint32_t>(f.value(0, 0)); }
template <typename T>
std::enable_if_t<fw::is_scalar_v<T>> assign(T& out, const StoredField& f) {
  out = value_of<T>(f.value(0, 0), f.frac_bits, f.name);
}

template <typename T>
bool same(const T& a, const T& b) {
  if constexpr (fw::is_q_v<T>) {
    return a.raw() == b.raw();
  } else if constexpr (std::is_floating_point_v<T>) {
    return std::memcmp(&a, &b, sizeof a) == 0;  // bits: -0 differs from +0, a NaN equals itself
  } else if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::uint32_t>) {
    return a == b;
  } else {
    for (std::size_t i = 0; i < std::size(a); ++i)
      if (!same(a[i], b[i])) return false;
    return true;
  }
}

}  // namespace detail

/// The tables of `t` as fw::Gains G (its arithmetic and dimensions must be t's).
template <typename G>
G to_gains(const StoredTables& t) {
  static_assert(detail::listed_fields<G>() == detail::aggregate_fields<G>(),
                "fw::for_each_field does not list every member of fw::Gains");
  G g{};
  std::size_t i = 0;
  fw::for_each_field(
      [&](const char* name, auto& member) {
        if (i >= t.fields.size() || t.fields[i].name != name)
          throw std::invalid_argument(std::string("to_gains: member ") + std::to_string(i) + " of fw::Gains is " +
                                      name + ", of the stored tables " +
                                      (i < t.fields.size() ? t.fields[i].name : "missing"));
        detail::assign(member, t.fields[i++]);
      },
      g);
  if (i != t.fields.size()) throw std::invalid_argument("to_gains: the stored tables have members fw::Gains lacks");
  return g;
}

/// True when every member of a and b has the same bits.
template <typename G>
bool same_tables(const G& a, const G& b) {
  static_assert(detail::listed_fields<G>() == detail::aggregate_fields<G>(),
                "fw::for_each_field does not list every member of fw::Gains");
  bool equal = true;
  fw::for_each_field([&equal](const char*, const auto& x, const auto& y) { equal = equal && detail::same(x, y); }, a,
                     b);
  return equal;
}

}  // namespace srpctl::gaingen
