// One reader per section of a mission file (docs/mission-format.md), each returning its section from the
// TOML document and the sections it depends on, passed in const. The dependencies fix the order in which
// parse_mission calls them, and so which error of a file with several is reported:
//   mission, plant (-> dimensions), controller, observer, kalman, srp, forces, guidance, scenario, sensors,
//   actuators, firmware, montecarlo.
// Each throws InputError (toml_section.hpp) for the first bad key it finds. Internal to srpctl::mission.
#pragma once

#include <optional>

#include "srpctl/mission/mission.hpp"
#include "toml_section.hpp"

namespace srpctl::mission {

// Physical plants (paper, gravity-gradient, clohessy-wiltshire) have a geometry: positions, a Sun, a reference arc.
inline bool is_physical(PlantModel model) { return model != PlantModel::explicit_matrices; }

MissionSection read_mission_section(const TomlDocument& toml);
PlantSection read_plant_section(const TomlDocument& toml);
// n = 2d, m = p = q = d for a physical plant of dimension d; the sizes of A, B, C, G for an explicit one.
PlantDimensions plant_dimensions(const PlantSection& plant);

ControllerSection read_controller_section(const TomlDocument& toml, const PlantDimensions& dims);
ObserverSection read_observer_section(const TomlDocument& toml, const PlantDimensions& dims);
// Absent without [kalman]; required for observer.design = "kalman".
std::optional<KalmanSection> read_kalman_section(const TomlDocument& toml, const PlantDimensions& dims,
                                                 const ObserverSection& observer);

std::optional<SrpSection> read_srp_section(const TomlDocument& toml, const PlantSection& plant,
                                           const PlantDimensions& dims);

// Absent without [forces]; needs a 3D gravity-gradient or clohessy-wiltshire plant and mission.epoch, and "srp" in
// its models exactly when [srp] is there (docs/mission-format.md).
std::optional<ForcesSection> read_forces_section(const TomlDocument& toml, const MissionSection& mission,
                                                 const PlantSection& plant, const std::optional<SrpSection>& srp);

// Present iff the plant is physical. mission.mu converts target_elements (orbital_elements.hpp).
// reference = "corrected" needs [forces].
std::optional<GuidanceSection> read_guidance_section(const TomlDocument& toml, const MissionSection& mission,
                                                     const PlantSection& plant,
                                                     const std::optional<ForcesSection>& forces);
// `guidance` is present for a physical plant (its time of flight is the default horizon); mission.mu converts
// meco_elements.
ScenarioSection read_scenario_section(const TomlDocument& toml, const MissionSection& mission,
                                      const PlantSection& plant, const PlantDimensions& dims,
                                      const std::optional<GuidanceSection>& guidance,
                                      const ControllerSection& controller);

SensorsSection read_sensors_section(const TomlDocument& toml, const PlantDimensions& dims);
ActuatorsSection read_actuators_section(const TomlDocument& toml, const PlantDimensions& dims);
FirmwareSection read_firmware_section(const TomlDocument& toml, const PlantSection& plant, const PlantDimensions& dims,
                                      const ObserverSection& observer);

MonteCarloSection read_montecarlo_section(const TomlDocument& toml, const std::optional<SrpSection>& srp,
                                          const std::optional<ForcesSection>& forces);

}  // namespace srpctl::mission
