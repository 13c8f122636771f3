#include "srpctl/control/expm.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "srpctl/control/errors.hpp"

namespace srpctl::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

// Higham (2005), Table 2.3 / Al-Mohy & Higham (2009), Table 3.1: the largest eta for which r_m has
// backward error <= 2^-53. theta_13 = 4.25 is the 2009 value (5.37 in 2005), chosen there together
// with the eta-based scaling so that the squaring phase does not lose accuracy.
constexpr double kTheta3 = 1.495585217958292e-2;
constexpr double kTheta5 = 2.539398330063230e-1;
constexpr double kTheta7 = 9.504178996162932e-1;
constexpr double kTheta9 = 2.097847961257068e0;
constexpr double kTheta13 = 4.25;

// Padé [m/m] numerator coefficients b_0..b_m of e^x (Higham 2005, eq. 2.2, scaled to integers).
constexpr std::array<double, 4> kB3 = {120.0, 60.0, 12.0, 1.0};
constexpr std::array<double, 6> kB5 = {30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0};
constexpr std::array<double, 8> kB7 = {17297280.0, 8648640.0, 1995840.0, 277200.0, 25200.0, 1512.0, 56.0, 1.0};
constexpr std::array<double, 10> kB9 = {17643225600.0, 8821612800.0, 2075673600.0, 302702400.0, 30270240.0,
                                        2162160.0,     110880.0,     3960.0,       90.0,        1.0};
constexpr std::array<double, 14> kB13 = {64764752532480000.0,
                                         32382376266240000.0,
                                         7771770303897600.0,
                                         1187353796428800.0,
                                         129060195264000.0,
                                         10559470521600.0,
                                         670442572800.0,
                                         33522128640.0,
                                         1323241920.0,
                                         40840800.0,
                                         960960.0,
                                         16380.0,
                                         182.0,
                                         1.0};

double norm1(const MatrixXd& M) { return M.cwiseAbs().colwise().sum().maxCoeff(); }

// ||M^p||^(1/p) from an already computed power M^p.
double root_norm(const MatrixXd& Mp, int p) { return std::pow(norm1(Mp), 1.0 / p); }

// Al-Mohy & Higham (2009), eq. 3.8 / Algorithm 3.1 line "ell": the number of extra squarings that
// make |c_{2m+1}| ||(|A|)^{2m+1}||_1 / ||A||_1 <= u, where c_{2m+1} = (m!)^2 / ((2m)! (2m+1)!) is the
// leading coefficient of the Padé backward-error series. ||(|A|)^p||_1 is the largest column sum of a
// non-negative matrix, i.e. max(1^T |A|^p): p exact vector-matrix products.
int ell(const MatrixXd& A, int m) {
  const double normA = norm1(A);
  if (normA == 0.0) return 0;
  const MatrixXd absA = A.cwiseAbs();
  // 1^T |A|^(2m+1), renormalized after every product (its log2 scale kept apart) so that it cannot
  // overflow for large non-normal A.
  Eigen::RowVectorXd v = Eigen::RowVectorXd::Ones(A.cols());
  double log2_scale = 0.0;
  for (int k = 0; k < 2 * m + 1; ++k) {
    v = v * absA;
    const double top = v.maxCoeff();
    if (top == 0.0) return 0;  // |A| nilpotent: the series terminates
    log2_scale += std::log2(top);
    v /= top;
  }
  const double log2_c =
      (2.0 * std::lgamma(m + 1.0) - std::lgamma(2.0 * m + 1.0) - std::lgamma(2.0 * m + 2.0)) / std::log(2.0);
  const double log2_alpha_over_u = log2_c + log2_scale - std::log2(normA) + 53.0;  // u = 2^-53
  if (!(log2_alpha_over_u > 0.0)) return 0;
  return static_cast<int>(std::ceil(log2_alpha_over_u / (2.0 * m)));
}

