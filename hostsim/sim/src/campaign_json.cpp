// A campaign as JSON (campaign_json.hpp).
#include "campaign_json.hpp"

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "srpctl/mission/names.hpp"

namespace srpctl::hostsim {

using Json = nlohmann::ordered_json;

namespace {

// An integer field as T. nlohmann's get<T>() converts a floating-point number with a cast, undefined behaviour beyond
// T's range (a campaign.json whose "runs" is 8.9e44; found by tests/fuzz/merge_fuzz.cpp): a number that is not an
// integer of T's range is malformed (std::invalid_argument, reported with the file by merge_shards.cpp).
template <typename T>
T integer_of(const Json& j, const char* key) {
  static_assert(std::is_integral_v<T>, "integer_of: an integer type");
  if (j.is_number_unsigned()) {
    const std::uint64_t v = j.get<std::uint64_t>();
    if (v <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return static_cast<T>(v);
  } else if (j.is_number_integer()) {
    const std::int64_t v = j.get<std::int64_t>();
    if (v >= 0 || std::is_signed_v<T>) {
      if (v >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
          (v < 0 || static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())))
        return static_cast<T>(v);
    }
  }
  throw std::invalid_argument(std::string("malformed campaign: ") + key + ": " + j.dump() +
                              ": expected an integer from " + std::to_string(std::numeric_limits<T>::min()) + " to " +
                              std::to_string(std::numeric_limits<T>::max()));
}

}  // namespace

void to_json(Json& j, Method m) { j = to_string(m); }

void from_json(const Json& j, Method& m) {
  const auto pm = parse_method(j.get<std::string>());
  if (!pm) throw std::invalid_argument("unknown method " + j.dump());
  m = *pm;
}

void to_json(Json& j, const Campaign& c) {
  j = Json::object();
  j["mission_sha256"] = c.mission_sha256;
  j["seed"] = c.seed;
  j["runs"] = c.runs;
  j["methods"] = c.methods;
  j["arithmetic"] = std::string(mission::to_string(c.arithmetic));
  j["diverged_above_m"] = c.diverged_above_m ? Json(*c.diverged_above_m) : Json(nullptr);
  j["firmware"] = c.firmware;
}

void from_json(const Json& j, Campaign& c) {
  c.mission_sha256 = j.at("mission_sha256").get<std::string>();
  c.seed = integer_of<std::uint64_t>(j.at("seed"), "seed");
  c.runs = integer_of<long>(j.at("runs"), "runs");
  // Element by element, as the merge has always read it (get<std::vector<Method>>() would report a
  // "methods" that is not an array differently).
  for (const auto& m : j.at("methods")) c.methods.push_back(m.get<Method>());
  const std::string a = j.at("arithmetic").get<std::string>();
  c.arithmetic = mission::parse_keyword<mission::Arithmetic>(a, "malformed campaign: arithmetic");
  if (!j.at("diverged_above_m").is_null()) c.diverged_above_m = j.at("diverged_above_m").get<double>();
  c.firmware = j.at("firmware").get<std::string>();
}

void to_json(Json& j, const Shard& s) { j = Json::array({s.index, s.count}); }

void from_json(const Json& j, Shard& s) {
  s.index = integer_of<long>(j.at(0), "shard");
  s.count = integer_of<long>(j.at(1), "shard");
}

}  // namespace srpctl::hostsim
