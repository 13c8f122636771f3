// [guidance] (the Lambert arc a physical plant follows) and [scenario] (where the run starts: the MECO state
// and injection errors, or an explicit plant's initial state; how long it runs and how exactly). The target and
// the MECO state are Cartesian or classical orbital elements (target_elements, meco_elements), one form each.
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "sections/sections.hpp"
#include "srpctl/mission/orbital_elements.hpp"
#include "validate.hpp"

namespace srpctl::mission {
namespace {

// The inertial state that the orbital elements at `parent`'s `key` give (orbital_elements.hpp), each element
// checked at its value first; nullopt when the key is absent. For plant.dimension = 2 the orbit must lie in the
// x-y plane: i = 0 (counter-clockwise about +z) or 180 (clockwise), raan = 0; the state is then its x and y.
std::optional<InertialState> read_orbital_elements(const Section& parent, std::string_view key, double mu_m3_s2,
                                                   int dimension) {
  const Section s(parent, key, {"a", "e", "i", "raan", "argp", "nu"},
                  "a table of the orbital elements a [m], e [-], i, raan, argp, nu [deg]");
  if (!s.present()) return std::nullopt;
  const auto element = [&s](std::string_view name, const std::string& expected) {
    const auto v = s.number(name);
    if (!v) s.fail_missing(name, expected);
    return *v;
  };
  OrbitalElements el;
  const auto a = element("a", "the semi-major axis a [m] > 0");
  el.a_m = positive(s, "a", a, "a semi-major axis [m] (an ellipse or a circle)");
  const auto e = element("e", "the eccentricity e [-] in [0, 1)");
  if (!(e.value >= 0.0 && e.value < 1.0)) {
    s.fail("e", e,
           "is " + format_number(e.value) + "; expected an eccentricity [-] in [0, 1), a circle or an ellipse" +
               (e.value >= 1.0 ? " (e = 1, a parabola, and e > 1, a hyperbola, are not supported)" : ""));
  }
  el.e = e.value;
  const auto i = element("i", "the inclination i [deg] in [0, 180]");
  el.i_deg = in_range(s, "i", i, 0.0, 180.0, true, "an inclination [deg]");
  const auto raan = element("raan", "the right ascension of the ascending node raan [deg]");
  el.raan_deg = in_range(s, "raan", raan, -360.0, 360.0, true, "an angle [deg] within one turn");
  const auto argp = element("argp", "the argument of periapsis argp [deg]");
  el.argp_deg = in_range(s, "argp", argp, -360.0, 360.0, true, "an angle [deg] within one turn");
  const auto nu = element("nu", "the true anomaly nu [deg]");
  el.nu_deg = in_range(s, "nu", nu, -360.0, 360.0, true, "an angle [deg] within one turn");
  if (dimension == 2) {
    if (el.i_deg != 0.0 && el.i_deg != 180.0) {
      s.fail("i", i,
             "is " + format_number(el.i_deg) +
                 " but plant.dimension = 2 (the orbit is the x-y plane); expected 0 (motion counter-clockwise about "
                 "+z) or 180 (clockwise)");
    }
    if (el.raan_deg != 0.0) {
      s.fail("raan", raan,
             "is " + format_number(el.raan_deg) +
                 " but plant.dimension = 2 has no node; expected 0 (argp is then the periapsis angle from +x, "
                 "in the direction of motion)");
    }
  }
  InertialState state;
  try {
    state = state_from_elements(el, mu_m3_s2);
  } catch (const std::invalid_argument&) {  // every other precondition is checked above: an overflow
    s.fail("a", a, "is " + format_number(el.a_m) + ", too large: the state overflows; expected a smaller a [m]");
  }
  return state;
}

// Fails when `elements` and `cartesian` of `s` are both given: each form defines the quantity alone.
void reject_both_forms(const Section& s, std::string_view elements, std::string_view cartesian,
                       const std::string& expected) {
  if (s.has(elements) && s.has(cartesian)) {
    s.fail(elements, position_of(*s.get(elements)),
           "is given together with " + s.qualified(cartesian) + "; expected one of them: " + expected);
  }
}

}  // namespace

std::optional<GuidanceSection> read_guidance_section(const TomlDocument& toml, const MissionSection& mission,
                                                     const PlantSection& plant,
                                                     const std::optional<ForcesSection>& forces) {
  const Section s(toml, "guidance",
                  {"target_position", "target_elements", "time_of_flight", "revolutions", "retrograde", "branch",
                   "reference", "retarget_at"});
  if (!is_physical(plant.model)) {
    if (s.present()) {
      throw InputError(s.file(), s.header(), "guidance",
                       "is given but the plant is explicit (no reference arc); expected no [guidance]");
    }
    return std::nullopt;
  }
  if (!s.present()) {
    s.fail_missing_table(
        "target_position (or target_elements) and time_of_flight (a physical plant follows a Lambert arc)");
  }
  const Eigen::Index d = plant.dimension;
  GuidanceSection g;
  reject_both_forms(s, "target_elements", "target_position",
                    "the arc's end point as target_position [m] or as the orbital elements of an orbit through it");
  if (const auto elements = read_orbital_elements(s, "target_elements", mission.mu_m3_s2, plant.dimension)) {
    g.target_position_m = elements->r_m.head(d);  // the velocity there is not used: the arc's is Lambert's
  } else {
    const auto target = s.vector("target_position", d, "one per axis, plant.dimension = " + std::to_string(d));
    if (!target) s.fail_missing("target_position", "the arc's end point [m], or target_elements");
    g.target_position_m = target->value;
  }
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
  if (const auto reference = s.keyword<GuidanceReference>("reference")) {
    if (reference->value == GuidanceReference::corrected && !forces) {
      s.fail("reference", *reference,
             "is \"corrected\" without [forces]; expected \"kepler\" (without [forces] the truth's orbit is the "
             "Kepler arc itself)");
    }
    g.reference = reference->value;
  }
  if (const auto at = s.number("retarget_at")) {
    const double t = positive(s, "retarget_at", *at, "a time after MECO [s]");
    if (!(t < g.time_of_flight_s))
      s.fail("retarget_at", *at, "is not before the arrival; expected 0 < retarget_at < time_of_flight");
    if (g.reference == GuidanceReference::corrected)
      s.fail("retarget_at", *at,
             "is given with reference = \"corrected\": the firmware's Lambert solve is two-body and would discard the "
             "correction; expected reference = \"kepler\" (or no retarget_at)");
    if (plant.model == PlantModel::clohessy_wiltshire)
      s.fail("retarget_at", *at,
             "is given for a clohessy-wiltshire plant, whose commands are in the reference's Hill frame (a new arc "
             "would turn it); expected a gravity-gradient or paper plant (or no retarget_at)");
    g.retarget_at_s = t;
  }
  return g;
}

ScenarioSection read_scenario_section(const TomlDocument& toml, const MissionSection& mission,
                                      const PlantSection& plant, const PlantDimensions& dims,
                                      const std::optional<GuidanceSection>& guidance,
                                      const ControllerSection& controller) {
  const Section s(toml, "scenario",
                  {"meco_position", "meco_velocity", "meco_elements", "injection_position_error",
                   "injection_velocity_error", "initial_state", "horizon", "relative_tolerance", "absolute_tolerance"});
  ScenarioSection sc;
  const bool physical = is_physical(plant.model);
  if (physical) {
    if (!s.present()) {
      s.fail_missing_table("meco_position or meco_elements (the linearization point of a physical plant)");
    }
    const Eigen::Index d = plant.dimension;
    const std::string axes = "one per axis, plant.dimension = " + std::to_string(d);
    s.reject_unless(false, "initial_state",
                    "is for explicit plants; expected meco_position, meco_velocity and injection errors");
    const std::string one_form = "the MECO state as meco_position [m] (with meco_velocity [m/s]) or as meco_elements";
    reject_both_forms(s, "meco_elements", "meco_position", one_form);
    reject_both_forms(s, "meco_elements", "meco_velocity", one_form);
    if (const auto elements = read_orbital_elements(s, "meco_elements", mission.mu_m3_s2, plant.dimension)) {
      sc.meco_position_m = elements->r_m.head(d);  // |r| = a (1 - e^2) / (1 + e cos nu) > 0
      sc.meco_velocity_m_s = elements->v_m_s.head(d);
    } else {
      const auto position = s.vector("meco_position", d, axes);
      if (!position) s.fail_missing("meco_position", "the MECO position [m], or meco_elements");
      if (!(position->value.norm() > 0.0)) {
        s.fail("meco_position", *position, "is the origin; expected a position off the central body's centre");
      }
      sc.meco_position_m = position->value;
      if (const auto velocity = s.vector("meco_velocity", d, axes)) sc.meco_velocity_m_s = velocity->value;
    }
    sc.injection_position_error_m = Eigen::VectorXd::Zero(d);
    if (const auto e = s.vector("injection_position_error", d, axes)) sc.injection_position_error_m = e->value;
    sc.injection_velocity_error_m_s = Eigen::VectorXd::Zero(d);
    if (const auto e = s.vector("injection_velocity_error", d, axes)) sc.injection_velocity_error_m_s = e->value;
    sc.horizon_s = guidance->time_of_flight_s;
  } else {
    for (std::string_view key :
         {"meco_position", "meco_velocity", "meco_elements", "injection_position_error", "injection_velocity_error"}) {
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
  // guidance.retarget_at happens at its nearest sample (the onboard table's): within the horizon, before the arrival.
  if (guidance && guidance->retarget_at_s) {
    const double T = controller.sample_time_s;
    const double at_s = std::max(1.0, std::round(*guidance->retarget_at_s / T)) * T;
    const auto at = s.number("horizon");
    if (at_s > sc.horizon_s)
      s.fail("horizon", at ? at->position() : s.header(),
             "is " + format_number(sc.horizon_s) + " s, before guidance.retarget_at's sample at " +
                 format_number(at_s) + " s; expected the retargeting within the horizon");
    if (!(at_s < guidance->time_of_flight_s))
      s.fail("horizon", at ? at->position() : s.header(),
             "allows guidance.retarget_at, but its nearest sample, " + format_number(at_s) +
                 " s, is not before guidance.time_of_flight = " + format_number(guidance->time_of_flight_s) +
                 " s; expected retarget_at at least half a sample before the arrival");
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
