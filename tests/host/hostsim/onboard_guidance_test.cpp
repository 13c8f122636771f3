// The guidance arc onboard (srpctl/firmware/guidance.hpp) and gaingen's table of it (guidance_table.hpp) against
// hostsim's own arc and frames, independent implementations of the same quantities:
//  - fw::reference_at of gaingen's table against hostsim's guidance_at (astro::propagate_kepler, plus the corrected
//    arc's offsets sampled by astro::sample_reference_arc under the mission's forces) at every sample, on every
//    shipped physical mission and on missions srpctl does not ship (a corrected J2 arc, the CW test mission);
//  - fw::measured_deviation's Hill frame against hostsim's hill_state (scenario.cpp);
//  - retargeting (guidance.retarget_at): the firmware's own Lambert solve from its estimate, once, in every arithmetic,
//    the new arc landing on the target (the flight lands as the nominal one does) for less control energy; a solve that
//    cannot succeed keeps the old arc and is counted; the mission's keys that cannot be flown are refused;
//  - the flight loop's bad input: a sample beyond the arc, a table without an arc, a Hill frame without a plane, a
//    NaN measurement: a status, the estimate propagated, a finite command, counted.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "srpctl/firmware/controller.hpp"
#include "srpctl/firmware/guidance.hpp"
#include "srpctl/gaingen/guidance_table.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/input_error.hpp"
#include "srpctl/mission/mission.hpp"

