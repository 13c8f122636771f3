#include "srpctl/control/hinf.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <limits>

#include "srpctl/control/errors.hpp"
#include "srpctl/control/format.hpp"
#include "srpctl/control/structure.hpp"

namespace srpctl::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

enum class Domain { continuous, discrete };

struct Problem {
  MatrixXd A, B, G, Q, R, Rinv;
};

// Shapes, finiteness, R > 0, G != 0. Symmetry of Q and R is checked by the Riccati solvers.
Problem validate(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& R) {
  const Index n = A.rows();
  if (A.cols() != n || n == 0) throw InvalidInputError("H-infinity: A must be square and non-empty");
  if (B.rows() != n || B.cols() == 0) throw InvalidInputError("H-infinity: B must be n x m with m >= 1");
  if (G.rows() != n || G.cols() == 0) throw InvalidInputError("H-infinity: G must be n x q with q >= 1");
  if (Q.rows() != n || Q.cols() != n) throw InvalidInputError("H-infinity: Q must be n x n");
  if (R.rows() != B.cols() || R.cols() != B.cols()) throw InvalidInputError("H-infinity: R must be m x m");
  if (!A.allFinite() || !B.allFinite() || !G.allFinite() || !Q.allFinite() || !R.allFinite())
    throw InvalidInputError("H-infinity: non-finite entries in A, B, G, Q or R");
  if (G.norm() == 0.0)
    throw InvalidInputError("H-infinity: G = 0, the disturbance reaches nothing (the problem is LQR)");
  const Eigen::LLT<MatrixXd> llt(0.5 * (R + R.transpose()));
  if (llt.info() != Eigen::Success) throw InvalidInputError("H-infinity: R is not positive definite");
  Problem p{A, B, G, Q, R, llt.solve(MatrixXd::Identity(R.rows(), R.cols()))};
  p.Rinv = 0.5 * (p.Rinv + p.Rinv.transpose());
  return p;
}

std::string at(double gamma) { return "H-infinity at gamma = " + format_sci(gamma) + ": "; }

void require_psd(const MatrixXd& X, double tol, double gamma) {
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(X, Eigen::EigenvaluesOnly);
  const double lo = es.eigenvalues().minCoeff();
  const double scale = es.eigenvalues().cwiseAbs().maxCoeff();
  if (lo < -tol * scale)
    throw InfeasibleError(at(gamma) + "the stabilizing solution X is not positive semidefinite (min eigenvalue " +
                          format_sci(lo) + ", max |eigenvalue| " + format_sci(scale) + ")");
}

void require_stable(const Eigen::VectorXcd& eig, Domain domain, double gamma) {
  for (Index i = 0; i < eig.size(); ++i) {
    const bool ok = domain == Domain::continuous ? eig(i).real() < 0.0 : std::abs(eig(i)) < 1.0;
    if (!ok)
      throw InfeasibleError(at(gamma) + "the state feedback K does not stabilize the plant (eigenvalue " +
                            format_complex(eig(i)) + ")");
  }
}

RiccatiOptions riccati_options(const HinfOptions& options) {
  RiccatiOptions opt = options.riccati;
  opt.require_psd = false;
  return opt;
}

// The part common to both games: the Riccati solve (its InfeasibleError prefixed with gamma), X >= 0,
// and the fields taken over from the solution; K = gain(X, Riccati K).
template <typename Solve, typename Gain>
HinfSolution game_at(double gamma, const HinfOptions& options, Solve&& solve, Gain&& gain) {
  RiccatiSolution s;
  try {
    s = solve();
  } catch (const InfeasibleError& e) {
    throw InfeasibleError(at(gamma) + e.what());
  }
  require_psd(s.X, options.riccati.psd_tolerance, gamma);
  HinfSolution h;
  h.gamma = gamma;
  h.X = s.X;
  h.K = gain(s);
  h.relative_residual = s.relative_residual;
  h.game_closed_loop_eigenvalues = s.closed_loop_eigenvalues;
  return h;
}

// gamma may be +infinity: then the equations are the LQR ones.
HinfSolution care_at(const Problem& p, double gamma, const HinfOptions& options) {
  const double inv_g2 = 1.0 / (gamma * gamma);
  const MatrixXd M = p.B * p.Rinv * p.B.transpose() - inv_g2 * (p.G * p.G.transpose());
  HinfSolution h = game_at(
      gamma, options, [&] { return solve_care_general(p.A, 0.5 * (M + M.transpose()), p.Q, riccati_options(options)); },
      [&](const RiccatiSolution& s) -> MatrixXd { return p.Rinv * p.B.transpose() * s.X; });
  h.closed_loop_eigenvalues = (p.A - p.B * h.K).eigenvalues();
  require_stable(h.closed_loop_eigenvalues, Domain::continuous, gamma);
  return h;
}