// r_m(A) = (V - U)^{-1} (V + U) for m in {3,5,7,9}, with U odd and V even in A (Higham 2005, eq. 2.4).
template <std::size_t N>
MatrixXd pade_low(const std::array<double, N>& b, const MatrixXd& A, const MatrixXd& A2) {
  const Index n = A.rows();
  MatrixXd Apow = MatrixXd::Identity(n, n);  // A^(2k)
  MatrixXd Uodd = b[1] * Apow;
  MatrixXd V = b[0] * Apow;
  for (std::size_t k = 2; k < N; k += 2) {
    Apow = Apow * A2;
    V += b[k] * Apow;
    if (k + 1 < N) Uodd += b[k + 1] * Apow;
  }
  const MatrixXd U = A * Uodd;
  return (V - U).partialPivLu().solve(V + U);
}

// r_13(A) with 6 products (Higham 2005, eq. 2.5 / Algorithm 2.3 line 14).
MatrixXd pade13(const MatrixXd& A, const MatrixXd& A2, const MatrixXd& A4, const MatrixXd& A6) {
  const auto& b = kB13;
  const MatrixXd I = MatrixXd::Identity(A.rows(), A.cols());
  const MatrixXd U = A * (A6 * (b[13] * A6 + b[11] * A4 + b[9] * A2) + b[7] * A6 + b[5] * A4 + b[3] * A2 + b[1] * I);
  const MatrixXd V = A6 * (b[12] * A6 + b[10] * A4 + b[8] * A2) + b[6] * A6 + b[4] * A4 + b[2] * A2 + b[0] * I;
  return (V - U).partialPivLu().solve(V + U);
}

}  // namespace

MatrixXd expm(const MatrixXd& A) {
  if (A.rows() != A.cols()) throw InvalidInputError("expm: matrix is not square");
  if (!A.allFinite()) throw InvalidInputError("expm: matrix has non-finite entries");
  const Index n = A.rows();
  if (n == 0) return MatrixXd(0, 0);

  // Al-Mohy & Higham (2009), Algorithm 3.1.
  const MatrixXd A2 = A * A;
  const MatrixXd A4 = A2 * A2;
  const MatrixXd A6 = A2 * A4;
  const double d4 = root_norm(A4, 4);
  const double d6 = root_norm(A6, 6);
  const double eta1 = std::max(d4, d6);
  if (eta1 <= kTheta3 && ell(A, 3) == 0) return pade_low(kB3, A, A2);
  if (eta1 <= kTheta5 && ell(A, 5) == 0) return pade_low(kB5, A, A2);
  const MatrixXd A8 = A4 * A4;
  const double d8 = root_norm(A8, 8);
  const double eta3 = std::max(d6, d8);
  if (eta3 <= kTheta7 && ell(A, 7) == 0) return pade_low(kB7, A, A2);
  if (eta3 <= kTheta9 && ell(A, 9) == 0) return pade_low(kB9, A, A2);
  const double d10 = root_norm(A4 * A6, 10);
  const double eta4 = std::max(d8, d10);
  double eta5 = std::min(eta3, eta4);
  // Powers of a matrix with a huge norm may overflow; ||A||_1 >= eta is then the (safe) fallback.
  const bool powers_finite = std::isfinite(eta5);
  if (!powers_finite) eta5 = norm1(A);
  int s = eta5 > kTheta13 ? static_cast<int>(std::ceil(std::log2(eta5 / kTheta13))) : 0;
  s += ell(std::ldexp(1.0, -s) * A, 13);

  const MatrixXd As = std::ldexp(1.0, -s) * A;
  MatrixXd X;
  if (powers_finite) {
    X = pade13(As, std::ldexp(1.0, -2 * s) * A2, std::ldexp(1.0, -4 * s) * A4, std::ldexp(1.0, -6 * s) * A6);
  } else {
    const MatrixXd As2 = As * As;
    const MatrixXd As4 = As2 * As2;
    X = pade13(As, As2, As4, As2 * As4);
  }
  for (int k = 0; k < s; ++k) X = X * X;
  if (!X.allFinite()) throw InvalidInputError("expm: the exponential overflows double precision");
  return X;
}

}  // namespace srpctl::control
