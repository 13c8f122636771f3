// Mission file loader: toml++ parses (its errors carry line and column), this file checks every key against
// docs/mission-format.md. Each section is read by a Section, which first rejects unknown keys (so that a
// typo is reported as the typo, not as the missing key it was meant to be) and then hands out typed values
// that remember their node, so that every later range or shape error points at the offending value.
#include "srpctl/mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>
#include <utility>

#include <Eigen/Eigenvalues>
#include <toml++/toml.h>

#include "srpctl/mission/input_error.hpp"
#include "srpctl/firmware/controller.hpp"
#include "srpctl/link/messages.hpp"

namespace srpctl::mission {
namespace {

SourcePosition position_of(const toml::source_region& region) { return {region.begin.line, region.begin.column}; }
SourcePosition position_of(const toml::node& node) { return position_of(node.source()); }

// A value echoed in a message: the fewest significant digits (up to 17) that read back as the same double,
// so that 0.1 prints as 0.1, not 0.10000000000000001.
std::string format_number(double value, int max_digits = 17) {
  std::string text;
  for (int digits = std::min(15, max_digits); digits <= max_digits; ++digits) {
    std::ostringstream out;
    out.precision(digits);
    out << value;
    text = out.str();
    if (std::strtod(text.c_str(), nullptr) == value) break;
  }
  return text;
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a floating-point number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

template <typename T>
struct Value {
  T value;
  const toml::node* node;
  std::vector<SourcePosition> entries{};  // of each element of a list, when the value is one
  SourcePosition position() const { return position_of(*node); }
  SourcePosition position(std::size_t entry) const { return entry < entries.size() ? entries[entry] : position(); }
};

// One table of the mission file (possibly absent), with the file name for messages.
class Section {
 public:
  Section(const std::filesystem::path& file, const toml::table& root, std::string name,
          std::initializer_list<std::string_view> allowed_keys)
      : file_(file), name_(std::move(name)) {
    const toml::node* node = root.get(name_);
    if (node == nullptr) return;
    table_ = node->as_table();
    if (table_ == nullptr) {
      throw InputError(file_, position_of(*node), name_, "is " + type_name(*node) + "; expected a table [" + name_ + "]");
    }
    for (auto&& [key, value] : *table_) {
      if (std::find(allowed_keys.begin(), allowed_keys.end(), key.str()) == allowed_keys.end()) {
        std::string expected;
        for (std::string_view allowed : allowed_keys) expected += (expected.empty() ? "" : ", ") + std::string(allowed);
        throw InputError(file_, position_of(key.source()), qualified(key.str()),
                         "unknown key; expected one of: " + expected);
      }
    }
  }

  bool present() const { return table_ != nullptr; }
  const std::string& name() const { return name_; }
  std::string qualified(std::string_view key) const { return name_ + "." + std::string(key); }
  // Where a missing key is reported: the table header (1:1, the top of the file, when the table is absent).
  SourcePosition header() const { return table_ != nullptr ? position_of(*table_) : SourcePosition{1, 1}; }

  [[noreturn]] void fail(std::string_view key, SourcePosition position, const std::string& reason) const {
    throw InputError(file_, position, qualified(key), reason);
  }
  template <typename T>
  [[noreturn]] void fail(std::string_view key, const Value<T>& at, const std::string& reason) const {
    fail(key, at.position(), reason);
  }
  [[noreturn]] void fail_missing(std::string_view key, const std::string& expected) const {
    fail(key, header(), "missing; expected " + expected);
  }
  [[noreturn]] void fail_missing_table(const std::string& expected) const {
    throw InputError(file_, SourcePosition{1, 1}, name_, "missing table [" + name_ + "]; expected it with " + expected);
  }
  void reject_unless(bool allowed, std::string_view key, const std::string& reason) const {
    if (const toml::node* node = get(key); node != nullptr && !allowed) fail(key, position_of(*node), reason);
  }

  const toml::node* get(std::string_view key) const { return table_ != nullptr ? table_->get(key) : nullptr; }
  bool has(std::string_view key) const { return get(key) != nullptr; }

  std::optional<Value<double>> number(std::string_view key) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    return Value<double>{number_at(key, *node, ""), node};
  }
  std::optional<Value<std::int64_t>> integer(std::string_view key) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    if (!node->is_integer()) fail(key, position_of(*node), "is " + type_name(*node) + "; expected an integer");
    return Value<std::int64_t>{node->as_integer()->get(), node};
  }
  std::optional<Value<bool>> boolean(std::string_view key) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    if (!node->is_boolean()) fail(key, position_of(*node), "is " + type_name(*node) + "; expected true or false");
    return Value<bool>{node->as_boolean()->get(), node};
  }
  std::optional<Value<std::string>> string(std::string_view key) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    if (!node->is_string()) fail(key, position_of(*node), "is " + type_name(*node) + "; expected a string");
    return Value<std::string>{node->as_string()->get(), node};
  }
  template <typename Enum>
  std::optional<Value<Enum>> keyword(std::string_view key, std::initializer_list<std::pair<std::string_view, Enum>> choices) const {
    const auto text = string(key);
    if (!text) return std::nullopt;
    std::string expected;
    for (const auto& [spelling, value] : choices) {
      if (spelling == text->value) return Value<Enum>{value, text->node};
      expected += (expected.empty() ? "\"" : ", \"") + std::string(spelling) + "\"";
    }
    fail(key, *text, "is \"" + text->value + "\"; expected one of " + expected);
  }

  // A non-empty list of finite numbers.
  std::optional<Value<Eigen::VectorXd>> vector(std::string_view key) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    const toml::array* array = node->as_array();
    if (array == nullptr || array->empty()) {
      fail(key, position_of(*node), "is " + (array == nullptr ? type_name(*node) : "an empty array") +
                                        "; expected a list of numbers");
    }
    Eigen::VectorXd values(static_cast<Eigen::Index>(array->size()));
    std::vector<SourcePosition> entries;
    for (std::size_t i = 0; i < array->size(); ++i) {
      values(static_cast<Eigen::Index>(i)) = number_at(key, (*array)[i], "entry " + std::to_string(i + 1) + " ");
      entries.push_back(position_of((*array)[i]));
    }
    return Value<Eigen::VectorXd>{std::move(values), node, std::move(entries)};
  }
  // A list of exactly `length` numbers (what it is: `meaning`).
  std::optional<Value<Eigen::VectorXd>> vector(std::string_view key, Eigen::Index length, const std::string& meaning) const {
    auto values = vector(key);
    if (values && values->value.size() != length) {
      fail(key, *values, "has " + std::to_string(values->value.size()) + " entries; expected " +
                             std::to_string(length) + " (" + meaning + ")");
    }
    return values;
  }
  // A number (the same for every component) or a list of exactly `length` numbers.
  std::optional<Value<Eigen::VectorXd>> number_or_vector(std::string_view key, Eigen::Index length,
                                                         const std::string& meaning) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    if (node->is_array()) return vector(key, length, meaning);
    return Value<Eigen::VectorXd>{Eigen::VectorXd::Constant(length, number_at(key, *node, "")), node};
  }

  // A matrix: a list of numbers is its diagonal, a list of lists of numbers its rows (design.md 2.2).
  std::optional<Value<Eigen::MatrixXd>> matrix(std::string_view key) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    const toml::array* array = node->as_array();
    const std::string expected = "expected a list of numbers (a diagonal) or a list of rows (lists of numbers)";
    if (array == nullptr || array->empty()) {
      fail(key, position_of(*node), "is " + (array == nullptr ? type_name(*node) : "an empty array") + "; " + expected);
    }
    const auto size = static_cast<Eigen::Index>(array->size());
    if (!(*array)[0].is_array()) {
      Eigen::MatrixXd diagonal = Eigen::MatrixXd::Zero(size, size);
      for (Eigen::Index i = 0; i < size; ++i) {
        const toml::node& entry = (*array)[static_cast<std::size_t>(i)];
        if (entry.is_array()) fail(key, position_of(entry), "mixes numbers and rows; " + expected);
        diagonal(i, i) = number_at(key, entry, "diagonal entry " + std::to_string(i + 1) + " ");
      }
      return Value<Eigen::MatrixXd>{std::move(diagonal), node};
    }
    Eigen::MatrixXd rows;
    for (Eigen::Index i = 0; i < size; ++i) {
      const toml::node& row_node = (*array)[static_cast<std::size_t>(i)];
      const toml::array* row = row_node.as_array();
      if (row == nullptr) fail(key, position_of(row_node), "mixes rows and numbers; " + expected);
      if (row->empty()) fail(key, position_of(row_node), "row " + std::to_string(i + 1) + " is empty; " + expected);
      const auto columns = static_cast<Eigen::Index>(row->size());
      if (i == 0) rows.resize(size, columns);
      if (columns != rows.cols()) {
        fail(key, position_of(row_node), "row " + std::to_string(i + 1) + " has " + std::to_string(columns) +
                                             " entries, row 1 has " + std::to_string(rows.cols()) +
                                             "; expected rows of equal length");
      }
      for (Eigen::Index j = 0; j < columns; ++j) {
        rows(i, j) = number_at(key, (*row)[static_cast<std::size_t>(j)],
                               "entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ") ");
      }
    }
    return Value<Eigen::MatrixXd>{std::move(rows), node};
  }

  // Poles: a number is a real pole, [re, im] a complex one.
  std::optional<Value<std::vector<std::complex<double>>>> poles(std::string_view key) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    const toml::array* array = node->as_array();
    if (array == nullptr || array->empty()) {
      fail(key, position_of(*node), "is " + (array == nullptr ? type_name(*node) : "an empty array") +
                                        "; expected a list of poles, each a number or [re, im]");
    }
    std::vector<std::complex<double>> values;
    std::vector<SourcePosition> entries;
    for (std::size_t i = 0; i < array->size(); ++i) {
      const toml::node& entry = (*array)[i];
      entries.push_back(position_of(entry));
      const std::string which = "pole " + std::to_string(i + 1) + " ";
      if (const toml::array* pair = entry.as_array()) {
        if (pair->size() != 2) {
          fail(key, position_of(entry), which + "has " + std::to_string(pair->size()) + " entries; expected [re, im]");
        }
        values.emplace_back(number_at(key, (*pair)[0], which + "(re) "), number_at(key, (*pair)[1], which + "(im) "));
      } else {
        values.emplace_back(number_at(key, entry, which), 0.0);
      }
    }
    return Value<std::vector<std::complex<double>>>{std::move(values), node, std::move(entries)};
  }

 private:
  // A finite number; TOML integers are accepted where a real is expected and converted.
  double number_at(std::string_view key, const toml::node& node, const std::string& which) const {
    double value = 0.0;
    if (const auto* integer_node = node.as_integer()) {
      value = static_cast<double>(integer_node->get());
    } else if (const auto* float_node = node.as_floating_point()) {
      value = float_node->get();
    } else {
      fail(key, position_of(node), which + "is " + type_name(node) + "; expected a number");
    }
    if (!std::isfinite(value)) {
      fail(key, position_of(node), which + "is " + format_number(value) + "; expected a finite number");
    }
    return value;
  }

  const std::filesystem::path& file_;
  std::string name_;
  const toml::table* table_ = nullptr;
};

