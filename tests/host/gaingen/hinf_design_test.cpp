// design() with controller.design = "hinf" on the shipped missions (what hostsim's `hinf` method does):
// gamma_min against its closed form sqrt(r) (G = B, R = r I, A not Hurwitz; tests/host/control/hinf_test.cpp
// and the Octave reference there), the flown gain is the discrete game's, and the discrete fallback
// when the continuous design gamma is below the discrete gamma_min.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "srpctl/control/hinf.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

namespace gg = srpctl::gaingen;
namespace ms = srpctl::mission;

ms::Mission hinf_mission(const std::string& file) {
  ms::Mission m = ms::load_mission(std::string(SRPCTL_MISSIONS_DIR) + "/" + file);
  m.controller.design = ms::ControllerDesign::hinf;
  return m;
}

void check_design(const ms::Mission& m, const gg::Design& d) {
  REQUIRE(d.hinf);
  const gg::HinfReport& h = *d.hinf;
  const double exact = std::sqrt(m.controller.R(0, 0));  // closed form, see the header comment
  CHECK(d.controller_design == "hinf");
  CHECK(h.gamma_min >= exact);
  CHECK(h.gamma_min <= exact * (1.0 + 2e-6));
  CHECK(h.gamma == m.controller.gamma_backoff * h.gamma_min);
  CHECK(h.residual <= 1e-12);
  CHECK(h.residual_discrete <= 1e-12);
  CHECK((d.K - h.K_discrete).norm() == 0.0);
  CHECK((h.K - m.controller.R.inverse() * d.plant.B.transpose() * h.X).norm() <= 1e-14 * h.K.norm());
  CHECK(gg::spectral_radius(d.controller_eigenvalues) < 1.0);
  CHECK(h.worst_case_margin_discrete > 0.0);
  CHECK(h.gamma_min_discrete >= h.gamma_min);
}

}  // namespace

TEST_CASE("hinf design of the paper mission flies the discrete game gain at 1.1 gamma_min", "[hinf]") {
  const ms::Mission m = hinf_mission("paper.toml");
  const gg::Design d = gg::design(m);
  check_design(m, d);
  CHECK(d.hinf->gamma_discrete_source == "continuous");
  CHECK(d.hinf->gamma_discrete == d.hinf->gamma);
  CHECK(d.hinf->gamma_discrete_note.empty());
}

TEST_CASE("hinf design of the leo-cubesat mission has gamma_min = sqrt(r) = 1000", "[hinf]") {
  const ms::Mission m = hinf_mission("leo-cubesat.toml");
  const gg::Design d = gg::design(m);
  check_design(m, d);
  CHECK(d.hinf->gamma_discrete_source == "continuous");
}

TEST_CASE("hinf design falls back to the discrete gamma_min when the continuous gamma is not attainable", "[hinf]") {
  // Paper plant, T = 0.1 s: the discrete gamma_min is 1.0404 (Octave, hinf_reference.inc), above
  // 1.01 * gamma_min = 1.01.
  ms::Mission m = hinf_mission("paper.toml");
  m.controller.gamma_backoff = 1.01;
  const gg::Design d = gg::design(m);
  REQUIRE(d.hinf);
  CHECK(d.hinf->gamma_discrete_source == "discrete-gamma-min");
  CHECK(d.hinf->gamma_discrete == 1.01 * d.hinf->gamma_min_discrete);
  CHECK(std::abs(d.hinf->gamma_min_discrete - 1.0404252300) <= 2e-6 * 1.0404252300);
  CHECK_FALSE(d.hinf->gamma_discrete_note.empty());
  CHECK(gg::spectral_radius(d.controller_eigenvalues) < 1.0);
}
