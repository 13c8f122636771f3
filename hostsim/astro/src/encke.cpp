// Encke's method with Battin's f(q) (see encke.hpp).
#include "srpctl/astro/encke.hpp"

#include <algorithm>
#include <cmath>

#include "srpctl/astro/kepler.hpp"

namespace srpctl::astro {
namespace {}  // namespace

double encke_f(double q) {
  if (!(q > -1.0)) throw AstroError("encke: q must exceed -1 (the deviation reaches the attracting centre)");
  const double s = (1.0 + q) * std::sqrt(1.0 + q);
  return q * (3.0 + 3.0 * q + q * q) / ((1.0 + s) * s);
}

Dopri5Options encke_options(double rtol, double atol_position, double atol_velocity) {
  Dopri5Options o;
  o.rtol = rtol;
  o.atol << Eigen::Vector3d::Constant(atol_position), Eigen::Vector3d::Constant(atol_velocity);
  return o;
}

EnckeResult integrate_encke(double mu, const CartesianState& reference, double reference_epoch,
                            const CartesianState& deviation_t0, double t0, double t1, const PerturbingAcceleration& a_p,
                            const Dopri5Options& options) {
  const OdeRhs rhs = [&](double t, const Vector6d& y) {
    const CartesianState ref = propagate_kepler(mu, reference, t - reference_epoch);
    const Eigen::Vector3d d = y.head<3>();
    const double rho2 = ref.r_N.squaredNorm();
    const double rho = std::sqrt(rho2);
    const double q = d.dot(2.0 * ref.r_N + d) / rho2;
    CartesianState x;
    x.r_N = ref.r_N + d;
    x.v_N = ref.v_N + y.tail<3>();
    Vector6d dy;
    dy.head<3>() = y.tail<3>();
    dy.tail<3>() = -(mu / (rho2 * rho)) * (d - encke_f(q) * x.r_N) + a_p(t, x);
    return dy;
  };
  Vector6d y0;
  y0 << deviation_t0.r_N, deviation_t0.v_N;
  Dopri5Options opt = options;
  if (!(opt.initial_step > 0.0)) {
    opt.initial_step = std::abs(t1 - t0);
    const double alpha = 2.0 / reference.r_N.norm() - reference.v_N.squaredNorm() / mu;  // 1/a
    if (alpha > 0.0)
      opt.initial_step = std::min(opt.initial_step, 2.0 * M_PI / (std::sqrt(mu) * alpha * std::sqrt(alpha)) / 100.0);
  }
  EnckeResult out;
  const Vector6d y1 = integrate_dopri5(rhs, t0, y0, t1, opt, &out.stats);
  out.reference_N = propagate_kepler(mu, reference, t1 - reference_epoch);
  out.deviation_N.r_N = y1.head<3>();
  out.deviation_N.v_N = y1.tail<3>();
  out.state_N.r_N = out.reference_N.r_N + out.deviation_N.r_N;
  out.state_N.v_N = out.reference_N.v_N + out.deviation_N.v_N;
  return out;
}

CartesianState propagate_perturbed(double mu, const CartesianState& x_t0, double t0, double t1,
                                   const PerturbingAcceleration& a_p, const Dopri5Options& options,
                                   Dopri5Stats* stats) {
  const EnckeResult r = integrate_encke(mu, x_t0, t0, CartesianState{}, t0, t1, a_p, options);
  if (stats != nullptr) *stats = r.stats;
  return r.state_N;
}

}  // namespace srpctl::astro
