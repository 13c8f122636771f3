// design.json's "analysis" section from the loop reports (internal to srpctl::gaingen; keys in
// docs/design-json.md).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "srpctl/gaingen/loop_report.hpp"

namespace srpctl::gaingen {

nlohmann::json loop_reports_json(const std::vector<LoopReport>& loops);

}  // namespace srpctl::gaingen
