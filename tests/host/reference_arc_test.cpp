// The firmware's reference arc (srpctl/firmware/reference_arc.hpp) against hostsim's universal-variable
// Kepler (srpctl::astro::propagate_kepler, itself tested against orbital elements in tests/host/astro),
// its Stumpff functions against the 160-digit series of tests/reference/firmware/make_stumpff_reference.py,
// its square root against the correctly rounded std::sqrt, and its statuses on input it cannot serve.
#include "srpctl/firmware/reference_arc.hpp"

#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/lambert.hpp"

namespace {

namespace fw = srpctl::fw;
namespace astro = srpctl::astro;

constexpr double kMu = 3.986004418e14;  // m^3/s^2, missions/leo-cubesat.toml and missions/paper.toml

struct StumpffReference {
  double z;
  long double c;
  long double s;
};
const StumpffReference kStumpffReference[] = {
#include "stumpff_reference.inc"
};

template <typename T>
fw::ReferenceArc<T> make_arc(const astro::CartesianState& x0, double duration_s) {
  fw::ReferenceArc<T> arc{};
  arc.mu = static_cast<T>(kMu);
  for (int i = 0; i < 3; ++i) {
    arc.x0.r_N[static_cast<std::size_t>(i)] = static_cast<T>(x0.r_N[i]);
    arc.x0.v_N[static_cast<std::size_t>(i)] = static_cast<T>(x0.v_N[i]);
  }
  arc.duration_s = static_cast<T>(duration_s);
  return arc;
}

template <typename T>
astro::CartesianState to_astro(const fw::ArcState<T>& x) {
  astro::CartesianState s;
  for (int i = 0; i < 3; ++i) {
    s.r_N[i] = static_cast<double>(x.r_N[static_cast<std::size_t>(i)]);
    s.v_N[i] = static_cast<double>(x.v_N[static_cast<std::size_t>(i)]);
  }
  return s;
}

// The largest errors over an arc sampled every 10 s, against propagate_kepler.
struct ArcErrors {
  double double_r_m = 0, double_v_mps = 0;        // double, from the arc's start
  double float_r_m = 0, float_v_mps = 0;          // float, from the arc's start
  double epoch_r_m = 0, epoch_v_mps = 0;          // float from the latest 60 s epoch, the state
  double deviation_r_m = 0, deviation_v_mps = 0;  // the same, the deviation from the float epoch alone
  int most_iterations = 0;
};

constexpr double kEpochSpacing_s = 60.0;

ArcErrors arc_errors(const astro::CartesianState& x0, double duration_s) {
  ArcErrors e;
  const auto arc_d = make_arc<double>(x0, duration_s);
  const auto arc_f = make_arc<float>(x0, duration_s);
  for (double t = 0.0; t <= duration_s; t += 10.0) {
    const astro::CartesianState truth = astro::propagate_kepler(kMu, x0, t);
    const auto d = fw::arc_state(arc_d, t);
    REQUIRE(d.status == fw::ArcStatus::kOk);
    e.most_iterations = std::max(e.most_iterations, d.iterations);
    const auto xd = to_astro(d.x);
    e.double_r_m = std::max(e.double_r_m, (xd.r_N - truth.r_N).norm());
    e.double_v_mps = std::max(e.double_v_mps, (xd.v_N - truth.v_N).norm());
    const auto f = fw::arc_state(arc_f, static_cast<float>(t));
    REQUIRE(f.status == fw::ArcStatus::kOk);
    const auto xf = to_astro(f.x);
    e.float_r_m = std::max(e.float_r_m, (xf.r_N - truth.r_N).norm());
    e.float_v_mps = std::max(e.float_v_mps, (xf.v_N - truth.v_N).norm());

    // The latest epoch at or before t, its state computed in double and held in float (a table of epochs).
    const double t_epoch = kEpochSpacing_s * std::floor(t / kEpochSpacing_s);
    const auto at_epoch = fw::arc_state(arc_d, t_epoch);
    REQUIRE(at_epoch.status == fw::ArcStatus::kOk);
    fw::ReferenceArc<float> epoch{};
    epoch.mu = static_cast<float>(kMu);
    for (std::size_t i = 0; i < 3; ++i) {
      epoch.x0.r_N[i] = static_cast<float>(at_epoch.x.r_N[i]);
      epoch.x0.v_N[i] = static_cast<float>(at_epoch.x.v_N[i]);
    }
    epoch.duration_s = static_cast<float>(kEpochSpacing_s);
    const auto dev = fw::arc_deviation(epoch, static_cast<float>(t - t_epoch));
    REQUIRE(dev.status == fw::ArcStatus::kOk);
    fw::ArcState<float> sum{};
    for (std::size_t i = 0; i < 3; ++i) {
      sum.r_N[i] = epoch.x0.r_N[i] + dev.x.r_N[i];
      sum.v_N[i] = epoch.x0.v_N[i] + dev.x.v_N[i];
    }
    const auto xe = to_astro(sum);
    e.epoch_r_m = std::max(e.epoch_r_m, (xe.r_N - truth.r_N).norm());
    e.epoch_v_mps = std::max(e.epoch_v_mps, (xe.v_N - truth.v_N).norm());
    const astro::CartesianState from_epoch = to_astro(epoch.x0);
    const astro::CartesianState exact = astro::propagate_kepler(kMu, from_epoch, t - t_epoch);
    const auto xdev = to_astro(dev.x);
    e.deviation_r_m = std::max(e.deviation_r_m, (xdev.r_N - (exact.r_N - from_epoch.r_N)).norm());
    e.deviation_v_mps = std::max(e.deviation_v_mps, (xdev.v_N - (exact.v_N - from_epoch.v_N)).norm());
  }
  UNSCOPED_INFO("double " << e.double_r_m << " m " << e.double_v_mps << " m/s; float " << e.float_r_m << " m "
                          << e.float_v_mps << " m/s; float from epochs " << e.epoch_r_m << " m " << e.epoch_v_mps
                          << " m/s, deviation " << e.deviation_r_m << " m " << e.deviation_v_mps << " m/s; iterations "
                          << e.most_iterations);
  return e;
}

// The accuracy stated in reference_arc.hpp for one arc: the largest position errors allowed in double and
// in float (from the arc's start and from the latest epoch); the velocities' and the deviation's are common.
struct StatedAccuracy {
  double double_r_m;
  double float_r_m;
  double epoch_r_m;
};

void check_stated_accuracy(const ArcErrors& e, const StatedAccuracy& bound) {
  CHECK(e.double_r_m < bound.double_r_m);
  CHECK(e.double_v_mps < 2e-11);
  CHECK(e.float_r_m < bound.float_r_m);
  CHECK(e.float_v_mps < 0.02);
  CHECK(e.epoch_r_m < bound.epoch_r_m);
  CHECK(e.epoch_v_mps < 1e-3);
  CHECK(e.deviation_r_m < 0.05);
  CHECK(e.deviation_v_mps < 5e-4);
  CHECK(e.most_iterations <= 12);
}

astro::CartesianState lambert_start(const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double tof) {
  const auto sols = astro::solve_lambert(kMu, r1, r2, tof);
  REQUIRE(!sols.empty());
  return {r1, sols.front().v1};
}

// A conic of eccentricity e with periapsis 7000 km, 1000 s past periapsis, inclined 0.5 rad.
astro::CartesianState conic_start(double e) {
  const double r_p = 7000e3;
  const double v_p = std::sqrt(kMu * (1.0 + e) / r_p);
  const astro::CartesianState periapsis{Eigen::Vector3d(r_p, 0, 0),
                                        Eigen::Vector3d(0, v_p * std::cos(0.5), v_p * std::sin(0.5))};
  return astro::propagate_kepler(kMu, periapsis, 1000.0);
}

}  // namespace

