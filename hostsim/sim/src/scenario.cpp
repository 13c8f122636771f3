// The truth model (scenario.hpp).
#include "srpctl/hostsim/scenario.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "srpctl/astro/encke.hpp"
#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/lambert.hpp"
#include "srpctl/control/discretize.hpp"

namespace srpctl::hostsim {
namespace {

// The longest arc sampled once per scenario (48 B a sample: 48 MiB at most).
constexpr long kMostGuidanceSamples = 1L << 20;

Eigen::Vector3d to3(const Eigen::VectorXd& v) {
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out.head(v.size()) = v;
  return out;
}

astro::SrpModel srp_model(const mission::Mission& m) {
  astro::SrpModel out;
  if (!m.srp) return out;
  const mission::SrpSection& s = *m.srp;
  out.sun_unit_N = to3(s.sun_direction);
  out.shadow = s.shadow == mission::ShadowModel::cylindrical;
  switch (s.model) {
    case mission::SrpModel::constant:
      out.kind = astro::SrpKind::constant;
      out.constant_N = to3(s.constant_acceleration_m_s2);
      break;
    case mission::SrpModel::cannonball:
      out.kind = astro::SrpKind::cannonball;
      out.cannonball = {s.cr, s.area_m2, s.mass_kg};
      break;
    case mission::SrpModel::flat_plate: {
      out.kind = astro::SrpKind::flat_plate;
      out.plate = {s.area_m2, s.mass_kg, s.reflectivity, s.diffuse};
      // The normal is the Sun direction turned by the incidence about z (docs/mission-format.md).
      const double c = std::cos(s.incidence_rad), sn = std::sin(s.incidence_rad);
      const Eigen::Vector3d& u = out.sun_unit_N;
      out.plate_normal_N = Eigen::Vector3d(c * u.x() - sn * u.y(), sn * u.x() + c * u.y(), u.z()).normalized();
      break;
    }
  }
  // The flux enters as the pressure at 1 AU scaled by solar_flux / 1361 (the distance stays 1 AU).
  out.sun_distance_m = astro::kAstronomicalUnit * std::sqrt(astro::kSolarFlux1AU / s.solar_flux_W_m2);
  return out;
}

// The linear truth's SRP depends on the position (integrated, not the exact step).
bool srp_varies(const Scenario& s) {
  return s.physical && s.srp.kind != astro::SrpKind::none && (s.srp.kind != astro::SrpKind::constant || s.srp.shadow);
}

// The linear truth's constant disturbance w (3 entries, the first nq used) when the SRP does not vary.
Eigen::Vector3d constant_disturbance(const Scenario& s) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  if (!s.physical) w.head(s.nq) = s.disturbance;
  if (s.physical && !srp_varies(s) && s.srp.kind == astro::SrpKind::constant) w = s.srp.constant_N;
  return w;
}

}  // namespace

void limit_samples(Scenario& s, long n) {
  if (n == kWholeHorizon) return;
  if (n < 1 || n > s.samples + 1)
    throw std::invalid_argument(std::to_string(n) + ": expected 1 to " + std::to_string(s.samples + 1) +
                                " (the mission's samples)");
  s.samples = n - 1;
}

mission::ErrorKind unsupported_error(std::string_view file) {
  return {mission::is_a<Unsupported>, mission::ExitStatus::bad_input, mission::error_prefix(file)};
}

