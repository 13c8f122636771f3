// The truth under [forces] (scenario.hpp): hostsim's sample-by-sample Encke truth about the Lambert arc against one
// independent propagation of the same orbit (astro::propagate_force_model: rectified segments, another reference
// orbit, no samples), the two-body identity, the force names, and a re-entry.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <string>

#include "srpctl/astro/force_model.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

namespace astro = srpctl::astro;
namespace hs = srpctl::hostsim;
namespace ms = srpctl::mission;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// missions/leo-cubesat.toml over `horizon` s with an epoch and [forces] listing `models` (the Sun from the
// ephemeris, so no sun_direction), the gravity file the shipped one.
ms::Mission leo_with_forces(const std::string& models, const std::string& horizon = "600.0",
                            const std::string& extra = "") {
  std::string text = ms::read_mission_file(SRPCTL_SOURCE_DIR "/missions/leo-cubesat.toml");
  text = replaced(text, "horizon = 1800.0", "horizon = " + horizon);
  text = replaced(text, "name = \"leo-cubesat\"", "name = \"leo-forces\"\nepoch = \"2026-03-20T06:00:00Z\"");
  text = replaced(text, "sun_direction = [1.0, 0.0, 0.0]", "shadow = \"conical\"");
  text = replaced(text, "shadow = \"cylindrical\"", "");
  text += "\n[forces]\nmodels = " + models + "\n" + extra;
  ms::Mission m = ms::parse_mission(text, "leo-forces.toml");
  if (m.forces) m.forces->gravity_file = SRPCTL_SOURCE_DIR "/data/gravity/GGM03S-degree20.txt";
  return m;
}

// The last true (absolute) state of an open-loop run: the reference arc plus the deviation.
astro::CartesianState final_true_state(const hs::Scenario& s, const hs::MethodResult& r) {
  const auto last = static_cast<std::size_t>(r.trace.rows - 1);
  const astro::CartesianState ref = hs::reference_at(s, r.trace.t[last]);
  astro::CartesianState x;
  for (int i = 0; i < 3; ++i) {
    x.r_N(i) = ref.r_N(i) + r.trace.x[6 * last + static_cast<std::size_t>(i)];
    x.v_N(i) = ref.v_N(i) + r.trace.x[6 * last + 3 + static_cast<std::size_t>(i)];
  }
  return x;
}

}  // namespace

TEST_CASE("forces: the mission's names are srpctl::astro's", "[hostsim][forces]") {
  for (const auto& k : ms::Keywords<ms::ForceName>::kAll)
    CHECK(std::string(astro::to_string(hs::astro_force(k.value))) == std::string(k.text));
}

TEST_CASE("forces: the sampled Encke truth lands on one independent propagation of the orbit", "[hostsim][forces]") {
  // 600 s of LEO under a 20x20 field, drag, Sun, Moon and SRP with a conical shadow, no command: hostsim's loop
  // integrates sample by sample about the Lambert arc (mission.mu, the GM difference as a force), the independent
  // propagation in quarter-orbit segments about osculating orbits with the file's GM as central term. They agree to
  // the integrators' tolerances: 1e-10 relative on a deviation of ~1 km, 1e-12 on the segments.
  const ms::Mission m = leo_with_forces(R"(["field", "drag", "sun", "moon", "srp"])", "600.0", "drag_area = 0.05\n");
  const hs::Scenario s = hs::build_scenario(m);
  REQUIRE(s.forces);
  CHECK(s.central_gm_difference_m3_s2 == Approx(3.986004415e14 - 3.986004418e14).margin(1.0));
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  const astro::CartesianState mine = final_true_state(s, r);
  astro::CartesianState x0 = s.reference_t0;
  x0.r_N += s.initial.head<3>();
  x0.v_N += s.initial.tail<3>();
  const astro::CartesianState independent = astro::propagate_force_model(*s.forces, x0, 0.0, r.trace.t.back());
  INFO("deviation from the Kepler arc at the end: " << (mine.r_N - hs::reference_at(s, r.trace.t.back()).r_N).norm()
                                                    << " m");
  CHECK((mine.r_N - independent.r_N).norm() < 1e-3);
  CHECK((mine.v_N - independent.v_N).norm() < 1e-6);
  // The forces moved it by far more than that: the Kepler arc alone is kilometres off.
  CHECK((mine.r_N - hs::reference_at(s, r.trace.t.back()).r_N).norm() > 100.0);
}

TEST_CASE("forces: an empty list is two-body gravity, the same truth as without [forces]", "[hostsim][forces]") {
  std::string text = ms::read_mission_file(SRPCTL_SOURCE_DIR "/missions/leo-cubesat.toml");
  text = replaced(text, "horizon = 1800.0", "horizon = 300.0");
  const std::string no_srp_begin = "[srp]";
  const auto b = text.find(no_srp_begin), e = text.find("[guidance]");
  text.erase(b, e - b);                    // no SRP: two-body gravity alone
  text.erase(text.find("[montecarlo]"));  // (and so no SRP dispersions)
  const ms::Mission plain = ms::parse_mission(text, "leo-two-body.toml");
  const ms::Mission forced = ms::parse_mission(
      replaced(text, "name = \"leo-cubesat\"", "name = \"leo-cubesat\"\nepoch = \"2026-03-20T06:00:00Z\"") +
          "\n[forces]\nmodels = []\n",
      "leo-forces-none.toml");
  const hs::Scenario a = hs::build_scenario(plain), f = hs::build_scenario(forced);
  CHECK(f.central_gm_difference_m3_s2 == 0.0);
  const hs::MethodResult ra = hs::run_method(a, plain, hs::Method::open_loop, ms::Arithmetic::float64);
  const hs::MethodResult rf = hs::run_method(f, forced, hs::Method::open_loop, ms::Arithmetic::float64);
  CHECK(ra.trace.x == rf.trace.x);
}

TEST_CASE("forces: an orbit below the atmosphere's floor is a re-entry, never a NaN", "[hostsim][forces]") {
  // MECO at 90 km, below Harris-Priester's 100 km floor.
  std::string text = ms::read_mission_file(SRPCTL_SOURCE_DIR "/missions/leo-cubesat.toml");
  text = replaced(text, "meco_position = [6878137.0, 0.0, 0.0]", "meco_position = [6468137.0, 0.0, 0.0]");
  text = replaced(text, "name = \"leo-cubesat\"", "name = \"low\"\nepoch = \"2026-03-20T06:00:00Z\"");
  text = replaced(text, "sun_direction = [1.0, 0.0, 0.0]", "");
  text += "\n[forces]\nmodels = [\"drag\", \"srp\"]\ndrag_area = 0.05\n";
  const ms::Mission m = ms::parse_mission(text, "low.toml");
  const hs::Scenario s = hs::build_scenario(m);
  CHECK_THROWS_AS(hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64), astro::ReentryError);
}
