// The perturbing acceleration of the truth model composed from named force models (docs/force-models.md), and the
// propagation of one orbit under it. SI units (m, s, kg), frame N (time.hpp), time t in SI seconds of TT since the
// model's epoch0.
//
// a_p(t, x_N) = Σ of the selected models, everything but the central term −μ r/r³ (μ: central_gm_m3_s2()):
//   j2     the closed-form J2 acceleration (gravity_field.hpp, j2_acceleration) with the file's GM, R and
//          J2 = −√5 C̄_20, in F: axisymmetric about the pole of date, which precession and nutation move from N's
//          z (earth_orientation.hpp), so evaluated at r_F = R_FN r_N and rotated back, a_N = R_FNᵀ a_F.
//   zonal  J2..J6: gravity_acceleration to degree 6, order 0, GravityTerms::non_central; in F as j2.
//   field  the spherical-harmonic file to degree N, order M (GravityTerms::non_central, N ≤ kGravityMaxDegree):
//          r_F = R_FN r_N, a_N = R_FNᵀ a_F with R_FN = rotation_N_to_F(epoch0 + t).
//   drag   drag_acceleration (atmosphere.hpp) in the co-rotating atmosphere, ρ from the exponential or the
//          Harris–Priester model (the Sun from sun_position_N(epoch0 + t) for the diurnal bulge).
//   sun    third_body_acceleration(kMuSun, r, sun_position_N(epoch0 + t)).
//   moon   third_body_acceleration(kMuMoon, r, moon_position_N(epoch0 + t)).
//   srp    cannonball SRP, a = −ν C_r (A/m) P(d) ŝ with ŝ = (s − r)/d, d = |s − r| (the Sun seen from the
//          spacecraft), P(d) = (Φ/c)(AU/d)² (srp.hpp), ν the conical (default) or cylindrical illumination
//          (shadow.hpp); with moon_shadow ν is the product of the Earth's and the Moon's (an eclipse by both at
//          once, which the product overstates, needs the Moon within a few Earth radii of the line of sight).
// j2, zonal and field are mutually exclusive (each contains the J2 of the others). With a gravity model the central
// GM is the file's (3.986004415e14 m³/s² for GGM03S), otherwise ForceModelConfig::gm_m3_s2 (the same by default).
//
// Re-entry: every evaluation checks the geodetic height h (atmosphere.hpp) of the state it is given and throws
// ReentryError for h < 0 (the Earth's surface, the WGS-84 ellipsoid) or, with drag, below the atmosphere's floor
// (Harris–Priester: 100 km; exponential: 0 km). The integrator evaluates at the stages of each step, so a re-entry
// is found within one step of the crossing; there is no final state then (never a NaN).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "srpctl/astro/atmosphere.hpp"
#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/earth_orientation.hpp"
#include "srpctl/astro/encke.hpp"
#include "srpctl/astro/gravity_field.hpp"
#include "srpctl/astro/shadow.hpp"
#include "srpctl/astro/srp.hpp"
#include "srpctl/astro/state.hpp"
#include "srpctl/astro/time.hpp"

namespace srpctl::astro {

enum class ForceKind { j2, zonal, field, drag, sun, moon, srp };
const char* to_string(ForceKind kind);  // "j2", "zonal", "field", "drag", "sun", "moon", "srp"
inline constexpr const char* kForceNames = "j2, zonal, field, drag, sun, moon, srp";

// "j2,drag,sun": comma-separated names (blanks around a name ignored; "" is no force: two-body), in the order given.
// Throws AstroError `forces "LIST": ...` for an unknown or empty name (naming the expected list), a repeated name,
// or two of j2, zonal, field.
std::vector<ForceKind> parse_force_list(const std::string& list);

// The state was below the Earth's surface or the atmosphere's floor at t (ForceModel::acceleration_N).
class ReentryError : public AstroError {
 public:
  ReentryError(const std::string& reason, double t_s, double height_m)
      : AstroError(reason), t_s_(t_s), height_m_(height_m) {}
  double t_s() const { return t_s_; }            // [s] since epoch0
  double height_m() const { return height_m_; }  // geodetic height [m]

