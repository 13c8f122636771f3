// The generated header of the paper mission (compiled into this test by srpctl_add_gains) against
// the design.json that the same gaingen run wrote: the constexpr tables are exactly the numbers the
// design computed, bit for bit; and the design itself meets its defining identities.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <fstream>
#include <nlohmann/json.hpp>
#include <srpctl/gains/paper.hpp>

namespace {

using nlohmann::json;
namespace paper = srpctl::gains::paper;

const json& design() {
  static const json j = [] {
    std::ifstream in(SRPCTL_PAPER_DESIGN_JSON);
    REQUIRE(in.good());
    return json::parse(in);
  }();
  return j;
}

Eigen::MatrixXd matrix(const json& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.at(0).size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      m(r, c) = rows.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
  return m;
}

template <typename Table>
Eigen::MatrixXd to_eigen(const Table& t) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(t.size()), static_cast<Eigen::Index>(t[0].size()));
  for (std::size_t r = 0; r < t.size(); ++r)
    for (std::size_t c = 0; c < t[0].size(); ++c)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = srpctl::fw::to_double(t[r][c]);
  return m;
}

}  // namespace

TEST_CASE("the double tables are design.json's numbers exactly", "[gaingen][emit]") {
  const json& d = design();
  constexpr Eigen::Index nx = paper::kPlantStates, nd = paper::kDisturbanceStates;
  const Eigen::MatrixXd phi_minus_i = matrix(d["observer"]["A"]) - Eigen::MatrixXd::Identity(nx + nd, nx + nd);
  const Eigen::MatrixXd c = matrix(d["observer"]["C"]);
  // The tables store the plant rows of Phi - I and the plant columns of C; the rest is zero in the design.
  CHECK(to_eigen(paper::kDouble.phi_minus_i) == phi_minus_i.topRows(nx));
  CHECK(phi_minus_i.bottomRows(nd).isZero(0.0));
  CHECK(to_eigen(paper::kDouble.minus_c) == -c.leftCols(nx));  // stored negated (gains.hpp)
  CHECK(c.rightCols(nd).isZero(0.0));
  CHECK(to_eigen(paper::kDouble.l) == matrix(d["observer"]["L"]));
  CHECK(to_eigen(paper::kDouble.minus_k) == -matrix(d["controller"]["K_augmented"]));
  CHECK(to_eigen(paper::kDouble.init) == matrix(d["observer"]["init"]));
  CHECK(to_eigen(paper::kDouble.gamma) == matrix(d["discrete"]["B"]));
}

TEST_CASE("the float tables are the double design rounded to float", "[gaingen][emit]") {
  const Eigen::MatrixXd l = matrix(design()["observer"]["L"]);
  const Eigen::MatrixXd k = matrix(design()["controller"]["K_augmented"]);
  CHECK(to_eigen(paper::kFloat.l) == l.cast<float>().cast<double>());
  CHECK(to_eigen(paper::kFloat.minus_k) == -k.cast<float>().cast<double>());
}

TEST_CASE("the q31 tables are the scaled design rounded to their formats, within half an LSB", "[gaingen][emit]") {
  const json& q = design()["quantization"];
  // design.json has the full matrices; a table stores their top-left block (the plant rows of Phi - I
  // and Gamma, the plant columns of C), the rest being zero.
  // C and K are stored negated (gains.hpp): sign -1.
  const auto check = [&](const auto& table, const char* name, double sign = 1.0) {
    const Eigen::MatrixXd full = matrix(q[name]["scaled"]);
    const int f = q[name]["frac_bits"].get<int>();
    const Eigen::MatrixXd stored = sign * to_eigen(table);
    INFO(name << " in Q" << f);
    const Eigen::MatrixXd scaled = full.topLeftCorner(stored.rows(), stored.cols());
    Eigen::MatrixXd dropped = full;
    dropped.topLeftCorner(stored.rows(), stored.cols()).setZero();
    CHECK(dropped.isZero(0.0));
    CHECK((stored - scaled).cwiseAbs().maxCoeff() <= std::ldexp(0.5, -f));
    CHECK((stored - scaled).cwiseAbs().maxCoeff() == q[name]["max_error"].get<double>());
  };
  check(paper::kQ31.phi_minus_i, "phi_minus_i");
  check(paper::kQ31.gamma, "gamma");
  check(paper::kQ31.minus_c, "c", -1.0);
  check(paper::kQ31.l, "l");
  check(paper::kQ31.minus_k, "k", -1.0);
  check(paper::kQ31.init, "init");
}

TEST_CASE("paper design: the observer error poles are exp(s T) of the requested poles", "[gaingen][design]") {
  const json& d = design();
  const Eigen::MatrixXd phi = matrix(d["observer"]["A"]);
  const Eigen::MatrixXd c = matrix(d["observer"]["C"]);
  const Eigen::MatrixXd l = matrix(d["observer"]["L"]);
  const Eigen::VectorXcd ev = ((Eigen::MatrixXd::Identity(phi.rows(), phi.cols()) - l * c) * phi).eigenvalues();
  const double t = d["discrete"]["sample_time"].get<double>();
  for (const double s : {-2.0, -2.1, -2.2, -2.3, -2.4, -2.5}) {  // missions/paper.toml observer.poles
    const std::complex<double> z = std::exp(std::complex<double>(s * t, 0.0));
    double nearest = 1.0;
    for (Eigen::Index i = 0; i < ev.size(); ++i) nearest = std::min(nearest, std::abs(ev(i) - z) / std::abs(z));
    CHECK(nearest <= 1e-9);
  }
}

TEST_CASE("paper design: the discrete LQR gain satisfies the DARE", "[gaingen][design]") {
  const json& d = design();
  const Eigen::MatrixXd a = matrix(d["discrete"]["A"]);
  const Eigen::MatrixXd b = matrix(d["discrete"]["B"]);
  const Eigen::MatrixXd p = matrix(d["lqr"]["discrete"]["P"]);
  const Eigen::MatrixXd k = matrix(d["lqr"]["discrete"]["K"]);
  const Eigen::MatrixXd q = Eigen::MatrixXd::Identity(4, 4);  // missions/paper.toml Q, R
  const Eigen::MatrixXd r = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd residual = a.transpose() * p * a - p - a.transpose() * p * b * k + q;
  CHECK(residual.norm() / p.norm() <= 1e-12);
  CHECK((k - (r + b.transpose() * p * b).ldlt().solve(b.transpose() * p * a)).norm() / k.norm() <= 1e-12);
  CHECK((p - p.transpose()).norm() == 0.0);
  CHECK(p.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() > 0.0);
  CHECK((a - b * k).eigenvalues().cwiseAbs().maxCoeff() < 1.0);
}

TEST_CASE("paper design: the matched SRP is cancelled exactly", "[gaingen][design]") {
  const Eigen::MatrixXd kd = matrix(design()["controller"]["K_disturbance"]);
  CHECK((kd - Eigen::MatrixXd::Identity(2, 2)).cwiseAbs().maxCoeff() <= 1e-12);
  CHECK(design()["controller"]["unmatched_disturbance"].get<double>() <= 1e-12);
}
