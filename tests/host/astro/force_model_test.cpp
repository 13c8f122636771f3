// The composed force model (force_model.hpp) and its propagation against closed forms and integrals of motion:
// the J2 secular rates of the node and perigee (Vallado, "Fundamentals of Astrodynamics and Applications", 4th ed.
// 2013, ch. 9, the secular rates of Ω and ω; Curtis, "Orbital Mechanics for Engineering
// Students", eqs. 4.52, 4.53), the energy with J2 and the Jacobi integral with the rotating field, the drag decay
// per revolution Δa = −2π (C_D A/m) ρ a² (Vallado ch. 9, the decay of a circular orbit), the third-body and SRP
// terms as the library's functions, and the re-entry and list errors.
#include "srpctl/astro/force_model.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "force_model_util.hpp"
#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/sun_moon.hpp"
#include "srpctl/astro/third_body.hpp"
#include "srpctl/mission/orbital_elements.hpp"
#include "test_util.hpp"

namespace srpctl::astro::force_model_test {

using test::kDeg;

const std::string kGravityFile = test::gravity_file();
Epoch epoch0() { return test::force_model_epoch0(); }

ForceModel model_of(const std::string& list) {
  ForceModelConfig c;
  c.forces = parse_force_list(list);
  c.gravity_file = kGravityFile;
  c.drag = DragBody{2.2, 0.01, 1.0};
  c.srp = CannonballSrp{1.5, 0.01, 1.0};
  return ForceModel(epoch0(), c);
}

// The state of the classical elements (a, e, i, Ω, ω, ν) [m, rad]: Vallado's COE2RV as the mission loader has it
// (srpctl/mission/orbital_elements.hpp). The cases here start at periapsis or apoapsis, where the true anomaly ν
// is the mean anomaly.
CartesianState from_elements(double mu, double a, double e, double i, double raan, double argp, double true_anomaly) {
  const mission::InertialState x = mission::state_from_elements(
      mission::OrbitalElements{a, e, i / kDeg, raan / kDeg, argp / kDeg, true_anomaly / kDeg}, mu);
  return CartesianState{x.r_m, x.v_m_s};
}

// a = −μ/(2ε), ε the specific energy (state.hpp).
double semi_major_axis(double mu, const CartesianState& x) { return -mu / (2.0 * specific_energy(mu, x)); }

// The osculating elements averaged over one period from t: a, the unit angular momentum and the eccentricity vector,
// sampled at 240 equal time steps (one revolution: the short-period terms of J2 average out to O(e J2)).
struct MeanElements {
  double a = 0.0;
  double e = 0.0;
  double i = 0.0;
  double raan = 0.0;
  double argp = 0.0;
  double t_mid = 0.0;
  CartesianState end;
};
MeanElements average_over_orbit(const ForceModel& m, CartesianState x, double t, double period) {
  const double mu = m.central_gm_m3_s2();
  constexpr int kSamples = 240;
  Eigen::Vector3d h = Eigen::Vector3d::Zero(), ev = Eigen::Vector3d::Zero();
  double a = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const Eigen::Vector3d hk = x.r_N.cross(x.v_N);
    h += hk.normalized();
    ev += x.v_N.cross(hk) / mu - x.r_N.normalized();
    a += semi_major_axis(mu, x);
    const double t_next = t + period / kSamples;
    x = propagate_force_model(m, x, t, t_next);
    t = t_next;
  }
  MeanElements out;
  h /= kSamples;
  ev /= kSamples;
  out.a = a / kSamples;
  const Eigen::Vector3d w = h.normalized();
  out.i = std::acos(w.z());
  out.raan = std::atan2(w.x(), -w.y());
  const Eigen::Vector3d node(std::cos(out.raan), std::sin(out.raan), 0.0);
  out.argp = std::atan2(ev.dot(w.cross(node)), ev.dot(node));
  out.e = ev.norm();
  out.t_mid = t - period / 2.0;
  out.end = x;
  return out;
}