// ---- range checks, each on a value that knows its position ----

double positive(const Section& s, std::string_view key, const Value<double>& v, const std::string& what) {
  if (!(v.value > 0.0)) s.fail(key, v, "is " + format_number(v.value) + "; expected " + what + " > 0");
  return v.value;
}
double nonnegative(const Section& s, std::string_view key, const Value<double>& v, const std::string& what) {
  if (!(v.value >= 0.0)) s.fail(key, v, "is " + format_number(v.value) + "; expected " + what + " >= 0");
  return v.value;
}
double in_range(const Section& s, std::string_view key, const Value<double>& v, double low, double high,
                bool high_inclusive, const std::string& what) {
  if (!(v.value >= low && (high_inclusive ? v.value <= high : v.value < high))) {
    s.fail(key, v, "is " + format_number(v.value) + "; expected " + what + " in [" + format_number(low) + ", " +
                       format_number(high) + (high_inclusive ? "]" : ")"));
  }
  return v.value;
}
Eigen::VectorXd positive_entries(const Section& s, std::string_view key, const Value<Eigen::VectorXd>& v,
                                 const std::string& what, bool allow_zero) {
  for (Eigen::Index i = 0; i < v.value.size(); ++i) {
    if (!(v.value(i) > 0.0 || (allow_zero && v.value(i) == 0.0))) {
      s.fail(key, v.position(static_cast<std::size_t>(i)), "entry " + std::to_string(i + 1) + " is " + format_number(v.value(i)) + "; expected " + what +
                         (allow_zero ? " >= 0" : " > 0"));
    }
  }
  return v.value;
}
std::int64_t integer_in(const Section& s, std::string_view key, const Value<std::int64_t>& v, std::int64_t low,
                        std::int64_t high, const std::string& what) {
  if (v.value < low || v.value > high) {
    s.fail(key, v, "is " + std::to_string(v.value) + "; expected " + what + " in [" + std::to_string(low) + ", " +
                       std::to_string(high) + "]");
  }
  return v.value;
}
std::uint64_t seed_value(const Section& s, std::string_view key, std::uint64_t fallback) {
  const auto v = s.integer(key);
  if (!v) return fallback;
  return static_cast<std::uint64_t>(integer_in(s, key, *v, 0, std::numeric_limits<std::int64_t>::max(), "a seed"));
}

