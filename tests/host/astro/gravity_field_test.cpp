// The spherical-harmonic gravity field (gravity_field.hpp) against: the explicit, non-recursive Legendre sums of
// tests/reference/astro/make_gravity_reference.py (mpmath, 50 digits), the numerical gradient of its own potential,
// the closed-form J2 acceleration, and every error of the coefficient file reader.
#include "srpctl/astro/gravity_field.hpp"

#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "force_model_util.hpp"
#include "gravity_reference.inc"
#include "srpctl/astro/state.hpp"
#include "test_util.hpp"

namespace {
using namespace srpctl::astro;
using srpctl::astro::test::rel;
using srpctl::astro::test::vec;

const std::string kFile = srpctl::astro::test::gravity_file();

const GravityField& ggm03s() {
  static const GravityField f = read_gravity_field(kFile, 20, 20);
  return f;
}

// A position at altitude h above R (or at radius r), geodetic-free: spherical latitude/longitude in degrees.
Eigen::Vector3d spherical(double r_m, double lat_deg, double lon_deg) {
  const double phi = lat_deg * M_PI / 180.0, lam = lon_deg * M_PI / 180.0;
  return r_m * Eigen::Vector3d(std::cos(phi) * std::cos(lam), std::cos(phi) * std::sin(lam), std::sin(phi));
}

// Central differences of U along x, y, z with step h.
Eigen::Vector3d numerical_gradient(const GravityField& f, const Eigen::Vector3d& r, int n, int m, double h,
                                   GravityTerms terms) {
  Eigen::Vector3d g;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[i] = h;
    g[i] = (gravity_potential(f, r + d, n, m, terms) - gravity_potential(f, r - d, n, m, terms)) / (2.0 * h);
  }
  return g;
}

std::vector<Eigen::Vector3d> gradient_points() {
  const double R = ggm03s().radius_m;
  return {spherical(R + 400e3, 37.3, -122.1),   spherical(R + 700e3, 89.999, 10.0),
          Eigen::Vector3d(0.0, 0.0, R + 800e3), Eigen::Vector3d(0.0, 0.0, -(R + 300e3)),
          spherical(R + 500e3, -89.99, -135.0), spherical(R + 250e3, 0.0, 0.0),
          spherical(26560e3, -20.0, 170.0),     spherical(42164e3, 0.05, 75.0)};
}

}  // namespace

TEST_CASE("GGM03S degree 20 reads with its header and the J_n of the reference script", "[gravity]") {
  const GravityField& f = ggm03s();
  CHECK(f.radius_m == 6378136.3);
  CHECK(f.gm_m3_s2 == 3.986004415e14);
  CHECK(f.degree == 20);
  CHECK(f.order == 20);
  CHECK(f.C(0, 0) == 1.0);
  CHECK(f.C(2, 0) == -4.841692638330e-04);
  CHECK(f.S(2, 2) == -1.400296540441e-06);
  CHECK(f.C(20, 20) == 3.732639233911e-09);
  CHECK(f.S(20, 19) == 1.092201734179e-08);
  // J_n = −sqrt(2n + 1) C̄_n0 against the script's own parse of the file (one rounding each: 1e-15 relative).
  for (int n = 2; n <= 6; ++n) CHECK(zonal_j(f, n) == Approx(gravity_ref::kJ[n - 2]).epsilon(1e-15));
  // Against another model's published value: EGM96 (Lemoine et al. 1998) C̄20 = −4.84165371736e-4, J2 = 1.0826267e-3;
  // the two models' J2 differ by 8.0e-6 relative: 2e-5 relative.
  CHECK(zonal_j(f, 2) == Approx(std::sqrt(5.0) * 4.84165371736e-4).epsilon(2e-5));
  // A partial read keeps the coefficients below its degree and order only.
  const GravityField g = read_gravity_field(kFile, 8, 4);
  CHECK(g.C(8, 4) == f.C(8, 4));
  CHECK(g.degree == 8);
  CHECK(g.order == 4);
  CHECK_THROWS_AS(zonal_j(g, 9), AstroError);
}

