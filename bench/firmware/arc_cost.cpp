// Cost of one reference-arc sample (srpctl/firmware/reference_arc.hpp) on a bare-metal target:
// SRPCTL_SAMPLES samples in one scalar (SRPCTL_SCALAR, double or float). Built for 0 and for 100 samples;
// the difference of the two runs' executed-instruction counts (count-arc-instructions.sh, QEMU
// single-step trace) divided by 100 is the instructions per sample, start-up in neither.
//   double: arc_state on leo-cubesat's Lambert arc at t = 900 + k ms (3 Newton iterations, the
//           quartering of z = 1.0: 4 quarterings);
//   float:  arc_deviation from an epoch of that arc, 10 s + k ms after it (the epoch form).
#include "srpctl/firmware/reference_arc.hpp"

namespace {

namespace fw = srpctl::fw;
using Scalar = SRPCTL_SCALAR;

volatile int g_samples = SRPCTL_SAMPLES;
volatile Scalar g_sink;

// The arc in RAM, hidden from the optimiser so that nothing is folded at compile time.
fw::ReferenceArc<Scalar> g_arc{
    Scalar(3.986004418e14),
    {{Scalar(6878137.0), Scalar(0), Scalar(0)},
     {Scalar(-0x1.c50648739081fp-2), Scalar(0x1.278e35021f74ap+12), Scalar(0x1.74e5ef1ea046ap+12)}},
    Scalar(1800)};

__attribute__((noinline)) fw::ArcSample<Scalar> sample_once(const fw::ReferenceArc<Scalar>& arc, Scalar t) {
  if constexpr (sizeof(Scalar) == 8) {
    return fw::arc_state(arc, t);
  } else {
    return fw::arc_deviation(arc, t);
  }
}

}  // namespace

int main() {
  const fw::ReferenceArc<Scalar>* arc = &g_arc;
  asm volatile("" : "+r"(arc));
  const Scalar t0 = sizeof(Scalar) == 8 ? Scalar(900) : Scalar(10);
  for (int k = 0; k < g_samples; ++k) {
    const auto s = sample_once(*arc, t0 + static_cast<Scalar>(k) * Scalar(0.001));
    g_sink = s.x.r_N[0];
  }
  return 0;
}
