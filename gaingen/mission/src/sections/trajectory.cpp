// [guidance] (the Lambert arc a physical plant follows) and [scenario] (where the run starts: the MECO state
// and injection errors, or an explicit plant's initial state; how long it runs and how exactly).
#include <string>
#include <utility>

#include "sections/sections.hpp"
#include "validate.hpp"

namespace srpctl::mission {

std::optional<GuidanceSection> read_guidance_section(const TomlDocument& toml, const PlantSection& plant) {
  const Section s(toml, "guidance", {"target_position", "time_of_flight", "revolutions", "retrograde", "branch"});
  if (!is_physical(plant.model)) {
    if (s.present()) {
      throw InputError(s.file(), s.header(), "guidance",
                       "is given but the plant is explicit (no reference arc); expected no [guidance]");
    }
    return std::nullopt;
  }
  if (!s.present()) s.fail_missing_table("target_position and time_of_flight (a physical plant follows a Lambert arc)");
  const Eigen::Index d = plant.dimension;
  GuidanceSection g;
  const auto target = s.vector("target_position", d, "one per axis, plant.dimension = " + std::to_string(d));
  if (!target) s.fail_missing("target_position", "the arc's end point [m]");
  g.target_position_m = target->value;
  const auto tof = s.number("time_of_flight");
  if (!tof) s.fail_missing("time_of_flight", "the time of flight of the Lambert arc [s] > 0");
  g.time_of_flight_s = positive(s, "time_of_flight", *tof, "a time of flight [s]");
  if (const auto revs = s.integer("revolutions")) {
    g.revolutions = static_cast<int>(integer_in(s, "revolutions", *revs, 0, 100, "a revolution count"));
  }
  if (const auto retro = s.boolean("retrograde")) g.retrograde = retro->value;
  if (const auto branch = s.keyword<LambertBranch>("branch")) {
    if (g.revolutions == 0) {
      s.fail("branch", *branch, "is given but revolutions = 0 has a single solution; expected revolutions > 0");
    }
    g.branch = branch->value;
  }
  return g;
}

ScenarioSection read_scenario_section(const TomlDocument& toml, const PlantSection& plant, const PlantDimensions& dims,
                                      const std::optional<GuidanceSection>& guidance,
                                      const ControllerSection& controller) {
  const Section s(toml, "scenario",
                  {"meco_position", "meco_velocity", "injection_position_error", "injection_velocity_error",
                   "initial_state", "horizon", "relative_tolerance", "absolute_tolerance"});
  ScenarioSection sc;
  const bool physical = is_physical(plant.model);
  if (physical) {
    if (!s.present()) s.fail_missing_table("meco_position (the linearization point of a physical plant)");
    const Eigen::Index d = plant.dimension;
    const std::string axes = "one per axis, plant.dimension = " + std::to_string(d);
    s.reject_unless(false, "initial_state",
                    "is for explicit plants; expected meco_position, meco_velocity and injection errors");
    const auto position = s.vector("meco_position", d, axes);
    if (!position) s.fail_missing("meco_position", "the MECO position [m]");
    if (!(position->value.norm() > 0.0)) {
      s.fail("meco_position", *position, "is the origin; expected a position off the central body's centre");
    }
    sc.meco_position_m = position->value;
    if (const auto velocity = s.vector("meco_velocity", d, axes)) sc.meco_velocity_m_s = velocity->value;
    sc.injection_position_error_m = Eigen::VectorXd::Zero(d);
    if (const auto e = s.vector("injection_position_error", d, axes)) sc.injection_position_error_m = e->value;
    sc.injection_velocity_error_m_s = Eigen::VectorXd::Zero(d);
    if (const auto e = s.vector("injection_velocity_error", d, axes)) sc.injection_velocity_error_m_s = e->value;
    sc.horizon_s = guidance->time_of_flight_s;
  } else {
    for (std::string_view key :
         {"meco_position", "meco_velocity", "injection_position_error", "injection_velocity_error"}) {
      s.reject_unless(false, key, "is for physical plants (no geometry in an explicit plant); expected initial_state");
    }
    sc.initial_state = Eigen::VectorXd::Zero(dims.states);
    if (const auto x0 = s.vector("initial_state", dims.states, "one per state of A")) sc.initial_state = x0->value;
  }
  if (const auto horizon = s.number("horizon")) {
    sc.horizon_s = positive(s, "horizon", *horizon, "a simulated time span [s]");
  } else if (!physical) {
    s.fail_missing("horizon", "the simulated time span [s] > 0");
  }
  if (!(sc.horizon_s >= controller.sample_time_s)) {
    const auto at = s.number("horizon");
    s.fail("horizon", at ? at->position() : s.header(),
           "is " + format_number(sc.horizon_s) + " s, shorter than controller.sample_time = " +
               format_number(controller.sample_time_s) + " s; expected at least one sample");
  }
  if (const auto rtol = s.number("relative_tolerance")) {
    sc.relative_tolerance =
        in_range(s, "relative_tolerance", *rtol, 1e-14, 1e-3, true, "an integrator relative tolerance");
  }
  if (const auto atol = s.number("absolute_tolerance")) {
    sc.absolute_tolerance = positive(s, "absolute_tolerance", *atol, "an integrator absolute tolerance [m, m/s]");
  }
  return sc;
}

}  // namespace srpctl::mission