void check_shape(const Section& s, std::string_view key, const Value<Eigen::MatrixXd>& v, Eigen::Index rows,
                 Eigen::Index cols, const std::string& why) {
  if (v.value.rows() != rows || v.value.cols() != cols) {
    s.fail(key, v, "is " + std::to_string(v.value.rows()) + "x" + std::to_string(v.value.cols()) + "; expected " +
                       std::to_string(rows) + "x" + std::to_string(cols) + " (" + why + ")");
  }
}

// Symmetric (exactly: a file states both triangles with the same literals) and positive (semi)definite.
// The eigenvalues of a symmetric M are computed with an error of about n*eps*||M||_2, so lambda_min >=
// -n*eps*||M|| counts as semidefinite and lambda_min > n*eps*||M|| as definite.
void check_symmetric_definite(const Section& s, std::string_view key, const Value<Eigen::MatrixXd>& v, bool definite) {
  const Eigen::MatrixXd& m = v.value;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < m.cols(); ++j) {
      if (m(i, j) != m(j, i)) {
        s.fail(key, v, "is not symmetric: entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ") is " +
                           format_number(m(i, j)) + " but (" + std::to_string(j + 1) + ", " + std::to_string(i + 1) +
                           ") is " + format_number(m(j, i)) + "; expected a symmetric matrix");
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd& lambda = eigen.eigenvalues();  // ascending
  const double tolerance = static_cast<double>(m.rows()) * std::numeric_limits<double>::epsilon() *
                           lambda.cwiseAbs().maxCoeff();
  if (definite ? !(lambda(0) > tolerance) : !(lambda(0) >= -tolerance)) {
    s.fail(key, v, "has smallest eigenvalue " + format_number(lambda(0), 6) + "; expected a symmetric positive " +
                       (definite ? "definite" : "semidefinite") + " matrix");
  }
}

// Continuous-time poles: in the open left half plane, complex ones in conjugate pairs (the same literals).
void check_poles(const Section& s, std::string_view key, const Value<std::vector<std::complex<double>>>& v,
                 std::size_t count, const std::string& why) {
  const auto& poles = v.value;
  if (poles.size() != count) {
    s.fail(key, v, "has " + std::to_string(poles.size()) + " poles; expected " + std::to_string(count) + " (" + why + ")");
  }
  for (std::size_t i = 0; i < poles.size(); ++i) {
    if (!(poles[i].real() < 0.0)) {
      s.fail(key, v.position(i), "pole " + std::to_string(i + 1) + " has real part " + format_number(poles[i].real()) +
                         "; expected continuous-time poles in the open left half plane (re < 0)");
    }
  }
  // (re, |im|) -> count(im > 0) - count(im < 0); a pair is matched when its count returns to zero.
  std::map<std::pair<double, double>, int> balance;
  for (const auto& pole : poles) {
    if (pole.imag() != 0.0) balance[{pole.real(), std::abs(pole.imag())}] += pole.imag() > 0.0 ? 1 : -1;
  }
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const int surplus = poles[i].imag() == 0.0 ? 0 : balance[{poles[i].real(), std::abs(poles[i].imag())}];
    if (surplus != 0 && (surplus > 0) == (poles[i].imag() > 0.0)) {
      s.fail(key, v.position(i), "pole " + std::to_string(i + 1) + " [" + format_number(poles[i].real()) + ", " +
                                     format_number(poles[i].imag()) + "] has no conjugate [" +
                                     format_number(poles[i].real()) + ", " + format_number(-poles[i].imag()) +
                                     "]; expected complex poles in conjugate pairs");
    }
  }
}

bool is_physical(PlantModel model) { return model != PlantModel::explicit_matrices; }

// ---- sections ----

MissionSection read_mission_section(const std::filesystem::path& file, const toml::table& root) {
  const Section s(file, root, "mission", {"name", "mu"});
  if (!s.present()) s.fail_missing_table("at least name");
  MissionSection out;
  const auto name = s.string("name");
  if (!name) s.fail_missing("name", "a string naming the mission");
  if (name->value.empty()) s.fail("name", *name, "is empty; expected a non-empty name");
  out.name = name->value;
  if (const auto mu = s.number("mu")) out.mu_m3_s2 = positive(s, "mu", *mu, "a gravitational parameter [m^3/s^2]");
  return out;
}

void read_plant_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "plant", {"model", "dimension", "A", "B", "C", "G"});
  PlantSection& p = m.plant;
  if (const auto model = s.keyword<PlantModel>("model", {{"paper", PlantModel::paper},
                                                         {"gravity-gradient", PlantModel::gravity_gradient},
                                                         {"explicit", PlantModel::explicit_matrices}})) {
    p.model = model->value;
  }
  if (is_physical(p.model)) {
    for (std::string_view key : {"A", "B", "C", "G"}) {
      s.reject_unless(false, key, "is given but model = \"" + std::string(to_string(p.model)) +
                                      "\" builds its own matrices; expected model = \"explicit\" or no " +
                                      std::string(key));
    }
    if (const auto dimension = s.integer("dimension")) {
      if (dimension->value != 2 && dimension->value != 3) {
        s.fail("dimension", *dimension, "is " + std::to_string(dimension->value) + "; expected 2 or 3");
      }
      p.dimension = static_cast<int>(dimension->value);
      if (p.model == PlantModel::paper && p.dimension != 2) {
        s.fail("dimension", *dimension, "is 3 but model = \"paper\" is the paper's planar model; expected 2");
      }
    }
    const Eigen::Index d = p.dimension;
    m.dimensions = {2 * d, d, d, d};
    return;
  }
  s.reject_unless(false, "dimension", "is given but model = \"explicit\" takes its dimensions from A, B, C; expected no dimension");
  p.dimension = 0;
  const auto A = s.matrix("A");
  if (!A) s.fail_missing("A", "the n x n state matrix for model = \"explicit\"");
  if (A->value.rows() != A->value.cols()) {
    s.fail("A", *A, "is " + std::to_string(A->value.rows()) + "x" + std::to_string(A->value.cols()) + "; expected a square matrix");
  }
  const Eigen::Index n = A->value.rows();
  const auto B = s.matrix("B");
  if (!B) s.fail_missing("B", "the n x m input matrix for model = \"explicit\"");
  check_shape(s, "B", *B, n, B->value.cols(), "B needs one row per state of A");
  const auto C = s.matrix("C");
  if (!C) s.fail_missing("C", "the p x n output matrix for model = \"explicit\"");
  check_shape(s, "C", *C, C->value.rows(), n, "C needs one column per state of A");
  p.A = A->value;
  p.B = B->value;
  p.C = C->value;
  p.G = p.B;
  if (const auto G = s.matrix("G")) {
    check_shape(s, "G", *G, n, G->value.cols(), "G needs one row per state of A");
    p.G = G->value;
  }
  m.dimensions = {n, p.B.cols(), p.C.rows(), p.G.cols()};
  // What the firmware allows (its step and the HIL link of version 1), refused here rather than as a
  // compile error in the generated code.
  if (p.B.cols() > static_cast<Eigen::Index>(fw::kMaxIeeeInputs))
    s.fail("B", *B, "has " + std::to_string(p.B.cols()) + " columns (inputs); expected at most " +
                        std::to_string(fw::kMaxIeeeInputs) + ", the most the firmware step takes (" +
                        std::to_string(fw::kMaxQInputs) + " in q31)");
  if (p.C.rows() > static_cast<Eigen::Index>(link::kMaxOutputs))
    s.fail("C", *C, "has " + std::to_string(p.C.rows()) + " rows (outputs); expected at most " +
                        std::to_string(link::kMaxOutputs) + ", the most the firmware's HIL link carries (docs/protocol.md)");
}