 private:
  double t_s_;
  double height_m_;
};

struct ForceModelConfig {
  std::vector<ForceKind> forces;
  std::string gravity_file;          // read when j2, zonal or field is selected
  int degree = kGravityMaxDegree;    // field: N
  int order = kGravityMaxDegree;     // field: M ≤ N
  double gm_m3_s2 = 3.986004415e14;  // central GM without a gravity model (GGM03S's header value)
  DragBody drag;                     // drag: C_D, A, m
  AtmosphereModel atmosphere = AtmosphereModel::harris_priester;
  double harris_priester_exponent = 2.0;  // n ∈ [2, 6] (atmosphere.hpp)
  CannonballSrp srp{1.5, 0.0, 1.0};       // srp: C_r, A, m
  ShadowModel shadow = ShadowModel::conical;
  double solar_flux_W_m2 = kSolarFlux1AU;  // srp: Φ at 1 AU, P(d) = (Φ/c)(AU/d)²
  bool moon_shadow = false;  // srp: the Moon occults too, ν = ν_Earth · ν_Moon (the same shadow model)
};

// One model and its parameters as reported in JSON: a number (text empty; `integer` for a count such as the degree)
// or a text.
struct ForceParameter {
  std::string key;
  double number = 0.0;
  std::string text;
  bool integer = false;
};
struct ForceDescription {
  std::string name;
  std::vector<ForceParameter> parameters;
};

class ForceModel {
 public:
  // Reads the gravity file if needed and checks every parameter of the selected models (AstroError naming it):
  // drag: C_D ≥ 0, A ≥ 0, m > 0; srp: C_r ∈ [1, 2], A ≥ 0, m > 0; field: 0 ≤ M ≤ N ≤ kGravityMaxDegree.
  ForceModel(const Epoch& epoch0, const ForceModelConfig& config);

  // a_p [m/s²] at epoch0 + t_s (TT seconds) and the state x_N. Throws ReentryError (above).
  Eigen::Vector3d acceleration_N(double t_s, const CartesianState& x_N) const;
  // The re-entry checks of acceleration_N alone (the same ReentryError for the same state and time; none of the
  // forces evaluated): the geodetic height [m] of r_N.
  double check_reentry(double t_s, const Eigen::Vector3d& r_N) const;
  // The same as a PerturbingAcceleration for integrate_encke (holds a reference to this model).
  PerturbingAcceleration perturbing_acceleration() const;

  double central_gm_m3_s2() const { return gm_; }
  const Epoch& epoch0() const { return epoch0_; }
  const std::vector<ForceKind>& forces() const { return config_.forces; }
  bool uses(ForceKind kind) const;
  // The gravity field read (j2, zonal, field), else nullptr.
  const GravityField* gravity_field() const { return field_ ? &*field_ : nullptr; }
  // Names and parameters, in the order of the list.
  std::vector<ForceDescription> describe() const;

 private:
  Epoch epoch0_;
  ForceModelConfig config_;
  std::optional<GravityField> field_;
  double gm_ = 0.0;
  double j2_ = 0.0;
  double drag_floor_m_ = 0.0;  // with drag: the atmosphere's floor
};

// Options of propagate_force_model: the Dormand–Prince tolerances on the Encke deviation (encke_options) and the
// rectification interval.
struct PropagationOptions {
  Dopri5Options integrator = encke_options(1e-12, 1e-10, 1e-13);
  // The Encke reference is the osculating orbit at the start of each segment of at most this fraction of its
  // period (the deviation stays small against the orbit: J2 turns a LEO's node by 0.3° per orbit, 0.07° in a quarter).
  double segment_fraction_of_period = 0.25;
  // Steps at most this fraction of the osculating period (and the first step this long), so that every part of the
  // orbit (perigee, shadow, the bulge) is sampled even when the deviation is zero (two-body).
  double max_step_fraction_of_period = 0.01;
};
struct PropagationStats {
  int steps = 0;  // accepted
  int rejected = 0;
  int evaluations = 0;
  int segments = 0;  // rectifications + 1
};

// The state at t1 of the orbit through x_t0 at t0 (seconds since model.epoch0(), t1 ≥ t0) under −μr/r³ + a_p:
// integrate_encke about the osculating Kepler orbit of each segment's start (rectified between segments).
// Hyperbolic orbits have no period: their segment and step lengths use |r|/|v| in its place.
// Throws ReentryError (the model) or AstroError (integrator).
CartesianState propagate_force_model(const ForceModel& model, const CartesianState& x_t0, double t0, double t1,
                                     const PropagationOptions& options = {}, PropagationStats* stats = nullptr);

}  // namespace srpctl::astro
