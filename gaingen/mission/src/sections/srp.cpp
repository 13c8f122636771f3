// [srp]: the SRP model and its parameters, each allowed only with the model (and plant) that uses it.
#include <cmath>
#include <string>
#include <utility>

#include "sections/sections.hpp"
#include "srpctl/mission/plant.hpp"
#include "validate.hpp"

namespace srpctl::mission {

std::optional<SrpSection> read_srp_section(const TomlDocument& toml, const PlantSection& plant,
                                           const PlantDimensions& dims) {
  const Section s(toml, "srp",
                  {"model", "acceleration", "incidence", "acceleration_vector", "area", "mass", "cr", "reflectivity",
                   "diffuse", "solar_flux", "sun_direction", "shadow"});
  if (!s.present()) return std::nullopt;
  SrpSection srp;
  const auto model = s.keyword<SrpModel>("model");
  if (!model) s.fail_missing("model", keyword_list<SrpModel>("\"", " or "));
  srp.model = model->value;
  const bool physical = is_physical(plant.model);
  const Eigen::Index d = plant.dimension;
  const std::string model_name = "model = \"" + std::string(to_string(srp.model)) + "\"";
  if (!physical && srp.model != SrpModel::constant) {
    s.fail("model", *model,
           "is \"" + std::string(to_string(srp.model)) +
               "\" but the plant is explicit (no geometry); expected \"constant\" with acceleration_vector");
  }
  const bool is_constant = srp.model == SrpModel::constant;
  const bool is_plate = srp.model == SrpModel::flat_plate;
  const bool is_ball = srp.model == SrpModel::cannonball;
  s.reject_unless(is_constant, "acceleration",
                  "is not used by " + model_name + "; expected it only with model = \"constant\"");
  s.reject_unless(is_constant, "acceleration_vector",
                  "is not used by " + model_name + "; expected it only with model = \"constant\"");
  s.reject_unless(is_constant || is_plate, "incidence",
                  "is not used by " + model_name + "; expected it with \"constant\" or \"flat-plate\"");
  for (std::string_view key : {"area", "mass", "solar_flux"}) {
    s.reject_unless(!is_constant, key,
                    "is not used by " + model_name + "; expected it with \"cannonball\" or \"flat-plate\"");
  }
  s.reject_unless(is_ball, "cr", "is not used by " + model_name + "; expected it only with model = \"cannonball\"");
  s.reject_unless(is_plate, "reflectivity",
                  "is not used by " + model_name + "; expected it only with model = \"flat-plate\"");
  s.reject_unless(is_plate, "diffuse",
                  "is not used by " + model_name + "; expected it only with model = \"flat-plate\"");
  if (!physical) {
    s.reject_unless(false, "sun_direction",
                    "is given but the plant is explicit (no geometry); expected no sun_direction");
    s.reject_unless(false, "shadow", "is given but the plant is explicit (no geometry); expected no shadow");
  }

  if (const auto incidence = s.number("incidence")) {
    const double limit = std::acos(0.0);  // pi/2: the lit side must face the Sun
    if (!(std::abs(incidence->value) < limit)) {
      s.fail("incidence", *incidence,
             "is " + format_number(incidence->value) + "; expected an incidence angle [rad] with |incidence| < pi/2");
    }
    srp.incidence_rad = incidence->value;
  }
  if (is_constant) {
    const auto magnitude = s.number("acceleration");
    const Eigen::Index q = physical ? d : dims.disturbances;
    const auto vector = s.vector("acceleration_vector", q, physical ? "one per axis" : "one per column of G");
    if (magnitude && vector) {
      s.fail("acceleration_vector", *vector, "is given together with acceleration; expected one of them");
    }
    if (!magnitude && !vector) {
      s.fail_missing("acceleration", physical ? "acceleration [m/s^2] (with incidence [rad]) or acceleration_vector"
                                              : "acceleration_vector (one entry per column of G)");
    }
    if (magnitude) {
      if (!physical) {
        s.fail("acceleration", *magnitude,
               "needs a physical plant; expected acceleration_vector for an explicit plant");
      }
      srp.constant_magnitude_m_s2 = nonnegative(s, "acceleration", *magnitude, "an acceleration [m/s^2]");
      srp.constant_acceleration_m_s2 = paper_srp_acceleration_m_s2(*srp.constant_magnitude_m_s2, srp.incidence_rad, d);
    } else {
      s.reject_unless(false, "incidence",
                      "is given with acceleration_vector; expected incidence only with acceleration");
      srp.constant_acceleration_m_s2 = vector->value;
    }
  } else {
    const auto area = s.number("area");
    if (!area) s.fail_missing("area", "the illuminated area [m^2] > 0");
    srp.area_m2 = positive(s, "area", *area, "an area [m^2]");
    const auto mass = s.number("mass");
    if (!mass) s.fail_missing("mass", "the spacecraft mass [kg] > 0");
    srp.mass_kg = positive(s, "mass", *mass, "a mass [kg]");
    if (const auto flux = s.number("solar_flux")) {
      srp.solar_flux_W_m2 = positive(s, "solar_flux", *flux, "a solar flux [W/m^2]");
    }
    if (is_ball) {
      const auto cr = s.number("cr");
      if (!cr) s.fail_missing("cr", "the radiation-pressure coefficient Cr in [1, 2]");
      srp.cr = in_range(s, "cr", *cr, 1.0, 2.0, true, "a radiation-pressure coefficient");
    } else {
      const auto rho = s.number("reflectivity");
      if (!rho) s.fail_missing("reflectivity", "the specular reflectivity in [0, 1]");
      srp.reflectivity = in_range(s, "reflectivity", *rho, 0.0, 1.0, true, "a reflectivity");
      if (const auto diffuse = s.number("diffuse")) {
        srp.diffuse = in_range(s, "diffuse", *diffuse, 0.0, 1.0, true, "a diffuse reflectivity");
        if (!(srp.reflectivity + srp.diffuse <= 1.0)) {
          s.fail("diffuse", *diffuse,
                 "is " + format_number(srp.diffuse) + " with reflectivity " + format_number(srp.reflectivity) +
                     "; expected specular + diffuse <= 1 (the rest is absorbed)");
        }
      }
    }
  }
  if (physical) {
    srp.sun_direction = Eigen::VectorXd::Unit(d, 0);
    if (const auto sun = s.vector("sun_direction", d, "one per axis")) {
      const double norm = sun->value.norm();
      if (!(norm > 0.0)) s.fail("sun_direction", *sun, "is the zero vector; expected a direction (it is normalized)");
      srp.sun_direction = sun->value / norm;
      srp.sun_direction_given = true;
    }
    if (const auto shadow = s.keyword<ShadowModel>("shadow")) {
      if (shadow->value == ShadowModel::conical && !toml.root.contains("forces")) {
        s.fail("shadow", *shadow,
               "is \"conical\" without [forces]; expected \"none\" or \"cylindrical\" (the cone needs the Sun's "
               "position, which [forces] takes from the ephemeris at mission.epoch)");
      }
      srp.shadow = shadow->value;
    }
  }
  return srp;
}

}  // namespace srpctl::mission
