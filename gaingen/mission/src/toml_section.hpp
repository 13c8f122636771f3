// Typed access to one table of a mission file, every error an InputError at the offending key or value.
// A Section first rejects unknown keys (so that a typo is reported as the typo, not as the missing key it
// was meant to be), then hands out typed values that remember their node, so that a later range or shape
// check (validate.hpp) points at the value it rejects. Numbers are finite: NaN and infinity are refused
// where they are read. Internal to srpctl::mission.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <complex>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "srpctl/mission/input_error.hpp"
#include "srpctl/mission/names.hpp"
#include "toml.hpp"

namespace srpctl::mission {

SourcePosition position_of(const toml::source_region& region);
SourcePosition position_of(const toml::node& node);

// A value echoed in a message: the fewest significant digits (up to `max_digits`, 17 by default) that read
// back as the same double, so that 0.1 prints as 0.1, not 0.10000000000000001.
std::string format_number(double value, int max_digits = 17);

// "a table", "an integer", ...: what a node is, for "is X; expected Y".
std::string type_name(const toml::node& node);

// A parsed mission file, and its name for the messages.
struct TomlDocument {
  const std::filesystem::path& file;
  const toml::table& root;
};

template <typename T>
struct Value {
  T value;
  const toml::node* node;
  std::vector<SourcePosition> entries{};  // of each element of a list, when the value is one
  SourcePosition position() const { return position_of(*node); }
  SourcePosition position(std::size_t entry) const { return entry < entries.size() ? entries[entry] : position(); }
};

// One table of the mission file (possibly absent).
class Section {
 public:
  // Throws when the table is there but is no table, or has a key outside `allowed_keys`.
  Section(const TomlDocument& document, std::string name, std::initializer_list<std::string_view> allowed_keys);
  // The table at `parent`'s `key` (`[scenario.meco_elements]` or an inline `meco_elements = {...}`), named
  // parent.key in messages; throws the same way, saying it expected `expected` ("a table of ...").
  Section(const Section& parent, std::string_view key, std::initializer_list<std::string_view> allowed_keys,
          const std::string& expected);

  bool present() const { return table_ != nullptr; }
  const std::string& name() const { return name_; }
  const std::filesystem::path& file() const { return file_; }
  std::string qualified(std::string_view key) const { return name_ + "." + std::string(key); }
  // Where a missing key is reported: the table header (1:1, the top of the file, when the table is absent).
  SourcePosition header() const;

  [[noreturn]] void fail(std::string_view key, SourcePosition position, const std::string& reason) const;
  template <typename T>
  [[noreturn]] void fail(std::string_view key, const Value<T>& at, const std::string& reason) const {
    fail(key, at.position(), reason);
  }
  [[noreturn]] void fail_missing(std::string_view key, const std::string& expected) const;
  [[noreturn]] void fail_missing_table(const std::string& expected) const;
  // Fails at `key`'s value with `reason` when the key is given but not `allowed`.
  void reject_unless(bool allowed, std::string_view key, const std::string& reason) const;

  const toml::node* get(std::string_view key) const { return table_ != nullptr ? table_->get(key) : nullptr; }
  bool has(std::string_view key) const { return get(key) != nullptr; }

  // Each getter returns nullopt for an absent key and fails for a value of the wrong type.
  std::optional<Value<double>> number(std::string_view key) const;  // a TOML integer is converted
  std::optional<Value<std::int64_t>> integer(std::string_view key) const;
  std::optional<Value<bool>> boolean(std::string_view key) const;
  std::optional<Value<std::string>> string(std::string_view key) const;
  // One of Enum's keywords (names.hpp).
  template <typename Enum>
  std::optional<Value<Enum>> keyword(std::string_view key) const {
    const auto text = string(key);
    if (!text) return std::nullopt;
    if (const std::optional<Enum> value = from_string<Enum>(text->value)) return Value<Enum>{*value, text->node};
    fail(key, *text, "is \"" + text->value + "\"; expected one of " + keyword_list<Enum>("\""));
  }
  // A list of Enum's keywords, each at most once (`what`: the plural in messages, "arithmetics"); empty allowed
  // only with allow_empty.
  template <typename Enum>
  std::optional<Value<std::vector<Enum>>> keywords(std::string_view key, std::string_view what,
                                                   bool allow_empty = false) const {
    const toml::node* node = get(key);
    if (node == nullptr) return std::nullopt;
    const toml::array* array = node->as_array();
    if (array == nullptr || (array->empty() && !allow_empty)) {
      fail(key, position_of(*node),
           "is " + (array == nullptr ? type_name(*node) : std::string("an empty array")) + "; expected a " +
               (allow_empty ? "" : "non-empty ") + "list of " + keyword_list<Enum>("\""));
    }
    Value<std::vector<Enum>> out{{}, node};
    for (const toml::node& entry : *array) {
      const auto* text = entry.as_string();
      const std::optional<Enum> kind = text != nullptr ? from_string<Enum>(text->get()) : std::nullopt;
      if (!kind) {
        fail(key, position_of(entry),
             "entry is " + (text ? "\"" + text->get() + "\"" : type_name(entry)) + "; expected " +
                 keyword_list<Enum>("\"", " or "));
      }
      if (std::find(out.value.begin(), out.value.end(), *kind) != out.value.end()) {
        fail(key, position_of(entry),
             "lists \"" + text->get() + "\" twice; expected each of the " + std::string(what) + " once");
      }
      out.value.push_back(*kind);
      out.entries.push_back(position_of(entry));
    }
    return out;
  }
  // A non-empty list of numbers.
  std::optional<Value<Eigen::VectorXd>> vector(std::string_view key) const;
  // A list of exactly `length` numbers (what it is: `meaning`).
  std::optional<Value<Eigen::VectorXd>> vector(std::string_view key, Eigen::Index length,
                                               const std::string& meaning) const;
  // A number (the same for every component) or a list of exactly `length` numbers.
  std::optional<Value<Eigen::VectorXd>> number_or_vector(std::string_view key, Eigen::Index length,
                                                         const std::string& meaning) const;
  // A matrix: a list of numbers is its diagonal, a list of lists of numbers its rows (docs/design.md 2.2).
  std::optional<Value<Eigen::MatrixXd>> matrix(std::string_view key) const;
  // Poles: a number is a real pole, [re, im] a complex one.
  std::optional<Value<std::vector<std::complex<double>>>> poles(std::string_view key) const;

 private:
  // A finite number at `node` (`which`: the entry, "" for the value itself, else e.g. "entry 2 ").
  double number_at(std::string_view key, const toml::node& node, const std::string& which) const;
  // Takes `node` as this section's table (nothing when null), or throws: no table, or an unknown key.
  void adopt(const toml::node* node, std::initializer_list<std::string_view> allowed_keys, const std::string& expected);

  const std::filesystem::path& file_;
  std::string name_;
  const toml::table* table_ = nullptr;
};

}  // namespace srpctl::mission
