#include "srpctl/control/riccati.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <string>

#include "srpctl/control/errors.hpp"
#include "srpctl/control/format.hpp"
#include "srpctl/control/lyapunov.hpp"
#include "srpctl/control/schur.hpp"

namespace srpctl::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using cd = std::complex<double>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Eigenvalues of the (Cayley-transformed) Hamiltonian with |Re| <= kAxisFactor eps ||H||_F are taken
// to be on the imaginary axis: the split into stable and unstable halves is then undetermined. Kept
// small because legitimate problems come close: CAREX 14 has closed-loop |Re| = 5e-13 with ||H|| ~ 8.
constexpr double kAxisFactor = 10.0;
// Input matrices must be symmetric to this relative accuracy (then they are symmetrized).
constexpr double kInputSymmetryTolerance = 1e-10;

enum class Kind { continuous, discrete };

double safe_ratio(double num, double den) {
  return den > 0.0 ? num / den : (num > 0.0 ? std::numeric_limits<double>::infinity() : 0.0);
}

void require_square(const MatrixXd& M, Index n, const std::string& what) {
  if (M.rows() != n || M.cols() != n)
    throw InvalidInputError(what + " must be " + std::to_string(n) + " x " + std::to_string(n));
  if (!M.allFinite()) throw InvalidInputError(what + " has non-finite entries");
}

MatrixXd symmetric_input(const MatrixXd& M, const std::string& what) {
  const double asym = (M - M.transpose()).norm();
  if (asym > kInputSymmetryTolerance * M.norm())
    throw InvalidInputError(what + " is not symmetric (||" + what + " - " + what + "^T||_F = " + format_sci(asym) +
                            ")");
  return 0.5 * (M + M.transpose());
}

// R^-1 via Cholesky, refusing an R that is not positive definite or is singular to working precision.
MatrixXd inverse_spd(const MatrixXd& R) {
  const Eigen::LLT<MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) throw InvalidInputError("R is not positive definite");
  const Eigen::SelfAdjointEigenSolver<MatrixXd> es(R, Eigen::EigenvaluesOnly);
  const double lo = es.eigenvalues().minCoeff();
  const double hi = es.eigenvalues().maxCoeff();
  if (!(lo > 1e3 * kEps * hi))
    throw InvalidInputError("R is singular to working precision (condition number " + format_sci(hi / lo) + ")");
  MatrixXd Rinv = llt.solve(MatrixXd::Identity(R.rows(), R.cols()));
  return 0.5 * (Rinv + Rinv.transpose());
}

// Symplectic diagonal balancing: D (powers of two) from Parlett-Reinsch balancing (LAPACK DGEBAL,
// scaling only) of |[[A, M], [Q, A^T]]| with zero diagonal, S^-1 |H| S; then D_i = 2^round((e_i -
// e_{n+i})/2) with S_ii = 2^e_i, the nearest similarity of the form diag(D, D^-1).
VectorXd symplectic_balancing(const MatrixXd& A, const MatrixXd& M, const MatrixXd& Q) {
  const Index n = A.rows();
  MatrixXd H(2 * n, 2 * n);
  H << A.cwiseAbs(), M.cwiseAbs(), Q.cwiseAbs(), A.transpose().cwiseAbs();
  H.diagonal().setZero();
  VectorXd e = VectorXd::Zero(2 * n);  // log2 of S_ii
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool converged = true;
    for (Index i = 0; i < 2 * n; ++i) {
      double c = H.col(i).norm();
      double r = H.row(i).norm();
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      int f = 0;
      while (c < r / 2.0) {
        c *= 2.0;
        r /= 2.0;
        ++f;
      }
      while (c / 2.0 >= r) {
        c /= 2.0;
        r *= 2.0;
        --f;
      }
      if (c + r < 0.95 * s && f != 0) {
        converged = false;
        e(i) += f;
        H.col(i) *= std::ldexp(1.0, f);
        H.row(i) *= std::ldexp(1.0, -f);
      }
    }
    if (converged) break;
  }
  VectorXd d(n);
  for (Index i = 0; i < n; ++i) d(i) = std::ldexp(1.0, static_cast<int>(std::lround((e(i) - e(n + i)) / 2.0)));
  return d;
}