void read_controller_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "controller", {"sample_time", "design", "Q", "R", "poles", "gamma_backoff"});
  if (!s.present()) s.fail_missing_table("at least sample_time");
  ControllerSection& c = m.controller;
  const PlantDimensions& dims = m.dimensions;
  const auto sample_time = s.number("sample_time");
  if (!sample_time) s.fail_missing("sample_time", "the controller sample time [s] > 0");
  c.sample_time_s = positive(s, "sample_time", *sample_time, "a sample time [s]");
  if (const auto design = s.keyword<ControllerDesign>(
          "design", {{"lqr", ControllerDesign::lqr}, {"place", ControllerDesign::place}, {"hinf", ControllerDesign::hinf}})) {
    c.design = design->value;
  }
  c.Q = Eigen::MatrixXd::Identity(dims.states, dims.states);
  if (const auto Q = s.matrix("Q")) {
    check_shape(s, "Q", *Q, dims.states, dims.states, "one row and column per plant state");
    check_symmetric_definite(s, "Q", *Q, false);
    c.Q = Q->value;
  }
  c.R = Eigen::MatrixXd::Identity(dims.inputs, dims.inputs);
  if (const auto R = s.matrix("R")) {
    check_shape(s, "R", *R, dims.inputs, dims.inputs, "one row and column per plant input");
    check_symmetric_definite(s, "R", *R, true);
    c.R = R->value;
  }
  if (const auto poles = s.poles("poles")) {
    check_poles(s, "poles", *poles, static_cast<std::size_t>(dims.states), "one per plant state");
    c.poles = poles->value;
  } else if (c.design == ControllerDesign::place) {
    s.fail_missing("poles", std::to_string(dims.states) + " continuous-time poles for design = \"place\"");
  }
  if (const auto backoff = s.number("gamma_backoff")) {
    if (!(backoff->value > 1.0)) {
      s.fail("gamma_backoff", *backoff, "is " + format_number(backoff->value) +
                                            "; expected a factor > 1 (gamma = backoff * gamma_min; at gamma_min the "
                                            "Riccati solution does not exist)");
    }
    c.gamma_backoff = backoff->value;
  }
}

// The disturbance states' poles when only the plant states' are given: real, at 0.8 times the real part
// of the slowest given pole, spread by 5 % so that they are distinct (s_i = 0.8 Re(s_slowest) (1 + 0.05 i)).
// Slower than the state estimate, so that the disturbance estimate does not chase measurement noise,
// and close enough that it converges within a few observer time constants.
void derive_disturbance_poles(std::vector<std::complex<double>>& poles, Eigen::Index q) {
  double slowest = poles.front().real();
  for (const auto& p : poles) slowest = std::max(slowest, p.real());
  for (Eigen::Index i = 0; i < q; ++i) poles.emplace_back(0.8 * slowest * (1.0 + 0.05 * static_cast<double>(i)), 0.0);
}

void read_observer_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "observer", {"design", "poles", "disturbance"});
  if (!s.present()) s.fail_missing_table("at least poles (design = \"place\") or design = \"kalman\"");
  ObserverSection& o = m.observer;
  if (const auto design = s.keyword<ObserverDesign>("design", {{"place", ObserverDesign::place}, {"kalman", ObserverDesign::kalman}})) {
    o.design = design->value;
  }
  if (const auto disturbance = s.boolean("disturbance")) o.disturbance = disturbance->value;
  const Eigen::Index n = m.dimensions.states;
  const Eigen::Index count = n + (o.disturbance ? m.dimensions.disturbances : 0);
  if (count > static_cast<Eigen::Index>(link::kMaxStates))
    s.fail("disturbance", s.header(), "gives " + std::to_string(count) + " estimate states (" + std::to_string(n) +
                                          " plant" + (o.disturbance ? " + " + std::to_string(m.dimensions.disturbances) + " disturbance" : "") +
                                          "); expected at most " + std::to_string(link::kMaxStates) +
                                          ", the most the firmware's HIL link carries (docs/protocol.md)");
  const std::string why = o.disturbance ? std::to_string(n) + " plant states + " +
                                              std::to_string(m.dimensions.disturbances) +
                                              " disturbance states, as disturbance = true"
                                        : "one per plant state, as disturbance = false";
  if (const auto poles = s.poles("poles")) {
    // With disturbance states, n poles are accepted too (design.md 2.2's own example): the q disturbance
    // poles are then derived, see derive_disturbance_poles.
    const bool plant_only = o.disturbance && poles->value.size() == static_cast<std::size_t>(n);
    check_poles(s, "poles", *poles, plant_only ? static_cast<std::size_t>(n) : static_cast<std::size_t>(count),
                o.disturbance ? why + " (or " + std::to_string(n) + ", the plant states' alone)" : why);
    o.poles = poles->value;
    if (plant_only) {
      o.disturbance_poles_derived = true;
      derive_disturbance_poles(o.poles, m.dimensions.disturbances);
    }
  } else if (o.design == ObserverDesign::place) {
    s.fail_missing("poles", std::to_string(count) + " continuous-time poles (" + why + ") for design = \"place\"");
  }
}

