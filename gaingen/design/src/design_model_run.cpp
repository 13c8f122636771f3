// The design model's nominal run (design_model_run.hpp).
#include "srpctl/gaingen/design_model_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace srpctl::gaingen {

namespace {

constexpr double kSpeedOfLight_m_s = 299792458.0;
constexpr double kEarthEquatorialRadius_m = 6378137.0;  // R_E (WGS-84), srpctl::astro's shadow radius

// out = M v, each row summed in index order.
void multiply(const Eigen::MatrixXd& m, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
  out.resize(m.rows());
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    double s = 0.0;
    for (Eigen::Index c = 0; c < m.cols(); ++c) s += m(r, c) * v(c);
    out(r) = s;
  }
}

// out += M v, each row's products summed in index order onto out(r).
void multiply_add(const Eigen::MatrixXd& m, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    double s = out(r);
    for (Eigen::Index c = 0; c < m.cols(); ++c) s += m(r, c) * v(c);
    out(r) = s;
  }
}

void track(std::vector<SignalPeak>& peaks, const Eigen::VectorXd& v, long k, double t_s, bool& finite) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double a = std::fabs(v(i));
    if (!std::isfinite(a)) finite = false;
    SignalPeak& p = peaks[static_cast<std::size_t>(i)];
    if (a > p.value) p = {a, k, t_s};
  }
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("simulate_loop: ") + what);
}

Eigen::Vector3d to3(const Eigen::VectorXd& v) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out.head(std::min<Eigen::Index>(v.size(), 3)) = v.head(std::min<Eigen::Index>(v.size(), 3));
  return out;
}

// The SRP acceleration at the MECO position, inertial frame (header: srpctl::astro's models).
Eigen::Vector3d srp_at_meco(const mission::Mission& m, std::string& source) {
  const mission::SrpSection& s = *m.srp;
  const Eigen::Vector3d sun = to3(s.sun_direction).normalized();
  const Eigen::Vector3d r = to3(m.scenario.meco_position_m);
  const double pressure = s.solar_flux_W_m2 / kSpeedOfLight_m_s;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  switch (s.model) {
    case mission::SrpModel::constant:
      a = to3(s.constant_acceleration_m_s2);
      source = "srp constant acceleration";
      break;
    case mission::SrpModel::cannonball:
      a = -s.cr * (s.area_m2 / s.mass_kg) * pressure * sun;
      source = "cannonball SRP at MECO, held constant";
      break;
    case mission::SrpModel::flat_plate: {
      const double c = std::cos(s.incidence_rad), sn = std::sin(s.incidence_rad);
      Eigen::Vector3d n(c * sun.x() - sn * sun.y(), sn * sun.x() + c * sun.y(), sun.z());
      n.normalize();
      double cos_th = n.dot(sun);
      if (cos_th < 0.0) {
        n = -n;
        cos_th = -cos_th;
      }
      a = -pressure * (s.area_m2 / s.mass_kg) * cos_th *
          ((1.0 - s.reflectivity) * sun + 2.0 * (s.reflectivity * cos_th + s.diffuse / 3.0) * n);
      source = "flat-plate SRP at MECO, held constant";
      break;
    }
  }
  if (s.shadow == mission::ShadowModel::cylindrical) {
    const double along = r.dot(sun);
    if (along < 0.0 && (r - along * sun).norm() < kEarthEquatorialRadius_m) {
      a.setZero();
      source += " (MECO in the Earth's shadow: 0)";
    }
  }
  return a;
}

// Inertial -> Hill frame at MECO (header): rows x_hat, y_hat, z_hat.
Eigen::Matrix3d hill_rotation(const mission::Mission& m) {
  const Eigen::Vector3d r1 = to3(m.scenario.meco_position_m);
  const Eigen::Vector3d r2 = to3(m.guidance->target_position_m);
  const Eigen::Vector3d x_hat = r1.normalized();
  Eigen::Vector3d z_hat = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d normal = r1.cross(r2);
  if (m.plant.dimension == 3 && normal.norm() > 1e-12 * r1.norm() * r2.norm()) z_hat = normal.normalized();
  const bool prograde = !m.guidance->retrograde;
  if ((z_hat.z() < 0.0) == prograde) z_hat = -z_hat;
  Eigen::Matrix3d rot;
  rot.row(0) = x_hat.transpose();
  rot.row(1) = z_hat.cross(x_hat).normalized().transpose();
  rot.row(2) = z_hat.transpose();
  return rot;
}

}  // namespace