// A named namespace: the sanitized build compiles the test sources as one unity file.
namespace onboard_guidance_test {
namespace {

namespace fw = srpctl::fw;
namespace gg = srpctl::gaingen;
namespace hs = srpctl::hostsim;
namespace ms = srpctl::mission;

constexpr std::size_t kCapacity = 4096;  // epochs a test table holds
using Table = fw::GuidanceTable<kCapacity>;

ms::Mission load(const std::string& relative, const std::string& text_override = "") {
  const std::string text =
      text_override.empty() ? ms::read_mission_file(std::string(SRPCTL_SOURCE_DIR) + "/" + relative) : text_override;
  ms::Mission m = ms::parse_mission(text, relative);
  if (m.forces && m.forces->uses_gravity_file() && m.forces->gravity_file.empty())
    m.forces->gravity_file = SRPCTL_SOURCE_DIR "/data/gravity/GGM03S-degree20.txt";
  return m;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// missions/leo-cubesat.toml as a user would change it: an epoch, a J2 truth, and the arc corrected for it.
ms::Mission leo_corrected_for_j2() {
  std::string text = ms::read_mission_file(SRPCTL_SOURCE_DIR "/missions/leo-cubesat.toml");
  text = replaced(text, "name = \"leo-cubesat\"", "name = \"leo-j2-corrected\"\nepoch = \"2026-06-01T12:00:00Z\"");
  text = replaced(text, "sun_direction = [1.0, 0.0, 0.0]", "");
  text = replaced(text, "revolutions = 0", "revolutions = 0\nreference = \"corrected\"");
  text += "\n[forces]\nmodels = [\"j2\", \"srp\"]\n";
  return load("leo-j2-corrected.toml", text);
}

std::unique_ptr<Table> to_table(const gg::OnboardGuidance& g) {
  REQUIRE(g.epochs.size() <= kCapacity);
  return gg::firmware_table<kCapacity>(g);
}

struct Worst {
  double position_m = 0.0;
  double velocity_m_s = 0.0;
};

// fw::reference_at of the mission's table against hostsim's guidance arc at every sample.
Worst against_hostsim(const ms::Mission& m, const gg::OnboardGuidance& g) {
  const hs::Scenario s = hs::build_scenario(m);
  REQUIRE(static_cast<long>(g.last_sample) == s.samples);
  const auto table = to_table(g);
  Worst w;
  for (long k = 0; k <= s.samples; ++k) {
    const fw::ArcSample<double> r = fw::reference_at(*table, static_cast<std::uint32_t>(k));
    REQUIRE(r.status == fw::ArcStatus::kOk);
    const srpctl::astro::CartesianState x = hs::guidance_at(s, k);
    const Eigen::Vector3d dr = Eigen::Vector3d(r.x.r_N[0], r.x.r_N[1], r.x.r_N[2]) - x.r_N;
    const Eigen::Vector3d dv = Eigen::Vector3d(r.x.v_N[0], r.x.v_N[1], r.x.v_N[2]) - x.v_N;
    w.position_m = std::max(w.position_m, dr.norm());
    w.velocity_m_s = std::max(w.velocity_m_s, dv.norm());
  }
  return w;
}

TEST_CASE("onboard guidance: a two-body arc is one epoch, within 2e-6 m of hostsim's Kepler arc at every sample",
          "[guidance]") {
  for (const char* file : {"missions/paper.toml", "missions/leo-cubesat.toml", "missions/srp-drift-24h.toml",
                           "tests/host/missions/cw-station-keeping.toml"}) {
    INFO(file);
    const ms::Mission m = load(file);
    const auto g = gg::onboard_guidance(m);
    REQUIRE(g);
    CHECK(g->epochs.size() == 1);
    CHECK(g->samples_per_epoch == g->last_sample + 1);
    const Worst w = against_hostsim(m, *g);
    WARN(file << ": onboard reference within " << w.position_m << " m, " << w.velocity_m_s << " m/s");
    // srp-drift-24h: one Kepler propagation over 86400 s (15 orbits) [1.0e-6 m, 1.1e-9 m/s], the rest within 1e-7 m
    // and 1e-10 m/s [5.5e-8 m, 2.0e-11 m/s].
    const bool long_arc = m.scenario.horizon_s > 1e4;
    CHECK(w.position_m <= (long_arc ? 2e-6 : 1e-7));
    CHECK(w.velocity_m_s <= (long_arc ? 2e-9 : 1e-10));
  }
}

TEST_CASE("onboard guidance: a corrected arc's epochs stay within the tolerance of hostsim's perturbed arc",
          "[guidance]") {
  for (const ms::Mission& m : {load("missions/leo-orbit-raise.toml"), leo_corrected_for_j2()}) {
    INFO(m.mission.name);
    const auto g = gg::onboard_guidance(m);
    REQUIRE(g);
    CHECK(g->epochs.size() > 1);
    CHECK(g->max_deviation_m <= gg::kOnboardReferenceTolerance_m);
    const Worst w = against_hostsim(m, *g);
    WARN(m.mission.name << ": " << g->epochs.size() << " epochs every " << g->samples_per_epoch
                        << " samples, onboard reference within " << w.position_m << " m, " << w.velocity_m_s
                        << " m/s of hostsim's arc (gaingen's own check " << g->max_deviation_m << " m)");
    // [8.6e-5 m and 4.8e-5 m/s on leo-orbit-raise, 2.8e-4 m and 1.3e-4 m/s on the J2 arc]
    CHECK(w.position_m <= gg::kOnboardReferenceTolerance_m);
    CHECK(w.velocity_m_s <= 1e-3);
    // Each epoch's motion lands on the next epoch's position (the definition of a_N) to rounding.
    const auto table = to_table(*g);
    for (std::size_t i = 0; i + 1 < g->epochs.size(); ++i) {
      const auto next = static_cast<std::uint32_t>((i + 1) * g->samples_per_epoch);
      fw::GuidanceTable<kCapacity> one = *table;
      one.samples_per_epoch = next + 1;  // epoch i alone, propagated to the next epoch's sample
      one.epochs[0] = g->epochs[i];
      const fw::ArcSample<double> r =
          fw::reference_at(one, next - static_cast<std::uint32_t>(i * g->samples_per_epoch));
      REQUIRE(r.status == fw::ArcStatus::kOk);
      for (std::size_t j = 0; j < 3; ++j) CHECK(std::abs(r.x.r_N[j] - g->epochs[i + 1].r_N[j]) <= 1e-6);
    }
  }
}

TEST_CASE("onboard guidance: an explicit plant has no arc", "[guidance]") {
  CHECK_FALSE(gg::onboard_guidance(load("missions/explicit-example.toml")));
}

TEST_CASE("onboard guidance: the Hill-frame deviation is hostsim's hill_state of the same measurement", "[guidance]") {
  const ms::Mission m = load("tests/host/missions/cw-station-keeping.toml");
  const hs::Scenario s = hs::build_scenario(m);
  const auto g = gg::onboard_guidance(m);
  REQUIRE(g);
  REQUIRE(g->frame == fw::GuidanceFrame::kHill);
  const auto table = to_table(*g);
  double worst_r = 0.0, worst_v = 0.0;
  for (long k = 0; k <= s.samples; k += std::max(1L, s.samples / 50)) {
    const srpctl::astro::CartesianState rho = hs::guidance_at(s, k);
    const hs::HillFrame f = hs::hill_frame(rho);
    // A deviation of tens of metres and centimetres per second in every direction.
    hs::Vector6d y;
    y << 30.0 + static_cast<double>(k % 7), -12.5, 4.0, 0.02, -0.015, 0.01 * static_cast<double>(k % 3);
    const hs::Vector6d x = hs::hill_state(s, f, y);
    const int d = s.dimension;
    fw::Vec<double, 6> measured{};
    for (int i = 0; i < 3; ++i) {
      measured[static_cast<std::size_t>(i)] = rho.r_N(i) + y(i);
      measured[static_cast<std::size_t>(3 + i)] = rho.v_N(i) + y(3 + i);
    }
    REQUIRE(d == 3);
    fw::Vec<double, 6> out{};
    REQUIRE(fw::measured_deviation(*table, fw::GuidanceState{}, static_cast<std::uint32_t>(k), measured, out) ==
            fw::ArcStatus::kOk);
    for (int i = 0; i < 3; ++i) {
      worst_r = std::max(worst_r, std::abs(out[static_cast<std::size_t>(i)] - x(i)));
      worst_v = std::max(worst_v, std::abs(out[static_cast<std::size_t>(3 + i)] - x(3 + i)));
    }
  }
  WARN("Hill-frame deviation within " << worst_r << " m and " << worst_v << " m/s of hostsim's hill_state");
  // The absolute position's rounding (1e-9 m at 7e6 m) and the table's 1e-7 m [2.8e-8 m, 1.4e-11 m/s].
  CHECK(worst_r <= 1e-7);
  CHECK(worst_v <= 1e-10);
}

// A double controller of the paper's shape (2 positions measured, 4 plant states, 2 disturbance states).
struct Loop {
  fw::Gains<fw::IeeeFormats<double>, 4, 2, 2, 2> gains{};
  Loop() {
    for (std::size_t i = 0; i < 2; ++i) {
      gains.minus_c[i][i] = -1.0;
      gains.init[i][i] = 1.0;
      gains.y_min[i] = -1e4;
      gains.y_max[i] = 1e4;
      gains.u_min[i] = -1.0;
      gains.u_max[i] = 1.0;
      gains.measurement_scale[i] = 1.0;
      gains.command_unit[i] = 1.0;
      gains.innovation_gate[i] = std::numeric_limits<double>::infinity();
    }
    gains.degraded_after = 3;
  }
};

// A planar circular LEO arc of samples 0 .. 10 at 1 s, one epoch, and SI estimate units (the Loop's double lane).
fw::GuidanceTable<1> circular_table() {
  fw::GuidanceTable<1> table{};
  table.mu_m3_s2 = 3.986004418e14;
  table.sample_time_s = 1.0;
  table.samples_per_epoch = 11;
  table.last_sample = 10;
  table.dimension = 2;
  table.epochs[0].r_N = {7e6, 0.0, 0.0};
  table.epochs[0].v_N = {0.0, 7546.0, 0.0};
  return table;
}
fw::Vec<double, 6> si_units() {
  fw::Vec<double, 6> unit{};
  for (double& v : unit) v = 1.0;
  return unit;
}

TEST_CASE("onboard guidance: no reference sample is a status, the estimate propagated, counted", "[guidance]") {
  Loop loop;
  auto controller = fw::make_controller(loop.gains);
  fw::GuidanceTable<1> table = circular_table();
  fw::ArcStatus arc{};
  fw::GuidanceState state{};
  const fw::Vec<double, 6> unit = si_units();
  fw::Vec<double, 2> u{};
  const fw::Vec<double, 2> at_start{7e6 + 10.0, -5.0};
  fw::StepStatus st = fw::guided_step(controller, table, state, unit, 0, at_start, true, u, &arc);
  CHECK(arc == fw::ArcStatus::kOk);
  CHECK(st.measurement_used);
  // Beyond the arc: no reference, the measurement unused, the command finite, counted.
  st = fw::guided_step(controller, table, state, unit, 11, at_start, true, u, &arc);
  CHECK(arc == fw::ArcStatus::kTimeOutsideArc);
  CHECK(st.rejection == fw::Rejection::kNoReference);
  CHECK_FALSE(st.measurement_used);
  CHECK(st.initialized);
  CHECK(std::isfinite(u[0]));
  CHECK(std::isfinite(u[1]));
  CHECK(controller.counters().no_reference == 1);
  // A NaN measurement is the step's own rejection, not the reference's.
  const fw::Vec<double, 2> nan{std::numeric_limits<double>::quiet_NaN(), 7e6};
  st = fw::guided_step(controller, table, state, unit, 1, nan, true, u, &arc);
  CHECK(arc == fw::ArcStatus::kOk);
  CHECK(st.rejection == fw::Rejection::kNotFinite);
  // A table without an arc (a mission without guidance, or a corrupted one), and a wrong dimension.
  fw::GuidanceTable<1> none{};
  st = fw::guided_step(controller, none, state, unit, 2, at_start, true, u, &arc);
  CHECK(arc == fw::ArcStatus::kInvalidArc);
  CHECK(st.rejection == fw::Rejection::kNoReference);
  fw::GuidanceTable<1> three = table;
  three.dimension = 3;
  st = fw::guided_step(controller, three, state, unit, 3, at_start, true, u, &arc);
  CHECK(arc == fw::ArcStatus::kInvalidArc);
  // A Hill frame of a reference without a plane (rectilinear: r × v = 0).
  fw::GuidanceTable<1> line = table;
  line.frame = fw::GuidanceFrame::kHill;
  line.epochs[0].v_N = {1000.0, 0.0, 0.0};
  st = fw::guided_step(controller, line, state, unit, 4, at_start, true, u, &arc);
  CHECK(arc == fw::ArcStatus::kInvalidArc);
  CHECK(st.rejection == fw::Rejection::kNoReference);
  CHECK(controller.counters().no_reference == 4);
  CHECK(controller.counters().not_finite == 1);
  CHECK(std::isfinite(u[0]));
}

TEST_CASE("retargeting: the firmware solves Lambert once from its estimate, in every arithmetic, and lands",
          "[guidance][retarget]") {
  const ms::Mission m = load("tests/target/missions/leo-retarget.toml");
  REQUIRE(m.guidance->retarget_at_s);
  ms::Mission nominal = m;
  nominal.guidance->retarget_at_s.reset();
  const hs::Scenario s = hs::build_scenario(m);
  const hs::Scenario s_nominal = hs::build_scenario(nominal);
  const auto g = gg::onboard_guidance(m);
  REQUIRE(g);
  CHECK(g->retarget.at_sample == 60);
  for (const ms::Arithmetic a : {ms::Arithmetic::float64, ms::Arithmetic::float32, ms::Arithmetic::q31}) {
    INFO(ms::to_string(a));
    const hs::MethodResult r = hs::run_method(s, m, hs::Method::observer_lqr_dob, a);
    const hs::MethodResult n = hs::run_method(s_nominal, nominal, hs::Method::observer_lqr_dob, a);
    CHECK(r.firmware_counters.retargets == 1);
    CHECK(r.firmware_counters.retarget_failures == 0);
    CHECK(n.firmware_counters.retargets == 0);
    REQUIRE(r.landing_miss_m);
    REQUIRE(n.landing_miss_m);
    WARN(ms::to_string(a) << ": retargeted at 60 s: lands " << *r.landing_miss_m << " m off the target with control "
                          << "energy " << r.metrics.control_energy << " m^2/s^3; without: " << *n.landing_miss_m
                          << " m, " << n.metrics.control_energy);
    // The new arc ends at the target, as the nominal one does: both land within the noise's metre
    // [double 0.46 m and 0.46 m]; retargeting spares the return to the nominal arc [8 % less energy].
    CHECK(*r.landing_miss_m < 1.0);
    CHECK(*n.landing_miss_m < 1.0);
    CHECK(r.metrics.control_energy < n.metrics.control_energy);
  }
}

TEST_CASE("retargeting: a Lambert solve that cannot succeed keeps the old arc, counted", "[guidance][retarget]") {
  Loop loop;
  auto controller = fw::make_controller(loop.gains);
  fw::GuidanceTable<1> table = circular_table();
  table.retarget.at_sample = 2;
  table.retarget.time_of_flight_s = 2.0;  // the arrival is now: no time of flight left
  table.retarget.target_r_N = {0.0, 8e6, 0.0};
  fw::GuidanceState state{};
  const fw::Vec<double, 6> unit = si_units();
  fw::Vec<double, 2> u{};
  for (std::uint32_t k = 0; k <= 4; ++k) {
    const fw::ArcSample<double> ref = fw::reference_at(table, k);
    REQUIRE(ref.status == fw::ArcStatus::kOk);
    const fw::Vec<double, 2> at{ref.x.r_N[0] + 3.0, ref.x.r_N[1] - 2.0};
    (void)fw::guided_step(controller, table, state, unit, k, at, true, u);
  }
  CHECK_FALSE(state.retargeted);
  CHECK(state.lambert == fw::LambertStatus::kInvalidProblem);
  CHECK(controller.counters().retargets == 0);
  CHECK(controller.counters().retarget_failures == 1);
  // The same at a sample before the first estimate: no estimate to solve from, counted, the arc kept.
  auto fresh = fw::make_controller(loop.gains);
  fw::GuidanceState fresh_state{};
  table.retarget.at_sample = 1;
  table.retarget.time_of_flight_s = 10.0;
  (void)fw::guided_step(fresh, table, fresh_state, unit, 0, fw::Vec<double, 2>{0.0, 0.0}, false, u);
  (void)fw::guided_step(fresh, table, fresh_state, unit, 1, fw::Vec<double, 2>{0.0, 0.0}, false, u);
  CHECK_FALSE(fresh_state.retargeted);
  CHECK(fresh.counters().retarget_failures == 1);
  CHECK(std::isfinite(u[0]));
}

TEST_CASE("retargeting: retarget_at that cannot be flown is refused with the key and what is expected",
          "[guidance][retarget]") {
  const std::string leo = ms::read_mission_file(SRPCTL_SOURCE_DIR "/missions/leo-cubesat.toml");
  const auto refused = [](const std::string& text, const std::string& expected) {
    try {
      (void)ms::parse_mission(text, "bad.toml");
      FAIL("accepted: " << expected);
    } catch (const ms::InputError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find("retarget_at") != std::string::npos);
      CHECK(std::string(e.what()).find(expected) != std::string::npos);
    }
  };
  refused(replaced(leo, "revolutions = 0", "revolutions = 0\nretarget_at = 1800.0"),
          "expected 0 < retarget_at < time_of_flight");
  refused(replaced(leo, "revolutions = 0", "revolutions = 0\nretarget_at = -5.0"), "retarget_at");
  refused(replaced(replaced(leo, "revolutions = 0", "revolutions = 0\nretarget_at = 1000.0"), "horizon = 1800.0",
                   "horizon = 900.0"),
          "expected the retargeting within the horizon");
  refused(replaced(leo, "revolutions = 0", "revolutions = 0\nretarget_at = 1799.6"),
          "expected retarget_at at least half a sample before the arrival");
  const std::string orbit_raise = ms::read_mission_file(SRPCTL_SOURCE_DIR "/missions/leo-orbit-raise.toml");
  refused(replaced(orbit_raise, "revolutions = 0", "revolutions = 0\nretarget_at = 60.0"), "reference = \"kepler\"");
  const std::string cw = ms::read_mission_file(SRPCTL_SOURCE_DIR "/tests/host/missions/cw-station-keeping.toml");
  refused(replaced(cw, "[guidance]", "[guidance]\nretarget_at = 60.0"), "gravity-gradient or paper plant");
}

}  // namespace
}  // namespace onboard_guidance_test