void read_kalman_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "kalman", {"process_noise", "measurement_noise", "disturbance_noise"});
  if (!s.present()) {
    if (m.observer.design == ObserverDesign::kalman) {
      s.fail_missing_table("process_noise and measurement_noise, as observer.design = \"kalman\"");
    }
    return;
  }
  const PlantDimensions& dims = m.dimensions;
  KalmanSection k;
  const auto process = s.matrix("process_noise");
  if (!process) s.fail_missing("process_noise", "the covariance of the noise entering through G [(m/s^2)^2]");
  check_shape(s, "process_noise", *process, dims.disturbances, dims.disturbances, "one per column of G");
  check_symmetric_definite(s, "process_noise", *process, false);
  k.process_noise = process->value;
  const auto measurement = s.matrix("measurement_noise");
  if (!measurement) s.fail_missing("measurement_noise", "the covariance of the position measurement noise [m^2]");
  check_shape(s, "measurement_noise", *measurement, dims.outputs, dims.outputs, "one per measured output");
  check_symmetric_definite(s, "measurement_noise", *measurement, true);
  k.measurement_noise = measurement->value;
  if (m.observer.disturbance) {
    const auto disturbance = s.matrix("disturbance_noise");
    if (!disturbance) {
      s.fail_missing("disturbance_noise", "the random-walk covariance of the disturbance states [(m/s^2)^2], as observer.disturbance = true");
    }
    check_shape(s, "disturbance_noise", *disturbance, dims.disturbances, dims.disturbances, "one per disturbance state");
    check_symmetric_definite(s, "disturbance_noise", *disturbance, false);
    k.disturbance_noise = disturbance->value;
  } else {
    s.reject_unless(false, "disturbance_noise", "is given but observer.disturbance = false; expected no disturbance_noise");
  }
  m.kalman = std::move(k);
}

void read_srp_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "srp", {"model", "acceleration", "incidence", "acceleration_vector", "area", "mass", "cr",
                                      "reflectivity", "diffuse", "solar_flux", "sun_direction", "shadow"});
  if (!s.present()) return;
  SrpSection srp;
  const auto model = s.keyword<SrpModel>(
      "model", {{"constant", SrpModel::constant}, {"cannonball", SrpModel::cannonball}, {"flat-plate", SrpModel::flat_plate}});
  if (!model) s.fail_missing("model", "\"constant\", \"cannonball\" or \"flat-plate\"");
  srp.model = model->value;
  const bool physical = is_physical(m.plant.model);
  const Eigen::Index d = m.plant.dimension;
  const std::string model_name = "model = \"" + std::string(to_string(srp.model)) + "\"";
  if (!physical && srp.model != SrpModel::constant) {
    s.fail("model", *model, "is \"" + std::string(to_string(srp.model)) +
                                "\" but the plant is explicit (no geometry); expected \"constant\" with acceleration_vector");
  }
  const bool is_constant = srp.model == SrpModel::constant;
  const bool is_plate = srp.model == SrpModel::flat_plate;
  const bool is_ball = srp.model == SrpModel::cannonball;
  s.reject_unless(is_constant, "acceleration", "is not used by " + model_name + "; expected it only with model = \"constant\"");
  s.reject_unless(is_constant, "acceleration_vector", "is not used by " + model_name + "; expected it only with model = \"constant\"");
  s.reject_unless(is_constant || is_plate, "incidence", "is not used by " + model_name + "; expected it with \"constant\" or \"flat-plate\"");
  for (std::string_view key : {"area", "mass", "solar_flux"}) {
    s.reject_unless(!is_constant, key, "is not used by " + model_name + "; expected it with \"cannonball\" or \"flat-plate\"");
  }
  s.reject_unless(is_ball, "cr", "is not used by " + model_name + "; expected it only with model = \"cannonball\"");
  s.reject_unless(is_plate, "reflectivity", "is not used by " + model_name + "; expected it only with model = \"flat-plate\"");
  s.reject_unless(is_plate, "diffuse", "is not used by " + model_name + "; expected it only with model = \"flat-plate\"");
  if (!physical) {
    s.reject_unless(false, "sun_direction", "is given but the plant is explicit (no geometry); expected no sun_direction");
    s.reject_unless(false, "shadow", "is given but the plant is explicit (no geometry); expected no shadow");
  }

  if (const auto incidence = s.number("incidence")) {
    const double limit = std::acos(0.0);  // pi/2: the lit side must face the Sun
    if (!(std::abs(incidence->value) < limit)) {
      s.fail("incidence", *incidence, "is " + format_number(incidence->value) +
                                          "; expected an incidence angle [rad] with |incidence| < pi/2");
    }
    srp.incidence_rad = incidence->value;
  }
  if (is_constant) {
    const auto magnitude = s.number("acceleration");
    const Eigen::Index q = physical ? d : m.dimensions.disturbances;
    const auto vector = s.vector("acceleration_vector", q, physical ? "one per axis" : "one per column of G");
    if (magnitude && vector) s.fail("acceleration_vector", *vector, "is given together with acceleration; expected one of them");
    if (!magnitude && !vector) {
      s.fail_missing("acceleration", physical ? "acceleration [m/s^2] (with incidence [rad]) or acceleration_vector"
                                              : "acceleration_vector (one entry per column of G)");
    }
    if (magnitude) {
      if (!physical) s.fail("acceleration", *magnitude, "needs a physical plant; expected acceleration_vector for an explicit plant");
      srp.constant_magnitude_m_s2 = nonnegative(s, "acceleration", *magnitude, "an acceleration [m/s^2]");
      // The paper's Section V: a_x = w cos^2(theta0), a_y = w sin(theta0) cos(theta0).
      const double w = *srp.constant_magnitude_m_s2;
      const double theta = srp.incidence_rad;
      srp.constant_acceleration_m_s2 = Eigen::VectorXd::Zero(d);
      srp.constant_acceleration_m_s2(0) = w * std::cos(theta) * std::cos(theta);
      srp.constant_acceleration_m_s2(1) = w * std::sin(theta) * std::cos(theta);
    } else {
      s.reject_unless(false, "incidence", "is given with acceleration_vector; expected incidence only with acceleration");
      srp.constant_acceleration_m_s2 = vector->value;
    }
  } else {
    const auto area = s.number("area");
    if (!area) s.fail_missing("area", "the illuminated area [m^2] > 0");
    srp.area_m2 = positive(s, "area", *area, "an area [m^2]");
    const auto mass = s.number("mass");
    if (!mass) s.fail_missing("mass", "the spacecraft mass [kg] > 0");
    srp.mass_kg = positive(s, "mass", *mass, "a mass [kg]");
    if (const auto flux = s.number("solar_flux")) srp.solar_flux_W_m2 = positive(s, "solar_flux", *flux, "a solar flux [W/m^2]");
    if (is_ball) {
      const auto cr = s.number("cr");
      if (!cr) s.fail_missing("cr", "the radiation-pressure coefficient Cr in [1, 2]");
      srp.cr = in_range(s, "cr", *cr, 1.0, 2.0, true, "a radiation-pressure coefficient");
    } else {
      const auto rho = s.number("reflectivity");
      if (!rho) s.fail_missing("reflectivity", "the specular reflectivity in [0, 1]");
      srp.reflectivity = in_range(s, "reflectivity", *rho, 0.0, 1.0, true, "a reflectivity");
      if (const auto diffuse = s.number("diffuse")) {
        srp.diffuse = in_range(s, "diffuse", *diffuse, 0.0, 1.0, true, "a diffuse reflectivity");
        if (!(srp.reflectivity + srp.diffuse <= 1.0)) {
          s.fail("diffuse", *diffuse, "is " + format_number(srp.diffuse) + " with reflectivity " +
                                          format_number(srp.reflectivity) +
                                          "; expected specular + diffuse <= 1 (the rest is absorbed)");
        }
      }
    }
  }
  if (physical) {
    srp.sun_direction = Eigen::VectorXd::Unit(d, 0);
    if (const auto sun = s.vector("sun_direction", d, "one per axis")) {
      const double norm = sun->value.norm();
      if (!(norm > 0.0)) s.fail("sun_direction", *sun, "is the zero vector; expected a direction (it is normalized)");
      srp.sun_direction = sun->value / norm;
    }
    if (const auto shadow = s.keyword<ShadowModel>("shadow", {{"none", ShadowModel::none}, {"cylindrical", ShadowModel::cylindrical}})) {
      srp.shadow = shadow->value;
    }
  }
  m.srp = std::move(srp);
}