struct SubspaceSolution {
  MatrixXd X;
  double asymmetry = 0.0;
};

// X = U21 U11^-1 from the invariant subspace of H (2n x 2n) for its eigenvalues with Re < 0.
SubspaceSolution stable_graph(const MatrixXd& H, Index n, Kind kind) {
  const OrderedSchur schur = ordered_schur(H, [](cd z) { return z.real() < 0.0; });
  const double axis_tol = kAxisFactor * kEps * H.norm();
  const double closest = schur.T.diagonal().real().cwiseAbs().minCoeff();
  if (closest <= axis_tol || schur.selected != n) {
    throw InfeasibleError(std::string(kind == Kind::continuous
                                          ? "Hamiltonian has eigenvalues on the imaginary axis"
                                          : "symplectic pencil has eigenvalues on the unit circle") +
                          " (closest |Re| = " + format_sci(closest) + " of the " +
                          (kind == Kind::continuous ? "Hamiltonian" : "Cayley-transformed pencil") + ", " +
                          std::to_string(schur.selected) + " stable eigenvalues for " + std::to_string(n) +
                          " states): no stabilizing solution");
  }
  const MatrixXcd U11 = schur.U.topLeftCorner(n, n);
  const MatrixXcd U21 = schur.U.bottomLeftCorner(n, n);
  const Eigen::PartialPivLU<MatrixXcd> lu(U11.transpose());
  const double rcond = lu.rcond();
  if (!(rcond > 1e3 * kEps))
    throw InfeasibleError("stable invariant subspace is not the graph of a solution: U11 singular (rcond " +
                          format_sci(rcond) + ")");
  const MatrixXd X = lu.solve(U21.transpose()).transpose().real();
  SubspaceSolution out;
  out.asymmetry = safe_ratio((X - X.transpose()).norm(), X.norm());
  out.X = 0.5 * (X + X.transpose());
  return out;
}

MatrixXd care_residual(const MatrixXd& A, const MatrixXd& M, const MatrixXd& Q, const MatrixXd& X) {
  const MatrixXd AtX = A.transpose() * X;
  return AtX + AtX.transpose() - X * M * X + Q;
}

struct DareTerms {
  MatrixXd residual, AtXA, quadratic;
};

// W^-1 rhs for W = R + B^T X B: LDL^T when R > 0 (then W > 0), partial-pivoting LU when R is indefinite
// (the H-infinity game, W = [[R + B^T X B, B^T X G], [G^T X B, G^T X G - gamma^2 I]]), where Eigen's
// LDLT, having only 1 x 1 pivots, is not backward stable.
MatrixXd solve_w(const MatrixXd& W, const MatrixXd& rhs, bool definite) {
  if (definite) return W.ldlt().solve(rhs);
  return W.partialPivLu().solve(rhs);
}

DareTerms dare_terms(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& X,
                     bool definite = true) {
  const MatrixXd BtXA = B.transpose() * X * A;
  const MatrixXd W = R + B.transpose() * X * B;
  DareTerms t;
  t.AtXA = A.transpose() * X * A;
  t.quadratic = BtXA.transpose() * solve_w(W, BtXA, definite);
  t.residual = t.AtXA - X - t.quadratic + Q;
  return t;
}

double dare_relative(const DareTerms& t, const MatrixXd& Q, const MatrixXd& X) {
  return safe_ratio(t.residual.norm(), Q.norm() + X.norm() + t.AtXA.norm() + t.quadratic.norm());
}

MatrixXd sym(const MatrixXd& M) { return 0.5 * (M + M.transpose()); }

