/* The C flight loop of the example, C99 against the generated C entry point <srpctl/gains/my_sat.h>: for
 * each arithmetic, a controller in static storage (no heap), 300 steps of relative-GNSS readings of a
 * deputy drifting back to its station, one NaN reading at step 50 and a dropout flagged at step 80, as
 * flight software meets them. Exit 0 when the step initialises on the first reading, rejects the NaN as
 * not finite and the dropout as flagged, uses every other reading, keeps every command finite and within
 * the thruster's limit, and its counters agree; 1 otherwise. */
#include <stdint.h>

#include "srpctl/gains/my_sat.h"
#include "srpctl/platform/console.h"

#define NY SRPCTL_MY_SAT_OUTPUTS
#define NU SRPCTL_MY_SAT_INPUTS
#define STEPS 300u
/* m/s^2: [actuators] max_acceleration of my-sat.toml, widened by a float's rounding: the float lane
 * stores the limit as the float nearest 5e-4, which is 2.4e-11 above it. */
#define MAX_ACCELERATION (5.0e-4 * (1.0 + 1.2e-7))

static srpctl_my_sat_double double_controller;
static srpctl_my_sat_float float_controller;
static srpctl_my_sat_q31 q31_controller;

static void print(const char* text) {
  size_t n = 0;
  while (text[n] != '\0') ++n;
  srpctl_console_write(text, n);
}

/* The reading at step k: 3 m, -4 m, 1.5 m off station, decaying by 1 % a step; NaN at step 50. */
static void reading(uint32_t k, double y[NY]) {
  static const double start[3] = {3.0, -4.0, 1.5};
  double decay = 1.0;
  uint32_t i;
  for (i = 0; i < k; ++i) decay *= 0.99;
  for (i = 0; i < NY; ++i) y[i] = start[i % 3] * decay;
  if (k == 50u) {
    volatile double zero = 0.0;
    y[0] = zero / zero;
  }
}

typedef uint32_t (*step_fn)(void* controller, const double* y, int valid, double* u);
typedef void (*counters_fn)(const void* controller, srpctl_step_counters* counters);

static uint32_t step_double(void* c, const double* y, int valid, double* u) {
  return srpctl_my_sat_double_step_si(c, y, valid, u);
}
static uint32_t step_float(void* c, const double* y, int valid, double* u) {
  return srpctl_my_sat_float_step_si(c, y, valid, u);
}
static uint32_t step_q31(void* c, const double* y, int valid, double* u) {
  return srpctl_my_sat_q31_step_si(c, y, valid, u);
}
static void counters_double(const void* c, srpctl_step_counters* n) { srpctl_my_sat_double_counters(c, n); }
static void counters_float(const void* c, srpctl_step_counters* n) { srpctl_my_sat_float_counters(c, n); }
static void counters_q31(const void* c, srpctl_step_counters* n) { srpctl_my_sat_q31_counters(c, n); }

static int fly(const char* name, void* controller, step_fn step, counters_fn counters) {
  double y[NY], u[NU];
  srpctl_step_counters n;
  uint32_t k, j;
  int ok = 1;
  for (k = 0; k < STEPS; ++k) {
    const int valid = k == 80u ? 0 : 1;
    uint32_t status;
    reading(k, y);
    status = step(controller, y, valid, u);
    if (status & SRPCTL_STATUS_TABLES_REJECTED) ok = 0;
    if (k == 50u && SRPCTL_STATUS_REJECTION(status) != SRPCTL_REJECTION_NOT_FINITE) ok = 0;
    if (k == 80u && SRPCTL_STATUS_REJECTION(status) != SRPCTL_REJECTION_FLAGGED_INVALID) ok = 0;
    if (k != 50u && k != 80u && !(status & SRPCTL_STATUS_MEASUREMENT_USED)) ok = 0;
    if (!(status & SRPCTL_STATUS_INITIALIZED)) ok = 0;
    for (j = 0; j < NU; ++j)
      if (!(u[j] >= -MAX_ACCELERATION && u[j] <= MAX_ACCELERATION)) ok = 0; /* also false for NaN */
  }
  counters(controller, &n);
  if (n.steps != STEPS || n.not_finite != 1u || n.flagged_invalid != 1u || n.measurements_used != STEPS - 2u) ok = 0;
  print("flight_c: ");
  print(name);
  print(ok ? ": readings used, NaN and dropout rejected, commands within limits\n" : ": FAILED\n");
  return ok;
}

int main(void) {
  const srpctl_mission_info* info = srpctl_my_sat_info();
  int ok = info->arithmetic_mask == 7u;
  print("flight_c: mission ");
  print(info->name);
  print(", tables ");
  print(info->tables_sha256);
  print("\n");
  ok = srpctl_my_sat_double_create(&double_controller) == 0 && ok;
  ok = srpctl_my_sat_float_create(&float_controller) == 0 && ok;
  ok = srpctl_my_sat_q31_create(&q31_controller) == 0 && ok;
  ok = fly("double", &double_controller, step_double, counters_double) && ok;
  ok = fly("float", &float_controller, step_float, counters_float) && ok;
  ok = fly("q31", &q31_controller, step_q31, counters_q31) && ok;
  return ok ? 0 : 1;
}
