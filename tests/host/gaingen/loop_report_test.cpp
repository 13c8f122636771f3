// The loops of the paper mission's design: Kalman's margins for continuous LQR, closed-loop modes equal to
// the designed spectra (separation), the disturbance states' zero steady-state error, and the 4-state
// observer's steady-state bias against its closed form.
#include "srpctl/gaingen/loop_report.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

using Eigen::MatrixXd;
namespace gg = srpctl::gaingen;

struct PaperLoops {
  srpctl::mission::Mission mission = srpctl::mission::load_mission(SRPCTL_PAPER_MISSION);
  gg::Design flown = gg::design(mission);
  gg::Design plain = gg::design(gg::without_disturbance_states(mission));
  std::vector<gg::LoopReport> loops = gg::loop_reports(flown, plain);

  const gg::LoopReport& loop(const std::string& method) const {
    const auto it = std::find_if(loops.begin(), loops.end(), [&](const auto& r) { return r.method == method; });
    REQUIRE(it != loops.end());
    return *it;
  }
};

const PaperLoops& paper() {
  static const PaperLoops p;
  return p;
}

// Largest distance from a mode's eigenvalue to the nearest expected one, and the counts must agree.
double distance(const std::vector<srpctl::analysis::Mode>& modes, const gg::ComplexList& expected) {
  REQUIRE(modes.size() == expected.size());
  double worst = 0.0;
  for (const auto& m : modes) {
    double best = 1e300;
    for (const auto& e : expected) best = std::min(best, std::abs(m.eigenvalue - e));
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace

TEST_CASE("the paper design reports its five loops by method", "[loops]") {
  std::vector<std::string> names;
  for (const auto& r : paper().loops) names.push_back(r.method);
  CHECK(names == std::vector<std::string>{"lqr-continuous", "lqr", "observer-lqr", "observer-lqr-dob"});
}

TEST_CASE("continuous LQR on the paper plant has Kalman's margins: return-difference disk alpha at least 1",
          "[loops]") {
  const gg::LoopReport& r = paper().loop("lqr-continuous");
  CHECK(r.return_difference.alpha >= 1.0 - 1e-9);
  CHECK(r.return_difference.gain_lower <= 0.5 + 1e-9);
  CHECK(r.return_difference.phase_deg >= 60.0 - 1e-7);
  for (const auto& ch : r.channels) {
    REQUIRE(ch.phase_margin_deg);
    CHECK(*ch.phase_margin_deg >= 60.0 - 1e-7);
    CHECK_FALSE(ch.gain_margin_upper);
  }
}

TEST_CASE("closed-loop modes of each discrete loop are the designed controller and observer spectra", "[loops]") {
  const PaperLoops& p = paper();
  CHECK(distance(p.loop("lqr").modes, p.flown.controller_eigenvalues) < 1e-12);
  gg::ComplexList c = p.plain.controller_eigenvalues;
  c.insert(c.end(), p.plain.observer.eigenvalues.begin(), p.plain.observer.eigenvalues.end());
  CHECK(distance(p.loop("observer-lqr").modes, c) < 1e-10);
  gg::ComplexList dob = p.flown.controller_eigenvalues;
  dob.insert(dob.end(), p.flown.observer.eigenvalues.begin(), p.flown.observer.eigenvalues.end());
  CHECK(distance(p.loop("observer-lqr-dob").modes, dob) < 1e-10);
}

TEST_CASE("disturbance states remove the steady-state error of a constant matched disturbance", "[loops]") {
  const gg::LoopReport& dob = paper().loop("observer-lqr-dob");
  REQUIRE(dob.dc_gain);
  CHECK(dob.dc_gain->norm() < 1e-9);
  // The plotted step settles towards it: after ten time constants below 1 % of its peak.
  double peak = 0.0;
  for (const auto& y : dob.disturbance_step) peak = std::max(peak, y.norm());
  CHECK(dob.disturbance_step.back().norm() < 0.01 * peak);
}

TEST_CASE("state feedback and the 4-state observer keep a steady-state error, each its closed form", "[loops]") {
  const PaperLoops& p = paper();
  const gg::Design& d = p.plain;
  const Eigen::Index n = d.Ad.rows();
  const MatrixXd I = MatrixXd::Identity(n, n);
  const MatrixXd& C = d.plant.C;
  // Full state: x = (I - A_d + B_d K)^-1 G_d d.
  const MatrixXd sf = C * (I - d.Ad + d.Bd * d.K).inverse() * d.Gd;
  REQUIRE(p.loop("lqr").dc_gain);
  CHECK((*p.loop("lqr").dc_gain - sf).norm() <= 1e-12 * sf.norm());
  // Current-form observer: the prediction error eps = x - zbar obeys eps = A_d (I - L C) eps + G_d d, the
  // estimate lags by (I - L C) eps, and x = (I - A_d + B_d K)^-1 (G_d + B_d K (I - L C)(I - A_d (I - L C))^-1 G_d) d.
  const MatrixXd& L = d.observer.L;
  const MatrixXd bias = (I - L * C) * (I - d.Ad * (I - L * C)).inverse() * d.Gd;
  const MatrixXd ob = C * (I - d.Ad + d.Bd * d.K).inverse() * (d.Gd + d.Bd * d.K * bias);
  REQUIRE(p.loop("observer-lqr").dc_gain);
  CHECK((*p.loop("observer-lqr").dc_gain - ob).norm() <= 1e-10 * ob.norm());
  // Not the separation principle: the biased estimate moves the steady state away from state feedback's.
  CHECK((ob - sf).norm() > 0.1 * sf.norm());
}
