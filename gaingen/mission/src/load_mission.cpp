// Mission file loader: toml++ parses (its errors carry line and column), the section readers
// (sections/sections.hpp) check every key against docs/mission-format.md, in the order their dependencies
// impose, each on a Section (toml_section.hpp) that reports the offending key's position.
#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "sections/sections.hpp"
#include "srpctl/astro/sun_moon.hpp"
#include "srpctl/astro/time.hpp"
#include "srpctl/mission/input_error.hpp"
#include "srpctl/mission/mission.hpp"
#include "toml.hpp"
#include "toml_section.hpp"

namespace srpctl::mission {

std::string read_mission_file(const std::filesystem::path& file) {
  const auto fail = [&](const std::string& reason) { throw InputError(file, SourcePosition{0, 0}, "<file>", reason); };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status))
    fail("cannot open: " + (ec ? ec.message() : "no such file") + "; expected a readable TOML mission file");
  if (!std::filesystem::is_regular_file(status)) fail("is not a regular file; expected a readable TOML mission file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) fail("cannot determine its size: " + ec.message() + "; expected a readable TOML mission file");
  if (size > kMaxMissionFileBytes) {
    fail("is " + std::to_string(size) + " bytes; expected a mission file of at most " +
         std::to_string(kMaxMissionFileBytes) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot open for reading; expected a readable TOML mission file");
  // The file may have grown since file_size: read one byte more than it had, and only when that byte
  // arrives the rest, up to one byte more than the limit. (A buffer of the limit's size for every file
  // cost a 1 MiB zero-fill and its page faults per run.)
  std::string bytes(static_cast<std::size_t>(size) + 1, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  auto got = static_cast<std::size_t>(in.gcount());
  if (got == bytes.size() && !in.bad()) {
    bytes.resize(static_cast<std::size_t>(kMaxMissionFileBytes) + 1);
    in.read(bytes.data() + got, static_cast<std::streamsize>(bytes.size() - got));
    got += static_cast<std::size_t>(in.gcount());
  }
  if (in.bad()) fail("read failed; expected a readable TOML mission file");
  bytes.resize(got);
  if (bytes.size() > kMaxMissionFileBytes) {
    fail("grew above " + std::to_string(kMaxMissionFileBytes) +
         " bytes while being read; expected a mission file of at most that size");
  }
  return bytes;
}

namespace {

struct Override {
  std::string key;  // dotted, as given
  std::vector<std::string> path;
  toml::table document;  // the one-line document KEY=VALUE
};

Override parse_override(const std::string& argument) {
  const std::filesystem::path where = "--set '" + argument + "'";
  const auto fail = [&](std::uint32_t column, const std::string& reason) {
    throw InputError(where, SourcePosition{1, column}, "<--set>", reason);
  };
  const std::size_t equals = argument.find('=');
  if (equals == std::string::npos) fail(1, "no '='; expected KEY=VALUE, e.g. controller.sample_time=0.05");
  Override o;
  const std::size_t first = argument.find_first_not_of(" \t");
  const std::size_t last = argument.find_last_not_of(" \t", equals == 0 ? 0 : equals - 1);
  if (first >= equals || last == std::string::npos) fail(1, "empty KEY; expected KEY=VALUE");
  o.key = argument.substr(first, last + 1 - first);
  static constexpr std::string_view kBare = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-";
  for (std::size_t begin = 0;;) {
    const std::size_t dot = o.key.find('.', begin);
    const std::string part = o.key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (part.empty() || part.find_first_not_of(kBare) != std::string::npos) {
      fail(static_cast<std::uint32_t>(first + begin + 1),
           "KEY '" + o.key + "' is not a dotted path of bare keys; expected e.g. controller.sample_time");
    }
    o.path.push_back(part);
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  if (argument.find_first_not_of(" \t", equals + 1) == std::string::npos)
    fail(static_cast<std::uint32_t>(equals + 2), "empty VALUE; expected a TOML value");
  try {
    o.document = toml::parse(argument, "<--set " + o.key + ">");
  } catch (const toml::parse_error& error) {
    const SourcePosition at = position_of(error.source());
    fail(at.column == 0 ? 1 : at.column, "VALUE is not a TOML value (" + std::string(error.description()) +
                                             "); expected e.g. 0.05, true, \"text\", [1.0, 2.0]");
  }
  return o;
}

// Replaces or adds the override's key in root (creating the tables on its path that are absent).
void apply_override(toml::table& root, Override& o) {
  toml::table* target = &root;
  toml::table* source = &o.document;
  for (std::size_t i = 0; i + 1 < o.path.size(); ++i) {
    toml::table* next = source->get_as<toml::table>(o.path[i]);
    if (next == nullptr) break;  // unreachable: the document was parsed from this path
    toml::node* existing = target->get(o.path[i]);
    if (existing == nullptr) {
      target->insert_or_assign(o.path[i], toml::table{});
      existing = target->get(o.path[i]);
    }
    if (!existing->is_table()) {
      throw InputError("<--set " + o.key + ">", SourcePosition{1, 1}, o.key,
                       "the mission's " + o.path[i] + " is not a table; expected KEY to name a key of a table");
    }
    target = existing->as_table();
    source = next;
  }
  toml::node* value = source->get(o.path.back());
  if (value == nullptr) return;  // unreachable, as above
  target->insert_or_assign(o.path.back(), std::move(*value));
}

bool names_override(const std::string& error_key, const std::string& key) {
  return error_key == key || error_key.rfind(key + ".", 0) == 0 || error_key.rfind(key + "[", 0) == 0;
}

Mission read_sections(const toml::table& root, const std::filesystem::path& file);

}  // namespace

Mission parse_mission(std::string_view toml_text, const std::filesystem::path& file) {
  return parse_mission(toml_text, file, {});
}

Mission parse_mission(std::string_view toml_text, const std::filesystem::path& file,
                      const std::vector<std::string>& overrides) {
  std::vector<Override> parsed;
  parsed.reserve(overrides.size());
  for (const std::string& argument : overrides) parsed.push_back(parse_override(argument));
  toml::table root;
  try {
    root = toml::parse(toml_text, file.string());
  } catch (const toml::parse_error& error) {
    throw InputError(file, position_of(error.source()), "<toml>",
                     std::string(error.description()) + "; expected valid TOML");
  }
  for (Override& o : parsed) apply_override(root, o);
  try {
    return read_sections(root, file);
  } catch (const InputError& e) {
    // The last override of the key the error is about is what the reader saw.
    for (auto o = parsed.rbegin(); o != parsed.rend(); ++o) {
      if (names_override(e.key(), o->key)) {
        const SourcePosition at = e.position().line == 0 ? SourcePosition{1, 1} : e.position();
        throw InputError("<--set " + o->key + ">", at, e.key(), e.reason());
      }
    }
    throw;
  }
}

namespace {

Mission read_sections(const toml::table& root, const std::filesystem::path& file) {
  static constexpr std::string_view kSections[] = {"mission",   "plant",    "controller", "observer", "kalman",
                                                   "srp",       "forces",   "guidance",   "scenario", "sensors",
                                                   "actuators", "firmware", "montecarlo"};
  for (auto&& [key, value] : root) {
    if (std::find(std::begin(kSections), std::end(kSections), key.str()) == std::end(kSections)) {
      std::string expected;
      for (std::string_view section : kSections)
        expected += (expected.empty() ? "[" : ", [") + std::string(section) + "]";
      throw InputError(file, position_of(key.source()), std::string(key.str()),
                       "unknown section or key; expected one of " + expected);
    }
  }
  // Each reader takes what it depends on: this order is the only one they can be called in.
  const TomlDocument toml{file, root};
  Mission m;
  m.mission = read_mission_section(toml);
  m.plant = read_plant_section(toml);
  m.dimensions = plant_dimensions(m.plant);
  m.controller = read_controller_section(toml, m.dimensions);
  m.observer = read_observer_section(toml, m.dimensions);
  m.kalman = read_kalman_section(toml, m.dimensions, m.observer);
  m.srp = read_srp_section(toml, m.plant, m.dimensions);
  m.forces = read_forces_section(toml, m.mission, m.plant, m.srp);
  if (m.forces && m.srp) {  // the Sun at MECO (the truth moves it; mission.hpp)
    const astro::Epoch epoch = astro::Epoch::parse(*m.mission.epoch_utc);
    m.srp->sun_direction = astro::sun_position_N(epoch).normalized();
  }
  m.guidance = read_guidance_section(toml, m.mission, m.plant, m.forces);
  m.scenario = read_scenario_section(toml, m.mission, m.plant, m.dimensions, m.guidance, m.controller);
  m.sensors = read_sensors_section(toml, m.dimensions);
  m.actuators = read_actuators_section(toml, m.dimensions);
  m.firmware = read_firmware_section(toml, m.plant, m.dimensions, m.observer);
  m.montecarlo = read_montecarlo_section(toml, m.srp, m.forces);
  return m;
}

}  // namespace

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
    const std::string_view part =
        dotted_key.substr(begin, dot == std::string_view::npos ? std::string_view::npos : dot - begin);
    const toml::node* node = table->get(part);
    if (node == nullptr) break;
    found = position_of(*node);
    table = node->as_table();
    if (dot == std::string_view::npos) break;
    begin = dot + 1;
  }
  return found;
}

}  // namespace srpctl::mission
