// The own Dormand–Prince 5(4) (srpctl/astro/dopri5.hpp) against Boost.Odeint's runge_kutta_dopri5 under
// make_controlled + integrate_adaptive (Boost 1.74), on the same problems, the same right-hand side (an
// srpctl::astro::OdeRhs, which is what a wrapper keeping dopri5.hpp's API would call) and at equal accuracy.
//
// Problems, each against the analytic Kepler solution (propagate_kepler, universal variables):
//   cowell/ORBIT/TOL: two-body Cowell state over 3 periods of integrator_tolerance's orbits (orbits.hpp): a
//     7000 km circular LEO, the paper's MECO orbit (r0 = (4292.87, 8924.17, 0) km, v0 = (7.8, 0, 0) km/s,
//     e = 0.23) and a Molniya-like e = 0.71 orbit (perigee 300 km), at TOL = 1e-8, 1e-10, 1e-12. Own: rtol = TOL, atol
//     = TOL · (1 m, 1 mm/s) as in integrator_tolerance. Odeint takes one scalar abs and one rel: rel is searched for
//     EQUAL ACCURACY (below), abs = rel · 1e-3 (the velocity's; the rel term dominates by 10⁶ on a Cowell state
//     anyway). Both start from a 10 s trial step (odeint has no starting-step estimate; the own one is not used).
//   encke/T: hostsim's use (scenario.cpp advance → integrate_encke): the Encke deviation from the MECO
//     reference orbit, δr0 = (100, −50, 20) m, δv0 = (0.1, 0.05, −0.02) m/s, no perturbation (so the exact
//     deviation is kepler(ref + δ0) − kepler(ref)), chained sample by sample, one call per sample from
//     kT to (k+1)T with the sample as trial step: T = 0.1 s × 4000 (paper.toml's sample and tolerances, rtol
//     1e-8, atol 1e-6; paper.toml itself flies the linear model) and T = 10 s × 8640 (srp-drift-24h.toml, an
//     Encke mission: 24 h, rtol 1e-11, atol 1e-6). hostsim's atol is one number for all six components, which
//     odeint's scalar abs can take as is. Each odeint arc gets a fresh
//     controlled stepper: hostsim's command changes at every sample, so the FSAL derivative a reused
//     stepper keeps from the previous arc would be stale.
//
// Equal accuracy (cowell): for the own error e at TOL, odeint's rel runs over TOL · 10^(j/20), j = −40 … 40,
// from the tightest up; the loosest rel before the first one whose error exceeds e is taken (odeint is then
// at least as accurate, never by luck of one cancelling grid point; the 10^(1/20) grid moves the work by
// ~2 %). The reverse match (the own rtol for odeint's error at rel = TOL) is printed too.
//
// Printed first: the work table (evaluations of f, accepted and rejected steps, final position error).
// Then Google Benchmark times the runs; counters: evals, steps, rejected, err_m, misses and tol (rtol or rel).
// Counts are exact and load-independent; times are not (run with --benchmark_repetitions=N).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "orbits.hpp"
#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/encke.hpp"
#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/state.hpp"

