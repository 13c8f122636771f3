// The design pipeline of design.hpp. Each step is a library call whose result checks itself
// (residuals, ranks, placed poles); this file chains them and states the model each works on.
#include "srpctl/gaingen/design.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "srpctl/control/discretize.hpp"
#include "srpctl/control/errors.hpp"
#include "srpctl/control/hinf.hpp"
#include "srpctl/control/riccati.hpp"
#include "srpctl/control/structure.hpp"
#include "srpctl/placement/place.hpp"

namespace srpctl::gaingen {

namespace {

ComplexList to_list(const Eigen::VectorXcd& v) { return ComplexList(v.data(), v.data() + v.size()); }

ComplexList eigenvalues_of(const Eigen::MatrixXd& m) { return to_list(m.eigenvalues()); }

// Continuous poles s -> discrete z = exp(s T).
ComplexList to_discrete(const ComplexList& poles, double sample_time_s) {
  ComplexList z;
  z.reserve(poles.size());
  for (const auto& s : poles) z.push_back(std::exp(s * sample_time_s));
  return z;
}

std::string describe(const ComplexList& poles) {
  std::ostringstream out;
  for (std::size_t i = 0; i < poles.size(); ++i) {
    if (i != 0) out << ", ";
    out << poles[i].real();
    if (poles[i].imag() != 0.0) out << (poles[i].imag() > 0 ? "+" : "") << poles[i].imag() << "i";
  }
  return out.str();
}

Eigen::MatrixXd pseudo_inverse(const Eigen::MatrixXd& m) { return m.completeOrthogonalDecomposition().pseudoInverse(); }

LqrReport report(const control::RiccatiSolution& s) {
  LqrReport r;
  r.K = s.K;
  r.P = s.X;
  r.eigenvalues = to_list(s.closed_loop_eigenvalues);
  r.residual = s.relative_residual;
  return r;
}

// Current-form observer gain for (Phi, C): L with eig((I - L C) Phi) = z_poles, by pole placement on the
// dual pair (Phi', (C Phi)'), since (I - L C) Phi = Phi - L (C Phi).
ObserverReport place_observer(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& c, const ComplexList& z_poles) {
  const placement::PlaceResult p = placement::place(phi.transpose(), (c * phi).transpose(), z_poles);
  ObserverReport r;
  r.A = phi;
  r.C = c;
  r.L = p.K.transpose();
  r.eigenvector_condition = p.condition_number;
  return r;
}

// Steady-state Kalman filter, current form (Franklin, Powell & Workman, Digital Control, sec. 8.2):
// with P the a-priori covariance solving the filter DARE on the dual pair (Phi', C'),
// P = Phi P Phi' - Phi P C' (C P C' + Rn)^-1 C P Phi' + W, the gain is L = P C' (C P C' + Rn)^-1.
ObserverReport kalman_observer(const Eigen::MatrixXd& phi, const Eigen::MatrixXd& c, const Eigen::MatrixXd& w,
                               const Eigen::MatrixXd& rn) {
  const control::RiccatiSolution s = control::dare(phi.transpose(), c.transpose(), w, rn);
  ObserverReport r;
  r.A = phi;
  r.C = c;
  const Eigen::MatrixXd innovation_covariance = c * s.X * c.transpose() + rn;
  r.L = s.X * c.transpose() * innovation_covariance.inverse();
  return r;
}

// design.hpp's HinfReport: gamma_min and the design at backoff * gamma_min in continuous time; the
// discrete game at that gamma if it is attainable there, else at backoff * the discrete gamma_min.
HinfReport hinf_design(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& G,
                       const Eigen::MatrixXd& Ad, const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& Gd,
                       const mission::ControllerSection& c) {
  HinfReport r;
  const control::GammaSearch gc = control::hinf_gamma_min_continuous(A, B, G, c.Q, c.R);
  r.gamma_min = gc.gamma_min;
  r.gamma = c.gamma_backoff * gc.gamma_min;
  r.bracket_steps = gc.bracket_steps;
  r.bisection_steps = gc.bisection_steps;
  const control::HinfSolution sc = control::hinf_care(A, B, G, c.Q, c.R, r.gamma);
  r.K = sc.K;
  r.X = sc.X;
  r.eigenvalues = to_list(sc.closed_loop_eigenvalues);
  r.residual = sc.relative_residual;

  const control::GammaSearch gd = control::hinf_gamma_min_discrete(Ad, Bd, Gd, c.Q, c.R);
  r.gamma_min_discrete = gd.gamma_min;
  r.bracket_steps_discrete = gd.bracket_steps;
  r.bisection_steps_discrete = gd.bisection_steps;
  std::string why;
  if (control::hinf_dare_feasible(Ad, Bd, Gd, c.Q, c.R, r.gamma, {}, &why)) {
    r.gamma_discrete = r.gamma;
    r.gamma_discrete_source = "continuous";
  } else {
    r.gamma_discrete = c.gamma_backoff * gd.gamma_min;
    r.gamma_discrete_source = "discrete-gamma-min";
    r.gamma_discrete_note = "the continuous design gamma is not attainable in discrete time (" + why +
                            "); the discrete game uses controller.gamma_backoff * the discrete gamma_min";
  }
  const control::HinfSolution sd = control::hinf_dare(Ad, Bd, Gd, c.Q, c.R, r.gamma_discrete);
  r.K_discrete = sd.K;
  r.X_discrete = sd.X;
  r.eigenvalues_discrete = to_list(sd.closed_loop_eigenvalues);
  r.residual_discrete = sd.relative_residual;
  r.worst_case_margin_discrete = sd.worst_case_margin;
  return r;
}

}  // namespace

double spectral_radius(const ComplexList& eigenvalues) {
  double rho = 0.0;
  for (const auto& z : eigenvalues) rho = std::max(rho, std::abs(z));
  return rho;
}

namespace {

// The observer's model: the discrete plant, with constant disturbance states when the mission asks for
// them (gains.hpp): phi = [A_d G_d; 0 I], cz = [C 0]. Checks that the augmented pair is observable.
struct ObserverModel {
  Eigen::MatrixXd phi, cz;
};

ObserverModel observer_model(const mission::Mission& m, Design& d) {
  const Eigen::MatrixXd& C = d.plant.C;
  const Eigen::Index n = d.plant.A.rows();
  const Eigen::Index p = C.rows();
  const Eigen::Index q = d.plant.G.cols();
  const bool with_disturbance = m.observer.disturbance;
  const Eigen::Index nz = with_disturbance ? n + q : n;
  ObserverModel om{Eigen::MatrixXd::Identity(nz, nz), Eigen::MatrixXd::Zero(p, nz)};
  Eigen::MatrixXd& phi = om.phi;
  Eigen::MatrixXd& cz = om.cz;
  phi.topLeftCorner(n, n) = d.Ad;
  cz.leftCols(n) = C;
  if (with_disturbance) phi.topRightCorner(n, q) = d.Gd;
  d.rank.augmented_states = nz;
  if (with_disturbance) {
    const control::ModeAnalysis aug = control::observability(phi, cz);
    d.rank.augmented_observability = aug.rank;
    d.rank.augmented_unobservable_modes = aug.deficient_modes;
    if (!aug.full_rank()) {
      throw InfeasibleDesign(
          "observer.disturbance",
          "the disturbance-augmented pair (Phi, [C 0]) is not observable (rank " + std::to_string(aug.rank) + " of " +
              std::to_string(nz) + "; modes " + describe(aug.deficient_modes) +
              "): constant disturbances through G cannot all be told apart from the state with these measurements");
    }
  } else {
    d.rank.augmented_observability = d.rank.observability;
    d.rank.augmented_unobservable_modes.clear();
  }
  return om;
}

// The observer for that model, the augmented gain, the start map and the whole loop's spectrum.
void design_observer(const mission::Mission& m, const ObserverModel& om, Design& d) {
  const Eigen::MatrixXd& B = d.plant.B;
  const Eigen::MatrixXd& C = d.plant.C;
  const Eigen::Index n = d.plant.A.rows();
  const Eigen::Index p = C.rows();
  const Eigen::Index q = d.plant.G.cols();
  const bool with_disturbance = m.observer.disturbance;
  const Eigen::Index nz = om.phi.rows();
  const Eigen::MatrixXd& phi = om.phi;
  const Eigen::MatrixXd& cz = om.cz;
  const std::string observer_key = m.observer.design == mission::ObserverDesign::place ? "observer.poles" : "kalman";
  if (m.observer.design == mission::ObserverDesign::place) {
    ComplexList poles = m.observer.poles;
    d.observer = attributed(observer_key, [&] { return place_observer(phi, cz, to_discrete(poles, d.sample_time_s)); });
  } else {
    const mission::KalmanSection& k = *m.kalman;
    Eigen::MatrixXd w = Eigen::MatrixXd::Zero(nz, nz);
    w.topLeftCorner(n, n) = d.Gd * k.process_noise * d.Gd.transpose();
    if (with_disturbance) w.bottomRightCorner(q, q) = k.disturbance_noise;
    d.observer = attributed(observer_key, [&] { return kalman_observer(phi, cz, w, k.measurement_noise); });
  }
  d.observer.disturbance = with_disturbance;
  d.observer.eigenvalues = eigenvalues_of((Eigen::MatrixXd::Identity(nz, nz) - d.observer.L * cz) * phi);
  if (spectral_radius(d.observer.eigenvalues) >= 1.0) {
    throw InfeasibleDesign(observer_key, "the observer error dynamics are not stable (spectral radius " +
                                             std::to_string(spectral_radius(d.observer.eigenvalues)) + ")");
  }

  // Disturbance cancellation and the augmented gain.
  d.K_disturbance = Eigen::MatrixXd::Zero(B.cols(), with_disturbance ? q : 0);
  d.unmatched_disturbance = 0.0;
  if (with_disturbance) {
    d.K_disturbance = pseudo_inverse(d.Bd) * d.Gd;
    const double g_norm = d.Gd.norm();
    d.unmatched_disturbance = g_norm > 0.0 ? (d.Gd - d.Bd * d.K_disturbance).norm() / g_norm : 0.0;
  }
  d.K_augmented = Eigen::MatrixXd::Zero(B.cols(), nz);
  d.K_augmented.leftCols(n) = d.K;
  if (with_disturbance) d.K_augmented.rightCols(q) = d.K_disturbance;

  d.init = Eigen::MatrixXd::Zero(nz, p);
  d.init.topRows(n) = pseudo_inverse(C);

  // The whole loop [x; e] (e = z - [x; d], d constant): separation gives the union of the regulator
  // and observer spectra, plus q unit eigenvalues of the constant disturbance itself, which the loop
  // cancels but cannot change; they are not part of the closed-loop stability and are left out.
  d.loop_eigenvalues = d.controller_eigenvalues;
  d.loop_eigenvalues.insert(d.loop_eigenvalues.end(), d.observer.eigenvalues.begin(), d.observer.eigenvalues.end());
  d.loop_spectral_radius = spectral_radius(d.loop_eigenvalues);
  if (d.loop_spectral_radius >= 1.0) {
    throw InfeasibleDesign("controller.design", "the closed loop is not stable (spectral radius " +
                                                    std::to_string(d.loop_spectral_radius) + ")");
  }
}

}  // namespace

Design design(const mission::Mission& m) {
  Design d;
  d.plant = mission::build_plant(m);
  const Eigen::MatrixXd& A = d.plant.A;
  const Eigen::MatrixXd& B = d.plant.B;
  const Eigen::MatrixXd& C = d.plant.C;
  const Eigen::MatrixXd& G = d.plant.G;
  const Eigen::Index n = A.rows();
  d.sample_time_s = m.controller.sample_time_s;

  const control::DiscreteModel zoh = control::c2d_zoh(A, B, G, d.sample_time_s);
  d.Ad = zoh.A;
  d.Bd = zoh.B;
  d.Gd = zoh.G;

  // Structure: ranks and the modes that fail, on the continuous plant; the discrete pair inherits them
  // (no pathological sampling at these rates is checked by the discrete designs' own tests).
  const control::ModeAnalysis ctrb = control::controllability(A, B);
  const control::ModeAnalysis obsv = control::observability(A, C);
  d.rank.states = n;
  d.rank.controllability = ctrb.rank;
  d.rank.observability = obsv.rank;
  d.rank.uncontrollable_modes = ctrb.deficient_modes;
  d.rank.unobservable_modes = obsv.deficient_modes;
  const bool explicit_plant = m.plant.model == mission::PlantModel::explicit_matrices;
  attributed(explicit_plant ? "plant.B" : "plant.model",
             [&] { control::require_stabilizable(A, B, control::TimeDomain::continuous); });
  if (!control::is_detectable(A, C, control::TimeDomain::continuous)) {
    throw InfeasibleDesign(explicit_plant ? "plant.C" : "plant.model",
                           "(A, C) is not detectable: unobservable modes " + describe(obsv.deficient_modes) +
                               " are not stable; no observer can estimate them");
  }

  const ObserverModel om = observer_model(m, d);

  // LQR, continuous and discrete, always reported (design.json lqr.*).
  d.lqr_continuous =
      attributed("controller.Q", [&] { return report(control::lqr(A, B, m.controller.Q, m.controller.R)); });
  d.lqr_discrete =
      attributed("controller.Q", [&] { return report(control::dlqr(d.Ad, d.Bd, m.controller.Q, m.controller.R)); });

  d.controller_design = std::string(mission::to_string(m.controller.design));
  switch (m.controller.design) {
    case mission::ControllerDesign::lqr:
      d.K = d.lqr_discrete.K;
      break;
    case mission::ControllerDesign::place: {
      const placement::PlaceResult pr = attributed("controller.poles", [&] {
        return placement::place(d.Ad, d.Bd, to_discrete(m.controller.poles, d.sample_time_s));
      });
      d.K = pr.K;
      d.controller_eigenvector_condition = pr.condition_number;
      break;
    }
    case mission::ControllerDesign::hinf:
      d.hinf =
          attributed("controller.gamma_backoff", [&] { return hinf_design(A, B, G, d.Ad, d.Bd, d.Gd, m.controller); });
      d.K = d.hinf->K_discrete;
      break;
  }
  d.controller_eigenvalues = eigenvalues_of(d.Ad - d.Bd * d.K);

  design_observer(m, om, d);
  return d;
}

Design redesign_observer(const Design& controller, const mission::Mission& m) {
  Design d = controller;
  const ObserverModel om = observer_model(m, d);
  design_observer(m, om, d);
  return d;
}

}  // namespace srpctl::gaingen
