// [firmware]: the arithmetics to emit, the declared signal ranges the q31 formats are chosen from, and the
// innovation gate.
#include <algorithm>
#include <string>

#include "sections/sections.hpp"
#include "srpctl/firmware/controller.hpp"
#include "validate.hpp"

namespace srpctl::mission {

FirmwareSection read_firmware_section(const TomlDocument& toml, const PlantSection& plant, const PlantDimensions& dims,
                                      const ObserverSection& observer) {
  const bool physical = is_physical(plant.model);
  const Section s(
      toml, "firmware",
      {"arithmetics", "position_error_range", "velocity_error_range", "state_error_range", "output_error_range",
       "command_range", "disturbance_range", "innovation_gate", "max_consecutive_rejections"});
  FirmwareSection out;
  if (const auto arithmetics = s.keywords<Arithmetic>("arithmetics", "arithmetics")) {
    out.arithmetics = arithmetics->value;
    // double is always emitted: the design the other arithmetics are judged against, and the model the
    // firmware's own tests and examples fly (docs/mission-format.md).
    if (std::find(out.arithmetics.begin(), out.arithmetics.end(), Arithmetic::float64) == out.arithmetics.end())
      out.arithmetics.insert(out.arithmetics.begin(), Arithmetic::float64);
  }
  const auto range = [&](std::string_view key, Eigen::Index length, const std::string& meaning,
                         const std::string& unit) {
    std::optional<Eigen::VectorXd> values;
    if (const auto v = s.number_or_vector(key, length, meaning)) {
      values = positive_entries(s, key, *v, "a range " + unit, false);
    }
    return values;
  };
  if (physical) {
    s.reject_unless(false, "state_error_range",
                    "is for explicit plants; expected position_error_range and velocity_error_range");
    s.reject_unless(false, "output_error_range", "is for explicit plants; expected position_error_range");
    const Eigen::Index d = plant.dimension;
    const auto position = range("position_error_range", d, "one per axis", "[m]");
    const auto velocity = range("velocity_error_range", d, "one per axis", "[m/s]");
    if (position.has_value() != velocity.has_value()) {
      const std::string given = position ? "position_error_range" : "velocity_error_range";
      const std::string other = position ? "velocity_error_range" : "position_error_range";
      s.fail(other, s.header(), "missing while " + given + " is given; expected both");
    }
    if (position) {
      out.state_error_range = Eigen::VectorXd(2 * d);
      *out.state_error_range << *position, *velocity;
      out.output_error_range = *position;
    }
  } else {
    s.reject_unless(false, "position_error_range",
                    "is for physical plants; expected state_error_range and output_error_range");
    s.reject_unless(false, "velocity_error_range", "is for physical plants; expected state_error_range");
    out.state_error_range = range("state_error_range", dims.states, "one per state", "[state units]");
    out.output_error_range = range("output_error_range", dims.outputs, "one per output", "[output units]");
  }
  out.command_range = range("command_range", dims.inputs, "one per input", "[m/s^2]");
  out.disturbance_range = range("disturbance_range", dims.disturbances, "one per column of G", "[m/s^2]");
  const bool q31 = std::find(out.arithmetics.begin(), out.arithmetics.end(), Arithmetic::q31) != out.arithmetics.end();
  if (q31 && dims.inputs > static_cast<Eigen::Index>(fw::kMaxQInputs))
    s.fail("arithmetics", s.header(),
           "lists \"q31\" for a plant of " + std::to_string(dims.inputs) + " inputs; expected at most " +
               std::to_string(fw::kMaxQInputs) + " inputs in q31 (the norm limit's sum), or no \"q31\"");
  if (q31) {
    const char* state_key = physical ? "position_error_range" : "state_error_range";
    if (!out.state_error_range) s.fail_missing(state_key, "declared signal ranges, as \"q31\" is emitted");
    if (!out.output_error_range) s.fail_missing("output_error_range", "declared signal ranges, as \"q31\" is emitted");
    if (!out.command_range) s.fail_missing("command_range", "declared signal ranges [m/s^2], as \"q31\" is emitted");
    if (!out.disturbance_range && observer.disturbance) {
      s.fail_missing("disturbance_range",
                     "declared signal ranges [m/s^2], as \"q31\" is emitted with observer.disturbance = true");
    }
  }
  if (const auto gate = s.number("innovation_gate")) {
    out.innovation_gate_m = positive(s, "innovation_gate", *gate, "a gate [m]");
  }
  if (const auto limit = s.integer("max_consecutive_rejections")) {
    if (!out.innovation_gate_m) {
      s.fail("max_consecutive_rejections", *limit, "is given without innovation_gate; expected innovation_gate too");
    }
    out.max_consecutive_rejections =
        static_cast<int>(integer_in(s, "max_consecutive_rejections", *limit, 1, 1000000, "a count"));
  }
  return out;
}

}  // namespace srpctl::mission
