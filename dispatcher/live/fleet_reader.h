// What `fleetplan serve` starts from: a scenario file (robots, map, named locations and tasks,
// the tasks released as the clock passes them), a planning scenario (the same with a `pddl`
// section: its tasks are planned first, and live tasks may then be given as a PDDL problem or
// goal), or a fleet file - YAML without `tasks` and without `map` (docs/live.md). Either way
// the named locations stay known, so live tasks may say `"at": "conveyor"`.
#pragma once

#include <memory>
#include <string>

#include "dispatcher/io/planning_scenario.h"
#include "dispatcher/io/reader_parts.h"
#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher {

struct Fleet {
  Scenario scenario;                       // robots, map, settings; tasks only from a scenario file
  std::map<std::string, Location> places;  // the `locations` section
  // A planning scenario's domain, mapping and world, for tasks given as PDDL; else null. Its
  // PDDL tasks have no graphs yet: LiveSession plans them at their release.
  std::shared_ptr<const PlanningScenario> planning;
};

// Throws planner::FileError when the file cannot be read, ScenarioError when it is invalid.
Fleet read_fleet_file(const std::string& path);
Fleet read_fleet(std::string_view text, const std::string& file_name);


}  // namespace fleetplan::dispatcher
