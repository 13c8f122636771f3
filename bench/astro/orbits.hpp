// The two-body test orbits of the integrator benches (integrator_tolerance, dopri5_bench) and their Cowell f.
#pragma once

#include <cmath>
#include <vector>

#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/state.hpp"

namespace srpctl::bench {

constexpr double kMu = 3.986004418e14;  // m³/s²

struct Orbit {
  const char* key;   // short, for benchmark names
  const char* name;  // for tables
  astro::CartesianState x0;
};

// The paper's MECO state: r = 9903 km (rounded to 10 m as in paper.toml), v = 7.8 km/s, e = 0.23.
inline astro::CartesianState meco_state() { return {{4292.87e3, 8924.17e3, 0}, {7800.0, 0, 0}}; }

// A 7000 km circular LEO, the paper's MECO orbit and a Molniya-like e = 0.71 orbit, where step control matters.
inline std::vector<Orbit> test_orbits() {
  const double r_leo = 7000e3;
  const double rp = 6678e3, ra = 39000e3, a = 0.5 * (rp + ra);
  return {
      {"leo", "LEO circular 7000 km", {{r_leo, 0, 0}, {0, std::sqrt(kMu / r_leo), 0}}},
      {"meco", "paper MECO (e = 0.23)", meco_state()},
      {"molniya", "e = 0.71, perigee 300 km", {{rp, 0, 0}, {0, std::sqrt(kMu * (2.0 / rp - 1.0 / a)), 0}}},
  };
}

inline double period_s(const astro::CartesianState& x) {
  const double a = -kMu / (2.0 * astro::specific_energy(kMu, x));
  return 2.0 * M_PI * std::sqrt(a * a * a / kMu);
}

// Cowell two-body: y = [r; v], y' = [v; −μ r / |r|³].
inline astro::Vector6d two_body(double /*t*/, const astro::Vector6d& y) {
  const Eigen::Vector3d r = y.head<3>();
  const double rn = r.norm();
  astro::Vector6d d;
  d.head<3>() = y.tail<3>();
  d.tail<3>() = -kMu / (rn * rn * rn) * r;
  return d;
}

}  // namespace srpctl::bench
