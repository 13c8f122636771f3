// [controller]: the sample time and the state-feedback design (LQR weights, poles, H-infinity backoff).
#include <string>

#include "sections/sections.hpp"
#include "validate.hpp"

namespace srpctl::mission {

ControllerSection read_controller_section(const TomlDocument& toml, const PlantDimensions& dims) {
  const Section s(toml, "controller", {"sample_time", "design", "Q", "R", "poles", "gamma_backoff"});
  if (!s.present()) s.fail_missing_table("at least sample_time");
  ControllerSection c;
  const auto sample_time = s.number("sample_time");
  if (!sample_time) s.fail_missing("sample_time", "the controller sample time [s] > 0");
  c.sample_time_s = positive(s, "sample_time", *sample_time, "a sample time [s]");
  if (const auto design = s.keyword<ControllerDesign>("design")) c.design = design->value;
  c.Q = Eigen::MatrixXd::Identity(dims.states, dims.states);
  if (const auto Q = s.matrix("Q")) {
    check_shape(s, "Q", *Q, dims.states, dims.states, "one row and column per plant state");
    check_symmetric_definite(s, "Q", *Q, false);
    c.Q = Q->value;
  }
  c.R = Eigen::MatrixXd::Identity(dims.inputs, dims.inputs);
  if (const auto R = s.matrix("R")) {
    check_shape(s, "R", *R, dims.inputs, dims.inputs, "one row and column per plant input");
    check_symmetric_definite(s, "R", *R, true);
    c.R = R->value;
  }
  if (const auto poles = s.poles("poles")) {
    check_poles(s, "poles", *poles, static_cast<std::size_t>(dims.states), "one per plant state");
    c.poles = poles->value;
  } else if (c.design == ControllerDesign::place) {
    s.fail_missing("poles", std::to_string(dims.states) + " continuous-time poles for design = \"place\"");
  }
  if (const auto backoff = s.number("gamma_backoff")) {
    if (!(backoff->value > 1.0)) {
      s.fail("gamma_backoff", *backoff,
             "is " + format_number(backoff->value) +
                 "; expected a factor > 1 (gamma = backoff * gamma_min; at gamma_min the "
                 "Riccati solution does not exist)");
    }
    c.gamma_backoff = backoff->value;
  }
  return c;
}

}  // namespace srpctl::mission
