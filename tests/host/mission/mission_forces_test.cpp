// [mission] epoch, [forces], guidance.reference and the drag dispersions (docs/mission-format.md): what they
// accept, the Sun they give the SRP, and one check per rejected input with its exact FILE:LINE:COL and key.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "srpctl/mission/mission.hpp"
#include "test_support.hpp"

namespace srpctl::mission::test {
namespace {

// The minimal mission in 3D with an epoch, a cannonball SRP and a [forces] section listing `models`.
std::string forces_mission(const std::string& models, const std::string& forces_keys = "",
                           const std::string& srp_keys = "") {
  std::string text = replace(M, "name = \"minimal\"", "name = \"minimal\"\nepoch = \"2026-03-20T12:00:00Z\"");
  text = replace(text, "sample_time = 0.1", "sample_time = 0.1\n\n[plant]\ndimension = 3");
  text = replace(text, "poles = [-1.0, -1.1, -1.2, -1.3, -1.4, -1.5]",
                 "poles = [-1.0, -1.1, -1.2, -1.3, -1.4, -1.5, -1.6, -1.7, -1.8]");
  text = replace(text, "target_position = [-7.0e6, 1.0e6]", "target_position = [-7.0e6, 1.0e6, 0.5e6]");
  text = replace(text, "meco_position = [7.0e6, 0.0]", "meco_position = [7.0e6, 0.0, 0.0]");
  text += "\n[srp]\nmodel = \"cannonball\"\narea = 0.09\nmass = 4.0\ncr = 1.3\n" + srp_keys;
  text += "\n[forces]\nmodels = " + models + "\n" + forces_keys;
  return text;
}

TEST_CASE("forces: the models in the file's order, the drag body, the Sun at the epoch", "[mission]") {
  const Mission m = load_text(forces_mission(R"(["field", "drag", "sun", "moon", "srp"])",
                                             "degree = 8\norder = 4\ndrag_area = 0.05\ndrag_coefficient = 2.3\n"));
  REQUIRE(m.forces);
  CHECK(m.forces->models ==
        std::vector<ForceName>{ForceName::field, ForceName::drag, ForceName::sun, ForceName::moon, ForceName::srp});
  CHECK(m.forces->degree == 8);
  CHECK(m.forces->order == 4);
  CHECK(m.forces->drag_area_m2 == 0.05);
  CHECK(m.forces->drag_coefficient == 2.3);
  CHECK(m.forces->mass_kg == 4.0);  // srp.mass: one spacecraft, one mass
  CHECK(m.forces->atmosphere == AtmosphereName::harris_priester);
  CHECK(m.forces->gravity_file.empty());  // hostsim fills in its shipped field
  CHECK(*m.mission.epoch_utc == "2026-03-20T12:00:00Z");
  // At the March equinox of 2026 (20 March, 14:46 UTC) the Sun is within a degree of the vernal equinox, +x of N
  // (the apparent longitude moves 0.99 deg/day; the declination is ~0.1 deg at 12:00).
  REQUIRE(m.srp->sun_direction.size() == 3);
  CHECK(m.srp->sun_direction(0) > std::cos(1.0 * 3.14159265358979 / 180.0));
  CHECK(std::abs(m.srp->sun_direction.norm() - 1.0) < 1e-15);
  CHECK_FALSE(m.srp->sun_direction_given);
}

TEST_CASE("forces: the Moon as an occulting body, with srp only", "[mission]") {
  CHECK(load_text(forces_mission(R"(["srp"])", "moon_shadow = true\n")).forces->moon_shadow);
  CHECK_FALSE(load_text(forces_mission(R"(["srp"])")).forces->moon_shadow);
  std::string text = forces_mission(R"(["sun"])", "moon_shadow = true\n");
  text = replace(text, "\n[srp]\nmodel = \"cannonball\"\narea = 0.09\nmass = 4.0\ncr = 1.3\n", "\n");
  expect_error(text, after(text, "moon_shadow = "), "forces.moon_shadow");
}

TEST_CASE("forces: [] is two-body gravity, the degree is the order's default", "[mission]") {
  std::string text = forces_mission("[]");
  text = replace(text, "\n[srp]\nmodel = \"cannonball\"\narea = 0.09\nmass = 4.0\ncr = 1.3\n", "\n");
  const Mission m = load_text(text);
  REQUIRE(m.forces);
  CHECK(m.forces->models.empty());
  const Mission f = load_text(forces_mission(R"(["field", "srp"])", "degree = 12\n"));
  CHECK(f.forces->order == 12);
}

TEST_CASE("forces: drag without an SRP mass takes forces.mass", "[mission]") {
  std::string text = forces_mission(R"(["drag"])", "drag_area = 0.05\nmass = 6.5\n");
  text = replace(text, "\n[srp]\nmodel = \"cannonball\"\narea = 0.09\nmass = 4.0\ncr = 1.3\n", "\n");
  CHECK(load_text(text).forces->mass_kg == 6.5);
  const std::string missing = replace(text, "mass = 6.5\n", "");
  expect_error(missing, at(missing, "[forces]"), "forces.mass");
}

TEST_CASE("guidance.reference: kepler by default, corrected with [forces] only", "[mission]") {
  CHECK(load_text(M).guidance->reference == GuidanceReference::kepler);
  const std::string corrected = replace(forces_mission(R"(["j2", "srp"])"), "time_of_flight = 3000.0",
                                        "time_of_flight = 3000.0\nreference = \"corrected\"");
  CHECK(load_text(corrected).guidance->reference == GuidanceReference::corrected);
  const std::string without =
      replace(M, "time_of_flight = 3000.0", "time_of_flight = 3000.0\nreference = \"corrected\"");
  expect_error(without, at(without, "\"corrected\""), "guidance.reference");
}

TEST_CASE("montecarlo: the drag dispersions", "[mission]") {
  const std::string text =
      forces_mission(R"(["drag", "srp"])", "drag_area = 0.05\n") + "\n[montecarlo]\ndrag_coefficient_sigma = 0.1\n";
  CHECK(load_text(text).montecarlo.drag_coefficient_sigma == 0.1);
  const std::string no_drag = forces_mission(R"(["srp"])") + "\n[montecarlo]\ndrag_area_sigma = 0.1\n";
  expect_error(no_drag, after(no_drag, "drag_area_sigma = "), "montecarlo.drag_area_sigma");
}

TEST_CASE("epoch: ISO 8601 UTC inside the leap-second table", "[mission]") {
  for (const char* bad : {"2026-03-20 12:00:00", "2026-13-01T00:00:00Z", "1969-07-20T20:17:00Z", "2031-01-01T00:00:00Z",
                          "2026-03-20T12:00:00+01:00"}) {
    INFO(bad);
    const std::string text =
        replace(M, "name = \"minimal\"", "name = \"minimal\"\nepoch = \"" + std::string(bad) + "\"");
    const std::string reason = expect_error(text, after(text, "epoch = "), "mission.epoch");
    CHECK(reason.find(bad) != std::string::npos);
  }
  const std::string number = replace(M, "name = \"minimal\"", "name = \"minimal\"\nepoch = 2026");
  expect_error(number, after(number, "epoch = "), "mission.epoch");
}

TEST_CASE("forces: rejected inputs", "[mission]") {
  const std::string two = forces_mission(R"(["j2", "zonal", "srp"])");
  expect_error(two, after(two, "models = "), "forces.models");
  const std::string unknown = forces_mission(R"(["j2", "solar-wind", "srp"])");
  expect_error(unknown, at(unknown, "\"solar-wind\""), "forces.models");
  const std::string twice = forces_mission(R"(["sun", "srp", "sun"])");
  CHECK(expect_error(twice, at(twice, "\"sun\"]"), "forces.models").find("twice") != std::string::npos);
  const std::string no_srp = forces_mission(R"(["j2"])");
  expect_error(no_srp, after(no_srp, "models = "), "forces.models");
  const std::string missing = forces_mission(R"(["j2"])");
  const std::string no_models = replace(missing, "models = [\"j2\"]\n", "");
  expect_error(no_models, at(no_models, "[forces]"), "forces.models");
  // Keys of models not listed.
  const std::string degree = forces_mission(R"(["j2", "srp"])", "degree = 8\n");
  expect_error(degree, after(degree, "degree = "), "forces.degree");
  const std::string area = forces_mission(R"(["sun", "srp"])", "drag_area = 1.0\n");
  expect_error(area, after(area, "drag_area = "), "forces.drag_area");
  const std::string file = forces_mission(R"(["sun", "srp"])", "gravity_file = \"g.txt\"\n");
  expect_error(file, after(file, "gravity_file = "), "forces.gravity_file");
  // Values.
  const std::string high = forces_mission(R"(["field", "srp"])", "degree = 21\n");
  expect_error(high, after(high, "degree = "), "forces.degree");
  const std::string order = forces_mission(R"(["field", "srp"])", "degree = 4\norder = 5\n");
  expect_error(order, after(order, "order = "), "forces.order");
  const std::string absent = forces_mission(R"(["field", "srp"])", "gravity_file = \"no-such-file.txt\"\n");
  CHECK(expect_error(absent, after(absent, "gravity_file = "), "forces.gravity_file").find("no-such-file.txt") !=
        std::string::npos);
  const std::string no_area = forces_mission(R"(["drag", "srp"])");
  expect_error(no_area, at(no_area, "[forces]"), "forces.drag_area");
  const std::string two_masses = forces_mission(R"(["drag", "srp"])", "drag_area = 1.0\nmass = 5.0\n");
  expect_error(two_masses, at(two_masses, "5.0\n"), "forces.mass");
  const std::string exponent = forces_mission(
      R"(["drag", "srp"])", "drag_area = 1.0\natmosphere = \"exponential\"\nharris_priester_exponent = 4\n");
  expect_error(exponent, after(exponent, "harris_priester_exponent = "), "forces.harris_priester_exponent");
  const std::string n7 = forces_mission(R"(["drag", "srp"])", "drag_area = 1.0\nharris_priester_exponent = 7\n");
  expect_error(n7, after(n7, "harris_priester_exponent = "), "forces.harris_priester_exponent");
}

TEST_CASE("forces: the plant, the epoch and the SRP they need", "[mission]") {
  const std::string text = forces_mission(R"(["j2", "srp"])");
  // A planar plant, and the paper's linear truth (no orbit to perturb).
  std::string planar = replace(M, "name = \"minimal\"", "name = \"minimal\"\nepoch = \"2026-03-20T12:00:00Z\"");
  planar += "\n[forces]\nmodels = []\n";
  CHECK(expect_error(planar, at(planar, "[forces]"), "forces").find("dimension") != std::string::npos);
  const std::string paper = replace(planar, "sample_time = 0.1", "sample_time = 0.1\n\n[plant]\nmodel = \"paper\"");
  CHECK(expect_error(paper, at(paper, "[forces]"), "forces").find("linear truth") != std::string::npos);
  const std::string no_epoch = replace(text, "epoch = \"2026-03-20T12:00:00Z\"\n", "");
  expect_error(no_epoch, at(no_epoch, "[forces]"), "forces");
  const std::string plate = replace(text, "model = \"cannonball\"\narea = 0.09\nmass = 4.0\ncr = 1.3",
                                    "model = \"flat-plate\"\narea = 0.09\nmass = 4.0\nreflectivity = 0.3");
  expect_error(plate, at(plate, "[forces]"), "forces");
  const std::string fixed_sun = forces_mission(R"(["j2", "srp"])", "", "sun_direction = [1.0, 0.0, 0.0]\n");
  expect_error(fixed_sun, at(fixed_sun, "[forces]"), "forces");
  // A conical shadow needs the Sun's position: only with [forces].
  const std::string conical = replace(M, "[guidance]",
                                      "[srp]\nmodel = \"cannonball\"\narea = 0.09\nmass = 4.0\n"
                                      "cr = 1.3\nshadow = \"conical\"\n\n[guidance]");
  expect_error(conical, at(conical, "\"conical\""), "srp.shadow");
  CHECK(load_text(forces_mission(R"(["srp"])", "", "shadow = \"conical\"\n")).srp->shadow == ShadowModel::conical);
}

}  // namespace
}  // namespace srpctl::mission::test
