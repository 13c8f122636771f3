#include "srpctl/mission/input_error.hpp"

#include <utility>

namespace srpctl::mission {
namespace {

std::string format_input_error(const std::filesystem::path& file, SourcePosition position, const std::string& key,
                               const std::string& reason) {
  return file.string() + ":" + std::to_string(position.line) + ":" + std::to_string(position.column) +
         ": error: " + key + ": " + reason;
}

}  // namespace

InputError::InputError(const std::filesystem::path& file, SourcePosition position, std::string key, std::string reason)
    : std::runtime_error(format_input_error(file, position, key, reason)),
      file_(file),
      position_(position),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

}  // namespace srpctl::mission
