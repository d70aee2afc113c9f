// Plans every PDDL task of a scenario, each in its own plan instance on a thread pool, and
// returns the scenario the simulator runs: the planned tasks with their action graphs, without
// the tasks that could not be planned (each reported in `tasks` with its reason).
//
// Tasks are submitted in release order, so that with fewer threads than tasks the earliest
// tasks are planned first, and collected in that order - all before the caller goes on (live
// mode's fleet files use it). `fleetplan run` plans each task at its release instead
// (release_planner.h, docs/end-to-end.md "Time").
#pragma once

#include <vector>

#include "dispatcher/decompose/task_planner.h"
#include "dispatcher/model/scenario.h"

namespace fleetplan::dispatcher {

struct PlannedScenario {
  Scenario scenario;               // the tasks to dispatch
  std::vector<PlannedTask> tasks;  // one per request, in request order
  double wall_seconds = 0;         // planning all of them
  int threads = 1;
  int failed() const;
};

// `requests` name tasks of `base` by id (a task of `base` without a request keeps its graph).
// Throws std::invalid_argument when a request names no task of `base`.
PlannedScenario plan_scenario(const Scenario& base, const std::vector<TaskPlanRequest>& requests,
                              const DecomposeMapping& mapping, int threads);

}  // namespace fleetplan::dispatcher
