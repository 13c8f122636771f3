// The truth under [forces] (scenario.hpp): hostsim's sample-by-sample Encke truth about the Lambert arc against one
// independent propagation of the same orbit (astro::propagate_force_model: rectified segments, another reference
// orbit, no samples), the two-body identity, the force names, and a re-entry.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <string>

#include "srpctl/astro/force_model.hpp"
#include "srpctl/hostsim/dispersion.hpp"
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
  text.erase(b, e - b);                   // no SRP: two-body gravity alone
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
  // Found when the scenario flies its reference arc under the forces (its miss of the target), before any run.
  CHECK_THROWS_AS(hs::build_scenario(m), astro::ReentryError);
}

TEST_CASE("forces: the corrected reference is the orbit the truth flies without errors, and lands on the target",
          "[hostsim][forces]") {
  // 1800 s, the whole arc, with no injection error and no command: the Encke truth sample by sample about the
  // corrected Kepler arc, against the guidance arc sampled once by astro::sample_reference_arc. Both under the same
  // forces: the tracking deviation stays at the integrators' tolerances, the landing at the correction's 1e-6 m.
  std::string extra = "drag_area = 0.05\n";
  ms::Mission m = leo_with_forces(R"(["zonal", "drag", "sun", "moon", "srp"])", "1800.0", extra);
  m.guidance->reference = ms::GuidanceReference::corrected;
  m.scenario.injection_position_error_m.setZero();
  m.scenario.injection_velocity_error_m_s.setZero();
  const hs::Scenario s = hs::build_scenario(m);
  REQUIRE(s.guidance_offset);
  REQUIRE(s.guidance_offset->size() == static_cast<std::size_t>(s.samples + 1));
  CHECK((*s.guidance_offset)[0] == hs::Vector6d::Zero());
  CHECK(s.guidance.open_loop_miss_m > 1e3);  // the Lambert arc misses by kilometres under J2..J6
  CHECK(s.guidance.reference_miss_m < 1e-6);
  CHECK(s.guidance.iterations >= 1);
  const hs::MethodResult r = hs::run_method(s, m, hs::Method::open_loop, ms::Arithmetic::float64);
  const auto last = static_cast<std::size_t>(r.trace.rows - 1);
  const Eigen::Map<const Eigen::Matrix<double, 6, 1>> x_end(r.trace.x.data() + 6 * last);
  INFO("tracking deviation at the end " << x_end.head<3>().norm() << " m");
  CHECK(x_end.head<3>().norm() < 1e-3);
  CHECK(x_end.tail<3>().norm() < 1e-6);
  REQUIRE(r.landing_miss_m);
  CHECK(*r.landing_miss_m < 1e-3);

  // The Kepler reference: the same orbit misses the target by the Lambert arc's open-loop miss.
  m.guidance->reference = ms::GuidanceReference::kepler;
  const hs::Scenario k = hs::build_scenario(m);
  CHECK_FALSE(k.guidance_offset);
  const hs::MethodResult rk = hs::run_method(k, m, hs::Method::open_loop, ms::Arithmetic::float64);
  REQUIRE(rk.landing_miss_m);
  CHECK(*rk.landing_miss_m == Approx(k.guidance.open_loop_miss_m).margin(1e-3));
  CHECK(k.guidance.open_loop_miss_m == Approx(s.guidance.open_loop_miss_m).margin(1e-6));
}

TEST_CASE("forces: a Monte Carlo run disperses the drag and follows the nominal guidance", "[hostsim][forces]") {
  ms::Mission m = leo_with_forces(R"(["j2", "drag", "srp"])", "300.0", "drag_area = 0.05\n");
  m.guidance->reference = ms::GuidanceReference::corrected;
  m.montecarlo.drag_coefficient_sigma = 0.1;
  m.montecarlo.drag_area_sigma = 0.2;
  const hs::Scenario nominal = hs::build_scenario(m);
  const hs::Dispersion d = hs::draw_dispersion(m.montecarlo, 3, 2026, 5);
  CHECK(d.drag_coefficient_factor != 1.0);
  CHECK(d.drag_area_factor != 1.0);
  const ms::Mission dm = hs::dispersed_mission(m, d);
  CHECK(dm.forces->drag_coefficient == m.forces->drag_coefficient * d.drag_coefficient_factor);
  CHECK(dm.forces->drag_area_m2 == m.forces->drag_area_m2 * d.drag_area_factor);
  CHECK(dm.forces->mass_kg == dm.srp->mass_kg);
  const hs::Scenario s = hs::dispersed_scenario(dm, d, nominal);
  CHECK(s.reference_t0.v_N == nominal.reference_t0.v_N);
  CHECK(s.guidance_offset == nominal.guidance_offset);  // shared, not solved again
  for (const astro::ForceDescription& f : s.forces->describe())
    if (f.name == "drag")
      for (const astro::ForceParameter& p : f.parameters)
        if (p.key == "cd") CHECK(p.number == dm.forces->drag_coefficient);
}
