#include "srpctl/analysis/state_space.hpp"

#include <cmath>
#include <string>

#include "srpctl/control/errors.hpp"

namespace srpctl::analysis {
namespace {

using control::InvalidInputError;
using Eigen::Index;
using Eigen::MatrixXd;

void require(bool ok, const std::string& what) {
  if (!ok) throw InvalidInputError("analysis: " + what);
}

void require_same_time_base(const StateSpace& a, const StateSpace& b) {
  require(a.sample_time_s == b.sample_time_s, "systems of different sample times cannot be connected");
}

}  // namespace

void validate(const StateSpace& s) {
  const Index n = s.A.rows();
  require(s.A.cols() == n, "A must be square");
  require(s.B.rows() == n, "B must have as many rows as A");
  require(s.C.cols() == n, "C must have as many columns as A");
  require(s.D.rows() == s.C.rows() && s.D.cols() == s.B.cols(), "D must be outputs x inputs");
  require(s.A.allFinite() && s.B.allFinite() && s.C.allFinite() && s.D.allFinite(), "the matrices must be finite");
  require(std::isfinite(s.sample_time_s) && s.sample_time_s >= 0.0, "the sample time must be >= 0");
}

StateSpace series(const StateSpace& first, const StateSpace& second) {
  require_same_time_base(first, second);
  require(second.inputs() == first.outputs(), "series: the second system takes the first one's outputs");
  const Index n1 = first.states(), n2 = second.states();
  StateSpace out;
  out.sample_time_s = first.sample_time_s;
  out.A = MatrixXd::Zero(n1 + n2, n1 + n2);
  out.A.topLeftCorner(n1, n1) = first.A;
  out.A.bottomLeftCorner(n2, n1) = second.B * first.C;
  out.A.bottomRightCorner(n2, n2) = second.A;
  out.B.resize(n1 + n2, first.inputs());
  out.B << first.B, second.B * first.D;
  out.C.resize(second.outputs(), n1 + n2);
  out.C << second.D * first.C, second.C;
  out.D = second.D * first.D;
  return out;
}

StateSpace negated(StateSpace s) {
  s.C = -s.C;
  s.D = -s.D;
  return s;
}

StateSpace state_feedback_loop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& K, double sample_time_s) {
  StateSpace loop{A, B, K, MatrixXd::Zero(K.rows(), B.cols()), sample_time_s};
  validate(loop);
  return loop;
}

StateSpace observer_controller(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& K,
                               const MatrixXd& L_observer) {
  StateSpace ctrl{A - B * K - L_observer * C, L_observer, -K, MatrixXd::Zero(K.rows(), C.rows()), 0.0};
  validate(ctrl);
  return ctrl;
}

StateSpace current_observer_controller(const MatrixXd& Phi, const MatrixXd& Gamma, const MatrixXd& Cz,
                                       const MatrixXd& L_observer, const MatrixXd& K, double sample_time_s) {
  require(sample_time_s > 0.0, "the current-form observer is discrete: the sample time must be > 0");
  require(Phi.rows() == Phi.cols() && Gamma.rows() == Phi.rows() && Cz.cols() == Phi.rows() &&
              L_observer.rows() == Phi.rows() && L_observer.cols() == Cz.rows() && K.cols() == Phi.rows() &&
              K.rows() == Gamma.cols(),
          "current observer: Phi, Gamma, C_z, L and K do not conform");
  // State xi_k = z_{k-1}: xi_{k+1} = F xi_k + L y_k, u_k = -K z_k = -K F xi_k - K L y_k.
  const Index n = Phi.rows();
  const MatrixXd F = (MatrixXd::Identity(n, n) - L_observer * Cz) * (Phi - Gamma * K);
  StateSpace ctrl{F, L_observer, -K * F, -K * L_observer, sample_time_s};
  validate(ctrl);
  return ctrl;
}

StateSpace observer_feedback_loop(const MatrixXd& A, const MatrixXd& B, const MatrixXd& C, const MatrixXd& K,
                                  const MatrixXd& L_observer) {
  const StateSpace plant{A, B, C, MatrixXd::Zero(C.rows(), B.cols()), 0.0};
  validate(plant);
  return negated(series(plant, observer_controller(A, B, C, K, L_observer)));
}

StateSpace current_observer_feedback_loop(const MatrixXd& Ad, const MatrixXd& Bd, const MatrixXd& C,
                                          const MatrixXd& Phi, const MatrixXd& Gamma, const MatrixXd& Cz,
                                          const MatrixXd& L_observer, const MatrixXd& K, double sample_time_s) {
  const StateSpace plant{Ad, Bd, C, MatrixXd::Zero(C.rows(), Bd.cols()), sample_time_s};
  validate(plant);
  return negated(series(plant, current_observer_controller(Phi, Gamma, Cz, L_observer, K, sample_time_s)));
}

StateSpace disturbance_closed_loop(const StateSpace& plant, const MatrixXd& G, const StateSpace& ctrl) {
  validate(plant);
  validate(ctrl);
  require_same_time_base(plant, ctrl);
  require(plant.D.isZero(0.0), "disturbance_closed_loop: the plant must be strictly proper (D = 0)");
  require(G.rows() == plant.states(), "G must have as many rows as A");
  require(ctrl.inputs() == plant.outputs() && ctrl.outputs() == plant.inputs(),
          "the controller must map the plant's outputs to its inputs");
  // x' = A x + B (Cc xi + Dc C x) + G d,  xi' = Ac xi + Bc C x,  y = C x.
  const Index n = plant.states(), nc = ctrl.states();
  StateSpace out;
  out.sample_time_s = plant.sample_time_s;
  out.A.resize(n + nc, n + nc);
  out.A << plant.A + plant.B * ctrl.D * plant.C, plant.B * ctrl.C, ctrl.B * plant.C, ctrl.A;
  out.B.resize(n + nc, G.cols());
  out.B << G, MatrixXd::Zero(nc, G.cols());
  out.C.resize(plant.outputs(), n + nc);
  out.C << plant.C, MatrixXd::Zero(plant.outputs(), nc);
  out.D = MatrixXd::Zero(plant.outputs(), G.cols());
  return out;
}

MatrixXd dc_gain(const StateSpace& s) {
  validate(s);
  const Index n = s.states();
  if (n == 0) return s.D;
  const MatrixXd M = s.discrete() ? MatrixXd(MatrixXd::Identity(n, n) - s.A) : MatrixXd(-s.A);
  const Eigen::PartialPivLU<MatrixXd> lu(M);
  require(lu.rcond() > 1e-14, "the system has a pole at s = 0 (z = 1): its steady-state gain is infinite");
  return s.C * lu.solve(s.B) + s.D;
}

std::vector<MatrixXd> step_response(const StateSpace& s, int steps) {
  validate(s);
  require(s.discrete(), "step_response takes a discrete system");
  require(steps >= 0, "the number of steps must be >= 0");
  std::vector<MatrixXd> out;
  out.reserve(static_cast<std::size_t>(steps));
  MatrixXd X = MatrixXd::Zero(s.states(), s.inputs());  // one state column per input's step
  const MatrixXd U = MatrixXd::Identity(s.inputs(), s.inputs());
  for (int k = 0; k < steps; ++k) {
    out.push_back(s.C * X + s.D * U);
    X = s.A * X + s.B * U;
  }
  return out;
}

}  // namespace srpctl::analysis
