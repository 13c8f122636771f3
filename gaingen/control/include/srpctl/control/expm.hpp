#pragma once
// Matrix exponential e^A of a real square matrix.
//
// Method: scaling and squaring with a diagonal Padé approximant r_m, m in {3, 5, 7, 9, 13}
// (Higham, "The scaling and squaring method for the matrix exponential revisited", SIAM J. Matrix
// Anal. Appl. 26(4), 2005, Algorithm 2.3: coefficients and theta_m thresholds), with the overscaling
// fix of Al-Mohy & Higham, "A new scaling and squaring algorithm for the matrix exponential", SIAM
// J. Matrix Anal. Appl. 31(3), 2009, Algorithm 3.1: the degree and the number of squarings s follow
// from eta = max(||A^k||^(1/k), ||A^(k+1)||^(1/(k+1))) rather than ||A||, and ell(A, m) adds squarings
// only where the Padé error bound, evaluated on |A|, says they are needed. The 1-norms of powers are
// computed exactly (the matrices here are small), where the paper estimates them.
//
// Precondition: A square and finite, e^A representable in double (throws InvalidInputError otherwise).
// Limitation: the paper's exact treatment of triangular A (its step 13) is not used, so for extremely
// non-normal A (off-diagonal entries ~1e15 times the spectrum) accuracy degrades; up to 1e12 it holds.
// Accuracy: backward error ||dA||/||A|| <= 2^-53 in exact arithmetic of the approximant. Measured
// (tests/host/control/expm_test.cpp, discretize_test.cpp): closed forms to <= 1e-14 normwise relative
// (rotations, Moler-Van Loan 2.1e-14, gravity-gradient ZOH for T up to 6000 s), Octave's c2d to
// <= 1.6e-13 (the gap is Octave's: the closed form of the same case agrees with ours to 1e-14).
#include <Eigen/Dense>

namespace srpctl::control {

Eigen::MatrixXd expm(const Eigen::MatrixXd& A);

}  // namespace srpctl::control
