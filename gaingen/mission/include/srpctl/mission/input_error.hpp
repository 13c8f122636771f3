// The one error type for bad input to the host tools (docs/design.md 2.4: the CLI maps it to exit status 2).
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace srpctl::mission {

// A position in an input file, 1-based as in every editor. {0, 0} means "the file as a whole"
// (missing, unreadable, too large: there is no position in it to point at).
struct SourcePosition {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

// what() is exactly `FILE:LINE:COL: error: KEY: REASON`, where KEY is the fully qualified key
// (`controller.sample_time`) and REASON says what is wrong and what is expected. Errors about the file as
// a whole use the pseudo-key `<file>`, TOML syntax errors (reported by toml++) the pseudo-key `<toml>`.
class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, SourcePosition position, std::string key, std::string reason);

  const std::filesystem::path& file() const noexcept { return file_; }
  SourcePosition position() const noexcept { return position_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::filesystem::path file_;
  SourcePosition position_;
  std::string key_;
  std::string reason_;
};

}  // namespace srpctl::mission
