// Integrator steps and error against tolerance: the adaptive Dormand–Prince 5(4) (srpctl/astro/dopri5.hpp)
// propagating two-body orbits for 10 periods at relative tolerances 1e-6 … 1e-13 (absolute tolerance
// rtol · 1 m and rtol · 1 mm/s), against the analytic Kepler solution (universal variables,
// propagate_kepler). Prints accepted and rejected steps, evaluations of f, and the final position error.
// Orbits (orbits.hpp): a 7000 km circular LEO, the paper's MECO orbit (r = 9903 km, v = 7.8 km/s, e = 0.23) and a
// Molniya-like e = 0.7 orbit, where step control matters.
#include <cstdio>

#include "orbits.hpp"
#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/state.hpp"

int main() {
  using srpctl::astro::CartesianState;
  using srpctl::astro::Vector6d;
  using srpctl::bench::kMu;
  const srpctl::astro::OdeRhs f = srpctl::bench::two_body;
  std::printf("%-26s %8s %9s %9s %11s %14s %14s\n", "orbit (10 periods)", "rtol", "accepted", "rejected", "evaluations",
              "|dr| [m]", "|dr|/|r|");
  for (const srpctl::bench::Orbit& o : srpctl::bench::test_orbits()) {
    const double t1 = 10.0 * srpctl::bench::period_s(o.x0);
    const CartesianState exact = srpctl::astro::propagate_kepler(kMu, o.x0, t1);
    for (double rtol = 1e-6; rtol >= 0.99e-13; rtol /= 10.0) {
      srpctl::astro::Dopri5Options opt;
      opt.rtol = rtol;
      opt.atol << Eigen::Vector3d::Constant(rtol * 1.0), Eigen::Vector3d::Constant(rtol * 1e-3);
      opt.max_steps = 10000000;
      srpctl::astro::Dopri5Stats stats;
      Vector6d y0;
      y0 << o.x0.r_N, o.x0.v_N;
      const Vector6d y = srpctl::astro::integrate_dopri5(f, 0.0, y0, t1, opt, &stats);
      const double err = (y.head<3>() - exact.r_N).norm();
      std::printf("%-26s %8.0e %9d %9d %11d %14.3e %14.3e\n", o.name, rtol, stats.accepted, stats.rejected,
                  stats.evaluations, err, err / exact.r_N.norm());
    }
  }
  return 0;
}
