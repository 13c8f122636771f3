// Cost of one Lambert solve (srpctl/firmware/lambert.hpp) on a bare-metal target: SRPCTL_SOLVES solves of
// leo-cubesat's transfer (missions/leo-cubesat.toml: (6878137, 0, 0) m to (-2813918, 3899126, 4919472) m in
// 1800 + k ms; 6 evaluations of F each). Built for 0 and for 100 solves; the difference of the two runs'
// executed-instruction counts (count-lambert-instructions.sh, QEMU single-step trace) divided by 100 is the
// instructions per solve, start-up in neither. The 0-solve image does not contain the solver at all, so the
// difference of the two images' text is the flash the solver adds (its soft-float routines on Cortex-M4F too).
#include "srpctl/firmware/lambert.hpp"

namespace {

namespace fw = srpctl::fw;

volatile int g_solves = SRPCTL_SOLVES;
volatile double g_sink;

// The problem in RAM, hidden from the optimiser so that nothing is folded at compile time.
fw::LambertProblem g_problem{
    3.986004418e14, {6878137.0, 0.0, 0.0}, {-2813918.0, 3899126.0, 4919472.0}, 1800.0, 0, fw::LambertBranch::kNone,
    false};

#if SRPCTL_SOLVES > 0
__attribute__((noinline)) fw::LambertSolution solve_once(const fw::LambertProblem& problem, double dt_s) {
  fw::LambertProblem p = problem;
  p.tof_s = p.tof_s + dt_s;
  return fw::solve_lambert(p);
}
#endif

}  // namespace

int main() {
  const fw::LambertProblem* problem = &g_problem;
  asm volatile("" : "+r"(problem));
  for (int k = 0; k < g_solves; ++k) {
#if SRPCTL_SOLVES > 0
    const auto s = solve_once(*problem, static_cast<double>(k) * 0.001);
    g_sink = s.v1_N[0];
#else
    g_sink = problem->tof_s;
#endif
  }
  return 0;
}
