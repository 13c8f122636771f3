// [sensors] (the position measurement's noise, bias, dropouts, quantization) and [actuators] (saturation and
// delay of the commanded acceleration).
#include "sections/sections.hpp"
#include "validate.hpp"

namespace srpctl::mission {

SensorsSection read_sensors_section(const TomlDocument& toml, const PlantDimensions& dims) {
  const Section s(toml, "sensors", {"position_noise", "bias", "dropout_probability", "quantization", "seed"});
  SensorsSection out;
  const Eigen::Index p = dims.outputs;
  out.position_noise_m = Eigen::VectorXd::Zero(p);
  if (const auto noise = s.number_or_vector("position_noise", p, "one per measured output")) {
    out.position_noise_m = positive_entries(s, "position_noise", *noise, "a noise standard deviation [m]", true);
  }
  out.bias_m = Eigen::VectorXd::Zero(p);
  if (const auto bias = s.number_or_vector("bias", p, "one per measured output")) out.bias_m = bias->value;
  if (const auto dropout = s.number("dropout_probability")) {
    out.dropout_probability = in_range(s, "dropout_probability", *dropout, 0.0, 1.0, false, "a probability");
  }
  if (const auto q = s.number("quantization")) {
    out.quantization_m = nonnegative(s, "quantization", *q, "a quantization step [m]");
  }
  out.seed = seed_value(s, "seed", out.seed);
  return out;
}

ActuatorsSection read_actuators_section(const TomlDocument& toml, const PlantDimensions& dims) {
  const Section s(toml, "actuators", {"max_acceleration", "max_norm", "delay_samples"});
  ActuatorsSection out;
  if (const auto limit = s.number_or_vector("max_acceleration", dims.inputs, "one per input")) {
    out.max_acceleration_m_s2 = positive_entries(s, "max_acceleration", *limit, "an acceleration limit [m/s^2]", false);
  }
  if (const auto norm = s.number("max_norm")) {
    out.max_norm_m_s2 = positive(s, "max_norm", *norm, "an acceleration limit [m/s^2]");
  }
  if (const auto delay = s.integer("delay_samples")) {
    out.delay_samples = static_cast<int>(integer_in(s, "delay_samples", *delay, 0, 1000, "a delay in samples"));
  }
  return out;
}

}  // namespace srpctl::mission
