#pragma once
// Controllability, observability, stabilizability and detectability of (A, B) / (C, A).
//
// Method: the orthogonal controllability staircase (Van Dooren 1981; Varga 1981; SLICOT AB01OD):
// successive SVDs compress B, then the coupling of each new controllable block into the rest, to
//   U^T A U = [[A_c, *], [0, A_u]],   U^T B = [[B_c], [0]],
// with U orthogonal, so rank decisions are taken on singular values and never on powers A^k B.
// A singular value counts as nonzero when it exceeds
//   tol_abs = relative_tolerance * max(||A||_F, ||B||_F, tiny).
// The rank is dim A_c; the uncontrollable modes are the eigenvalues of A_u. Observability is the
// controllability of the dual pair (A^T, C^T).
//
// Stabilizable: every uncontrollable mode is strictly stable, Re(lambda) < 0 (continuous time) or
// |lambda| < 1 (discrete time). Detectable: the same for the unobservable modes.
#include <Eigen/Dense>
#include <complex>
#include <vector>

namespace srpctl::control {

enum class TimeDomain { continuous, discrete };

// Default relative tolerance of the rank decisions (see above).
inline constexpr double kDefaultRankTolerance = 1e-10;

struct ModeAnalysis {
  Eigen::Index rank = 0;                              // dimension of the controllable/observable part
  Eigen::Index states = 0;                            // n
  std::vector<std::complex<double>> deficient_modes;  // uncontrollable/unobservable eigenvalues
  bool full_rank() const { return rank == states; }
};

// Controllability staircase form (Van Dooren 1981): T orthogonal with T' A T = [A_c A_12; 0 A_u],
// T' B = [B_c; 0], (A_c, B_c) controllable of dimension controllable_dimension; singular values at or
// below absolute_tolerance count as zero. The one implementation behind controllability() and
// placement::place().
struct ControllabilityStaircase {
  Eigen::MatrixXd T;
  int controllable_dimension = 0;
  std::vector<std::complex<double>> uncontrollable_modes;  // eig(A_u)
};
ControllabilityStaircase controllability_staircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                                   double absolute_tolerance);

ModeAnalysis controllability(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                             double relative_tolerance = kDefaultRankTolerance);
ModeAnalysis observability(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C,
                           double relative_tolerance = kDefaultRankTolerance);

// The modes of `analysis` that are not strictly stable in `domain` (empty: stabilizable/detectable).
std::vector<std::complex<double>> unstable_deficient_modes(const ModeAnalysis& analysis, TimeDomain domain);

bool is_stabilizable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, TimeDomain domain,
                     double relative_tolerance = kDefaultRankTolerance);
bool is_detectable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, TimeDomain domain,
                   double relative_tolerance = kDefaultRankTolerance);

// Throws InfeasibleError "(A,B) not stabilizable: mode 0.3+0i uncontrollable" when (A, B) is not.
void require_stabilizable(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, TimeDomain domain,
                          double relative_tolerance = kDefaultRankTolerance);

}  // namespace srpctl::control