namespace {

using srpctl::astro::CartesianState;
using srpctl::astro::Dopri5Options;
using srpctl::astro::Dopri5Stats;
using srpctl::astro::OdeRhs;
using srpctl::astro::Vector6d;
using Array6 = std::array<double, 6>;
namespace odeint = boost::numeric::odeint;
using srpctl::bench::kMu;

// Work and outcome of one integration (or one chain of arcs).
struct Work {
  long evaluations = 0;
  long accepted = 0;
  long rejected = 0;
  long misses = 0;  // arcs whose last evaluation of f was not at t1 exactly, or that evaluated beyond t1
  double error_m = 0.0;
  Vector6d y = Vector6d::Zero();
};

// f with a call counter and the times it was evaluated at (for the landing check).
struct CountedRhs {
  OdeRhs f;
  long calls = 0;
  double t_last = 0.0;
  double t_max = -std::numeric_limits<double>::infinity();
  OdeRhs counted() {
    return [this](double t, const Vector6d& y) {
      ++calls;
      t_last = t;
      t_max = std::max(t_max, t);
      return f(t, y);
    };
  }
};

// An OdeRhs as an odeint system on std::array<double, 6>.
struct OdeintSystem {
  const OdeRhs* f;
  void operator()(const Array6& x, Array6& dxdt, double t) const {
    Eigen::Map<Vector6d>(dxdt.data()) = (*f)(t, Eigen::Map<const Vector6d>(x.data()));
  }
};

Vector6d to6(const CartesianState& x) {
  Vector6d y;
  y << x.r_N, x.v_N;
  return y;
}

// ---- cowell: long arcs ----

struct CowellProblem {
  Vector6d y0;
  double t1;
  Eigen::Vector3d r_exact;
};

CowellProblem cowell_problem(const srpctl::bench::Orbit& o) {
  const double t1 = 3.0 * srpctl::bench::period_s(o.x0);
  return {to6(o.x0), t1, srpctl::astro::propagate_kepler(kMu, o.x0, t1).r_N};
}

constexpr double kTrialStep = 10.0;  // s, both integrators' first trial step on the long arcs

Work cowell_own(const CowellProblem& p, double rtol) {
  CountedRhs rhs{srpctl::bench::two_body};
  Dopri5Options opt;
  opt.rtol = rtol;
  opt.atol << Eigen::Vector3d::Constant(rtol * 1.0), Eigen::Vector3d::Constant(rtol * 1e-3);
  opt.initial_step = kTrialStep;
  opt.max_steps = 100000000;
  Dopri5Stats st;
  Work w;
  w.y = srpctl::astro::integrate_dopri5(rhs.counted(), 0.0, p.y0, p.t1, opt, &st);
  w.evaluations = st.evaluations;
  w.accepted = st.accepted;
  w.rejected = st.rejected;
  w.error_m = (w.y.head<3>() - p.r_exact).norm();
  if (rhs.t_last != p.t1 || rhs.t_max > p.t1) w.misses = 1;
  return w;
}

Work cowell_odeint(const CowellProblem& p, double rel) {
  CountedRhs rhs{srpctl::bench::two_body};
  const OdeRhs f = rhs.counted();
  Array6 x{};
  Eigen::Map<Vector6d>(x.data()) = p.y0;
  Work w;
  w.accepted = static_cast<long>(
      odeint::integrate_adaptive(odeint::make_controlled<odeint::runge_kutta_dopri5<Array6>>(rel * 1e-3, rel),
                                 OdeintSystem{&f}, x, 0.0, p.t1, kTrialStep));
  w.evaluations = rhs.calls;
  w.rejected = (rhs.calls - 1) / 6 - w.accepted;  // FSAL: one evaluation to start, six per tried step
  w.y = Eigen::Map<const Vector6d>(x.data());
  w.error_m = (w.y.head<3>() - p.r_exact).norm();
  if (rhs.t_last != p.t1 || rhs.t_max > p.t1) w.misses = 1;
  return w;
}

// The loosest tolerance on tol · 10^(j/20), j = −40 … 40, that is at least as accurate as `target` [m]
// together with every tighter grid point; 0 when even the tightest is not.
template <class Run>
double match_tolerance(const Run& run, double tol, double target) {
  double matched = 0.0;
  for (int j = -40; j <= 40; ++j) {
    const double t = tol * std::pow(10.0, j / 20.0);
    if (run(t).error_m > target) break;
    matched = t;
  }
  return matched;
}

// ---- encke: hostsim's chained sample arcs ----

struct EnckeChain {
  const char* name;
  double sample_s;
  long samples;
  double rtol;
  double atol;
};

const EnckeChain kChains[] = {
    {"encke/0.1s", 0.1, 4000, 1e-8, 1e-6},   // paper.toml
    {"encke/10s", 10.0, 8640, 1e-11, 1e-6},  // srp-drift-24h.toml
};

const CartesianState kReference = srpctl::bench::meco_state();
const CartesianState kDeviation0{{100.0, -50.0, 20.0}, {0.1, 0.05, -0.02}};

// integrate_encke's right-hand side (encke.cpp) with a_p = 0: y = [δr; δv] from the Kepler reference.
Vector6d encke_rhs(double t, const Vector6d& y) {
  const CartesianState ref = srpctl::astro::propagate_kepler(kMu, kReference, t);
  const Eigen::Vector3d d = y.head<3>();
  const double rho2 = ref.r_N.squaredNorm();
  const double rho = std::sqrt(rho2);
  const double q = d.dot(2.0 * ref.r_N + d) / rho2;
  const Eigen::Vector3d r = ref.r_N + d;
  Vector6d dy;
  dy << y.tail<3>(), -(kMu / (rho2 * rho)) * (d - srpctl::astro::encke_f(q) * r);
  return dy;
}

Eigen::Vector3d encke_exact_dr(double t) {
  CartesianState x0 = kReference;
  x0.r_N += kDeviation0.r_N;
  x0.v_N += kDeviation0.v_N;
  return srpctl::astro::propagate_kepler(kMu, x0, t).r_N - srpctl::astro::propagate_kepler(kMu, kReference, t).r_N;
}

template <class Arc>
Work chain(const EnckeChain& c, CountedRhs& rhs, const Arc& arc) {
  Work w;
  Vector6d y = to6(kDeviation0);
  for (long k = 0; k < c.samples; ++k) {
    const double t0 = static_cast<double>(k) * c.sample_s;
    const double t1 = static_cast<double>(k + 1) * c.sample_s;
    rhs.t_max = -std::numeric_limits<double>::infinity();
    y = arc(t0, t1, y, w);
    if (rhs.t_last != t1 || rhs.t_max > t1) ++w.misses;
  }
  w.evaluations = rhs.calls;
  w.y = y;
  w.error_m = (y.head<3>() - encke_exact_dr(static_cast<double>(c.samples) * c.sample_s)).norm();
  return w;
}

Work encke_own(const EnckeChain& c) {
  CountedRhs rhs{encke_rhs};
  const OdeRhs f = rhs.counted();
  Dopri5Options opt;
  opt.rtol = c.rtol;
  opt.atol.setConstant(c.atol);
  return chain(c, rhs, [&](double t0, double t1, const Vector6d& y, Work& w) {
    opt.initial_step = t1 - t0;  // as scenario.cpp advance()
    Dopri5Stats st;
    const Vector6d out = srpctl::astro::integrate_dopri5(f, t0, y, t1, opt, &st);
    w.accepted += st.accepted;
    w.rejected += st.rejected;
    return out;
  });
}

Work encke_odeint(const EnckeChain& c) {
  CountedRhs rhs{encke_rhs};
  const OdeRhs f = rhs.counted();
  return chain(c, rhs, [&](double t0, double t1, const Vector6d& y, Work& w) {
    Array6 x{};
    Eigen::Map<Vector6d>(x.data()) = y;
    const long calls_before = rhs.calls;
    const auto steps = static_cast<long>(
        odeint::integrate_adaptive(odeint::make_controlled<odeint::runge_kutta_dopri5<Array6>>(c.atol, c.rtol),
                                   OdeintSystem{&f}, x, t0, t1, t1 - t0));
    w.accepted += steps;
    w.rejected += (rhs.calls - calls_before - 1) / 6 - steps;
    return Vector6d(Eigen::Map<const Vector6d>(x.data()));
  });
}

// ---- registration ----

void set_counters(benchmark::State& state, const Work& w) {
  state.counters["evals"] = static_cast<double>(w.evaluations);
  state.counters["steps"] = static_cast<double>(w.accepted);
  state.counters["rejected"] = static_cast<double>(w.rejected);
  state.counters["err_m"] = w.error_m;
}

template <class Run>
void register_run(const std::string& name, Run run, double tolerance) {
  benchmark::RegisterBenchmark(name.c_str(), [run, tolerance](benchmark::State& state) {
    Work w;
    for (auto _ : state) {
      w = run();
      benchmark::DoNotOptimize(w.y);
    }
    set_counters(state, w);
    state.counters["tol"] = tolerance;
    state.counters["misses"] = static_cast<double>(w.misses);
  })->Unit(benchmark::kMillisecond);
}

std::string tol_name(double tol) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0e", tol);
  return buf;
}

