// [mission] (name, the central body's mu) and [plant] (the linear model and its dimensions).
#include <string>

#include "sections/sections.hpp"
#include "srpctl/astro/time.hpp"
#include "srpctl/firmware/controller.hpp"
#include "srpctl/link/messages.hpp"
#include "validate.hpp"

namespace srpctl::mission {

MissionSection read_mission_section(const TomlDocument& toml) {
  const Section s(toml, "mission", {"name", "mu", "epoch"});
  if (!s.present()) s.fail_missing_table("at least name");
  MissionSection out;
  const auto name = s.string("name");
  if (!name) s.fail_missing("name", "a string naming the mission");
  if (name->value.empty()) s.fail("name", *name, "is empty; expected a non-empty name");
  out.name = name->value;
  if (const auto mu = s.number("mu")) out.mu_m3_s2 = positive(s, "mu", *mu, "a gravitational parameter [m^3/s^2]");
  if (const auto epoch = s.string("epoch")) {
    try {
      (void)astro::Epoch::parse(epoch->value);
      out.epoch_utc = epoch->value;
    } catch (const astro::EpochError& e) {
      s.fail("epoch", *epoch, "is \"" + epoch->value + "\": " + e.detail());
    }
  }
  return out;
}

PlantSection read_plant_section(const TomlDocument& toml) {
  const Section s(toml, "plant", {"model", "dimension", "A", "B", "C", "G"});
  PlantSection p;
  if (const auto model = s.keyword<PlantModel>("model")) p.model = model->value;
  if (is_physical(p.model)) {
    for (std::string_view key : {"A", "B", "C", "G"}) {
      s.reject_unless(false, key,
                      "is given but model = \"" + std::string(to_string(p.model)) +
                          "\" builds its own matrices; expected model = \"explicit\" or no " + std::string(key));
    }
    if (const auto dimension = s.integer("dimension")) {
      if (dimension->value != 2 && dimension->value != 3) {
        s.fail("dimension", *dimension, "is " + std::to_string(dimension->value) + "; expected 2 or 3");
      }
      p.dimension = static_cast<int>(dimension->value);
      if (p.model == PlantModel::paper && p.dimension != 2) {
        s.fail("dimension", *dimension, "is 3 but model = \"paper\" is the paper's planar model; expected 2");
      }
    }
    return p;
  }
  s.reject_unless(false, "dimension",
                  "is given but model = \"explicit\" takes its dimensions from A, B, C; expected no dimension");
  p.dimension = 0;
  const auto A = s.matrix("A");
  if (!A) s.fail_missing("A", "the n x n state matrix for model = \"explicit\"");
  if (A->value.rows() != A->value.cols()) {
    s.fail(
        "A", *A,
        "is " + std::to_string(A->value.rows()) + "x" + std::to_string(A->value.cols()) + "; expected a square matrix");
  }
  const Eigen::Index n = A->value.rows();
  const auto B = s.matrix("B");
  if (!B) s.fail_missing("B", "the n x m input matrix for model = \"explicit\"");
  check_shape(s, "B", *B, n, B->value.cols(), "B needs one row per state of A");
  const auto C = s.matrix("C");
  if (!C) s.fail_missing("C", "the p x n output matrix for model = \"explicit\"");
  check_shape(s, "C", *C, C->value.rows(), n, "C needs one column per state of A");
  p.A = A->value;
  p.B = B->value;
  p.C = C->value;
  p.G = p.B;
  if (const auto G = s.matrix("G")) {
    check_shape(s, "G", *G, n, G->value.cols(), "G needs one row per state of A");
    p.G = G->value;
  }
  // What the firmware allows (its step and the HIL link of version 1), refused here rather than as a
  // compile error in the generated code.
  if (p.B.cols() > static_cast<Eigen::Index>(fw::kMaxIeeeInputs))
    s.fail("B", *B,
           "has " + std::to_string(p.B.cols()) + " columns (inputs); expected at most " +
               std::to_string(fw::kMaxIeeeInputs) + ", the most the firmware step takes (" +
               std::to_string(fw::kMaxQInputs) + " in q31)");
  if (p.C.rows() > static_cast<Eigen::Index>(link::kMaxOutputs))
    s.fail("C", *C,
           "has " + std::to_string(p.C.rows()) + " rows (outputs); expected at most " +
               std::to_string(link::kMaxOutputs) + ", the most the firmware's HIL link carries (docs/protocol.md)");
  return p;
}

PlantDimensions plant_dimensions(const PlantSection& plant) {
  if (is_physical(plant.model)) {
    const Eigen::Index d = plant.dimension;
    return {2 * d, d, d, d};
  }
  return {plant.A.rows(), plant.B.cols(), plant.C.rows(), plant.G.cols()};
}

}  // namespace srpctl::mission