TEST_CASE("force list: names in order, blanks, errors naming the expected list", "[force_model]") {
  CHECK(parse_force_list("").empty());
  CHECK(parse_force_list("  ").empty());
  CHECK(parse_force_list("j2, drag,sun") == std::vector<ForceKind>{ForceKind::j2, ForceKind::drag, ForceKind::sun});
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(parse_force_list("j2,wind"),
                    Contains("unknown force \"wind\"; expected a comma-separated list of j2, zonal, field"));
  CHECK_THROWS_WITH(parse_force_list("j2,,sun"), Contains("an empty name"));
  CHECK_THROWS_WITH(parse_force_list("j2,"), Contains("an empty name"));
  CHECK_THROWS_WITH(parse_force_list("sun,sun"), Contains("\"sun\" is given twice"));
  CHECK_THROWS_WITH(parse_force_list("j2,field"),
                    Contains("\"j2\" and \"field\" are both gravity fields; expected at most one"));
  CHECK_THROWS_WITH(parse_force_list("zonal,j2"), Contains("at most one of j2, zonal, field"));
}

TEST_CASE("force model: the description names every model with its parameters; bad parameters", "[force_model]") {
  const ForceModel m = model_of("j2,drag,srp");
  const std::vector<ForceDescription> d = m.describe();
  REQUIRE(d.size() == 3);
  CHECK(d[0].name == "j2");
  CHECK(d[0].parameters[1].key == "j2");
  CHECK(std::abs(d[0].parameters[1].number - 1.0826354e-3) < 1e-10);  // GGM03S J2 (gravity_field.hpp)
  CHECK(d[1].name == "drag");
  CHECK(d[1].parameters[0].text == "harris-priester");
  CHECK(d[2].parameters[5].key == "shadow");
  CHECK(d[2].parameters[5].text == "conical");
  CHECK(d[2].parameters.back().text == "earth");  // the occulting bodies
  CHECK(m.central_gm_m3_s2() == 3.986004415e14);
  ForceModelConfig c;
  c.forces = parse_force_list("drag");
  c.drag.mass_kg = 0.0;
  CHECK_THROWS_WITH(ForceModel(epoch0(), c), Catch::Matchers::Contains("drag: mass = 0 kg; expected m > 0"));
  c.forces = parse_force_list("srp");
  c.srp.cr = 2.5;
  CHECK_THROWS_WITH(ForceModel(epoch0(), c), Catch::Matchers::Contains("srp: C_r = 2.5"));
  c.forces = parse_force_list("field");
  c.gravity_file = kGravityFile;
  c.degree = 21;
  CHECK_THROWS_WITH(ForceModel(epoch0(), c), Catch::Matchers::Contains("2 <= degree <= 20"));
}

TEST_CASE("propagate: no force is the Kepler orbit", "[force_model]") {
  const ForceModel m = model_of("");
  const double mu = m.central_gm_m3_s2();
  const CartesianState x0 = from_elements(mu, 7000e3, 0.001, 51.6 * kDeg, 0.5, 1.0, 0.0);
  PropagationStats s;
  const CartesianState x1 = propagate_force_model(m, x0, 0.0, kSecondsPerDay, {}, &s);
  const CartesianState k = propagate_kepler(mu, x0, kSecondsPerDay);
  // 60 rectified segments (a quarter period each), each starting Kepler from the last: rounding only (measured 1.3e-5 m
  // and 1.4e-8 m/s, 2e-12 relative, after 15.6 revolutions).
  CHECK((x1.r_N - k.r_N).norm() < 1e-4);
  CHECK((x1.v_N - k.v_N).norm() < 1e-7);
  CHECK(s.segments == 60);
}

