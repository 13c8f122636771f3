// Solar radiation pressure (SRP) accelerations and Earth shadow. SI units throughout (m, s, kg, W/m²).
//
// Radiation pressure at distance d from the Sun: P(d) = (Φ/c)(AU/d)², Φ = 1361 W/m² at 1 AU (total solar
// irradiance, Kopp & Lean 2011), c = 299792458 m/s: P(1 AU) = 4.5398e-6 N/m².
// Sun direction: ŝ_N is the unit vector from the spacecraft (≈ Earth) towards the Sun; SRP pushes along −ŝ.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products on Vector3d

namespace srpctl::astro {

inline constexpr double kSolarFlux1AU = 1361.0;              // Φ [W/m²]
inline constexpr double kSpeedOfLight = 299792458.0;         // c [m/s]
inline constexpr double kAstronomicalUnit = 149597870700.0;  // AU [m] (IAU 2012)
inline constexpr double kEarthEquatorialRadius = 6378137.0;  // R_E [m] (WGS-84)

// P(d) = (Φ/c)(AU/d)² [N/m²]; d > 0 [m].
double solar_radiation_pressure(double sun_distance_m = kAstronomicalUnit);

// Cannonball: a = −Cr (A/m) P ŝ  [m/s²]. Cr ∈ [1, 2] (1 absorbing, 2 specular mirror).
struct CannonballSrp {
  double cr = 1.0;
  double area_m2 = 0.0;
  double mass_kg = 1.0;
};
Eigen::Vector3d cannonball_acceleration(const CannonballSrp& body, const Eigen::Vector3d& sun_unit_N,
                                        double pressure_N_m2 = solar_radiation_pressure());

// Flat plate: Montenbruck & Gill, "Satellite Orbits" (2000), eq. 3.75 (absorption + specular) with the
// Lambertian diffuse term (2/3)ε_d n̂ of the standard optical model (McInnes, "Solar Sailing", 1999, ch. 2);
// incidence cosθ = n̂·ŝ ≥ 0:
//   a = −P (A/m) cosθ [ (1 − ε_s) ŝ + 2 (ε_s cosθ + ε_d/3) n̂ ],   ε_a + ε_s + ε_d = 1
// (absorbed, specularly and diffusely reflected fractions). Split along the normal n̂ (pointing away
// from the lit face: −n̂) and the in-plane tangent t̂ of ŝ (ŝ = cosθ n̂ + sinθ t̂):
//   a_n = −P (A/m) [ (1 + ε_s) cos²θ + (2/3) ε_d cosθ ],   a_t = −P (A/m) (1 − ε_s) cosθ sinθ,
// which for a black plate (ε_a = 1) is the paper's eqs. 1–4 (a ∝ cos²θ normal, ∝ cosθ sinθ tangential,
// with the paper's E·A/(m c) = P·A/m). The plate is two-sided with the same optics on both faces:
// the face towards the Sun is lit (n̂ is flipped if n̂·ŝ < 0); edge-on (n̂·ŝ = 0) gives zero.
struct FlatPlateSrp {
  double area_m2 = 0.0;
  double mass_kg = 1.0;
  double specular = 0.0;  // ε_s
  double diffuse = 0.0;   // ε_d  (ε_a = 1 − ε_s − ε_d)
};
struct PlateComponents {
  double normal;      // a_n [m/s²] along the lit-face normal n̂ (negative: pushed away from the Sun)
  double tangential;  // a_t [m/s²] along t̂
};
// Components for incidence θ ∈ [0, π/2] [rad]. Throws AstroError for invalid optics or θ outside.
PlateComponents flat_plate_components(const FlatPlateSrp& plate, double incidence_rad,
                                      double pressure_N_m2 = solar_radiation_pressure());
// Vector form for a plate normal n̂_N (unit) and Sun direction ŝ_N (unit).
Eigen::Vector3d flat_plate_acceleration(const FlatPlateSrp& plate, const Eigen::Vector3d& normal_unit_N,
                                        const Eigen::Vector3d& sun_unit_N,
                                        double pressure_N_m2 = solar_radiation_pressure());

// The paper's Section V constant SRP acceleration in the orbital-plane (p, q) axes of N:
//   a = w [cos²θ0, sinθ0 cosθ0, 0]  (|a| = w cosθ0),  paper values w = 1e-6 m/s², θ0 = 0.043 rad.
Eigen::Vector3d paper_constant_srp(double w_m_s2 = 1e-6, double theta0_rad = 0.043);

// Cylindrical Earth shadow (Montenbruck & Gill, sec. 3.4, cylindrical model): the spacecraft at r_N (Earth-centred) is
// in shadow iff it is behind the Earth (r·ŝ < 0) and within the shadow cylinder (|r − (r·ŝ)ŝ| < R_E). Returns the
// illuminated fraction ν ∈ {0, 1}.
double cylindrical_illumination(const Eigen::Vector3d& r_N, const Eigen::Vector3d& sun_unit_N,
                                double body_radius_m = kEarthEquatorialRadius);

// One SRP model as a scenario selects it; the Sun direction and the plate attitude are held fixed
// over the arc (200–4000 s: the Sun moves < 0.05° per 4000 s as seen from the Earth).
enum class SrpKind { none, constant, cannonball, flat_plate };
struct SrpModel {
  SrpKind kind = SrpKind::none;
  Eigen::Vector3d constant_N = Eigen::Vector3d::Zero();       // kind = constant: a [m/s²], e.g. paper_constant_srp()
  CannonballSrp cannonball;                                   // kind = cannonball
  FlatPlateSrp plate;                                         // kind = flat_plate
  Eigen::Vector3d plate_normal_N = Eigen::Vector3d::UnitX();  // unit
  Eigen::Vector3d sun_unit_N = Eigen::Vector3d::UnitX();      // unit, from the Earth towards the Sun
  double sun_distance_m = kAstronomicalUnit;
  bool shadow = false;  // cylindrical Earth shadow switches every kind off
  double shadow_radius_m = kEarthEquatorialRadius;
};
// The model's acceleration [m/s²] at the Earth-centred position r_N [m].
Eigen::Vector3d srp_acceleration(const SrpModel& model, const Eigen::Vector3d& r_N);

}  // namespace srpctl::astro
