// mission::locate_key, which points gaingen's exit-3 messages at the key whose request failed.
#include <catch2/catch.hpp>
#include <string>

#include "srpctl/mission/mission.hpp"

namespace {

std::string at(srpctl::mission::SourcePosition p) { return std::to_string(p.line) + ":" + std::to_string(p.column); }

const std::string kText = "[mission]\nname = \"x\"\n\n[controller]\nsample_time = 0.1\nQ = [1.0, 2.0]\n";

}  // namespace

TEST_CASE("locate_key finds the value of a present key", "[mission]") {
  CHECK(at(srpctl::mission::locate_key(kText, "controller.sample_time")) == "5:15");
  CHECK(at(srpctl::mission::locate_key(kText, "controller.Q")) == "6:5");
}

TEST_CASE("locate_key falls back to the table of an absent key", "[mission]") {
  CHECK(at(srpctl::mission::locate_key(kText, "controller.gamma_backoff")) == "4:1");
}

TEST_CASE("locate_key falls back to 1:1 for an absent table or text that is not TOML", "[mission]") {
  CHECK(at(srpctl::mission::locate_key(kText, "kalman.process_noise")) == "1:1");
  CHECK(at(srpctl::mission::locate_key("[mission", "mission.name")) == "1:1");
}
