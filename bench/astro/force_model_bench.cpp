// The cost of the truth model's forces (srpctl/astro/force_model.hpp, docs/force-models.md): per evaluation of
// ForceModel::acceleration_N for each model alone and for all of them together, against none (two-body: the
// re-entry check alone); per truth step of 1 s (propagate_force_model from t to t + 1 s, the state carried on, as
// the scenario advances one firmware sample); the parts the models share (rotation_N_to_F, the Sun and Moon
// series, the geodetic height); and the differential correction of the leo-cubesat arc
// (differential_correction.hpp).
//
// The orbit: missions/leo-cubesat.toml's transfer, r1 = (6878137, 0, 0) m (500 km) with Lambert's velocity to
// (−2813918, 3899126, 4919472) m in 1800 s (a near-circular 51.6° orbit), epoch 2024-03-20T00:00:00Z (the force
// model tests'); the spacecraft 4 kg, 0.09 m², C_r = 1.3, C_D = 2.2; field of degree and order 20 (GGM03S,
// data/gravity/GGM03S-degree20.txt), Harris–Priester drag, conical shadow. The evaluations cycle through 64 states
// one period apart / 64 along the Kepler orbit, each at its own time (so the shadow, the bulge and the Earth's
// rotation vary as in flight). Counters: evals (evaluations of a_p per truth step, from PropagationStats), and for
// the correction its iterations, propagations and final miss [m].
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "srpctl/astro/atmosphere.hpp"
#include "srpctl/astro/differential_correction.hpp"
#include "srpctl/astro/earth_orientation.hpp"
#include "srpctl/astro/force_model.hpp"
#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/lambert.hpp"
#include "srpctl/astro/sun_moon.hpp"

namespace {

using namespace srpctl::astro;

constexpr double kMuMission = 3.986004418e14;  // leo-cubesat.toml's mu, for the Lambert guess
const Eigen::Vector3d kR1(6878137.0, 0.0, 0.0);
const Eigen::Vector3d kR2(-2813918.0, 3899126.0, 4919472.0);
constexpr double kTof = 1800.0;
constexpr int kStates = 64;

Epoch epoch0() { return Epoch::parse("2024-03-20T00:00:00Z"); }

// The models benchmarked: name, force list.
struct Case {
  const char* name;
  const char* forces;
};
constexpr Case kCases[] = {{"none", ""},       {"j2", "j2"},     {"zonal", "zonal"},
                           {"field", "field"}, {"drag", "drag"}, {"sun", "sun"},
                           {"moon", "moon"},   {"srp", "srp"},   {"all", "field,drag,sun,moon,srp"}};

ForceModel model_of(const char* forces) {
  ForceModelConfig c;
  c.forces = parse_force_list(forces);
  c.gravity_file = SRPCTL_GRAVITY_FILE;
  c.degree = 20;
  c.order = 20;
  c.drag = DragBody{2.2, 0.09, 4.0};
  c.srp = CannonballSrp{1.3, 0.09, 4.0};
  return ForceModel(epoch0(), c);
}

CartesianState initial_state() { return {kR1, solve_lambert(kMuMission, kR1, kR2, kTof)[0].v1}; }

// kStates states one period / kStates apart on the Kepler orbit of initial_state(), and their times [s].
struct Samples {
  std::vector<CartesianState> x;
  std::vector<double> t;
};
Samples samples() {
  const CartesianState x0 = initial_state();
  const double a = -kMuMission / (2.0 * specific_energy(kMuMission, x0));
  const double period = 2.0 * kPi * std::sqrt(a * a * a / kMuMission);
  Samples s;
  for (int k = 0; k < kStates; ++k) {
    const double t = period * k / kStates;
    s.x.push_back(propagate_kepler(kMuMission, x0, t));
    s.t.push_back(t);
  }
  return s;
}

void acceleration(benchmark::State& state, const char* forces) {
  const ForceModel m = model_of(forces);
  const Samples s = samples();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(m.acceleration_N(s.t[k], s.x[k]));
    k = (k + 1) % kStates;
  }
}

void truth_step(benchmark::State& state, const char* forces) {
  const ForceModel m = model_of(forces);
  CartesianState x = initial_state();
  double t = 0.0;
  long evaluations = 0;
  for (auto _ : state) {
    PropagationStats s;
    x = propagate_force_model(m, x, t, t + 1.0, {}, &s);
    t += 1.0;
    evaluations += s.evaluations;
    benchmark::DoNotOptimize(x);
  }
  state.counters["evals"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}

// The parts: the rotation N → F (precession, nutation, GAST) of j2, zonal and field; the Sun of drag, sun and
// srp; the Moon; the geodetic height of every evaluation's re-entry check.
template <typename F>
void part(benchmark::State& state, F f) {
  const Samples s = samples();
  const Epoch e0 = epoch0();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(f(e0, s.t[k], s.x[k]));
    k = (k + 1) % kStates;
  }
}

void correction(benchmark::State& state, const char* forces) {
  const ForceModel m = model_of(forces);
  const CartesianState x0 = initial_state();
  DifferentialCorrectionResult r;
  for (auto _ : state) {
    r = correct_transfer_velocity(m, kR1, x0.v_N, kR2, 0.0, kTof);
    benchmark::DoNotOptimize(r);
  }
  state.counters["iterations"] = r.iterations;
  state.counters["propagations"] = r.propagations;
  state.counters["miss_m"] = r.miss_m;
  state.counters["open_loop_miss_m"] = r.open_loop_miss_m;
}

}  // namespace

int main(int argc, char** argv) {
  for (const Case& c : kCases)
    benchmark::RegisterBenchmark((std::string("acceleration/") + c.name).c_str(), acceleration, c.forces)
        ->Unit(benchmark::kNanosecond);
  benchmark::RegisterBenchmark("part/rotation_N_to_F", [](benchmark::State& s) {
    part(s, [](const Epoch& e0, double t, const CartesianState&) { return rotation_N_to_F(e0.plus_seconds(t)); });
  });
  benchmark::RegisterBenchmark("part/sun_position_N", [](benchmark::State& s) {
    part(s, [](const Epoch& e0, double t, const CartesianState&) { return sun_position_N(e0.plus_seconds(t)); });
  });
  benchmark::RegisterBenchmark("part/moon_position_N", [](benchmark::State& s) {
    part(s, [](const Epoch& e0, double t, const CartesianState&) { return moon_position_N(e0.plus_seconds(t)); });
  });
  benchmark::RegisterBenchmark("part/geodetic_height", [](benchmark::State& s) {
    part(s, [](const Epoch&, double, const CartesianState& x) { return geodetic_height(x.r_N); });
  });
  for (const Case& c : kCases)
    benchmark::RegisterBenchmark((std::string("truth_step_1s/") + c.name).c_str(), truth_step, c.forces)
        ->Unit(benchmark::kMicrosecond);
  for (const char* forces : {"j2", "field,drag,sun,moon,srp"})
    benchmark::RegisterBenchmark((std::string("correction/") + (forces[0] == 'j' ? "j2" : "all")).c_str(), correction,
                                 forces)
        ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