Scenario build_scenario(const mission::Mission& m, const Scenario* guidance) {
  Scenario s;
  s.mission = &m;
  s.plant = mission::build_plant(m);
  s.n = s.plant.A.rows();
  s.nu = s.plant.B.cols();
  s.ny = s.plant.C.rows();
  s.nq = s.plant.G.cols();
  if (s.n > 6 || s.nu > 3 || s.nq > 3)
    throw Unsupported("plant: " + std::to_string(s.n) + " states, " + std::to_string(s.nu) + " inputs, " +
                      std::to_string(s.nq) + " disturbances; hostsim simulates at most 6 states and 3 of each");
  s.physical = m.plant.model != mission::PlantModel::explicit_matrices;
  s.hill = m.plant.model == mission::PlantModel::clohessy_wiltshire;
  s.truth = m.plant.model == mission::PlantModel::gravity_gradient || s.hill ? TruthModel::encke : TruthModel::linear;
  s.dimension = s.physical ? m.plant.dimension : 0;
  s.mu = m.mission.mu_m3_s2;
  s.sample_time_s = m.controller.sample_time_s;
  s.samples = mission::horizon_samples(m);
  s.integrator.rtol = m.scenario.relative_tolerance;
  s.integrator.atol = Vector6d::Constant(m.scenario.absolute_tolerance);
  s.initial.setZero();
  s.A6.setZero();
  s.B6.setZero();
  s.G6.setZero();
  s.A6.topLeftCorner(s.n, s.n) = s.plant.A;
  s.B6.topLeftCorner(s.n, s.nu) = s.plant.B;
  s.G6.topLeftCorner(s.n, s.nq) = s.plant.G;
  if (s.physical) {
    s.srp = srp_model(m);
    if (m.forces) {
      s.forces = mission::force_model(m);
      s.central_gm_difference_m3_s2 = s.forces->central_gm_m3_s2() - s.mu;
    }
    if (guidance != nullptr) {  // the nominal mission's guidance (scenario.hpp)
      s.reference_t0 = guidance->reference_t0;
      s.guidance_offset = guidance->guidance_offset;
      s.guidance = guidance->guidance;
      s.guidance_samples = guidance->guidance_samples;
    } else {
      const mission::GuidanceArc arc = mission::guidance_arc(m, s.forces.get(), s.samples);
      s.reference_t0 = arc.x0_N;
      s.guidance_offset = arc.offset;
      s.guidance = arc.check;
      if (s.samples < kMostGuidanceSamples) {  // longer arcs are propagated at each sample (guidance_at)
        auto samples = std::make_shared<std::vector<astro::CartesianState>>();
        samples->reserve(static_cast<std::size_t>(s.samples) + 1);
        for (long k = 0; k <= s.samples; ++k)
          samples->push_back(mission::guidance_state(arc, s.mu, s.sample_time_s, k));
        s.guidance_samples = std::move(samples);
      }
    }
    const Eigen::Vector3d meco_dv = m.scenario.meco_velocity_m_s
                                        ? Eigen::Vector3d(to3(*m.scenario.meco_velocity_m_s) - s.reference_t0.v_N)
                                        : Eigen::Vector3d::Zero();
    Eigen::Vector3d dv0 = meco_dv + to3(m.scenario.injection_velocity_error_m_s);
    Eigen::Vector3d dr0 = to3(m.scenario.injection_position_error_m);
    if (s.hill) {  // the injection errors are Hill-frame vectors at t = 0 (header comment)
      const Vector6d injection =
          inertial_deviation(hill_frame(s.reference_t0), to3(m.scenario.injection_position_error_m),
                             to3(m.scenario.injection_velocity_error_m_s));
      dr0 = injection.head<3>();
      dv0 = meco_dv + injection.tail<3>();
    }
    if (s.truth == TruthModel::encke) {
      s.initial << dr0, dv0;
    } else {
      const int d = s.dimension;
      s.initial.head(d) = dr0.head(d);
      s.initial.segment(d, d) = dv0.head(d);
    }
  } else {
    s.initial.head(s.n) = m.scenario.initial_state;
    s.disturbance = m.srp ? m.srp->constant_acceleration_m_s2 : Eigen::VectorXd::Zero(s.nq);
  }
  s.C6.topLeftCorner(s.ny, s.n) = s.plant.C;
  if (s.truth == TruthModel::linear && !srp_varies(s)) {
    // Ψ = ∫_0^T e^{As} ds from the augmented exponential with input matrix I; Φ − I = A Ψ, Γ = Ψ B,
    // Γ_w w = Ψ G w (scenario.hpp: the increment form keeps Φ − I's small entries exact to rounding).
    const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(s.n, s.n);
    const Eigen::MatrixXd Psi = control::c2d_zoh(s.plant.A, I, s.sample_time_s).B;
    s.exact_step = true;
    s.PhiMinusI6.topLeftCorner(s.n, s.n) = s.plant.A * Psi;
    s.Gamma6.topLeftCorner(s.n, s.nu) = Psi * s.plant.B;
    s.disturbance_step6.head(s.n) = Psi * (s.plant.G * constant_disturbance(s).head(s.nq));
  }
  return s;
}

astro::CartesianState reference_at(const Scenario& s, double t) {
  return astro::propagate_kepler(s.mu, s.reference_t0, t);
}

astro::CartesianState guidance_at(const Scenario& s, long k) {
  if (s.guidance_samples && k >= 0 && static_cast<std::size_t>(k) < s.guidance_samples->size())
    return (*s.guidance_samples)[static_cast<std::size_t>(k)];
  return mission::guidance_state(mission::GuidanceArc{s.reference_t0, s.guidance_offset, s.guidance}, s.mu,
                                 s.sample_time_s, k);
}

