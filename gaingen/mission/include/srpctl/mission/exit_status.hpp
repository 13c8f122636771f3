// The exit statuses of gaingen and hostsim (docs/design.md 2.4), and how the exception that ends a command
// becomes one of them and a one-line message on stderr: each command lists the exceptions it knows in one
// table of ErrorKinds and reports from a single catch (...), instead of a catch ladder of its own.
#pragma once

#include <exception>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace srpctl::mission {

enum class ExitStatus : int {
  ok = 0,          // success
  other = 1,       // anything else: I/O, internal errors (hostsim hil: also HIL and SIL differ, or the link failed)
  bad_input = 2,   // the input is wrong: the mission file (FILE:LINE:COL: error: KEY: ...), an option, a
                   // dimension or arithmetic the tool cannot serve
  infeasible = 3,  // the input is valid but the design it asks for does not exist
};

constexpr int exit_code(ExitStatus status) { return static_cast<int>(status); }

// One kind of exception: those for which `matches` holds end the command with `status`, printing
// prefix + what() + suffix.
struct ErrorKind {
  bool (*matches)(const std::exception&);
  ExitStatus status;
  std::string prefix;
  std::string suffix = {};
};

// ErrorKind::matches for E and the exceptions derived from it.
template <typename E>
bool is_a(const std::exception& e) {
  return dynamic_cast<const E*>(&e) != nullptr;
}

// "WHERE: error: CATEGORY", the start of every message but those that locate themselves (InputError).
std::string error_prefix(std::string_view where, std::string_view category = {});

// Reports the exception in flight; call it only from a catch block. An InputError is bad input, printed as
// its what() (already FILE:LINE:COL: error: KEY: ...); any other std::exception is the first of `kinds`
// that matches it, else status `other` with error_prefix(context). Prints the message and a newline on
// `err`, returns exit_code(status). What is not a std::exception is rethrown: nothing is known of it.
int report_exception(std::string_view context, std::ostream& err, const std::vector<ErrorKind>& kinds = {});

}  // namespace srpctl::mission
