// design.json's "analysis" section from the loop reports (internal to srpctl::gaingen; keys in
// docs/design-json.md).
#pragma once

#include <vector>

#include "json_writer.hpp"
#include "srpctl/gaingen/loop_report.hpp"

namespace srpctl::gaingen {

/// The loops as one JSON array.
void write_loop_reports(JsonWriter& w, const std::vector<LoopReport>& loops);

}  // namespace srpctl::gaingen