HinfSolution dare_at(const Problem& p, double gamma, const HinfOptions& options) {
  const Index n = p.A.rows();
  const Index m = p.B.cols();
  const Index q = p.G.cols();
  const bool lqr = std::isinf(gamma);
  MatrixXd Bt(n, lqr ? m : m + q);
  MatrixXd Rt = MatrixXd::Zero(Bt.cols(), Bt.cols());
  Bt.leftCols(m) = p.B;
  Rt.topLeftCorner(m, m) = p.R;
  if (!lqr) {
    Bt.rightCols(q) = p.G;
    Rt.bottomRightCorner(q, q) = -gamma * gamma * MatrixXd::Identity(q, q);
  }
  HinfSolution h = game_at(
      gamma, options, [&] { return solve_dare_general(p.A, Bt, p.Q, Rt, riccati_options(options)); },
      [&](const RiccatiSolution& s) -> MatrixXd { return s.K.topRows(m); });
  if (!lqr) {
    const MatrixXd W = gamma * gamma * MatrixXd::Identity(q, q) - p.G.transpose() * h.X * p.G;
    const Eigen::SelfAdjointEigenSolver<MatrixXd> es(0.5 * (W + W.transpose()), Eigen::EigenvaluesOnly);
    h.worst_case_margin = es.eigenvalues().minCoeff() / (gamma * gamma);
    // Zero to working precision is not positive: the w-block of the game would be singular.
    if (!(h.worst_case_margin > 1e3 * std::numeric_limits<double>::epsilon()))
      throw InfeasibleError(at(gamma) + "gamma^2 I - G_d^T X G_d is not positive definite (min eigenvalue " +
                            format_sci(h.worst_case_margin) + " gamma^2): the disturbance gains without bound");
  }
  h.closed_loop_eigenvalues = (p.A - p.B * h.K).eigenvalues();
  require_stable(h.closed_loop_eigenvalues, Domain::discrete, gamma);
  return h;
}

using Solver = std::function<HinfSolution(double)>;

bool feasible(const Solver& solve, double gamma, std::string* why) {
  try {
    solve(gamma);
    return true;
  } catch (const InfeasibleError& e) {
    if (why != nullptr) *why = e.what();
    return false;
  }
}

GammaSearch search(const Problem& p, Domain domain, const Solver& solve, const HinfOptions& options) {
  if (!(options.relative_tolerance > 0.0 && options.relative_tolerance <= 1e-4))
    throw InvalidInputError("H-infinity: relative_tolerance must be in (0, 1e-4]");
  require_stabilizable(p.A, p.B, domain == Domain::continuous ? TimeDomain::continuous : TimeDomain::discrete,
                       options.riccati.rank_tolerance);
  std::string why;
  if (!feasible(solve, std::numeric_limits<double>::infinity(), &why))
    throw InfeasibleError("no gamma is attainable: even gamma = infinity (LQR) fails: " + why);

  const double bb = (p.B * p.Rinv * p.B.transpose()).operatorNorm();
  const double gg = (p.G * p.G.transpose()).operatorNorm();
  const double gamma0 = bb > 0.0 ? std::sqrt(gg / bb) : 1.0;
  GammaSearch g;
  double hi = gamma0;
  double lo = gamma0;
  if (feasible(solve, gamma0, &why)) {
    ++g.bracket_steps;
    for (;;) {
      lo = 0.5 * hi;
      ++g.bracket_steps;
      if (!feasible(solve, lo, &why)) break;
      hi = lo;
      if (g.bracket_steps > options.max_halvings)
        throw InfeasibleError("H-infinity: gamma_min is indistinguishable from 0 (gamma = " + format_sci(hi) +
                              " is still feasible): the disturbance does not reach z");
    }
  } else {
    ++g.bracket_steps;
    for (;;) {
      hi = 2.0 * lo;
      ++g.bracket_steps;
      if (feasible(solve, hi, &why)) break;
      lo = hi;
      if (g.bracket_steps > options.max_doublings)
        throw InfeasibleError("no gamma is attainable up to " + format_sci(hi) + " (last reason: " + why + ")");
    }
  }
  while (hi / lo > 1.0 + options.relative_tolerance) {
    const double mid = std::sqrt(lo * hi);
    ++g.bisection_steps;
    if (feasible(solve, mid, nullptr)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  g.gamma_min = hi;
  g.gamma_infeasible = lo;
  return g;
}

void require_gamma(double gamma) {
  if (!(gamma > 0.0) || std::isnan(gamma)) throw InvalidInputError("H-infinity: gamma must be > 0");
}

}  // namespace

HinfSolution hinf_care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& R,
                       double gamma, const HinfOptions& options) {
  require_gamma(gamma);
  return care_at(validate(A, B, G, Q, R), gamma, options);
}

HinfSolution hinf_dare(const MatrixXd& Ad, const MatrixXd& Bd, const MatrixXd& Gd, const MatrixXd& Q, const MatrixXd& R,
                       double gamma, const HinfOptions& options) {
  require_gamma(gamma);
  return dare_at(validate(Ad, Bd, Gd, Q, R), gamma, options);
}

bool hinf_care_feasible(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, const MatrixXd& Q, const MatrixXd& R,
                        double gamma, const HinfOptions& options, std::string* why) {
  require_gamma(gamma);
  const Problem p = validate(A, B, G, Q, R);
  return feasible([&](double g) { return care_at(p, g, options); }, gamma, why);
}

bool hinf_dare_feasible(const MatrixXd& Ad, const MatrixXd& Bd, const MatrixXd& Gd, const MatrixXd& Q,
                        const MatrixXd& R, double gamma, const HinfOptions& options, std::string* why) {
  require_gamma(gamma);
  const Problem p = validate(Ad, Bd, Gd, Q, R);
  return feasible([&](double g) { return dare_at(p, g, options); }, gamma, why);
}

GammaSearch hinf_gamma_min_continuous(const MatrixXd& A, const MatrixXd& B, const MatrixXd& G, const MatrixXd& Q,
                                      const MatrixXd& R, const HinfOptions& options) {
  const Problem p = validate(A, B, G, Q, R);
  return search(
      p, Domain::continuous, [&](double g) { return care_at(p, g, options); }, options);
}

GammaSearch hinf_gamma_min_discrete(const MatrixXd& Ad, const MatrixXd& Bd, const MatrixXd& Gd, const MatrixXd& Q,
                                    const MatrixXd& R, const HinfOptions& options) {
  const Problem p = validate(Ad, Bd, Gd, Q, R);
  return search(
      p, Domain::discrete, [&](double g) { return dare_at(p, g, options); }, options);
}

}  // namespace srpctl::control