TEST_CASE("propagate j2: secular node regression and perigee rotation match the closed forms", "[force_model]") {
  // 7000 km, e = 0.001, i = 51.6°: dΩ/dt = −(3/2) n J2 (R/p)² cos i = −4.47°/day,
  // dω/dt = (3/4) n J2 (R/p)² (5 cos² i − 1) = +3.34°/day (Vallado ch. 9; Curtis 4.52, 4.53).
  const ForceModel m = model_of("j2");
  const double mu = m.central_gm_m3_s2();
  const double R = m.gravity_field()->radius_m;
  const double J2 = zonal_j(*m.gravity_field(), 2);
  const CartesianState x0 = from_elements(mu, 7000e3, 0.001, 51.6 * kDeg, 30 * kDeg, 45 * kDeg, 0.0);
  const double period = 2.0 * M_PI * std::sqrt(std::pow(7000e3, 3) / mu);
  const MeanElements first = average_over_orbit(m, x0, 0.0, period);
  const double t_last = kSecondsPerDay - period;
  const CartesianState x_last = propagate_force_model(m, first.end, period, t_last);
  const MeanElements last = average_over_orbit(m, x_last, t_last, period);
  const double span = last.t_mid - first.t_mid;
  const double draan = std::remainder(last.raan - first.raan, 2.0 * M_PI) / span;
  const double dargp = std::remainder(last.argp - first.argp, 2.0 * M_PI) / span;
  const double a = first.a, e = first.e, i = first.i;
  const double n = std::sqrt(mu / (a * a * a));
  const double p = a * (1.0 - e * e);
  const double k = n * J2 * (R / p) * (R / p);
  const double raan_rate = -1.5 * k * std::cos(i);
  const double argp_rate = 0.75 * k * (5.0 * std::cos(i) * std::cos(i) - 1.0);
  UNSCOPED_INFO("dRAAN/dt " << draan / kDeg * kSecondsPerDay << " deg/day vs " << raan_rate / kDeg * kSecondsPerDay
                            << "; dargp/dt " << dargp / kDeg * kSecondsPerDay << " vs "
                            << argp_rate / kDeg * kSecondsPerDay << "; e " << e);
  // Tolerances: the orbit-averaged osculating elements differ from the mean elements of the first-order theory by
  // O(J2) relative in a (≈ 1e-3: the rates by ≈ 2e-3), and the theory omits the J2² terms (≈ 1e-3). The perigee of
  // a near-circular orbit is less well defined: the averaged eccentricity vector (e = 1e-3) is off by O(e J2) in
  // direction, which over one day is a few 1e-3 of its rotation.
  CHECK(std::abs(draan / raan_rate - 1.0) < 5e-3);
  CHECK(std::abs(dargp / argp_rate - 1.0) < 3e-2);
}

// U_J2 = −(μ/r) J2 (R/r)² (3 z²/r² − 1)/2, the potential whose gradient is j2_acceleration.
double u_j2(double mu, double R, double J2, const Eigen::Vector3d& r) {
  const double rn = r.norm();
  const double s2 = r.z() * r.z() / (rn * rn);
  return -(mu / rn) * J2 * (R / rn) * (R / rn) * (3.0 * s2 - 1.0) / 2.0;
}

TEST_CASE("propagate j2: the energy v²/2 − μ/r − U_J2 is conserved", "[force_model]") {
  const ForceModel m = model_of("j2");
  const double mu = m.central_gm_m3_s2();
  const double R = m.gravity_field()->radius_m;
  const double J2 = zonal_j(*m.gravity_field(), 2);
  CartesianState x = from_elements(mu, 7000e3, 0.001, 51.6 * kDeg, 30 * kDeg, 45 * kDeg, 0.0);
  // J2 is symmetric about the pole of date (F's z axis), which the nutation's fortnightly terms move by ≈ 0.1″ a
  // day: U_J2 then depends on time, ∂U/∂t ≈ 5e-10 of E a day, so the energy is conserved to that.
  const Eigen::Matrix3d R_FN = rotation_N_to_F(m.epoch0());
  const auto energy = [&](const CartesianState& s) {
    return s.v_N.squaredNorm() / 2.0 - mu / s.r_N.norm() - u_j2(mu, R, J2, R_FN * s.r_N);
  };
  const double e0 = energy(x);
  double worst = 0.0;
  for (int k = 1; k <= 24; ++k) {
    x = propagate_force_model(m, x, (k - 1) * 3600.0, k * 3600.0);
    worst = std::max(worst, std::abs(energy(x) / e0 - 1.0));
  }
  UNSCOPED_INFO("worst relative energy change over a day: " << worst);
  // Identity but for the moving pole (above); the integrator's tolerance (rtol 1e-12 on the deviation) leaves
  // ~1e-12 of |E| per day. Measured 5.4e-10.
  CHECK(worst < 2e-9);
}