TEST_CASE("Gravity U and a equal the explicit Legendre sums of the reference script (mpmath)", "[gravity]") {
  // Stated tolerances: U and a of all degrees 1e-15 relative, the n >= 2 part (1e-3 of the central term at LEO,
  // 1e-5 at GEO) 1e-14 relative to its own size.
  double worst_u = 0.0, worst_a = 0.0, worst_unc = 0.0, worst_anc = 0.0;
  for (const auto& c : gravity_ref::kCases) {
    INFO(c.name);
    const Eigen::Vector3d r = vec(c.r);
    const GravityField& f = ggm03s();
    const double u = gravity_potential(f, r, c.degree, c.order);
    const double unc = gravity_potential(f, r, c.degree, c.order, GravityTerms::non_central);
    const Eigen::Vector3d a = gravity_acceleration(f, r, c.degree, c.order);
    const Eigen::Vector3d anc = gravity_acceleration(f, r, c.degree, c.order, GravityTerms::non_central);
    const double eu = std::abs(u - c.u) / std::abs(c.u), eunc = std::abs(unc - c.u_nc) / std::abs(c.u_nc);
    const double ea = rel(a, vec(c.a)), eanc = rel(anc, vec(c.a_nc));
    CHECK(eu <= 1e-15);
    CHECK(ea <= 1e-15);
    CHECK(eunc <= 1e-14);
    CHECK(eanc <= 1e-14);
    worst_u = std::max(worst_u, eu);
    worst_a = std::max(worst_a, ea);
    worst_unc = std::max(worst_unc, eunc);
    worst_anc = std::max(worst_anc, eanc);
  }
  WARN("reference agreement (relative): U " << worst_u << ", a " << worst_a << ", U(n>=2) " << worst_unc << ", a(n>=2) "
                                            << worst_anc);
}

TEST_CASE("Gravity acceleration is the numerical gradient of the potential, degree and order 20", "[gravity]") {
  // Central differences, step h = 1.5e-6 r (10 m at LEO, 63 m at GEO), of U of degrees 2..20 (the central GM/r
  // would only add its rounding). Error ≈ h²/6 |U'''| + ε_U/h: at LEO the J2 term gives |U'''| ≈ 60 U_2/r³ ≈ 1e-14
  // m²/s² per m³, so 1.5e-13 m/s², and U_nc ≈ 5e4 m²/s² evaluated to ≈ 1e-16 relative gives 5e-13 m/s² of rounding:
  // ≈ 1e-10 of |a| ≈ 1e-2 m/s²; at GEO ≈ 3e-11 of 8e-6 m/s². Tolerance 2e-9 relative to |a(n >= 2)|.
  // The degrees 3..20 alone (a(20, 20) − a(2, 0)), 1e-2 of that at LEO, share the same absolute error: 2e-7.
  const GravityField& f = ggm03s();
  double worst = 0.0, worst_high = 0.0;
  for (const Eigen::Vector3d& r : gradient_points()) {
    INFO("r_F = " << r.transpose());
    const double h = 1.5e-6 * r.norm();
    const Eigen::Vector3d a = gravity_acceleration(f, r, 20, 20, GravityTerms::non_central);
    const Eigen::Vector3d g = numerical_gradient(f, r, 20, 20, h, GravityTerms::non_central);
    const double e = rel(g, a);
    CHECK(e <= 2e-9);
    worst = std::max(worst, e);
    const Eigen::Vector3d a_high = a - gravity_acceleration(f, r, 2, 0, GravityTerms::non_central);
    const Eigen::Vector3d g_high = g - numerical_gradient(f, r, 2, 0, h, GravityTerms::non_central);
    const double e_high = rel(g_high, a_high);
    CHECK(e_high <= 2e-7);
    worst_high = std::max(worst_high, e_high);
    // A lower degree and order through the same code: degree 10, order 5.
    CHECK(rel(numerical_gradient(f, r, 10, 5, h, GravityTerms::non_central),
              gravity_acceleration(f, r, 10, 5, GravityTerms::non_central)) <= 2e-9);
  }
  WARN("gradient check (relative): degrees 2..20 " << worst << ", degrees 3..20 " << worst_high);
}

TEST_CASE("Gravity of degree 0 is GM/r and -GM r/r^3", "[gravity]") {
  const GravityField& f = ggm03s();
  const Eigen::Vector3d r(-4.1e6, 5.3e6, 2.2e6);
  CHECK(gravity_potential(f, r, 0, 0) == Approx(f.gm_m3_s2 / r.norm()).epsilon(1e-15));
  const Eigen::Vector3d kepler = -f.gm_m3_s2 / std::pow(r.norm(), 3) * r;
  CHECK(rel(gravity_acceleration(f, r, 0, 0), kepler) <= 1e-15);
  // Degrees 0 and 1 of the file: C̄_10 = C̄_11 = S̄_11 = 0 (centre of mass at the origin).
  CHECK(rel(gravity_acceleration(f, r, 1, 1), kepler) <= 1e-15);
  CHECK(gravity_potential(f, r, 1, 1, GravityTerms::non_central) == 0.0);
}

