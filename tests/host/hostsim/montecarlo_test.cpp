// The Monte Carlo draws (srpctl/hostsim/dispersion.hpp): reproducible from (seed, run index) alone,
// distributed as declared (sample moments within 5 standard errors), planar z draws zeroed, and the
// dispersed mission taking exactly the drawn values.
#include "srpctl/hostsim/montecarlo.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "srpctl/mission/mission.hpp"

namespace hs = srpctl::hostsim;
namespace ms = srpctl::mission;

namespace {

ms::MonteCarloSection sigmas() {
  ms::MonteCarloSection mc;
  mc.injection_position_sigma_m = 10.0;
  mc.injection_velocity_sigma_m_s = 0.1;
  mc.srp_area_sigma = 0.1;
  mc.srp_mass_sigma = 0.02;
  mc.srp_reflectivity_sigma = 0.05;
  mc.srp_incidence_sigma_rad = 0.01;
  mc.sensor_noise_sigma = 0.2;
  mc.sensor_bias_sigma_m = 0.5;
  mc.thrust_scale_sigma = 0.03;
  mc.thrust_misalignment_sigma_rad = 0.004;
  return mc;
}

}  // namespace

TEST_CASE("montecarlo draws depend only on the campaign seed and the run index") {
  const ms::MonteCarloSection mc = sigmas();
  const hs::Dispersion a = hs::draw_dispersion(mc, 3, 2026, 17);
  const hs::Dispersion b = hs::draw_dispersion(mc, 3, 2026, 17);
  CHECK(a.dr_m == b.dr_m);
  CHECK(a.dv_m_s == b.dv_m_s);
  CHECK(a.thrust_misalignment_rad == b.thrust_misalignment_rad);
  CHECK(a.sensor_seed == b.sensor_seed);
  // Neighbouring runs and seeds get different streams.
  std::set<std::uint64_t> seeds;
  for (std::uint64_t s = 0; s < 4; ++s)
    for (std::uint64_t i = 0; i < 256; ++i) seeds.insert(hs::run_seed(s, i));
  CHECK(seeds.size() == 4 * 256);
}

TEST_CASE("montecarlo draws have the declared mean and sigma") {
  const ms::MonteCarloSection mc = sigmas();
  constexpr int n = 4000;
  struct Moment {
    double sum = 0, sum2 = 0;
    void add(double x) {
      sum += x;
      sum2 += x * x;
    }
  } dr, dv, area, incidence, thrust, mis;
  for (int i = 0; i < n; ++i) {
    const hs::Dispersion d = hs::draw_dispersion(mc, 3, 99, static_cast<std::uint64_t>(i));
    dr.add(d.dr_m[1]);
    dv.add(d.dv_m_s[2]);
    area.add(d.area_factor - 1.0);
    incidence.add(d.incidence_rad);
    thrust.add(d.thrust_scale - 1.0);
    mis.add(d.thrust_misalignment_rad);
  }
  // Mean of n N(0, s²): standard error s/sqrt(n); sample variance: standard error s² sqrt(2/n).
  const auto check = [&](const Moment& m, double sigma) {
    const double mean = m.sum / n, var = m.sum2 / n - mean * mean;
    CHECK(std::abs(mean) < 5.0 * sigma / std::sqrt(double(n)));
    CHECK(std::abs(var - sigma * sigma) < 5.0 * sigma * sigma * std::sqrt(2.0 / n));
  };
  check(dr, mc.injection_position_sigma_m);
  check(dv, mc.injection_velocity_sigma_m_s);
  check(area, mc.srp_area_sigma);
  check(incidence, mc.srp_incidence_sigma_rad);
  check(thrust, mc.thrust_scale_sigma);
  check(mis, mc.thrust_misalignment_sigma_rad);
}

TEST_CASE("montecarlo planar missions apply no z dispersion") {
  const hs::Dispersion d = hs::draw_dispersion(sigmas(), 2, 5, 3);
  CHECK(d.dr_m[2] == 0.0);
  CHECK(d.dv_m_s[2] == 0.0);
  CHECK(d.bias_m[2] == 0.0);
  CHECK(d.dr_m[0] != 0.0);
}

TEST_CASE("montecarlo dispersed mission takes the drawn values") {
  const ms::Mission m = ms::load_mission(SRPCTL_SOURCE_DIR "/missions/leo-cubesat.toml");
  const hs::Dispersion d = hs::draw_dispersion(sigmas(), 3, 1, 0);
  const ms::Mission x = hs::dispersed_mission(m, d);
  CHECK(x.scenario.injection_position_error_m(1) == m.scenario.injection_position_error_m(1) + d.dr_m[1]);
  CHECK(x.srp->area_m2 == m.srp->area_m2 * d.area_factor);
  CHECK(x.srp->mass_kg == m.srp->mass_kg * d.mass_factor);
  CHECK(x.srp->cr == m.srp->cr * d.reflectivity_factor);
  CHECK(x.sensors.position_noise_m(0) == m.sensors.position_noise_m(0) * d.noise_factor);
  CHECK(x.sensors.seed == d.sensor_seed);
}

TEST_CASE("montecarlo a non-positive mass factor fails the run with a reason") {
  const ms::Mission m = ms::load_mission(SRPCTL_SOURCE_DIR "/missions/leo-cubesat.toml");
  hs::Dispersion d;
  d.mass_factor = -0.1;
  CHECK_THROWS_WITH(hs::dispersed_mission(m, d), Catch::Contains("mass"));
}

TEST_CASE("montecarlo a run's metrics equal hostsim run's on its dispersed scenario with the trace recorded") {
  // run_campaign accumulates the metrics sample by sample without a trace; flying the same dispersed
  // scenario with the trace recorded and computing the metrics from it gives the same bits.
  ms::Mission m = ms::parse_mission(
      [] {
        std::string text = ms::read_mission_file(SRPCTL_SOURCE_DIR "/missions/paper.toml");
        const std::string from = "horizon = 4000.0";
        return text.replace(text.find(from), from.size(), "horizon = 30.0");
      }(),
      "paper-30s.toml");
  hs::CampaignOptions o;
  o.campaign.seed = 11;
  o.campaign.runs = 2;
  o.campaign.methods = {hs::Method::lqr, hs::Method::observer_lqr_dob};
  const std::vector<hs::RunRow> rows = hs::run_campaign(m, o);
  REQUIRE(rows.size() == 4);
  const hs::Scenario nominal = hs::build_scenario(m);
  for (const hs::RunRow& row : rows) {
    REQUIRE(row.status == hs::RunStatus::ok);
    const ms::Mission dm = hs::dispersed_mission(m, row.dispersion);
    hs::Scenario s = hs::dispersed_scenario(dm, row.dispersion, nominal);
    CHECK(s.thrust_map != Eigen::Matrix3d::Identity());  // the thrust dispersion acts
    s.record_trace = true;
    const hs::MethodResult r = hs::run_method(s, m, row.method, ms::Arithmetic::float64);
    REQUIRE(r.trace.rows == 301);
    const hs::Metrics want = hs::compute_metrics(r.trace, s.sample_time_s);
    REQUIRE(row.metrics.has_value());
    const hs::Metrics& got = *row.metrics;
    CHECK(got.terminal_error_m == want.terminal_error_m);
    CHECK(got.rms_error_m == want.rms_error_m);
    CHECK(got.control_energy == want.control_energy);
    CHECK(got.settling_time_s == want.settling_time_s);
    CHECK(got.steady_state_error_m == want.steady_state_error_m);
    CHECK(got.peak_error_m == want.peak_error_m);
    CHECK(r.metrics.rms_error_m == want.rms_error_m);
  }
}