// The checks common to both equations; `closed_loop` is the matrix whose spectrum must be stable.
void check_solution(RiccatiSolution& sol, const MatrixXd& closed_loop, Kind kind, const RiccatiOptions& opt) {
  const std::string eq = kind == Kind::continuous ? "CARE" : "DARE";
  if (!sol.X.allFinite()) throw InfeasibleError(eq + ": solution has non-finite entries");
  if (sol.relative_residual > opt.residual_tolerance)
    throw InfeasibleError(eq + ": relative residual " + format_sci(sol.relative_residual) + " above tolerance " +
                          format_sci(opt.residual_tolerance));
  // Only an unrefined subspace solution is returned as computed (then symmetrized); a Newton iterate is
  // certified by its residual and the stability of its closed loop (Kleinman: the iteration from a
  // stabilizing guess converges to the stabilizing solution).
  if (sol.newton_steps == 0 && sol.subspace_asymmetry > opt.symmetry_tolerance)
    throw InfeasibleError(eq + ": invariant-subspace solution not symmetric (relative asymmetry " +
                          format_sci(sol.subspace_asymmetry) + " above " + format_sci(opt.symmetry_tolerance) + ")");
  if (opt.require_psd && sol.X.size() > 0) {
    const Eigen::SelfAdjointEigenSolver<MatrixXd> es(sol.X, Eigen::EigenvaluesOnly);
    const double lo = es.eigenvalues().minCoeff();
    const double scale = es.eigenvalues().cwiseAbs().maxCoeff();
    if (lo < -opt.psd_tolerance * scale)
      throw InfeasibleError(eq + ": solution not positive semidefinite (min eigenvalue " + format_sci(lo) +
                            ", max |eigenvalue| " + format_sci(scale) + ")");
  }
  const Eigen::EigenSolver<MatrixXd> es(closed_loop, false);
  sol.closed_loop_eigenvalues = es.eigenvalues();
  for (Index i = 0; i < sol.closed_loop_eigenvalues.size(); ++i) {
    const cd z = sol.closed_loop_eigenvalues(i);
    const bool stable = kind == Kind::continuous ? z.real() < 0.0 : std::abs(z) < 1.0;
    if (!stable) throw InfeasibleError(eq + ": closed loop not stable (eigenvalue " + format_complex(z) + ")");
  }
}

// Solves the cross-term-free DARE (A, B, Q, R); Rinv = R^-1; `definite`: R > 0 (else only invertible).
RiccatiSolution dare_core(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                          const MatrixXd& Rinv, const RiccatiOptions& opt, bool definite = true) {
  const Index n = A.rows();
  const MatrixXd G = sym(B * Rinv * B.transpose());
  const VectorXd d = opt.balance ? symplectic_balancing(A, G, Q) : VectorXd::Ones(n);
  const VectorXd dinv = d.cwiseInverse();
  const MatrixXd As = dinv.asDiagonal() * A * d.asDiagonal();
  const MatrixXd Gs = dinv.asDiagonal() * G * dinv.asDiagonal();
  const MatrixXd Qs = d.asDiagonal() * Q * d.asDiagonal();
  const MatrixXd I = MatrixXd::Identity(n, n);
  MatrixXd NplusL(2 * n, 2 * n), NminusL(2 * n, 2 * n);
  NplusL << As + I, Gs, -Qs, I + As.transpose();
  NminusL << As - I, -Gs, -Qs, I - As.transpose();
  const Eigen::PartialPivLU<MatrixXd> lu(NplusL);
  if (!(lu.rcond() > 1e3 * kEps))
    throw InfeasibleError("DARE: symplectic pencil has an eigenvalue at -1, on the unit circle (rcond of N + L " +
                          format_sci(lu.rcond()) + "): no stabilizing solution");
  const SubspaceSolution sub = stable_graph(lu.solve(NminusL), n, Kind::discrete);

  RiccatiSolution sol;
  sol.subspace_asymmetry = sub.asymmetry;
  sol.X = dinv.asDiagonal() * sub.X * dinv.asDiagonal();
  DareTerms t = dare_terms(A, B, Q, R, sol.X, definite);
  sol.relative_residual = dare_relative(t, Q, sol.X);
  // Hewer's Newton step in correction form.
  for (int k = 0; k < opt.max_newton_steps; ++k) {
    const MatrixXd W = R + B.transpose() * sol.X * B;
    const MatrixXd Kf = solve_w(W, B.transpose() * sol.X * A, definite);
    const MatrixXd Ac = A - B * Kf;
    MatrixXd Xn;
    try {
      Xn = sym(sol.X + solve_discrete_lyapunov(Ac, sym(t.residual)));
    } catch (const InfeasibleError&) {
      break;  // the current iterate's closed loop is not usable for a Newton step; keep it
    }
    const DareTerms tn = dare_terms(A, B, Q, R, Xn, definite);
    const double rn = dare_relative(tn, Q, Xn);
    if (!(rn < sol.relative_residual)) break;
    const bool small_gain = rn > 0.5 * sol.relative_residual;
    sol.X = Xn;
    t = tn;
    sol.relative_residual = rn;
    ++sol.newton_steps;
    if (small_gain) break;
  }
  return sol;
}

