// SRP models and cylindrical shadow (see srp.hpp).
#include "srpctl/astro/srp.hpp"

#include <cmath>
#include <string>

#include "srpctl/astro/state.hpp"

namespace srpctl::astro {
namespace {

void check_unit(const Eigen::Vector3d& u, const char* what) {
  if (!u.allFinite() || std::abs(u.norm() - 1.0) > 1e-9)
    throw AstroError(std::string("srp: ") + what + " must be a unit vector");
}

void check_body(double area_m2, double mass_kg) {
  if (!(area_m2 >= 0.0) || !std::isfinite(area_m2)) throw AstroError("srp: area must be non-negative and finite");
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) throw AstroError("srp: mass must be positive and finite");
}

void check_optics(const FlatPlateSrp& p) {
  check_body(p.area_m2, p.mass_kg);
  if (!(p.specular >= 0.0) || !(p.diffuse >= 0.0) || !(p.specular + p.diffuse <= 1.0))
    throw AstroError("srp: flat plate needs specular >= 0, diffuse >= 0 and specular + diffuse <= 1");
}

}  // namespace

double solar_radiation_pressure(double sun_distance_m) {
  if (!(sun_distance_m > 0.0) || !std::isfinite(sun_distance_m))
    throw AstroError("srp: the Sun distance must be positive");
  const double ratio = kAstronomicalUnit / sun_distance_m;
  return kSolarFlux1AU / kSpeedOfLight * ratio * ratio;
}

Eigen::Vector3d cannonball_acceleration(const CannonballSrp& body, const Eigen::Vector3d& sun_unit_N,
                                        double pressure_N_m2) {
  check_body(body.area_m2, body.mass_kg);
  check_unit(sun_unit_N, "the Sun direction");
  if (!(body.cr >= 0.0) || !std::isfinite(body.cr)) throw AstroError("srp: Cr must be non-negative and finite");
  return -body.cr * body.area_m2 / body.mass_kg * pressure_N_m2 * sun_unit_N;
}

PlateComponents flat_plate_components(const FlatPlateSrp& plate, double incidence_rad, double pressure_N_m2) {
  check_optics(plate);
  if (!(incidence_rad >= 0.0 && incidence_rad <= 1.5707963267948966))
    throw AstroError("srp: the incidence angle must lie in [0, pi/2] rad");
  const double c = std::cos(incidence_rad);
  const double s = std::sin(incidence_rad);
  const double pa = pressure_N_m2 * plate.area_m2 / plate.mass_kg;
  return {-pa * ((1.0 + plate.specular) * c * c + 2.0 / 3.0 * plate.diffuse * c), -pa * (1.0 - plate.specular) * c * s};
}

Eigen::Vector3d flat_plate_acceleration(const FlatPlateSrp& plate, const Eigen::Vector3d& normal_unit_N,
                                        const Eigen::Vector3d& sun_unit_N, double pressure_N_m2) {
  check_optics(plate);
  check_unit(normal_unit_N, "the plate normal");
  check_unit(sun_unit_N, "the Sun direction");
  double cos_theta = normal_unit_N.dot(sun_unit_N);
  const Eigen::Vector3d n = cos_theta < 0.0 ? Eigen::Vector3d(-normal_unit_N) : normal_unit_N;
  cos_theta = std::abs(cos_theta);
  const double pa = pressure_N_m2 * plate.area_m2 / plate.mass_kg;
  return -pa * cos_theta *
         ((1.0 - plate.specular) * sun_unit_N + 2.0 * (plate.specular * cos_theta + plate.diffuse / 3.0) * n);
}

Eigen::Vector3d paper_constant_srp(double w_m_s2, double theta0_rad) {
  const double c = std::cos(theta0_rad);
  return Eigen::Vector3d(w_m_s2 * c * c, w_m_s2 * std::sin(theta0_rad) * c, 0.0);
}

double cylindrical_illumination(const Eigen::Vector3d& r_N, const Eigen::Vector3d& sun_unit_N, double body_radius_m) {
  check_unit(sun_unit_N, "the Sun direction");
  const double along = r_N.dot(sun_unit_N);
  if (along >= 0.0) return 1.0;
  return (r_N - along * sun_unit_N).norm() < body_radius_m ? 0.0 : 1.0;
}

Eigen::Vector3d srp_acceleration(const SrpModel& model, const Eigen::Vector3d& r_N) {
  if (model.shadow && cylindrical_illumination(r_N, model.sun_unit_N, model.shadow_radius_m) == 0.0)
    return Eigen::Vector3d::Zero();
  switch (model.kind) {
    case SrpKind::constant:
      return model.constant_N;
    case SrpKind::cannonball:
      return cannonball_acceleration(model.cannonball, model.sun_unit_N,
                                     solar_radiation_pressure(model.sun_distance_m));
    case SrpKind::flat_plate:
      return flat_plate_acceleration(model.plate, model.plate_normal_N, model.sun_unit_N,
                                     solar_radiation_pressure(model.sun_distance_m));
    case SrpKind::none:
      break;
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace srpctl::astro
