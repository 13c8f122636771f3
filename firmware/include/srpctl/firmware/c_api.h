/* The parts of the generated C entry points (gaingen design: <stem>.h) that are the same for every
 * mission: the step counters and the status word's encoding. C99 and C++; no other dependency.
 *
 * Status word (returned by every *_step and *_step_si; docs/firmware.md):
 *   bits 0-7   rejection: 0 none, 1 flagged invalid, 2 not finite, 3 out of range, 4 innovation gate,
 *              5 no reference (the onboard reference arc gave no sample)
 *   bits 8-15  saturation mask: bit 8 + j set when command axis j was limited this step
 *   bit 16     degraded (Gains::degraded_after or more consecutive rejections)
 *   bit 17     the measurement was used (initialised or corrected the estimate)
 *   bit 18     an estimate exists
 *   bit 19     the command was scaled down to the norm limit
 *   bit 20     the tables were refused (no estimate, command zero)
 *   bit 21     range exceeded: a sum of the step saturated (q31 only; never set for double and float)
 *   other bits 0. */
#ifndef SRPCTL_FIRMWARE_C_API_H
#define SRPCTL_FIRMWARE_C_API_H

#include <stdint.h>

/* The generated entry points are exported from a shared object even when it is built with hidden
 * visibility, which keeps everything else (the tables and the step's instances, the same names in every
 * mission's module) private to each module. */
#if defined(__GNUC__)
#define SRPCTL_API __attribute__((visibility("default")))
#else
#define SRPCTL_API
#endif

#define SRPCTL_STATUS_REJECTION(word) ((uint32_t)(word)&0xFFu)
#define SRPCTL_STATUS_SATURATION(word) (((uint32_t)(word) >> 8) & 0xFFu)
#define SRPCTL_STATUS_DEGRADED (1u << 16)
#define SRPCTL_STATUS_MEASUREMENT_USED (1u << 17)
#define SRPCTL_STATUS_INITIALIZED (1u << 18)
#define SRPCTL_STATUS_NORM_LIMITED (1u << 19)
#define SRPCTL_STATUS_TABLES_REJECTED (1u << 20)
#define SRPCTL_STATUS_RANGE_EXCEEDED (1u << 21)

#define SRPCTL_REJECTION_NONE 0u
#define SRPCTL_REJECTION_FLAGGED_INVALID 1u
#define SRPCTL_REJECTION_NOT_FINITE 2u
#define SRPCTL_REJECTION_OUT_OF_RANGE 3u
#define SRPCTL_REJECTION_INNOVATION_GATE 4u
#define SRPCTL_REJECTION_NO_REFERENCE 5u

/* Counts since create (reset keeps them and counts itself): fw::StepCounters, field for field. */
typedef struct srpctl_step_counters {
  uint32_t steps;
  uint32_t measurements_used;
  uint32_t flagged_invalid;
  uint32_t not_finite;
  uint32_t out_of_range;
  uint32_t innovation_gate;
  uint32_t saturated_steps;
  uint32_t norm_limited_steps;
  uint32_t degraded_entries;
  uint32_t consecutive_rejections;
  uint32_t resets;
  /* steps in which a sum saturated (bit 21), by the class of its result: */
  uint32_t estimate_range_steps;   /* the estimate (prediction, correction, initialisation) */
  uint32_t innovation_range_steps; /* the innovation y - C zbar */
  uint32_t command_range_steps;    /* the command -K z before the per-axis limits */
  uint32_t no_reference;           /* measurements not used: the onboard reference gave no sample */
  uint32_t retargets;              /* the guidance arc solved again onboard (Lambert) and replaced */
  uint32_t retarget_failures;      /* a retargeting attempted and not possible: the old arc kept */
} srpctl_step_counters;

/* What a mission's firmware carries, for tools that load it (hostsim) and for telemetry. */
typedef struct srpctl_mission_info {
  const char* name;          /* [mission] name */
  const char* tables_sha256; /* SHA-256 of the emitted tables (64 hex digits): what the firmware flies */
  const char* generator;     /* the gaingen version that emitted it */
  uint32_t plant_states, disturbance_states, inputs, outputs;
  uint32_t arithmetic_mask; /* bit 0 double, bit 1 float, bit 2 q31 */
  uint32_t storage_bytes;   /* sizeof a controller struct (every arithmetic's is the same size) */
} srpctl_mission_info;

#endif /* SRPCTL_FIRMWARE_C_API_H */