// With R > 0 and Q - S R^-1 S^T >= 0 the stabilizing solution is X >= 0, so an indefinite computed X
// is a numerical failure; with an indefinite Q (CAREX 4, DAREX 4) X may legitimately be indefinite.
RiccatiOptions psd_check_options(const MatrixXd& Qt, const RiccatiOptions& options) {
  RiccatiOptions opt = options;
  if (Qt.size() > 0) {
    const Eigen::SelfAdjointEigenSolver<MatrixXd> es(Qt, Eigen::EigenvaluesOnly);
    const double scale = std::max(es.eigenvalues().cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
    if (es.eigenvalues().minCoeff() < -opt.psd_tolerance * scale) opt.require_psd = false;
  }
  return opt;
}

// The validated weights of an LQR problem with the cross term removed: A - B R^-1 S^T, Q - S R^-1 S^T.
struct LqrProblem {
  MatrixXd A, Q, R, Rinv;
};

LqrProblem prepare_lqr(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& S,
                       TimeDomain domain, const RiccatiOptions& options) {
  const Index n = A.rows();
  require_square(A, n, "A");
  if (B.rows() != n || B.cols() == 0 || !B.allFinite()) throw InvalidInputError("B must be n x m with m >= 1, finite");
  const Index m = B.cols();
  require_square(Q, n, "Q");
  require_square(R, m, "R");
  if (S.rows() != n || S.cols() != m || !S.allFinite()) throw InvalidInputError("S must be n x m, finite");
  LqrProblem p;
  p.R = symmetric_input(R, "R");
  p.Rinv = inverse_spd(p.R);
  require_stabilizable(A, B, domain, options.rank_tolerance);
  p.A = A - B * p.Rinv * S.transpose();
  p.Q = sym(symmetric_input(Q, "Q") - S * p.Rinv * S.transpose());
  return p;
}

}  // namespace

double care_relative_residual(const MatrixXd& A, const MatrixXd& M, const MatrixXd& Q, const MatrixXd& X) {
  const MatrixXd res = care_residual(A, M, Q, X);
  return safe_ratio(res.norm(), Q.norm() + 2.0 * (A.transpose() * X).norm() + (X * M * X).norm());
}

double dare_relative_residual(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                              const MatrixXd& X) {
  return dare_relative(dare_terms(A, B, Q, R, X), Q, X);
}

RiccatiSolution solve_care_general(const MatrixXd& A, const MatrixXd& M_in, const MatrixXd& Q_in,
                                   const RiccatiOptions& opt) {
  const Index n = A.rows();
  require_square(A, n, "A");
  require_square(M_in, n, "M");
  require_square(Q_in, n, "Q");
  const MatrixXd M = symmetric_input(M_in, "M");
  const MatrixXd Q = symmetric_input(Q_in, "Q");

  const VectorXd d = opt.balance ? symplectic_balancing(A, M, Q) : VectorXd::Ones(n);
  const VectorXd dinv = d.cwiseInverse();
  MatrixXd H(2 * n, 2 * n);
  const MatrixXd As = dinv.asDiagonal() * A * d.asDiagonal();
  H << As, -(dinv.asDiagonal() * M * dinv.asDiagonal()), -(d.asDiagonal() * Q * d.asDiagonal()), -As.transpose();
  const SubspaceSolution sub = stable_graph(H, n, Kind::continuous);

  RiccatiSolution sol;
  sol.subspace_asymmetry = sub.asymmetry;
  sol.X = dinv.asDiagonal() * sub.X * dinv.asDiagonal();
  sol.relative_residual = care_relative_residual(A, M, Q, sol.X);
  // Kleinman's Newton step in correction form.
  for (int k = 0; k < opt.max_newton_steps; ++k) {
    MatrixXd Xn;
    try {
      Xn = sym(sol.X + solve_continuous_lyapunov(A - M * sol.X, sym(care_residual(A, M, Q, sol.X))));
    } catch (const InfeasibleError&) {
      break;
    }
    const double rn = care_relative_residual(A, M, Q, Xn);
    if (!(rn < sol.relative_residual)) break;
    const bool small_gain = rn > 0.5 * sol.relative_residual;
    sol.X = Xn;
    sol.relative_residual = rn;
    ++sol.newton_steps;
    if (small_gain) break;
  }
  sol.K = MatrixXd(0, n);
  check_solution(sol, A - M * sol.X, Kind::continuous, opt);
  return sol;
}

