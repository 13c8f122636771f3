// Orbital elements to the inertial state (srpctl/mission/orbital_elements.hpp) and the mission keys that use it
// (scenario.meco_elements, guidance.target_elements): Vallado's example 2-6 at its published precision and
// against an independent numpy conversion (tests/reference/mission/orbital_elements.py), the energy and angular
// momentum identities, the singular cases (circular, equatorial) as combinations of angles and round trips
// through an inverse conversion, and shipped missions whose Cartesian keys, replaced by the equivalent elements,
// load to the same Mission. The rejected element tables are in mission_errors_test.cpp's table.
#include "srpctl/mission/orbital_elements.hpp"

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpctl/mission/mission.hpp"
#include "srpctl/mission/plant.hpp"
#include "test_support.hpp"

namespace srpctl::mission::test {
namespace {

#include "../../reference/mission/orbital_elements.inc"

constexpr double kElementsMu = 3.986004418e14;  // m^3/s^2
const double kElementsPi = std::acos(-1.0);

double relative_difference(const Eigen::VectorXd& ours, const Eigen::VectorXd& reference) {
  return (ours - reference).norm() / reference.norm();
}

// ---- Vallado, Fundamentals of Astrodynamics and Applications (4th ed.), example 2-6 (COE2RV) ----
// p = 11067.790 km, e = 0.83285, i = 87.87 deg, raan = 227.89 deg, argp = 53.38 deg, nu = 92.335 deg with
// mu = 398600.4418 km^3/s^2 give r = (6525.368, 6861.532, 6449.119) km, v = (4.902279, 5.533140, -1.975710)
// km/s. The example states the semi-latus rectum: a = p / (1 - e^2).

const OrbitalElements kVallado26{11067.790 / (1.0 - 0.83285 * 0.83285), 0.83285, 87.87, 227.89, 53.38, 92.335};
constexpr double kMuKm = 398600.4418;  // km^3/s^2

TEST_CASE("Vallado's example 2-6 is reproduced to the digits the book prints", "[mission][elements]") {
  const InertialState s = state_from_elements(kVallado26, kMuKm);
  const Eigen::Vector3d r_book(6525.368, 6861.532, 6449.119);
  const Eigen::Vector3d v_book(4.902279, 5.533140, -1.975710);
  // Printed to 3 decimals in km and 6 in km/s: half a unit of the last digit.
  CHECK((s.r_m - r_book).cwiseAbs().maxCoeff() <= 0.5e-3);    // measured 3.9e-4 km (0.39 m, in z)
  CHECK((s.v_m_s - v_book).cwiseAbs().maxCoeff() <= 0.5e-6);  // measured 4.3e-7 km/s (in y)
  // In SI units the same, scaled.
  OrbitalElements si = kVallado26;
  si.a_m *= 1e3;
  const InertialState s_si = state_from_elements(si, kMuKm * 1e9);
  CHECK(relative_difference(s_si.r_m, 1e3 * s.r_m) <= 1e-15);
  CHECK(relative_difference(s_si.v_m_s, 1e3 * s.v_m_s) <= 1e-15);
}

TEST_CASE("Vallado's example 2-6 agrees with the independent numpy conversion to rounding", "[mission][elements]") {
  const InertialState s = state_from_elements(kVallado26, kMuKm);
  const Eigen::Vector3d r_ref(kValladoRx_km, kValladoRy_km, kValladoRz_km);
  const Eigen::Vector3d v_ref(kValladoVx_km_s, kValladoVy_km_s, kValladoVz_km_s);
  CHECK(relative_difference(s.r_m, r_ref) <= 1e-14);    // measured 1.4e-16
  CHECK(relative_difference(s.v_m_s, v_ref) <= 1e-14);  // measured 0 (the same doubles)
}

// ---- identities ----

// Elliptical and circular, prograde, polar and retrograde, every quadrant of every angle. Up to e = 0.99: the
// energy computed from a state is v^2/2 - mu/r, two terms up to (1 + e)/(1 - e) times larger than the result,
// so the identity itself loses that factor (2e2 here) to rounding.
std::vector<OrbitalElements> element_sweep() {
  std::vector<OrbitalElements> cases;
  const double eccentricities[] = {0.0, 1e-9, 0.001, 0.3, 0.83285, 0.9, 0.99};
  const double inclinations[] = {0.0, 28.5, 90.0, 98.7, 180.0};
  int k = 0;
  for (double e : eccentricities) {
    for (double i : inclinations) {
      ++k;
      cases.push_back({6878137.0 + 1.0e5 * k, e, i, -300.0 + 37.0 * k, 13.0 * k - 200.0, 359.0 - 29.0 * k});
    }
  }
  return cases;
}

TEST_CASE("every state has the energy -mu/(2a) and the angular momentum sqrt(mu a (1 - e^2))", "[mission][elements]") {
  double worst_energy = 0.0, worst_momentum = 0.0, worst_direction = 0.0;
  for (const OrbitalElements& el : element_sweep()) {
    const InertialState s = state_from_elements(el, kElementsMu);
    const double energy = s.v_m_s.squaredNorm() / 2.0 - kElementsMu / s.r_m.norm();
    const double momentum = s.r_m.cross(s.v_m_s).norm();
    worst_energy = std::max(worst_energy, std::abs(energy / (-kElementsMu / (2.0 * el.a_m)) - 1.0));
    worst_momentum =
        std::max(worst_momentum, std::abs(momentum / std::sqrt(kElementsMu * el.a_m * (1.0 - el.e * el.e)) - 1.0));
    // h is along (sin i sin raan, -sin i cos raan, cos i): the node on the x-y plane at raan, i from +z.
    const double i = el.i_deg * kElementsPi / 180.0;
    const double raan = el.raan_deg * kElementsPi / 180.0;
    const Eigen::Vector3d normal(std::sin(i) * std::sin(raan), -std::sin(i) * std::cos(raan), std::cos(i));
    worst_direction = std::max(worst_direction, (s.r_m.cross(s.v_m_s).normalized() - normal).norm());
  }
  CHECK(worst_energy <= 1e-12);     // measured 7.5e-14 (at e = 0.99)
  CHECK(worst_momentum <= 1e-12);   // measured 1.1e-15
  CHECK(worst_direction <= 1e-14);  // measured 1.8e-15
}

TEST_CASE("the periapsis is at a (1 - e) along the eccentricity direction", "[mission][elements]") {
  for (OrbitalElements el : element_sweep()) {
    el.nu_deg = 0.0;
    const InertialState s = state_from_elements(el, kElementsMu);
    CHECK(s.r_m.norm() == Approx(el.a_m * (1.0 - el.e)).epsilon(4e-15));
    CHECK(std::abs(s.r_m.dot(s.v_m_s)) <= 4e-15 * s.r_m.norm() * s.v_m_s.norm());
  }
}

TEST_CASE("sin_cos_deg is exact at multiples of 90 degrees and agrees with sin and cos elsewhere",
          "[mission][elements]") {
  double s = 0.0, c = 0.0;
  const double exact[][3] = {{0.0, 0.0, 1.0},    {90.0, 1.0, 0.0},    {180.0, 0.0, -1.0}, {270.0, -1.0, 0.0},
                             {-90.0, -1.0, 0.0}, {-180.0, 0.0, -1.0}, {360.0, 0.0, 1.0},  {450.0, 1.0, 0.0}};
  for (const auto& row : exact) {
    sin_cos_deg(row[0], s, c);
    CHECK(s == row[1]);
    CHECK(c == row[2]);
  }
  for (double angle = -360.0; angle <= 360.0; angle += 7.3) {
    sin_cos_deg(angle, s, c);
    CHECK(std::abs(s - std::sin(angle * kElementsPi / 180.0)) <= 4e-15);
    CHECK(std::abs(c - std::cos(angle * kElementsPi / 180.0)) <= 4e-15);
  }
}

// ---- the singular cases ----

// Vallado's RV2COE (algorithm 9) for ellipses, independent of the forward code; its conventions for the
// singular cases are those of orbital_elements.hpp: equatorial orbits get raan = 0 and argp measured from +x
// in the direction of motion, circular ones argp = 0 and nu measured from the node (or +x).
OrbitalElements elements_from_state(const InertialState& s, double mu) {
  const Eigen::Vector3d& r = s.r_m;
  const Eigen::Vector3d& v = s.v_m_s;
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d node = Eigen::Vector3d::UnitZ().cross(h);
  const Eigen::Vector3d ecc = ((v.squaredNorm() - mu / r.norm()) * r - r.dot(v) * v) / mu;
  const double degrees = 180.0 / kElementsPi;
  const auto angle = [&h, degrees](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const double a = std::atan2(from.cross(to).dot(h.normalized()), from.dot(to)) * degrees;
    return a < 0.0 ? a + 360.0 : a;
  };
  OrbitalElements el;
  el.a_m = 1.0 / (2.0 / r.norm() - v.squaredNorm() / mu);
  el.e = ecc.norm();
  el.i_deg = std::acos(std::max(-1.0, std::min(1.0, h.z() / h.norm()))) * degrees;
  const bool equatorial = node.norm() <= 1e-12 * h.norm();
  const bool circular = el.e <= 1e-12;
  const Eigen::Vector3d first = equatorial ? Eigen::Vector3d::UnitX() : node;  // where argp (or u) counts from
  if (equatorial) {
    el.i_deg = h.z() > 0.0 ? 0.0 : 180.0;
    el.raan_deg = 0.0;
  } else {
    el.raan_deg = std::atan2(node.y(), node.x()) * degrees;
    if (el.raan_deg < 0.0) el.raan_deg += 360.0;
  }
  el.argp_deg = circular ? 0.0 : angle(first, ecc);
  el.nu_deg = circular ? angle(first, r) : angle(ecc, r);
  return el;
}

void check_same_state(const InertialState& a, const InertialState& b, double tolerance) {
  CHECK(relative_difference(a.r_m, b.r_m) <= tolerance);
  CHECK(relative_difference(a.v_m_s, b.v_m_s) <= tolerance);
}

TEST_CASE("a general orbit's elements come back through RV2COE", "[mission][elements]") {
  const OrbitalElements el{7.2e6, 0.2, 51.6, 40.0, 130.0, 250.0};
  const OrbitalElements back = elements_from_state(state_from_elements(el, kElementsMu), kElementsMu);
  CHECK(back.a_m == Approx(el.a_m).epsilon(1e-13));
  CHECK(back.e == Approx(el.e).epsilon(1e-13));
  CHECK(back.i_deg == Approx(el.i_deg).epsilon(1e-13));
  CHECK(back.raan_deg == Approx(el.raan_deg).epsilon(1e-13));
  CHECK(back.argp_deg == Approx(el.argp_deg).epsilon(1e-12));
  CHECK(back.nu_deg == Approx(el.nu_deg).epsilon(1e-12));
}

TEST_CASE("circular orbits depend on the argument of latitude argp + nu alone", "[mission][elements]") {
  const OrbitalElements split{7.0e6, 0.0, 51.6, 40.0, 30.0, 100.0};
  const OrbitalElements vallado{7.0e6, 0.0, 51.6, 40.0, 0.0, 130.0};  // Vallado's case: omega = 0, nu = u
  check_same_state(state_from_elements(split, kElementsMu), state_from_elements(vallado, kElementsMu), 1e-15);
  // Round trip: the state's elements by RV2COE are Vallado's, and give the state back.
  const InertialState s = state_from_elements(split, kElementsMu);
  const OrbitalElements back = elements_from_state(s, kElementsMu);
  CHECK(back.argp_deg == 0.0);
  CHECK(back.nu_deg == Approx(130.0).epsilon(1e-13));
  CHECK(back.raan_deg == Approx(40.0).epsilon(1e-13));
  check_same_state(state_from_elements(back, kElementsMu), s, 1e-14);
}

TEST_CASE("equatorial orbits depend on raan + argp (prograde) or raan - argp (retrograde) alone",
          "[mission][elements]") {
  const OrbitalElements prograde{8.0e6, 0.3, 0.0, 50.0, 70.0, 200.0};
  // Vallado's case: raan = 0, argp = the true longitude of periapsis.
  const OrbitalElements prograde_vallado{8.0e6, 0.3, 0.0, 0.0, 120.0, 200.0};
  check_same_state(state_from_elements(prograde, kElementsMu), state_from_elements(prograde_vallado, kElementsMu),
                   1e-15);
  const OrbitalElements retrograde{8.0e6, 0.3, 180.0, 50.0, 70.0, 200.0};
  const OrbitalElements retrograde_zero_raan{8.0e6, 0.3, 180.0, 0.0, 20.0, 200.0};  // raan - argp = -20
  check_same_state(state_from_elements(retrograde, kElementsMu), state_from_elements(retrograde_zero_raan, kElementsMu),
                   1e-15);
  for (const OrbitalElements& el : {prograde_vallado, retrograde_zero_raan}) {
    const InertialState s = state_from_elements(el, kElementsMu);
    CHECK(s.r_m.z() == 0.0);  // exactly: sin 0 and sin 180 are exact zeros
    CHECK(s.v_m_s.z() == 0.0);
    const OrbitalElements back = elements_from_state(s, kElementsMu);
    CHECK(back.i_deg == el.i_deg);
    CHECK(back.raan_deg == 0.0);
    CHECK(back.argp_deg == Approx(el.argp_deg).epsilon(1e-12));
    CHECK(back.nu_deg == Approx(el.nu_deg).epsilon(1e-12));
    check_same_state(state_from_elements(back, kElementsMu), s, 1e-14);
  }
  // Retrograde: the motion is clockwise about +z, and argp is counted clockwise from +x.
  const InertialState at_periapsis = state_from_elements({8.0e6, 0.3, 180.0, 0.0, 90.0, 0.0}, kElementsMu);
  CHECK(at_periapsis.r_m.x() == Approx(0.0).margin(1e-9 * 8.0e6));
  CHECK(at_periapsis.r_m.y() == Approx(-8.0e6 * 0.7).epsilon(1e-15));
  CHECK(at_periapsis.r_m.cross(at_periapsis.v_m_s).z() < 0.0);
}

TEST_CASE("circular equatorial orbits depend on the true longitude alone", "[mission][elements]") {
  const OrbitalElements split{6878137.0, 0.0, 0.0, 10.0, 20.0, 84.15};
  const OrbitalElements vallado{6878137.0, 0.0, 0.0, 0.0, 0.0, 114.15};  // lambda_true in nu
  check_same_state(state_from_elements(split, kElementsMu), state_from_elements(vallado, kElementsMu), 1e-15);
  const InertialState s = state_from_elements(vallado, kElementsMu);
  const OrbitalElements back = elements_from_state(s, kElementsMu);
  CHECK(back.nu_deg == Approx(114.15).epsilon(1e-13));
  check_same_state(state_from_elements(back, kElementsMu), s, 1e-14);
}

TEST_CASE("state_from_elements refuses what it cannot convert", "[mission][elements]") {
  const OrbitalElements good{7.0e6, 0.1, 10.0, 20.0, 30.0, 40.0};
  auto with = [&good](auto change) {
    OrbitalElements el = good;
    change(el);
    return el;
  };
  CHECK_THROWS_AS(state_from_elements(with([](OrbitalElements& el) { el.e = 1.0; }), kElementsMu),
                  std::invalid_argument);
  CHECK_THROWS_AS(state_from_elements(with([](OrbitalElements& el) { el.e = -0.1; }), kElementsMu),
                  std::invalid_argument);
  CHECK_THROWS_AS(state_from_elements(with([](OrbitalElements& el) { el.a_m = 0.0; }), kElementsMu),
                  std::invalid_argument);
  CHECK_THROWS_AS(state_from_elements(with([](OrbitalElements& el) { el.i_deg = 181.0; }), kElementsMu),
                  std::invalid_argument);
  CHECK_THROWS_AS(state_from_elements(with([](OrbitalElements& el) { el.nu_deg = std::nan(""); }), kElementsMu),
                  std::invalid_argument);
  CHECK_THROWS_AS(state_from_elements(good, -1.0), std::invalid_argument);
  const auto overflowing = with([](OrbitalElements& el) {
    el.a_m = 1e308;
    el.e = 0.9;
    el.nu_deg = 180.0;  // |r| = a (1 + e) overflows
  });
  CHECK_THROWS_AS(state_from_elements(overflowing, kElementsMu), std::invalid_argument);
}

// ---- the mission keys ----

std::string read_mission_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  REQUIRE(in.good());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

const std::filesystem::path kShippedMissions = SRPCTL_MISSIONS_DIR;

// A number as a TOML literal that reads back as the same double.
std::string toml_literal(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  std::string text = out.str();
  if (text.find_first_of(".en") == std::string::npos) text += ".0";
  return text;
}

std::string elements_table(double a, double e, double i, double raan, double argp, double nu) {
  return "{ a = " + toml_literal(a) + ", e = " + toml_literal(e) + ", i = " + toml_literal(i) +
         ", raan = " + toml_literal(raan) + ", argp = " + toml_literal(argp) + ", nu = " + toml_literal(nu) + " }";
}

// The fields the two forms can make differ, to `tolerance` relative; every other field of a mission that
// differs only in those keys is read from the same text.
void check_same_mission(const Mission& ours, const Mission& reference, double tolerance) {
  CHECK(ours.mission.name == reference.mission.name);
  CHECK(ours.dimensions.states == reference.dimensions.states);
  CHECK(relative_difference(ours.scenario.meco_position_m, reference.scenario.meco_position_m) <= tolerance);
  REQUIRE(ours.scenario.meco_velocity_m_s.has_value() == reference.scenario.meco_velocity_m_s.has_value());
  if (reference.scenario.meco_velocity_m_s) {
    CHECK(relative_difference(*ours.scenario.meco_velocity_m_s, *reference.scenario.meco_velocity_m_s) <= tolerance);
  }
  CHECK(ours.scenario.injection_position_error_m == reference.scenario.injection_position_error_m);
  CHECK(ours.scenario.injection_velocity_error_m_s == reference.scenario.injection_velocity_error_m_s);
  CHECK(ours.scenario.horizon_s == reference.scenario.horizon_s);
  REQUIRE(ours.guidance.has_value());
  CHECK(relative_difference(ours.guidance->target_position_m, reference.guidance->target_position_m) <= tolerance);
  CHECK(ours.guidance->time_of_flight_s == reference.guidance->time_of_flight_s);
  CHECK(ours.guidance->revolutions == reference.guidance->revolutions);
  // The plant is linearized at the MECO position.
  const Eigen::MatrixXd A = build_plant(ours).A;
  const Eigen::MatrixXd A_reference = build_plant(reference).A;
  CHECK((A - A_reference).norm() <= tolerance * A_reference.norm());
}

TEST_CASE("paper.toml with its planar, retrograde MECO state as elements is the same mission", "[mission][elements]") {
  const std::string original = read_mission_text(kShippedMissions / "paper.toml");
  std::string text = replace(original, "meco_position = [4292.87e3, 8924.17e3]",
                             "meco_elements = " + elements_table(kPaperA_m, kPaperE, kPaperI_deg, kPaperRaan_deg,
                                                                 kPaperArgp_deg, kPaperNu_deg));
  text = replace(text, "meco_velocity = [7800.0, 0.0]", "");
  CHECK(kPaperI_deg == 180.0);  // h along -z: the paper's MECO velocity turns clockwise
  const Mission reference = load_text(original);
  const Mission ours = load_text(text);
  check_same_mission(ours, reference, 1e-9);
  CHECK(relative_difference(ours.scenario.meco_position_m, reference.scenario.meco_position_m) <= 1e-14);
  CHECK(relative_difference(*ours.scenario.meco_velocity_m_s, *reference.scenario.meco_velocity_m_s) <= 1e-14);
}

TEST_CASE("leo-cubesat.toml with its target as the elements of an inclined circular orbit is the same mission",
          "[mission][elements]") {
  const std::string original = read_mission_text(kShippedMissions / "leo-cubesat.toml");
  const std::string text =
      replace(original, "target_position = [-2813918.0, 3899126.0, 4919472.0]",
              "target_elements = " + elements_table(kLeoTargetA_m, kLeoTargetE, kLeoTargetI_deg, kLeoTargetRaan_deg,
                                                    kLeoTargetArgp_deg, kLeoTargetNu_deg));
  CHECK(kLeoTargetI_deg == Approx(51.6).margin(1e-4));  // the mission's plane, rounded to 1 m
  const Mission reference = load_text(original);
  const Mission ours = load_text(text);
  check_same_mission(ours, reference, 1e-9);
  CHECK(relative_difference(ours.guidance->target_position_m, reference.guidance->target_position_m) <= 1e-14);
}

TEST_CASE("srp-drift-24h.toml's hand-computed target is the circular orbit's nu = n tof", "[mission][elements]") {
  const std::string original = read_mission_text(kShippedMissions / "srp-drift-24h.toml");
  const double a = 6878137.0;
  const double nu_deg =
      std::sqrt(kElementsMu / (a * a * a)) * 1800.0 * 180.0 / kElementsPi;  // the comment's recipe, here
  CHECK(nu_deg == Approx(kDriftTargetNu_deg).epsilon(1e-15));
  const std::string text = replace(original, "target_position = [-2813509.0941928364, 6276379.144671169, 0.0]",
                                   "target_elements = " + elements_table(a, 0.0, 0.0, 0.0, 0.0, nu_deg));
  const Mission reference = load_text(original);
  const Mission ours = load_text(text);
  check_same_mission(ours, reference, 1e-9);
  CHECK(relative_difference(ours.guidance->target_position_m, reference.guidance->target_position_m) <= 1e-14);
  CHECK(ours.guidance->target_position_m.z() == 0.0);
}

TEST_CASE("3D MECO elements give the position and the velocity, in either TOML form", "[mission][elements]") {
  const std::string original = read_mission_text(kShippedMissions / "leo-cubesat.toml");
  const double a = 6878137.0;
  const double i = 51.6 * kElementsPi / 180.0;
  const double speed = std::sqrt(kElementsMu / a);
  const std::string cartesian =
      replace(original, "meco_position = [6878137.0, 0.0, 0.0]",
              "meco_position = [6878137.0, 0.0, 0.0]\nmeco_velocity = [0.0, " + toml_literal(speed * std::cos(i)) +
                  ", " + toml_literal(speed * std::sin(i)) + "]");
  const std::string inline_table = replace(original, "meco_position = [6878137.0, 0.0, 0.0]",
                                           "meco_elements = " + elements_table(a, 0.0, 51.6, 0.0, 0.0, 0.0));
  const Mission reference = load_text(cartesian);
  check_same_mission(load_text(inline_table), reference, 1e-9);
  // [scenario.meco_elements] as a sub-table: the same TOML table, after the [scenario] keys.
  const std::string sub_table =
      replace(original, "meco_position = [6878137.0, 0.0, 0.0]", "") +
      "\n[scenario.meco_elements]\na = 6878137.0\ne = 0.0\ni = 51.6\nraan = 0.0\nargp = 0.0\nnu = 0.0\n";
  const Mission from_sub_table = load_text(sub_table);
  check_same_mission(from_sub_table, reference, 1e-9);
  CHECK(relative_difference(*from_sub_table.scenario.meco_velocity_m_s, *reference.scenario.meco_velocity_m_s) <=
        1e-15);
}

TEST_CASE("planar MECO elements give the x and y of the orbit in the x-y plane", "[mission][elements]") {
  // The minimal mission's MECO point (7000 km on +x) on a prograde circular orbit: v = (0, sqrt(mu/a)).
  const std::string text =
      replace(M, "meco_position = [7.0e6, 0.0]", "meco_elements = " + elements_table(7.0e6, 0.0, 0.0, 0.0, 0.0, 0.0));
  const Mission m = load_text(text);
  REQUIRE(m.scenario.meco_position_m.size() == 2);
  CHECK(m.scenario.meco_position_m == (Eigen::VectorXd(2) << 7.0e6, 0.0).finished());
  REQUIRE(m.scenario.meco_velocity_m_s.has_value());
  CHECK((*m.scenario.meco_velocity_m_s)(0) == 0.0);
  CHECK((*m.scenario.meco_velocity_m_s)(1) == Approx(std::sqrt(3.986004418e14 / 7.0e6)).epsilon(1e-15));
  // Retrograde: the same point, the velocity reversed.
  const Mission retro = load_text(replace(M, "meco_position = [7.0e6, 0.0]",
                                          "meco_elements = " + elements_table(7.0e6, 0.0, 180.0, 0.0, 0.0, 0.0)));
  CHECK(retro.scenario.meco_position_m == m.scenario.meco_position_m);
  CHECK(*retro.scenario.meco_velocity_m_s == -*m.scenario.meco_velocity_m_s);
}

TEST_CASE("the elements use the mission's mu", "[mission][elements]") {
  const std::string elements = "meco_elements = " + elements_table(7.0e6, 0.0, 0.0, 0.0, 0.0, 0.0);
  const Mission m = load_text(replace(replace(M, "meco_position = [7.0e6, 0.0]", elements), "name = \"minimal\"",
                                      "name = \"minimal\"\nmu = 1.0e14"));
  CHECK((*m.scenario.meco_velocity_m_s)(1) == Approx(std::sqrt(1.0e14 / 7.0e6)).epsilon(1e-15));
}

}  // namespace
}  // namespace srpctl::mission::test
