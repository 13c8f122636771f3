// The continuous-time linear plant the controller and observer are designed on:
//   x' = A x + B u + G w,   y = C x,
// with, for the physical models, x = deviation from the reference arc [x, y, (z), vx, vy, (vz)] in [m, m/s],
// u = commanded acceleration [m/s^2], w = disturbance (SRP) acceleration [m/s^2], y = position [m]:
//   A = [0 I; A_21 0],  B = G = [0; I],  C = [I 0]   (two inputs and position measurements, docs/design.md 6.3).
#pragma once

#include <Eigen/Core>

#include "srpctl/mission/mission.hpp"

namespace srpctl::mission {

struct LinearPlant {
  Eigen::MatrixXd A;  // n x n
  Eigen::MatrixXd B;  // n x m
  Eigen::MatrixXd C;  // p x n
  Eigen::MatrixXd G;  // n x q
};

// The Jacobian of two-body gravity a(r) = -mu r / |r|^3 at r:
//   d a / d r = mu / |r|^3 (3 r_hat r_hat^T - I)   [1/s^2]
// (+2 mu/r^3 radially, -mu/r^3 across; in 3D its trace is 0, as gravity is divergence-free off the mass).
// Preconditions: mu > 0, r != 0 (finite). Any dimension; the planar model is the 2D restriction.
Eigen::MatrixXd gravity_gradient(double mu_m3_s2, const Eigen::VectorXd& r_m);

// The Clohessy-Wiltshire equations (W. H. Clohessy and R. S. Wiltshire, "Terminal guidance system for
// satellite rendezvous", J. Aerospace Sci. 27(9), 1960): the motion relative to a circular orbit of mean
// motion n, linearized, in its Hill (LVLH) frame x = radial, y = along-track, z = orbit normal:
//   x'' = 3 n^2 x + 2 n y' + u_x + w_x,   y'' = -2 n x' + u_y + w_y,   z'' = -n^2 z + u_z + w_z,
// state [x y z vx vy vz] [m, m/s] (dimension 3) or the in-plane block [x y vx vy] (dimension 2), with
// B = G = [0; I], C = [I 0] as for the other physical models: A = [0 I; diag(3n^2, 0(, -n^2)) D],
// D = [[0, 2n(, 0)], [-2n, 0(, 0)](, [0, 0, 0])] (the Coriolis terms).
// Preconditions: n > 0 and finite, dimension 2 or 3; std::invalid_argument otherwise.
LinearPlant clohessy_wiltshire(double mean_motion_rad_s, int dimension);

// The model the mission asks for (plant.model):
//  - paper: the paper's Section V A_21 = omega^2 I with omega^2 = mu / r0^3, r0 = |MECO position| (2D only).
//    Not the linearization of gravity (a saddle on both axes instead of +2w^2 radial, -w^2 along-track):
//    kept to reproduce the paper (docs/design.md 6.1, 6.2).
//  - gravity-gradient: A_21 = gravity_gradient(mu, MECO position), 2D or 3D.
//  - clohessy-wiltshire: clohessy_wiltshire(n, dimension), n = sqrt(mu / r0^3), r0 = |MECO position| (the
//    circular-orbit assumption: on an eccentric reference arc the Hill frame turns at |h|/|r|^2, not n, and
//    the truth sees the difference as model error); x is then in the Hill frame of the reference arc.
//  - explicit: A, B, C, G as given.
LinearPlant build_plant(const Mission& mission);

// The paper's Section V constant SRP acceleration, the disturbance w entering through G (srp.model =
// "constant" given as a magnitude and an incidence), in the inertial frame's orbital-plane axes:
//   a = w [cos^2 theta0, sin theta0 cos theta0 (, 0)]   [m/s^2],   |a| = w cos theta0,
// a black flat plate at incidence theta0 (the paper's eqs. 1-4) with its magnitude w = P A / m given.
// Preconditions: w >= 0 [m/s^2] (the loader checks it), dimension 2 or 3 (z, the orbit normal, gets 0).
Eigen::VectorXd paper_srp_acceleration_m_s2(double w_m_s2, double theta0_rad, Eigen::Index dimension);

}  // namespace srpctl::mission
