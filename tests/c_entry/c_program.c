/* The C entry point from C99 (gaingen's <srpctl/gains/NAME.h>): every lane of the mission flies the same
 * measurement sequence (measurements.h) through create, step_si, estimate_si, a reset and the counters,
 * and prints every command, estimate and status bit. cpp_reference.cpp prints the same from the C++
 * step; the test (CMakeLists.txt) requires the two outputs to be identical, on the host and on the
 * Cortex-M4F. Compiled with -std=c99 -pedantic -Werror. Built per mission: SRPCTL_TEST_HEADER names the
 * header, SRPCTL_TEST_PREFIX the functions' prefix (srpctl_NAME_), SRPCTL_TEST_MACRO the macros' (SRPCTL_NAME). */
#include <stdint.h>

#include SRPCTL_TEST_HEADER
#include "measurements.h"
#include "srpctl/platform/console.h"

#define CAT_(a, b) a##b
#define CAT(a, b) CAT_(a, b)
#define FN(lane, f) CAT(CAT(SRPCTL_TEST_PREFIX, lane), f)
#define NY CAT(SRPCTL_TEST_MACRO, _OUTPUTS)
#define NU CAT(SRPCTL_TEST_MACRO, _INPUTS)
#define NZ CAT(SRPCTL_TEST_MACRO, _STATES)
#define STEPS 240u

static void print(const char* text) {
  size_t n = 0;
  while (text[n] != '\0') ++n;
  srpctl_console_write(text, n);
}

static void print_hex(uint64_t v, int digits) {
  char out[16];
  int i;
  for (i = digits - 1; i >= 0; --i) {
    out[i] = "0123456789abcdef"[v & 0xFu];
    v >>= 4;
  }
  srpctl_console_write(out, (size_t)digits);
}

static void print_u32(uint32_t v) {
  char out[10];
  size_t n = 0;
  do {
    out[sizeof out - 1 - n] = (char)('0' + (int)(v % 10u));
    v /= 10u;
    ++n;
  } while (v != 0u);
  srpctl_console_write(out + sizeof out - n, n);
}

static void print_step(const char* lane, uint32_t k, uint32_t status, const double* u, const double* z) {
  uint32_t j;
  print(lane);
  print(" ");
  print_u32(k);
  print(" ");
  print_hex(status, 16);
  for (j = 0; j < NU; ++j) {
    print(" ");
    print_hex(srpctl_test_bits(u[j]), 16);
  }
  for (j = 0; j < NZ; ++j) {
    print(" ");
    print_hex(srpctl_test_bits(z[j]), 16);
  }
  print("\n");
}

static void print_counters(const char* lane, const srpctl_step_counters* c) {
  const uint32_t values[17] = {c->steps,
                               c->measurements_used,
                               c->flagged_invalid,
                               c->not_finite,
                               c->out_of_range,
                               c->innovation_gate,
                               c->saturated_steps,
                               c->norm_limited_steps,
                               c->degraded_entries,
                               c->consecutive_rejections,
                               c->resets,
                               c->estimate_range_steps,
                               c->innovation_range_steps,
                               c->command_range_steps,
                               c->no_reference,
                               c->retargets,
                               c->retarget_failures};
  int i;
  print("n ");
  print(lane);
  for (i = 0; i < 17; ++i) {
    print(" ");
    print_u32(values[i]);
  }
  print("\n");
}

/* One lane: STEPS steps, a reset halfway. */
#define RUN_LANE(lane)                                                       \
  static int run_##lane(double amplitude) {                                  \
    CAT(SRPCTL_TEST_PREFIX, lane) controller;                                \
    srpctl_test_sequence sequence = {0x5EEDull};                             \
    srpctl_step_counters counters;                                           \
    double y[NY], u[NU], z[NZ];                                              \
    uint32_t k;                                                              \
    if (FN(lane, _create)(&controller) != 0) return 1;                       \
    for (k = 0; k < STEPS; ++k) {                                            \
      const int valid = srpctl_test_measure(&sequence, k, amplitude, y, NY); \
      const uint32_t status = FN(lane, _step_si)(&controller, y, valid, u);  \
      FN(lane, _estimate_si)(&controller, z);                                \
      print_step(#lane, k, status, u, z);                                    \
      if (k == STEPS / 2u) FN(lane, _reset)(&controller);                    \
    }                                                                        \
    FN(lane, _counters)(&controller, &counters);                             \
    print_counters(#lane, &counters);                                        \
    return 0;                                                                \
  }

RUN_LANE(double)
RUN_LANE(float)
RUN_LANE(q31)

int main(void) {
  const srpctl_mission_info* info = CAT(SRPCTL_TEST_PREFIX, info)();
  int failed = 0;
  print("mission ");
  print(info->name);
  print(" tables ");
  print(info->tables_sha256);
  print("\n");
  failed |= run_double(SRPCTL_TEST_AMPLITUDE);
  failed |= run_float(SRPCTL_TEST_AMPLITUDE);
  failed |= run_q31(SRPCTL_TEST_AMPLITUDE);
  return failed;
}