TEST_CASE("propagate field: the Jacobi integral E − ω·(r × v) is conserved in the rotating field", "[force_model]") {
  ForceModelConfig c;
  c.forces = parse_force_list("field");
  c.gravity_file = kGravityFile;
  c.degree = 8;
  c.order = 8;
  const ForceModel m(epoch0(), c);
  const double mu = m.central_gm_m3_s2();
  CartesianState x = from_elements(mu, 6878e3, 0.002, 97.4 * kDeg, 10 * kDeg, 0.0, 0.0);
  // The field turns about the pole of date (F's z axis in N, 0.13° from N's z in 2024) at GAST's rate; the
  // precession and nutation move that pole by ~0.01″ in 6 h, which the integral neglects (~1e-13 of it).
  const Eigen::Vector3d pole_N = rotation_N_to_F(m.epoch0()).row(2).transpose();
  const double omega = (gast_rad(m.epoch0().plus_seconds(60.0)) - gast_rad(m.epoch0())) / 60.0;
  const auto jacobi = [&](double t, const CartesianState& s) {
    const Eigen::Vector3d r_F = rotation_N_to_F(m.epoch0().plus_seconds(t)) * s.r_N;
    const double u = gravity_potential(*m.gravity_field(), r_F, 8, 8, GravityTerms::non_central);
    return s.v_N.squaredNorm() / 2.0 - mu / s.r_N.norm() - u - omega * pole_N.dot(s.r_N.cross(s.v_N));
  };
  const double j0 = jacobi(0.0, x);
  double worst = 0.0;
  for (int k = 1; k <= 12; ++k) {
    x = propagate_force_model(m, x, (k - 1) * 1800.0, k * 1800.0);
    worst = std::max(worst, std::abs(jacobi(k * 1800.0, x) / j0 - 1.0));
  }
  UNSCOPED_INFO("worst relative Jacobi change over 6 h: " << worst);
  // Identity for a field fixed in a frame rotating uniformly (GAST is linear in UT1 = UTC + 0 to 1e-15 over
  // these 6 h, and no leap second falls in them); the integrator's tolerance leaves ~1e-12.
  CHECK(worst < 1e-10);
}