TEST_CASE("stumpff: double within the stated accuracy of the 160-digit series") {
  double worst_near = 0, worst_far = 0, worst_abs = 0;
  for (const auto& ref : kStumpffReference) {
    const auto cs = fw::stumpff(ref.z);
    const long double ec = std::fabs(static_cast<long double>(cs.c) - ref.c);
    const long double es = std::fabs(static_cast<long double>(cs.s) - ref.s);
    const bool near_zero_of_c = ref.z > 0 && std::fabs(ref.c) < 1e-3L;
    if (near_zero_of_c) {
      worst_abs = std::max(worst_abs, static_cast<double>(ec));
      worst_near = std::max(worst_near, static_cast<double>(es / ref.s));
      continue;
    }
    const double rel = static_cast<double>(std::max(ec / std::fabs(ref.c), es / ref.s));
    double& worst = ref.z >= -50.0 && ref.z <= 30.0 ? worst_near : worst_far;
    worst = std::max(worst, rel);
  }
  INFO("relative on [-50, 30] " << worst_near << ", on [-1e4, -50) and (30, 40] " << worst_far
                                << ", absolute near C's zeros " << worst_abs);
  CHECK(worst_near < 2e-15);
  CHECK(worst_far < 2e-14);
  CHECK(worst_abs < 2e-17);
  CHECK(fw::stumpff(0.0).c == 0.5);
  CHECK(fw::stumpff(0.0).s == 1.0 / 6.0);
}

