// Classical orbital elements to the inertial Cartesian state: Vallado's COE2RV (D. A. Vallado, Fundamentals of
// Astrodynamics and Applications, 4th ed., algorithm 10), the conversion behind the mission keys
// scenario.meco_elements and guidance.target_elements (docs/mission-format.md, [scenario] and [guidance]).
//
// The elements: semi-major axis a [m], eccentricity e [-], inclination i, right ascension of the ascending node
// Omega (raan), argument of periapsis omega (argp) and true anomaly nu, the angles in degrees. With
//   p = a (1 - e^2)                                                    the semi-latus rectum [m],
//   r_PQW = p / (1 + e cos nu) [cos nu, sin nu, 0]                    in the perifocal frame,
//   v_PQW = sqrt(mu / p) [-sin nu, e + cos nu, 0],
//   [r, v]_IJK = R3(-Omega) R1(-i) R3(-omega) [r, v]_PQW              (R_k(-x): a turn by +x about axis k), i.e.
//     R = | cO cw - sO sw ci   -cO sw - sO cw ci    sO si |
//         | sO cw + cO sw ci   -sO sw + cO cw ci   -cO si |    (cO = cos Omega, sw = sin omega, ci = cos i, ...)
//         | sw si               cw si               ci    |
// in the frame the elements are referred to (the mission's inertial frame; z is its orbit normal for i = 0).
//
// The singular cases (Vallado's special cases of algorithm 10) need no branch here: the formula is evaluated
// as written, and where an element is undefined only a combination of the angles enters the state.
//   - circular (e = 0): only omega + nu, the argument of latitude u;
//   - equatorial (i = 0): only Omega + omega, the longitude of periapsis; retrograde equatorial (i = 180):
//     only Omega - omega;
//   - circular equatorial: the true longitude, Omega + omega + nu (i = 0) or Omega - omega - nu (i = 180).
// Vallado's inputs for these cases (the undefined angles 0, u, the true longitude of periapsis or the true
// longitude in the angle that remains) give his state; any other split of the same combination gives the same
// state to rounding (tests/host/mission/orbital_elements_test.cpp checks both).
//
// The sines and cosines of the angles are exact at multiples of 90 degrees (the angle is reduced exactly to
// [-45, 45] degrees about the nearest multiple of 90 before it is converted to radians, as MATLAB's sind and
// cosd do): i = 0 or 180 with Omega = 0 gives z = 0 exactly, which the planar missions rely on.
//
// Accuracy: each component to a few ulp of |r| and |v| (a rotation of exact-to-rounding perifocal vectors).
#pragma once

#include <Eigen/Core>

namespace srpctl::mission {

struct OrbitalElements {
  double a_m = 0.0;       // semi-major axis, > 0 (an ellipse or circle)
  double e = 0.0;         // eccentricity, 0 <= e < 1
  double i_deg = 0.0;     // inclination, [0, 180]
  double raan_deg = 0.0;  // right ascension of the ascending node (any finite angle)
  double argp_deg = 0.0;  // argument of periapsis (any finite angle)
  double nu_deg = 0.0;    // true anomaly (any finite angle)
};

struct InertialState {
  Eigen::Vector3d r_m;    // position [m]
  Eigen::Vector3d v_m_s;  // velocity [m/s]
};

// COE2RV above for the central body's gravitational parameter mu [m^3/s^2]. Other consistent units work too
// (km and km^3/s^2 give km and km/s). Preconditions: mu > 0 and finite, a > 0 and finite, 0 <= e < 1
// (e = 1, a parabola, and hyperbolas are refused), 0 <= i <= 180, every angle finite; otherwise throws
// std::invalid_argument naming the element (the mission loader checks each first and reports it as an
// InputError at its key). Throws std::invalid_argument too when the state overflows (a near 1e308).
InertialState state_from_elements(const OrbitalElements& elements, double mu_m3_s2);

// sin and cos of an angle in degrees, exact at multiples of 90 degrees (the reduction above). Precondition:
// a finite angle (NaN in, NaN out).
void sin_cos_deg(double angle_deg, double& sine, double& cosine);

}  // namespace srpctl::mission
