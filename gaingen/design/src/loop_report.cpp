#include "srpctl/gaingen/loop_report.hpp"

#include <algorithm>
#include <cmath>

#include "srpctl/analysis/frequency_response.hpp"
#include "srpctl/analysis/margins.hpp"
#include "srpctl/analysis/state_space.hpp"
#include "srpctl/control/errors.hpp"

namespace srpctl::gaingen {
namespace {

using analysis::StateSpace;
using Eigen::Index;
using Eigen::MatrixXd;

constexpr int kMinStepSamples = 50;
constexpr int kMaxStepSamples = 2000;

std::vector<std::complex<double>> eigenvalues(const MatrixXd& M) {
  const Eigen::VectorXcd e = M.eigenvalues();
  return {e.data(), e.data() + e.size()};
}

// Ten times the slowest closed-loop time constant, in samples.
int step_samples(const std::vector<analysis::Mode>& modes, double sample_time_s) {
  double slowest = 0.0;
  for (const auto& m : modes) slowest = std::max(slowest, m.time_constant_s);
  const double samples = std::ceil(10.0 * slowest / sample_time_s);
  return static_cast<int>(std::clamp(samples, double{kMinStepSamples}, double{kMaxStepSamples}));
}

LoopReport analyse(const std::string& method, const analysis::FrequencyResponse& response) {
  const StateSpace& loop = response.system();
  LoopReport r;
  r.method = method;
  r.discrete = loop.discrete();
  r.sample_time_s = loop.sample_time_s;
  const auto cl = eigenvalues(analysis::closed_loop_matrix(loop));
  r.modes = loop.discrete() ? analysis::discrete_modes(cl, loop.sample_time_s) : analysis::continuous_modes(cl);
  // The loop's response on each grid once (margins.hpp LoopSamples).
  const analysis::FrequencyGrid grid = analysis::default_grid(loop);
  const analysis::LoopSamples samples = analysis::sample(response, grid);
  r.channels = analysis::channel_margins(response, samples);
  const std::vector<analysis::DiskMargin> disks = analysis::disk_margins(response, {0.0, 1.0}, samples);
  r.balanced = disks[0];
  r.return_difference = disks[1];
  const analysis::LoopSamples data =
      analysis::sample(response, {grid.w_min_rad_s, grid.w_max_rad_s, kDataPointsPerDecade});
  r.sigma = analysis::sensitivity_singular_values(data);
  r.w_rad_s = r.sigma.w_rad_s;
  for (int ch = 0; ch < static_cast<int>(loop.inputs()); ++ch) {
    std::vector<std::complex<double>> curve;
    curve.reserve(data.L.size());
    for (const Eigen::MatrixXcd& L : data.L) curve.push_back(analysis::channel_loop(L, ch));
    r.nyquist.push_back(std::move(curve));
  }
  return r;
}

// The disturbance step of a discrete loop: plant (A_d, B_d, C, G_d), controller from y to u.
void add_disturbance_step(LoopReport* r, const StateSpace& plant_y, const MatrixXd& Gd, const StateSpace& ctrl) {
  const StateSpace cl = analysis::disturbance_closed_loop(plant_y, Gd, ctrl);
  r->disturbance_step = analysis::step_response(cl, step_samples(r->modes, r->sample_time_s));
  try {
    r->dc_gain = analysis::dc_gain(cl);
  } catch (const control::InvalidInputError&) {
    r->dc_gain.reset();  // a pole at z = 1: the response grows without bound
  }
}

}  // namespace

std::vector<LoopReport> loop_reports(const Design& d, const std::optional<Design>& without_disturbance) {
  std::vector<LoopReport> out;
  const std::string& c = d.controller_design;
  const double T = d.sample_time_s;
  const MatrixXd& C = d.plant.C;
  const Index n = d.Ad.rows(), m = d.Bd.cols(), p = C.rows();

  // Continuous state feedback: LQR on (A, B), or the H-infinity gain.
  const bool flies_hinf = d.hinf && c == mission::to_string(mission::ControllerDesign::hinf);
  const MatrixXd& Kc = flies_hinf ? d.hinf->K : d.lqr_continuous.K;
  out.push_back(
      analyse(c + "-continuous", analysis::FrequencyResponse(analysis::state_feedback_loop(d.plant.A, d.plant.B, Kc))));

  // The discrete state feedback flown, full state measured: the controller is u = -K x.
  const StateSpace plant_x{d.Ad, d.Bd, MatrixXd::Identity(n, n), MatrixXd::Zero(n, m), T};
  const StateSpace state_feedback{MatrixXd::Zero(0, 0), MatrixXd::Zero(0, n), MatrixXd::Zero(m, 0), -d.K, T};
  LoopReport sf = analyse(c, analysis::FrequencyResponse(analysis::state_feedback_loop(d.Ad, d.Bd, d.K, T)));
  {
    const StateSpace cl = analysis::disturbance_closed_loop(plant_x, d.Gd, state_feedback);
    StateSpace position = cl;
    position.C = C;
    position.D = MatrixXd::Zero(p, d.Gd.cols());
    sf.disturbance_step = analysis::step_response(position, step_samples(sf.modes, T));
    try {
      sf.dc_gain = analysis::dc_gain(position);
    } catch (const control::InvalidInputError&) {
      sf.dc_gain.reset();
    }
  }
  out.push_back(std::move(sf));

  // The observer loops, as the firmware runs them (current form).
  const StateSpace plant_y{d.Ad, d.Bd, C, MatrixXd::Zero(p, m), T};
  const auto observer_loop = [&](const std::string& method, const Design& o) {
    const Index nz = o.observer.A.rows();
    MatrixXd Gamma = MatrixXd::Zero(nz, m);
    Gamma.topRows(n) = o.Bd;
    // The loop is current_observer_feedback_loop(...) = -(controller after plant), evaluated by parts.
    const StateSpace controller =
        analysis::current_observer_controller(o.observer.A, Gamma, o.observer.C, o.observer.L, o.K_augmented, T);
    LoopReport r = analyse(method, analysis::FrequencyResponse::of_series(plant_y, controller, true));
    add_disturbance_step(&r, plant_y, d.Gd, controller);
    out.push_back(std::move(r));
  };
  if (d.observer.disturbance) {
    if (without_disturbance) observer_loop("observer-" + c, *without_disturbance);
    observer_loop("observer-" + c + "-dob", d);
  } else {
    observer_loop("observer-" + c, d);
  }
  return out;
}

mission::Mission without_disturbance_states(const mission::Mission& mission) {
  mission::Mission m = mission;
  if (!m.observer.disturbance) return m;
  m.observer.disturbance = false;
  m.observer.disturbance_poles_derived = false;
  const auto n = static_cast<std::size_t>(m.dimensions.states);
  if (m.observer.poles.size() > n) m.observer.poles.resize(n);
  if (m.kalman) m.kalman->disturbance_noise.resize(0, 0);
  return m;
}

}  // namespace srpctl::gaingen
