// [forces]: the truth model's forces beyond two-body gravity (docs/mission-format.md, docs/force-models.md), each key
// allowed only with the model that uses it.
#include <algorithm>
#include <string>

#include "sections/sections.hpp"
#include "validate.hpp"

namespace srpctl::mission {

namespace {

constexpr int kMaxFieldDegree = 20;  // the shipped field's and srpctl::astro's kGravityMaxDegree

bool is_gravity(ForceName f) { return f == ForceName::j2 || f == ForceName::zonal || f == ForceName::field; }

}  // namespace

bool ForcesSection::uses(ForceName name) const { return std::find(models.begin(), models.end(), name) != models.end(); }

bool ForcesSection::uses_gravity_file() const { return std::any_of(models.begin(), models.end(), is_gravity); }

std::optional<ForcesSection> read_forces_section(const TomlDocument& toml, const MissionSection& mission,
                                                 const PlantSection& plant, const std::optional<SrpSection>& srp) {
  const Section s(toml, "forces",
                  {"models", "gravity_file", "degree", "order", "atmosphere", "harris_priester_exponent",
                   "drag_coefficient", "drag_area", "mass", "moon_shadow"});
  if (!s.present()) return std::nullopt;
  // The forces act on the nonlinear orbit in 3D: the Encke truth of the physical models (docs/design.md 6.6).
  if (plant.model != PlantModel::gravity_gradient && plant.model != PlantModel::clohessy_wiltshire) {
    throw InputError(
        s.file(), s.header(), "forces",
        "is given but plant.model = \"" + std::string(to_string(plant.model)) +
            "\" has a linear truth; expected plant.model = \"gravity-gradient\" or \"clohessy-wiltshire\"");
  }
  if (plant.dimension != 3) {
    throw InputError(s.file(), s.header(), "forces",
                     "is given but plant.dimension = 2; expected 3 (J2, drag and the third bodies leave the plane)");
  }
  if (!mission.epoch_utc) {
    throw InputError(s.file(), s.header(), "forces",
                     "needs the epoch of MECO (the Earth's rotation, the Sun and the Moon); expected mission.epoch");
  }
  ForcesSection f;
  const auto models = s.keywords<ForceName>("models", "force models", true);
  if (!models) s.fail_missing("models", "a list of " + keyword_list<ForceName>("\"") + " ([] for two-body)");
  f.models = models->value;
  const auto gravity_count = std::count_if(f.models.begin(), f.models.end(), is_gravity);
  if (gravity_count > 1) {
    s.fail("models", *models,
           "lists more than one of \"j2\", \"zonal\" and \"field\"; expected one (each contains the J2 of the others)");
  }
  const bool srp_listed = f.uses(ForceName::srp);
  if (srp_listed != srp.has_value()) {
    s.fail("models", *models,
           srp_listed ? "lists \"srp\" but there is no [srp]; expected an [srp] section with the SRP model"
                      : "lacks \"srp\" but there is an [srp] section; expected \"srp\" in the list (the truth flies "
                        "the SRP the design models)");
  }
  if (srp) {
    if (srp->model != SrpModel::cannonball) {
      throw InputError(s.file(), s.header(), "forces",
                       "lists \"srp\" with srp.model = \"" + std::string(to_string(srp->model)) +
                           "\"; expected srp.model = \"cannonball\" (the full force model's SRP)");
    }
    if (srp->sun_direction_given) {
      throw InputError(s.file(), s.header(), "forces",
                       "is given with srp.sun_direction; expected no sun_direction (with [forces] the Sun is the "
                       "ephemeris' at the epoch)");
    }
  }

  const bool gravity = f.uses_gravity_file();
  const bool field = f.uses(ForceName::field);
  const bool drag = f.uses(ForceName::drag);
  s.reject_unless(gravity, "gravity_file", "is not used without \"j2\", \"zonal\" or \"field\" in models");
  s.reject_unless(field, "degree", "is not used without \"field\" in models");
  s.reject_unless(field, "order", "is not used without \"field\" in models");
  for (std::string_view key : {"atmosphere", "harris_priester_exponent", "drag_coefficient", "drag_area", "mass"}) {
    s.reject_unless(drag, key, "is not used without \"drag\" in models");
  }
  s.reject_unless(srp_listed, "moon_shadow", "is not used without \"srp\" in models");
  if (const auto moon = s.boolean("moon_shadow")) f.moon_shadow = moon->value;
  if (const auto file = s.string("gravity_file")) {
    if (file->value.empty()) s.fail("gravity_file", *file, "is empty; expected the path of a coefficient file");
    // Relative to the mission file, as a user's other paths are.
    const std::filesystem::path path(file->value);
    f.gravity_file = path.is_absolute() ? path : s.file().parent_path() / path;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(f.gravity_file, ec)) {
      s.fail("gravity_file", *file, "is \"" + f.gravity_file.string() + "\", which is not a readable file");
    }
  }
  if (const auto degree = s.integer("degree")) {
    f.degree = static_cast<int>(integer_in(s, "degree", *degree, 2, kMaxFieldDegree, "a degree"));
  }
  f.order = f.degree;
  if (const auto order = s.integer("order")) {
    f.order = static_cast<int>(integer_in(s, "order", *order, 0, f.degree, "an order (at most the degree)"));
  }
  if (const auto atmosphere = s.keyword<AtmosphereName>("atmosphere")) f.atmosphere = atmosphere->value;
  if (const auto n = s.number("harris_priester_exponent")) {
    if (f.atmosphere != AtmosphereName::harris_priester) {
      s.fail("harris_priester_exponent", *n,
             "is given with atmosphere = \"exponential\"; expected it only with "
             "\"harris-priester\"");
    }
    f.harris_priester_exponent =
        in_range(s, "harris_priester_exponent", *n, 2.0, 6.0, true, "a cos^n exponent (2 low inclination, 6 polar)");
  }
  if (const auto cd = s.number("drag_coefficient")) {
    f.drag_coefficient = nonnegative(s, "drag_coefficient", *cd, "a drag coefficient C_D");
  }
  if (drag) {
    const auto area = s.number("drag_area");
    if (!area) s.fail_missing("drag_area", "the area normal to the relative wind [m^2] > 0");
    f.drag_area_m2 = positive(s, "drag_area", *area, "an area [m^2]");
    const auto mass = s.number("mass");
    if (srp && srp->mass_kg > 0.0) {
      if (mass) s.fail("mass", *mass, "is given but srp.mass is the spacecraft's mass; expected no forces.mass");
      f.mass_kg = srp->mass_kg;
    } else {
      if (!mass) s.fail_missing("mass", "the spacecraft mass [kg] > 0");
      f.mass_kg = positive(s, "mass", *mass, "a mass [kg]");
    }
  }
  return f;
}

}  // namespace srpctl::mission
