// A campaign as JSON (nlohmann's to_json/from_json, found by ADL): campaign.json and statistics.json's
// "campaign". The keys keep the struct's order, so that a campaign always prints as the same bytes:
//   {"mission_sha256", "seed", "runs", "methods": [names], "arithmetic", "diverged_above_m" (null: none),
//    "firmware"}; a shard is [K, M]. Private to hostsim/sim.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include "srpctl/hostsim/campaign.hpp"

namespace srpctl::hostsim {

// Throws std::invalid_argument ("unknown method ...") for a string that names no method, and
// nlohmann::json::exception for anything else malformed.
void to_json(nlohmann::ordered_json& j, Method m);
void from_json(const nlohmann::ordered_json& j, Method& m);

void to_json(nlohmann::ordered_json& j, const Campaign& c);
void from_json(const nlohmann::ordered_json& j, Campaign& c);

void to_json(nlohmann::ordered_json& j, const Shard& s);
void from_json(const nlohmann::ordered_json& j, Shard& s);

}  // namespace srpctl::hostsim
