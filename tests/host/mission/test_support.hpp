// Helpers of the mission tests: a scratch directory per test, mission texts, and the expected error.
#pragma once

#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "srpctl/mission/input_error.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::mission::test {

// A fresh directory, removed with everything in it at scope exit.
class ScratchDirectory {
 public:
  ScratchDirectory() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("srpctl-mission-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

// "LINE:COL" (1-based) of byte `offset` of `text`.
inline std::string position_at(const std::string& text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(offset - line_start + 1);
}

// Where an error must point, found in the text independently of the parser: the first `needle` ...
inline std::string at(const std::string& text, const std::string& needle) {
  const std::size_t offset = text.find(needle);
  REQUIRE(offset != std::string::npos);
  return position_at(text, offset);
}

// ... or just after it (the value after "key = ").
inline std::string after(const std::string& text, const std::string& needle) {
  const std::size_t offset = text.find(needle);
  REQUIRE(offset != std::string::npos);
  return position_at(text, offset + needle.size());
}

// `text` with the first `from` replaced by `to` (which must be there).
inline std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t offset = text.find(from);
  REQUIRE(offset != std::string::npos);
  return text.replace(offset, from.size(), to);
}

// A minimal valid mission: gravity-gradient plant in the plane, a LEO arc.
inline const std::string kMinimalMission = R"([mission]
name = "minimal"

[controller]
sample_time = 0.1

[observer]
poles = [-1.0, -1.1, -1.2, -1.3, -1.4, -1.5]

[guidance]
target_position = [-7.0e6, 1.0e6]
time_of_flight = 3000.0

[scenario]
meco_position = [7.0e6, 0.0]
)";
// Its short name in the case tables, which edit it once per case.
inline const std::string& M = kMinimalMission;

// Writes `text` to a scratch mission.toml, loads it, and checks that it fails with exactly
// `FILE:POSITION: error: KEY: ` at the start of what(); returns the reason for further checks.
inline std::string expect_error(const std::string& text, const std::string& position, const std::string& key) {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "mission.toml";
  write_text(file, text);
  try {
    load_mission(file);
  } catch (const InputError& error) {
    const std::string prefix = file.string() + ":" + position + ": error: " + key + ": ";
    INFO("what(): " << error.what());
    CHECK(std::string(error.what()).rfind(prefix, 0) == 0);
    CHECK(error.key() == key);
    CHECK(error.file() == file);
    CHECK(error.what() == prefix + error.reason());
    CHECK(error.reason().size() > 10);
    return error.reason();
  }
  FAIL("the mission loaded; expected InputError at " << position << " for " << key);
  return {};
}

inline Mission load_text(const std::string& text) {
  ScratchDirectory scratch;
  const std::filesystem::path file = scratch.path() / "mission.toml";
  write_text(file, text);
  return load_mission(file);
}

}  // namespace srpctl::mission::test