TEST_CASE("Gravity J2 alone (degree 2, order 0) equals the closed-form J2 acceleration", "[gravity]") {
  // Tolerance 2e-15 relative (a few roundings of each side); measured in the WARN below.
  const GravityField& f = ggm03s();
  const double j2 = zonal_j(f, 2);
  double worst = 0.0, worst_u = 0.0;
  std::vector<Eigen::Vector3d> points = gradient_points();
  points.push_back(Eigen::Vector3d(7.0e6, -1.0e6, 3.0e5));
  points.push_back(Eigen::Vector3d(1e-3, 0.0, 6.9e6));
  for (const Eigen::Vector3d& r : points) {
    INFO("r_F = " << r.transpose());
    const Eigen::Vector3d a = gravity_acceleration(f, r, 2, 0, GravityTerms::non_central);
    const Eigen::Vector3d closed = j2_acceleration(f.gm_m3_s2, f.radius_m, j2, r);
    const double e = rel(a, closed);
    CHECK(e <= 2e-15);
    worst = std::max(worst, e);
    // The potential of J2 alone: −(GM/r) J2 (R/r)² (3 sin²φ − 1)/2.
    const double s = r.z() / r.norm(), q = f.radius_m / r.norm();
    const double u2 = -f.gm_m3_s2 / r.norm() * j2 * q * q * (3.0 * s * s - 1.0) / 2.0;
    // (3 sin²φ − 1) cancels to 0.1 near |φ| = 35°: 1e-14 relative.
    const double eu = std::abs(gravity_potential(f, r, 2, 0, GravityTerms::non_central) - u2) / std::abs(u2);
    CHECK(eu <= 1e-14);
    worst_u = std::max(worst_u, eu);
  }
  WARN("J2 recursion against closed form (relative): a " << worst << ", U " << worst_u);
}

TEST_CASE("Gravity rejects requests outside the field", "[gravity]") {
  const GravityField& f = ggm03s();
  const Eigen::Vector3d r(7e6, 0.0, 0.0);
  CHECK_THROWS_AS(gravity_acceleration(f, r, 21, 0), AstroError);
  CHECK_THROWS_AS(gravity_acceleration(f, r, 4, 5), AstroError);
  CHECK_THROWS_AS(gravity_potential(f, Eigen::Vector3d::Zero(), 4, 4), AstroError);
  CHECK_THROWS_AS(gravity_potential(f, Eigen::Vector3d(NAN, 0, 0), 4, 4), AstroError);
  const GravityField g = read_gravity_field(kFile, 8, 4);
  CHECK_THROWS_WITH(gravity_acceleration(g, r, 8, 5), Catch::Contains("order <= 4"));
  // A field of degree 21 (here: GM/r plus zeros) is evaluated to kGravityMaxDegree = 20 at most, the fixed capacity
  // of the V, W tables.
  GravityField big;
  big.radius_m = f.radius_m;
  big.gm_m3_s2 = f.gm_m3_s2;
  big.degree = big.order = 21;
  big.c.assign(GravityField::index(21, 21) + 1, 0.0);
  big.s.assign(big.c.size(), 0.0);
  big.c[0] = 1.0;
  CHECK_THROWS_WITH(gravity_acceleration(big, r, 21, 21), Catch::Contains("expected degree <= 20"));
  CHECK_THROWS_WITH(gravity_potential(big, r, 21, 0), Catch::Contains("expected degree <= 20"));
  CHECK(std::abs(gravity_acceleration(big, r, 20, 20).x() / (-f.gm_m3_s2 / (r.x() * r.x())) - 1.0) < 1e-14);
}

