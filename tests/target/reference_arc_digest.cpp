// The reference arc (srpctl/firmware/reference_arc.hpp) on a target: self-checks of its statuses and
// identities, then a digest of every output bit (state, status, iteration count) of the same samples in
// double and float. The digests of host, Cortex-M4F, Cortex-M7, AArch64 and RISC-V must be identical
// (tests/target/compare-digests.sh): the arc uses no library elementary function, so they can be.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "runner.hpp"
#include "srpctl/firmware/reference_arc.hpp"

namespace {

namespace fw = srpctl::fw;
using srpctl::target_test::Runner;

constexpr double kMu = 3.986004418e14;  // m^3/s^2

struct ArcCase {
  double r_N[3];
  double v_N[3];
  double duration_s;
};

// leo-cubesat's and the paper's Lambert arcs (v1 from srpctl::astro::solve_lambert, as bits), and two
// conics through periapsis 7000 km (e = 0.7 and e = 1.5, in the plane z = 0), and a strong hyperbola
// (periapsis 1000 km at 40 km/s) whose first guess overflows at late times (the bisection after overflow).
constexpr ArcCase kArcs[] = {
    {{6878137.0, 0.0, 0.0}, {-0x1.c50648739081fp-2, 0x1.278e35021f74ap+12, 0x1.74e5ef1ea046ap+12}, 1800.0},
    {{4292870.0, 8924170.0, 0.0}, {-0x1.55278a4fe5044p+8, 0x1.3b308cc196ed3p+12, 0.0}, 4000.0},
    {{7000e3, 0.0, 0.0}, {0.0, 9838.8497, 0.0}, 20000.0},
    {{7000e3, 0.0, 0.0}, {0.0, 11931.358, 0.0}, 20000.0},
    {{1000e3, 0.0, 0.0}, {0.0, 40000.0, 0.0}, 100000.0},
};

template <typename T>
fw::ReferenceArc<T> make_arc(const ArcCase& c) {
  fw::ReferenceArc<T> arc{};
  arc.mu = static_cast<T>(kMu);
  for (std::size_t i = 0; i < 3; ++i) {
    arc.x0.r_N[i] = static_cast<T>(c.r_N[i]);
    arc.x0.v_N[i] = static_cast<T>(c.v_N[i]);
  }
  arc.duration_s = static_cast<T>(c.duration_s);
  return arc;
}

template <typename T>
void fold(Runner& run, const fw::ArcSample<T>& s) {
  run.digest().add(static_cast<std::uint32_t>(s.status));
  run.digest().add(static_cast<std::uint32_t>(s.iterations));
  for (std::size_t i = 0; i < 3; ++i) {
    run.digest().add(s.x.r_N[i]);
    run.digest().add(s.x.v_N[i]);
  }
}

template <typename T>
bool zero_state(const fw::ArcSample<T>& s) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!(s.x.r_N[i] == T{0} && s.x.v_N[i] == T{0})) return false;
  return true;
}

template <typename T>
void stumpff_cases(Runner& run) {
  run.check(fw::stumpff(T{0}).c == T(0.5), "stumpff: C(0) = 1/2");
  for (int k = -400; k <= 320; ++k) {  // z = k/8 in [-50, 40], exact in float
    const auto cs = fw::stumpff(static_cast<T>(k) * T(0.125));
    run.digest().add(cs.c);
    run.digest().add(cs.s);
  }
}

template <typename T>
void arc_cases(Runner& run) {
  for (const ArcCase& c : kArcs) {
    const auto arc = make_arc<T>(c);
    for (double t = 0.0; t <= c.duration_s; t += 50.0) {
      const auto s = fw::arc_state(arc, static_cast<T>(t));
      run.check(s.status == fw::ArcStatus::kOk, "arc_state: every sample of the arc is given");
      fold(run, s);
      // The deviation from this sample, 10 s on: the epoch form.
      fw::ReferenceArc<T> epoch{arc.mu, s.x, T{60}};
      fold(run, fw::arc_deviation(epoch, T{10}));
    }
  }
}

template <typename T>
void bad_input_cases(Runner& run) {
  const auto good = make_arc<T>(kArcs[0]);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const auto expect = [&run](const fw::ArcSample<T>& s, fw::ArcStatus status, const char* what) {
    run.check(s.status == status && zero_state(s), what);
    fold(run, s);
  };
  auto arc = good;
  arc.x0.r_N = {T{0}, T{0}, T{0}};
  expect(fw::arc_state(arc, T{10}), fw::ArcStatus::kInvalidArc, "arc_state: r0 = 0 is an invalid arc");
  arc = good;
  arc.x0.v_N[1] = nan;
  expect(fw::arc_state(arc, T{10}), fw::ArcStatus::kInvalidArc, "arc_state: a NaN state is an invalid arc");
  arc = good;
  arc.mu = T{-1};
  expect(fw::arc_state(arc, T{10}), fw::ArcStatus::kInvalidArc, "arc_state: mu < 0 is an invalid arc");
  expect(fw::arc_state(good, T{-1}), fw::ArcStatus::kTimeOutsideArc, "arc_state: t < 0 is outside the arc");
  expect(fw::arc_state(good, T{1801}), fw::ArcStatus::kTimeOutsideArc, "arc_state: t > duration is outside");
  expect(fw::arc_state(good, nan), fw::ArcStatus::kTimeOutsideArc, "arc_state: t = NaN is outside the arc");
  expect(fw::arc_state(good, T{900}, 1), fw::ArcStatus::kNotConverged, "arc_state: one iteration is too few");
}

}  // namespace

int main() {
  Runner run("reference_arc");
  stumpff_cases<double>(run);
  stumpff_cases<float>(run);
  arc_cases<double>(run);
  arc_cases<float>(run);
  bad_input_cases<double>(run);
  bad_input_cases<float>(run);
  return run.finish();
}