TEST_CASE("propagate drag: circular decay per revolution and monotonic semi-major axis", "[force_model]") {
  SECTION("equatorial 400 km, exponential atmosphere: Δa per revolution = −2π (C_D A/m) ρ a² (1 − ω a/v)²") {
    ForceModelConfig c;
    c.forces = parse_force_list("drag");
    c.drag = DragBody{2.2, 0.01, 1.0};
    c.atmosphere = AtmosphereModel::exponential;
    const ForceModel m(epoch0(), c);
    const double mu = m.central_gm_m3_s2();
    const double a0 = kWgs84SemiMajorAxis + 400e3;
    const double v = std::sqrt(mu / a0);
    const CartesianState x0{Eigen::Vector3d(a0, 0.0, 0.0), Eigen::Vector3d(0.0, v, 0.0)};
    const double period = 2.0 * M_PI * std::sqrt(a0 * a0 * a0 / mu);
    const CartesianState x1 = propagate_force_model(m, x0, 0.0, period);
    const double da = semi_major_axis(mu, x1) - semi_major_axis(mu, x0);
    // Vallado ch. 9: da/dt = −√(μ a) ρ C_D A/m, i.e. −2π (C_D A/m) ρ a² per revolution, for an atmosphere at rest;
    // co-rotating, the drag ∝ v_rel² = (v − ω a)² on a prograde equatorial orbit (atmosphere.hpp), the factor
    // (1 − ω a/v)² = 0.875 here.
    const double rho = exponential_density(400e3);
    const double f = (1.0 - kEarthRotationRate * a0 / v) * (1.0 - kEarthRotationRate * a0 / v);
    const double expected = -2.0 * M_PI * 0.022 * rho * a0 * a0 * f;
    UNSCOPED_INFO("da per revolution " << da << " m vs " << expected << " m");
    // Within one revolution a falls by ~25 m: ρ grows by 25 m / H (H = 58.5 km at 400 km) ≈ 4e-4, the eccentricity
    // the drag induces stays ~1e-6: 1e-3.
    CHECK(std::abs(da / expected - 1.0) < 1e-3);
  }
  SECTION("51.6°, Harris–Priester, one day: a decreases at every 300 s sample") {
    const ForceModel m = model_of("drag");
    const double mu = m.central_gm_m3_s2();
    CartesianState x = from_elements(mu, kWgs84SemiMajorAxis + 400e3, 0.0005, 51.6 * kDeg, 0.0, 0.0, 0.0);
    double a = semi_major_axis(mu, x);
    const double a_start = a;
    bool monotonic = true;
    for (int k = 1; k <= 288; ++k) {
      x = propagate_force_model(m, x, (k - 1) * 300.0, k * 300.0);
      const double ak = semi_major_axis(mu, x);
      monotonic = monotonic && ak < a;
      a = ak;
    }
    UNSCOPED_INFO("decay over one day: " << a_start - a << " m");
    CHECK(monotonic);  // da/dt = 2a² v·a_drag/μ < 0 since v·v_rel > 0 (identity)
  }
}

TEST_CASE("force model: sun, moon and srp are the library's terms; magnitudes at 500 km", "[force_model]") {
  const Epoch t0 = epoch0();
  const Eigen::Vector3d s = sun_position_N(t0.plus_seconds(600.0));
  const Eigen::Vector3d mo = moon_position_N(t0.plus_seconds(600.0));
  const double r = kEarthEquatorialRadius + 500e3;
  const Eigen::Vector3d towards_sun = r * s.normalized();
  const CartesianState x{towards_sun, Eigen::Vector3d(0.0, 7600.0, 0.0)};
  const Eigen::Vector3d a_sun = model_of("sun").acceleration_N(600.0, x);
  const Eigen::Vector3d a_moon = model_of("moon").acceleration_N(600.0, x);
  CHECK((a_sun - third_body_acceleration(kMuSun, x.r_N, s)).norm() == 0.0);
  CHECK((a_moon - third_body_acceleration(kMuMoon, x.r_N, mo)).norm() == 0.0);
  // Along the Sun line the tide is 2 μ r/d³ (to O(r/d) = 5e-5): 5.52e-7 m/s² at 500 km on 2024-03-20 (d = 0.996 AU;
  // third_body_test's 5.45e-7 is at 1 AU).
  const double d = s.norm();
  CHECK(std::abs(a_sun.norm() / (2.0 * kMuSun * r / (d * d * d)) - 1.0) < 1e-3);
  CHECK(a_moon.norm() < 2.0 * kMuMoon * r / std::pow(mo.norm() - r, 3));
  // SRP in sunlight: C_r (A/m) P(d) away from the Sun, d = |s − r| (1.5 · 0.01 · 4.54e-6 = 6.8e-8 m/s²); in umbra: 0.
  const Eigen::Vector3d a_srp = model_of("srp").acceleration_N(600.0, x);
  const double expected = 1.5 * 0.01 * solar_radiation_pressure((s - x.r_N).norm());
  CHECK(std::abs(a_srp.norm() / expected - 1.0) < 1e-14);
  CHECK(a_srp.dot(s) < 0.0);
  const CartesianState behind{-towards_sun, x.v_N};
  CHECK(model_of("srp").acceleration_N(600.0, behind).norm() == 0.0);
}