LoopPeaks simulate_loop(const DesignLoop& l) {
  const Eigen::Index n = l.Ad.rows(), nu = l.Bd.cols(), p = l.C.rows(), nz = l.phi.rows();
  require(l.Ad.cols() == n && l.Bd.rows() == n && l.Gd.rows() == n && l.C.cols() == n, "plant dimensions");
  require(nz >= n && l.phi.cols() == nz && l.gamma.rows() == nz && l.gamma.cols() == nu && l.cz.rows() == p &&
              l.cz.cols() == nz && l.L.rows() == nz && l.L.cols() == p && l.K.rows() == nu && l.K.cols() == nz &&
              l.init.rows() == nz && l.init.cols() == p,
          "observer or controller dimensions");
  require(l.x0.size() == n && l.d.size() == l.Gd.cols(), "initial state or disturbance size");
  require(!l.u_max || l.u_max->size() == nu, "u_max size");
  require(l.samples >= 0, "samples < 0");

  LoopPeaks peaks;
  peaks.estimate.resize(static_cast<std::size_t>(n));
  peaks.output.resize(static_cast<std::size_t>(p));
  peaks.command.resize(static_cast<std::size_t>(nu));
  peaks.disturbance.resize(static_cast<std::size_t>(nz - n));

  Eigen::VectorXd x = l.x0, y, z, zbar, innovation, u = Eigen::VectorXd::Zero(nu), gd_d, next;
  multiply(l.Gd, l.d, gd_d);
  for (long k = 0; k <= l.samples; ++k) {
    const double t_s = static_cast<double>(k) * l.sample_time_s;
    multiply(l.C, x, y);
    if (k == 0) {
      multiply(l.init, y, z);
    } else {
      multiply(l.phi, z, zbar);
      multiply_add(l.gamma, u, zbar);
      innovation = y;
      for (Eigen::Index i = 0; i < p; ++i) {
        double s = innovation(i);
        for (Eigen::Index c = 0; c < nz; ++c) s -= l.cz(i, c) * zbar(c);
        innovation(i) = s;
      }
      z = zbar;
      multiply_add(l.L, innovation, z);
    }
    multiply(l.K, z, u);
    u = -u;
    if (l.u_max) {
      for (Eigen::Index j = 0; j < nu; ++j) u(j) = std::min(std::max(u(j), -(*l.u_max)(j)), (*l.u_max)(j));
    }
    if (l.max_norm) {
      double n2 = 0.0;
      for (Eigen::Index j = 0; j < nu; ++j) n2 += u(j) * u(j);
      const double norm = std::sqrt(n2);
      if (norm > *l.max_norm) {
        const double f = *l.max_norm / norm;
        for (Eigen::Index j = 0; j < nu; ++j) u(j) *= f;
      }
    }
    track(peaks.estimate, z.head(n), k, t_s, peaks.finite);
    track(peaks.output, y, k, t_s, peaks.finite);
    track(peaks.command, u, k, t_s, peaks.finite);
    track(peaks.disturbance, z.tail(nz - n), k, t_s, peaks.finite);
    // x_{k+1} = A_d x_k + B_d u_k + G_d d
    multiply(l.Ad, x, next);
    multiply_add(l.Bd, u, next);
    next += gd_d;
    x = next;
  }
  return peaks;
}