void print_row(const std::string& problem, const char* who, double tol, const Work& w) {
  std::printf("%-22s %-7s %9.2e %9ld %8ld %8ld %11.3e %6ld\n", problem.c_str(), who, tol, w.evaluations, w.accepted,
              w.rejected, w.error_m, w.misses);
}

// The run of `first` ("own" or "odeint") at tol_first, the other one at the tolerance matched to its error, and
// odeint's evaluations over the own ones.
void print_match(const std::string& problem, const char* first, double tol_first, const Work& w_first,
                 double tol_second, const Work& w_second) {
  const bool own_first = std::string(first) == "own";
  print_row(problem, first, tol_first, w_first);
  print_row(problem, own_first ? "odeint" : "own", tol_second, w_second);
  const Work& own = own_first ? w_first : w_second;
  const Work& od = own_first ? w_second : w_first;
  std::printf("%-22s %-7s at %s's error: odeint/own evaluations %.3f\n", "", "", first,
              static_cast<double>(od.evaluations) / static_cast<double>(own.evaluations));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  std::printf("Work at equal accuracy (final position error against Kepler; evaluations of f, accepted and\n");
  std::printf("rejected steps; 'misses': arcs not ending with an evaluation exactly at t1).\n");
  std::printf("%-22s %-7s %9s %9s %8s %8s %11s %6s %s\n", "problem", "who", "tol/rel", "evals", "steps", "rejected",
              "|dr| [m]", "misses", "odeint/own evals");
  for (const srpctl::bench::Orbit& o : srpctl::bench::test_orbits()) {
    const CowellProblem p = cowell_problem(o);
    for (const double tol : {1e-8, 1e-10, 1e-12}) {
      const std::string problem = std::string("cowell/") + o.key + "/" + tol_name(tol);
      const Work own = cowell_own(p, tol);
      const double rel = match_tolerance([&](double t) { return cowell_odeint(p, t); }, tol, own.error_m);
      const Work od = cowell_odeint(p, rel);
      print_match(problem, "own", tol, own, rel, od);
      // The reverse: odeint at rel = tol, the own one matched to its error.
      const Work od_nominal = cowell_odeint(p, tol);
      const double rtol = match_tolerance([&](double t) { return cowell_own(p, t); }, tol, od_nominal.error_m);
      const Work own_matched = cowell_own(p, rtol);
      print_match(problem, "odeint", tol, od_nominal, rtol, own_matched);
      register_run(
          problem + "/own", [p, tol] { return cowell_own(p, tol); }, tol);
      register_run(
          problem + "/odeint", [p, rel] { return cowell_odeint(p, rel); }, rel);
    }
  }
  for (const EnckeChain& c : kChains) {
    const Work own = encke_own(c);
    const Work od = encke_odeint(c);
    print_row(std::string(c.name), "own", c.rtol, own);
    print_row(std::string(c.name), "odeint", c.rtol, od);
    std::printf("%-22s %-7s |own - odeint| at the end: %.3e m\n", "", "", (own.y - od.y).head<3>().norm());
    register_run(
        std::string(c.name) + "/own", [c] { return encke_own(c); }, c.rtol);
    register_run(
        std::string(c.name) + "/odeint", [c] { return encke_odeint(c); }, c.rtol);
  }
  std::fflush(stdout);

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