TEST_CASE("force model srp: the solar flux scales it, the Moon occults it when asked", "[force_model]") {
  const double t = 600.0;
  const Eigen::Vector3d s = sun_position_N(epoch0().plus_seconds(t));
  const Eigen::Vector3d mo = moon_position_N(epoch0().plus_seconds(t));
  ForceModelConfig c;
  c.forces = parse_force_list("srp");
  c.srp = CannonballSrp{1.5, 0.01, 1.0};
  // Sunlit, away from both bodies' shadows: P scales with Φ (twice the flux, twice the acceleration, exactly).
  const CartesianState lit{(kEarthEquatorialRadius + 500e3) * s.normalized(), Eigen::Vector3d(0.0, 7600.0, 0.0)};
  const Eigen::Vector3d a1 = ForceModel(epoch0(), c).acceleration_N(t, lit);
  c.solar_flux_W_m2 = 2.0 * kSolarFlux1AU;
  CHECK(ForceModel(epoch0(), c).acceleration_N(t, lit) == 2.0 * a1);
  c.solar_flux_W_m2 = kSolarFlux1AU;
  // 20 000 km behind the Moon on the line from the Sun: inside its umbra (the umbra is ~370 000 km long), far from
  // the Earth's shadow. Lit without moon_shadow, dark with it; the illumination is conical_illumination's.
  const Eigen::Vector3d anti_sun_at_moon = (mo - s).normalized();
  const CartesianState behind_moon{mo + 20000e3 * anti_sun_at_moon, Eigen::Vector3d(0.0, 1000.0, 0.0)};
  CHECK(conical_illumination(behind_moon.r_N, s, Occultor{mo, kMoonRadius}) == 0.0);
  CHECK(ForceModel(epoch0(), c).acceleration_N(t, behind_moon).norm() > 0.0);
  c.moon_shadow = true;
  CHECK(ForceModel(epoch0(), c).acceleration_N(t, behind_moon).norm() == 0.0);
  CHECK(ForceModel(epoch0(), c).acceleration_N(t, lit) == a1);  // the Moon is nowhere near this line of sight
  c.solar_flux_W_m2 = 0.0;
  CHECK_THROWS_WITH(ForceModel(epoch0(), c), Catch::Contains("solar flux"));
}

TEST_CASE("force model: j2 and drag at 500 km on the equator are their closed forms", "[force_model]") {
  const double r = kEarthEquatorialRadius + 500e3;
  const ForceModel j2 = model_of("j2");
  const double mu = j2.central_gm_m3_s2(), R = j2.gravity_field()->radius_m;
  const double v = std::sqrt(mu / r);
  // On the equator of date (J2's axis is the pole of date: earth_orientation.hpp).
  const Eigen::Matrix3d F_to_N = rotation_N_to_F(epoch0()).transpose();
  const CartesianState x{F_to_N * Eigen::Vector3d(0.0, r, 0.0), F_to_N * Eigen::Vector3d(-v, 0.0, 0.0)};
  // On the equator |a_J2| = (3/2) J2 μ R²/r⁴ towards the centre: 1.18e-2 m/s² (2.35e-2 over the poles).
  const Eigen::Vector3d a = j2.acceleration_N(0.0, x);
  const double expected = 1.5 * zonal_j(*j2.gravity_field(), 2) * mu * R * R / std::pow(r, 4);
  CHECK(std::abs(a.norm() / expected - 1.0) < 1e-14);
  CHECK(std::abs(a.normalized().dot(x.r_N.normalized()) + 1.0) < 1e-14);
  // Drag, exponential atmosphere, C_D A/m = 0.022 m²/kg: ½ ρ(500 km) (C_D A/m) (v − ω r)² = 3.9e-7 m/s².
  ForceModelConfig c;
  c.forces = parse_force_list("drag");
  c.drag = DragBody{2.2, 0.01, 1.0};
  c.atmosphere = AtmosphereModel::exponential;
  const double v_rel = v - kEarthRotationRate * r;
  const double drag = 0.5 * exponential_density(500e3) * 0.022 * v_rel * v_rel;
  UNSCOPED_INFO("J2 " << expected << ", drag " << drag << " m/s^2");
  // On N's equator (the atmosphere co-rotates about N's z: its height and ω × r are those of the closed form).
  const CartesianState x_N{Eigen::Vector3d(0.0, r, 0.0), Eigen::Vector3d(-v, 0.0, 0.0)};
  CHECK(std::abs(ForceModel(epoch0(), c).acceleration_N(0.0, x_N).norm() / drag - 1.0) < 1e-12);
}

