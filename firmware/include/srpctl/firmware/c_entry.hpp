// The implementation behind a mission's generated C entry point (gaingen: <stem>.h / <stem>.cpp): each
// generated extern "C" function is one call of a template here, so the C API's behaviour is written once
// for every mission and arithmetic. The controller lives in caller-provided storage (the generated
// struct's byte array), constructed in place: no heap, no static state.
//
// Units: `step` takes and returns the stored units of the arithmetic (double, float, or the raw int32 of
// the Q formats of the generated header); `step_si` the mission's units [m, m/s^2] (the boundary
// conversion of ObserverController::step_si); `step_guided` the raw measurement with the guidance arc subtracted
// onboard (guidance.hpp); `estimate` the stored estimate, `estimate_si` it times the
// generated header's kEstimateUnits of the lane.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

#include "srpctl/firmware/c_api.h"
#include "srpctl/firmware/controller.hpp"
#include "srpctl/firmware/guidance.hpp"

namespace srpctl::fw::c_entry {

/// The C type of one stored value: the IEEE type itself, or a Q format's raw int32.
template <typename T>
using Raw = std::conditional_t<is_q_v<T>, std::int32_t, T>;

template <typename T>
constexpr Raw<T> to_raw(T v) {
  if constexpr (is_q_v<T>) {
    return v.raw();
  } else {
    return v;
  }
}
template <typename T>
constexpr T from_raw(Raw<T> r) {
  if constexpr (is_q_v<T>) {
    return T::from_raw(r);
  } else {
    return r;
  }
}

template <const auto& Table>
using ControllerOf = decltype(make_controller(Table));

/// What the caller's storage holds: the controller, and the guidance's state between samples (step_guided).
template <typename Controller>
struct Flight {
  Controller controller;
  GuidanceState guidance;
};

template <typename Controller>
Flight<Controller>& flight(void* storage) {
  return *std::launder(static_cast<Flight<Controller>*>(storage));
}
template <typename Controller>
Controller& object(void* storage) {
  return flight<Controller>(storage).controller;
}
template <typename Controller>
const Controller& object(const void* storage) {
  return std::launder(static_cast<const Flight<Controller>*>(storage))->controller;
}

/// Constructs the controller of Table in `storage` (Bytes bytes, aligned as double, int64 and pointers).
/// 0: ready; 1: the tables fail check_tables (every step then reports tables_rejected).
template <const auto& Table, std::size_t Bytes>
int create(void* storage) {
  using C = ControllerOf<Table>;
  using F = Flight<C>;
  static_assert(sizeof(F) <= Bytes, "c_entry: the generated storage is smaller than the controller");
  constexpr std::size_t kStorageAlign =
      alignof(std::int64_t) > alignof(double) ? alignof(std::int64_t) : alignof(double);
  static_assert(alignof(F) <= kStorageAlign && alignof(F) <= alignof(void*) * 2,
                "c_entry: the controller needs more alignment than the generated storage has");
  ::new (storage) F{C(Table), GuidanceState{}};
  return check_tables(Table) ? 0 : 1;
}

template <typename Controller>
std::uint32_t step(void* storage, const Raw<typename Controller::Measurement>* y, int valid,
                   Raw<typename Controller::Command>* u) {
  using G = typename Controller::GainsType;
  Vec<typename Controller::Measurement, G::kOutputs> y_stored{};
  for (std::size_t i = 0; i < G::kOutputs; ++i) y_stored[i] = from_raw<typename Controller::Measurement>(y[i]);
  Vec<typename Controller::Command, G::kInputs> u_stored{};
  const StepStatus s = object<Controller>(storage).step(y_stored, valid != 0, u_stored);
  for (std::size_t j = 0; j < G::kInputs; ++j) u[j] = to_raw(u_stored[j]);
  return status_word(s);
}

template <typename Controller>
std::uint32_t step_si(void* storage, const double* y, int valid, double* u) {
  using G = typename Controller::GainsType;
  Vec<double, G::kOutputs> y_si{};
  for (std::size_t i = 0; i < G::kOutputs; ++i) y_si[i] = y[i];
  Vec<double, G::kInputs> u_si{};
  const StepStatus s = object<Controller>(storage).step_si(y_si, valid != 0, u_si);
  for (std::size_t j = 0; j < G::kInputs; ++j) u[j] = u_si[j];
  return status_word(s);
}

/// The raw measurement at sample k (guidance.hpp: the absolute position [m], and velocity [m/s] for a full-state
/// measurement), the guidance arc Guidance subtracted onboard (guided_step).
template <typename Controller, const auto& Guidance, std::size_t N>
std::uint32_t step_guided(void* storage, const Vec<double, N>& estimate_unit, std::uint32_t k, const double* measured,
                          int valid, double* u) {
  using G = typename Controller::GainsType;
  Vec<double, G::kOutputs> m{};
  for (std::size_t i = 0; i < G::kOutputs; ++i) m[i] = measured[i];
  Vec<double, G::kInputs> u_si{};
  Flight<Controller>& f = flight<Controller>(storage);
  const StepStatus s = guided_step(f.controller, Guidance, f.guidance, estimate_unit, k, m, valid != 0, u_si);
  for (std::size_t j = 0; j < G::kInputs; ++j) u[j] = u_si[j];
  return status_word(s);
}

/// Forgets the estimate and the last command, and the arc of a retargeting.
template <typename Controller>
void reset(void* storage) {
  Flight<Controller>& f = flight<Controller>(storage);
  f.controller.reset();
  f.guidance = GuidanceState{};
}

template <typename Controller>
void counters(const void* storage, srpctl_step_counters* out) {
  const StepCounters& c = object<Controller>(storage).counters();
  *out = convert_counters<srpctl_step_counters>(c);
}
static_assert(sizeof(srpctl_step_counters) == sizeof(StepCounters), "c_api.h: srpctl_step_counters is StepCounters");

template <typename Controller>
void estimate(const void* storage, Raw<typename Controller::State>* z) {
  const auto& e = object<Controller>(storage).estimate();
  for (std::size_t i = 0; i < Controller::N; ++i) z[i] = to_raw(e[i]);
}

template <typename Controller, std::size_t N>
void estimate_si(const void* storage, const Vec<double, N>& unit, double* z) {
  static_assert(N == Controller::N, "c_entry: one estimate unit per estimate component");
  const auto& e = object<Controller>(storage).estimate();
  for (std::size_t i = 0; i < N; ++i) z[i] = to_double(e[i]) * unit[i];
}

}  // namespace srpctl::fw::c_entry
