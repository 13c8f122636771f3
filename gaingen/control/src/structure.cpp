#include "srpctl/control/structure.hpp"

#include <algorithm>
#include <limits>

#include "srpctl/control/errors.hpp"
#include "srpctl/control/format.hpp"

namespace srpctl::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

void check_pair(const MatrixXd& A, const MatrixXd& B, const char* what) {
  if (A.rows() != A.cols()) throw InvalidInputError(std::string(what) + ": A is not square");
  if (B.rows() != A.rows())
    throw InvalidInputError(std::string(what) + ": input/output matrix does not match the size of A");
  if (!A.allFinite() || !B.allFinite())
    throw InvalidInputError(std::string(what) + ": matrices have non-finite entries");
}

}  // namespace

ControllabilityStaircase controllability_staircase(const MatrixXd& A, const MatrixXd& B, double absolute_tolerance) {
  const Index n = A.rows();
  ControllabilityStaircase result;
  result.T = MatrixXd::Identity(n, n);
  MatrixXd At = A;        // T' A T, built up block by block
  MatrixXd coupling = B;  // the block that reaches the states not yet controllable
  Index offset = 0;       // dimension of the controllable part found so far
  while (offset < n && coupling.cols() > 0) {
    Eigen::JacobiSVD<MatrixXd> svd(coupling, Eigen::ComputeFullU);
    const auto& sigma = svd.singularValues();
    Index r = 0;
    while (r < sigma.size() && sigma(r) > absolute_tolerance) ++r;
    if (r == 0) break;
    // Rotate the remaining coordinates so that the new controllable directions come first.
    const MatrixXd& U = svd.matrixU();
    const Index rest = n - offset;
    At.bottomRows(rest) = U.transpose() * At.bottomRows(rest);
    At.rightCols(rest) = At.rightCols(rest) * U;
    result.T.rightCols(rest) = result.T.rightCols(rest) * U;
    const Index previous = offset;
    offset += r;
    coupling = At.block(offset, previous, n - offset, r);
  }
  result.controllable_dimension = static_cast<int>(offset);
  if (offset < n) {
    const Eigen::EigenSolver<MatrixXd> es(At.bottomRightCorner(n - offset, n - offset), false);
    for (Index i = 0; i < es.eigenvalues().size(); ++i) result.uncontrollable_modes.push_back(es.eigenvalues()(i));
  }
  return result;
}

ModeAnalysis controllability(const MatrixXd& A, const MatrixXd& B, double relative_tolerance) {
  check_pair(A, B, "controllability");
  const double scale = std::max({A.norm(), B.norm(), std::numeric_limits<double>::min()});
  const ControllabilityStaircase staircase = controllability_staircase(A, B, relative_tolerance * scale);
  ModeAnalysis out;
  out.rank = staircase.controllable_dimension;
  out.states = A.rows();
  out.deficient_modes = staircase.uncontrollable_modes;
  std::sort(out.deficient_modes.begin(), out.deficient_modes.end(),
            [](auto a, auto b) { return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag(); });
  return out;
}

ModeAnalysis observability(const MatrixXd& A, const MatrixXd& C, double relative_tolerance) {
  if (C.cols() != A.rows()) throw InvalidInputError("observability: C does not match the size of A");
  return controllability(A.transpose(), C.transpose(), relative_tolerance);
}

std::vector<std::complex<double>> unstable_deficient_modes(const ModeAnalysis& analysis, TimeDomain domain) {
  std::vector<std::complex<double>> out;
  for (const auto& z : analysis.deficient_modes) {
    const bool stable = domain == TimeDomain::continuous ? z.real() < 0.0 : std::abs(z) < 1.0;
    if (!stable) out.push_back(z);
  }
  return out;
}

bool is_stabilizable(const MatrixXd& A, const MatrixXd& B, TimeDomain domain, double relative_tolerance) {
  return unstable_deficient_modes(controllability(A, B, relative_tolerance), domain).empty();
}

bool is_detectable(const MatrixXd& A, const MatrixXd& C, TimeDomain domain, double relative_tolerance) {
  return unstable_deficient_modes(observability(A, C, relative_tolerance), domain).empty();
}

void require_stabilizable(const MatrixXd& A, const MatrixXd& B, TimeDomain domain, double relative_tolerance) {
  const auto bad = unstable_deficient_modes(controllability(A, B, relative_tolerance), domain);
  if (bad.empty()) return;
  throw InfeasibleError("(A,B) not stabilizable: mode" + std::string(bad.size() > 1 ? "s " : " ") +
                        format_complex_list(bad) + " uncontrollable and not " +
                        (domain == TimeDomain::continuous ? "in the open left half plane" : "inside the unit circle"));
}

}  // namespace srpctl::control
