// hostsim: the double-precision truth model and every way to run the firmware against it.
//   hostsim lambert --mu MU --r1 X,Y[,Z] --r2 X,Y[,Z] --tof T [--revs M] [--retrograde]
// prints {"solutions": [{"revs": N, "branch": "low"|"high"|null, "v1": [...], "v2": [...]}, ...]} for
// every N = 0..M (N = 0 first, then the low and high branch of each N), in the units of MU (km^3/s^2
// with km and s, m^3/s^2 with m and s, or canonical units). 2D input (z = 0) gives 2D velocities.
// Exit status (design.md 2.4): 0; 2 bad input (tof <= 0, |r| = 0, 0 or 180 degree transfer, non-finite
// or malformed numbers); 3 more revolutions than the time of flight allows; 1 anything else.
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "srpctl/astro/lambert.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitOther = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInfeasible = 3;

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Eigen::Vector3d position(const std::vector<double>& v, const char* name) {
  if (v.size() != 2 && v.size() != 3) {
    throw BadInput(std::string(name) + ": expected 2 or 3 comma-separated components, got " + std::to_string(v.size()));
  }
  for (const double x : v) {
    if (!std::isfinite(x)) throw BadInput(std::string(name) + ": components must be finite numbers");
  }
  return Eigen::Vector3d(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
}

nlohmann::json components(const Eigen::Vector3d& v, std::size_t dimension) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < dimension; ++i) out.push_back(v(static_cast<Eigen::Index>(i)));
  return out;
}

int lambert(double mu, const std::vector<double>& r1_in, const std::vector<double>& r2_in, double tof, int revs,
            bool retrograde) {
  try {
    if (r1_in.size() != r2_in.size()) throw BadInput("--r1 and --r2 must have the same number of components");
    if (revs < 0) throw BadInput("--revs: expected a revolution count >= 0");
    if (!std::isfinite(mu) || mu <= 0.0) throw BadInput("--mu: expected a finite gravitational parameter > 0");
    if (!std::isfinite(tof) || tof <= 0.0) throw BadInput("--tof: expected a finite time of flight > 0");
    const Eigen::Vector3d r1 = position(r1_in, "--r1");
    const Eigen::Vector3d r2 = position(r2_in, "--r2");
    const int feasible = srpctl::astro::lambert_max_revolutions(mu, r1, r2, tof, retrograde);
    if (revs > feasible) {
      std::cerr << "hostsim lambert: error: --revs " << revs << " is infeasible: a time of flight of " << tof
                << " allows at most " << feasible << " revolution(s)\n";
      return kExitInfeasible;
    }
    const auto solutions = srpctl::astro::solve_lambert(mu, r1, r2, tof, revs, retrograde);
    nlohmann::json out;
    out["solutions"] = nlohmann::json::array();
    for (const auto& s : solutions) {
      nlohmann::json j;
      j["revs"] = s.revs;
      j["branch"] = s.branch == srpctl::astro::LambertBranch::none ? nlohmann::json(nullptr)
                                                                   : nlohmann::json(srpctl::astro::to_string(s.branch));
      j["v1"] = components(s.v1, r1_in.size());
      j["v2"] = components(s.v2, r1_in.size());
      out["solutions"].push_back(j);
    }
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  } catch (const BadInput& e) {
    std::cerr << "hostsim lambert: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const srpctl::astro::LambertError& e) {
    std::cerr << "hostsim lambert: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hostsim lambert: error: " << e.what() << "\n";
    return kExitOther;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hostsim: the truth model (orbit, SRP, Lambert guidance) and the firmware in the loop"};
  app.require_subcommand(1);
  double mu = 0.0;
  double tof = 0.0;
  int revs = 0;
  bool retrograde = false;
  std::vector<double> r1, r2;
  CLI::App* cmd = app.add_subcommand("lambert", "solve Lambert's problem; prints JSON");
  cmd->add_option("--mu", mu, "gravitational parameter (its units set all others)")->required();
  cmd->add_option("--r1", r1, "initial position X,Y[,Z]")->required()->delimiter(',');
  cmd->add_option("--r2", r2, "final position X,Y[,Z]")->required()->delimiter(',');
  cmd->add_option("--tof", tof, "time of flight")->required();
  cmd->add_option("--revs", revs, "largest number of full revolutions (default 0)");
  cmd->add_flag("--retrograde", retrograde, "retrograde transfer (angular momentum along -z)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? kExitOk : kExitBadInput;
  }
  return lambert(mu, r1, r2, tof, revs, retrograde);
}
