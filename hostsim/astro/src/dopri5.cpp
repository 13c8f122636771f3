// Dormand–Prince 5(4) with Hairer's error norm and step control (see dopri5.hpp).
#include "srpctl/astro/dopri5.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "srpctl/astro/state.hpp"

namespace srpctl::astro {
namespace {

// Dormand & Prince (1980), the RK5(4)7M pair; E = b5 − b4 (Hairer et al., §II.5).
constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
constexpr double a21 = 1.0 / 5.0;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0, a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0, a64 = 49.0 / 176.0,
                 a65 = -5103.0 / 18656.0;
constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0, b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0, e5 = -17253.0 / 339200.0,
                 e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;

double rms_norm(const Vector6d& e, const Vector6d& scale) {
  return std::sqrt((e.cwiseQuotient(scale)).squaredNorm() / 6.0);
}

}  // namespace

Vector6d integrate_dopri5(const OdeRhs& f, double t0, const Vector6d& y0, double t1, const Dopri5Options& options,
                          Dopri5Stats* stats) {
  if (!(options.rtol > 0.0) || !std::isfinite(options.rtol) || !(options.atol.array() > 0.0).all() ||
      !options.atol.allFinite())
    throw AstroError("dopri5: rtol and every atol must be positive and finite");
  if (!std::isfinite(t0) || !std::isfinite(t1) || !y0.allFinite())
    throw AstroError("dopri5: t0, t1 and y0 must be finite");
  Dopri5Stats local;
  Dopri5Stats& st = stats != nullptr ? *stats : local;
  st = Dopri5Stats{};
  if (t1 == t0) return y0;
  const double dir = t1 > t0 ? 1.0 : -1.0;
  const double span = std::abs(t1 - t0);

  auto eval = [&](double t, const Vector6d& y) {
    ++st.evaluations;
    Vector6d k = f(t, y);
    if (!k.allFinite()) throw AstroError("dopri5: the right-hand side is not finite");
    return k;
  };
  auto scale_of = [&](const Vector6d& a, const Vector6d& b) {
    return Vector6d(options.atol.array() + options.rtol * a.cwiseAbs().cwiseMax(b.cwiseAbs()).array());
  };

  double t = t0;
  Vector6d y = y0;
  Vector6d k1 = eval(t, y);

  // Initial step (Hairer, Nørsett, Wanner, §II.4, "Starting step size").
  double h = options.initial_step;
  if (!(h > 0.0)) {
    const Vector6d sc = scale_of(y, y);
    const double d0 = rms_norm(y, sc);
    const double d1 = rms_norm(k1, sc);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, span);
    const Vector6d k2 = eval(t + dir * h0, y + dir * h0 * k1);
    const double d2 = rms_norm(k2 - k1, sc) / h0;
    const double dmax = std::max(d1, d2);
    const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / 5.0);
    h = std::min(100.0 * h0, h1);
  }
  h = std::min({h, options.max_step, span});

  bool last_rejected = false;
  while (true) {
    if (st.accepted + st.rejected >= options.max_steps)
      throw AstroError("dopri5: more than " + std::to_string(options.max_steps) + " steps");
    const double remaining = std::abs(t1 - t);
    const bool final_step = h >= remaining * (1.0 - 1e-12);
    if (final_step) h = remaining;
    if (h < 1e-14 * std::max(std::abs(t), span))
      throw AstroError("dopri5: step size underflow at t = " + std::to_string(t));
    const double hs = dir * h;

    const Vector6d k2 = eval(t + c2 * hs, y + hs * (a21 * k1));
    const Vector6d k3 = eval(t + c3 * hs, y + hs * (a31 * k1 + a32 * k2));
    const Vector6d k4 = eval(t + c4 * hs, y + hs * (a41 * k1 + a42 * k2 + a43 * k3));
    const Vector6d k5 = eval(t + c5 * hs, y + hs * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const double t_new = final_step ? t1 : t + hs;
    const Vector6d k6 = eval(t_new, y + hs * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    const Vector6d y_new = y + hs * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    const Vector6d k7 = eval(t_new, y_new);
    const Vector6d err_vec = hs * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const double err = rms_norm(err_vec, scale_of(y, y_new));

    const double fac_max = last_rejected ? 1.0 : 5.0;
    const double fac = err == 0.0 ? fac_max : std::min(fac_max, std::max(0.2, 0.9 * std::pow(err, -0.2)));
    if (err <= 1.0) {
      ++st.accepted;
      t = t_new;
      y = y_new;
      k1 = k7;
      last_rejected = false;
      if (final_step) return y;
    } else {
      ++st.rejected;
      last_rejected = true;
    }
    h = std::min(h * fac, options.max_step);
  }
}

}  // namespace srpctl::astro
