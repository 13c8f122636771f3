// Every firmware operation, instantiated for every arithmetic, with inputs the compiler cannot see
// through. Linked without C runtime start-up and with heap and exception symbols forbidden
// (cmake/SrpctlTargets.cmake, srpctl_heap_free_link_check): if any of it pulls in malloc,
// operator new or the exception runtime, this link fails. The program is linked, never run.
#include <cstddef>
#include <cstdint>
#include <srpctl/gains/paper.hpp>

#include "srpctl/firmware/controller.hpp"
#include "srpctl/firmware/linalg.hpp"
#include "srpctl/firmware/reference_arc.hpp"

namespace {

using srpctl::fw::Q;
using srpctl::fw::Vec;

// The scalar arithmetic and the saturation (linalg.hpp) for one set of formats.
template <typename TM, typename TX, typename TY>
std::uint32_t exercise(const volatile std::uint8_t* seed) {
  Vec<TY, 6> r{};
  Vec<TY, 6> lo{};
  Vec<TY, 6> hi{};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto m = srpctl::fw::from_double<TM>(static_cast<double>(seed[i]));
    const auto x = srpctl::fw::from_double<TX>(static_cast<double>(seed[i + 6]));
    r[i] = srpctl::fw::multiply<TY>(m, x);
    lo[i] = srpctl::fw::from_double<TY>(-static_cast<double>(seed[i + 12]));
    hi[i] = srpctl::fw::from_double<TY>(static_cast<double>(seed[i + 18]));
  }
  std::uint32_t mask = srpctl::fw::saturate(r, lo, hi);
  mask ^= srpctl::fw::to_double(r[0] + r[1] - r[2]) > 0.0 ? 1u : 0u;
  return mask;
}

// The observer/controller step of the paper mission's generated tables, in one arithmetic.
template <typename Table>
std::uint32_t exercise_step(const Table& table, const volatile std::uint8_t* seed) {
  auto controller = srpctl::fw::make_controller(table);
  srpctl::fw::Vec<double, 2> u{};
  const auto status =
      controller.step_si(srpctl::fw::Vec<double, 2>{static_cast<double>(seed[0]), 0.0}, seed[1] != 0, u);
  controller.reset();
  return status.saturated + static_cast<std::uint32_t>(u[0] > 0.0) + controller.counters().steps;
}

// A reference-arc sample (reference_arc.hpp) in one scalar.
template <typename T>
std::uint32_t exercise_arc(const volatile std::uint8_t* seed) {
  srpctl::fw::ReferenceArc<T> arc{};
  arc.mu = static_cast<T>(seed[0]);
  arc.x0.r_N[0] = static_cast<T>(seed[1]);
  arc.x0.v_N[1] = static_cast<T>(seed[2]);
  arc.duration_s = static_cast<T>(seed[3]);
  const auto s = srpctl::fw::arc_state(arc, static_cast<T>(seed[4]));
  return static_cast<std::uint32_t>(s.status) + static_cast<std::uint32_t>(s.x.r_N[0] > T{0});
}

volatile std::uint8_t g_seed[64];
volatile std::uint32_t g_sink;

}  // namespace

extern "C" [[noreturn]] void srpctl_link_check_entry() {
  g_sink = exercise<float, float, float>(g_seed) + exercise<double, double, double>(g_seed) +
           exercise<Q<31>, Q<31>, Q<31>>(g_seed) + exercise<Q<28>, Q<20>, Q<20>>(g_seed) +
           exercise_step(srpctl::gains::paper::kFloat, g_seed) + exercise_step(srpctl::gains::paper::kDouble, g_seed) +
           exercise_step(srpctl::gains::paper::kQ31, g_seed) + exercise_arc<float>(g_seed) +
           exercise_arc<double>(g_seed);
  for (;;) {
  }
}
