#include "srpctl/mission/orbital_elements.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace srpctl::mission {
namespace {

constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;

void require_element(bool holds, const char* what) {
  if (!holds) throw std::invalid_argument(std::string("state_from_elements: needs ") + what);
}

}  // namespace

void sin_cos_deg(double angle_deg, double& sine, double& cosine) {
  const double turn = std::remainder(angle_deg, 360.0);           // exact, in [-180, 180]
  const double quadrant = std::nearbyint(turn / 90.0);            // -2 ... 2
  const double x = (turn - 90.0 * quadrant) * kRadiansPerDegree;  // the difference is exact (Sterbenz)
  const double s = std::sin(x);
  const double c = std::cos(x);
  switch ((static_cast<int>(quadrant) % 4 + 4) % 4) {
    case 1:
      sine = c;
      cosine = -s;
      return;
    case 2:
      sine = -s;
      cosine = -c;
      return;
    case 3:
      sine = -c;
      cosine = s;
      return;
    default:
      sine = s;
      cosine = c;
      return;
  }
}

InertialState state_from_elements(const OrbitalElements& el, double mu_m3_s2) {
  require_element(mu_m3_s2 > 0.0 && std::isfinite(mu_m3_s2), "mu > 0, finite");
  require_element(el.a_m > 0.0 && std::isfinite(el.a_m), "a > 0, finite (an ellipse or circle)");
  require_element(el.e >= 0.0 && el.e < 1.0, "0 <= e < 1 (no parabola or hyperbola)");
  require_element(el.i_deg >= 0.0 && el.i_deg <= 180.0, "0 <= i <= 180 deg");
  require_element(std::isfinite(el.raan_deg) && std::isfinite(el.argp_deg) && std::isfinite(el.nu_deg),
                  "finite raan, argp and nu");
  double s_raan = 0.0, c_raan = 0.0, s_i = 0.0, c_i = 0.0, s_argp = 0.0, c_argp = 0.0, s_nu = 0.0, c_nu = 0.0;
  sin_cos_deg(el.raan_deg, s_raan, c_raan);
  sin_cos_deg(el.i_deg, s_i, c_i);
  sin_cos_deg(el.argp_deg, s_argp, c_argp);
  sin_cos_deg(el.nu_deg, s_nu, c_nu);

  const double p = el.a_m * (1.0 - el.e) * (1.0 + el.e);  // a (1 - e^2) without cancellation in 1 - e^2
  const double radius = p / (1.0 + el.e * c_nu);
  const Eigen::Vector3d r_pqw(radius * c_nu, radius * s_nu, 0.0);
  const double speed_scale = std::sqrt(mu_m3_s2 / p);
  const Eigen::Vector3d v_pqw(-speed_scale * s_nu, speed_scale * (el.e + c_nu), 0.0);

  Eigen::Matrix3d rotation;  // R3(-raan) R1(-i) R3(-argp)
  rotation.row(0) << c_raan * c_argp - s_raan * s_argp * c_i, -c_raan * s_argp - s_raan * c_argp * c_i, s_raan * s_i;
  rotation.row(1) << s_raan * c_argp + c_raan * s_argp * c_i, -s_raan * s_argp + c_raan * c_argp * c_i, -c_raan * s_i;
  rotation.row(2) << s_argp * s_i, c_argp * s_i, c_i;
  InertialState state{rotation * r_pqw, rotation * v_pqw};
  require_element(state.r_m.allFinite() && state.v_m_s.allFinite(), "elements whose state is finite (a too large)");
  return state;
}

}  // namespace srpctl::mission
