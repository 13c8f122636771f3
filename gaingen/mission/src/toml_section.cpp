#include "toml_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace srpctl::mission {

SourcePosition position_of(const toml::source_region& region) { return {region.begin.line, region.begin.column}; }
SourcePosition position_of(const toml::node& node) { return position_of(node.source()); }

std::string format_number(double value, int max_digits) {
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
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

Section::Section(const TomlDocument& document, std::string name, std::initializer_list<std::string_view> allowed_keys)
    : file_(document.file), name_(std::move(name)) {
  adopt(document.root.get(name_), allowed_keys, "a table [" + name_ + "]");
}

Section::Section(const Section& parent, std::string_view key, std::initializer_list<std::string_view> allowed_keys,
                 const std::string& expected)
    : file_(parent.file_), name_(parent.qualified(key)) {
  adopt(parent.get(key), allowed_keys, expected);
}

void Section::adopt(const toml::node* node, std::initializer_list<std::string_view> allowed_keys,
                    const std::string& expected) {
  if (node == nullptr) return;
  table_ = node->as_table();
  if (table_ == nullptr) {
    throw InputError(file_, position_of(*node), name_, "is " + type_name(*node) + "; expected " + expected);
  }
  for (auto&& [key, value] : *table_) {
    if (std::find(allowed_keys.begin(), allowed_keys.end(), key.str()) == allowed_keys.end()) {
      std::string listed;
      for (std::string_view allowed : allowed_keys) listed += (listed.empty() ? "" : ", ") + std::string(allowed);
      throw InputError(file_, position_of(key.source()), qualified(key.str()),
                       "unknown key; expected one of: " + listed);
    }
  }
}

SourcePosition Section::header() const { return table_ != nullptr ? position_of(*table_) : SourcePosition{1, 1}; }

void Section::fail(std::string_view key, SourcePosition position, const std::string& reason) const {
  throw InputError(file_, position, qualified(key), reason);
}
void Section::fail_missing(std::string_view key, const std::string& expected) const {
  fail(key, header(), "missing; expected " + expected);
}
void Section::fail_missing_table(const std::string& expected) const {
  throw InputError(file_, SourcePosition{1, 1}, name_, "missing table [" + name_ + "]; expected it with " + expected);
}
void Section::reject_unless(bool allowed, std::string_view key, const std::string& reason) const {
  if (const toml::node* node = get(key); node != nullptr && !allowed) fail(key, position_of(*node), reason);
}

std::optional<Value<double>> Section::number(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  return Value<double>{number_at(key, *node, ""), node};
}
std::optional<Value<std::int64_t>> Section::integer(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (!node->is_integer()) fail(key, position_of(*node), "is " + type_name(*node) + "; expected an integer");
  return Value<std::int64_t>{node->as_integer()->get(), node};
}
std::optional<Value<bool>> Section::boolean(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (!node->is_boolean()) fail(key, position_of(*node), "is " + type_name(*node) + "; expected true or false");
  return Value<bool>{node->as_boolean()->get(), node};
}
std::optional<Value<std::string>> Section::string(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (!node->is_string()) fail(key, position_of(*node), "is " + type_name(*node) + "; expected a string");
  return Value<std::string>{node->as_string()->get(), node};
}

std::optional<Value<Eigen::VectorXd>> Section::vector(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  const toml::array* array = node->as_array();
  if (array == nullptr || array->empty()) {
    fail(key, position_of(*node),
         "is " + (array == nullptr ? type_name(*node) : "an empty array") + "; expected a list of numbers");
  }
  Eigen::VectorXd values(static_cast<Eigen::Index>(array->size()));
  std::vector<SourcePosition> entries;
  for (std::size_t i = 0; i < array->size(); ++i) {
    values(static_cast<Eigen::Index>(i)) = number_at(key, (*array)[i], "entry " + std::to_string(i + 1) + " ");
    entries.push_back(position_of((*array)[i]));
  }
  return Value<Eigen::VectorXd>{std::move(values), node, std::move(entries)};
}
std::optional<Value<Eigen::VectorXd>> Section::vector(std::string_view key, Eigen::Index length,
                                                      const std::string& meaning) const {
  auto values = vector(key);
  if (values && values->value.size() != length) {
    fail(key, *values,
         "has " + std::to_string(values->value.size()) + " entries; expected " + std::to_string(length) + " (" +
             meaning + ")");
  }
  return values;
}
std::optional<Value<Eigen::VectorXd>> Section::number_or_vector(std::string_view key, Eigen::Index length,
                                                                const std::string& meaning) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  if (node->is_array()) return vector(key, length, meaning);
  return Value<Eigen::VectorXd>{Eigen::VectorXd::Constant(length, number_at(key, *node, "")), node};
}

std::optional<Value<Eigen::MatrixXd>> Section::matrix(std::string_view key) const {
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
      fail(key, position_of(row_node),
           "row " + std::to_string(i + 1) + " has " + std::to_string(columns) + " entries, row 1 has " +
               std::to_string(rows.cols()) + "; expected rows of equal length");
    }
    for (Eigen::Index j = 0; j < columns; ++j) {
      rows(i, j) = number_at(key, (*row)[static_cast<std::size_t>(j)],
                             "entry (" + std::to_string(i + 1) + ", " + std::to_string(j + 1) + ") ");
    }
  }
  return Value<Eigen::MatrixXd>{std::move(rows), node};
}

std::optional<Value<std::vector<std::complex<double>>>> Section::poles(std::string_view key) const {
  const toml::node* node = get(key);
  if (node == nullptr) return std::nullopt;
  const toml::array* array = node->as_array();
  if (array == nullptr || array->empty()) {
    fail(key, position_of(*node),
         "is " + (array == nullptr ? type_name(*node) : "an empty array") +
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

// TOML integers are accepted where a real is expected, and converted.
double Section::number_at(std::string_view key, const toml::node& node, const std::string& which) const {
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

}  // namespace srpctl::mission
