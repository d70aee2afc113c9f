// Internal to the scenario reader: the pieces scenario_reader.cc and task_reader.cc share.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dispatcher/io/yaml_field.h"
#include "dispatcher/model/road_map.h"
#include "dispatcher/model/robot.h"
#include "dispatcher/model/scenario.h"
#include "dispatcher/model/task.h"
#include "dispatcher/model/task_plan.h"

namespace fleetplan::dispatcher {

// What a place in the file may name: a location of the `locations` section, or a waypoint.
struct PlaceBook {
  const Map* map = nullptr;
  std::map<std::string, Location> named;
};

// `[x, y]` or the name of a location or waypoint. On a road map the place must be a waypoint.
Location read_place(const YamlField& field, const PlaceBook& places);

// One robot (name, type, capabilities, position, speed, reach); live mode's robot_joined
// events and fleet files read robots with it too.
Robot read_robot(const YamlField& field, const PlaceBook& places);

// A task given as PDDL instead of actions: the fields pddl_section_reader.cc interprets.
struct PddlTaskFields {
  std::optional<YamlField> problem;    // a problem file
  std::optional<YamlField> goal;       // a goal over the `pddl` section's world
  std::optional<YamlField> durations;  // schema -> minutes, for this task
  std::optional<YamlField> planner;    // this task's budget: search, time_limit, memory_limit
  bool present() const { return problem || goal; }
};

// With `pddl` null, the task must list its actions; otherwise it may instead give a problem or
// a goal, returned in *pddl (its graph stays empty).
Task read_task(const YamlField& field, const PlaceBook& places, double start_clock,
               PddlTaskFields* pddl = nullptr);

// event_reader.cc: the `events` section (robot faults, joins, leaves), checked against the
// robots' names and replayed per robot; returned sorted by time (ties in file order). Action
// failures (kind action_failed, with task and action) go to *failures, sorted by time; their
// task and action are checked once the tasks are read (check_action_failures).
std::vector<FleetEvent> read_fleet_events(const YamlField& field, const std::vector<Robot>& robots,
                                          double start_clock,
                                          std::vector<ActionFailure>* failures = nullptr);

struct PlanningScenario;

// scenario_reader.cc: the reader both entry points share; `planning` is null for a plain
// scenario (then a `pddl` section is an error) and receives the PDDL parts otherwise.
// `tasks_optional`: a fleet for live mode, whose tasks may all come later.
Scenario read_scenario_parts(const YamlField& root, const std::string& file_name,
                             PlanningScenario* planning, bool tasks_optional = false);

// pddl_section_reader.cc: the `pddl` section (domain, planner, mapping) ...
// `root` and `robots` (read already) give the fleet's robot types for the placeholders.
void read_pddl_section(const YamlField& field, const std::string& scenario_file,
                       const PlaceBook& places, const YamlField& root,
                       const std::vector<Robot>& robots, PlanningScenario& out);
// ... and one PDDL task's request (after the pddl section).
TaskPlanRequest read_pddl_task(const Task& task, const PddlTaskFields& fields,
                               const PlanningScenario& planning);

}  // namespace fleetplan::dispatcher
