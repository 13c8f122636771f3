#include "srpctl/mission/exit_status.hpp"

#include <ostream>

#include "srpctl/mission/input_error.hpp"

namespace srpctl::mission {

std::string error_prefix(std::string_view where, std::string_view category) {
  return std::string(where) + ": error: " + std::string(category);
}

int report_exception(std::string_view context, std::ostream& err, const std::vector<ErrorKind>& kinds) {
  try {
    throw;
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return exit_code(ExitStatus::bad_input);
  } catch (const std::exception& e) {
    for (const ErrorKind& kind : kinds) {
      if (kind.matches(e)) {
        err << kind.prefix << e.what() << kind.suffix << "\n";
        return exit_code(kind.status);
      }
    }
    err << error_prefix(context) << e.what() << "\n";
    return exit_code(ExitStatus::other);
  }
}

}  // namespace srpctl::mission