TEST_CASE("stumpff: float within the stated accuracy of the 160-digit series") {
  double worst = 0;
  for (const auto& ref : kStumpffReference) {
    if (!(ref.z >= -50.0 && ref.z <= 30.0) || (ref.z > 0 && std::fabs(ref.c) < 1e-3L)) continue;
    const auto cs = fw::stumpff(static_cast<float>(ref.z));  // every reference z is a float
    worst = std::max(worst, static_cast<double>(std::fabs(static_cast<long double>(cs.c) - ref.c) / ref.c));
    worst = std::max(worst, static_cast<double>(std::fabs(static_cast<long double>(cs.s) - ref.s) / ref.s));
  }
  INFO("relative on [-50, 30] " << worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("sqrt_positive: within 1 ulp of the correctly rounded std::sqrt, no library call") {
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  int worst_ulp_d = 0;
  int worst_ulp_f = 0;
  for (int k = 0; k < 20000; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double x =
        std::ldexp(1.0 + static_cast<double>(state >> 11) * 0x1p-53, static_cast<int>(state % 2000) - 1000);
    const double got = fw::detail::sqrt_positive(x);
    const double want = std::sqrt(x);
    worst_ulp_d =
        std::max(worst_ulp_d, static_cast<int>(std::fabs(got - want) / (std::nextafter(want, 2 * want) - want)));
    const float xf = std::ldexp(1.0f + static_cast<float>(state >> 40) * 0x1p-24f, static_cast<int>(state % 250) - 125);
    const float gf = fw::detail::sqrt_positive(xf);
    const float wf = std::sqrt(xf);
    worst_ulp_f = std::max(worst_ulp_f, static_cast<int>(std::fabs(gf - wf) / (std::nextafter(wf, 2 * wf) - wf)));
  }
  CHECK(worst_ulp_d <= 1);
  CHECK(worst_ulp_f <= 1);
  CHECK(fw::detail::sqrt_positive(4.0) == 2.0);
  CHECK(fw::detail::sqrt_positive(0x1p-1074) == std::sqrt(0x1p-1074));  // subnormal
  CHECK(fw::detail::sqrt_positive(0x1p-149f) == std::sqrt(0x1p-149f));
  CHECK(fw::detail::sqrt_positive(0.0) == 0.0);
  CHECK(fw::detail::sqrt_positive(-1.0) == 0.0);
  CHECK(fw::detail::sqrt_positive(std::numeric_limits<double>::quiet_NaN()) == 0.0);
}

TEST_CASE("arc: leo-cubesat's Lambert arc, 0..1800 s") {
  // missions/leo-cubesat.toml: MECO (6878137, 0, 0) m to (-2813918, 3899126, 4919472) m in 1800 s.
  const auto x0 =
      lambert_start(Eigen::Vector3d(6878137.0, 0, 0), Eigen::Vector3d(-2813918.0, 3899126.0, 4919472.0), 1800.0);
  check_stated_accuracy(arc_errors(x0, 1800.0), {5e-8, 20.0, 1.0});
}

TEST_CASE("arc: the paper's Lambert arc, 0..4000 s") {
  // missions/paper.toml: MECO (4292.87, 8924.17) km to (-2000, 8878) km in 4000 s, in the plane z = 0.
  const auto x0 =
      lambert_start(Eigen::Vector3d(4292.87e3, 8924.17e3, 0), Eigen::Vector3d(-2000.0e3, 8878.0e3, 0), 4000.0);
  check_stated_accuracy(arc_errors(x0, 4000.0), {5e-8, 50.0, 1.0});
}

TEST_CASE("arc: an eccentric ellipse (e = 0.7) past apoapsis, 0..20000 s") {
  // Out to 4e7 m, where a float holds a position to 4 m (its ulp): the epoch form keeps 2 ulp.
  check_stated_accuracy(arc_errors(conic_start(0.7), 20000.0), {5e-7, 300.0, 8.0});
}

TEST_CASE("arc: a hyperbola (e = 1.5), 0..20000 s") {
  // Out to 1.2e8 m (a float's ulp there: 8 m).
  check_stated_accuracy(arc_errors(conic_start(1.5), 20000.0), {5e-7, 300.0, 16.0});
}

TEST_CASE("arc: input it cannot serve gives a status and zero outputs, never a NaN") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto good = make_arc<double>(conic_start(0.1), 3000.0);
  const auto expect = [](const fw::ArcSample<double>& s, fw::ArcStatus status) {
    CHECK(s.status == status);
    for (std::size_t i = 0; i < 3; ++i) {
      CHECK(s.x.r_N[i] == 0.0);
      CHECK(s.x.v_N[i] == 0.0);
    }
  };
  auto arc = good;
  arc.x0.r_N = {0, 0, 0};
  expect(fw::arc_state(arc, 10.0), fw::ArcStatus::kInvalidArc);  // at the centre
  arc = good;
  arc.x0.r_N[1] = nan;
  expect(fw::arc_state(arc, 10.0), fw::ArcStatus::kInvalidArc);
  arc = good;
  arc.x0.v_N[2] = inf;
  expect(fw::arc_state(arc, 10.0), fw::ArcStatus::kInvalidArc);
  arc = good;
  arc.mu = 0.0;
  expect(fw::arc_state(arc, 10.0), fw::ArcStatus::kInvalidArc);
  arc = good;
  arc.mu = nan;
  expect(fw::arc_state(arc, 10.0), fw::ArcStatus::kInvalidArc);
  arc = good;
  arc.duration_s = -1.0;
  expect(fw::arc_state(arc, 0.0), fw::ArcStatus::kInvalidArc);
  arc = good;
  arc.x0.v_N = {2.0 * arc.x0.r_N[0], 2.0 * arc.x0.r_N[1], 2.0 * arc.x0.r_N[2]};  // rectilinear: r0 × v0 = 0
  expect(fw::arc_state(arc, 10.0), fw::ArcStatus::kInvalidArc);
  expect(fw::arc_state(good, -0.1), fw::ArcStatus::kTimeOutsideArc);
  expect(fw::arc_state(good, 3000.5), fw::ArcStatus::kTimeOutsideArc);
  expect(fw::arc_state(good, nan), fw::ArcStatus::kTimeOutsideArc);
  expect(fw::arc_state(good, inf), fw::ArcStatus::kTimeOutsideArc);
  const auto once = fw::arc_state(good, 1500.0, 1);  // one Newton iteration cannot converge
  expect(once, fw::ArcStatus::kNotConverged);
  CHECK(once.iterations == 1);
  expect(fw::arc_state(good, 1500.0, 0), fw::ArcStatus::kNotConverged);
  // float cannot hold this arc's squared angular momentum (r v ≈ 1e22 m²/s, squared 1e44): a status.
  fw::ReferenceArc<float> huge{};
  huge.mu = 3.986004418e14f;
  huge.x0.r_N = {1e18f, 0, 0};
  huge.x0.v_N = {0, 1e4f, 0};
  huge.duration_s = 10.0f;
  CHECK(fw::arc_state(huge, 5.0f).status == fw::ArcStatus::kInvalidArc);
  // t = 0 is the initial state itself, and the end of the arc is on it.
  const auto start = fw::arc_state(good, 0.0);
  CHECK(start.status == fw::ArcStatus::kOk);
  CHECK(start.x.r_N == good.x0.r_N);
  CHECK(fw::arc_state(good, 3000.0).status == fw::ArcStatus::kOk);
}

TEST_CASE("arc: random arcs give a finite sample or a status, and agree with hostsim where both give one") {
  std::uint64_t state = 0x2026121719ull;
  const auto uniform = [&state] {  // in [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  int ok_double = 0;
  int ok_float = 0;
  double worst_relative = 0;
  for (int k = 0; k < 3000; ++k) {
    astro::CartesianState x0;
    const double r = std::ldexp(1.0, 20 + static_cast<int>(uniform() * 12));  // 1e6 .. 2e9 m
    const double v = std::sqrt(2.0 * kMu / r) * 2.0 * uniform();              // up to twice escape
    for (int i = 0; i < 3; ++i) {
      x0.r_N[i] = r * (2.0 * uniform() - 1.0);
      x0.v_N[i] = v * (2.0 * uniform() - 1.0);
    }
    const double t = 1e5 * uniform();
    const auto d = fw::arc_state(make_arc<double>(x0, 1e5), t);
    const auto f = fw::arc_state(make_arc<float>(x0, 1e5), static_cast<float>(t));
    for (std::size_t i = 0; i < 3; ++i) {
      REQUIRE(std::isfinite(d.x.r_N[i]));
      REQUIRE(std::isfinite(d.x.v_N[i]));
      REQUIRE(std::isfinite(f.x.r_N[i]));
      REQUIRE(std::isfinite(f.x.v_N[i]));
    }
    ok_float += f.status == fw::ArcStatus::kOk ? 1 : 0;
    if (d.status != fw::ArcStatus::kOk) continue;
    ++ok_double;
    astro::CartesianState truth;
    try {
      truth = astro::propagate_kepler(kMu, x0, t);
    } catch (const astro::AstroError&) {
      continue;
    }
    const auto xd = to_astro(d.x);
    // Relative to the scale of the conditioning of r = f r0 + g v0 (kepler.hpp).
    const double scale = x0.r_N.norm() + t * x0.v_N.norm() + truth.r_N.norm();
    worst_relative = std::max(worst_relative, (xd.r_N - truth.r_N).norm() / scale);
  }
  INFO("double samples given " << ok_double << " of 3000, float " << ok_float << ", worst relative " << worst_relative);
  CHECK(ok_double == 3000);
  CHECK(ok_float >= 2990);
  CHECK(worst_relative < 2e-12);
}