TEST_CASE("propagate: a re-entry is a ReentryError, never a NaN", "[force_model]") {
  const double mu = 3.986004415e14;
  // Perigee 80 km: below the Harris–Priester floor (100 km) with drag, through the surface without.
  const double rp = kEarthEquatorialRadius + 80e3, ra = kEarthEquatorialRadius + 600e3;
  const CartesianState x0 =
      from_elements(mu, (rp + ra) / 2.0, (ra - rp) / (ra + rp), 0.0, 0.0, 0.0, M_PI);  // at apogee
  try {
    propagate_force_model(model_of("drag"), x0, 0.0, 7200.0);
    FAIL("no re-entry found");
  } catch (const ReentryError& e) {
    CHECK(e.height_m() < 100e3);
    CHECK(e.t_s() > 0.0);
    CHECK_THAT(e.what(), Catch::Matchers::Contains("below the harris-priester atmosphere's floor of 100 km"));
  }
  const double rp2 = kEarthEquatorialRadius - 100e3;
  const CartesianState x1 = from_elements(mu, (rp2 + ra) / 2.0, (ra - rp2) / (ra + rp2), 0.0, 0.0, 0.0, M_PI);
  CHECK_THROWS_AS(propagate_force_model(model_of(""), x1, 0.0, 7200.0), ReentryError);
}

}  // namespace srpctl::astro::force_model_test

namespace srpctl::astro::force_model_test {

TEST_CASE("propagate sun,moon: a GEO's inclination grows by 0.75-0.95 degrees in a year", "[force_model]") {
  // An uncontrolled geostationary orbit started at i = 0: the Sun and the Moon turn its orbit plane towards the
  // ecliptic and the Moon's orbit; the inclination grows by 0.75 to 0.95 °/year, depending on the Moon's node in
  // its 18.6-year cycle (Soop, "Handbook of Geostationary Orbits", 1994, on the inclination perturbation; near the
  // upper end in 2024-25, when the Moon's orbit is inclined most, 28.6°, to the equator). The tolerance is that range.
  const ForceModel m = model_of("sun,moon");
  const double mu = m.central_gm_m3_s2();
  const double a = std::cbrt(mu / (kEarthRotationRate * kEarthRotationRate));
  const CartesianState x0{Eigen::Vector3d(a, 0.0, 0.0), Eigen::Vector3d(0.0, std::sqrt(mu / a), 0.0)};
  const double year = 365.25 * kSecondsPerDay;
  const CartesianState x1 = propagate_force_model(m, x0, 0.0, year);
  const Eigen::Vector3d w = x1.r_N.cross(x1.v_N).normalized();
  const double i = std::acos(w.z());
  const double raan = std::atan2(w.x(), -w.y());
  UNSCOPED_INFO("inclination after one year: " << i / kDeg << " deg, node " << raan / kDeg << " deg");
  // Measured 0.945° at Ω = 89.9°. Direction: the orbit normal turns about the line of the ecliptic's and the Moon's
  // orbit's nodes (the equinox, N's x axis, to within the Moon's 5.1° to the ecliptic), so the node of the tilt is
  // near Ω = 90°; within 10° (the Moon's part swings its direction by less than its 5.1° × its share ~2/3).
  CHECK(i / kDeg > 0.75);
  CHECK(i / kDeg < 0.95);
  CHECK(std::abs(raan / kDeg - 90.0) < 10.0);
}

}  // namespace srpctl::astro::force_model_test
