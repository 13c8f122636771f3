#pragma once
// Exceptions of srpctl::control. The CLI maps InvalidInputError to exit status 2 (bad input) and
// InfeasibleError to exit status 3 (no design exists: uncontrollable, no stabilizing solution, ...).
#include <stdexcept>
#include <string>

namespace srpctl::control {

// The arguments violate a documented precondition (shape, symmetry, R not positive definite, ...).
class InvalidInputError : public std::runtime_error {
 public:
  explicit InvalidInputError(const std::string& what) : std::runtime_error(what) {}
};

// The problem is well posed but has no acceptable solution, or the computed one failed a check
// (residual, symmetry, definiteness, closed-loop stability). The message says which and by how much.
class InfeasibleError : public std::runtime_error {
 public:
  explicit InfeasibleError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace srpctl::control