void read_guidance_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "guidance", {"target_position", "time_of_flight", "revolutions", "retrograde", "branch"});
  if (!is_physical(m.plant.model)) {
    if (s.present()) {
      throw InputError(file, s.header(), "guidance", "is given but the plant is explicit (no reference arc); expected no [guidance]");
    }
    return;
  }
  if (!s.present()) s.fail_missing_table("target_position and time_of_flight (a physical plant follows a Lambert arc)");
  const Eigen::Index d = m.plant.dimension;
  GuidanceSection g;
  const auto target = s.vector("target_position", d, "one per axis, plant.dimension = " + std::to_string(d));
  if (!target) s.fail_missing("target_position", "the arc's end point [m]");
  g.target_position_m = target->value;
  const auto tof = s.number("time_of_flight");
  if (!tof) s.fail_missing("time_of_flight", "the time of flight of the Lambert arc [s] > 0");
  g.time_of_flight_s = positive(s, "time_of_flight", *tof, "a time of flight [s]");
  if (const auto revs = s.integer("revolutions")) g.revolutions = static_cast<int>(integer_in(s, "revolutions", *revs, 0, 100, "a revolution count"));
  if (const auto retro = s.boolean("retrograde")) g.retrograde = retro->value;
  if (const auto branch = s.keyword<LambertBranch>("branch", {{"low", LambertBranch::low}, {"high", LambertBranch::high}})) {
    if (g.revolutions == 0) s.fail("branch", *branch, "is given but revolutions = 0 has a single solution; expected revolutions > 0");
    g.branch = branch->value;
  }
  m.guidance = std::move(g);
}

void read_scenario_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "scenario", {"meco_position", "meco_velocity", "injection_position_error",
                                           "injection_velocity_error", "initial_state", "horizon",
                                           "relative_tolerance", "absolute_tolerance"});
  ScenarioSection& sc = m.scenario;
  const bool physical = is_physical(m.plant.model);
  if (physical) {
    if (!s.present()) s.fail_missing_table("meco_position (the linearization point of a physical plant)");
    const Eigen::Index d = m.plant.dimension;
    const std::string axes = "one per axis, plant.dimension = " + std::to_string(d);
    s.reject_unless(false, "initial_state", "is for explicit plants; expected meco_position, meco_velocity and injection errors");
    const auto position = s.vector("meco_position", d, axes);
    if (!position) s.fail_missing("meco_position", "the MECO position [m]");
    if (!(position->value.norm() > 0.0)) s.fail("meco_position", *position, "is the origin; expected a position off the central body's centre");
    sc.meco_position_m = position->value;
    if (const auto velocity = s.vector("meco_velocity", d, axes)) sc.meco_velocity_m_s = velocity->value;
    sc.injection_position_error_m = Eigen::VectorXd::Zero(d);
    if (const auto e = s.vector("injection_position_error", d, axes)) sc.injection_position_error_m = e->value;
    sc.injection_velocity_error_m_s = Eigen::VectorXd::Zero(d);
    if (const auto e = s.vector("injection_velocity_error", d, axes)) sc.injection_velocity_error_m_s = e->value;
    sc.horizon_s = m.guidance->time_of_flight_s;
  } else {
    for (std::string_view key : {"meco_position", "meco_velocity", "injection_position_error", "injection_velocity_error"}) {
      s.reject_unless(false, key, "is for physical plants (no geometry in an explicit plant); expected initial_state");
    }
    sc.initial_state = Eigen::VectorXd::Zero(m.dimensions.states);
    if (const auto x0 = s.vector("initial_state", m.dimensions.states, "one per state of A")) sc.initial_state = x0->value;
  }
  if (const auto horizon = s.number("horizon")) {
    sc.horizon_s = positive(s, "horizon", *horizon, "a simulated time span [s]");
  } else if (!physical) {
    s.fail_missing("horizon", "the simulated time span [s] > 0");
  }
  if (!(sc.horizon_s >= m.controller.sample_time_s)) {
    const auto at = s.number("horizon");
    s.fail("horizon", at ? at->position() : s.header(),
           "is " + format_number(sc.horizon_s) + " s, shorter than controller.sample_time = " +
               format_number(m.controller.sample_time_s) + " s; expected at least one sample");
  }
  if (const auto rtol = s.number("relative_tolerance")) {
    sc.relative_tolerance = in_range(s, "relative_tolerance", *rtol, 1e-14, 1e-3, true, "an integrator relative tolerance");
  }
  if (const auto atol = s.number("absolute_tolerance")) {
    sc.absolute_tolerance = positive(s, "absolute_tolerance", *atol, "an integrator absolute tolerance [m, m/s]");
  }
}

void read_sensors_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "sensors", {"position_noise", "bias", "dropout_probability", "quantization", "seed"});
  SensorsSection& out = m.sensors;
  const Eigen::Index p = m.dimensions.outputs;
  out.position_noise_m = Eigen::VectorXd::Zero(p);
  if (const auto noise = s.number_or_vector("position_noise", p, "one per measured output")) {
    out.position_noise_m = positive_entries(s, "position_noise", *noise, "a noise standard deviation [m]", true);
  }
  out.bias_m = Eigen::VectorXd::Zero(p);
  if (const auto bias = s.number_or_vector("bias", p, "one per measured output")) out.bias_m = bias->value;
  if (const auto dropout = s.number("dropout_probability")) {
    out.dropout_probability = in_range(s, "dropout_probability", *dropout, 0.0, 1.0, false, "a probability");
  }
  if (const auto q = s.number("quantization")) out.quantization_m = nonnegative(s, "quantization", *q, "a quantization step [m]");
  out.seed = seed_value(s, "seed", out.seed);
}