HillFrame hill_frame(const astro::CartesianState& reference) {
  const Eigen::Vector3d h = reference.r_N.cross(reference.v_N);
  const double r = reference.r_N.norm();
  const double h_norm = h.norm();
  if (!(h_norm > 0.0) || !(r > 0.0))
    throw astro::AstroError("hill_frame: the reference has no orbital plane (r x v = 0)");
  const Eigen::Vector3d x_hat = reference.r_N / r;
  const Eigen::Vector3d z_hat = h / h_norm;
  const Eigen::Vector3d y_hat = z_hat.cross(x_hat);
  HillFrame f;
  f.R_HN.row(0) = x_hat.transpose();
  f.R_HN.row(1) = y_hat.transpose();
  f.R_HN.row(2) = z_hat.transpose();
  f.rate_rad_s = h_norm / (r * r);
  f.radius_m = r;
  return f;
}

Vector6d hill_state(const Scenario& s, const HillFrame& f, const Vector6d& y) {
  const Eigen::Vector3d dr_H = f.R_HN * y.head<3>();
  Eigen::Vector3d dv_H = f.R_HN * y.tail<3>();
  // − ω_H × δr_H with ω_H = (0, 0, w): (+w δy, −w δx, 0).
  dv_H.x() += f.rate_rad_s * dr_H.y();
  dv_H.y() -= f.rate_rad_s * dr_H.x();
  Vector6d x = Vector6d::Zero();
  const int d = s.dimension;
  x.head(d) = dr_H.head(d);
  x.segment(d, d) = dv_H.head(d);
  return x;
}

Vector6d inertial_deviation(const HillFrame& f, const Eigen::Vector3d& dr_H, const Eigen::Vector3d& dv_H) {
  Eigen::Vector3d v = dv_H;  // δv_H + ω_H × δr_H
  v.x() -= f.rate_rad_s * dr_H.y();
  v.y() += f.rate_rad_s * dr_H.x();
  Vector6d y;
  y << f.R_HN.transpose() * dr_H, f.R_HN.transpose() * v;
  return y;
}

Vector6d advance(const Scenario& s, double t0, double t1, const Vector6d& y, const Eigen::Vector3d& u,
                 astro::Dopri5Stats* total) {
  astro::Dopri5Options opt = s.integrator;
  opt.initial_step = t1 - t0;  // one sample; error control shortens it when needed
  astro::Dopri5Stats stats;
  Vector6d out;
  if (s.truth == TruthModel::encke) {
    const astro::PerturbingAcceleration a_p = [&](double t, const astro::CartesianState& x_N) {
      if (s.forces) {  // header comment: a_forces − ΔGM r/r³ (3D only)
        const Eigen::Vector3d& r = x_N.r_N;
        const double r2 = r.squaredNorm();
        return Eigen::Vector3d(u + s.forces->acceleration_N(t, x_N) -
                               (s.central_gm_difference_m3_s2 / (r2 * std::sqrt(r2))) * r);
      }
      Eigen::Vector3d a = u + astro::srp_acceleration(s.srp, x_N.r_N);
      if (s.dimension == 2) a.z() = 0.0;
      return a;
    };
    astro::CartesianState dev;
    dev.r_N = y.head<3>();
    dev.v_N = y.tail<3>();
    const astro::EnckeResult r = astro::integrate_encke(s.mu, s.reference_t0, 0.0, dev, t0, t1, a_p, opt);
    stats = r.stats;
    out << r.deviation_N.r_N, r.deviation_N.v_N;
  } else {
    // Fixed-size 6x6 / 6x3 blocks padded with zeros: no allocation in the right-hand side.
    const bool varies = srp_varies(s);
    const Vector6d forcing = s.B6 * u + s.G6 * constant_disturbance(s);
    const int d = s.dimension;
    const astro::OdeRhs rhs = [&](double t, const Vector6d& yy) {
      Vector6d dy = s.A6 * yy + forcing;
      if (varies) {
        Eigen::Vector3d r = reference_at(s, t).r_N;
        r.head(d) += yy.head(d);
        dy += s.G6 * astro::srp_acceleration(s.srp, r);
      }
      return dy;
    };
    out = astro::integrate_dopri5(rhs, t0, y, t1, opt, &stats);
  }
  if (total != nullptr) {
    total->accepted += stats.accepted;
    total->rejected += stats.rejected;
    total->evaluations += stats.evaluations;
  }
  return out;
}

Vector6d advance_sample(const Scenario& s, long k, const Vector6d& y, const Eigen::Vector3d& u,
                        astro::Dopri5Stats* total) {
  if (s.exact_step) return y + (s.PhiMinusI6 * y + s.Gamma6 * u + s.disturbance_step6);
  const double T = s.sample_time_s;
  return advance(s, static_cast<double>(k) * T, static_cast<double>(k + 1) * T, y, u, total);
}

}  // namespace srpctl::hostsim