namespace {

// The committed file's lines, to edit into bad files in a fresh temporary folder.
struct BadFiles {
  std::filesystem::path dir;
  std::vector<std::string> lines;
  BadFiles() {
    dir = std::filesystem::temp_directory_path() / ("srpctl_gravity_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ifstream in(kFile);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  ~BadFiles() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  // Line number (1-based) of coefficient (n, m) in the committed file.
  int line_of(int n, int m) const {
    for (std::size_t i = 0; i < lines.size(); ++i) {
      std::istringstream s(lines[i]);
      int a = -1, b = -1;
      char comma = 0;
      if (lines[i][0] != '#' && (s >> a >> comma >> b) && a == n && b == m &&
          lines[i].find("E+07") == std::string::npos)
        return static_cast<int>(i) + 1;
    }
    return 0;
  }
  std::string write(const std::string& name, const std::vector<std::string>& ls, bool final_newline = true) const {
    const std::string p = (dir / name).string();
    std::ofstream out(p, std::ios::binary);
    for (std::size_t i = 0; i < ls.size(); ++i) out << ls[i] << (i + 1 < ls.size() || final_newline ? "\n" : "");
    return p;
  }
};

std::string at(const std::string& path, int line) { return path + ":" + std::to_string(line) + ": "; }

}  // namespace

TEST_CASE("Gravity file errors name the file, the line, what is wrong and what is expected", "[gravity]") {
  using Catch::Contains;
  using Catch::StartsWith;
  BadFiles b;
  const int header = 4;  // the committed file's header line
  REQUIRE(b.line_of(3, 1) > header);
  const int end = static_cast<int>(b.lines.size());

  SECTION("missing file") {
    const std::string p = (b.dir / "absent.txt").string();
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20), StartsWith(p + ": cannot open") && Contains("expected"));
  }
  SECTION("malformed line: a field that is not a number") {
    std::vector<std::string> ls = b.lines;
    const int k = b.line_of(3, 1);
    ls[static_cast<std::size_t>(k - 1)] =
        "    3,    1,  2.03O466388182E-06,  2.482080433653E-07,  4.51040E-12,  4.51870E-12";
    const std::string p = b.write("letter.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, k) + "malformed line: C_nm '2.03O466388182E-06' is not a number; expected"));
  }
  SECTION("malformed line: too few fields") {
    std::vector<std::string> ls = b.lines;
    const int k = b.line_of(5, 2);
    ls[static_cast<std::size_t>(k - 1)] = "    5,    2,  1.0E-07,  2.0E-07";
    const std::string p = b.write("short.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, k) + "malformed line (4 fields where 6 belong); expected 'n, m, C_nm"));
  }
  SECTION("malformed header") {
    std::vector<std::string> ls = b.lines;
    ls[header - 1] = "0.6378136300E+07, 0.3986004415E+15, 180, 180, 1";
    const std::string p = b.write("header.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, header) + "malformed line (5 fields where 8 belong); expected the header"));
  }
  SECTION("a missing (n, m) below the requested degree and order") {
    std::vector<std::string> ls = b.lines;
    ls.erase(ls.begin() + (b.line_of(5, 3) - 1));
    const std::string p = b.write("missing.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, end - 1) + "missing coefficient (n, m) = (5, 3)") && Contains("expected every"));
    CHECK_NOTHROW(read_gravity_field(p, 4, 4));   // below the gap
    CHECK_NOTHROW(read_gravity_field(p, 20, 2));  // m = 3 not requested
  }
  SECTION("a duplicate (n, m)") {
    std::vector<std::string> ls = b.lines;
    const int first = b.line_of(3, 1);
    ls.push_back(ls[static_cast<std::size_t>(first - 1)]);
    const std::string p = b.write("duplicate.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, end + 1) + "duplicate coefficient (n, m) = (3, 1), first given on line " +
                                 std::to_string(first) + "; expected each (n, m) once"));
  }
  SECTION("n or m out of range") {
    std::vector<std::string> ls = b.lines;
    ls.push_back("    3,    4,  1.0E-07,  2.0E-07,  0.0,  0.0");
    const std::string p = b.write("m_above_n.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, end + 1) + "(n, m) = (3, 4) out of range; expected 0 <= m <= n <= 180"));
    ls.back() = "  181,    0,  1.0E-07,  0.0,  0.0,  0.0";
    const std::string q = b.write("n_above_header.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(q, 20, 20), StartsWith(at(q, end + 1) + "(n, m) = (181, 0) out of range"));
    ls.back() = "   -1,    0,  1.0E-07,  0.0,  0.0,  0.0";
    const std::string s = b.write("negative.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(s, 20, 20), StartsWith(at(s, end + 1) + "(n, m) = (-1, 0) out of range"));
    ls.back() = "  2.5,    0,  1.0E-07,  0.0,  0.0,  0.0";
    const std::string w = b.write("fraction.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(w, 20, 20), StartsWith(at(w, end + 1) + "n is 2.5; expected"));
  }
  SECTION("a degree or order requested above the file's") {
    CHECK_THROWS_WITH(read_gravity_field(kFile, 21, 0),
                      StartsWith(at(kFile, end) + "degree 21 requested but the file's coefficients end at degree "
                                                  "20; expected degree <= 20"));
    CHECK_THROWS_WITH(read_gravity_field(kFile, 4, 5), Contains("expected 0 <= order <= degree"));
    std::vector<std::string> ls = b.lines;
    ls[header - 1] = "0.6378136300E+07, 0.3986004415E+15, 7.2921150E-5, 180, 10, 1, 0.0, 0.0";
    std::vector<std::string> kept;
    for (std::size_t i = 0; i < ls.size(); ++i) {
      std::istringstream s(ls[i]);
      int n = -1, m = -1;
      char comma = 0;
      if (i + 1 > static_cast<std::size_t>(header) && (s >> n >> comma >> m) && m > 10) continue;
      kept.push_back(ls[i]);
    }
    const std::string p = b.write("order10.txt", kept);
    CHECK_NOTHROW(read_gravity_field(p, 20, 10));
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 11),
                      StartsWith(p + ":") && Contains("order 11 requested but the file's max order is 10"));
  }
  SECTION("a normalized flag other than 1") {
    std::vector<std::string> ls = b.lines;
    ls[header - 1] = "0.6378136300E+07, 0.3986004415E+15, 7.2921150E-5, 180, 180, 0, 0.0, 0.0";
    const std::string p = b.write("unnormalized.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, header) + "normalized flag is 0; expected 1 (fully normalized coefficients, "
                                                 "the only kind supported"));
  }
  SECTION("non-finite numbers") {
    std::vector<std::string> ls = b.lines;
    const int k = b.line_of(7, 7);
    ls[static_cast<std::size_t>(k - 1)] = "    7,    7,  nan,  0.0,  0.0,  0.0";
    const std::string p = b.write("nan.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20), StartsWith(at(p, k) + "C_nm is nan; expected a finite number"));
    ls[static_cast<std::size_t>(k - 1)] = "    7,    7,  1e-7,  -inf,  0.0,  0.0";
    const std::string q = b.write("inf.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(q, 20, 20), StartsWith(at(q, k) + "S_nm is -inf; expected a finite number"));
    ls[static_cast<std::size_t>(k - 1)] = "    7,    7,  1e-7,  1e999,  0.0,  0.0";
    const std::string w = b.write("overflow.txt", ls);
    CHECK_THROWS_WITH(read_gravity_field(w, 20, 20), StartsWith(at(w, k) + "S_nm is 1e999; expected a finite number"));
  }
  SECTION("a truncated file") {
    // Cut within a line, without its newline: the last line is incomplete.
    std::vector<std::string> ls(b.lines.begin(), b.lines.begin() + b.line_of(20, 10));
    ls.back() = ls.back().substr(0, 30);
    const std::string p = b.write("cut_line.txt", ls, false);
    CHECK_THROWS_WITH(read_gravity_field(p, 20, 20),
                      StartsWith(at(p, static_cast<int>(ls.size())) + "truncated file: the last line is incomplete"));
    // Cut after a complete line within the last degree.
    std::vector<std::string> cut(b.lines.begin(), b.lines.begin() + b.line_of(20, 10));
    const std::string q = b.write("cut_degree.txt", cut);
    CHECK_THROWS_WITH(read_gravity_field(q, 10, 10),
                      StartsWith(at(q, static_cast<int>(cut.size())) +
                                 "truncated file: its last degree 20 has 11 of its 21 orders; expected every order"));
    // Only the comments.
    std::vector<std::string> comments(b.lines.begin(), b.lines.begin() + (header - 1));
    const std::string w = b.write("comments.txt", comments);
    CHECK_THROWS_WITH(read_gravity_field(w, 2, 0),
                      StartsWith(at(w, header - 1) + "truncated file: it ends before its header line; expected"));
    // A file cut after a complete degree is a lower-degree file, not an error: degree 19 reads, 20 is too high.
    std::vector<std::string> d19(b.lines.begin(), b.lines.begin() + (b.line_of(20, 0) - 1));
    const std::string d = b.write("degree19.txt", d19);
    CHECK_NOTHROW(read_gravity_field(d, 19, 19));
    CHECK_THROWS_WITH(read_gravity_field(d, 20, 20), Contains("coefficients end at degree 19"));
  }
}