void read_actuators_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "actuators", {"max_acceleration", "max_norm", "delay_samples"});
  ActuatorsSection& out = m.actuators;
  if (const auto limit = s.number_or_vector("max_acceleration", m.dimensions.inputs, "one per input")) {
    out.max_acceleration_m_s2 = positive_entries(s, "max_acceleration", *limit, "an acceleration limit [m/s^2]", false);
  }
  if (const auto norm = s.number("max_norm")) out.max_norm_m_s2 = positive(s, "max_norm", *norm, "an acceleration limit [m/s^2]");
  if (const auto delay = s.integer("delay_samples")) {
    out.delay_samples = static_cast<int>(integer_in(s, "delay_samples", *delay, 0, 1000, "a delay in samples"));
  }
}

void read_firmware_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const bool physical = is_physical(m.plant.model);
  const Section s(file, root, "firmware", {"arithmetics", "position_error_range", "velocity_error_range",
                                           "state_error_range", "output_error_range", "command_range",
                                           "disturbance_range", "innovation_gate", "max_consecutive_rejections"});
  FirmwareSection& out = m.firmware;
  if (const toml::node* node = s.get("arithmetics")) {
    const toml::array* array = node->as_array();
    if (array == nullptr || array->empty()) {
      s.fail("arithmetics", position_of(*node), "is " + (array == nullptr ? type_name(*node) : "an empty array") +
                                                   "; expected a non-empty list of \"double\", \"float\", \"q31\"");
    }
    out.arithmetics.clear();
    for (const toml::node& entry : *array) {
      const auto* text = entry.as_string();
      std::optional<Arithmetic> kind;
      if (text != nullptr) {
        for (Arithmetic a : {Arithmetic::float64, Arithmetic::float32, Arithmetic::q31}) {
          if (text->get() == to_string(a)) kind = a;
        }
      }
      if (!kind) {
        s.fail("arithmetics", position_of(entry), "entry is " + (text ? "\"" + text->get() + "\"" : type_name(entry)) +
                                                     "; expected \"double\", \"float\" or \"q31\"");
      }
      if (std::find(out.arithmetics.begin(), out.arithmetics.end(), *kind) != out.arithmetics.end()) {
        s.fail("arithmetics", position_of(entry), "lists \"" + text->get() + "\" twice; expected each arithmetic once");
      }
      out.arithmetics.push_back(*kind);
    }
    // double is always emitted: the design the other arithmetics are judged against, and the model the
    // firmware's own tests and examples fly (docs/mission-format.md).
    if (std::find(out.arithmetics.begin(), out.arithmetics.end(), Arithmetic::float64) == out.arithmetics.end())
      out.arithmetics.insert(out.arithmetics.begin(), Arithmetic::float64);
  }
  const PlantDimensions& dims = m.dimensions;
  const auto range = [&](std::string_view key, Eigen::Index length, const std::string& meaning, const std::string& unit) {
    std::optional<Eigen::VectorXd> values;
    if (const auto v = s.number_or_vector(key, length, meaning)) values = positive_entries(s, key, *v, "a range " + unit, false);
    return values;
  };
  if (physical) {
    s.reject_unless(false, "state_error_range", "is for explicit plants; expected position_error_range and velocity_error_range");
    s.reject_unless(false, "output_error_range", "is for explicit plants; expected position_error_range");
    const Eigen::Index d = m.plant.dimension;
    const auto position = range("position_error_range", d, "one per axis", "[m]");
    const auto velocity = range("velocity_error_range", d, "one per axis", "[m/s]");
    if (position.has_value() != velocity.has_value()) {
      const std::string given = position ? "position_error_range" : "velocity_error_range";
      const std::string other = position ? "velocity_error_range" : "position_error_range";
      s.fail(other, s.header(), "missing while " + given + " is given; expected both");
    }
    if (position) {
      out.state_error_range = Eigen::VectorXd(2 * d);
      *out.state_error_range << *position, *velocity;
      out.output_error_range = *position;
    }
  } else {
    s.reject_unless(false, "position_error_range", "is for physical plants; expected state_error_range and output_error_range");
    s.reject_unless(false, "velocity_error_range", "is for physical plants; expected state_error_range");
    out.state_error_range = range("state_error_range", dims.states, "one per state", "[state units]");
    out.output_error_range = range("output_error_range", dims.outputs, "one per output", "[output units]");
  }
  out.command_range = range("command_range", dims.inputs, "one per input", "[m/s^2]");
  out.disturbance_range = range("disturbance_range", dims.disturbances, "one per column of G", "[m/s^2]");
  const bool q31 = std::find(out.arithmetics.begin(), out.arithmetics.end(), Arithmetic::q31) != out.arithmetics.end();
  if (q31 && dims.inputs > static_cast<Eigen::Index>(fw::kMaxQInputs))
    s.fail("arithmetics", s.header(), "lists \"q31\" for a plant of " + std::to_string(dims.inputs) + " inputs; expected at most " +
                                          std::to_string(fw::kMaxQInputs) + " inputs in q31 (the norm limit's sum), or no \"q31\"");
  if (q31) {
    const char* state_key = physical ? "position_error_range" : "state_error_range";
    if (!out.state_error_range) s.fail_missing(state_key, "declared signal ranges, as \"q31\" is emitted");
    if (!out.output_error_range) s.fail_missing("output_error_range", "declared signal ranges, as \"q31\" is emitted");
    if (!out.command_range) s.fail_missing("command_range", "declared signal ranges [m/s^2], as \"q31\" is emitted");
    if (!out.disturbance_range && m.observer.disturbance) {
      s.fail_missing("disturbance_range", "declared signal ranges [m/s^2], as \"q31\" is emitted with observer.disturbance = true");
    }
  }
  if (const auto gate = s.number("innovation_gate")) out.innovation_gate_m = positive(s, "innovation_gate", *gate, "a gate [m]");
  if (const auto limit = s.integer("max_consecutive_rejections")) {
    if (!out.innovation_gate_m) {
      s.fail("max_consecutive_rejections", *limit, "is given without innovation_gate; expected innovation_gate too");
    }
    out.max_consecutive_rejections = static_cast<int>(integer_in(s, "max_consecutive_rejections", *limit, 1, 1000000, "a count"));
  }
}

