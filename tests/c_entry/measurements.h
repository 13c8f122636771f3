/* The measurement sequence both programs of the C entry test feed the step (C99 and C++, so that the C
 * program and its C++ reference see the same bits): uniform readings in [-amplitude, amplitude] from a
 * 64-bit linear congruential generator (Knuth's MMIX constants), with a NaN, an infinity, a flagged
 * dropout and an outlier at fixed steps, so the rejection paths are compared too. */
#ifndef SRPCTL_TESTS_C_ENTRY_MEASUREMENTS_H
#define SRPCTL_TESTS_C_ENTRY_MEASUREMENTS_H

#include <stdint.h>
#include <string.h>

typedef struct srpctl_test_sequence {
  uint64_t state;
} srpctl_test_sequence;

static inline double srpctl_test_from_bits(uint64_t bits) {
  double d;
  memcpy(&d, &bits, sizeof d);
  return d;
}

static inline uint64_t srpctl_test_bits(double d) {
  uint64_t bits;
  memcpy(&bits, &d, sizeof bits);
  return bits;
}

/* Fills y[0..n) for step k; returns the valid flag. */
static inline int srpctl_test_measure(srpctl_test_sequence* s, uint32_t k, double amplitude, double* y, uint32_t n) {
  uint32_t i;
  for (i = 0; i < n; ++i) {
    s->state = s->state * 6364136223846793005ull + 1442695040888963407ull;
    /* the top 53 bits as a double in [0, 1), then [-1, 1) */
    y[i] = amplitude * ((double)(s->state >> 11) * (1.0 / 9007199254740992.0) * 2.0 - 1.0);
  }
  if (k % 37u == 5u) y[0] = srpctl_test_from_bits(0x7FF8000000000000ull);     /* NaN */
  if (k % 41u == 9u) y[n - 1] = srpctl_test_from_bits(0xFFF0000000000000ull); /* -infinity */
  if (k % 53u == 17u) y[0] = 1e30;                                            /* an outlier beyond every range */
  return k % 29u == 13u ? 0 : 1;                                              /* a flagged dropout */
}

#endif /* SRPCTL_TESTS_C_ENTRY_MEASUREMENTS_H */