DesignModelRun design_model_run(const Design& d, const mission::Mission& m) {
  DesignModelRun run;
  DesignLoop& l = run.loop;
  const Eigen::Index n = d.plant.A.rows(), nu = d.plant.B.cols(), q = d.plant.G.cols();
  const Eigen::Index nz = d.observer.A.rows();
  l.Ad = d.Ad;
  l.Bd = d.Bd;
  l.Gd = d.Gd;
  l.C = d.plant.C;
  l.phi = d.observer.A;
  l.gamma = Eigen::MatrixXd::Zero(nz, nu);
  l.gamma.topRows(n) = d.Bd;
  l.cz = d.observer.C;
  l.L = d.observer.L;
  l.K = d.K_augmented;
  l.init = d.init;
  l.u_max = m.actuators.max_acceleration_m_s2;
  l.max_norm = m.actuators.max_norm_m_s2;
  l.sample_time_s = d.sample_time_s;
  l.samples = std::lround(m.scenario.horizon_s / d.sample_time_s);
  l.d = Eigen::VectorXd::Zero(q);
  if (m.plant.model == mission::PlantModel::explicit_matrices) {
    l.x0 = m.scenario.initial_state;
    if (m.srp) {
      l.d = m.srp->constant_acceleration_m_s2;
      run.disturbance_source = "srp acceleration vector";
    } else {
      run.disturbance_source = "none ([srp] absent)";
    }
  } else {
    const Eigen::Index dim = m.plant.dimension;
    l.x0 = Eigen::VectorXd(n);
    l.x0 << m.scenario.injection_position_error_m, m.scenario.injection_velocity_error_m_s;
    run.meco_velocity_omitted = m.scenario.meco_velocity_m_s.has_value();
    if (m.srp) {
      Eigen::Vector3d a = srp_at_meco(m, run.disturbance_source);
      if (m.plant.model == mission::PlantModel::clohessy_wiltshire) {
        a = hill_rotation(m) * a;
        run.disturbance_source += ", in the Hill frame at MECO";
      }
      l.d = a.head(dim);
    } else {
      run.disturbance_source = "none ([srp] absent)";
    }
  }
  run.peaks = simulate_loop(l);
  return run;
}

std::vector<RangeCheck> check_ranges(const DesignModelRun& run, const mission::Mission& m) {
  const mission::FirmwareSection& fw = m.firmware;
  const LoopPeaks& p = run.peaks;
  const bool physical = m.plant.model != mission::PlantModel::explicit_matrices;
  const char* xyz[] = {"x", "y", "z"};
  const auto axis_name = [&](std::size_t i) { return physical && i < 3 ? std::string(xyz[i]) : std::to_string(i + 1); };
  const auto declared = [](const std::optional<Eigen::VectorXd>& v, std::size_t i) -> std::optional<double> {
    if (!v) return std::nullopt;
    return (*v)(static_cast<Eigen::Index>(i));
  };
  std::vector<RangeCheck> out;
  const auto add = [&](const std::string& key, const std::string& axis, const std::string& unit,
                       const std::string& signal, std::optional<double> value, const SignalPeak& reached) {
    out.push_back(RangeCheck{key, axis, unit, signal, value, reached, p.finite});
  };
  if (physical) {
    const std::size_t dim = static_cast<std::size_t>(m.plant.dimension);
    for (std::size_t i = 0; i < dim; ++i) {
      const SignalPeak& est = p.estimate[i];
      const SignalPeak& meas = p.output[i];
      const bool by_measurement = meas.value > est.value;
      add("position_error_range", axis_name(i), "m", by_measurement ? "measurement" : "estimate",
          declared(fw.output_error_range, i), by_measurement ? meas : est);
    }
    for (std::size_t i = 0; i < dim; ++i) {
      add("velocity_error_range", "v" + axis_name(i), "m/s", "estimate", declared(fw.state_error_range, dim + i),
          p.estimate[dim + i]);
    }
  } else {
    for (std::size_t i = 0; i < p.estimate.size(); ++i)
      add("state_error_range", axis_name(i), "", "estimate", declared(fw.state_error_range, i), p.estimate[i]);
    for (std::size_t i = 0; i < p.output.size(); ++i)
      add("output_error_range", axis_name(i), "", "measurement", declared(fw.output_error_range, i), p.output[i]);
  }
  for (std::size_t j = 0; j < p.command.size(); ++j)
    add("command_range", axis_name(j), "m/s^2", "command", declared(fw.command_range, j), p.command[j]);
  for (std::size_t j = 0; j < p.disturbance.size(); ++j) {
    add("disturbance_range", axis_name(j), "m/s^2", "disturbance estimate", declared(fw.disturbance_range, j),
        p.disturbance[j]);
  }
  return out;
}

}  // namespace srpctl::gaingen
