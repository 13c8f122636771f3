// The dispersions of a Monte Carlo run (dispersion.hpp).
#include "srpctl/hostsim/dispersion.hpp"

#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <string>

#include "srpctl/hostsim/random.hpp"

namespace srpctl::hostsim {

std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t run_index) {
  std::uint64_t a = campaign_seed;
  std::uint64_t b = splitmix64(a) ^ (run_index * 0xD1B54A32D192ED03ULL);
  return splitmix64(b);
}

Dispersion draw_dispersion(const mission::MonteCarloSection& mc, int dimension, std::uint64_t campaign_seed,
                           std::uint64_t run_index) {
  Random rng(run_seed(campaign_seed, run_index));
  Dispersion d;
  for (double& v : d.dr_m) v = mc.injection_position_sigma_m * rng.normal();
  for (double& v : d.dv_m_s) v = mc.injection_velocity_sigma_m_s * rng.normal();
  d.area_factor = 1.0 + mc.srp_area_sigma * rng.normal();
  d.mass_factor = 1.0 + mc.srp_mass_sigma * rng.normal();
  d.reflectivity_factor = 1.0 + mc.srp_reflectivity_sigma * rng.normal();
  d.incidence_rad = mc.srp_incidence_sigma_rad * rng.normal();
  d.noise_factor = 1.0 + mc.sensor_noise_sigma * rng.normal();
  for (double& v : d.bias_m) v = mc.sensor_bias_sigma_m * rng.normal();
  d.thrust_scale = 1.0 + mc.thrust_scale_sigma * rng.normal();
  d.thrust_misalignment_rad = mc.thrust_misalignment_sigma_rad * rng.normal();
  d.sensor_seed = rng.next_u64();
  // Drawn last, so that the draws above stay those of the campaigns before drag existed.
  d.drag_coefficient_factor = 1.0 + mc.drag_coefficient_sigma * rng.normal();
  d.drag_area_factor = 1.0 + mc.drag_area_sigma * rng.normal();
  if (dimension == 2) d.dr_m[2] = d.dv_m_s[2] = d.bias_m[2] = 0.0;
  // -0.0 from 0 * negative normal prints as "-0": write the nominal zero.
  for (auto* a : {&d.dr_m, &d.dv_m_s, &d.bias_m})
    for (double& v : *a) v += 0.0;
  d.incidence_rad += 0.0;
  d.thrust_misalignment_rad += 0.0;
  return d;
}

mission::Mission dispersed_mission(const mission::Mission& nominal, const Dispersion& d) {
  mission::Mission m = nominal;
  const auto positive = [](double f, const char* what) {
    if (!(f > 0.0))
      throw std::invalid_argument(std::string("dispersed ") + what + " factor " + std::to_string(f) +
                                  " is not positive");
  };
  const bool physical = m.plant.model != mission::PlantModel::explicit_matrices;
  if (physical) {
    for (Eigen::Index i = 0; i < m.scenario.injection_position_error_m.size() && i < 3; ++i) {
      m.scenario.injection_position_error_m(i) += d.dr_m[static_cast<std::size_t>(i)];
      m.scenario.injection_velocity_error_m_s(i) += d.dv_m_s[static_cast<std::size_t>(i)];
    }
  }
  if (m.srp) {
    mission::SrpSection& s = *m.srp;
    positive(d.area_factor, "SRP area");
    positive(d.mass_factor, "SRP mass");
    switch (s.model) {
      case mission::SrpModel::constant: {
        // a = w (A/m) C_R: scaled by area·reflectivity/mass, its direction turned by the incidence offset.
        const double scale = d.area_factor * d.reflectivity_factor / d.mass_factor;
        if (!(scale >= 0.0)) throw std::invalid_argument("dispersed SRP reflectivity factor is negative");
        Eigen::VectorXd& a = s.constant_acceleration_m_s2;
        if (physical && a.size() >= 2) {
          const double c = std::cos(d.incidence_rad), sn = std::sin(d.incidence_rad);
          const double ax = a(0), ay = a(1);
          a(0) = c * ax - sn * ay;
          a(1) = sn * ax + c * ay;
        }
        a *= scale;
        break;
      }
      case mission::SrpModel::cannonball:
        s.area_m2 *= d.area_factor;
        s.mass_kg *= d.mass_factor;
        s.cr *= d.reflectivity_factor;
        if (!(s.cr >= 1.0 && s.cr <= 2.0))
          throw std::invalid_argument("dispersed cr " + std::to_string(s.cr) + " outside [1, 2]");
        break;
      case mission::SrpModel::flat_plate:
        s.area_m2 *= d.area_factor;
        s.mass_kg *= d.mass_factor;
        s.reflectivity *= d.reflectivity_factor;
        s.incidence_rad += d.incidence_rad;
        if (!(s.reflectivity >= 0.0 && s.reflectivity + s.diffuse <= 1.0))
          throw std::invalid_argument("dispersed reflectivity " + std::to_string(s.reflectivity) +
                                      " outside [0, 1 - diffuse]");
        break;
    }
  }
  if (m.forces && m.forces->uses(mission::ForceName::drag)) {
    // One spacecraft: the drag's mass is the SRP's (dispersed above) when [srp] has one.
    positive(d.drag_area_factor, "drag area");
    if (!(d.drag_coefficient_factor >= 0.0)) throw std::invalid_argument("dispersed drag coefficient is negative");
    m.forces->drag_coefficient *= d.drag_coefficient_factor;
    m.forces->drag_area_m2 *= d.drag_area_factor;
    m.forces->mass_kg = m.srp && m.srp->mass_kg > 0.0 ? m.srp->mass_kg : m.forces->mass_kg * d.mass_factor;
  }
  if (!(d.noise_factor >= 0.0)) throw std::invalid_argument("dispersed sensor noise factor is negative");
  m.sensors.position_noise_m *= d.noise_factor;
  for (Eigen::Index i = 0; i < m.sensors.bias_m.size() && i < 3; ++i)
    m.sensors.bias_m(i) += d.bias_m[static_cast<std::size_t>(i)];
  m.sensors.seed = d.sensor_seed;
  return m;
}

Scenario dispersed_scenario(const mission::Mission& dispersed, const Dispersion& d, const Scenario& nominal) {
  Scenario sc = build_scenario(dispersed, &nominal);
  sc.record_trace = false;  // metrics only
  if (d.thrust_scale != 1.0 || d.thrust_misalignment_rad != 0.0) {
    const double ct = std::cos(d.thrust_misalignment_rad), st = std::sin(d.thrust_misalignment_rad);
    Eigen::Matrix3d map = Eigen::Matrix3d::Identity();
    // A rotation about z (the orbit normal of planar missions); explicit plants: the scale only.
    if (sc.physical) map.topLeftCorner<2, 2>() << ct, -st, st, ct;
    sc.thrust_map = d.thrust_scale * map;
  }
  return sc;
}

}  // namespace srpctl::hostsim
