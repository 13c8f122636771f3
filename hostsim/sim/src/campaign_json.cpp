// A campaign as JSON (campaign_json.hpp).
#include "campaign_json.hpp"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "srpctl/mission/names.hpp"

namespace srpctl::hostsim {

using Json = nlohmann::ordered_json;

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
  c.seed = j.at("seed").get<std::uint64_t>();
  c.runs = j.at("runs").get<long>();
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
  s.index = j.at(0).get<long>();
  s.count = j.at(1).get<long>();
}

}  // namespace srpctl::hostsim
