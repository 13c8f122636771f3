// [montecarlo]: the run count, seed and 1-sigma dispersions of a campaign.
#include <string_view>
#include <utility>

#include "sections/sections.hpp"
#include "validate.hpp"

namespace srpctl::mission {

MonteCarloSection read_montecarlo_section(const TomlDocument& toml, const std::optional<SrpSection>& srp,
                                          const std::optional<ForcesSection>& forces) {
  const Section s(
      toml, "montecarlo",
      {"runs", "seed", "injection_position_sigma", "injection_velocity_sigma", "srp_area_sigma", "srp_mass_sigma",
       "srp_reflectivity_sigma", "srp_incidence_sigma", "sensor_noise_sigma", "sensor_bias_sigma", "thrust_scale_sigma",
       "thrust_misalignment_sigma", "drag_coefficient_sigma", "drag_area_sigma"});
  MonteCarloSection out;
  out.declared = s.present();
  if (const auto runs = s.integer("runs")) {
    out.runs = static_cast<int>(integer_in(s, "runs", *runs, 1, 10000000, "a run count"));
  }
  out.seed = seed_value(s, "seed", out.seed);
  const std::pair<std::string_view, double*> sigmas[] = {
      {"injection_position_sigma", &out.injection_position_sigma_m},
      {"injection_velocity_sigma", &out.injection_velocity_sigma_m_s},
      {"srp_area_sigma", &out.srp_area_sigma},
      {"srp_mass_sigma", &out.srp_mass_sigma},
      {"srp_reflectivity_sigma", &out.srp_reflectivity_sigma},
      {"srp_incidence_sigma", &out.srp_incidence_sigma_rad},
      {"sensor_noise_sigma", &out.sensor_noise_sigma},
      {"sensor_bias_sigma", &out.sensor_bias_sigma_m},
      {"thrust_scale_sigma", &out.thrust_scale_sigma},
      {"thrust_misalignment_sigma", &out.thrust_misalignment_sigma_rad},
      {"drag_coefficient_sigma", &out.drag_coefficient_sigma},
      {"drag_area_sigma", &out.drag_area_sigma}};
  for (const auto& [key, target] : sigmas) {
    if (const auto v = s.number(key)) *target = nonnegative(s, key, *v, "a standard deviation");
  }
  for (std::string_view key : {"srp_area_sigma", "srp_mass_sigma", "srp_reflectivity_sigma"}) {
    if (s.has(key) && !srp) {
      s.fail(key, position_of(*s.get(key)),
             "disperses SRP parameters but there is no [srp]; expected an [srp] section");
    }
  }
  const bool drag = forces && forces->uses(ForceName::drag);
  for (std::string_view key : {"drag_coefficient_sigma", "drag_area_sigma"}) {
    if (s.has(key) && !drag) {
      s.fail(key, position_of(*s.get(key)),
             "disperses drag parameters but forces.models has no \"drag\"; expected \"drag\" in [forces] models");
    }
  }
  return out;
}

}  // namespace srpctl::mission