RiccatiSolution solve_dare_general(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q_in, const MatrixXd& R_in,
                                   const RiccatiOptions& opt) {
  const Index n = A.rows();
  require_square(A, n, "A");
  if (B.rows() != n || B.cols() == 0 || !B.allFinite()) throw InvalidInputError("B must be n x m with m >= 1, finite");
  require_square(Q_in, n, "Q");
  require_square(R_in, B.cols(), "R");
  const MatrixXd Q = symmetric_input(Q_in, "Q");
  const MatrixXd R = symmetric_input(R_in, "R");
  const Eigen::PartialPivLU<MatrixXd> r_lu(R);
  if (!(r_lu.rcond() > 1e3 * kEps))
    throw InvalidInputError("R is singular to working precision (rcond " + format_sci(r_lu.rcond()) + ")");
  const MatrixXd Rinv = sym(r_lu.inverse());
  RiccatiSolution sol = dare_core(A, B, Q, R, Rinv, opt, false);
  const Eigen::PartialPivLU<MatrixXd> W(R + B.transpose() * sol.X * B);
  if (!(W.rcond() > 1e3 * kEps))
    throw InfeasibleError("DARE: R + B^T X B is singular (rcond " + format_sci(W.rcond()) + ")");
  sol.K = W.solve(B.transpose() * sol.X * A);
  check_solution(sol, A - B * sol.K, Kind::discrete, opt);
  return sol;
}

RiccatiSolution care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const RiccatiOptions& options) {
  return care(A, B, Q, R, MatrixXd::Zero(A.rows(), B.cols()), options);
}

RiccatiSolution care(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& S,
                     const RiccatiOptions& options) {
  const LqrProblem p = prepare_lqr(A, B, Q, R, S, TimeDomain::continuous, options);
  RiccatiSolution sol = solve_care_general(p.A, sym(B * p.Rinv * B.transpose()), p.Q, psd_check_options(p.Q, options));
  sol.K = p.Rinv * (B.transpose() * sol.X + S.transpose());
  return sol;
}

RiccatiSolution dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R,
                     const RiccatiOptions& options) {
  return dare(A, B, Q, R, MatrixXd::Zero(A.rows(), B.cols()), options);
}

RiccatiSolution dare(const MatrixXd& A, const MatrixXd& B, const MatrixXd& Q, const MatrixXd& R, const MatrixXd& S,
                     const RiccatiOptions& options) {
  const LqrProblem p = prepare_lqr(A, B, Q, R, S, TimeDomain::discrete, options);
  RiccatiSolution sol = dare_core(p.A, B, p.Q, p.R, p.Rinv, options);
  // K of the original equation: (R + B^T X B)^-1 (B^T X A + S^T).
  const Eigen::LLT<MatrixXd> W(p.R + B.transpose() * sol.X * B);
  if (W.info() != Eigen::Success) throw InfeasibleError("DARE: R + B^T X B is not positive definite");
  sol.K = W.solve(B.transpose() * sol.X * A + S.transpose());
  check_solution(sol, A - B * sol.K, Kind::discrete, psd_check_options(p.Q, options));
  return sol;
}

}  // namespace srpctl::control
