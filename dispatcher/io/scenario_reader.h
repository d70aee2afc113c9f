// The scenario reader: a YAML file -> a validated Scenario.
//
// Every field is documented in docs/scenarios.md. The reader checks everything it can without
// simulating (types, ranges, unknown or duplicate fields and names, places on the road map,
// dependencies and their cycles) and throws a ScenarioError (an InputError) that names the field
// path and its line:column (see scenario_error.h).
// Whether an action can be done at all (a capable robot in reach) is the simulator's to report.
#pragma once

#include <string>
#include <string_view>

#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher {

// Throws planner::FileError when the file cannot be read, ScenarioError when it is invalid.
Scenario read_scenario_file(const std::string& path);
// `file_name` is used in messages and as Scenario::source_file.
Scenario read_scenario(std::string_view text, const std::string& file_name);

}  // namespace fleetplan::dispatcher
