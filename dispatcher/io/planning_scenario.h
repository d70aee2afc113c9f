// A scenario whose tasks are given as PDDL (a problem file or a goal) instead of action lists:
// the input of `fleetplan run` and `fleetplan demo` (docs/scenarios.md, section `pddl`).
//
// The reader checks what it can before any planning: the domain parses and names the mapped
// actions and parameters, problem files exist, the planner configuration is known, and every
// field has the right type and range (ScenarioError with the field's line and column). Planning
// each task is decompose/'s job (task_planner.h); a task that cannot be planned is reported then.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dispatcher/io/placeholders.h"
#include "dispatcher/model/decompose_mapping.h"
#include "dispatcher/model/scenario.h"
#include "dispatcher/model/task_plan.h"

namespace fleetplan::dispatcher {

struct PlanningScenario {
  // The fleet, the map and every task. A PDDL task's graph is empty until it is planned.
  Scenario scenario;
  std::string scenario_file;  // the file read; relative paths in it are relative to its folder
  std::string domain_file;    // resolved: absolute or relative to the current directory
  std::string domain_name;
  // The domain, parsed once: every task's plan instance and the world build on it (read-only,
  // shared across the planning threads).
  std::shared_ptr<const planner::pddl::ast::Domain> domain;
  DecomposeMapping mapping;
  std::vector<std::string> domain_actions;  // schema names, lower-case
  planner::PlannerOptions planner;          // every task's search configuration and limits
  int planner_threads = 0;                  // 0: one per core
  PlanningLatency latency;  // pddl.planning_latency (and _scale): when planned actions are offered
  // The world a task given as a goal is planned in (PDDL text of objects and init), with the
  // generated placeholder robots (docs/end-to-end.md, "Placeholder robots").
  std::string world_objects, world_init;
  TypeTree domain_types;
  PlaceholderSet placeholders;  // generated from the fleet's robot types and pddl.placeholders
  // One per PDDL task, in release order (the order of scenario.tasks).
  std::vector<TaskPlanRequest> requests;
};

// Throws planner::FileError when the file cannot be read, ScenarioError when it is invalid.
// Relative paths inside the file are relative to the file's folder.
PlanningScenario read_planning_scenario_file(const std::string& path);
// `tasks_optional`: a fleet for `fleetplan serve`, whose tasks may all be released live.
PlanningScenario read_planning_scenario(std::string_view text, const std::string& file_name,
                                        bool tasks_optional = false);

}  // namespace fleetplan::dispatcher
