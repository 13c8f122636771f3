// The arithmetics a mission's firmware carries, as one compile-time list: the generated header names its
// emitted tables once (`using Lanes = fw::Lanes<kDouble, kFloat, kQ31>;`, only those the mission asks
// for), and programs that serve every arithmetic (the HIL peer, replay) build one controller per lane and
// pick one by its Arithmetic, with no preprocessor conditions on which tables exist.
// No heap: the controllers live in a std::tuple held by the caller.
#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

#include "srpctl/firmware/controller.hpp"

namespace srpctl::fw {

/// The arithmetics, numbered as the HIL link's Arith (docs/protocol.md) and the C entry point's lanes.
enum class Arithmetic : std::uint8_t { kDouble = 0, kFloat = 1, kQ31 = 2 };

inline constexpr std::size_t kArithmeticCount = 3;

/// The name the CLIs, traces and design.json use ("double", "float", "q31").
constexpr const char* name(Arithmetic a) {
  switch (a) {
    case Arithmetic::kDouble:
      return "double";
    case Arithmetic::kFloat:
      return "float";
    case Arithmetic::kQ31:
      return "q31";
  }
  return "?";
}

/// The arithmetic of a table's Formats: IEEE double or float, else fixed point (q31).
template <typename Formats>
constexpr Arithmetic arithmetic_of() {
  using C = typename Formats::Command;
  if constexpr (std::is_same_v<C, double>) {
    return Arithmetic::kDouble;
  } else if constexpr (std::is_same_v<C, float>) {
    return Arithmetic::kFloat;
  } else {
    static_assert(is_q_v<C>, "arithmetic_of: Formats::Command is neither IEEE nor Q");
    return Arithmetic::kQ31;
  }
}

/// The emitted tables of one mission, each a constexpr fw::Gains of static storage duration.
template <const auto&... Tables>
struct Lanes {
  static_assert(sizeof...(Tables) >= 1, "Lanes: a mission emits at least one arithmetic");
  using Controllers = std::tuple<decltype(make_controller(Tables))...>;
  static constexpr std::size_t kCount = sizeof...(Tables);
  static constexpr Arithmetic kArithmetics[kCount] = {arithmetic_of<typename std::decay_t<decltype(Tables)>::Fmt>()...};
  /// Bit a set for each arithmetic a present (the HIL link's arith_mask).
  static constexpr std::uint8_t kMask = static_cast<std::uint8_t>(
      ((1u << static_cast<unsigned>(arithmetic_of<typename std::decay_t<decltype(Tables)>::Fmt>())) | ...));

  /// Fresh controllers, one per lane, in list order.
  static constexpr Controllers make() { return Controllers{make_controller(Tables)...}; }

  static constexpr bool has(Arithmetic a) { return (kMask & (1u << static_cast<unsigned>(a))) != 0; }

  /// f(arithmetic, controller) for every lane, in list order.
  template <typename F>
  static void for_each(Controllers& c, F&& f) {
    for_each_impl(c, f, std::make_index_sequence<kCount>{});
  }

  /// f(controller) for the lane of arithmetic a; false (f not called) when the mission has no such lane.
  template <typename F>
  static bool with(Arithmetic a, Controllers& c, F&& f) {
    return with_impl(a, c, f, std::make_index_sequence<kCount>{});
  }

 private:
  template <typename F, std::size_t... I>
  static void for_each_impl(Controllers& c, F& f, std::index_sequence<I...>) {
    (f(kArithmetics[I], std::get<I>(c)), ...);
  }
  template <typename F, std::size_t... I>
  static bool with_impl(Arithmetic a, Controllers& c, F& f, std::index_sequence<I...>) {
    return ((kArithmetics[I] == a ? (f(std::get<I>(c)), true) : false) || ...);
  }
};

}  // namespace srpctl::fw
