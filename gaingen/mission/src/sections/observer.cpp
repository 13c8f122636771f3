// [observer] (the estimator's design, poles and disturbance states) and [kalman] (its noise model when the
// design is "kalman").
#include <algorithm>
#include <string>
#include <utility>

#include "sections/sections.hpp"
#include "srpctl/link/messages.hpp"
#include "validate.hpp"

namespace srpctl::mission {
namespace {

// The disturbance states' poles when only the plant states' are given: real, at 0.8 times the real part
// of the slowest given pole, spread by 5 % so that they are distinct (s_i = 0.8 Re(s_slowest) (1 + 0.05 i)).
// Slower than the state estimate, so that the disturbance estimate does not chase measurement noise,
// and close enough that it converges within a few observer time constants.
void derive_disturbance_poles(std::vector<std::complex<double>>& poles, Eigen::Index q) {
  double slowest = poles.front().real();
  for (const auto& p : poles) slowest = std::max(slowest, p.real());
  for (Eigen::Index i = 0; i < q; ++i) poles.emplace_back(0.8 * slowest * (1.0 + 0.05 * static_cast<double>(i)), 0.0);
}

}  // namespace

ObserverSection read_observer_section(const TomlDocument& toml, const PlantDimensions& dims) {
  const Section s(toml, "observer", {"design", "poles", "disturbance"});
  if (!s.present()) s.fail_missing_table("at least poles (design = \"place\") or design = \"kalman\"");
  ObserverSection o;
  if (const auto design = s.keyword<ObserverDesign>("design")) o.design = design->value;
  if (const auto disturbance = s.boolean("disturbance")) o.disturbance = disturbance->value;
  const Eigen::Index n = dims.states;
  const Eigen::Index count = n + (o.disturbance ? dims.disturbances : 0);
  if (count > static_cast<Eigen::Index>(link::kMaxStates))
    s.fail("disturbance", s.header(),
           "gives " + std::to_string(count) + " estimate states (" + std::to_string(n) + " plant" +
               (o.disturbance ? " + " + std::to_string(dims.disturbances) + " disturbance" : "") +
               "); expected at most " + std::to_string(link::kMaxStates) +
               ", the most the firmware's HIL link carries (docs/protocol.md)");
  const std::string why = o.disturbance ? std::to_string(n) + " plant states + " + std::to_string(dims.disturbances) +
                                              " disturbance states, as disturbance = true"
                                        : "one per plant state, as disturbance = false";
  if (const auto poles = s.poles("poles")) {
    // With disturbance states, n poles are accepted too (docs/design.md 2.2's own example): the q disturbance
    // poles are then derived, see derive_disturbance_poles.
    const bool plant_only = o.disturbance && poles->value.size() == static_cast<std::size_t>(n);
    check_poles(s, "poles", *poles, plant_only ? static_cast<std::size_t>(n) : static_cast<std::size_t>(count),
                o.disturbance ? why + " (or " + std::to_string(n) + ", the plant states' alone)" : why);
    o.poles = poles->value;
    if (plant_only) {
      o.disturbance_poles_derived = true;
      derive_disturbance_poles(o.poles, dims.disturbances);
    }
  } else if (o.design == ObserverDesign::place) {
    s.fail_missing("poles", std::to_string(count) + " continuous-time poles (" + why + ") for design = \"place\"");
  }
  return o;
}

std::optional<KalmanSection> read_kalman_section(const TomlDocument& toml, const PlantDimensions& dims,
                                                 const ObserverSection& observer) {
  const Section s(toml, "kalman", {"process_noise", "measurement_noise", "disturbance_noise"});
  if (!s.present()) {
    if (observer.design == ObserverDesign::kalman) {
      s.fail_missing_table("process_noise and measurement_noise, as observer.design = \"kalman\"");
    }
    return std::nullopt;
  }
  KalmanSection k;
  const auto process = s.matrix("process_noise");
  if (!process) s.fail_missing("process_noise", "the covariance of the noise entering through G [(m/s^2)^2]");
  check_shape(s, "process_noise", *process, dims.disturbances, dims.disturbances, "one per column of G");
  check_symmetric_definite(s, "process_noise", *process, false);
  k.process_noise = process->value;
  const auto measurement = s.matrix("measurement_noise");
  if (!measurement) s.fail_missing("measurement_noise", "the covariance of the position measurement noise [m^2]");
  check_shape(s, "measurement_noise", *measurement, dims.outputs, dims.outputs, "one per measured output");
  check_symmetric_definite(s, "measurement_noise", *measurement, true);
  k.measurement_noise = measurement->value;
  if (observer.disturbance) {
    const auto disturbance = s.matrix("disturbance_noise");
    if (!disturbance) {
      s.fail_missing("disturbance_noise",
                     "the random-walk covariance of the disturbance states [(m/s^2)^2], as observer.disturbance = "
                     "true");
    }
    check_shape(s, "disturbance_noise", *disturbance, dims.disturbances, dims.disturbances,
                "one per disturbance state");
    check_symmetric_definite(s, "disturbance_noise", *disturbance, false);
    k.disturbance_noise = disturbance->value;
  } else {
    s.reject_unless(false, "disturbance_noise",
                    "is given but observer.disturbance = false; expected no disturbance_noise");
  }
  return k;
}

}  // namespace srpctl::mission