void read_montecarlo_section(const std::filesystem::path& file, const toml::table& root, Mission& m) {
  const Section s(file, root, "montecarlo",
                  {"runs", "seed", "injection_position_sigma", "injection_velocity_sigma", "srp_area_sigma",
                   "srp_mass_sigma", "srp_reflectivity_sigma", "srp_incidence_sigma", "sensor_noise_sigma",
                   "sensor_bias_sigma", "thrust_scale_sigma", "thrust_misalignment_sigma"});
  MonteCarloSection& out = m.montecarlo;
  if (const auto runs = s.integer("runs")) out.runs = static_cast<int>(integer_in(s, "runs", *runs, 1, 10000000, "a run count"));
  out.seed = seed_value(s, "seed", out.seed);
  const std::pair<std::string_view, double*> sigmas[] = {
      {"injection_position_sigma", &out.injection_position_sigma_m},
      {"injection_velocity_sigma", &out.injection_velocity_sigma_m_s},
      {"srp_area_sigma", &out.srp_area_sigma},
      {"srp_mass_sigma", &out.srp_mass_sigma},
      {"srp_reflectivity_sigma", &out.srp_reflectivity_sigma},
      {"srp_incidence_sigma", &out.srp_incidence_sigma_rad},
      {"sensor_noise_sigma", &out.sensor_noise_sigma},
      {"sensor_bias_sigma", &out.sensor_bias_sigma_m},
      {"thrust_scale_sigma", &out.thrust_scale_sigma},
      {"thrust_misalignment_sigma", &out.thrust_misalignment_sigma_rad}};
  for (const auto& [key, target] : sigmas) {
    if (const auto v = s.number(key)) *target = nonnegative(s, key, *v, "a standard deviation");
  }
  for (std::string_view key : {"srp_area_sigma", "srp_mass_sigma", "srp_reflectivity_sigma"}) {
    if (s.has(key) && !m.srp) s.fail(key, position_of(*s.get(key)), "disperses SRP parameters but there is no [srp]; expected an [srp] section");
  }
}

}  // namespace

std::string read_mission_file(const std::filesystem::path& file) {
  const auto fail = [&](const std::string& reason) { throw InputError(file, SourcePosition{0, 0}, "<file>", reason); };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) fail("cannot open: " + (ec ? ec.message() : "no such file") + "; expected a readable TOML mission file");
  if (!std::filesystem::is_regular_file(status)) fail("is not a regular file; expected a readable TOML mission file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) fail("cannot determine its size: " + ec.message() + "; expected a readable TOML mission file");
  if (size > kMaxMissionFileBytes) {
    fail("is " + std::to_string(size) + " bytes; expected a mission file of at most " + std::to_string(kMaxMissionFileBytes) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot open for reading; expected a readable TOML mission file");
  // Read at most one byte more than the limit: the file may have grown since file_size.
  std::string bytes(static_cast<std::size_t>(kMaxMissionFileBytes) + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (in.bad()) fail("read failed; expected a readable TOML mission file");
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (bytes.size() > kMaxMissionFileBytes) {
    fail("grew above " + std::to_string(kMaxMissionFileBytes) + " bytes while being read; expected a mission file of at most that size");
  }
  return bytes;
}

Mission parse_mission(std::string_view toml_text, const std::filesystem::path& file) {
  toml::table root;
  try {
    root = toml::parse(toml_text, file.string());
  } catch (const toml::parse_error& error) {
    throw InputError(file, position_of(error.source()), "<toml>", std::string(error.description()) + "; expected valid TOML");
  }
  static constexpr std::string_view kSections[] = {"mission",   "plant",   "controller", "observer",  "kalman",  "srp",
                                                   "guidance",  "scenario", "sensors",   "actuators", "firmware", "montecarlo"};
  for (auto&& [key, value] : root) {
    if (std::find(std::begin(kSections), std::end(kSections), key.str()) == std::end(kSections)) {
      std::string expected;
      for (std::string_view section : kSections) expected += (expected.empty() ? "[" : ", [") + std::string(section) + "]";
      throw InputError(file, position_of(key.source()), std::string(key.str()), "unknown section or key; expected one of " + expected);
    }
  }
  Mission m;
  m.mission = read_mission_section(file, root);
  read_plant_section(file, root, m);
  read_controller_section(file, root, m);
  read_observer_section(file, root, m);
  read_kalman_section(file, root, m);
  read_srp_section(file, root, m);
  read_guidance_section(file, root, m);
  read_scenario_section(file, root, m);
  read_sensors_section(file, root, m);
  read_actuators_section(file, root, m);
  read_firmware_section(file, root, m);
  read_montecarlo_section(file, root, m);
  return m;
}

Mission load_mission(const std::filesystem::path& file) { return parse_mission(read_mission_file(file), file); }

SourcePosition locate_key(std::string_view toml_text, std::string_view dotted_key) {
  toml::table root;
  try {
    root = toml::parse(toml_text);
  } catch (const toml::parse_error&) {
    return {1, 1};
  }
  SourcePosition found{1, 1};
  const toml::table* table = &root;
  std::size_t begin = 0;
  while (table != nullptr && begin <= dotted_key.size()) {
    const std::size_t dot = dotted_key.find('.', begin);
    const std::string_view part = dotted_key.substr(begin, dot == std::string_view::npos ? std::string_view::npos : dot - begin);
    const toml::node* node = table->get(part);
    if (node == nullptr) break;
    found = position_of(*node);
    table = node->as_table();
    if (dot == std::string_view::npos) break;
    begin = dot + 1;
  }
  return found;
}

std::string_view to_string(PlantModel model) {
  switch (model) {
    case PlantModel::paper: return "paper";
    case PlantModel::gravity_gradient: return "gravity-gradient";
    case PlantModel::explicit_matrices: return "explicit";
  }
  return "?";
}
std::string_view to_string(ControllerDesign design) {
  switch (design) {
    case ControllerDesign::lqr: return "lqr";
    case ControllerDesign::place: return "place";
    case ControllerDesign::hinf: return "hinf";
  }
  return "?";
}
std::string_view to_string(ObserverDesign design) { return design == ObserverDesign::place ? "place" : "kalman"; }
std::string_view to_string(SrpModel model) {
  switch (model) {
    case SrpModel::constant: return "constant";
    case SrpModel::cannonball: return "cannonball";
    case SrpModel::flat_plate: return "flat-plate";
  }
  return "?";
}
std::string_view to_string(ShadowModel shadow) { return shadow == ShadowModel::none ? "none" : "cylindrical"; }
std::string_view to_string(LambertBranch branch) { return branch == LambertBranch::low ? "low" : "high"; }
std::string_view to_string(Arithmetic arithmetic) {
  switch (arithmetic) {
    case Arithmetic::float64: return "double";
    case Arithmetic::float32: return "float";
    case Arithmetic::q31: return "q31";
  }
  return "?";
}

}  // namespace srpctl::mission
