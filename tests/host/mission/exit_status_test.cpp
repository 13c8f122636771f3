// The CLIs' mapping of an exception to an exit status and a message (srpctl/mission/exit_status.hpp).
#include "srpctl/mission/exit_status.hpp"

#include <catch2/catch.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "srpctl/mission/input_error.hpp"

namespace srpctl::mission {
namespace {

struct Infeasible : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct MoreInfeasible : Infeasible {
  using Infeasible::Infeasible;
};

// report_exception for `thrown`, as a command's single catch (...) calls it: {exit code, stderr}.
template <typename E>
std::pair<int, std::string> report(const E& thrown) {
  std::ostringstream err;
  try {
    throw thrown;
  } catch (...) {
    const int status = report_exception(
        "m.toml", err,
        {{is_a<Infeasible>, ExitStatus::infeasible, error_prefix("m.toml", "design infeasible: "), "; try again"},
         {is_a<std::invalid_argument>, ExitStatus::bad_input, error_prefix("tool sub")}});
    return {status, err.str()};
  }
}

TEST_CASE("exit statuses are those of docs/design.md 2.4", "[mission]") {
  CHECK(exit_code(ExitStatus::ok) == 0);
  CHECK(exit_code(ExitStatus::other) == 1);
  CHECK(exit_code(ExitStatus::bad_input) == 2);
  CHECK(exit_code(ExitStatus::infeasible) == 3);
}

TEST_CASE("an InputError is bad input and prints its own located message", "[mission]") {
  const auto [status, text] = report(InputError("m.toml", {3, 7}, "controller.R", "is not symmetric"));
  CHECK(status == 2);
  CHECK(text == "m.toml:3:7: error: controller.R: is not symmetric\n");
}

TEST_CASE("the first matching kind gives status and message, derived classes included", "[mission]") {
  CHECK(report(MoreInfeasible("no gain")) ==
        std::pair<int, std::string>{3, "m.toml: error: design infeasible: no gain; try again\n"});
  CHECK(report(std::invalid_argument("--x: bad")) == std::pair<int, std::string>{2, "tool sub: error: --x: bad\n"});
}

TEST_CASE("any other exception is status 1 at the context", "[mission]") {
  CHECK(report(std::runtime_error("disk full")) == std::pair<int, std::string>{1, "m.toml: error: disk full\n"});
}

}  // namespace
}  // namespace srpctl::mission
